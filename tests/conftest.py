"""Shared fixtures: a fresh Lisp world per test (bare, or with the CONNIVER layer) and a helper that evaluates source text."""

import sys

import pytest

from interpreter.conniver import Interpreter
from interpreter.lisp.evaluator import Interpreter as LispInterpreter
from interpreter.lisp.printer import to_string


@pytest.fixture(scope="session")
def interpreter_recursion_limit():
    """The Python recursion limit an Interpreter with the default depth limit sets."""
    Interpreter()
    return sys.getrecursionlimit()


@pytest.fixture(autouse=True)
def python_recursion_limit(interpreter_recursion_limit):
    """Before each test, Python's recursion limit exactly what an Interpreter with the default depth sets."""
    # A Hypothesis test lowers the limit while it runs and warns when, on leaving, the
    # limit is neither that nor the one it found: an Interpreter made inside it sets
    # this one, so it must be the one found.  Some tests leave a lower limit behind,
    # and some (a deeper depth limit) a higher one, so it is set before every test.
    if sys.getrecursionlimit() != interpreter_recursion_limit:
        sys.setrecursionlimit(interpreter_recursion_limit)


@pytest.fixture
def interp():
    """A bare Lisp world (no CONNIVER layer), so these tests exercise only the evaluator."""
    return LispInterpreter()


@pytest.fixture
def lisp():
    """A Lisp world with the CONNIVER layer: lisp(text) evaluates text and prints its last value; lisp.interp is the world."""
    world = Interpreter()

    def evaluate(text, file="test.lisp"):
        return to_string(world.eval_text(text, file))
    evaluate.interp = world
    return evaluate


def run(interp, source: str, file: str = "test.lisp") -> str:
    """Evaluate every form of `source`; return the last value as PRIN1 prints it."""
    return to_string(interp.eval_text(source, file))


def error_of(interp, source: str, file: str = "test.lisp"):
    """Evaluate `source`, which must fail; return the error."""
    from interpreter.lisp.errors import HairryError

    with pytest.raises(HairryError) as info:
        interp.eval_text(source, file)
    return info.value
