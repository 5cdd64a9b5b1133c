;;; domains/worlds/thesis-doors-open.lisp -- another real world for the thesis's floor plan.
;;;
;;; Every door of Appendix I's plan that the two runs of chapter 9 found closed is
;;; open here, and those found open are closed; no box stands by a door.  The
;;; robot must find other ways than in Examples I and II.

(STATE D4-11 OPEN)
(STATE D6-7 OPEN)
(STATE D2-6 OPEN)
(STATE D2-5 OPEN)
(STATE D2-12 OPEN)
(STATE D12-15 OPEN)
(STATE D11-12 OPEN)
