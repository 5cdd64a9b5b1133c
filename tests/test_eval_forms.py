"""The special forms, table-driven: (source, the printed value of its last form)."""

import pytest

from conftest import run

CASES = [
    # self-evaluating data
    ("NIL", "NIL"),
    ("T", "T"),
    ("42", "42"),
    ("-3.5", "-3.5"),
    ('"hi"', '"hi"'),
    ("()", "NIL"),
    # QUOTE and FUNCTION
    ("(QUOTE (A B))", "(A B)"),
    ("'(A . B)", "(A . B)"),
    ("''A", "(QUOTE A)"),
    ("(FUNCTION CAR)", "CAR"),
    ("(FUNCALL (FUNCTION (LAMBDA (X) (CONS X X))) 1)", "(1 . 1)"),
    ("(DEFUN TWICE (X) (TIMES 2 X)) (FUNCTION TWICE)", "TWICE"),
    # SETQ with several pairs, returning the last value
    ("(SETQ A 1 B (ADD1 A)) (LIST A B)", "(1 2)"),
    ("(SETQ A 5)", "5"),
    ("(SETQ)", "NIL"),
    # COND
    ("(COND ((EQ 1 2) 'NO) ((EQ 1 1) 'YES))", "YES"),
    ("(COND ((EQ 1 2) 'NO))", "NIL"),
    ("(COND ((MEMQ 'B '(A B C))))", "(B C)"),
    ("(COND (T 1 2 3))", "3"),
    ("(COND)", "NIL"),
    # AND / OR
    ("(AND)", "T"),
    ("(AND 1 2 3)", "3"),
    ("(AND 1 NIL (CAR 5))", "NIL"),
    ("(OR)", "NIL"),
    ("(OR NIL 2 (CAR 5))", "2"),
    ("(OR NIL NIL)", "NIL"),
    # IF / WHEN / UNLESS
    ("(IF T 1 2)", "1"),
    ("(IF NIL 1 2 3)", "3"),
    ("(IF NIL 1)", "NIL"),
    ("(WHEN 0 'A 'B)", "B"),
    ("(WHEN NIL 'A)", "NIL"),
    ("(UNLESS NIL 'A)", "A"),
    ("(UNLESS T 'A)", "NIL"),
    # PROGN
    ("(PROGN 1 2 3)", "3"),
    ("(PROGN)", "NIL"),
    # PROG, GO, RETURN
    ("(PROG (I S) (SETQ I 0 S 0) L (COND ((= I 5) (RETURN S))) (SETQ S (PLUS S I) I (ADD1 I)) (GO L))", "10"),
    ("(PROG () 1 2)", "NIL"),
    ("(PROG (X) (RETURN X))", "NIL"),
    ("(PROG () (RETURN))", "NIL"),
    ("(PROG (X) (SETQ X 1) (GO 10) (SETQ X 2) 10 (RETURN X))", "1"),
    ("(SETQ X 'OUTER) (PROG (X) (SETQ X 'INNER)) X", "OUTER"),
    ("(PROG () (PROG () (RETURN 1)) (RETURN 2))", "2"),
    # a GO from an inner PROG to an outer PROG's tag
    ("(PROG (N) (SETQ N 0) TOP (SETQ N (ADD1 N)) (PROG () (COND ((LESSP N 3) (GO TOP)))) (RETURN N))", "3"),
    ("(PROG (X) (SETQ X (PROG () (RETURN 7))) (RETURN (LIST X)))", "(7)"),
    # new-style DO, parallel stepping
    ("(DO ((I 0 (ADD1 I)) (ACC NIL (CONS I ACC))) ((= I 3) ACC))", "(2 1 0)"),
    ("(DO ((A 1 B) (B 2 A) (N 0 (ADD1 N))) ((= N 3) (LIST A B)))", "(2 1)"),
    ("(DO ((I 0 (ADD1 I))) ((= I 3)))", "NIL"),
    ("(DO ((I 0 (ADD1 I))) ((= I 100) 'END) (COND ((= I 4) (RETURN I))))", "4"),
    ("(DO ((X 5)) (T X))", "5"),
    ("(SETQ N 0) (DO () ((= N 4) N) (SETQ N (ADD1 N)))", "4"),
    ("(SETQ C 0) (DO ((I 0 (ADD1 I))) NIL (SETQ C (ADD1 C))) C", "1"),
    ("(SETQ I 'OUT) (DO ((I 0 (ADD1 I))) ((= I 2))) I", "OUT"),
    ("(DO ((I 0 (ADD1 I)) (S 0)) ((= I 3) S) (SETQ S (PLUS S I)))", "3"),
    # DO body is PROG-like: tags and GO
    ("(DO ((I 0 (ADD1 I)) (S NIL)) ((= I 3) S) (COND ((= I 1) (GO SKIP))) (SETQ S (CONS I S)) SKIP)", "(2 0)"),
    # old-style MACLISP DO
    ("(SETQ S NIL) (DO I 0 (ADD1 I) (= I 3) (SETQ S (CONS I S))) S", "(2 1 0)"),
    ("(DO I 0 (ADD1 I) (= I 10) (COND ((= I 6) (RETURN (TIMES I I)))))", "36"),
    ("(DO I 0 (ADD1 I) (= I 3))", "NIL"),
    # LET / LET*
    ("(LET ((A 1) (B 2)) (LIST A B))", "(1 2)"),
    ("(SETQ A 10) (LET ((A 1) (B A)) B)", "10"),
    ("(SETQ A 10) (LET* ((A 1) (B A)) B)", "1"),
    ("(LET (A (B)) (LIST A B))", "(NIL NIL)"),
    ("(SETQ A 10) (LET ((A 1)) A) A", "10"),
    ("(LET () 5)", "5"),
    # LAMBDA
    ("((LAMBDA (X Y) (LIST Y X)) 1 2)", "(2 1)"),
    ("(FUNCALL (LAMBDA (X) (ADD1 X)) 1)", "2"),
    ("(MAPCAR '(LAMBDA (X) (TIMES X X)) '(1 2 3))", "(1 4 9)"),
    ("((LAMBDA () 'NONE))", "NONE"),
    # DEFUN, lambda lists
    ("(DEFUN SQ (X) (TIMES X X))", "SQ"),
    ("(DEFUN SQ (X) (TIMES X X)) (SQ 7)", "49"),
    ("(DEFUN F () 'NO-ARGS) (F)", "NO-ARGS"),
    ("(DEFUN F NIL 'NO-ARGS) (F)", "NO-ARGS"),
    ("(DEFUN F (A &OPTIONAL B (C 3)) (LIST A B C)) (LIST (F 1) (F 1 2) (F 1 2 4))", "((1 NIL 3) (1 2 3) (1 2 4))"),
    ("(DEFUN F (A &OPTIONAL (B (ADD1 A))) B) (F 1)", "2"),
    ("(DEFUN F (A &REST R) (LIST A R)) (LIST (F 1) (F 1 2 3))", "((1 NIL) (1 (2 3)))"),
    ("(DEFUN F (&OPTIONAL A &REST R) (LIST A R)) (F)", "(NIL NIL)"),
    ("(DEFUN FACT (N) (COND ((ZEROP N) 1) (T (TIMES N (FACT (SUB1 N)))))) (FACT 20)", "2432902008176640000"),
    ("(DEFUN F (X) 1 2 X) (F 3)", "3"),
    # FEXPR: the argument forms, unevaluated, as one list
    ("(DEFUN QLIST FEXPR (L) L) (QLIST A (B C) 3)", "(A (B C) 3)"),
    ("(DEFUN FIRST-VALUE FEXPR (L) (EVAL (CAR L))) (SETQ Z 9) (FIRST-VALUE Z IGNORED)", "9"),
    ("(DEFUN QLIST FEXPR (L) L) (APPLY 'QLIST '(1 2))", "(1 2)"),
    # MACRO: the whole form in, an expansion out
    ("(DEFUN MY-INC MACRO (FORM) (LIST 'SETQ (CADR FORM) (LIST 'ADD1 (CADR FORM)))) (SETQ K 1) (MY-INC K) K", "2"),
    ("(DEFUN F EXPR (X) (ADD1 X)) (F 1)", "2"),
    # DEFPROP, COMMENT, ERRSET
    ("(DEFPROP BOX1 ROOM1 INROOM) (GET 'BOX1 'INROOM)", "ROOM1"),
    ("(COMMENT THIS IS (IGNORED))", "COMMENT"),
    ("(ERRSET (CAR '(A)))", "(A)"),
    ("(ERRSET (CAR 'A) NIL)", "NIL"),
    # a symbol's value used as its function (MACLISP)
    ("(SETQ FN (FUNCTION (LAMBDA (X) (LIST X)))) (FN 1)", "(1)"),
    # pattern variables: ?X and =?X read X
    ("(SETQ X 'BOX1) (LIST ?X =?X)", "(BOX1 BOX1)"),
]


@pytest.mark.parametrize("source,expected", CASES, ids=[c[0][:50] for c in CASES])
def test_special_form(interp, source, expected):
    """Each special form gives the value MACLISP would."""
    assert run(interp, source) == expected
