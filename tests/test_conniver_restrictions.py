"""Restriction tests kept while what they read is unchanged (conniver/restrictions.py), and the
matcher's fast walks (has_vars, is_ground, instantiate) against plain recursive definitions."""

import pytest
from hypothesis import given, strategies as st

from interpreter.conniver.matcher import has_vars, instantiate, is_ground, var_name
from interpreter.lisp.data import Cons, Symbol, from_iter
from interpreter.lisp.printer import to_string


def kept(lisp):
    return lisp.interp.db.env.memo.kept


def test_an_answer_is_kept_and_given_again(lisp):
    lisp("(DEFUN KIND? (X) (HERE (LIST 'KIND X) INITIAL)) (ADD '(KIND A) INITIAL)")
    assert lisp("(HERE '(P (!R ?X KIND?)) (PROGN (ADD '(P A) INITIAL) INITIAL))") == "(P A)"
    assert [k for k in kept(lisp)] == [(Symbol("KIND?"), Symbol("A"))]
    assert lisp("(HERE '(P (!R ?X KIND?)) INITIAL)") == "(P A)"


def test_a_fact_added_or_removed_where_it_read_renews_the_answer(lisp):
    lisp("(DEFUN KIND? (X) (HERE (LIST 'KIND X) INITIAL)) (ADD '(P B) INITIAL)")
    assert lisp("(HERE '(P (!R ?X KIND?)) INITIAL)") == "NIL"
    lisp("(ADD '(KIND B) INITIAL)")
    assert lisp("(HERE '(P (!R ?X KIND?)) INITIAL)") == "(P B)"
    lisp("(REMOVE '(KIND B) INITIAL)")
    assert lisp("(HERE '(P (!R ?X KIND?)) INITIAL)") == "NIL"
    # A new layer in front of the context it read is a change too.
    lisp("(SETQ C (PUSH-CONTEXT INITIAL)) (ADD '(KIND B) C) (SETQ INITIAL C)")
    assert lisp("(HERE '(P (!R ?X KIND?)) INITIAL)") == "(P B)"


def test_a_fact_elsewhere_keeps_the_answer(lisp):
    lisp("(DEFUN KIND? (X) (HERE (LIST 'KIND X) INITIAL)) (ADD '(KIND A) INITIAL) (ADD '(P A) INITIAL)")
    lisp("(HERE '(P (!R ?X KIND?)) INITIAL)")
    entry = kept(lisp)[(Symbol("KIND?"), Symbol("A"))]
    lisp("(ADD '(OTHER A) INITIAL) (ADD '(KIND C) INITIAL)")
    assert lisp("(HERE '(P (!R ?X KIND?)) INITIAL)") == "(P A)"
    assert kept(lisp)[(Symbol("KIND?"), Symbol("A"))] is entry


def test_redefining_the_predicate_or_a_function_it_calls_renews_the_answer(lisp):
    lisp("(DEFUN YES (X) T) (DEFUN OK? (X) (YES X)) (ADD '(P A) INITIAL)")
    assert lisp("(HERE '(P (!R ?X OK?)) INITIAL)") == "(P A)"
    lisp("(DEFUN YES (X) NIL)")
    assert lisp("(HERE '(P (!R ?X OK?)) INITIAL)") == "NIL"
    lisp("(DEFUN OK? (X) T)")
    assert lisp("(HERE '(P (!R ?X OK?)) INITIAL)") == "(P A)"


def test_a_variable_it_reads_changing_renews_the_answer(lisp):
    lisp("(SETQ WANTED 'A) (DEFUN WANTED? (X) (EQ X WANTED)) (ADD '(P A) INITIAL)")
    assert lisp("(HERE '(P (!R ?X WANTED?)) INITIAL)") == "(P A)"
    lisp("(SETQ WANTED 'B)")
    assert lisp("(HERE '(P (!R ?X WANTED?)) INITIAL)") == "NIL"
    # Read inside a quoted pattern: =?W is W's value.
    lisp("(SETQ W 'A) (ADD '(KIND A) INITIAL) (DEFUN W? (X) (HERE '(KIND =?W) INITIAL))")
    assert lisp("(HERE '(P (!R ?X W?)) INITIAL)") == "(P A)"
    lisp("(SETQ W 'Z)")
    assert lisp("(HERE '(P (!R ?X W?)) INITIAL)") == "NIL"


def test_a_predicate_that_does_more_than_read_runs_every_time(lisp):
    lisp("(SETQ N 0) (DEFUN COUNTED? (X) (SETQ N (ADD1 N))) (ADD '(P A) INITIAL)")
    lisp("(HERE '(P (!R ?X COUNTED?)) INITIAL)")
    lisp("(HERE '(P (!R ?X COUNTED?)) INITIAL)")
    assert lisp("N") == "2"
    assert not kept(lisp)
    # A HERE that sets a variable is not kept either: the variable must be set each time.
    lisp("(ADD '(KIND A IS BIG) INITIAL) (DEFUN SIZE? (X) (HERE (LIST 'KIND X 'IS '?S) INITIAL))")
    lisp("(SETQ S NIL) (HERE '(P (!R ?X SIZE?)) INITIAL)")
    assert lisp("S") == "BIG"
    lisp("(SETQ S NIL) (HERE '(P (!R ?X SIZE?)) INITIAL)")
    assert lisp("S") == "BIG"
    assert (Symbol("SIZE?"), Symbol("A")) not in kept(lisp)


def test_a_context_named_by_a_symbol_is_not_kept(lisp):
    lisp("(DEFUN NAMED? (X) (HERE (LIST 'KIND X) 'INITIAL)) (ADD '(KIND A) INITIAL) (ADD '(P A) INITIAL)")
    assert lisp("(HERE '(P (!R ?X NAMED?)) INITIAL)") == "(P A)"
    assert not kept(lisp)


# ---------------------------------------------------------------------------
# The fast walks against plain recursive definitions

ATOMS = st.sampled_from([Symbol(s) for s in ("A", "?", "?X", "=?Y", "=X", "=?", "!R", "?=?Z", "B")]
                        + [1, "S", None])


def lists(children):
    return st.builds(lambda xs, tail: from_iter(xs, tail), st.lists(children, max_size=4),
                     st.sampled_from([None, None, None, Symbol("?T"), Symbol("A")]))


DATA = st.recursive(ATOMS, lists, max_leaves=20)


def ref_atoms(x):
    """Every atom of x (cars and dotted tails) and whether a cons has !R as an element."""
    if type(x) is Cons:
        out = []
        while type(x) is Cons:
            out.extend(ref_atoms(x.car))
            x = x.cdr
        if x is not None:
            out.extend(ref_atoms(x))
        return out
    return [x]


@pytest.mark.slow
@given(DATA)
def test_has_vars_is_some_named_variable(x):
    assert has_vars(x) == any(var_name(a) is not None for a in ref_atoms(x))


@pytest.mark.slow
@given(DATA)
def test_is_ground_is_no_variable_wildcard_or_restriction(x):
    def var_or_wild(a):
        return type(a) is Symbol and (a[:1] == "?" or a[:2] == "=?")
    cars = []
    y, stack = x, [x]
    while stack:
        y = stack.pop()
        while type(y) is Cons:
            cars.append(y.car)
            stack.append(y.car)
            y = y.cdr
    assert is_ground(x) == (not any(var_or_wild(a) for a in ref_atoms(x))
                            and not any(type(c) is Symbol and c == "!R" for c in cars))


def ref_inst(p, b):
    if type(p) is Symbol:
        n = var_name(p)
        return b[n] if n is not None and n in b else p
    if type(p) is not Cons:
        return p
    if type(p.car) is Symbol and p.car == "!R":
        return p  # not generated below
    return Cons(ref_inst(p.car, b), ref_inst(p.cdr, b))


@pytest.mark.slow
@given(DATA.filter(lambda x: "!R" not in to_string(x)),
       st.dictionaries(st.sampled_from([Symbol("X"), Symbol("Y"), Symbol("T"), Symbol("=?Z")]), ATOMS))
def test_instantiate_replaces_each_bound_variable(p, b):
    assert to_string(instantiate(p, b)) == to_string(ref_inst(p, b))
    if not b:
        assert instantiate(p, b) is p


@pytest.mark.slow
@given(DATA, st.dictionaries(st.sampled_from([Symbol("X"), Symbol("Y"), Symbol("T"), Symbol("=?Z")]),
                             st.one_of(ATOMS, DATA)))
def test_ground_key_is_the_key_of_the_instantiated_condition_when_it_is_ground(p, b):
    """The observer's one walk (contexts.ground_key) agrees with instantiate, has_vars and item_key."""
    from interpreter.conniver.contexts import ground_key, item_key
    from interpreter.lisp.errors import LispRuntimeError
    try:
        c = instantiate(p, b)
    except LispRuntimeError:  # a malformed (!R ...): the same error either way
        with pytest.raises(LispRuntimeError):
            ground_key(p, b)
        return
    assert ground_key(p, b) == (None if has_vars(c) else item_key(c))
