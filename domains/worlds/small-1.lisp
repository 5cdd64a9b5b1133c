;;; domains/worlds/small-1.lisp -- a real world for domains/small-floor-plan.lisp.
;;;
;;; The doors found open; every other door is closed.  CRATE2 stands by the door
;;; of its room.  Used by transcripts/small-floor-plan.transcript.

(STATE DB-E OPEN)
(STATE DB-C OPEN)
(NEXTTO CRATE2 DC-D)
