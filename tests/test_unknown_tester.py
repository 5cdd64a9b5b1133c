"""The UNKNOWN-TESTER (6.3): the verdicts of the domain's UNKNOWN theorems, asked by the
search and by the session through one UnknownTester."""

import hy  # noqa: F401
import pytest

from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all


def datum(text):
    """One Lisp datum read from text."""
    return read_all(text)[0]


@pytest.fixture(scope="module")
def session():
    """A session with the default domain (the thesis's floor plan), nothing observed."""
    from interpreter.planner.session import Session
    return Session(None)


def test_a_door_never_seen_is_missing_and_observable_from_its_two_rooms(session):
    from interpreter.planner.unknown_tester import MISSING
    t = session.unknown_tester.test(datum("(STATE D4-11 OPEN)"), None, session.initial())
    assert t.verdict is MISSING
    assert to_string(t.result) == "(CONCLUSIVE (R11 R4))"
    u = session.unknown_test(datum("(STATE D4-11 OPEN)"))
    assert u.missing and u.result == t.result
    assert session.known(datum("(STATE D4-11 OPEN)")) == "UNKNOWN"


def test_a_condition_no_unknown_theorem_matches_is_known(session):
    from interpreter.planner.unknown_tester import KNOWN
    t = session.unknown_tester.test(datum("(PUSHABLE R4)"), None, session.initial())
    assert (t.verdict, t.result) == (KNOWN, None)
    u = session.unknown_test(datum("(PUSHABLE R4)"))
    assert not u.missing and u.result is None


def test_a_door_whose_other_state_is_protected_is_a_protection_violation_not_a_missing_fact(session):
    """U-II returns PROTECTED?'s answer: the planner drops the path, the session finds nothing missing."""
    from interpreter.planner.unknown_tester import PROTECTED
    session.protect(datum("(STATE D4-11 OPEN)"), "MAINGOAL")
    try:
        t = session.unknown_tester.test(datum("(STATE D4-11 CLOSED)"), None, session.initial())
        assert t.verdict is PROTECTED
        assert to_string(t.result) == "((STATE D4-11 OPEN) MAINGOAL)"
        u = session.unknown_test(datum("(STATE D4-11 CLOSED)"))
        assert not u.missing and u.verdict is PROTECTED and u.result == t.result
        assert session.known(datum("(STATE D4-11 CLOSED)")) == "FALSE"
    finally:
        session.protected.clear()


def test_the_search_asks_the_sessions_unknown_tester(session):
    from interpreter.planner.hierarchical_planner import Planner
    assert Planner(session).unknown_tester is session.unknown_tester
