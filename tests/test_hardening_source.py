"""Error positions and source lines agree on what a line is: the reader's \\n, never str.splitlines() (issue 8)."""

import io

import pytest

from interpreter.cli.main import main
from interpreter.lisp.data import Pos
from interpreter.lisp.errors import HairryError, SourceTable, source_lines
from interpreter.conniver import Interpreter
from interpreter.lisp.repl import Repl

# The characters str.splitlines() breaks at that the reader keeps inside a line.
OTHER_BREAKS = ["\x0b", "\x0c", "\x1c", "\x1d", "\x1e", "\x85", "\u2028", "\u2029"]


def error_text(interp, text, file="f.lisp"):
    """The formatted error of evaluating `text` as file `file`."""
    with pytest.raises(HairryError) as info:
        interp.eval_text(text, file)
    return info.value.format(interp.sources)


@pytest.mark.parametrize("ch", OTHER_BREAKS, ids=[f"U+{ord(c):04X}" for c in OTHER_BREAKS])
def test_a_run_time_error_after_another_line_break_shows_its_own_line(ch):
    """(CAR A) on line 2 is shown as line 2 whatever stands inside line 1."""
    text = f"(SETQ A 1){ch}(SETQ B 2)\n(CAR A)\n"
    assert error_text(Interpreter(), text) == "f.lisp:2:1: CAR of a non-list 1 in (CAR A)\n  (CAR A)\n  ^"


@pytest.mark.parametrize("ch", OTHER_BREAKS, ids=[f"U+{ord(c):04X}" for c in OTHER_BREAKS])
def test_the_caret_stays_under_the_form_on_a_line_holding_one(ch):
    """The character is shown as one space, so the caret's column is still the form's."""
    err = error_text(Interpreter(), f"(SETQ A 1){ch}(CAR A)\n")
    assert err == "f.lisp:1:12: CAR of a non-list 1 in (CAR A)\n  (SETQ A 1) (CAR A)\n             ^"


def test_syntax_and_run_time_errors_number_lines_alike():
    """The reader's own errors and the evaluator's show the same line for the same text."""
    interp = Interpreter()
    syntax = error_text(interp, "(SETQ A 1)\x0c\n\u2028(CAR A")
    assert syntax.startswith("f.lisp:2:2: unclosed '(' at end of input\n   (CAR A\n   ^")
    run_time = error_text(interp, "(SETQ A 1)\x0c\n\u2028(CAR A)")
    assert run_time == "f.lisp:2:2: CAR of a non-list 1 in (CAR A)\n   (CAR A)\n   ^"


def test_hairry_run_and_load_show_the_right_line(tmp_path, capsys):
    """Through `hairry run` and a LOADed file, the line shown is the error's line."""
    (tmp_path / "inner.lisp").write_text("; form feed next\x0c; page 2\n(CAR 'X)\n", encoding="utf-8")
    (tmp_path / "main.lisp").write_text('(PRINC 1)\u2028(TERPRI)\n(LOAD "inner.lisp")\n', encoding="utf-8")
    assert main(["run", str(tmp_path / "main.lisp")]) == 70
    err = capsys.readouterr().err
    assert "inner.lisp:2:1: CAR of a non-list X in (CAR (QUOTE X))\n  (CAR 'X)\n  ^" in err
    (tmp_path / "top.lisp").write_text("(PRINC 1)\x0c(TERPRI)\n(CAR 'Y)\n", encoding="utf-8")
    assert main(["run", str(tmp_path / "top.lisp")]) == 70
    assert "top.lisp:2:1: CAR of a non-list Y in (CAR (QUOTE Y))\n  (CAR 'Y)\n  ^" in capsys.readouterr().err


def test_the_repl_shows_the_right_line():
    """The bare REPL numbers its session's lines as the reader does."""
    out, err = io.StringIO(), io.StringIO()
    Repl(Interpreter(), stdin=io.StringIO("(SETQ A 1)\x0c(SETQ B 2)\n(CAR A)\n"), stdout=out, stderr=err).run()
    shown = out.getvalue() + err.getvalue()
    assert "<stdin>:2:1: CAR of a non-list 1 in (CAR A)\n  (CAR A)\n  ^" in shown


def test_source_lines_split_at_newline_only():
    """source_lines keeps every other break inside its line and drops a \\r before the \\n."""
    assert source_lines("a\x0cb\r\nc\u2028d\ne") == ["a\x0cb", "c\u2028d", "e"]
    table = SourceTable()
    table.add("t", "one\x85two\nthree\n")
    assert (table.line("t", 1), table.line("t", 2), table.line("t", 4)) == ("one\x85two", "three", None)
    table.add("t", "new\n")  # a later text replaces the earlier one
    assert table.line("t", 1) == "new"


def test_a_long_line_is_shown_around_the_error_column():
    """Under a 40,000-character line the caret stands under the form in a cut of 80 characters either side."""
    text = "(LIST " + "1 " * 20000 + "(CAR 'X) " + "2 " * 20000 + ")"
    err = error_text(Interpreter(), text)
    head, line, caret = err.split("\n")
    col = text.index("(CAR") + 1
    assert head == f"f.lisp:1:{col}: CAR of a non-list X in (CAR (QUOTE X))"
    assert line == "  ..." + text[col - 81:col + 80] + "..."
    assert line[len(caret) - 1:].startswith("(CAR 'X)") and caret.strip() == "^"


@pytest.mark.parametrize("col", [1, 5, 150, 299, 300, 301])
def test_the_cut_keeps_the_caret_under_its_character(col):
    """At the start, the end and past the end of a 300-character line, the caret points where the column is."""
    line = "".join(chr(ord("a") + i % 26) for i in range(300))
    err = HairryError("m", Pos("f", 1, col), line).format()
    _, shown, caret = err.split("\n")
    assert len(shown) <= 2 + 3 + 161 + 3
    if col <= 300:
        assert shown[len(caret) - 1] == line[col - 1]
    else:
        assert len(caret) - 1 == len(shown) and shown.endswith(line[-80:])  # just after the line's end


def test_a_short_line_is_shown_whole():
    """A line of SHOWN_LINE characters or fewer is shown as it is."""
    line = "x" * 200
    assert HairryError("m", Pos("f", 1, 200), line).format() == f"f:1:200: m\n  {line}\n  {' ' * 199}^"


@pytest.mark.parametrize("text,start", [("A" * 180_000, "f.lisp:1:1: unbound variable AAAA"),
                                        ("(" + "A" * 180_000 + ")", "f.lisp:1:1: undefined function AAAA")])
def test_a_message_naming_a_huge_symbol_is_cut(text, start):
    """A 180,000-character name in a message: its first 3,000 and last 1,000 characters of message are shown."""
    err = error_text(Interpreter(), text)
    head = err.split("\n")[0]
    assert head.startswith(start) and len(head) == len("f.lisp:1:1: ") + 3000 + 3 + 1000
    assert head[len("f.lisp:1:1: ") + 3000:].startswith("...A")
    assert len(err) < 4400


def test_a_message_of_ordinary_length_is_whole():
    """A message of SHOWN_MESSAGE characters is not cut."""
    assert HairryError("m" * 4000).format() == "error: " + "m" * 4000
