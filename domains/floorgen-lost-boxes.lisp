;;; A generated floor plan: domains.floorgen.generate(5003, rooms=7, boxes=2, layout='graph', cols=None, extra_doors=0.3, p_open=0.5, p_nextto=0.3, p_unplaced=0.5).
;;; 7 rooms, 8 doors, 2 boxes; HAIRRY-REASONER starts in R4.
;;; Door states and NEXTTO facts are not given: the world file holds them.
;;; Left out, for the robot to look for: the rooms of BOX1, BOX2.

(LOAD "facts.lisp")

;; The rooms.
(ADD-FACTS INITIAL '((TYPE R1 ROOM)
                     (TYPE R2 ROOM)
                     (TYPE R3 ROOM)
                     (TYPE R4 ROOM)
                     (TYPE R5 ROOM)
                     (TYPE R6 ROOM)
                     (TYPE R7 ROOM)))

;; The doors, named after the rooms they join.
(ADD-FACTS INITIAL '((TYPE D1-2 DOOR)
                     (TYPE D2-3 DOOR)
                     (TYPE D2-4 DOOR)
                     (TYPE D3-6 DOOR)
                     (TYPE D4-5 DOOR)
                     (TYPE D4-7 DOOR)
                     (TYPE D5-6 DOOR)
                     (TYPE D6-7 DOOR)))

;; The boxes: every box is an OBJECT and PUSHABLE.
(ADD-FACTS INITIAL '((TYPE BOX1 OBJECT)
                     (TYPE BOX2 OBJECT)
                     (PUSHABLE BOX1)
                     (PUSHABLE BOX2)))

;; Each door joins two rooms; CONNECTS is stated in both directions.
(ADD-FACTS INITIAL '((CONNECTS D1-2 R1 R2) (CONNECTS D1-2 R2 R1)
                     (CONNECTS D2-3 R2 R3) (CONNECTS D2-3 R3 R2)
                     (CONNECTS D2-4 R2 R4) (CONNECTS D2-4 R4 R2)
                     (CONNECTS D3-6 R3 R6) (CONNECTS D3-6 R6 R3)
                     (CONNECTS D4-5 R4 R5) (CONNECTS D4-5 R5 R4)
                     (CONNECTS D4-7 R4 R7) (CONNECTS D4-7 R7 R4)
                     (CONNECTS D5-6 R5 R6) (CONNECTS D5-6 R6 R5)
                     (CONNECTS D6-7 R6 R7) (CONNECTS D6-7 R7 R6)))

;; The room each door opens into: it opens from the other room and closes from this one.
(ADD-FACTS INITIAL '((OPEN-INTO D1-2 R2)
                     (OPEN-INTO D2-3 R2)
                     (OPEN-INTO D2-4 R2)
                     (OPEN-INTO D3-6 R6)
                     (OPEN-INTO D4-5 R4)
                     (OPEN-INTO D4-7 R7)
                     (OPEN-INTO D5-6 R5)
                     (OPEN-INTO D6-7 R7)))

;; Where the robot and the boxes start.
(ADD-FACTS INITIAL '((INROOM HAIRRY-REASONER R4)))
