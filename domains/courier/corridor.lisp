;;; domains/courier/corridor.lisp -- a floor plan of the courier domain: a corridor of rooms
;;; and a secure doorway that joins its two ends.
;;;
;;;     RA --DAB-- RB --DBC-- RC --DCD-- RD
;;;      |                                |
;;;      +--------------DAD---------------+     (SECURE DAD)
;;;
;;; COURIER and PKG1 start in RA.  The courier assumes an ordinary doorway unlocked, but
;;; not a SECURE one: it plans the long way, RA - RB - RC - RD, with a shortcut through
;;; DAD if it sees DAD unlocked.  Load it after domains/courier.lisp:
;;;   hairry plan '(AT PKG1 RD)' --domain domains/courier.lisp --domain domains/courier/corridor.lisp

(LOAD "facts.lisp")

;; The rooms, the doorways and the package.
(ADD-FACTS INITIAL '((TYPE RA ROOM) (TYPE RB ROOM) (TYPE RC ROOM) (TYPE RD ROOM)))
(ADD-FACTS INITIAL '((TYPE DAB DOORWAY) (TYPE DBC DOORWAY) (TYPE DCD DOORWAY) (TYPE DAD DOORWAY)))
(ADD-FACTS INITIAL '((TYPE PKG1 PACKAGE)))

;; Each doorway joins two rooms, stated in both directions.
(ADD-FACTS INITIAL '((JOINS DAB RA RB) (JOINS DAB RB RA)
                     (JOINS DBC RB RC) (JOINS DBC RC RB)
                     (JOINS DCD RC RD) (JOINS DCD RD RC)
                     (JOINS DAD RA RD) (JOINS DAD RD RA)))

;; The doorway that is usually kept locked.
(ADD-FACTS INITIAL '((SECURE DAD)))

;; Where things start; no lock is known.
(ADD-FACTS INITIAL '((AT COURIER RA) (AT PKG1 RA)))
