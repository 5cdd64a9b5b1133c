;;; domains/courier/ring.lisp -- a floor plan of the courier domain: four rooms in a ring.
;;;
;;;     RA --DAB-- RB
;;;      |          |
;;;     DAD        DBC
;;;      |          |
;;;     RD --DCD-- RC
;;;
;;; COURIER and PKG1 start in RA; KEY1, which fits DBC, lies in RD.  No doorway's
;;; lock is known.  Load it after domains/courier.lisp:
;;;   hairry plan '(AT PKG1 RC)' --domain domains/courier.lisp --domain domains/courier/ring.lisp

(LOAD "facts.lisp")

;; The rooms, the doorways, the package and the key.
(ADD-FACTS INITIAL '((TYPE RA ROOM) (TYPE RB ROOM) (TYPE RC ROOM) (TYPE RD ROOM)))
(ADD-FACTS INITIAL '((TYPE DAB DOORWAY) (TYPE DBC DOORWAY) (TYPE DCD DOORWAY) (TYPE DAD DOORWAY)))
(ADD-FACTS INITIAL '((TYPE PKG1 PACKAGE) (TYPE KEY1 KEY)))

;; Each doorway joins two rooms, stated in both directions.
(ADD-FACTS INITIAL '((JOINS DAB RA RB) (JOINS DAB RB RA)
                     (JOINS DBC RB RC) (JOINS DBC RC RB)
                     (JOINS DCD RC RD) (JOINS DCD RD RC)
                     (JOINS DAD RA RD) (JOINS DAD RD RA)))

;; The key and the lock it opens.
(ADD-FACTS INITIAL '((FITS KEY1 DBC)))

;; Where things start; no lock is known.
(ADD-FACTS INITIAL '((AT COURIER RA) (AT PKG1 RA) (AT KEY1 RD)))
