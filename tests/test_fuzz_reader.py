"""Property tests of the reader and printer (hypothesis), short and seeded by default.

- The reader, on arbitrary text and on mutated domain files, returns data or raises
  the positioned reader error (LispSyntaxError, IncompleteInput): never another
  exception, never a hang (each example runs under a time limit).
- Printing then reading any datum gives back an EQUAL datum (PRIN1 and `pretty`).

CI runs a short derandomized version.  A longer run is a documented command
(docs/reliability.md):

    HAIRRY_FUZZ_EXAMPLES=10000 .venv/bin/python -m pytest -q tests/test_fuzz_reader.py

HAIRRY_FUZZ_EXAMPLES sets the number of examples of every test here;
HAIRRY_FUZZ_SEED=N explores with seed N instead of the fixed derandomized one.
"""

from pathlib import Path

import pytest
from fuzzing import fuzz, time_limit
from hypothesis import given
from hypothesis import strategies as st

from interpreter.lisp.data import Cons, Symbol, equal, from_iter
from interpreter.lisp.errors import IncompleteInput, LispSyntaxError
from interpreter.lisp.printer import pretty, to_string
from interpreter.lisp.reader import read_all, read_forms_with_pos

# Fuzzing: left out of the quick loop (pytest -m "not slow"), run in full by .ci/run.
pytestmark = pytest.mark.slow

DOMAIN = Path(__file__).resolve().parent.parent / "domains" / "boxes-and-rooms.lisp"


def read_or_reader_error(text: str, file: str = "fuzz.lisp"):
    """Read `text`; return the (datum, pos) pairs or the LispSyntaxError, checking the error's shape."""
    try:
        with time_limit():
            return read_forms_with_pos(text, file)
    except LispSyntaxError as err:
        # The positioned reader error: file, a line within the text (or just past it), a column.
        assert err.pos is not None and err.pos.file == file
        assert 1 <= err.pos.line <= text.count("\n") + 1, (err.pos, text)
        assert err.pos.col >= 1
        assert not err.message.startswith("internal reader error"), err.message
        shown = err.format()
        assert shown.startswith(f"{err.pos}: ")
        if isinstance(err, IncompleteInput):
            assert "end of input" in err.message or "unterminated" in err.message, err.message
        return err


def same(a, b) -> bool:
    """data.equal without recursion (fuzzed data may nest past Python's recursion limit)."""
    todo = [(a, b)]
    while todo:
        a, b = todo.pop()
        if type(a) is Cons:
            if type(b) is not Cons:
                return False
            todo.append((a.cdr, b.cdr))
            todo.append((a.car, b.car))
        elif not equal(a, b):
            return False
    return True


def check_read(text: str) -> None:
    """The reader's contract on one text, and what it read prints and reads back EQUAL."""
    result = read_or_reader_error(text)
    if isinstance(result, LispSyntaxError):
        return
    for datum, pos in result[:200]:
        assert pos.file == "fuzz.lisp" and pos.line >= 1 and pos.col >= 1
        printed = to_string(datum)
        again = read_all(printed)
        assert len(again) == 1 and same(again[0], datum), (text, printed)


# ============================================================ arbitrary text

# Characters the reader treats specially, and a few ordinary ones, to build texts
# that are nearly Lisp far more often than random Unicode is.
LISPY = list("()'\";|#\\.`, \n\t\r") + list("aAzZ019-+eE?=!*/<>") + ["NIL", "QUOTE", "#|", "|#", "1.5", "..."]


@fuzz(300)
@given(st.text())
def test_reader_on_arbitrary_unicode_text(text):
    """Any text: data or the positioned reader error."""
    check_read(text)


@fuzz(400)
@given(st.lists(st.sampled_from(LISPY), max_size=80).map("".join))
def test_reader_on_lisp_like_text(text):
    """Texts made of the characters that matter to the reader."""
    check_read(text)


OPENERS = ["(", "'", "(A . ", "((", "#|", '"', "|", ")", "(.", "'(", "A "]


@fuzz(40)
@given(st.integers(1, 3000), st.sampled_from(OPENERS))
def test_reader_on_deep_or_long_openings(n, piece):
    """Deeply nested or long runs of openers: an error or data, quickly, without recursion trouble."""
    check_read(piece * n)
    check_read("(" * n + ")" * n)


@pytest.mark.parametrize("piece", OPENERS)
def test_reader_on_twenty_thousand_openers(piece):
    """The same far past Python's recursion limit."""
    check_read(piece * 20_000)


# ============================================================ mutated domain files

DOMAIN_TEXT = DOMAIN.read_text(encoding="utf-8")
NOISE = st.one_of(st.sampled_from(list("()'\";|#\\. \n`,")), st.characters())


@st.composite
def mutated_domain(draw):
    """boxes-and-rooms.lisp with a few characters deleted, inserted or replaced."""
    text = DOMAIN_TEXT
    for _ in range(draw(st.integers(1, 8))):
        kind = draw(st.sampled_from(["delete", "insert", "replace", "cut"]))
        i = draw(st.integers(0, max(len(text) - 1, 0)))
        if kind == "delete":
            text = text[:i] + text[i + 1:]
        elif kind == "insert":
            text = text[:i] + draw(NOISE) + text[i:]
        elif kind == "replace":
            text = text[:i] + draw(NOISE) + text[i + 1:]
        else:  # a whole piece dropped, as a bad edit or a truncated file would
            text = text[:i] + text[i + draw(st.integers(1, 400)):]
    return text


def test_the_domain_file_reads_unmutated():
    """The base of the mutations reads, and its data read back EQUAL after printing."""
    assert not isinstance(read_or_reader_error(DOMAIN_TEXT), LispSyntaxError)
    check_read(DOMAIN_TEXT)


@fuzz(40)
@given(mutated_domain())
def test_reader_on_mutated_domain_files(text):
    """A domain file damaged anywhere: data or the positioned reader error, never another exception."""
    check_read(text)


# ============================================================ print then read

SYMBOL_CHARS = st.characters(blacklist_categories=("Cs",))
symbols = st.one_of(
    st.sampled_from(["A", "BOX1", "INROOM", "D4-7", "1+", "-", "?X", "=?Y", "T", "QUOTE", "LAMBDA"]),
    st.text(alphabet=st.sampled_from(list("ABCXYZ019-+*/<>=?!.")), min_size=1, max_size=8),
    st.text(SYMBOL_CHARS, max_size=8),  # any name at all: the printer uses |...| when it must
).map(Symbol)
atoms = st.one_of(
    st.none(),
    symbols,
    st.integers(-(10 ** 30), 10 ** 30),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(SYMBOL_CHARS, max_size=12),
)


def _lists(children):
    """Proper lists, dotted lists and (QUOTE x) forms of the children."""
    return st.one_of(
        st.lists(children, max_size=5).map(from_iter),
        st.tuples(st.lists(children, min_size=1, max_size=4),
                  atoms.filter(lambda a: a is not None)).map(lambda p: from_iter(p[0], p[1])),
        children.map(lambda x: from_iter([Symbol("QUOTE"), x])),
    )


data = st.recursive(atoms, _lists, max_leaves=40)


@fuzz(500)
@given(data)
def test_print_then_read_gives_an_equal_datum(datum):
    """PRIN1's text reads back as one datum EQUAL to the original."""
    text = to_string(datum)
    with time_limit():
        again = read_all(text)
    assert len(again) == 1 and equal(again[0], datum), text


@fuzz(200)
@given(data)
def test_pretty_printing_reads_back_too(datum):
    """The thesis-figure layout (`pretty`) is readable Lisp as well."""
    text = pretty(datum, width=30)
    with time_limit():
        again = read_all(text)
    assert len(again) == 1 and equal(again[0], datum), text


def test_deep_data_print_and_read_back():
    """Nesting far past Python's recursion limit prints and reads back (checked without recursion)."""
    deep = None
    for _ in range(50_000):
        deep = Cons(deep, None)
    text = to_string(deep)
    again = read_all(text)[0]
    for _ in range(50_000):
        assert type(again) is Cons and again.cdr is None
        again = again.car
    assert again is None
