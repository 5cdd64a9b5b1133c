;;; The true world of domains.floorgen.generate(5003, rooms=7, boxes=2, layout='graph', cols=None, extra_doors=0.3, p_open=0.5, p_nextto=0.3, p_unplaced=0.5).
;;; A door whose STATE is not listed is CLOSED; a NEXTTO not listed is false.

(STATE D1-2 OPEN)
(STATE D2-3 OPEN)
(STATE D2-4 OPEN)
(STATE D3-6 OPEN)
(STATE D6-7 OPEN)
(NEXTTO BOX1 D1-2)
(INROOM BOX1 R1)
(INROOM BOX2 R7)
