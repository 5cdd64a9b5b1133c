;;; domains/three-rooms.lisp -- a floor plan of three rooms in a row, a box's room left out.
;;;
;;;     RA --DA-B-- RB --DB-C-- RC
;;;
;;; HAIRRY-REASONER starts in RB; the floor plan does not say which room BOXA is in, so
;;; the robot must look for it (U-IBR, section 6.3).  Load it after
;;; domains/boxes-and-rooms.lisp:
;;;   hairry solve '(INROOM BOXA RA)' --domain domains/boxes-and-rooms.lisp --domain domains/three-rooms.lisp --world domains/worlds/boxa-in-rc.lisp

(LOAD "../lib/facts.lisp")

;;; ==================================================================
;;; Objects
;;; ==================================================================

;; The rooms, the doors and the box.
(ADD-FACTS INITIAL '((TYPE RA ROOM) (TYPE RB ROOM) (TYPE RC ROOM)))
(ADD-FACTS INITIAL '((TYPE DA-B DOOR) (TYPE DB-C DOOR)))
(ADD-FACTS INITIAL '((TYPE BOXA OBJECT) (PUSHABLE BOXA)))

;;; ==================================================================
;;; The floor plan
;;; ==================================================================

;; Each door joins two rooms, stated in both directions; the end rooms' doors open into them.
(ADD-FACTS INITIAL '((CONNECTS DA-B RA RB) (CONNECTS DA-B RB RA)
                     (CONNECTS DB-C RB RC) (CONNECTS DB-C RC RB)))
(ADD-FACTS INITIAL '((OPEN-INTO DA-B RA) (OPEN-INTO DB-C RC)))

;;; ==================================================================
;;; Where things start
;;; ==================================================================

;; The robot; not the box.
(ADD-FACTS INITIAL '((INROOM HAIRRY-REASONER RB)))
