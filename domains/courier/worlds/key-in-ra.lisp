;;; domains/courier/worlds/key-in-ra.lisp -- a real world for domains/courier/lost-key.lisp.
;;;
;;; KEY1 lies in RA; DBC is locked, as the floor plan says, and DAB unlocked (not listed).

(AT KEY1 RA)
(LOCK DBC LOCKED)
