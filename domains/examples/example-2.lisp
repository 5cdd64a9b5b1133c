;;; domains/examples/example-2.lisp -- Example II of the thesis (section 9.2).
;;;
;;; The same goals as Example I, typed at 6:53:58-6:54:20 (the second as
;;; (nextto box2 box4), which PUSHB makes equivalent), with other answers: the
;;; real world of the WORLD file, given relative to this file.

(GOALS (nextto box5 box2)
       (nextto box2 box4)
       (nextto box6 box1)
       (state d6-7 closed)
       (inroom box3 r5))

(WORLD "../worlds/example-2.lisp")
