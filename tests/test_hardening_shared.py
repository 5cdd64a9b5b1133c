"""Lists that share their parts or loop (issue 8): EQUAL, the database's keys and printing stay bounded.

n rounds of (SETQ A (LIST A A)) make a list of 2n cells that is 2^n leaves as a
tree: anything that walks it as a tree takes exponential time.  A walk that never
ends fails the test through the hang guard (SIGALRM), not through a timing assertion.
"""

import io
import signal

import pytest

from interpreter.lisp import data
from interpreter.lisp.data import Cons, Symbol, equal, equal_shared, from_iter, lisp_list
from interpreter.lisp.errors import HairryError, LispRuntimeError
from interpreter.conniver import Interpreter
from interpreter.lisp.repl import Repl

T = Symbol("T")
HANG_GUARD_SECONDS = 120


class Hung(BaseException):
    """A walk that did not end; a BaseException, so that no `except Exception` turns it into a Lisp error."""


@pytest.fixture(autouse=True)
def hang_guard():
    """Turn a walk that would never end into a failure."""
    def hung(signum, frame):
        raise Hung(f"no answer within {HANG_GUARD_SECONDS} s: an exponential or endless walk")

    old = signal.signal(signal.SIGALRM, hung)
    signal.alarm(HANG_GUARD_SECONDS)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)


def dag(n, leaf=1):
    """n rounds of (SETQ A (LIST A A)) from (LIST leaf)."""
    a = lisp_list(leaf)
    for _ in range(n):
        a = lisp_list(a, a)
    return a


def circular(*items):
    """A list of `items` whose last CDR points back to its first cell."""
    x = from_iter(items)
    last = x
    while last.cdr is not None:
        last = last.cdr
    last.cdr = x
    return x


BUILD = ("(SETQ A (LIST 1)) (SETQ B (LIST 1)) (SETQ C (LIST 1)) (SETQ N 0)"
         "(PROG () L (COND ((= N 40) (RETURN N)))"
         "  (SETQ A (LIST A A)) (SETQ B (LIST B B)) (SETQ C (LIST C (COND ((= N 39) (LIST 2)) (T C))))"
         "  (SETQ N (1+ N)) (GO L))")


@pytest.fixture
def lisp():
    """A Lisp world holding A and B, equal DAGs of 2^40 leaves, and C, differing at its last leaf."""
    interp = Interpreter(max_input=20_000)
    interp.eval_text(BUILD)
    return interp


# ============================================================ EQUAL


def test_equal_on_lists_sharing_their_parts():
    """Two DAGs built apart compare EQUAL, and one differing at its last leaf does not."""
    assert equal(dag(40), dag(40))
    assert not equal(dag(40), dag(40, leaf=2))
    other = lisp_list(dag(39), lisp_list(dag(38), dag(38, leaf=2)))  # differs at the last leaf
    assert not equal(dag(40), other)
    assert Cons(1, dag(40)) == Cons(1, dag(40))  # Cons.__eq__ is data.equal


def test_equal_answers_do_not_change_past_the_bound(monkeypatch):
    """Past EQUAL_CELLS, equal_shared gives the plain walk's answers, symbols and strings apart."""
    monkeypatch.setattr(data, "EQUAL_CELLS", 1000)  # a smaller bound: the same walks, sooner
    EQUAL_CELLS = data.EQUAL_CELLS
    def long(last):
        return from_iter([Symbol("X"), "X", 1, 1.0, lisp_list(2)] * (EQUAL_CELLS // 4) + [last])

    assert equal(long(Symbol("X")), long(Symbol("X")))
    assert equal(long(lisp_list(1.0, "S")), long(lisp_list(1.0, "S")))
    for a, b in ((Symbol("X"), "X"), (1, 1.0), (lisp_list(1), lisp_list(2)), (lisp_list(1), 1), (Cons(1, 2), Cons(1, 3))):
        assert not equal(long(a), long(b)) and not equal(long(b), long(a))
    small = [(lisp_list(1, "A"), lisp_list(1, Symbol("A"))), (lisp_list(1.0), lisp_list(1)),
             (Cons(1, 2), Cons(1, 2)), (lisp_list(lisp_list()), lisp_list(None))]
    for a, b in small:
        assert equal(a, b) == equal_shared(a, b)


def test_equal_of_circular_lists_is_an_error_not_a_hang():
    """Two distinct loops: data.equal says so (once past its bound) instead of walking for ever."""
    with pytest.raises(LispRuntimeError, match="EQUAL of a circular list"):
        equal(circular(1, 2, 3), circular(1, 2, 3))
    inner_a, inner_b = lisp_list(1), lisp_list(1)
    inner_a.car, inner_b.car = inner_a, inner_b  # loops through the CAR
    with pytest.raises(LispRuntimeError, match="circular list"):
        equal(inner_a, inner_b)
    loop = circular(1, 2)
    assert equal(loop, loop) and equal(Cons(0, loop), Cons(0, loop))  # the same loop: EQ tails


@pytest.mark.slow
def test_equal_of_very_deep_lists():
    """Lists nested 100,000 deep compare without a RecursionError."""
    def deep(n):
        x = Symbol("A")
        for _ in range(n):
            x = Cons(x, None)
        return x

    assert equal(deep(100_000), deep(100_000))
    assert not equal(deep(100_000), deep(99_999))


@pytest.mark.slow
def test_lisp_equal_member_and_assoc_on_shared_lists(lisp):
    """From Lisp: EQUAL, MEMBER, ASSOC of DAGs answer, and a loop is still refused."""
    assert lisp.eval_text("(EQUAL A B)") == T
    assert lisp.eval_text("(EQUAL A C)") is None
    assert lisp.eval_text("(EQUAL (LIST 0 A 1) (LIST 0 B 1))") == T
    assert lisp.eval_text("(NULL (MEMBER B (LIST C A)))") is None
    assert lisp.eval_text("(CDR (ASSOC B (LIST (CONS C 1) (CONS A 2))))") == 2
    assert lisp.eval_text("(EQUAL (LIST A A A A A A A A) (LIST B B B B B B B C))") is None
    lisp.eval_text("(SETQ L (LIST 1 2)) (RPLACD (CDR L) L) (SETQ M (LIST 1 2)) (RPLACD (CDR M) M)")
    for source in ("(EQUAL L M)", "(EQUAL (LIST A L) (LIST B M))"):
        with pytest.raises(HairryError, match="circular list"):
            lisp.eval_text(source)


def test_the_bare_repl_on_shared_lists(capsys):
    """`hairry lisp`: EQUAL of DAGs answers; printing one stops at the input limit; the REPL goes on."""
    source = BUILD + "\n(EQUAL A B)\n(EQUAL A C)\n(PRIN1 A)\nA\n(PLUS 1 2)\n"
    assert Repl(Interpreter(max_input=20_000), stdin=io.StringIO(source)).run() == 0
    captured = capsys.readouterr()
    shown = captured.out + captured.err
    assert "\nT\nNIL\n" in captured.out
    assert "PRIN1: the printed form is longer than 20000 characters" in shown
    assert "... [the printed value is longer than 20000 characters]\n3\n" in captured.out


# ============================================================ printing


@pytest.mark.slow
def test_printing_a_shared_list_stops_at_once_past_a_large_limit():
    """Past 64K characters the printer counts what is left once per cell: 2^60 leaves never start printing."""
    from interpreter.lisp.printer import printed_within
    from interpreter.lisp.printer import to_string

    assert printed_within(dag(60), 10**9) is None
    assert printed_within(dag(3), 10**9) == to_string(dag(3)) == "((((1) (1)) ((1) (1))) (((1) (1)) ((1) (1))))"
    text = to_string(dag(16))  # 2^16 leaves: past the first count, and within the limit
    assert len(text) > 1 << 16 and printed_within(dag(16), len(text)) == text
    assert printed_within(dag(16), len(text) - 1) is None
    # A list that loops somewhere is printed up to the limit, #<CIRCULAR> where it loops.
    looped = lisp_list(dag(17), circular(1, 2))
    assert printed_within(looped, 200_000) is None
    assert printed_within(lisp_list(dag(15), circular(1, 2)), 10**6).endswith(" (1 2 . #<CIRCULAR>))")
