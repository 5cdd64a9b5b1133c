;;; domains/examples/example-1.lisp -- Example I of the thesis (section 9.1).
;;;
;;; `hairry example 1` types these goals, in this order, on the default domain
;;; (domains/boxes-and-rooms.lisp and domains/thesis-floor-plan.lisp), and answers
;;; the robot's questions from the real world of the WORLD file, given relative to
;;; this file.  The goals are as typed at 6:31:43-6:32:34 of the thesis's run.

(GOALS (nextto box5 box2)
       (nextto box4 box2)
       (nextto box6 box1)
       (state d6-7 closed)
       (inroom box3 r5))

(WORLD "../worlds/example-1.lisp")
