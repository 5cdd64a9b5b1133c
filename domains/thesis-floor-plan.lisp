;;; domains/thesis-floor-plan.lisp -- the floor plan of the experimental domain.
;;;
;;; Appendix I of Weissman (1976), "Data representation of experimental domain"
;;; (the facts behind Figure 5-1, whose drawing is lost from the scan): 14 rooms,
;;; 25 doors, 8 boxes, and HAIRRY-REASONER in R4.  Source of truth: the cleaned
;;; tests/golden/thesis/appendix-1.lisp; every fact is here once, in the scan's
;;; order within each kind, CONNECTS in both directions as printed.
;;;
;;; Every fact goes into the INITIAL context.  TYPE, CONNECTS, OPEN-INTO and
;;; PUSHABLE are rank 5 (Figure 6-1): no operator alters them.  INROOM (rank 4 for
;;; a box, 2 for the robot) is the one kind of fact here an operator changes.
;;; Door STATEs and NEXTTO facts are not given: they are the unknowns that the
;;; robot finds out by asking (section 5).

(LOAD "../lib/facts.lisp")

;;; ==================================================================
;;; Types (Appendix I; rank 5, Figure 6-1)
;;; ==================================================================

;; The eight boxes: (TYPE bx OBJECT) is what BOX? tests.
(ADD-FACTS INITIAL
  '((TYPE BOX4 OBJECT)
    (TYPE BOX3 OBJECT)
    (TYPE BOX2 OBJECT)
    (TYPE BOX8 OBJECT)
    (TYPE BOX7 OBJECT)
    (TYPE BOX1 OBJECT)
    (TYPE BOX6 OBJECT)
    (TYPE BOX5 OBJECT)))

;; The fourteen rooms.
(ADD-FACTS INITIAL
  '((TYPE R7 ROOM)
    (TYPE R6 ROOM)
    (TYPE R5 ROOM)
    (TYPE R17 ROOM)
    (TYPE R16 ROOM)
    (TYPE R15 ROOM)
    (TYPE R14 ROOM)
    (TYPE R1 ROOM)
    (TYPE R13 ROOM)
    (TYPE R2 ROOM)
    (TYPE R3 ROOM)
    (TYPE R12 ROOM)
    (TYPE R11 ROOM)
    (TYPE R4 ROOM)))

;; The twenty-five doors; each is named after the two rooms it joins.
(ADD-FACTS INITIAL
  '((TYPE D4-7 DOOR)
    (TYPE D6-7 DOOR)
    (TYPE D3-4 DOOR)
    (TYPE D3-6 DOOR)
    (TYPE D2-3 DOOR)
    (TYPE D2-6 DOOR)
    (TYPE D5-6 DOOR)
    (TYPE D2-5 DOOR)
    (TYPE D1-5 DOOR)
    (TYPE D1-2 DOOR)
    (TYPE D14-17 DOOR)
    (TYPE D16-17 DOOR)
    (TYPE D13-14 DOOR)
    (TYPE D13-16 DOOR)
    (TYPE D12-13 DOOR)
    (TYPE D12-16 DOOR)
    (TYPE D15-16 DOOR)
    (TYPE D12-15 DOOR)
    (TYPE D11-15 DOOR)
    (TYPE D11-12 DOOR)
    (TYPE D1-14 DOOR)
    (TYPE D2-13 DOOR)
    (TYPE D2-12 DOOR)
    (TYPE D3-12 DOOR)
    (TYPE D4-11 DOOR)))

;;; ==================================================================
;;; Where things are (Appendix I; INROOM is rank 4 for a box, 2 for the robot)
;;; ==================================================================

;; HAIRRY-REASONER starts in R4; then the room of each box.
(ADD-FACTS INITIAL
  '((INROOM HAIRRY-REASONER R4)
    (INROOM BOX5 R15)
    (INROOM BOX4 R3)
    (INROOM BOX3 R6)
    (INROOM BOX2 R5)
    (INROOM BOX8 R13)
    (INROOM BOX7 R17)
    (INROOM BOX1 R2)
    (INROOM BOX6 R11)))

;;; ==================================================================
;;; Doors and rooms (Appendix I; rank 5)
;;; ==================================================================

;; (CONNECTS dx rx ry): door dx joins rx and ry; both directions, as printed.
(ADD-FACTS INITIAL
  '((CONNECTS D4-7 R4 R7) (CONNECTS D4-7 R7 R4)
    (CONNECTS D6-7 R7 R6) (CONNECTS D6-7 R6 R7)
    (CONNECTS D3-4 R4 R3) (CONNECTS D3-4 R3 R4)
    (CONNECTS D3-6 R3 R6) (CONNECTS D3-6 R6 R3)
    (CONNECTS D2-3 R2 R3) (CONNECTS D2-3 R3 R2)
    (CONNECTS D2-6 R6 R2) (CONNECTS D2-6 R2 R6)
    (CONNECTS D5-6 R6 R5) (CONNECTS D5-6 R5 R6)
    (CONNECTS D2-5 R5 R2) (CONNECTS D2-5 R2 R5)
    (CONNECTS D1-5 R1 R5) (CONNECTS D1-5 R5 R1)
    (CONNECTS D1-2 R2 R1) (CONNECTS D1-2 R1 R2)
    (CONNECTS D14-17 R14 R17) (CONNECTS D14-17 R17 R14)
    (CONNECTS D16-17 R17 R16) (CONNECTS D16-17 R16 R17)
    (CONNECTS D13-14 R13 R14) (CONNECTS D13-14 R14 R13)
    (CONNECTS D13-16 R13 R16) (CONNECTS D13-16 R16 R13)
    (CONNECTS D12-13 R12 R13) (CONNECTS D12-13 R13 R12)
    (CONNECTS D12-16 R16 R12) (CONNECTS D12-16 R12 R16)
    (CONNECTS D15-16 R16 R15) (CONNECTS D15-16 R15 R16)
    (CONNECTS D12-15 R15 R12) (CONNECTS D12-15 R12 R15)
    (CONNECTS D11-15 R11 R15) (CONNECTS D11-15 R15 R11)
    (CONNECTS D11-12 R12 R11) (CONNECTS D11-12 R11 R12)
    (CONNECTS D1-14 R14 R1) (CONNECTS D1-14 R1 R14)
    (CONNECTS D2-13 R2 R13) (CONNECTS D2-13 R13 R2)
    (CONNECTS D2-12 R12 R2) (CONNECTS D2-12 R2 R12)
    (CONNECTS D3-12 R3 R12) (CONNECTS D3-12 R12 R3)
    (CONNECTS D4-11 R11 R4) (CONNECTS D4-11 R4 R11)))

;; (OPEN-INTO dx rx): dx swings into rx, so it opens from the other room and closes from rx (section 5).
(ADD-FACTS INITIAL
  '((OPEN-INTO D4-7 R7)
    (OPEN-INTO D6-7 R6)
    (OPEN-INTO D3-4 R3)
    (OPEN-INTO D3-6 R6)
    (OPEN-INTO D2-3 R3)
    (OPEN-INTO D2-6 R2)
    (OPEN-INTO D5-6 R5)
    (OPEN-INTO D2-5 R2)
    (OPEN-INTO D1-5 R5)
    (OPEN-INTO D1-2 R1)
    (OPEN-INTO D14-17 R17)
    (OPEN-INTO D16-17 R16)
    (OPEN-INTO D13-14 R14)
    (OPEN-INTO D13-16 R16)
    (OPEN-INTO D12-13 R13)
    (OPEN-INTO D12-16 R12)
    (OPEN-INTO D15-16 R15)
    (OPEN-INTO D12-15 R12)
    (OPEN-INTO D11-15 R15)
    (OPEN-INTO D11-12 R11)
    (OPEN-INTO D1-14 R1)
    (OPEN-INTO D2-13 R13)
    (OPEN-INTO D2-12 R2)
    (OPEN-INTO D3-12 R12)
    (OPEN-INTO D4-11 R4)))

;;; ==================================================================
;;; Boxes the robot can push (Appendix I; rank 5)
;;; ==================================================================

;; Every box is PUSHABLE.
(ADD-FACTS INITIAL
  '((PUSHABLE BOX4)
    (PUSHABLE BOX3)
    (PUSHABLE BOX2)
    (PUSHABLE BOX8)
    (PUSHABLE BOX7)
    (PUSHABLE BOX1)
    (PUSHABLE BOX6)
    (PUSHABLE BOX5)))
