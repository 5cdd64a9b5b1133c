;;; domains/worlds/d4-11-open.lisp -- the situation of section 7.3 (Figure 7-1).
;;;
;;; "If at the time of linking this plan HAIRRY-REASONER is in R4 ... and observes
;;; D4-11 to be OPEN, then the shortest link would simply be to go through D4-11
;;; into R11.  But this does not satisfy the LINKAID."  Every other door is closed.

(STATE D4-11 OPEN)
