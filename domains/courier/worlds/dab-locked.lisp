;;; domains/courier/worlds/dab-locked.lisp -- a real world for domains/courier/ring.lisp.
;;;
;;; The doorway between RA and RB is locked; every doorway not listed is unlocked.
;;; The courier, planning RA - RB - RC, finds DAB locked and goes round by RD.

(LOCK DAB LOCKED)
