"""The primitives, table-driven: (source, the printed value of its last form)."""

import pytest

from conftest import run

LISTS = [
    ("(CAR '(A B))", "A"),
    ("(CAR NIL)", "NIL"),
    ("(CDR '(A B))", "(B)"),
    ("(CDR NIL)", "NIL"),
    ("(CAAR '((A) B))", "A"),
    ("(CADR '(A B C))", "B"),
    ("(CDAR '((A . Z) B))", "Z"),
    ("(CDDR '(A B C))", "(C)"),
    ("(CADDR '(A B C))", "C"),
    ("(CAADR '(A (B) C))", "B"),
    ("(CDDDR '(A B C D))", "(D)"),
    ("(CADDDR '(A B C D))", "D"),
    ("(CDDDDR '(A B C D E))", "(E)"),
    ("(CAAAAR '((((X)))))", "X"),
    ("(CADDAR '((A B C) D))", "C"),
    ("(CADR NIL)", "NIL"),
    ("(CONS 1 2)", "(1 . 2)"),
    ("(CONS 1 NIL)", "(1)"),
    ("(CONS 1 '(2))", "(1 2)"),
    ("(LIST)", "NIL"),
    ("(LIST 1 'A \"s\")", '(1 A "s")'),
    ("(LIST* 1 2 '(3))", "(1 2 3)"),
    ("(APPEND)", "NIL"),
    ("(APPEND '(1) '(2 3) NIL '(4))", "(1 2 3 4)"),
    ("(APPEND '(1) 2)", "(1 . 2)"),
    ("(SETQ X '(3)) (EQ (CDR (APPEND '(1) X)) X)", "T"),
    ("(SETQ A (LIST 1 2) B (LIST 3)) (NCONC A B) A", "(1 2 3)"),
    ("(NCONC NIL (LIST 1) NIL (LIST 2))", "(1 2)"),
    ("(NCONC)", "NIL"),
    ("(REVERSE '(1 2 3))", "(3 2 1)"),
    ("(REVERSE NIL)", "NIL"),
    ("(LENGTH '(A B C))", "3"),
    ("(LENGTH NIL)", "0"),
    ("(NTH 0 '(A B C))", "A"),
    ("(NTH 2 '(A B C))", "C"),
    ("(NTH 5 '(A B C))", "NIL"),
    ("(NTHCDR 1 '(A B C))", "(B C)"),
    ("(NTHCDR 0 '(A))", "(A)"),
    ("(LAST '(1 2 3))", "(3)"),
    ("(LAST NIL)", "NIL"),
    ("(MEMQ 'C '(A B C D))", "(C D)"),
    ("(MEMQ 'Z '(A B))", "NIL"),
    ("(MEMQ 3 '(1 2 3))", "(3)"),
    ("(MEMQ '(A) '((A)))", "NIL"),
    ("(MEMBER '(A) '(B (A) C))", "((A) C)"),
    ("(MEMBER \"s\" '(\"s\"))", '("s")'),
    ("(ASSQ 'B '((A . 1) (B . 2)))", "(B . 2)"),
    ("(ASSQ 'Z '((A . 1)))", "NIL"),
    ("(CDR (ASSQ '?D '((?X . 1) (?D . DOOR1))))", "DOOR1"),
    ("(ASSOC '(K) '(((K) . V)))", "((K) . V)"),
    ("(ASSQ '(K) '(((K) . V)))", "NIL"),
    ("(DELQ 'A (LIST 'A 'B 'A 'C))", "(B C)"),
    ("(DELQ 'A (LIST 'A 'B 'A 'C) 1)", "(B A C)"),
    ("(SETQ L (LIST 'X 'Y)) (DELQ 'Y L) L", "(X)"),
    ("(DELETE '(1) (LIST '(1) 2 '(1)))", "(2)"),
    ("(DELQ '(1) (LIST '(1) 2))", "((1) 2)"),
    ("(SUBST 'NEW 'OLD '(A OLD (OLD B)))", "(A NEW (NEW B))"),
    ("(SUBST 'X '(1 2) '(A (1 2) B))", "(A X B)"),
    ("(SETQ L '(A (B))) (SETQ C (SUBST NIL NIL L)) (LIST (EQUAL C L) (EQ C L))", "(T NIL)"),
    ("(SETQ C (LIST 1 2)) (RPLACA C 'A)", "(A 2)"),
    ("(SETQ C (LIST 1 2)) (RPLACD C 'B) C", "(1 . B)"),
    ("(SETQ L '((A) B)) (SETQ C (COPY L)) (LIST (EQUAL C L) (EQ (CAR C) (CAR L)))", "(T NIL)"),
    ("(COPY 'A)", "A"),
]

PREDICATES = [
    ("(EQ 'A 'A)", "T"),
    ("(EQ 'A 'B)", "NIL"),
    ("(EQ 3 3)", "T"),
    ("(EQ 3 3.0)", "NIL"),
    ("(EQ '(A) '(A))", "NIL"),
    ("(SETQ X '(A)) (EQ X X)", "T"),
    ("(EQ NIL NIL)", "T"),
    ("(EQ NIL '())", "T"),
    ("(EQ 'A \"A\")", "NIL"),
    ("(EQUAL '(A (B 1)) '(A (B 1)))", "T"),
    ("(EQUAL '(A) '(B))", "NIL"),
    ("(EQUAL \"x\" \"x\")", "T"),
    ("(EQUAL 'X \"X\")", "NIL"),
    ("(EQUAL 1 1.0)", "NIL"),
    ("(NULL NIL)", "T"),
    ("(NULL '(A))", "NIL"),
    ("(NULL 0)", "NIL"),
    ("(NOT NIL)", "T"),
    ("(NOT T)", "NIL"),
    ("(ATOM 'A)", "T"),
    ("(ATOM NIL)", "T"),
    ("(ATOM 5)", "T"),
    ("(ATOM '(A))", "NIL"),
    ("(NUMBERP 5)", "T"),
    ("(NUMBERP 1.5)", "T"),
    ("(NUMBERP 'A)", "NIL"),
    ("(SYMBOLP 'A)", "T"),
    ("(SYMBOLP NIL)", "T"),
    ("(SYMBOLP 5)", "NIL"),
    ("(SYMBOLP \"A\")", "NIL"),
    ("(LISTP NIL)", "T"),
    ("(LISTP '(A))", "T"),
    ("(LISTP 'A)", "NIL"),
    ("(STRINGP \"A\")", "T"),
    ("(STRINGP 'A)", "NIL"),
    ("(FIXP 1)", "T"),
    ("(FLOATP 1.0)", "T"),
    ("(SETQ Q 1) (LIST (BOUNDP 'Q) (BOUNDP 'UNSET-VARIABLE))", "(T NIL)"),
]

ARITH = [
    ("(PLUS)", "0"),
    ("(PLUS 1 2 3)", "6"),
    ("(PLUS 1 2.5)", "3.5"),
    ("(+ 1 2)", "3"),
    ("(DIFFERENCE 10 3 2)", "5"),
    ("(DIFFERENCE 4)", "-4"),
    ("(- 10 4)", "6"),
    ("(TIMES)", "1"),
    ("(TIMES 2 3 4)", "24"),
    ("(* 2 3)", "6"),
    ("(QUOTIENT 7 2)", "3"),
    ("(QUOTIENT -7 2)", "-3"),
    ("(QUOTIENT 7 -2)", "-3"),
    ("(QUOTIENT 7.0 2)", "3.5"),
    ("(QUOTIENT 100 5 2)", "10"),
    ("(/ 9 2)", "4"),
    ("(REMAINDER 7 2)", "1"),
    ("(REMAINDER -7 2)", "-1"),
    ("(ADD1 4)", "5"),
    ("(SUB1 4)", "3"),
    ("(1+ 4)", "5"),
    ("(1- 4)", "3"),
    ("(ADD1 1.5)", "2.5"),
    ("(GREATERP 3 2)", "T"),
    ("(GREATERP 2 3)", "NIL"),
    ("(GREATERP 3 2 1)", "T"),
    ("(GREATERP 3 2 2)", "NIL"),
    ("(> 3 2)", "T"),
    ("(LESSP 1 2)", "T"),
    ("(LESSP 2 1)", "NIL"),
    ("(< 1 2 3)", "T"),
    ("(= 2 2)", "T"),
    ("(= 2 3)", "NIL"),
    ("(= 2 2.0)", "T"),
    ("(ZEROP 0)", "T"),
    ("(ZEROP 1)", "NIL"),
    ("(ZEROP 0.0)", "T"),
    ("(MINUSP -1)", "T"),
    ("(MINUSP 0)", "NIL"),
    ("(PLUSP 2)", "T"),
    ("(ODDP 3)", "T"),
    ("(EVENP 3)", "NIL"),
    ("(MAX 1 5 3)", "5"),
    ("(MIN 4 2 8)", "2"),
    ("(MAX 2)", "2"),
    ("(ABS -5)", "5"),
    ("(ABS 5)", "5"),
    ("(MINUS 3)", "-3"),
    ("(FLOAT 2)", "2.0"),
    ("(FIX 2.7)", "2"),
    ("(EXPT 2 10)", "1024"),
]

PLISTS = [
    ("(PUTPROP 'BOX1 'ROOM1 'INROOM)", "ROOM1"),
    ("(PUTPROP 'BOX1 'ROOM1 'INROOM) (GET 'BOX1 'INROOM)", "ROOM1"),
    ("(GET 'BOX1 'COLOR)", "NIL"),
    ("(GET 'NEVER-SEEN 'P)", "NIL"),
    ("(GET 5 'P)", "NIL"),
    ("(PUTPROP 'B 1 'P) (PUTPROP 'B 2 'P) (GET 'B 'P)", "2"),
    ("(PUTPROP 'B 1 'P) (REMPROP 'B 'P)", "T"),
    ("(PUTPROP 'B 1 'P) (REMPROP 'B 'P) (GET 'B 'P)", "NIL"),
    ("(REMPROP 'B 'NOPE)", "NIL"),
    ("(PUTPROP 'B 1 'P) (PUTPROP 'B 2 'Q) (PLIST 'B)", "(P 1 Q 2)"),
    ("(PLIST 'EMPTY)", "NIL"),
    ("(PUTPROP NIL 'V 'P) (GET NIL 'P)", "V"),
    ("(GENSYM)", "G0001"),
    ("(GENSYM) (GENSYM)", "G0002"),
    ("(EQ (GENSYM) (GENSYM))", "NIL"),
    ("(GENSYM 'FOO)", "FOO0001"),
    ("(SET 'A 5) A", "5"),
    ("(SETQ S 'B) (SET S 3) B", "3"),
]

CONTROL = [
    ("(APPLY 'PLUS '(1 2 3))", "6"),
    ("(APPLY (FUNCTION CONS) '(A B))", "(A . B)"),
    ("(APPLY '(LAMBDA (X Y) (LIST Y X)) '(1 2))", "(2 1)"),
    ("(APPLY 'LIST NIL)", "NIL"),
    ("(DEFUN F (X) (ADD1 X)) (APPLY 'F '(1))", "2"),
    ("(FUNCALL 'LIST 1 2)", "(1 2)"),
    ("(FUNCALL 'LIST)", "NIL"),
    ("(EVAL '(PLUS 1 2))", "3"),
    ("(EVAL ''A)", "A"),
    ("(SETQ X 'Y Y 5) (EVAL X)", "5"),
    ("(EVAL (LIST 'CAR ''(A)))", "A"),
    ("(MAPCAR 'ADD1 '(1 2 3))", "(2 3 4)"),
    ("(MAPCAR 'PLUS '(1 2 3) '(10 20))", "(11 22)"),
    ("(MAPCAR 'ADD1 NIL)", "NIL"),
    ("(MAPCAR (FUNCTION LIST) '(A B) '(1 2) '(X Y))", "((A 1 X) (B 2 Y))"),
    ("(SETQ S 0) (MAPC (FUNCTION (LAMBDA (X) (SETQ S (PLUS S X)))) '(1 2 3)) S", "6"),
    ("(MAPC 'ADD1 '(1 2))", "(1 2)"),
    ("(MAPCAN (FUNCTION (LAMBDA (X) (COND ((NUMBERP X) (LIST X))))) '(A 1 B 2))", "(1 2)"),
    ("(MAPCAN (FUNCTION (LAMBDA (X Y) (LIST X Y))) '(A B) '(1 2))", "(A 1 B 2)"),
    ("(MAPLIST 'LENGTH '(A B C))", "(3 2 1)"),
    ("(PROG1 1 2 3)", "1"),
    ("(PROG2 1 2 3)", "2"),
    ("(ERRSET (ERROR \"no\") NIL)", "NIL"),
]

TABLE = [("lists", *c) for c in LISTS] + [("predicates", *c) for c in PREDICATES] + \
    [("arith", *c) for c in ARITH] + [("plists", *c) for c in PLISTS] + [("control", *c) for c in CONTROL]


@pytest.mark.parametrize("theme,source,expected", TABLE, ids=[f"{c[0]}: {c[1][:45]}" for c in TABLE])
def test_primitive(interp, theme, source, expected):
    """Each primitive gives the value MACLISP would."""
    assert run(interp, source) == expected


IO = [
    ("(PRINT 'A)", "\nA ", "A"),
    ("(PRINT \"s\")", '\n"s" ', '"s"'),
    ("(PRIN1 \"s\")", '"s"', '"s"'),
    ("(PRIN1 '(A (QUOTE B)))", "(A (QUOTE B))", "(A (QUOTE B))"),
    ("(PRINC \"s\")", "s", '"s"'),
    ("(PRINC 'AB)", "AB", "AB"),
    ("(TERPRI)", "\n", "NIL"),
    ("(PRINC 1) (TERPRI) (PRINC 2)", "1\n2", "2"),
]


@pytest.mark.parametrize("source,output,value", IO, ids=[c[0] for c in IO])
def test_output(interp, capsys, source, output, value):
    """PRINT, PRIN1, PRINC, TERPRI write to the interpreter's stream (stdout by default)."""
    assert run(interp, source) == value
    assert capsys.readouterr().out == output


def test_output_stream_is_the_interpreters(interp):
    """Setting interp.out redirects Lisp output (tests and the planner capture it)."""
    import io

    interp.out = io.StringIO()
    run(interp, "(PRINC 'HELLO) (TERPRI)")
    assert interp.out.getvalue() == "HELLO\n"


def test_errset_prints_the_error_when_asked(interp):
    """ERRSET with its flag true (the default) prints the message."""
    import io

    interp.out = io.StringIO()
    assert run(interp, "(ERRSET (CAR 'A))") == "NIL"
    assert "CAR of a non-list A" in interp.out.getvalue()
