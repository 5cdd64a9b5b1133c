;;; hello.lisp -- a first look at hairry's bare Lisp (MACLISP dialect, dynamic scope).
;;; Run it with:  hairry run examples/hello.lisp

;;; ==== output
(PRINC "Hello from hairry's Lisp.")
(TERPRI)

;;; ==== a recursive function
;; FACT: n! by recursion.
(DEFUN FACT (N)
  (COND ((ZEROP N) 1)
        (T (TIMES N (FACT (SUB1 N))))))

(PRINC "10! = ") (PRIN1 (FACT 10)) (TERPRI)

;;; ==== dynamic scope: BOXES-IN reads ROOM, which its caller bound
;; BOXES-IN: the boxes of the alist WORLD that are in ROOM (a free variable).
(DEFUN BOXES-IN ()
  (MAPCAN (FUNCTION (LAMBDA (FACT) (COND ((EQ (CADR FACT) ROOM) (LIST (CAR FACT))))))
          WORLD))

;; SURVEY: bind ROOM, then ask BOXES-IN.
(DEFUN SURVEY (ROOM) (BOXES-IN))

(SETQ WORLD '((BOX1 ROOM1) (BOX2 ROOM2) (BOX3 ROOM1)))
(PRINC "boxes in ROOM1: ") (PRIN1 (SURVEY 'ROOM1)) (TERPRI)

;;; ==== a PROG loop with GO
(PROG (I)
      (SETQ I 1)
 LOOP (PRINC "step ") (PRIN1 I) (TERPRI)
      (SETQ I (ADD1 I))
      (COND ((LESSP I 4) (GO LOOP))))
