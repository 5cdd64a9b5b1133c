"""Compiled code (interpreter/lisp/compiler.py) does what eval's walk of the same forms does.

Each form runs as the body of a function, so that it is compiled; the same form runs in a
world with compiling off, where every form is walked by eval each time.  The two must give
the same value or the same error (message and position), print the same output and take
the same number of steps.
"""

import io

import pytest
from fuzzing import fuzz, time_limit
from hypothesis import given
from hypothesis import strategies as st
from test_fuzz_eval import MAX_DEPTH, MAX_STEPS, forms

from interpreter.conniver import Interpreter
from interpreter.lisp.errors import HairryError
from interpreter.lisp.printer import to_string

pytestmark = pytest.mark.filterwarnings("ignore:The recursion limit will not be reset")


def world(compiling: bool) -> Interpreter:
    """A Lisp world with small limits, compiling on or off, X Y Z bound to lists."""
    interp = Interpreter(max_depth=MAX_DEPTH, max_steps=MAX_STEPS)
    interp.compiling = compiling
    interp.out = io.StringIO()
    interp.eval_text("(SETQ X (LIST 1 2 3)) (SETQ Y (LIST 'A (CONS 'B 'C) \"S\")) (SETQ Z (LIST X Y 3.5))")
    return interp


def run(interp: Interpreter, text: str):
    """Evaluate text inside one outer evaluation; (value or error, output, steps taken)."""
    interp.depth, interp.steps = 1, 0  # one evaluation in progress: its steps are not reset
    try:
        with time_limit():
            outcome = to_string(interp.eval_text(text, "compiled.lisp"))
    except HairryError as err:
        outcome = (type(err).__name__, err.message, err.pos)
    steps = interp.steps
    interp.depth, interp.steps = 0, 0
    interp.prog_tags.clear()
    interp.go_tags.clear()
    out = interp.out.getvalue()
    interp.out = io.StringIO()
    return outcome, out, steps


def both(text: str):
    """What `text` gives with compiling on and with it off."""
    return run(world(True), text), run(world(False), text)


def same(text: str) -> None:
    """Compiled and walked evaluation of text agree."""
    compiled, walked = both(text)
    assert compiled == walked, text


@pytest.mark.slow
@fuzz(300)
@given(st.lists(forms, min_size=1, max_size=3))
def test_random_bodies_compiled_and_walked_agree(bodies):
    """Random forms as a function's body, called twice (compiled on the first call): the same outcome, output and steps."""
    on, off = world(True), world(False)
    for body in bodies:
        text = f"(DEFUN H () {to_string(body)}) (LIST (ERRSET (H) NIL) (ERRSET (H) NIL))"
        assert run(on, text) == run(off, text), text


@pytest.mark.parametrize("text", [
    # the common shapes: calls of builtins and of Lisp functions, quoted and computed arguments
    "(DEFUN F (A B) (LIST A 'Q (CAR B) 3 \"S\" NIL)) (F 1 (LIST 2 3))",
    "(DEFUN F (N) (COND ((ZEROP N) 'DONE) (T (F (SUB1 N))))) (F 30)",
    "(DEFUN F (L) (PROG (N) (SETQ N 0) A (COND ((NULL L) (RETURN N))) (SETQ N (ADD1 N) L (CDR L)) (GO A))) (F X)",
    "(DEFUN F (A) (AND A (OR (MEMQ 2 A) 'NO) (IF (CDR A) 'MANY 'ONE 'X)) ) (F X)",
    "(DEFUN F (A) (WHEN A 1 2 'W) ) (DEFUN G (A) (UNLESS A 1 B)) (LIST (F X) (G X))",
    "(DEFUN F () (PROGN 1 2 Z)) (F)",
    # errors inside compiled code: the message names the innermost form, the position is its own
    "(DEFUN F (A) (CAR (CDR (CAR A)))) (F X)",
    "(DEFUN F () (LIST 1 UNDEFINED-VARIABLE)) (F)",
    "(DEFUN F () (NO-SUCH-FUNCTION 1)) (F)",
    "(DEFUN F () (CAR 1 2)) (F)",
    "(DEFUN F () (PROG () (GO NOWHERE))) (F)",
    "(DEFUN F () (SETQ T 1)) (F)",
    "(DEFUN F () (COND (X . 1) 2)) (F)",
    "(DEFUN F () (IF X)) (F)",
    # RETURN in tail position (handed up without an exception) and elsewhere (raised)
    "(DEFUN F (A) (PROG () (COND ((NULL A) (RETURN 'EMPTY)) (T (AND A (RETURN (CAR A))))) 'NOT-HERE)) (LIST (F NIL) (F X))",
    "(DEFUN F () (PROG (Y) (SETQ Y (RETURN 1)) (RETURN 2))) (F)",
    "(DEFUN F () (PROG () (OR NIL (IF NIL 1 (WHEN T (PROGN (RETURN 'W))))))) (F)",
    "(DEFUN F () (PROG () (PROG () (RETURN 'INNER)) (RETURN 'OUTER))) (F)",
    "(DEFUN F () (PROG () (ERRSET (RETURN 'IN-ERRSET)) (RETURN 'AFTER))) (F)",
    "(DEFUN F () (DO ((I 0 (ADD1 I))) ((> I 5) 'END) (COND ((= I 3) (RETURN I))))) (F)",
    "(DEFUN F () (PROG () (RETURN 1 2))) (F)",
    "(DEFUN F () (RETURN 1)) (F)",
    "(DEFUN F () (PROG () (RETURN))) (F)",
    # the limits
    "(DEFUN F (N) (F (ADD1 N))) (F 0)",
    "(DEFUN F () (PROG () A 1 B (GO A))) (F)",
    "(DEFUN F () (PROG () A (COND (T 1 2 3)) (GO A))) (F)",
])
def test_compiled_and_walked_agree(text):
    """Hand-picked forms: compiled and walked, the same outcome, output and steps."""
    same(text)


@pytest.mark.parametrize("text", [
    # a function redefined while code that calls it is compiled
    "(DEFUN G () 1) (DEFUN F () (G)) (F) (DEFUN G () 2) (F)",
    # RETURN redefined while a PROG that returns by it is compiled
    "(DEFUN F () (PROG () (RETURN 1) 2)) (SETQ A (F)) (DEFUN RETURN (V) (LIST 'MINE V)) (LIST A (F))",
    # a function defined under the name of a special form that compiled code uses
    "(DEFUN F () (WHEN T 1)) (F) (DEFUN WHEN (A B) (LIST 'MINE A B)) (F)",
    # a macro replacing a function that compiled code calls
    "(DEFUN G () 1) (DEFUN F () (G)) (F) (DEFUN G MACRO (L) ''EXPANDED) (F)",
    # the code of a running function changed in place: the next evaluation sees the change
    "(SETQ C (LIST 'LAMBDA NIL (LIST 'QUOTE 'OLD))) (FUNCALL C) (RPLACA (CDR (CADDR C)) 'NEW) (FUNCALL C)",
    "(SETQ C (LIST 'LAMBDA NIL (LIST 'LIST 1 2 3))) (FUNCALL C) (DELQ 2 (CADDR C)) (FUNCALL C)",
    "(SETQ C (LIST 'LAMBDA NIL (LIST 'LIST 1))) (FUNCALL C) (NCONC (CADDR C) (LIST 9)) (FUNCALL C)",
    "(SETQ B (LIST 'PROG NIL (LIST 'RETURN 1))) (SETQ C (LIST 'LAMBDA NIL B)) (FUNCALL C)"
    " (RPLACA (CDR (CADDR B)) 2) (FUNCALL C)",
])
def test_changed_definitions_and_code(text):
    """After a definition or an in-place change of compiled code, compiled and walked still agree."""
    compiled, walked = both(text)
    assert compiled == walked
    assert compiled[0] != to_string(None)


def test_a_called_body_is_compiled():
    """A function called once runs compiled closures, not eval's walk (what the tests above compare)."""
    from functools import partial

    interp = world(True)
    interp.eval_text("(DEFUN F (A) (COND ((CAR A) (LIST A)))) (F X)")
    code = interp.functions["F"].code
    assert len(code) == 1 and not isinstance(code[0], partial)
    walked = world(False)
    walked.eval_text("(DEFUN F (A) (COND ((CAR A) (LIST A)))) (F X)")
    assert isinstance(walked.functions["F"].code[0], partial)
