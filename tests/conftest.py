"""Shared fixtures: a fresh Lisp world per test and a helper that evaluates source text."""

import pytest

from interpreter.evaluator import Interpreter
from interpreter.printer import to_string


@pytest.fixture(scope="session", autouse=True)
def python_recursion_limit():
    """Raise Python's recursion limit as every Interpreter does, once before any test runs."""
    # Raised inside a Hypothesis test instead, it is not put back, and Hypothesis warns.
    Interpreter()
    yield


@pytest.fixture
def interp():
    """A bare Lisp world (no CONNIVER layer), so these tests exercise only the evaluator."""
    return Interpreter(install_conniver=False)


def run(interp, source: str, file: str = "test.lisp") -> str:
    """Evaluate every form of `source`; return the last value as PRIN1 prints it."""
    return to_string(interp.eval_text(source, file))


def error_of(interp, source: str, file: str = "test.lisp"):
    """Evaluate `source`, which must fail; return the error."""
    from interpreter.errors import HairryError

    with pytest.raises(HairryError) as info:
        interp.eval_text(source, file)
    return info.value
