"""The CONNIVER database's keys of circular, shared, long and deep items (issue 8): an error or a bounded key."""

import pytest

from interpreter.conniver import contexts
from interpreter.conniver.contexts import Layer, item_key
from interpreter.lisp.data import Cons, Symbol, from_iter, lisp_list
from interpreter.lisp.errors import LispRuntimeError
from tests.test_hardening_shared import dag, hang_guard, lisp  # noqa: F401  -- the fixtures are used here


def assert_error_at_form(lisp, call, message):
    """Evaluating call, read at db.lisp:2:3, raises a LispRuntimeError with message, positioned at the form."""
    with pytest.raises(LispRuntimeError) as info:
        lisp.eval_text(f"\n  {call}", "db.lisp")
    err = info.value
    assert message in err.message
    assert (err.pos.file, err.pos.line, err.pos.col) == ("db.lisp", 2, 3)


def test_adding_a_circular_item_is_a_positioned_error(lisp):
    """(ADD X) of a list whose CDR or CAR loops: 'circular list' at the form, not a hang."""
    for loop in ("(RPLACD (CDR X) X)", "(RPLACA (CDR X) X)"):
        lisp.eval_text(f"(SETQ X (LIST 'P 2)) {loop}")
        for op in ("ADD", "REMOVE"):
            assert_error_at_form(lisp, f"({op} X)", "a circular list cannot be a database item")


def test_a_circular_pattern_is_a_positioned_error(lisp):
    """PRESENT, FETCH and GETALL of a pattern whose CDR or CAR loops: 'circular list' at the form, not a hang."""
    lisp.eval_text("(ADD '(P 1 2))")
    for build in ("(SETQ X (LIST 'P 1 2)) (RPLACD (CDDR X) X)", "(SETQ X (LIST 'P '?Y 2)) (RPLACA (CDR X) X)"):
        lisp.eval_text(build)
        for call in ("(PRESENT X)", "(FETCH X)", "(GETALL X PRESENT)"):
            assert_error_at_form(lisp, call, "a circular list cannot be a pattern")


@pytest.mark.slow
def test_a_long_pattern_that_does_not_loop_still_fails_to_match(lisp):
    """Past the cells check_pattern counts before it looks for a loop, a long proper pattern is no error."""
    lisp.eval_text("(ADD '(P 1 2)) (SETQ X (LIST 'P)) (SETQ N 0)"
                   "(PROG () L (COND ((= N 30000) (RETURN N))) (SETQ X (CONS 'P X)) (SETQ N (+ N 1)) (GO L))")
    assert lisp.eval_text("(PRESENT X)") is None
    assert lisp.eval_text("(PRESENT '(P 1 2))") is not None


@pytest.mark.slow
def test_shared_items_are_added_and_removed(lisp):
    """A DAG of 2^40 leaves is a database item like any other: ADD, then REMOVE of an EQUAL copy."""
    present = lisp.eval_text("PRESENT")
    lisp.eval_text("(ADD (LIST 'BIG A))")
    assert present.contains(lisp.eval_text("(LIST 'BIG B)"))
    assert not present.contains(lisp.eval_text("(LIST 'BIG C)"))
    lisp.eval_text("(REMOVE (LIST 'BIG B))")
    assert not present.contains(lisp.eval_text("(LIST 'BIG A)"))


def test_item_keys_of_equal_items_are_equal_on_both_sides_of_the_bounds(monkeypatch):
    """item_key keeps data.equal's meaning for small, long, deep and shared items."""
    monkeypatch.setattr(contexts, "KEY_CELLS", 2000)  # smaller bounds: the same keys, sooner
    monkeypatch.setattr(contexts, "KEY_DEPTH", 100)
    KEY_CELLS, KEY_DEPTH = contexts.KEY_CELLS, contexts.KEY_DEPTH
    def deep(n, leaf):
        x = leaf
        for _ in range(n):
            x = Cons(Symbol("P"), Cons(x, None))
        return x

    cases = [
        (lisp_list(Symbol("P"), "A", 1.0), lisp_list(Symbol("P"), "A", 1.0), lisp_list(Symbol("P"), Symbol("A"), 1)),
        (from_iter(range(KEY_CELLS + 5)), from_iter(range(KEY_CELLS + 5)), from_iter(range(KEY_CELLS + 4))),
        (deep(KEY_DEPTH + 5, 1), deep(KEY_DEPTH + 5, 1), deep(KEY_DEPTH + 5, 2)),
        (lisp_list(Symbol("P"), dag(30)), lisp_list(Symbol("P"), dag(30)), lisp_list(Symbol("P"), dag(30, leaf=2))),
    ]
    for a, same, different in cases:
        assert item_key(a) == item_key(same) and hash(item_key(a)) == hash(item_key(same))
        assert item_key(a) != item_key(different)
        layer = Layer(present=[a])
        assert layer.mentions(same) and not layer.mentions(different)
    assert type(item_key(cases[1][0])).__name__ == "_SharedKey"  # the bounds were passed
    # An ordinary item's key is the plain tuple it always was.
    assert item_key(lisp_list(Symbol("AT"), Symbol("BOX1"), lisp_list(1, "S"))) == \
        (Symbol("AT"), Symbol("BOX1"), (1, item_key("S")))
