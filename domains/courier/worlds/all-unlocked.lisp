;;; domains/courier/worlds/all-unlocked.lisp -- a real world for domains/courier/ring.lisp.
;;;
;;; No doorway is locked (a doorway a world file does not list is unlocked).
