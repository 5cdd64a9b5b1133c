;;; lib/places.lisp -- helpers for unknown theorems of things whose place may be unknown.
;;;
;;; Section 6.3: a box whose room is not given is in some room; it can be seen in the
;;; room sought (the CONCLUSIVE environment) and seen not to be in any other (the
;;; INCONCLUSIVE one).  Once seen there or not, it is never unknown again: a room the
;;; robot was told the thing is not in is left out of both, and when told it is not in
;;; every place but one, it is known to be in that one.

;; UNSEEN-PLACES: the places of PLACES where (PRED THING place) is not known false.
(DEFUN UNSEEN-PLACES (PRED THING PLACES)
  (MAPCAN (FUNCTION (LAMBDA (P) (AND (NOT (KNOWN-FALSE? (LIST PRED THING P))) (LIST P))))
          PLACES))

;; PLACE-ENVIRONMENT: the observation environments of (PRED THING PLACE) when no model
;; places THING: NIL when PLACE is known false or no place is left; for a PLACE left a
;; variable (NIL), every place not ruled out is CONCLUSIVE.
(DEFUN PLACE-ENVIRONMENT (PRED THING PLACE PLACES)
  (PROG (LEFT)
    (SETQ LEFT (UNSEEN-PLACES PRED THING PLACES))
    (COND ((NULL LEFT) (RETURN NIL))
          ((NULL PLACE) (RETURN (LIST 'CONCLUSIVE LEFT)))
          ((NOT (MEMQ PLACE LEFT)) (RETURN NIL)))
    (RETURN (LIST 'CONCLUSIVE (LIST PLACE) 'INCONCLUSIVE (DELETE PLACE LEFT)))))

;; PLACE-DENIED: what a no to IS (PRED THING PLACE) ? implies: THING is in the one place
;; of PLACES left, when every other is ruled out; else nothing (a DENIED method's value).
(DEFUN PLACE-DENIED (PRED THING PLACE PLACES)
  (PROG (LEFT)
    (SETQ LEFT (DELETE PLACE (UNSEEN-PLACES PRED THING PLACES)))
    (COND ((AND LEFT (NULL (CDR LEFT))) (RETURN (LIST (LIST PRED THING (CAR LEFT))))))
    (RETURN NIL)))
