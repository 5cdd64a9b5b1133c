"""One table of exit statuses for every command, and the ways a command ends from outside.

Table-driven: each command with a number out of range (64), a file it cannot open or that
is not UTF-8 (66), a file whose contents it cannot use (65), an error of the Lisp or the
planning (70), an unmet goal (1); then Ctrl-C at any moment of start-up (130, one line),
a reader that closes the pipe early (quiet), bad bytes on stdin, a LOADed file whose last
form is open, a goal nested too deeply, and the bound on a whole run.
"""

import io
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

import pytest

from interpreter.cli.main import build_parser, main
from interpreter.cli.options import STATUSES

# Subprocesses, whole plannings and thousands of generated calls: out of the quick loop.
pytestmark = pytest.mark.slow

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HAIRRY = [sys.executable, "-m", "interpreter"]
GOAL = "(INROOM BOX3 R5)"


@pytest.fixture
def files(tmp_path):
    """Input files of every kind a command may be given: good, missing, not UTF-8, malformed."""
    (tmp_path / "latin1.lisp").write_bytes(b"(INROOM BOX3 R5) ; caf\xe9\n")
    (tmp_path / "world.lisp").write_text("FACT\n")           # a world lists ground facts, not atoms
    (tmp_path / "answers.txt").write_text("yes\nperhaps\n")  # an answer is yes or no
    (tmp_path / "none.txt").write_text("")                     # no answer at all
    (tmp_path / "syntax.lisp").write_text("(PLUS 1 2))\n")
    (tmp_path / "error.lisp").write_text("(CAR 'A)\n")
    (tmp_path / "ok.lisp").write_text("(PLUS 1 2)\n")
    return tmp_path


def run_main(argv, stdin="", monkeypatch=None):
    """main(argv) in process with stdin given: (status, stderr)."""
    monkeypatch.setattr("sys.stdin", io.StringIO(stdin))
    out, err = io.StringIO(), io.StringIO()
    monkeypatch.setattr("sys.stdout", out)
    monkeypatch.setattr("sys.stderr", err)
    return main(argv), err.getvalue()


BAD = "latin1.lisp"
MISSING = "no-such-file.lisp"

# (command line with {f} the files' directory, stdin, status, substring of stderr)
STATUS_TABLE = [
    # 64: a number out of its range, on every command that takes one
    (["--max-depth", "1000000000", "run", "{f}/ok.lisp"], "", 64, "out of range"),
    (["run", "--max-depth", "1000000000", "{f}/ok.lisp"], "", 64, "from 1 to 100000"),
    (["lisp", "--max-eval-steps", "0"], "", 64, "out of range"),
    (["plan", "--max-steps", "1e9", GOAL], "", 64, "not a positive whole number"),
    (["solve", "--max-seconds", "nan", GOAL], "", 64, "out of range"),
    (["solve", "--run-seconds", "-1", GOAL], "", 64, "out of range"),
    (["example", "1", "--max-depth", "1000000000"], "", 64, "out of range"),
    (["repl", "--max-steps", "-3"], "", 64, "out of range"),
    (["--max-depth", "99999999999999999999"], "", 64, "out of range"),
    (["draw", "floor", "--scale", "1e300", "-"], "", 64, "out of range"),
    (["draw", "plan", "--max-steps", "0", GOAL, "-"], "", 64, "out of range"),
    (["export-pddl", "--max-depth", "0", "out", "--goals", GOAL], "", 64, "out of range"),
    # 66: a file that is missing or not UTF-8
    (["run", "{f}/" + MISSING], "", 66, "cannot read the file"),
    (["run", "{f}/" + BAD], "", 66, "not UTF-8"),
    (["plan", "--domain", "{f}/" + MISSING, GOAL], "", 66, "cannot read the domain file"),
    (["plan", "--domain", "{f}/" + BAD, GOAL], "", 66, "not UTF-8"),
    (["solve", GOAL, "--domain", "{f}/" + MISSING], "", 66, "cannot read the domain file"),
    (["solve", GOAL, "--world", "{f}/" + BAD], "", 66, "not UTF-8"),
    (["solve", GOAL, "--answers", "{f}/" + BAD], "", 66, "not UTF-8"),
    (["repl", "--world", "{f}/" + BAD], "go\n", 66, "not UTF-8"),
    (["--answers", "{f}/" + BAD], "go\n", 66, "not UTF-8"),
    (["--domain", "{f}/" + MISSING], "go\n", 66, "cannot read the domain file"),
    (["draw", "floor", "--world", "{f}/" + BAD, "-"], "", 66, "not UTF-8"),
    (["draw", "floor", "--run", "{f}/" + BAD, "-"], "", 66, "not UTF-8"),
    (["draw", "floor", "--domain", "{f}/" + MISSING, "-"], "", 66, "cannot read the domain file"),
    (["draw", "plan", "--domain", "{f}/" + BAD, GOAL, "-"], "", 66, "not UTF-8"),
    (["export-pddl", "--domain", "{f}/" + BAD, "{f}/out", "--goals", GOAL], "", 66, "not UTF-8"),
    # 65: contents that cannot be used
    (["run", "{f}/syntax.lisp"], "", 65, "syntax.lisp:1:"),
    (["solve", GOAL, "--world", "{f}/world.lisp"], "", 65, "world.lisp:1:1: a world lists ground facts"),
    (["solve", GOAL, "--answers", "{f}/answers.txt"], "", 65, "answers.txt:2:1: an answer must be yes or no"),
    (["repl", "--world", "{f}/world.lisp"], "go\n", 65, "world.lisp:1:1:"),
    (["--answers", "{f}/answers.txt"], "go\n", 65, "answers.txt:2:1:"),
    (["draw", "floor", "--world", "{f}/world.lisp", "-"], "", 65, "world.lisp:1:1:"),
    # 70: an error of the Lisp program or the planning
    (["run", "{f}/error.lisp"], "", 70, "error.lisp:1:1: CAR of a non-list"),
    (["plan", "(FLY BOX3)"], "", 70, "unknown predicate FLY"),
    (["solve", "(FLY BOX3)"], "", 70, "unknown predicate FLY"),
    (["draw", "plan", "(FLY BOX3)", "-"], "", 70, "unknown predicate FLY"),
    # 1: a goal left unmet (here: the robot's questions find no answer)
    (["solve", "(INROOM BOX1 R5)", "--answers", "{f}/none.txt"], "", 1, "ran out"),
    # 0
    (["run", "{f}/ok.lisp"], "", 0, ""),
    (["lisp"], "(PLUS 1 2)\n", 0, ""),
]


@pytest.mark.parametrize("argv, stdin, status, message", STATUS_TABLE,
                         ids=[" ".join(a).replace("{f}/", "") for a, *_ in STATUS_TABLE])
def test_every_command_ends_with_the_status_of_the_table(files, monkeypatch, argv, stdin, status, message):
    """Each way a command can end has the status STATUSES gives it, with a message and no traceback."""
    got, err = run_main([a.replace("{f}", str(files)) for a in argv], stdin, monkeypatch)
    assert got == status, err
    assert message in err
    assert "Traceback" not in err and "internal error" not in err


def test_the_readme_shows_the_table_of_statuses():
    """README.md's table of exit statuses is the one the code enforces, row for row."""
    with open(os.path.join(REPO, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    rows = re.findall(r"^\| (\d+) \| (.+) \|$", readme, re.M)
    assert [(int(n), text) for n, text in rows] == list(STATUSES)


def all_parsers(parser):
    """The parser and every subcommand's parser, nested ones included."""
    import argparse
    yield parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for p in {id(p): p for p in action.choices.values()}.values():
                yield from all_parsers(p)


def test_every_numeric_option_states_its_range():
    """The help of every option that takes a number says from what to what (and the default)."""
    seen = 0
    for parser in all_parsers(build_parser()):
        for action in parser._actions:
            if action.metavar in ("N", "S") and not action.choices:  # (--example N has its choices)
                seen += 1
                assert re.search(r"from [\d.]+ to [\d.]+", action.help), (parser.prog, action.option_strings)
    assert seen >= 20


# ============================================================ input the REPLs must not swallow


def test_an_open_form_in_a_loaded_file_does_not_swallow_the_lisp_repls_next_lines(tmp_path, monkeypatch):
    """After LOADing a file whose last form is open, `hairry lisp` reports it (file, line, column) and goes on."""
    (tmp_path / "f.lisp").write_text("(DEFUN G () 1)\n(PLUS 1\n")
    monkeypatch.chdir(tmp_path)
    out, err = io.StringIO(), io.StringIO()
    monkeypatch.setattr("sys.stdin", io.StringIO('(LOAD "f.lisp")\n(PLUS 2 3)\n(TIMES 4 5)\n'))
    monkeypatch.setattr("sys.stdout", out)
    monkeypatch.setattr("sys.stderr", err)
    assert main(["lisp"]) == 0
    assert out.getvalue().split() == ["5", "20"]
    assert err.getvalue().count("f.lisp:2:1: unclosed '(' at end of input") == 1


def test_an_open_form_in_a_loaded_file_does_not_swallow_the_planning_repls_next_lines(tmp_path, monkeypatch):
    """The same at hairry>: the LOAD's error once, then each following line runs."""
    from interpreter.cli.repl import PlanningRepl

    (tmp_path / "f.lisp").write_text("(PLUS 1\n")
    monkeypatch.chdir(tmp_path)
    out, err = io.StringIO(), io.StringIO()
    lines = 'go\n(LOAD "f.lisp")\n(PLUS 2 3)\n(TIMES 4 5)\n'
    assert PlanningRepl(stdin=io.StringIO(lines), stdout=out, stderr=err).run() == 0
    assert "hairry> (PLUS 2 3)\n5\nhairry> (TIMES 4 5)\n20\n" in out.getvalue()
    assert err.getvalue().count("f.lisp:1:1: unclosed '(' at end of input") == 1


# ============================================================ goals too big for the planner


DEEP = "(INROOM " * 20000 + "BOX3" + ")" * 20000


@pytest.mark.parametrize("argv", [["plan", DEEP], ["solve", DEEP], ["draw", "plan", DEEP, "-"],
                                  ["plan", "(INROOM " * 10000 + "X" + ")" * 10000],
                                  ["plan", "(INROOM " + "BOX3 " * 20000 + ")"]])
def test_a_goal_too_deep_or_too_long_is_refused_where_it_enters_the_planner(monkeypatch, argv):
    """plan, solve and draw plan refuse it with a positioned message, never a crash or a Python repr."""
    status, err = run_main(argv, "", monkeypatch)
    assert status == 70
    assert err.startswith("<goal 1>:1:1: a goal ")
    assert "<Cons" not in err and "Traceback" not in err


def test_a_goal_too_deep_is_refused_at_the_planning_repls_prompt():
    """At >>> the goal is reported and left out; the session goes on."""
    from interpreter.cli.repl import PlanningRepl

    out, err = io.StringIO(), io.StringIO()
    assert PlanningRepl(stdin=io.StringIO(DEEP + "\ngo\n(PLUS 1 2)\n"), stdout=out, stderr=err).run() == 0
    assert "<stdin>:1:1: a goal nested more than 100 lists deep cannot be planned" in err.getvalue()
    assert "<Cons" not in err.getvalue()
    assert "hairry> (PLUS 1 2)\n3\n" in out.getvalue()


# ============================================================ a whole run's bound


def test_solve_stops_a_run_at_its_cpu_time_bound(monkeypatch):
    """--run-seconds bounds the whole run: past it the run stops, goals unmet (status 1), with a message."""
    goals = ["(INROOM BOX3 R5)", "(INROOM BOX1 R5)", "(INROOM BOX2 R2)"]
    status, err = run_main(["solve", *goals, "--world", os.path.join(REPO, "domains/worlds/example-1.lisp"),
                            "--run-seconds", "0.05"], "", monkeypatch)
    assert status == 1
    assert "the run reached its bound of 0.05 CPU seconds and was stopped" in err
    assert "Traceback" not in err


def test_the_default_bound_on_a_run_grows_with_its_goals_and_is_in_the_help(capsys):
    """Without --run-seconds a run of many goals is still bounded; --help says how."""
    from interpreter.cli.solve import default_run_seconds
    assert default_run_seconds(1) < default_run_seconds(10) <= default_run_seconds(1000) <= 1800
    assert main(["solve", "--help"]) == 0
    assert "--run-seconds S" in capsys.readouterr().out


# ============================================================ the process: stdin, pipes, Ctrl-C


def process(args, env=None, **kw):
    """`python -m interpreter ARGS` as a process."""
    env = dict(os.environ, PYTHONPATH=REPO, **(env or {}))
    return subprocess.Popen([*HAIRRY, *args], cwd=REPO, env=env, **kw)


@pytest.mark.parametrize("encoding", ["utf-8:strict", "utf-8"])
def test_bytes_on_stdin_that_are_not_utf8_are_read_as_replacement_characters(encoding):
    """A bad byte on stdin is read as U+FFFD (the REPL reports it like any other input) and the session goes on."""
    p = process(["lisp"], {"PYTHONIOENCODING": encoding}, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=subprocess.PIPE)
    out, err = p.communicate(b"(PLUS 1 2)\n(CAR '\xff\xfe)\n(PLUS 3 4)\n", timeout=120)
    assert p.returncode == 0, err
    assert out.decode().split() == ["3", "7"]
    assert "\ufffd" in err.decode() and b"Traceback" not in err


@pytest.mark.parametrize("args, stdin", [
    (["example", "1"], b""),
    (["plan", GOAL], b""),
    (["run", "lib/../domains/boxes-and-rooms.lisp"], None),
    (["lisp"], b"(PLUS 1 2)\n" * 5000),
    ([], b"(inroom box3 r5)\ngo\nreview\nhistory\nhelp\n"),
    (["draw", "floor", "-"], b""),
    (["export-pddl", "--help"], b""),
])
def test_a_pipe_closed_early_is_not_an_error(args, stdin):
    """`hairry ... | head -c 1`: the command ends quietly, status 0, whatever it was writing."""
    if args[:1] == ["run"]:  # a file that prints a great deal
        fd, path = tempfile.mkstemp(suffix=".lisp")
        os.write(fd, b"(PROG (N) (SETQ N 0) L (PRINT N) (SETQ N (PLUS N 1)) (COND ((LESSP N 100000) (GO L))))")
        os.close(fd)
        args = ["run", path]
    p = process(args, stdin=subprocess.PIPE if stdin is not None else subprocess.DEVNULL,
                stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if stdin:
        p.stdin.write(stdin)
        p.stdin.close()
    p.stdout.read(1)
    p.stdout.close()
    err = p.stderr.read()
    assert p.wait(timeout=120) == 0, err
    assert err == b""


def python_start_up_seconds():
    """How long this machine's Python takes to start before any of hairry's code runs (the slowest of 3)."""
    times = []
    for _ in range(3):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], check=True)
        times.append(time.perf_counter() - start)
    return max(times)


def test_ctrl_c_at_any_moment_of_start_up_is_status_130_and_one_line(tmp_path):
    """SIGINT at increasing delays, the Hy files' first load included: status 130, stderr 'interrupted'."""
    base = python_start_up_seconds()
    ours = 0
    for i, delay in enumerate([0.05, 0.15, 0.3, 0.6, 1.0, 1.6, 2.5, 4.0]):
        # A fresh bytecode cache: Hy compiles the planner again, the slow first load.
        env = {"PYTHONPYCACHEPREFIX": str(tmp_path / f"cache{i}")}
        p = process(["plan", GOAL], env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        time.sleep(base + delay)
        p.send_signal(signal.SIGINT)
        err = p.stderr.read().decode()
        status = p.wait(timeout=120)
        if status == 0 and err == "":  # it finished before the signal came
            continue
        if "interrupted" not in err and "/interpreter/" not in err:
            continue  # it came in Python's own start-up (site, runpy), before any of hairry's code ran
        ours += 1
        assert (status, err) == (130, "interrupted\n"), delay
    assert ours >= 4
