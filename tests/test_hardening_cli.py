"""The command line's Lisp limits and sandbox roots (issue 8): --max-eval-steps, --max-depth, --domain."""

import os
import shutil

import pytest

from interpreter.lisp import sandbox
from interpreter.cli.main import build_parser, main
from interpreter.conniver import Interpreter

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
    for argv in (["--help"], ["run", "--help"], ["lisp", "--help"], ["export-pddl", "--help"],
                 ["draw", "floor", "--help"], ["draw", "plan", "--help"]):
        assert main(argv) == 0
        out = capsys.readouterr().out
        assert "--max-eval-steps N" in out and "--max-depth N" in out, argv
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


@pytest.mark.slow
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

    from interpreter.cli import main as cli
    from interpreter.cli.options import Command

    cli.COMMANDS["spy-roots"] = Command("test only", lambda p: None, spy)
    try:
        assert main(["--domain", str(a / "marker.lisp"), "spy-roots"]) == 0
    finally:
        del cli.COMMANDS["spy-roots"]
    assert os.path.realpath(a) in inside["roots"]
    assert os.path.realpath(a) not in sandbox.load_roots(Interpreter())


# ---------------------------------------------------------- options before and after the subcommand

# Each subcommand that shares options with `hairry` alone: (the words naming it, the arguments
# after the options, the shared options it takes as (option, value, attribute, parsed value)).
DOMAIN_OPT = ("--domain", "d.lisp", "domain", ["d.lisp"])
WORLD_OPT = ("--world", "w.lisp", "world", "w.lisp")
STEPS_OPT = ("--max-steps", "5", "max_steps", 5)
LIMITS = [("--max-depth", "40", "max_depth", 40), ("--max-eval-steps", "700", "max_eval_steps", 700)]
SHARING = {
    "plan": (["plan"], ["(INROOM BOX3 R5)"], [DOMAIN_OPT, STEPS_OPT, *LIMITS]),
    "solve": (["solve"], ["(INROOM BOX3 R5)"],
              [DOMAIN_OPT, WORLD_OPT, ("--clock", None, "clock", True), STEPS_OPT, *LIMITS]),
    "solve --answers": (["solve"], ["(INROOM BOX3 R5)"], [("--answers", "a.txt", "answers", "a.txt")]),
    "example": (["example"], ["1"], [("--clock", None, "clock", True), STEPS_OPT, *LIMITS]),
    "repl": (["repl"], [], [DOMAIN_OPT, WORLD_OPT, ("--clock", None, "clock", True), STEPS_OPT, *LIMITS]),
    "run": (["run"], ["prog.lisp"], LIMITS),
    "lisp": (["lisp"], [], LIMITS),
    "draw floor": (["draw", "floor"], ["out.svg"], [DOMAIN_OPT, WORLD_OPT, *LIMITS]),
    "draw plan": (["draw", "plan"], ["(INROOM BOX3 R5)", "out.svg"], [DOMAIN_OPT, STEPS_OPT, *LIMITS]),
    "export-pddl": (["export-pddl"], ["outdir", "--goals", "(INROOM BOX3 R5)"], [DOMAIN_OPT, WORLD_OPT, *LIMITS]),
}


def option_words(options):
    """The command-line words of (option, value, ...) tuples; a value of None is a flag."""
    return [w for opt, value, *_ in options for w in ([opt] if value is None else [opt, value])]


@pytest.mark.parametrize("name", sorted(SHARING))
@pytest.mark.parametrize("where", ["before", "after"])
def test_shared_options_count_before_and_after_the_subcommand(name, where):
    """`hairry OPTIONS COMMAND` means what `hairry COMMAND OPTIONS` does: no subcommand default overwrites them."""
    from interpreter.cli.main import parse_args

    words, rest, options = SHARING[name]
    opts = option_words(options)
    argv = [*opts, *words, *rest] if where == "before" else [*words, *opts, *rest]
    args = parse_args(argv)
    for _, _, attr, value in options:
        assert getattr(args, attr) == value, (argv, attr)


@pytest.mark.parametrize("name", sorted(SHARING))
def test_shared_options_left_out_keep_their_defaults(name):
    """Without the options, each command sees the top-level defaults (no domain, the planner's steps left to the floor plan)."""
    from interpreter.cli.main import parse_args
    from interpreter.cli.options import make_interpreter
    from interpreter.lisp.evaluator import DEFAULT_MAX_DEPTH, DEFAULT_MAX_STEPS

    words, rest, options = SHARING[name]
    args = parse_args([*words, *rest])
    attrs = {attr for _, _, attr, _ in options}
    if "domain" in attrs:
        assert args.domain is None
    if "max_steps" in attrs:
        assert args.max_steps is None
    lisp = make_interpreter(args)
    assert (lisp.max_depth, lisp.max_steps) == (DEFAULT_MAX_DEPTH, DEFAULT_MAX_STEPS)


def test_domains_before_and_after_the_subcommand_are_all_loaded():
    """--domain is repeatable on both sides of the subcommand: the files are taken in command-line order."""
    from interpreter.cli.main import parse_args

    args = parse_args(["--domain", "a.lisp", "plan", "--domain", "b.lisp", "(G)", "--domain", "c.lisp"])
    assert args.domain == ["a.lisp", "b.lisp", "c.lisp"]
    assert parse_args(["--domain", "a.lisp", "draw", "plan", "(G)", "--domain", "b.lisp", "o.svg"]).domain \
        == ["a.lisp", "b.lisp"]


def test_the_subcommand_s_value_of_a_single_option_wins():
    """`hairry --max-steps 5 plan --max-steps 7`: the later, the subcommand's, as with any option given twice."""
    from interpreter.cli.main import parse_args

    assert parse_args(["--max-steps", "5", "plan", "--max-steps", "7", "(G)"]).max_steps == 7


@pytest.mark.parametrize("argv, message", [
    (["--clock", "plan", "(G)"], "argument --clock: not an option of hairry plan"),
    (["--world", "w.lisp", "lisp"], "argument --world: not an option of hairry lisp"),
    (["--answers", "a.txt", "draw", "floor", "o.svg"], "argument --answers: not an option of hairry draw floor"),
    (["--max-steps", "5", "draw", "floor", "o.svg"], "argument --max-steps: not an option of hairry draw floor"),
    (["--max-steps", "5", "export-pddl", "out", "--goals", "(G)"],
     "argument --max-steps: not an option of hairry export-pddl"),
    (["--world", "w.lisp", "solve", "--answers", "a.txt", "(G)"],
     "argument --answers: not allowed with argument --world"),
    (["--answers", "a.txt", "repl", "--world", "w.lisp"], "argument --answers: not allowed with argument --world"),
])
def test_an_option_before_a_subcommand_that_ignores_it_is_a_usage_error(capsys, argv, message):
    """An option the subcommand would drop, or one its own exclusive group forbids, exits 64 with argparse's message."""
    assert main(argv) == 64
    assert message in capsys.readouterr().err


def test_example_refuses_a_domain_given_before_it(capsys):
    """`hairry --domain F example 1` says the example runs on the default domain instead of ignoring F."""
    assert main(["--domain", os.path.join(REPO, "domains", "small-floor-plan.lisp"), "example", "1"]) == 70
    assert "example runs on the default domain" in capsys.readouterr().err


def test_max_steps_before_plan_reaches_the_planner(capsys):
    """`hairry --max-steps 1 plan G` stops the search after one step (it was 20000, silently)."""
    assert main(["--max-steps", "1", "plan", "(INROOM BOX3 R5)"]) == 70
    assert "search limit of 1 steps reached" in capsys.readouterr().err


# ---------------------------------------------------------- the Lisp limits reach the planning commands


def runaway_domain(tmp_path, text):
    """A domain file whose loading never ends by itself."""
    path = tmp_path / "runaway.lisp"
    path.write_text(text + "\n")
    return str(path)


# Each command that loads a domain: (the words naming it, its arguments after the options, given the
# temporary directory).  What it would write is named OUT...: a runaway domain must leave none.
LOADING = {
    "plan": (["plan"], lambda tmp: ["(INROOM BOX3 R5)"]),
    "solve": (["solve"], lambda tmp: ["(INROOM BOX3 R5)", "--answers", str(answers_file(tmp))]),
    "draw floor": (["draw", "floor"], lambda tmp: [str(tmp / "OUT.svg")]),
    "draw plan": (["draw", "plan"], lambda tmp: ["(INROOM BOX3 R5)", str(tmp / "OUT.svg")]),
    "export-pddl": (["export-pddl"], lambda tmp: [str(tmp / "OUT"), "--goals", "(INROOM BOX3 R5)"]),
}


def answers_file(tmp_path):
    """A script of answers for solve."""
    answers = tmp_path / "answers.txt"
    answers.write_text("yes\n")
    return answers


def runaway_run(tmp_path, capsys, name, text, options, where="after"):
    """`hairry [options] COMMAND [options] ARGS` with a runaway --domain: (status, stderr); checks no OUT, no traceback."""
    words, rest = LOADING[name]
    opts = ["--domain", runaway_domain(tmp_path, text), *options]
    argv = [*opts, *words, *rest(tmp_path)] if where == "before" else [*words, *opts, *rest(tmp_path)]
    status = main(argv)
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert not any(p.name.startswith("OUT") for p in tmp_path.iterdir())
    return status, err


@pytest.mark.parametrize("command", sorted(LOADING))
@pytest.mark.parametrize("where", ["before", "after"])
def test_a_runaway_domain_loop_stops_at_max_eval_steps(tmp_path, capsys, command, where):
    """`hairry COMMAND --domain LOOP --max-eval-steps N`: the domain's endless loop stops after N steps, positioned."""
    status, err = runaway_run(tmp_path, capsys, command, LOOP, ["--max-eval-steps", "600"], where)
    assert status == 70
    assert "evaluation step limit of 600 reached: an endless loop? (--max-eval-steps N sets the limit)" in err
    assert "runaway.lisp:1:14:" in err


@pytest.mark.parametrize("command", sorted(LOADING))
def test_a_runaway_domain_recursion_stops_at_max_depth(tmp_path, capsys, command):
    """`hairry COMMAND --max-depth N` stops a domain's endless recursion at depth N, positioned."""
    status, err = runaway_run(tmp_path, capsys, command, DEEP, ["--max-depth", "40"])
    assert status == 70
    assert "evaluation too deep (limit 40): an endless recursion? (--max-depth N sets the limit)" in err
    assert "runaway.lisp:1:14:" in err


@pytest.mark.slow
@pytest.mark.parametrize("argv", [["example", "1", "--max-eval-steps", "50"], ["--max-eval-steps", "50", "example", "1"],
                                  ["draw", "floor", "--example", "1", "--max-eval-steps", "50", "-"]])
def test_example_takes_the_evaluation_step_limit(capsys, argv):
    """`hairry example N` and `draw floor --example N` with --max-eval-steps run the default domain under the limit (50 steps are too few to load it)."""
    assert main(argv) == 70
    assert "evaluation step limit of 50 reached" in capsys.readouterr().err


@pytest.mark.slow
@pytest.mark.parametrize("before", [True, False])
def test_the_planning_repl_takes_the_evaluation_step_limit(tmp_path, capsys, monkeypatch, before):
    """`hairry --max-eval-steps N` and `hairry repl --max-eval-steps N`: the domain and typed Lisp run under N."""
    import io

    opts = ["--max-eval-steps", "600", "--domain", runaway_domain(tmp_path, LOOP)]
    monkeypatch.setattr("sys.stdin", io.StringIO(""))
    assert main(opts if before else ["repl", *opts]) == 70
    assert "step limit of 600 reached" in capsys.readouterr().err
    # On the default domain, a loop typed at hairry> stops too, and the REPL goes on.
    monkeypatch.setattr("sys.stdin", io.StringIO("go\n" + LOOP + "\n(PLUS 1 2)\n"))
    assert main(["--max-eval-steps", "20000"] if before else ["repl", "--max-eval-steps", "20000"]) == 0
    out, err = capsys.readouterr()
    assert "step limit of 20000 reached" in out + err
    assert "\n3\n" in out or out.rstrip().endswith("3")
