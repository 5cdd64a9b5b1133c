;;; domains/worlds/lost-boxes.lisp -- a real world for domains/thesis-lost-boxes.lisp.
;;;
;;; Example I's real world (domains/worlds/example-1.lisp: the doors found open and the
;;; boxes found next to doors), with the boxes whose rooms the floor plan leaves out where
;;; Appendix I has them.  A door whose STATE is not listed is CLOSED.

(STATE D4-7 OPEN)
(STATE D3-4 OPEN)
(STATE D5-6 OPEN)
(STATE D3-6 OPEN)
(STATE D1-5 OPEN)
(STATE D2-3 OPEN)
(STATE D1-2 OPEN)
(STATE D3-12 OPEN)
(STATE D11-15 OPEN)

(NEXTTO BOX6 D11-12)
(NEXTTO BOX5 D12-15)

(INROOM BOX3 R6)
(INROOM BOX4 R3)
(INROOM BOX7 R17)
