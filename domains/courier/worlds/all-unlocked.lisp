;;; domains/courier/worlds/all-unlocked.lisp -- a real world for any courier floor plan.
;;;
;;; No doorway is locked (a doorway a world file does not list is unlocked).  On
;;; domains/courier/corridor.lisp the courier sees DAD unlocked from RA and takes the
;;; shortcut through it.
