"""The command line's Lisp limits and sandbox roots (issue 8): --max-eval-steps, --max-depth, --domain."""

import os
import shutil

import pytest

from interpreter import sandbox
from interpreter.cli import build_parser, main
from interpreter.evaluator import Interpreter

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LOOP = "(PROG () TOP (GO TOP))"
DEEP = "(DEFUN F (N) (F N)) (F 1)"


def run_file(tmp_path, capsys, text, *options, before=()):
    """`hairry [before] run [options] prog.lisp` in-process: (status, stdout, stderr)."""
    prog = tmp_path / "prog.lisp"
    prog.write_text(text)
    status = main([*before, "run", *options, str(prog)])
    out, err = capsys.readouterr()
    return status, out, err


def test_run_takes_the_evaluation_step_limit(tmp_path, capsys):
    """`hairry run --max-eval-steps N` stops an endless loop after N steps, with the option named."""
    status, _, err = run_file(tmp_path, capsys, LOOP, "--max-eval-steps", "500")
    assert status == 70
    assert "evaluation step limit of 500 reached: an endless loop? (--max-eval-steps N sets the limit)" in err


def test_the_limits_before_the_subcommand_count_too(tmp_path, capsys):
    """`hairry --max-depth N run` and `hairry --max-eval-steps N lisp` are not overridden by the subcommand's defaults."""
    status, _, err = run_file(tmp_path, capsys, DEEP, before=("--max-depth", "30"))
    assert status == 70 and "limit 30)" in err
    status, _, err = run_file(tmp_path, capsys, LOOP, before=("--max-eval-steps", "700"))
    assert status == 70 and "step limit of 700 reached" in err


def test_lisp_takes_the_evaluation_step_limit(capsys, monkeypatch):
    """The bare REPL stops a loop at --max-eval-steps and prompts again."""
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO(LOOP + "\n(PLUS 1 2)\n"))
    assert main(["lisp", "--max-eval-steps", "300"]) == 0
    out, err = capsys.readouterr()
    assert "step limit of 300 reached" in out + err
    assert "3" in out


@pytest.mark.parametrize("option", ["--max-eval-steps", "--max-depth"])
@pytest.mark.parametrize("value", ["0", "-5", "many"])
def test_a_limit_must_be_a_positive_whole_number(capsys, option, value):
    """A zero, negative or non-numeric limit is a usage error (64), not a Lisp that cannot evaluate."""
    assert main(["run", option, value, "x.lisp"]) == 64
    assert "positive whole number" in capsys.readouterr().err or value == "many"


def test_help_names_the_step_limit(capsys):
    """`hairry --help` and `hairry run --help` list --max-eval-steps with its default."""
    for argv in (["--help"], ["run", "--help"], ["lisp", "--help"]):
        assert main(argv) == 0
        assert "--max-eval-steps N" in capsys.readouterr().out
    assert "10000000" in build_parser().format_help()


def small_domain_in_two_directories(tmp_path):
    """The small floor plan split over two directories: b/floor.lisp LOADs ../a/rooms.lisp."""
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    shutil.copy(os.path.join(REPO, "domains", "small-floor-plan.lisp"), a / "rooms.lisp")
    (a / "marker.lisp").write_text(";; names directory a on the command line\n")
    (b / "floor.lisp").write_text('(LOAD "../a/rooms.lisp")\n')
    return a, b


def test_a_domain_file_may_load_from_the_directories_named_by_domain(tmp_path, capsys):
    """Every --domain FILE's directory is a root for Lisp LOADs while the command runs."""
    a, b = small_domain_in_two_directories(tmp_path)
    argv = ["plan", "(INROOM CRATE1 RD)", "--one-line",
            "--domain", os.path.join(REPO, "domains", "boxes-and-rooms.lisp"),
            "--domain", str(b / "floor.lisp")]
    # Without directory a on the command line, b's LOAD of ../a is refused...
    assert main(argv) == 70
    assert "LOAD refuses '../a/rooms.lisp'" in capsys.readouterr().err
    # ...naming a file there allows it.
    assert main(argv + ["--domain", str(a / "marker.lisp")]) == 0, capsys.readouterr().err
    assert "PUSH" in capsys.readouterr().out


def test_the_command_line_roots_last_only_while_the_command_runs(tmp_path, capsys):
    """After `main` returns, a new Interpreter no longer reaches the --domain directories."""
    a, _ = small_domain_in_two_directories(tmp_path)
    inside = {}

    def spy(args):
        lisp = Interpreter()
        inside["roots"] = sandbox.load_roots(lisp)
        lisp.eval_text(f'(LOAD "{a / "marker.lisp"}")')
        return 0

    from interpreter import cli

    cli.COMMANDS["spy-roots"] = cli.Command("test only", lambda p: None, spy)
    try:
        assert main(["--domain", str(a / "marker.lisp"), "spy-roots"]) == 0
    finally:
        del cli.COMMANDS["spy-roots"]
    assert os.path.realpath(a) in inside["roots"]
    assert os.path.realpath(a) not in sandbox.load_roots(Interpreter())
