;;; domains/worlds/boxa-in-rc.lisp -- a real world for domains/three-rooms.lisp.
;;;
;;; Both doors open; BOXA, whose room the floor plan leaves out, is in RC.

(STATE DA-B OPEN)
(STATE DB-C OPEN)
(INROOM BOXA RC)
