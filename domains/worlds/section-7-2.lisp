;;; domains/worlds/section-7-2.lisp -- the example of section 7.2 (caveats).
;;;
;;; For the goal (INROOM BOX1 R12) the plan assumes D2-12 can be opened, and the
;;; robot must come into R2 through D2-12 (the LINKAID).  The link from R4 to R2
;;; has a shortcut through D2-3 if it is seen open in R3; here it is, but the
;;; caveat keeps the robot on the way through R12, D2-12 not yet seen open.

(STATE D3-4 OPEN)
(STATE D3-12 OPEN)
(STATE D2-3 OPEN)
(STATE D2-12 OPEN)
