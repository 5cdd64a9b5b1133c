;;; domains/courier/lost-key.lisp -- a floor plan of the courier domain: the key's room left out.
;;;
;;;     RA --DAB-- RB --DBC-- RC
;;;
;;; COURIER and PKG1 start in RB.  DBC is known to be locked, and KEY1, which fits it,
;;; lies in a room the floor plan does not give: to carry PKG1 into RC the courier
;;; must find the key first.  Load it after domains/courier.lisp:
;;;   hairry plan '(AT PKG1 RC)' --domain domains/courier.lisp --domain domains/courier/lost-key.lisp

(LOAD "facts.lisp")

;; The rooms, the doorways, the package and the key.
(ADD-FACTS INITIAL '((TYPE RA ROOM) (TYPE RB ROOM) (TYPE RC ROOM)))
(ADD-FACTS INITIAL '((TYPE DAB DOORWAY) (TYPE DBC DOORWAY)))
(ADD-FACTS INITIAL '((TYPE PKG1 PACKAGE) (TYPE KEY1 KEY)))

;; Each doorway joins two rooms, stated in both directions.
(ADD-FACTS INITIAL '((JOINS DAB RA RB) (JOINS DAB RB RA)
                     (JOINS DBC RB RC) (JOINS DBC RC RB)))

;; The key and the lock it opens; that lock is known to be locked.
(ADD-FACTS INITIAL '((FITS KEY1 DBC) (LOCK DBC LOCKED)))

;; Where things start: not the key.
(ADD-FACTS INITIAL '((AT COURIER RB) (AT PKG1 RB)))
