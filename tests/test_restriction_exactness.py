"""A restriction's kept answer is what calling its predicate gives at that moment (conniver/restrictions.py).

Each test asks `(HERE '(IS (!R ?X PRED)) LOOK)` of a context LOOK holding only (IS datum), so the
HERE answers the datum exactly when (PRED datum) is true, and compares it with the direct call
after each change to what PRED reads.
"""

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from interpreter.evaluator import Interpreter
from interpreter.printer import to_string


class World:
    """A CONNIVER world with a context LOOK for the restriction lookups."""

    def __init__(self):
        self.interp = Interpreter()
        self("(SETQ LOOK (PUSH-CONTEXT INITIAL))")

    def __call__(self, text):
        return to_string(self.interp.eval_text(text, "test.lisp"))

    def agree(self, pred, datum):
        """Assert HERE with (!R ?X pred) on `datum` (a form) says what (pred datum) says; return it."""
        self(f"(ADD (LIST 'IS {datum}) LOOK)")
        try:
            kept = self(f"(HERE '(IS (!R ?X {pred})) LOOK)") != "NIL"
            direct = self(f"({pred} {datum})") != "NIL"
            again = self(f"(HERE '(IS (!R ?X {pred})) LOOK)") != "NIL"
        finally:
            self(f"(REMOVE (LIST 'IS {datum}) LOOK)")
        assert (kept, again) == (direct, direct), f"({pred} {datum}): direct {direct}, by HERE {kept}, {again}"
        return direct


@pytest.fixture
def w():
    return World()


# ---------------------------------------------------------------------------
# Lists changed in place

@pytest.mark.parametrize("change, before, after", [
    ("(NCONC GOOD (LIST 'B))", False, True),
    ("(RPLACA GOOD 'B)", False, True),
    ("(RPLACD GOOD (LIST 'B))", False, True),
    ("(MAPCAN (FUNCTION IDENTITY) (LIST GOOD (LIST 'B)))", False, True),   # MAPCAN joins with NCONC
])
def test_a_list_changed_in_place_renews_the_answer(w, change, before, after):
    w("(SETQ GOOD (LIST 'A)) (DEFUN GOOD? (X) (MEMQ X GOOD))")
    assert w.agree("GOOD?", "'B") is before
    w(change)
    assert w.agree("GOOD?", "'B") is after


def test_delete_from_inside_a_list_renews_the_answer(w):
    w("(SETQ GOOD (LIST 'A 'B)) (DEFUN GOOD? (X) (MEMQ X GOOD))")
    assert w.agree("GOOD?", "'B")
    w("(DELETE 'B GOOD)")
    assert not w.agree("GOOD?", "'B")
    w("(SETQ GOOD (LIST 'A 'B 'C))")
    assert w.agree("GOOD?", "'C")
    w("(DELQ 'C GOOD)")
    assert not w.agree("GOOD?", "'C")


def test_a_quoted_list_in_a_body_changed_in_place_renews_the_answer(w):
    w("(DEFUN NAMES () '(A)) (DEFUN NAMED? (X) (MEMQ X (NAMES)))")
    assert not w.agree("NAMED?", "'B")
    w("(NCONC (NAMES) (LIST 'B))")
    assert w.agree("NAMED?", "'B")


def test_a_possibilities_list_taken_by_try_next_renews_the_answer(w):
    w("(ADD '(KIND A) INITIAL) (SETQ POSS (GETALL '(KIND ?K) INITIAL))"
      "(DEFUN LEFT? (X) (CDR POSS))")
    assert w.agree("LEFT?", "'A")
    w("(TRY-NEXT POSS)")
    assert not w.agree("LEFT?", "'A")


def test_a_fact_changed_in_place_after_it_was_added_renews_the_answer(w):
    w("(SETQ F (LIST 'KIND 'A)) (ADD F INITIAL) (DEFUN KIND? (X) (HERE (LIST 'KIND X) INITIAL))")
    assert w.agree("KIND?", "'A")
    w("(RPLACA (CDR F) 'B)")
    w.agree("KIND?", "'A")


def test_a_list_datum_is_tested_by_identity_not_by_its_printed_form(w):
    # EQ tells two equal lists apart, so an answer for one is no answer for the other.
    w("(SETQ L (LIST 'A)) (DEFUN IS-L? (X) (EQ X L))")
    assert not w.agree("IS-L?", "(LIST 'A)")
    assert w.agree("IS-L?", "L")


# ---------------------------------------------------------------------------
# Properties

def test_a_property_changed_renews_the_answer(w):
    w("(DEFUN RED? (X) (EQ (GET X 'COLOR) 'RED))")
    assert not w.agree("RED?", "'A")
    w("(PUTPROP 'A 'RED 'COLOR)")
    assert w.agree("RED?", "'A")
    w("(REMPROP 'A 'COLOR)")
    assert not w.agree("RED?", "'A")
    w("(DEFPROP A RED COLOR)")
    assert w.agree("RED?", "'A")


# ---------------------------------------------------------------------------
# Functions redefined

def test_a_callee_redefined_to_read_a_variable_has_that_variable_watched(w):
    w("(DEFUN G (X) T) (DEFUN OK? (X) (G X))")
    assert w.agree("OK?", "'A")
    w("(SETQ FLAG T) (DEFUN G (X) FLAG)")
    assert w.agree("OK?", "'A")
    w("(SETQ FLAG NIL)")
    assert not w.agree("OK?", "'A")


def test_a_callee_redefined_to_read_a_list_has_that_list_watched(w):
    w("(SETQ GOOD (LIST 'A)) (DEFUN G (X) NIL) (DEFUN OK? (X) (G X))")
    assert not w.agree("OK?", "'A")
    w("(DEFUN G (X) (MEMQ X GOOD))")
    assert w.agree("OK?", "'A")
    w("(SETQ GOOD (LIST 'B))")
    assert not w.agree("OK?", "'A")


def test_a_function_held_as_a_value_is_called_every_time(w):
    w("(SETQ H '(LAMBDA (X) T)) (DEFUN OK? (X) (H X))")
    assert w.agree("OK?", "'A")
    w("(SETQ H '(LAMBDA (X) NIL))")
    assert not w.agree("OK?", "'A")


# ---------------------------------------------------------------------------
# What a HERE inside the predicate reads

def test_the_variables_of_a_pattern_held_in_a_variable_are_watched(w):
    w("(ADD '(KIND A) INITIAL) (SETQ V 'A) (SETQ PAT '(KIND =?V)) (DEFUN V? (X) (HERE PAT INITIAL))")
    assert w.agree("V?", "'Z")
    w("(SETQ V 'B)")
    assert not w.agree("V?", "'Z")


def test_a_datum_that_is_a_pattern_variable_reads_that_variable(w):
    w("(ADD '(KIND A) INITIAL) (SETQ V 'A) (DEFUN KIND? (X) (HERE (LIST 'KIND X) INITIAL))")
    assert w.agree("KIND?", "'=?V")
    w("(SETQ V 'B)")
    assert not w.agree("KIND?", "'=?V")


def test_a_restriction_inside_the_predicates_pattern_is_tested_every_time(w):
    w("(ADD '(KIND A) INITIAL) (SETQ FLAG NIL)"
      "(DEFUN ANY? (X) (HERE '(KIND (!R ?Y (LAMBDA (Z) FLAG))) INITIAL))")
    assert not w.agree("ANY?", "'Q")
    w("(SETQ FLAG T)")
    assert w.agree("ANY?", "'Q")
    w("(SETQ FLAG NIL) (DEFUN INNER? (Z) FLAG) (DEFUN ANY? (X) (HERE '(KIND (!R ?Y INNER?)) INITIAL))")
    assert not w.agree("ANY?", "'Q")
    w("(DEFUN INNER? (Z) T)")
    assert w.agree("ANY?", "'Q")
