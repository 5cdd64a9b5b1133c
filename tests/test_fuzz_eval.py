"""Property tests of the evaluator (hypothesis): random well-formed forms never crash it.

The forms are built from the interpreter's own function table (every builtin and
CONNIVER primitive), its special forms, constants, variables bound to lists, and
quoted function names for APPLY / FUNCALL / MAPCAR.  Each example evaluates a few
forms in a fresh Lisp world and must give a value or a HairryError: never a Python
exception, never a GO / RETURN signal escaping, never a hang (small depth and step
limits stop loops and runaway recursion; a time limit catches anything they miss).
Values must print, and the evaluator's state must be back at rest after each form.

CI runs a short derandomized version; the longer run (docs/reliability.md):

    HAIRRY_FUZZ_EXAMPLES=10000 .venv/bin/python -m pytest -q tests/test_fuzz_eval.py
"""

import io

import pytest
from fuzzing import fuzz, time_limit
from hypothesis import given
from hypothesis import strategies as st

from interpreter.lisp.data import Symbol, from_iter
from interpreter.lisp.errors import HairryError
from interpreter.conniver import Interpreter
from interpreter.lisp.printer import pretty, to_string

# Fuzzing: left out of the quick loop (pytest -m "not slow"), run in full by .ci/run.
# Hypothesis lowers Python's recursion limit around each example; an Interpreter raises
# it to fit its max_depth, which hypothesis then reports.  That is intended here.
pytestmark = [pytest.mark.slow, pytest.mark.filterwarnings("ignore:The recursion limit will not be reset")]

MAX_STEPS = 20_000
MAX_DEPTH = 300


# ============================================================ the forms

_TABLE = Interpreter()
FUNCTIONS = sorted(str(name) for name in _TABLE.functions)
SPECIALS = sorted(str(name) for name in _TABLE.specials)
VARIABLES = ["X", "Y", "Z", "PRESENT", "INITIAL"]
USER_FUNCTIONS = ["F", "G"]
TAGS = ["A", "B"]


def S(name: str) -> Symbol:
    """A symbol."""
    return Symbol(name)


def lisp(*items):
    """A Lisp list of the items."""
    return from_iter(items)


def quoted(x):
    """(QUOTE x)."""
    return lisp(S("QUOTE"), x)


small_data = st.recursive(
    st.one_of(st.none(), st.integers(-3, 40), st.sampled_from([S("A"), S("B"), S("?X"), S("T"), S("IF-NEEDED")])),
    lambda kids: st.lists(kids, max_size=4).map(from_iter),
    max_leaves=8,
)

constants = st.one_of(
    st.none(),
    st.just(S("T")),
    st.integers(-5, 100),
    st.sampled_from([0, -1, 2 ** 70, 99999, 100001, 1.5, -0.0, 1e308, 0.5]),
    st.floats(allow_nan=False, allow_infinity=False, width=32),
    st.text(max_size=6),
    st.sampled_from(["x.lisp", "/etc/passwd", "../x.lisp", "PRESENT", ""]),
    small_data.map(quoted),
    st.sampled_from(FUNCTIONS + USER_FUNCTIONS).map(lambda n: quoted(S(n))),
)

variables = st.sampled_from(VARIABLES).map(S)


def compound(kids):
    """A call of a builtin, or one of the special forms, on smaller forms."""
    body = st.lists(kids, min_size=1, max_size=3)
    var = st.sampled_from(["X", "Y", "Z", "W"]).map(S)
    return st.one_of(
        # (FN arg ...): any builtin, with any number of arguments (wrong arities included)
        st.tuples(st.sampled_from(FUNCTIONS + USER_FUNCTIONS), st.lists(kids, max_size=4)).map(
            lambda p: from_iter([S(p[0])] + p[1])),
        st.tuples(var, kids).map(lambda p: lisp(S("SETQ"), *p)),
        st.tuples(var, kids, body).map(lambda p: lisp(S("LET"), lisp(lisp(p[0], p[1])), *p[2])),
        st.lists(st.lists(kids, min_size=1, max_size=3).map(from_iter), max_size=3).map(
            lambda cs: from_iter([S("COND")] + cs)),
        st.tuples(st.sampled_from(["AND", "OR", "PROGN", "ERRSET", "WHEN", "UNLESS"]), body).map(
            lambda p: from_iter([S(p[0])] + p[1])),
        st.tuples(kids, kids, kids).map(lambda p: lisp(S("IF"), *p)),
        # loops: PROG with tags and GOs, DO with steps; endless ones meet the step limit
        st.lists(st.one_of(kids, st.sampled_from(TAGS).map(S),
                           st.sampled_from(TAGS).map(lambda t: lisp(S("GO"), S(t))),
                           kids.map(lambda k: lisp(S("RETURN"), k))), max_size=5).map(
            lambda stmts: from_iter([S("PROG"), lisp(S("X"))] + stmts)),
        st.tuples(var, kids, kids, kids, body).map(
            lambda p: lisp(S("DO"), lisp(lisp(p[0], p[1], p[2])), lisp(p[3]), *p[4])),
        st.tuples(kids, body).map(lambda p: from_iter([S("DO"), None, lisp(p[0])] + p[1])),
        # functions: definitions (maybe recursive), lambdas, FUNCTION
        st.tuples(st.sampled_from(USER_FUNCTIONS), st.sampled_from([None, lisp(S("X")), lisp(S("X"), S("Y"))]),
                  body).map(lambda p: from_iter([S("DEFUN"), S(p[0]), p[1]] + p[2])),
        st.tuples(st.sampled_from(["FEXPR", "MACRO"]), st.sampled_from(USER_FUNCTIONS), body).map(
            lambda p: from_iter([S("DEFUN"), S(p[1]), S(p[0]), lisp(S("L"))] + p[2])),
        body.map(lambda b: from_iter([S("LAMBDA"), lisp(S("X"))] + b)),
        body.map(lambda b: lisp(S("FUNCTION"), from_iter([S("LAMBDA"), lisp(S("X"))] + b))),
        st.tuples(kids, st.lists(kids, max_size=3)).map(
            lambda p: from_iter([from_iter([S("LAMBDA"), lisp(S("X"))] + [p[0]])] + p[1])),
        kids.map(lambda k: lisp(S("EVAL"), quoted(k))),
        st.sampled_from(SPECIALS).map(lambda n: lisp(S(n))),  # every special form, bare
    )


forms = st.recursive(st.one_of(constants, variables), compound, max_leaves=12)


def fresh_world() -> Interpreter:
    """A whole Lisp world with small limits, its output captured, X Y Z bound to lists."""
    interp = Interpreter(max_depth=MAX_DEPTH, max_steps=MAX_STEPS)
    interp.out = io.StringIO()
    interp.eval_text("(SETQ X (LIST 1 2 3)) (SETQ Y (LIST 'A (CONS 'B 'C) \"S\")) (SETQ Z (LIST X Y 3.5))")
    return interp


def evaluate(interp: Interpreter, form):
    """Evaluate one form as the REPL does; return its value or the HairryError."""
    try:
        with time_limit():
            return interp.eval_text(to_string(form), "fuzz.lisp")
    except HairryError as err:
        return err


def check_at_rest(interp: Interpreter) -> None:
    """After a top-level form, nothing of the evaluation is left over."""
    assert interp.depth == 0
    assert interp.steps == 0
    assert interp.prog_tags == [] and interp.go_tags == []
    assert interp.load_dirs == [] and interp.loading == []


# Python exceptions turned into Lisp errors are still bugs of a primitive: the message says so.
INTERNAL = "internal error"


@fuzz(400)
@given(st.lists(forms, min_size=1, max_size=4))
def test_random_forms_give_a_value_or_a_lisp_error(sequence):
    """Each form: a value that prints, or a HairryError that formats; the evaluator at rest after it."""
    interp = fresh_world()
    for form in sequence:
        result = evaluate(interp, form)
        check_at_rest(interp)
        if isinstance(result, HairryError):
            text = result.format(interp.sources)
            assert isinstance(text, str) and result.message
            assert INTERNAL not in result.message, (to_string(form), result.message)
        else:
            with time_limit():
                to_string(result)
                pretty(result)


@fuzz(150)
@given(st.sampled_from(FUNCTIONS), st.lists(st.one_of(constants, variables), max_size=4))
def test_every_builtin_on_random_arguments(name, args):
    """Each primitive called on random (evaluated) arguments, directly and through APPLY."""
    interp = fresh_world()
    for form in (from_iter([S(name)] + args), lisp(S("APPLY"), quoted(S(name)), from_iter([S("LIST")] + args))):
        result = evaluate(interp, form)
        check_at_rest(interp)
        if isinstance(result, HairryError):
            assert INTERNAL not in result.message, (to_string(form), result.message)
        else:
            to_string(result)


def test_the_generator_reaches_every_builtin():
    """The function table is the source of the names (a new primitive is fuzzed without a change here)."""
    assert {"CAR", "APPEND", "EVAL", "APPLY", "LOAD", "ADD", "FETCH", "TRY-NEXT", "CGEN"} <= set(FUNCTIONS + SPECIALS)
    assert len(FUNCTIONS) > 100


def test_known_hard_cases():
    """Forms the fuzzer found troublesome once: each is a Lisp error or a value now."""
    interp = fresh_world()
    cases = [
        "(PROG () (PROG ((X (GO B))) B))",
        "(DO ((W 0 (GO A))) (NIL) A)",
        "(SETQ W (LIST 1)) (RPLACD W W) (LENGTH W)",
        "(EVAL (LIST* 'PROGN 1 (RPLACD (LIST 2) W)))",
        "(DO () (NIL))",
        "(PROG (X) (SETQ X 2) A (SETQ X (TIMES X X)) (GO A))",
        "(EXPT (EXPT 9 99999) 99999)",
        "(PLUS (EXPT 2 2000) 1.5)",
        "(DEFUN F MACRO (L) (LET ((C (LIST 'PROGN))) (RPLACD C C) C)) (F)",
    ]
    for source in cases:
        try:
            with time_limit():
                interp.eval_text(source, "fuzz.lisp")
        except HairryError as err:
            assert INTERNAL not in err.message, (source, err.message)
        check_at_rest(interp)
