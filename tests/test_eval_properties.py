"""Properties of the evaluator checked on generated data (hypothesis)."""

from hypothesis import given, settings, strategies as st

from interpreter.lisp.data import from_iter, to_pylist
from interpreter.lisp.evaluator import Interpreter

ints = st.integers(min_value=-10**6, max_value=10**6)
INTERP = Interpreter()


@settings(max_examples=60, deadline=None)
@given(st.lists(ints, max_size=8))
def test_arithmetic_agrees_with_python(xs):
    """PLUS and TIMES over any integers; QUOTIENT truncates toward zero."""
    INTERP.setq("L", from_iter(xs))
    assert INTERP.eval_text("(APPLY 'PLUS L)") == sum(xs)
    product = 1
    for x in xs:
        product *= x
    assert INTERP.eval_text("(APPLY 'TIMES L)") == product


@settings(max_examples=60, deadline=None)
@given(ints, ints.filter(lambda n: n != 0))
def test_quotient_truncates(a, b):
    """(QUOTIENT a b) * b + (REMAINDER a b) = a, with |remainder| < |b|."""
    INTERP.setq("A", a)
    INTERP.setq("B", b)
    q, r = INTERP.eval_text("(LIST (QUOTIENT A B) (REMAINDER A B))")
    assert q * b + r == a and abs(r) < abs(b) and (r == 0 or (r > 0) == (a > 0))


@settings(max_examples=60, deadline=None)
@given(st.lists(ints, max_size=10), st.lists(ints, max_size=10))
def test_list_functions_agree_with_python(xs, ys):
    """REVERSE, APPEND, LENGTH, NTH and MAPCAR behave like their Python counterparts."""
    INTERP.setq("X", from_iter(xs))
    INTERP.setq("Y", from_iter(ys))
    assert to_pylist(INTERP.eval_text("(REVERSE X)")) == xs[::-1]
    assert to_pylist(INTERP.eval_text("(APPEND X Y)")) == xs + ys
    assert INTERP.eval_text("(LENGTH X)") == len(xs)
    assert to_pylist(INTERP.eval_text("(MAPCAR 'ADD1 X)")) == [x + 1 for x in xs]
    assert to_pylist(INTERP.eval_text("(MAPCAR 'PLUS X Y)")) == [a + b for a, b in zip(xs, ys)]
    if xs:
        assert INTERP.eval_text("(NTH (SUB1 (LENGTH X)) X)") == xs[-1]


@settings(max_examples=40, deadline=None)
@given(st.lists(st.sampled_from(["A", "B", "C"]), max_size=10), st.sampled_from(["A", "B", "C"]))
def test_delq_and_memq(names, target):
    """DELQ removes exactly the EQ elements; MEMQ finds the first."""
    from interpreter.lisp.data import Symbol

    INTERP.setq("L", from_iter(Symbol(n) for n in names))
    INTERP.setq("K", Symbol(target))
    memq = INTERP.eval_text("(MEMQ K L)")
    assert to_pylist(memq) == (names[names.index(target):] if target in names else [])
    assert to_pylist(INTERP.eval_text("(DELQ K (COPY L))")) == [n for n in names if n != target]
