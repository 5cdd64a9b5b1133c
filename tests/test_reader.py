"""Tests of the Lisp reader (interpreter/lisp/reader.py and grammar.lark)."""

import glob
from thesis_paths import FIGURES_DIR, THESIS_DIR

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from interpreter.lisp.data import Cons, Symbol, equal, lisp_list, sym
from interpreter.lisp.errors import IncompleteInput, LispSyntaxError, Pos
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import atom_value, read_all, read_forms_with_pos, read_one

THESIS = str(THESIS_DIR)
FIGURE_DIR = str(FIGURES_DIR)

# ---------------------------------------------------------------------------
# What reads as what: (source, the printed form of the data read)
# ---------------------------------------------------------------------------

READS = [
    # symbols: upper case, thesis characters
    ("foo", "FOO"),
    ("?x", "?X"),
    ("=?X", "=?X"),
    ("!R", "!R"),
    ("!=", "!="),
    ("box?", "BOX?"),
    ("D12-16", "D12-16"),
    ("hairry-reasoner", "HAIRRY-REASONER"),
    ("Connects", "CONNECTS"),
    ("1+", "1+"),
    ("1-", "1-"),
    ("D4-7", "D4-7"),
    ("-", "-"),
    ("+", "+"),
    ("*FRAME", "*FRAME"),
    ("?", "?"),
    ("a.b", "A.B"),
    ("..", ".."),
    ("$%&^_~@#<>/:", "$%&^_~@#<>/:"),
    ("+-", "+-"),
    ("1.2.3", "1.2.3"),
    ("e5", "E5"),
    # NIL
    ("nil", "NIL"),
    ("NIL", "NIL"),
    ("Nil", "NIL"),
    ("()", "NIL"),
    ("(  )", "NIL"),
    # integers, with MACLISP's decimal point
    ("4", "4"),
    ("4.", "4"),
    ("-3", "-3"),
    ("+5", "5"),
    ("-7.", "-7"),
    ("007", "7"),
    # floats
    ("1.5", "1.5"),
    ("-0.5", "-0.5"),
    (".5", "0.5"),
    ("-.5", "-0.5"),
    ("2.0", "2.0"),
    ("1e3", "1000.0"),
    ("1.5E-2", "0.015"),
    ("4.e1", "40.0"),
    # strings
    ('"abc"', '"abc"'),
    ('"a\\"b"', '"a\\"b"'),
    ('"a\\\\b"', '"a\\\\b"'),
    ('"lower Case"', '"lower Case"'),
    ('"two\nlines"', '"two\nlines"'),
    ('""', '""'),
    # quote
    ("'x", "(QUOTE X)"),
    ("'(a b)", "(QUOTE (A B))"),
    ("''x", "(QUOTE (QUOTE X))"),
    ("' x", "(QUOTE X)"),
    ("'()", "(QUOTE NIL)"),
    # lists and dotted pairs
    ("(a b c)", "(A B C)"),
    ("(a . b)", "(A . B)"),
    ("(a b . c)", "(A B . C)"),
    ("(a . (b c))", "(A B C)"),
    ("(a . nil)", "(A)"),
    ("(a .b)", "(A .B)"),
    ("(a . 'b)", "(A QUOTE B)"),
    ("(1 . 2.5)", "(1 . 2.5)"),
    ("((a) (b (c)))", "((A) (B (C)))"),
    ("(a(b)c)", "(A (B) C)"),
    ("(STATE d4-11 open)", "(STATE D4-11 OPEN)"),
    ("(4. (INROOM =?BX ?RX))", "(4 (INROOM =?BX ?RX))"),
    ("(!R ?BX BOX?)", "(!R ?BX BOX?)"),
    ("(AT HAIRRY-REASONER ? ?)", "(AT HAIRRY-REASONER ? ?)"),
    ("(NEXTTO = ?BX = ?BY)", "(NEXTTO = ?BX = ?BY)"),
    # |...| symbols keep their case
    ("|foo bar|", "|foo bar|"),
    ("|FOO|", "FOO"),
    ("|a\\|b|", "|a\\|b|"),
    ("|(|", "|(|"),
    ("|4|", "|4|"),
    ("||", "||"),
    # comments
    ("; comment\nx", "X"),
    ("(a ; comment\n b)", "(A B)"),
    ("#| block\ncomment |# x", "X"),
    ("(a #| inner |# b)", "(A B)"),
    ("x;no space", "X"),
]


@pytest.mark.parametrize("source, printed", READS)
def test_reads_as(source, printed):
    """Each source reads as one datum whose printed form is given."""
    data = read_all(source)
    assert len(data) == 1
    assert to_string(data[0]) == printed


TYPES = [
    ("4", int, 4),
    ("4.", int, 4),
    ("-3", int, -3),
    ("+5", int, 5),
    ("1.5", float, 1.5),
    (".5", float, 0.5),
    ("1e3", float, 1000.0),
    ("1-", Symbol, "1-"),
    ("-", Symbol, "-"),
    ('"abc"', str, "abc"),
    ("abc", Symbol, "ABC"),
]


@pytest.mark.parametrize("source, kind, value", TYPES)
def test_atom_types(source, kind, value):
    """Numbers are int/float, strings plain str, symbols Symbol."""
    (datum,) = read_all(source)
    assert type(datum) is kind
    assert datum == value


def test_nil_and_empty_list_are_none():
    """NIL and () are Python None."""
    assert read_all("nil () NIL") == [None, None, None]


def test_string_is_not_symbol():
    """A string never reads as a Symbol."""
    (s,) = read_all('"FOO"')
    assert type(s) is str and not isinstance(s, Symbol)


def test_many_data_and_empty_text():
    """read_all returns every datum; empty or comment-only text gives []."""
    assert [to_string(x) for x in read_all("a (b) 'c 4 \"s\"")] == ["A", "(B)", "(QUOTE C)", "4", '"s"']
    assert read_all("") == []
    assert read_all("  ; only a comment\n\t\n") == []
    assert read_all("#| x |#") == []


def test_atom_value_helper():
    """atom_value classifies atom text as the reader does."""
    assert atom_value("4.") == 4
    assert atom_value("nil") is None
    assert atom_value("d4-7") == "D4-7"


# ---------------------------------------------------------------------------
# Positions
# ---------------------------------------------------------------------------


def test_positions_of_lists_and_symbols():
    """Head cells and symbol occurrences carry 1-based (line, col) positions."""
    text = "(a\n  (b c)\n   d)\n'e"
    outer, quoted = read_all(text, "f.lisp")
    assert outer.pos == Pos("f.lisp", 1, 1)
    assert outer.car.pos == Pos("f.lisp", 1, 2)
    inner = outer.cdr.car
    assert inner.pos == Pos("f.lisp", 2, 3)
    assert inner.car.pos == Pos("f.lisp", 2, 4)
    assert inner.cdr.car.pos == Pos("f.lisp", 2, 6)
    assert outer.cdr.cdr.car.pos == Pos("f.lisp", 3, 4)
    # (QUOTE E): the list and its QUOTE symbol are at the quote mark
    assert quoted.pos == Pos("f.lisp", 4, 1)
    assert quoted.car.pos == Pos("f.lisp", 4, 1)
    assert quoted.cdr.car.pos == Pos("f.lisp", 4, 2)


def test_each_symbol_occurrence_is_its_own_object():
    """Two occurrences of a symbol are equal but keep their own positions."""
    lst = read_all("(x x)")[0]
    first, second = lst.car, lst.cdr.car
    assert first == second and first is not second
    assert (first.pos.col, second.pos.col) == (2, 4)


def test_dotted_list_head_pos():
    """A dotted list's head cell carries the open paren's position."""
    (d,) = read_all("  (a . b)")
    assert d.pos == Pos("<string>", 1, 3)


def test_positions_after_multiline_string_and_comment():
    """Line counting includes newlines inside strings and block comments."""
    (s, x, y) = [p for _, p in read_forms_with_pos('"a\nb"\n#| c\nd |# x\ny', "g")]
    assert s == Pos("g", 1, 1)
    assert x == Pos("g", 4, 6)
    assert y == Pos("g", 5, 1)


def test_read_forms_with_pos_top_level_atoms():
    """Every top-level datum comes with its position, atoms included."""
    got = read_forms_with_pos("4 foo\n  \"s\" (a) 'q |b c| nil", "t")
    assert [(to_string(d), (p.line, p.col)) for d, p in got] == [
        ("4", (1, 1)),
        ("FOO", (1, 3)),
        ('"s"', (2, 3)),
        ("(A)", (2, 7)),
        ("(QUOTE Q)", (2, 11)),
        ("|b c|", (2, 14)),
        ("NIL", (2, 20)),
    ]
    assert all(p.file == "t" for _, p in got)


def test_default_file_name():
    """Positions name "<string>" unless told otherwise."""
    assert read_all("(a)")[0].pos.file == "<string>"


# ---------------------------------------------------------------------------
# Errors: (source, class, message, line, col)
# ---------------------------------------------------------------------------

ERRORS = [
    (")", LispSyntaxError, "unexpected ')'", 1, 1),
    ("(a))", LispSyntaxError, "unexpected ')'", 1, 4),
    ("(a)\n  b)", LispSyntaxError, "unexpected ')'", 2, 4),
    (".", LispSyntaxError, "misplaced dot", 1, 1),
    (". a", LispSyntaxError, "misplaced dot", 1, 1),
    ("( . a)", LispSyntaxError, "misplaced dot: no datum before it", 1, 3),
    ("(a . )", LispSyntaxError, "misplaced dot: no datum after it", 1, 4),
    ("(a . b . c)", LispSyntaxError, "misplaced dot: a list has at most one dot", 1, 8),
    ("(a . b c)", LispSyntaxError, "more than one datum after the dot of a dotted list", 1, 8),
    ("(a . b (c))", LispSyntaxError, "more than one datum after the dot of a dotted list", 1, 8),
    ("'.", LispSyntaxError, "misplaced dot", 1, 2),
    ("(a '.)", LispSyntaxError, "misplaced dot", 1, 5),
    ("')", LispSyntaxError, "unexpected ')' after a quote (nothing to quote)", 1, 2),
    ("`(a ,b)", LispSyntaxError, "backquote syntax is not supported ('`')", 1, 1),
    ("(a ,b)", LispSyntaxError, "backquote syntax is not supported (',')", 1, 4),
    ("1" + "0" * 5000, LispSyntaxError, "integer too long", 1, 1),
    ("(x 1e999)", LispSyntaxError, "float out of range", 1, 4),
    # incomplete input: the REPL's continuation prompt
    ("(", IncompleteInput, "unclosed '(' at end of input", 1, 1),
    ("(a (b c)", IncompleteInput, "unclosed '(' at end of input", 1, 1),
    ("x\n  (a\n (b", IncompleteInput, "unclosed '(' at end of input", 2, 3),
    ("(a . ", IncompleteInput, "unclosed '(' at end of input", 1, 1),
    ("'", IncompleteInput, "quote at end of input (nothing to quote)", 1, 1),
    ("a '", IncompleteInput, "quote at end of input (nothing to quote)", 1, 3),
    ("(a '", IncompleteInput, "unclosed '(' at end of input", 1, 1),
    ('"abc', IncompleteInput, "unterminated string", 1, 1),
    ('(a\n "b\\"c)', IncompleteInput, "unterminated string", 2, 2),
    ("|abc", IncompleteInput, "unterminated |symbol|", 1, 1),
    ("a #| never closed", IncompleteInput, "unterminated #| block comment", 1, 3),
]


@pytest.mark.parametrize("source, cls, message, line, col", ERRORS)
def test_errors(source, cls, message, line, col):
    """Each bad text raises the named error class, message and position."""
    with pytest.raises(LispSyntaxError) as info:
        read_all(source, "bad.lisp")
    err = info.value
    assert type(err) is cls
    assert err.message == message
    assert (err.pos.file, err.pos.line, err.pos.col) == ("bad.lisp", line, col)
    assert err.line_text == source.split("\n")[line - 1]


def test_incomplete_input_is_a_syntax_error():
    """IncompleteInput is a LispSyntaxError, so `hairry run` treats it as one."""
    assert issubclass(IncompleteInput, LispSyntaxError)


def test_error_format_shows_line_and_caret():
    """format(): file:line:col: message, then the source line, then a caret under it."""
    with pytest.raises(LispSyntaxError) as info:
        read_all("(a b)\n(c . d e)\n", "plan.lisp")
    assert info.value.format() == (
        "plan.lisp:2:8: more than one datum after the dot of a dotted list\n"
        "  (c . d e)\n"
        "         ^"
    )


def test_error_line_text_drops_carriage_return():
    """CRLF text: the source line shown has no trailing \\r."""
    with pytest.raises(LispSyntaxError) as info:
        read_all("(a)\r\n))\r\n")
    assert info.value.line_text == "))"
    assert (info.value.pos.line, info.value.pos.col) == (2, 1)


def test_no_lark_objects_escape():
    """Neither lark exceptions nor lark Tokens/Trees leave the reader."""
    with pytest.raises(LispSyntaxError) as info:
        read_all("(a . b c)")
    assert info.value.__cause__ is None and info.value.__suppress_context__
    for datum in read_all("(a \"s\" 4 . b) x"):
        for x in _atoms(datum):
            assert type(x).__module__ in ("builtins", "interpreter.lisp.data")


def _atoms(x):
    """Every atom and cons of a datum (iteratively)."""
    todo = [x]
    while todo:
        y = todo.pop()
        yield y
        if type(y) is Cons:
            todo += [y.car, y.cdr]


GARBAGE = [
    "\x00", "\x01\x02\x03", "(\x00)", "\u2028(a)", "é(ß)", "λ", "'\u200b", "\x1c\x1d",
    "#", "#|", "|#", "|", '"', "\\", "(\\", ".)", ")(", "(()", "((((", "'''", ". . .",
    "#|#|", "(a . . b)", "(. )", "\ufeff(a)", "\ud800", "(a\rb)", "\t)\t", "1.e", ".e5",
    "+.", "-.", "(#|)|#)", '("\\', "(|\\", "((a . b) . (c . d))",
]


@pytest.mark.parametrize("text", GARBAGE)
def test_garbage_raises_only_syntax_errors(text):
    """Odd text either reads or raises a LispSyntaxError, nothing else."""
    try:
        read_all(text)
    except LispSyntaxError as err:
        assert err.pos is not None
        err.format()


@pytest.mark.slow
@settings(max_examples=300, deadline=None)
@given(st.text(alphabet=st.sampled_from("()'.\"|#;\\ \n\tab1-?=é\x00\x7f`,"), max_size=30))
def test_random_lisp_like_text(text):
    """Random text over Lisp's special characters raises only LispSyntaxError."""
    try:
        read_all(text)
    except LispSyntaxError as err:
        assert err.pos is not None and err.pos.line >= 1 and err.pos.col >= 1
        # the reader's own diagnosis named the problem (no fallback to lark's text)
        assert not err.message.startswith(("syntax error", "internal"))


@pytest.mark.slow
@settings(max_examples=200, deadline=None)
@given(st.text(max_size=40))
def test_random_unicode_text(text):
    """Random unicode (control characters included) raises only LispSyntaxError."""
    try:
        read_all(text)
    except LispSyntaxError:
        pass


# ---------------------------------------------------------------------------
# read_one
# ---------------------------------------------------------------------------

READ_ONE = [
    ("x y", "X", 1),
    ("  'foo (bar)", "(QUOTE FOO)", 6),
    ("(a (b) c) d", "(A (B) C)", 9),
    ("(a . b))", "(A . B)", 7),
    ('"s" )', '"s"', 3),
]


@pytest.mark.parametrize("source, printed, offset", READ_ONE)
def test_read_one(source, printed, offset):
    """read_one returns the first datum and the offset just past it."""
    datum, end = read_one(source)
    assert (to_string(datum), end) == (printed, offset)


@pytest.mark.parametrize("source, cls", [("", IncompleteInput), ("(a", IncompleteInput),
                                         ("; c\n", IncompleteInput), (")", LispSyntaxError),
                                         ("(a . )", LispSyntaxError)])
def test_read_one_errors(source, cls):
    """read_one on text without a complete first datum raises the reader's errors."""
    with pytest.raises(cls):
        read_one(source)


# ---------------------------------------------------------------------------
# Deep nesting and speed
# ---------------------------------------------------------------------------


def test_deep_nesting():
    """Lists 3000 deep read without recursion errors."""
    text = "(" * 3000 + "a" + ")" * 3000
    (datum,) = read_all(text)
    assert to_string(datum) == text.upper()


def test_deep_unbalanced_is_incomplete():
    """A deep open list is IncompleteInput at the outermost open paren."""
    with pytest.raises(IncompleteInput) as info:
        read_all("(" * 2000 + "a")
    assert (info.value.pos.line, info.value.pos.col) == (1, 1)


@pytest.mark.slow
def test_large_file_reads_whole():
    """A few thousand lines of plan outlines read as their 30 data (speed: bench/bench_read.py)."""
    one = open(f"{FIGURE_DIR}/figure-7-1.lisp").read()
    forms = read_all(one * 30)  # ~2500 lines
    assert len(forms) == 30
    assert all(equal(f, forms[0]) for f in forms)
    assert equal(forms[0], read_all(one)[0])


# ---------------------------------------------------------------------------
# The thesis's listings
# ---------------------------------------------------------------------------

FIGURES = sorted(glob.glob(f"{FIGURE_DIR}/*.lisp"))


def test_there_are_figures():
    """The eight cleaned plan figures are present."""
    assert len(FIGURES) == 8


@pytest.mark.parametrize("path", FIGURES)
def test_figure_reads_as_one_datum(path):
    """Each cleaned figure is exactly one datum, a plan outline headed by an MG frame."""
    forms = read_forms_with_pos(open(path).read(), path)
    assert len(forms) == 1
    plan, pos = forms[0]
    assert str(plan.car).startswith("MG") and plan.cdr.car == "PROG"
    assert pos.line > 1 and pos.col == 1  # after the leading comments
    assert plan.pos == pos


def test_figure_6_4_content():
    """Figure 6-4's ranked entry reads `1.` as the integer 1."""
    (plan,) = read_all(open(f"{FIGURE_DIR}/figure-6-4.lisp").read())
    text = to_string(plan)
    assert text.startswith("(MG1 PROG (EX4 PROG (PCS5 PROG (G9 FACT (CONNECTS D13-16 R16 R13) INITIAL)")
    assert "(1 (NEXTTO HAIRRY-REASONER BOX6))" in text


def test_appendix_1():
    """Appendix I's facts read: 14 rooms, 25 doors, 8 boxes, HAIRRY-REASONER in R4."""
    facts = read_all(open(f"{THESIS}/appendix-1.lisp").read(), "appendix-1.lisp")
    types = [f for f in facts if f.car == "TYPE"]
    kinds = [str(f.cdr.cdr.car) for f in types]
    assert (kinds.count("ROOM"), kinds.count("DOOR"), kinds.count("OBJECT")) == (14, 25, 8)
    assert any(to_string(f) == "(INROOM HAIRRY-REASONER R4)" for f in facts)
    assert all(type(f) is Cons and f.pos.file == "appendix-1.lisp" for f in facts)


# Figure 6-2 (thesis line ~515), the unknown-information theorem U-II, with the
# scan's missing quote before (STATE restored and its parens balanced.
FIGURE_6_2 = """
(ADD '(IF-NEEDED U-II (STATE ?UDX ?USTATE)
        (PROG (X)
          (COND ((SETQ X (OR (PROTECTED? (LIST 'STATE ?UDX 'OPEN))
                             (PROTECTED? (LIST 'STATE ?UDX 'CLOSED))))
                 (RETURN X))
                ((OR (HERE '(STATE =?UDX ?US) PRESENT)
                     (HERE '(STATE =?UDX ?US) INITIAL))
                 (MEMQ ?US '(OPEN CLOSED))
                 (RETURN NIL)))
          (HERE '(CONNECTS =?UDX ?URX ?URY) INITIAL)
          (RETURN (!= '(CONCLUSIVE (=?URX =?URY))))))
     'UNKNOWN)
"""


def test_figure_6_2():
    """The U-II method reads as one ADD form with its IF-NEEDED method quoted."""
    (form,) = read_all(FIGURE_6_2, "fig-6-2")
    assert form.car == "ADD" and form.pos == Pos("fig-6-2", 2, 1)
    method = form.cdr.car
    assert to_string(method).startswith("(QUOTE (IF-NEEDED U-II (STATE ?UDX ?USTATE) (PROG (X) (COND")
    assert to_string(form.cdr.cdr.car) == "(QUOTE UNKNOWN)"
    assert "(RETURN (!= (QUOTE (CONCLUSIVE (=?URX =?URY)))))" in to_string(form)


# Appendix II's first operator, TO-NRB, with the README's repairs (HAIRRY-REASONER
# spelled out, the (ACTION (GOTOB =?BX)) clause restored).
TO_NRB = """
(ADD '(IF-NEEDED TO-NRB (NEXTTO HAIRRY-REASONER (!R ?BX BOX?))
        ((?RX)
         (ACTION (GOTOB =?BX))
         (PRECONDITIONS
             (4. (INROOM =?BX ?RX))
             (2. (INROOM HAIRRY-REASONER =?RX)))
         (DELETION
             (1. (AT HAIRRY-REASONER ? ?))
             (1. (NEXTTO HAIRRY-REASONER ?)))
         (ADDITION
             (4. (INROOM =?BX =?RX))
             (1. (NEXTTO HAIRRY-REASONER =?BX)))))
     'TO)
"""


def test_appendix_2_operator():
    """An Appendix II operator reads, with its ranks as integers and ? as a symbol."""
    (form,) = read_all(TO_NRB)
    method = form.cdr.car.cdr.car
    assert to_string(method.cdr.cdr.car) == "(NEXTTO HAIRRY-REASONER (!R ?BX BOX?))"
    body = method.cdr.cdr.cdr.car
    pre = body.cdr.cdr.car
    assert to_string(pre) == "(PRECONDITIONS (4 (INROOM =?BX ?RX)) (2 (INROOM HAIRRY-REASONER =?RX)))"
    assert type(pre.cdr.car.car) is int
    assert equal(body.cdr.cdr.cdr.car.cdr.car,
                 lisp_list(1, lisp_list(sym("AT"), sym("HAIRRY-REASONER"), sym("?"), sym("?"))))
