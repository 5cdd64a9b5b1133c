"""A restriction's kept answer is what calling its predicate gives at that moment (conniver/restrictions.py).

Each test asks `(HERE '(IS (!R ?X PRED)) LOOK)` of a context LOOK holding only (IS datum), so the
HERE answers the datum exactly when (PRED datum) is true, and compares it with the direct call
after each change to what PRED reads.
"""

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from interpreter.conniver import Interpreter
from interpreter.lisp.printer import to_string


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


# ---------------------------------------------------------------------------
# Random programs: lookups mixed with every kind of change

SETUP = """
(SETQ L1 (LIST 'A 'B)) (SETQ L2 (LIST 'C)) (SETQ V 'A) (SETQ CTX (PUSH-CONTEXT INITIAL))
(SETQ PAT (LIST 'KIND '=?V)) (SETQ F1 (LIST 'KIND 'B)) (ADD F1 INITIAL) (ADD '(KIND A) CTX)
(SETQ POSS (GETALL '(KIND ?Q) INITIAL)) (SETQ H '(LAMBDA (X) T))
(DEFUN K () '(A))
(DEFUN G (X) T)
(DEFUN P-MEMQ (X) (MEMQ X L1))
(DEFUN P-KIND (X) (HERE (LIST 'KIND X) CTX))
(DEFUN P-CALL (X) (AND (G X) (NOT (NULL X))))
(DEFUN P-VAR (X) (OR (EQ X V) (HERE '(KIND =?V) INITIAL)))
(DEFUN P-OWN (X) (HERE '(KIND =?X) CTX))
(DEFUN P-QUOTED (X) (MEMBER X (K)))
(DEFUN P-PROP (X) (GET X 'COLOR))
(DEFUN P-PAT (X) (HERE PAT INITIAL))
(DEFUN P-IDENTITY (X) (EQ X (CAR L1)))
(DEFUN P-NESTED (X) (HERE '(KIND (!R ?Y (LAMBDA (Z) (MEMQ Z L1)))) INITIAL))
(DEFUN P-INNER (X) (HERE '(KIND (!R ?Y P-MEMQ)) CTX))
(DEFUN P-PRESENT (X) (HERE (LIST 'KIND X)))
(DEFUN P-POSS (X) (CDR POSS))
(DEFUN P-HELD (X) (H X))
(DEFUN P-COND (X) (COND ((EQ X 'A) (G X)) ((ASSQ X (LIST (CONS 'B V))) (MEMQ X L1)) (T (P-KIND X))))
"""

PREDICATES = ["P-MEMQ", "P-KIND", "P-CALL", "P-VAR", "P-OWN", "P-QUOTED", "P-PROP", "P-PAT", "P-IDENTITY",
              "P-NESTED", "P-INNER", "P-PRESENT", "P-POSS", "P-HELD", "P-COND"]
DATA = ["'A", "'B", "'C", "'=?V", "7", "L1", "L2", "(CAR L1)", "(LIST 'A)"]
ATOM = st.sampled_from(["A", "B", "C"])
BODIES = ["T", "NIL", "(EQ X V)", "(MEMQ X L1)", "(HERE (LIST 'KIND X) INITIAL)", "(MEMBER X (K))",
          "(EQ X '{a})", "(P-KIND X)"]
CHANGES = st.one_of(
    ATOM.map(lambda a: f"(SETQ L1 (LIST '{a} 'C))"),
    ATOM.map(lambda a: f"(SETQ L1 (NCONC L1 (LIST '{a})))"),
    ATOM.map(lambda a: f"(IF L1 (RPLACA L1 '{a}))"),
    ATOM.map(lambda a: f"(IF L1 (RPLACD L1 (LIST '{a})))"),
    st.just("(IF L1 (RPLACD L1 NIL))"),
    ATOM.map(lambda a: f"(SETQ L1 (DELQ '{a} L1))"),
    ATOM.map(lambda a: f"(DELETE '{a} L1)"),
    ATOM.map(lambda a: f"(MAPCAN (FUNCTION IDENTITY) (LIST L1 (LIST '{a})))"),
    ATOM.map(lambda a: f"(RPLACA L2 '{a})"),
    ATOM.map(lambda a: f"(NCONC (K) (LIST '{a}))"),
    ATOM.map(lambda a: f"(RPLACA (CDR F1) '{a})"),
    ATOM.map(lambda a: f"(PUTPROP '{a} T 'COLOR)"),
    ATOM.map(lambda a: f"(REMPROP '{a} 'COLOR)"),
    ATOM.map(lambda a: f"(DEFPROP {a} T COLOR)"),
    st.tuples(st.sampled_from(BODIES), ATOM).map(lambda ba: f"(DEFUN G (X) {ba[0].format(a=ba[1])})"),
    ATOM.map(lambda a: f"(SETQ V '{a})"),
    ATOM.map(lambda a: f"(SET 'V '{a})"),
    st.tuples(ATOM, st.sampled_from(["INITIAL", "CTX"]), st.sampled_from(["ADD", "REMOVE"])).map(
        lambda t: f"({t[2]} (LIST 'KIND '{t[0]}) {t[1]})"),
    st.just("(SETQ CTX (PUSH-CONTEXT CTX))"),
    st.just("(IF (GREATERP (CONTEXT-LAYERS CTX) 1) (SETQ CTX (POP-CONTEXT CTX)))"),
    st.just("(INSERT-LAYER CTX 0)"),
    st.sampled_from(["(SETQ PRESENT CTX)", "(SETQ PRESENT INITIAL)"]),
    ATOM.map(lambda a: f"(SETQ PAT (LIST 'KIND '{a}))"),
    st.just("(SETQ PAT (LIST 'KIND '=?V))"),
    st.just("(TRY-NEXT POSS)"),
    st.just("(SETQ POSS (GETALL '(KIND ?Q) INITIAL))"),
    st.sampled_from(["(SETQ H '(LAMBDA (X) T))", "(SETQ H '(LAMBDA (X) NIL))"]),
)


@pytest.mark.slow
@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(PREDICATES), min_size=1, max_size=3, unique=True),
       st.lists(st.sampled_from(DATA), min_size=1, max_size=2, unique=True),
       st.lists(CHANGES, max_size=25))
def test_every_lookup_agrees_with_a_direct_call_whatever_changed_before(preds, data, changes):
    """Each of a few predicates on each of a few data, asked before the first change and after each."""
    w = World()
    w(SETUP)
    for change in [None] + changes:
        if change is not None:
            w(change)
        for pred in preds:
            for datum in data:
                w.agree(pred, datum)
