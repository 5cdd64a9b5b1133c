"""Run-time errors: (source, a substring of the message, the line:col it points at)."""

import pytest

from conftest import error_of
from interpreter.lisp.errors import LispRuntimeError, LispThrow

ERRORS = [
    ("(CAR X)", "unbound variable X in (CAR X)", "1:6"),
    ("(SETQ A 1)\n  (LIST A\n     UNSET)", "unbound variable UNSET in (LIST A UNSET)", "3:6"),
    ("(FROB 1)", "undefined function FROB in (FROB 1)", "1:1"),
    ("(LIST 1\n (FROB 1))", "undefined function FROB", "2:2"),
    ("(CAR 1 2)", "CAR takes 1 argument, given 2 in (CAR 1 2)", "1:1"),
    ("(CONS 1)", "CONS takes 2 arguments, given 1", "1:1"),
    ("(TERPRI 1)", "TERPRI takes 0 arguments, given 1", "1:1"),
    ("(DELQ 1)", "DELQ takes 2 or 3 arguments, given 1", "1:1"),
    ("(MAPCAR 'ADD1)", "MAPCAR takes at least 2 arguments, given 1", "1:1"),
    ("(DEFUN F (X Y) X) (F 1)", "F takes 2 arguments, given 1 in (F 1)", "1:19"),
    ("(DEFUN F (X &OPTIONAL Y) X) (F 1 2 3)", "F takes 1 or 2 arguments, given 3", "1:29"),
    ("(QUOTE)", "QUOTE takes 1 argument, given 0", "1:1"),
    ("(CAR 'A)", "CAR of a non-list A in (CAR (QUOTE A))", "1:1"),
    ("(CDR 5)", "CDR of a non-list 5", "1:1"),
    ("(CADR '(A . B))", "CADR (CAR) of a non-list B", "1:1"),
    ("(PLUS 1 'A)", "PLUS of a non-number A in (PLUS 1 (QUOTE A))", "1:1"),
    ("(GREATERP 'A 1)", "GREATERP of a non-number A", "1:1"),
    ("(ADD1 NIL)", "ADD1 of a non-number NIL", "1:1"),
    ("(QUOTIENT 1 0)", "division by zero", "1:1"),
    ("(LENGTH 'A)", "LENGTH needs a list", "1:1"),
    ("(RPLACA NIL 1)", "RPLACA of a non-cons NIL", "1:1"),
    ("(PROG () (GO NOWHERE))", "GO to a missing tag NOWHERE in (GO NOWHERE)", "1:10"),
    ("(GO X)", "GO to a missing tag X", "1:1"),
    ("(RETURN 1)", "RETURN outside PROG in (RETURN 1)", "1:1"),
    ("(DEFUN F () (RETURN 1))\n(F)", "RETURN outside PROG in (RETURN 1)", "1:13"),
    ("(SETQ 1 2)", "SETQ's variable must be a symbol", "1:1"),
    ("(SETQ A)", "SETQ has no value for A", "1:1"),
    ("(SETQ T 1)", "must be a symbol, not T", "1:1"),
    ("(SET NIL 1)", "SET needs a symbol, not NIL", "1:1"),
    ("(COND (NIL) X)", "bad COND clause X", "1:1"),
    ("(5 1)", "not a function: 5", "1:1"),
    ("(APPLY 'NO-SUCH-FN NIL)", "undefined function NO-SUCH-FN", "1:1"),
    ("(APPLY 'COND NIL)", "cannot apply the special form COND", "1:1"),
    ("(FUNCALL 5)", "not a function: 5", "1:1"),
    ("(DEFUN 5 (X) X)", "DEFUN needs a symbol", "1:1"),
    ("(DEFUN F (X 5) X)", "bad parameter 5", "1:1"),
    ("(LOAD \"x.py\")", "LOAD only loads .lisp files", "1:1"),
    ("(LOAD \"does-not-exist.lisp\")", "LOAD cannot open 'does-not-exist.lisp'", "1:1"),
    ("(PUTPROP 5 1 'P)", "PUTPROP on a non-symbol 5", "1:1"),
    ("(DEFUN DEEP (N) (ADD1 (DEEP N))) (DEEP 1)", "evaluation too deep (limit 10000)", "1:23"),
]


@pytest.mark.slow
@pytest.mark.parametrize("source,message,where", ERRORS, ids=[e[1][:50] for e in ERRORS])
def test_runtime_error(interp, source, message, where):
    """The error names the form and points at the innermost positioned form."""
    err = error_of(interp, source)
    assert isinstance(err, LispRuntimeError)
    assert message in err.message
    assert f"{err.pos.line}:{err.pos.col}" == where
    assert err.pos.file == "test.lisp"


def test_format_shows_file_line_source_and_caret(interp):
    """format() gives file:line:col, the message, the source line and a caret."""
    err = error_of(interp, "(SETQ A 1)\n(LIST A (CAR A))")
    text = err.format(interp.sources)
    assert text == (
        "test.lisp:2:9: CAR of a non-list 1 in (CAR A)\n"
        "  (LIST A (CAR A))\n"
        "          ^"
    )


def test_error_primitive_raises_lisp_throw_with_irritant(interp):
    """(ERROR msg irritant) is a LispThrow: the message, then the printed irritant."""
    err = error_of(interp, '(ERROR "no door between" \'(R1 R2))')
    assert isinstance(err, LispThrow)
    assert err.message == "no door between (R1 R2)"
    assert err.irritant is not None
    assert (err.pos.line, err.pos.col) == (1, 1)


def test_error_with_symbol_message(interp):
    """A symbol message prints as itself."""
    assert error_of(interp, "(ERROR 'BAD-GOAL)").message == "BAD-GOAL"


def test_depth_limit_is_configurable(interp):
    """max_depth sets the limit; hitting it is a LispRuntimeError, never RecursionError."""
    interp.max_depth = 50
    err = error_of(interp, "(DEFUN DEEP (N) (ADD1 (DEEP N))) (DEEP 1)")
    assert "evaluation too deep (limit 50)" in err.message
    interp.max_depth = 10000
    assert interp.eval_text("(DEFUN D2 (N) (COND ((ZEROP N) 0) (T (ADD1 (D2 (SUB1 N)))))) (D2 2000)") == 2000


@pytest.mark.slow
def test_depth_limit_through_funcall_and_mapcar(interp):
    """Recursion through primitives (FUNCALL, MAPCAR) also hits the Lisp limit."""
    err = error_of(interp, "(DEFUN R (X) (MAPCAR 'R (LIST (FUNCALL 'R X)))) (R 1)")
    assert "evaluation too deep" in err.message


def test_python_exception_in_primitive_becomes_lisp_error(interp):
    """A primitive's unexpected Python exception is a LispRuntimeError naming the form."""

    def broken(interp_, x):
        return {}[x]

    interp.defprimitive("BROKEN", broken, nargs=(1, 1))
    err = error_of(interp, "(LIST (BROKEN 'K))")
    assert isinstance(err, LispRuntimeError)
    assert "internal error in BROKEN: KeyError" in err.message
    assert "(BROKEN (QUOTE K))" in err.message
    assert (err.pos.line, err.pos.col) == (1, 7)


def test_bindings_restored_after_error(interp):
    """An error unwinds dynamic bindings (shallow binding's save stack)."""
    interp.eval_text("(SETQ X 'GLOBAL) (DEFUN F (X) (CAR X))")
    error_of(interp, "(F 5)")
    error_of(interp, "(PROG (X) (SETQ X 1) (CAR X))")
    error_of(interp, "(LET ((X 2)) (CAR X))")
    error_of(interp, "(DO ((X 3 X)) (NIL) (CAR X))")
    assert interp.lookup("X") == "GLOBAL"
    assert interp.depth == 0 and interp.prog_tags == []


def test_error_inside_generated_code_takes_enclosing_position(interp):
    """Code built at run time has no position: the innermost positioned form is used."""
    err = error_of(interp, "(PROGN\n  (EVAL (LIST 'CAR 5)))")
    assert "CAR of a non-list 5 in (CAR 5)" in err.message
    assert (err.pos.line, err.pos.col) == (2, 3)
