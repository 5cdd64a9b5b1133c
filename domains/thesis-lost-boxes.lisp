;;; domains/thesis-lost-boxes.lisp -- the thesis's floor plan with the rooms of three boxes left out.
;;;
;;; Appendix I places every box; loaded after domains/thesis-floor-plan.lisp, this file
;;; takes back where BOX3, BOX4 and BOX7 are, so that the robot must search for them
;;; (U-IBR, section 6.3).  domains/worlds/lost-boxes.lisp is a real world for it:
;;;   hairry solve '(INROOM BOX3 R5)' '(NEXTTO BOX4 BOX2)' --domain domains/boxes-and-rooms.lisp --domain domains/thesis-floor-plan.lisp --domain domains/thesis-lost-boxes.lisp --world domains/worlds/lost-boxes.lisp

;; The rooms Appendix I gives these boxes, no longer known.
(REMOVE '(INROOM BOX3 R6) INITIAL)
(REMOVE '(INROOM BOX4 R3) INITIAL)
(REMOVE '(INROOM BOX7 R17) INITIAL)
