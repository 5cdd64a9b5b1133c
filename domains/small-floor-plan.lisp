;;; domains/small-floor-plan.lisp -- a second, small floor plan for the boxes-and-rooms domain.
;;;
;;; Four rooms in a row, RA - RB - RC - RD, and a side room RE off RB; two boxes.
;;; The worked example of docs/domains.md.  Load it after domains/boxes-and-rooms.lisp
;;; in place of the thesis's floor plan:
;;;   hairry plan '(INROOM CRATE1 RD)' --domain domains/boxes-and-rooms.lisp --domain domains/small-floor-plan.lisp

(LOAD "../lib/facts.lisp")

;;; ==================================================================
;;; Objects
;;; ==================================================================

;; The rooms.
(ADD-FACTS INITIAL '((TYPE RA ROOM) (TYPE RB ROOM) (TYPE RC ROOM) (TYPE RD ROOM) (TYPE RE ROOM)))

;; The doors, named after the rooms they join.
(ADD-FACTS INITIAL '((TYPE DA-B DOOR) (TYPE DB-C DOOR) (TYPE DC-D DOOR) (TYPE DB-E DOOR)))

;; The boxes: every box is an OBJECT and PUSHABLE.
(ADD-FACTS INITIAL '((TYPE CRATE1 OBJECT) (TYPE CRATE2 OBJECT) (PUSHABLE CRATE1) (PUSHABLE CRATE2)))

;;; ==================================================================
;;; The floor plan: CONNECTS both ways, and the side each door opens into
;;; ==================================================================

;; Each door joins two rooms; CONNECTS is stated in both directions, as in Appendix I.
(ADD-FACTS INITIAL '((CONNECTS DA-B RA RB) (CONNECTS DA-B RB RA)
                     (CONNECTS DB-C RB RC) (CONNECTS DB-C RC RB)
                     (CONNECTS DC-D RC RD) (CONNECTS DC-D RD RC)
                     (CONNECTS DB-E RB RE) (CONNECTS DB-E RE RB)))

;; A door can be opened only from the room it does not open into (chapter 5); the dead ends
;; RA and RD open inwards, so that the robot can push its way in.
(ADD-FACTS INITIAL '((OPEN-INTO DA-B RA) (OPEN-INTO DB-C RC) (OPEN-INTO DC-D RD) (OPEN-INTO DB-E RB)))

;;; ==================================================================
;;; Where things start
;;; ==================================================================

;; The robot and the boxes; no door's state is known.
(ADD-FACTS INITIAL '((INROOM HAIRRY-REASONER RE) (INROOM CRATE1 RA) (INROOM CRATE2 RD)))
