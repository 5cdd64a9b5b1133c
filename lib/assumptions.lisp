;;; lib/assumptions.lisp -- the domain-independent assumption programs (section 6.4).
;;;
;;; An assumption program is an IF-NEEDED method filed under ASSUMPTION.  The
;;; planner runs it with FRAME bound to the PCS frame of the precondition and
;;; PRESENT to the local planning world; it returns (name TYPE frame) or NIL.
;;; LINKAGE and DOMINANCE need no knowledge of a domain beyond its operators;
;;; a domain files them for the predicates it wants them on.

;;; ==================================================================
;;; A goal of the plan itself
;;; ==================================================================

;; OWN-GOAL?: true when C is a goal of the plan FRAME is in (its GOAL-LIST); such a
;; condition must not be assumed, for the plan would rest on what it is made to achieve
;; (a door assumed open on the way to open it).
(DEFUN OWN-GOAL? (C FRAME) (MEMBER C (GET FRAME 'GOAL-LIST)))

;;; ==================================================================
;;; LINKAGE (6.4.4)
;;; ==================================================================

;; A condition on where the agent is, met by no earlier step of the plan, is left
;; to the LINKER: it becomes the plan's LINKCONDITION (main-goal planning only).
(DEFUN LINKAGE-ASSUMPTION (FRAME)
  (AND (EQ (PLANNING-PHASE) 'MAINGOAL)
       (FIRST-ACTION? FRAME)
       (LIST (CGEN 'A) 'LINKAGE FRAME)))

;;; ==================================================================
;;; DOMINANCE (6.4.3)
;;; ==================================================================

;; A precondition of an operator that dominates an operator achieving it is assumed:
;; DOMINATED? compares the operators' own preconditions, no table is written.
(DEFUN DOMINANCE-ASSUMPTION (FRAME)
  (PROG (COVER NAME)
    ;; Planning during execution is detailed: nothing is assumed by dominance there.
    (AND (EQ (PLANNING-PHASE) 'EXECUTION) (RETURN NIL))
    (AND (OWN-GOAL? CONDITION FRAME) (RETURN NIL))
    (OR (SETQ COVER (DOMINATED? CONDITION FRAME)) (RETURN NIL))
    (SETQ NAME (CGEN 'A))
    ;; 6.5, (6-19): the conditions the assumption rests on that are still to be
    ;; planned (DOMINATED? lists them after its T) are planned before it: tag M2.
    (MAPC (FUNCTION (LAMBDA (C) (LINKAID C CONDITION NIL 'DOMINANCE FRAME NAME)))
          (CDR COVER))
    (RETURN (LIST NAME 'DOMINANCE FRAME))))

;; File the DOMINANCE program for every condition; a domain calls this after its own
;; assumption programs, so that those are tried first.
(DEFUN FILE-DOMINANCE-ASSUMPTION ()
  (ADD '(IF-NEEDED A-DOMINANCE (? . ?) (DOMINANCE-ASSUMPTION FRAME)) 'ASSUMPTION))
