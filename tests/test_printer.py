"""Tests of the Lisp printer (interpreter/lisp/printer.py): PRIN1, PRINC, pretty."""

import glob
from thesis_paths import FIGURES_DIR, THESIS_DIR
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from interpreter.lisp.data import T, Cons, Symbol, equal, from_iter, lisp_list, sym
from interpreter.lisp.printer import pretty, to_display, to_string
from interpreter.lisp.reader import read_all

THESIS = str(THESIS_DIR)
FIGURES = str(FIGURES_DIR)

# ---------------------------------------------------------------------------
# to_string (PRIN1): (datum, printed form)
# ---------------------------------------------------------------------------

PRINTS = [
    (None, "NIL"),
    (T, "T"),
    (sym("state"), "STATE"),
    (lisp_list(sym("STATE"), sym("D4-11"), sym("OPEN")), "(STATE D4-11 OPEN)"),
    (lisp_list(sym("QUOTE"), sym("X")), "(QUOTE X)"),
    (4, "4"),
    (-3, "-3"),
    (0, "0"),
    (1.5, "1.5"),
    (2.0, "2.0"),
    (-0.5, "-0.5"),
    (1e16, "1e+16"),
    (1e-05, "1e-05"),
    ("abc", '"abc"'),
    ('a"b', '"a\\"b"'),
    ("a\\b", '"a\\\\b"'),
    ("", '""'),
    (Cons(sym("A"), sym("B")), "(A . B)"),
    (Cons(sym("A"), Cons(sym("B"), sym("C"))), "(A B . C)"),
    (Cons(1, 2.5), "(1 . 2.5)"),
    (Cons(sym("A"), "s"), '(A . "s")'),
    (lisp_list(None, lisp_list(), T), "(NIL NIL T)"),
    (lisp_list(lisp_list(sym("A")), lisp_list(sym("B"), lisp_list(sym("C")))), "((A) (B (C)))"),
    # symbols that need |...| to read back as themselves
    (Symbol("foo"), "|foo|"),
    (Symbol("A B"), "|A B|"),
    (Symbol("A(B"), "|A(B|"),
    (Symbol("4"), "|4|"),
    (Symbol("4."), "|4.|"),
    (Symbol("1.5"), "|1.5|"),
    (Symbol("1E3"), "|1E3|"),
    (Symbol("NIL"), "|NIL|"),
    (Symbol("."), "|.|"),
    (Symbol(""), "||"),
    (Symbol("A|B"), "|A\\|B|"),
    (Symbol("A\\B|"), r"|A\\B\||"),
    (Symbol("A;B"), "|A;B|"),
    (Symbol("'A"), "|'A|"),
    (Symbol('"'), '|"|'),
    (Symbol("ß"), "|ß|"),
    # symbols that read back as themselves print bare
    (Symbol("1+"), "1+"),
    (Symbol("-"), "-"),
    (Symbol("?"), "?"),
    (Symbol("=?X"), "=?X"),
    (Symbol("!="), "!="),
    (Symbol("D4-7"), "D4-7"),
    (Symbol("#"), "#"),
    (Symbol(".."), ".."),
]


@pytest.mark.parametrize("datum, printed", PRINTS)
def test_to_string(datum, printed):
    """PRIN1 prints each datum as given."""
    assert to_string(datum) == printed


@pytest.mark.parametrize("datum, printed", PRINTS)
def test_to_string_reads_back_equal(datum, printed):
    """Whatever PRIN1 prints reads back EQUAL."""
    (back,) = read_all(printed)
    assert equal(back, datum)


DISPLAYS = [
    ("abc", "abc"),
    ('a"b', 'a"b'),
    (lisp_list("x y", sym("Z")), "(x y Z)"),
    (Symbol("foo bar"), "foo bar"),
    (lisp_list(Symbol("a b")), "(a b)"),
    (None, "NIL"),
    (4, "4"),
    (1.5, "1.5"),
    (Cons(sym("A"), "b"), "(A . b)"),
]


@pytest.mark.parametrize("datum, printed", DISPLAYS)
def test_to_display(datum, printed):
    """PRINC prints strings unquoted and symbols without escapes."""
    assert to_display(datum) == printed


# ---------------------------------------------------------------------------
# Round trips: read -> print -> read
# ---------------------------------------------------------------------------

ROUND_TRIPS = [
    "(STATE D4-11 OPEN)",
    "(A . B)",
    "(A B . C)",
    "((A . B) (C . D) . E)",
    "(QUOTE X)",
    "(4 4.5 -3 0.25 \"str\" NIL T)",
    "(|lower| |with space| |4| ? =?X !R)",
    "(\"esc \\\" and \\\\\")",
    "(ADD (QUOTE (IF-NEEDED TO-AR (AT HAIRRY-REASONER ?X ?Y) ((?RX)))) (QUOTE TO))",
]


@pytest.mark.parametrize("text", ROUND_TRIPS)
def test_print_of_read_is_fixed_point(text):
    """Printed forms of read data print the same after reading again."""
    (datum,) = read_all(text)
    printed = to_string(datum)
    assert printed == text
    (again,) = read_all(printed)
    assert equal(again, datum)


@pytest.mark.parametrize("path", sorted(glob.glob(f"{FIGURES}/*.lisp")) + [f"{THESIS}/appendix-1.lisp"])
def test_thesis_files_round_trip(path):
    """The thesis's figures and Appendix I print and read back EQUAL."""
    for datum in read_all(open(path).read()):
        assert equal(read_all(to_string(datum))[0], datum)


def _data():
    """A hypothesis strategy for Lisp data: atoms, proper and dotted lists."""
    atoms = st.one_of(
        st.none(),
        st.integers(),
        st.floats(allow_nan=False, allow_infinity=False),
        st.text(max_size=8),
        st.text(max_size=8).map(Symbol),
        st.sampled_from(["?X", "=?X", "1+", "-", "D4-7", "NIL", ".", "4.", "1E3"]).map(Symbol),
    )

    def lists(children):
        """Proper or dotted lists of children."""
        return st.builds(lambda xs, tail: from_iter(xs, tail) if xs else tail,
                         st.lists(children, max_size=4), st.one_of(st.none(), atoms))

    return st.recursive(atoms, lists, max_leaves=20)


@pytest.mark.slow
@settings(max_examples=300, deadline=None)
@given(_data())
def test_random_data_round_trip(datum):
    """Any datum prints so that it reads back EQUAL."""
    (back,) = read_all(to_string(datum))
    assert equal(back, datum)


@pytest.mark.slow
@settings(max_examples=100, deadline=None)
@given(_data())
def test_random_data_pretty_round_trip(datum):
    """Pretty-printed data read back EQUAL too."""
    (back,) = read_all(pretty(datum, width=20))
    assert equal(back, datum)


# ---------------------------------------------------------------------------
# Non-Lisp objects
# ---------------------------------------------------------------------------


class _Context:
    """A stand-in for a CONNIVER context with its own printed form."""

    def lisp_repr(self):
        """Printed as the CONNIVER layer will print contexts."""
        return "#<CONTEXT INITIAL>"


class _Pair:
    """An object whose lisp_repr gives (kind, name)."""

    def lisp_repr(self):
        """Kind and name, to be wrapped in #<...>."""
        return ("FRAME", "MG1")


class _Broken:
    """An object whose lisp_repr fails."""

    def lisp_repr(self):
        """Raises, as a buggy method might."""
        raise RuntimeError("boom")


class Plain:
    """An object that knows nothing of Lisp."""


OBJECTS = [
    (_Context(), "#<CONTEXT INITIAL>"),
    (_Pair(), "#<FRAME MG1>"),
    (_Broken(), "#<PYOBJ _Broken>"),
    (Plain(), "#<PYOBJ Plain>"),
    (len, "#<PYOBJ builtin_function_or_method>"),
    (True, "#<PYOBJ bool>"),
    (lisp_list(sym("IN"), _Context()), "(IN #<CONTEXT INITIAL>)"),
    (float("inf"), "#<FLOAT inf>"),
    (float("nan"), "#<FLOAT nan>"),
]


@pytest.mark.parametrize("obj, printed", OBJECTS)
def test_objects(obj, printed):
    """Non-Lisp objects print as #<KIND name>, via lisp_repr() when they have one."""
    assert to_string(obj) == printed
    assert to_display(obj) == printed


# ---------------------------------------------------------------------------
# Deep and circular structure
# ---------------------------------------------------------------------------


def _deep(n):
    """A list nested n deep: ((((A))))."""
    x = sym("A")
    for _ in range(n):
        x = Cons(x, None)
    return x


def test_deep_nesting_prints():
    """Lists 5000 deep print (no recursion), in both printers and pretty."""
    x = _deep(5000)
    assert to_string(x) == "(" * 5000 + "A" + ")" * 5000
    assert to_display(x) == to_string(x)
    assert read_all(pretty(x)) and pretty(x).count("(") == 5000


def test_long_list_prints():
    """A list of 20000 elements prints."""
    x = from_iter(range(20000))
    assert to_string(x).startswith("(0 1 2 ") and to_string(x).endswith(" 19999)")


@pytest.mark.parametrize("n", [1, 31, 32, 33, 64])
def test_lists_of_atoms_print_alike_at_any_length(n):
    """A list of n atoms (strings, odd symbols, numbers) prints as its atoms' texts, short or long."""
    atoms = [["a b", Symbol("x y"), 1.5, None, T][i % 5] for i in range(n)]
    expected = "(" + " ".join(to_string(a) for a in atoms) + ")"
    assert to_string(from_iter(atoms)) == expected
    assert to_display(from_iter(atoms)) == "(" + " ".join(to_display(a) for a in atoms) + ")"
    dotted = from_iter(atoms, 7)
    assert to_string(dotted) == expected[:-1] + " . 7)"


def test_circular_cdr():
    """A list whose tail loops prints #<CIRCULAR> where it would repeat."""
    x = lisp_list(sym("A"), sym("B"))
    x.cdr.cdr = x
    assert to_string(x) == "(A B . #<CIRCULAR>)"
    assert pretty(x) == "(A B . #<CIRCULAR>)"


def test_circular_car():
    """A list containing itself prints #<CIRCULAR> for the inner occurrence."""
    x = lisp_list(sym("A"), None)
    x.cdr.car = x
    assert to_string(x) == "(A #<CIRCULAR>)"
    assert pretty(x, width=5) == "(A\n #<CIRCULAR>)"


def test_shared_structure_is_not_circular():
    """A sublist shared twice (not a cycle) prints in full both times."""
    shared = lisp_list(sym("B"))
    assert to_string(lisp_list(shared, shared)) == "((B) (B))"


def test_cons_repr_is_the_lisp_form():
    """repr of a list (pytest's failure messages) prints its Lisp form, nested and dotted too."""
    x = lisp_list(sym("STATE"), sym("D4-11"), lisp_list(sym("QUOTE"), "a b"), Cons(1, 2))
    assert repr(x) == '(STATE D4-11 (QUOTE "a b") (1 . 2))'
    assert repr([x.cdr.cdr.cdr]) == "[((1 . 2))]"


def test_cons_repr_is_bounded():
    """repr of a long, circular or exponentially shared list is short and ends."""
    long = from_iter(range(100_000))
    assert len(repr(long)) <= 80 and repr(long).startswith("(0 1 2 ") and repr(long).endswith("...")
    loop = lisp_list(sym("A"), sym("B"))
    loop.cdr.cdr = loop
    assert repr(loop) == "(A B . #<CIRCULAR>)"
    inner = lisp_list(sym("A"), None)
    inner.cdr.car = inner
    assert repr(inner) == "(A #<CIRCULAR>)"
    dag = lisp_list(sym("A"))
    for _ in range(60):
        dag = lisp_list(dag, dag)
    assert len(repr(dag)) <= 80


# ---------------------------------------------------------------------------
# Pretty printing
# ---------------------------------------------------------------------------

PRETTY = [
    # fits: one line
    ("(MG1 PROG (G9 FACT (CONNECTS D13-16 R16 R13) INITIAL))", 80,
     "(MG1 PROG (G9 FACT (CONNECTS D13-16 R16 R13) INITIAL))"),
    # too wide: the two atoms of the head stay, each other element on its own line
    ("(MG1 PROG (G9 FACT (CONNECTS D13-16 R16 R13) INITIAL) (G18 FACT (TYPE D13-16 DOOR) INITIAL))", 50,
     "(MG1 PROG\n"
     " (G9 FACT (CONNECTS D13-16 R16 R13) INITIAL)\n"
     " (G18 FACT (TYPE D13-16 DOOR) INITIAL))"),
    # an atom then a list: only the atom stays on the first line
    ("(OR (EX26 PROG (A B)) (EX29 PROG (C D)))", 20,
     "(OR\n (EX26 PROG (A B))\n (EX29 PROG (C D)))"),
    # a list as first element starts right after the paren
    ("((AAAA BBBB) (CCCC DDDD) EEEE)", 15,
     "((AAAA BBBB)\n (CCCC DDDD)\n EEEE)"),
    # atoms after the head go one a line
    ("(SC79 IF (STATE D12-16 OPEN) (REPLACE MG1 X))", 30,
     "(SC79 IF\n (STATE D12-16 OPEN)\n (REPLACE MG1 X))"),
    # nesting: each level one column further in; closing parens follow the last element
    ("(A B (C D (E F G H) (I J K L)))", 14,
     "(A B\n (C D\n  (E F G H)\n  (I J K L)))"),
    # dotted tails stay with the last element
    ("(A B C D . E)", 8, "(A B\n C\n D . E)"),
    # atoms never break
    ("VERY-LONG-SYMBOL", 4, "VERY-LONG-SYMBOL"),
    ("\"a long string\"", 4, "\"a long string\""),
]


@pytest.mark.parametrize("source, width, expected", PRETTY)
def test_pretty(source, width, expected):
    """pretty lays out lists as the thesis figures do."""
    (datum,) = read_all(source)
    assert pretty(datum, width=width) == expected


def test_pretty_indent():
    """indent sets how far each element's line goes in past its list's paren."""
    (datum,) = read_all("(A B (C D E F) (G H I J))")
    assert pretty(datum, width=13, indent=3) == "(A B\n   (C D E F)\n   (G H I J))"


def test_pretty_counts_closing_parens_in_width():
    """A last element is broken if its closing parens would pass the width."""
    (datum,) = read_all("(A B (C D E))")
    assert pretty(datum, width=12) == "(A B\n (C D E))"
    assert pretty(datum, width=8) == "(A B\n (C D\n  E))"


@pytest.mark.parametrize("path", sorted(glob.glob(f"{FIGURES}/*.lisp")))
def test_pretty_reproduces_thesis_figures(path):
    """pretty prints each cleaned figure exactly as the file lays it out.

    The figures write the rank 1 as `1.` (MACLISP); the printer writes integers
    without the point, so the file's `(1. ` is compared as `(1 `.
    """
    text = open(path).read()
    body = "\n".join(line for line in text.split("\n") if not line.startswith(";;")).strip()
    (plan,) = read_all(text)
    assert pretty(plan) == re.sub(r"\(1\. ", "(1 ", body)


def test_pretty_reads_back():
    """A pretty-printed figure reads back EQUAL."""
    (plan,) = read_all(open(f"{FIGURES}/figure-7-1.lisp").read())
    assert equal(read_all(pretty(plan, width=40))[0], plan)
