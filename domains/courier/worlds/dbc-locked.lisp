;;; domains/courier/worlds/dbc-locked.lisp -- a real world for domains/courier/ring.lisp.
;;;
;;; The doorway between RB and RC is locked (KEY1, in RD, fits it); every doorway not
;;; listed is unlocked.  Found locked from RB, it is cheaper to go round by RA and RD
;;; than to fetch the key from RD and come back to unlock it.

(LOCK DBC LOCKED)
