"""The `hairry` command through a real subprocess: exit statuses, stderr messages, the piped REPL."""

import os
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def hairry(*args, stdin="", cwd=None):
    """Run `python -m interpreter ARGS` with `stdin` piped; return the completed process."""
    env = dict(os.environ, PYTHONPATH=REPO + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run(
        [sys.executable, "-m", "interpreter", *args],
        input=stdin, capture_output=True, text=True, cwd=cwd or REPO, env=env, timeout=120,
    )


# ============================================================ hairry run

RUNS = [
    # (file contents, exit status, stdout, substring of stderr)
    ("(PRINC (PLUS 1 2)) (TERPRI)", 0, "3\n", ""),
    ("(PRINC 'OK)\n(CAR\n  'A)", 70, "OK", "prog.lisp:2:1: CAR of a non-list A in (CAR (QUOTE A))"),
    ("(PRINC 'OK)\n(UNDEFINED-FN)", 70, "OK", "prog.lisp:2:1: undefined function UNDEFINED-FN"),
    ('(ERROR "no plan for" \'(AT BOX1 R2))', 70, "", "prog.lisp:1:1: no plan for (AT BOX1 R2)"),
    ("(PRINC 'NEVER)\n(CAR '(A)", 65, "", "prog.lisp:2:"),
    ("(DEFUN F (N) (F N)) (F 1)", 70, "", "evaluation too deep (limit 10000)"),
    ("", 0, "", ""),
]


@pytest.mark.slow
@pytest.mark.parametrize("text,status,out,err", RUNS, ids=[r[0][:40] or "empty" for r in RUNS])
def test_run_file(tmp_path, text, status, out, err):
    """`hairry run`: 0 on success, 65 on a syntax error, 70 on a run-time error."""
    (tmp_path / "prog.lisp").write_text(text)
    p = hairry("run", "prog.lisp", cwd=tmp_path)
    assert p.returncode == status, p.stderr
    assert p.stdout == out
    assert err in p.stderr
    assert "Traceback" not in p.stderr


@pytest.mark.slow
def test_run_error_shows_source_line_and_caret(tmp_path):
    """The run-time message has the line and a caret under the form."""
    (tmp_path / "prog.lisp").write_text("(SETQ X 1)\n(LIST (CAR X))\n")
    p = hairry("run", "prog.lisp", cwd=tmp_path)
    assert p.stderr == "prog.lisp:2:7: CAR of a non-list 1 in (CAR X)\n  (LIST (CAR X))\n        ^\n"


@pytest.mark.slow
def test_run_missing_file():
    """A missing file is a clear message and status 66."""
    p = hairry("run", "no/such/file.lisp")
    assert p.returncode == 66
    assert "cannot read the file no/such/file.lisp" in p.stderr
    assert "Traceback" not in p.stderr


@pytest.mark.slow
def test_run_depth_option(tmp_path):
    """--max-depth sets the evaluation limit."""
    (tmp_path / "prog.lisp").write_text("(DEFUN F (N) (F N)) (F 1)")
    p = hairry("run", "--max-depth", "30", "prog.lisp", cwd=tmp_path)
    assert p.returncode == 70 and "limit 30" in p.stderr


@pytest.mark.slow
def test_run_load_is_relative_to_the_file(tmp_path):
    """LOAD inside a run file resolves against the file, wherever the command runs."""
    (tmp_path / "lib.lisp").write_text("(DEFUN GREET () (PRINC 'HI))")
    (tmp_path / "main.lisp").write_text('(LOAD "lib.lisp") (GREET)')
    p = hairry("run", str(tmp_path / "main.lisp"))
    assert (p.returncode, p.stdout) == (0, "HI")


@pytest.mark.slow
def test_run_example_hello():
    """The README's example runs."""
    p = hairry("run", "examples/hello.lisp")
    assert p.returncode == 0, p.stderr
    assert "10! = 3628800" in p.stdout


@pytest.mark.slow
@pytest.mark.parametrize("args", [["--help"], ["run", "--help"], ["lisp", "--help"]])
def test_help(args):
    """--help on every command."""
    p = hairry(*args)
    assert p.returncode == 0 and "usage:" in p.stdout


def test_usage_error():
    """An unknown command is a usage error, not a traceback."""
    p = hairry("frobnicate")
    assert p.returncode == 64 and "usage:" in p.stderr


# ============================================================ hairry lisp, piped


@pytest.mark.slow
def test_repl_piped_values_and_eof():
    """Piped stdin: no prompts, each value printed, exit 0 at EOF."""
    p = hairry("lisp", stdin="(PLUS 1 2)\n'A (LIST 1 2)\n")
    assert p.returncode == 0
    assert p.stdout == "3\nA\n(1 2)\n"
    assert p.stderr == ""


@pytest.mark.slow
def test_repl_continues_an_open_form():
    """An open form reads more lines before it is evaluated."""
    p = hairry("lisp", stdin="(DEFUN SQ (X)\n  (TIMES X\n     X))\n(SQ 9)\n")
    assert p.returncode == 0
    assert p.stdout == "SQ\n81\n"


@pytest.mark.slow
def test_repl_error_then_good_form():
    """An error is reported (with its position in the session) and the REPL goes on."""
    p = hairry("lisp", stdin="(SETQ A 1)\n(CAR A)\n(ADD1 A)\n")
    assert p.returncode == 0
    assert p.stdout == "1\n2\n"
    assert "<stdin>:2:1: CAR of a non-list 1 in (CAR A)\n  (CAR A)\n  ^" in p.stderr


@pytest.mark.slow
def test_repl_error_in_earlier_definition_shows_its_line():
    """Positions count lines over the whole session, so old definitions point right."""
    p = hairry("lisp", stdin="(DEFUN F (X)\n  (CAR X))\n(F 5)\n")
    assert "<stdin>:2:3: CAR of a non-list 5 in (CAR X)\n    (CAR X))\n    ^" in p.stderr


@pytest.mark.slow
def test_repl_syntax_error_goes_on():
    """A syntax error is reported and the next entry still runs."""
    p = hairry("lisp", stdin=")\n(PLUS 2 2)\n")
    assert p.returncode == 0
    assert p.stdout.endswith("4\n")
    assert "<stdin>:1:" in p.stderr


@pytest.mark.slow
def test_repl_open_form_at_eof():
    """An entry still open at end of input is reported, and the exit is still 0."""
    p = hairry("lisp", stdin="(PLUS 1\n")
    assert p.returncode == 0
    assert "<stdin>:" in p.stderr and "Traceback" not in p.stderr


@pytest.mark.slow
def test_default_command_is_the_planning_repl():
    """`hairry` alone starts the planning REPL; `hairry lisp` is the bare Lisp."""
    p = hairry(stdin="")
    assert p.returncode == 0
    assert p.stdout.startswith("INITIAL SPECIFICATIONS -D TO EXIT")
    p = hairry("lisp", stdin="(LIST 'X)\n")
    assert p.returncode == 0
    assert "(X)" in p.stdout


@pytest.mark.slow
def test_bare_hairry_takes_the_planning_repls_options():
    p = hairry("--world", "domains/worlds/example-1.lisp", stdin="(inroom box3 r5)\ngo\nreview\n")
    assert p.returncode == 0, p.stderr
    assert "*****EXECUTE ACTION: PUSHTHRUDR BOX3 D5-6 R5" in p.stdout


@pytest.mark.slow
def test_missing_world_or_domain_file_exits_66():
    for args in (["--world", "nope.lisp"], ["--domain", "nope.lisp"]):
        p = hairry("solve", "(inroom box3 r5)", *args)
        assert p.returncode == 66, (args, p.stderr)
        assert "nope.lisp: No such file" in p.stderr and "Traceback" not in p.stderr
