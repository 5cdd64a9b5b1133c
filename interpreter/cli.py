"""The `hairry` command: subcommands registered in a table, one exit-status policy.

Exit statuses: 0 success, 64 usage, 65 syntax error, 66 missing input file,
70 run-time error, 130 interrupted.  No traceback reaches the user for a
mistake in their Lisp: `main` catches every HairryError.
"""

import argparse
import os
import sys
from typing import Callable, Dict, List, NamedTuple, Optional

from .errors import HairryError, InputFileError, LispRuntimeError, LispSyntaxError, PlanningError

EX_OK = 0
EX_USAGE = 64
EX_DATAERR = 65  # syntax error in the Lisp
EX_NOINPUT = 66  # input file missing or unreadable
EX_SOFTWARE = 70  # run-time error in the Lisp
EX_INTERRUPTED = 130


class Command(NamedTuple):
    """One subcommand: its help line, how to add its arguments, and what it runs."""

    help: str
    configure: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


# The subcommand table: the planner layer adds `plan`, `solve`, `example` with `command`.
COMMANDS: Dict[str, Command] = {}


def command(name: str, help: str, configure: Callable[[argparse.ArgumentParser], None] = lambda p: None):
    """Register the decorated `run(args) -> exit status` as subcommand `name`."""

    def register(run: Callable[[argparse.Namespace], int]):
        COMMANDS[name] = Command(help, configure, run)
        return run

    return register


def exit_status(err: HairryError) -> int:
    """The exit status for an error a user caused."""
    if isinstance(err, InputFileError):
        return EX_NOINPUT
    if isinstance(err, LispSyntaxError):
        return EX_DATAERR
    if isinstance(err, (LispRuntimeError, PlanningError)):
        return EX_SOFTWARE
    return 1


def make_interpreter(args: argparse.Namespace):
    """A fresh Lisp world configured from the common options."""
    from .evaluator import Interpreter

    interp = Interpreter()
    depth = getattr(args, "max_depth", None)
    if depth is not None:
        interp.max_depth = depth
    steps = getattr(args, "max_eval_steps", None)
    if steps is not None:
        interp.max_steps = steps
    return interp


def _positive(text: str) -> int:
    """An argparse type: a whole number of at least 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"{text} is not a positive whole number")
    return n


def add_domain_option(p: argparse.ArgumentParser) -> None:
    """Add --domain FILE (repeatable), the domain files a command loads instead of the default."""
    p.add_argument("--domain", action="append", metavar="FILE",
                   help="a domain file to load (repeatable; replaces the default "
                        "domains/boxes-and-rooms.lisp + domains/thesis-floor-plan.lisp)")


def add_lisp_limits(p: argparse.ArgumentParser) -> None:
    """--max-depth N and --max-eval-steps N, the Lisp evaluation limits (read them with make_interpreter)."""
    from .evaluator import DEFAULT_MAX_DEPTH, DEFAULT_MAX_STEPS

    # SUPPRESS: a subcommand's parser must not overwrite `hairry --max-depth N cmd` with None.
    p.add_argument("--max-depth", type=_positive, metavar="N", default=argparse.SUPPRESS,
                   help=f"limit on the depth of Lisp evaluation (default {DEFAULT_MAX_DEPTH})")
    p.add_argument("--max-eval-steps", type=_positive, metavar="N", default=argparse.SUPPRESS,
                   help=f"limit on the steps of each top-level Lisp evaluation (default {DEFAULT_MAX_STEPS})")


# ============================================================ subcommands


def _configure_lisp(p: argparse.ArgumentParser) -> None:
    """Arguments of `hairry lisp`."""
    add_lisp_limits(p)


@command("lisp", "a read-eval-print loop for the bare Lisp (Ctrl-D leaves)", _configure_lisp)
def lisp_command(args: argparse.Namespace) -> int:
    """Run the REPL on stdin."""
    from .repl import Repl

    return Repl(make_interpreter(args)).run()


def _configure_run(p: argparse.ArgumentParser) -> None:
    """Arguments of `hairry run`."""
    p.add_argument("file", metavar="FILE.lisp", help="the Lisp file to evaluate")
    add_lisp_limits(p)


@command("run", "evaluate a Lisp file (exit 65 on a syntax error, 70 on a run-time error)", _configure_run)
def run_command(args: argparse.Namespace) -> int:
    """Evaluate every form of a file."""
    from .repl import run_source

    try:
        with open(args.file, encoding="utf-8") as f:
            text = f.read()
    except OSError as exc:
        print(f"hairry: cannot open {args.file}: {exc.strerror or exc}", file=sys.stderr)
        return EX_NOINPUT
    except UnicodeDecodeError as exc:
        print(f"hairry: {args.file} is not UTF-8 text: {exc.reason}", file=sys.stderr)
        return EX_NOINPUT
    interp = make_interpreter(args)
    try:
        run_source(interp, text, args.file)
    except HairryError as err:
        sys.stdout.flush()
        print(err.format(interp.sources), file=sys.stderr)
        return exit_status(err)
    sys.stdout.flush()
    return EX_OK


def default_command(args: argparse.Namespace) -> int:
    """What `hairry` with no subcommand does: the planning REPL on the default domain."""
    from .planning_repl import repl_command

    return repl_command(args)


# ============================================================ main


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one subparser per registered command."""
    from . import draw_command, pddl_command, plan_command, planning_repl, run_command  # noqa: F401  -- they register commands

    parser = argparse.ArgumentParser(
        prog="hairry",
        description="Weissman's 1976 planner (HAIRRY-REASONER) and its CONNIVER-style Lisp.",
    )
    add_lisp_limits(parser)
    # `hairry` alone is the planning REPL, so it takes the REPL's options too.
    planning_repl.configure(parser)
    shared = {a.dest for a in parser._actions if a.option_strings}
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, cmd in COMMANDS.items():
        p = sub.add_parser(name, help=cmd.help, description=cmd.help)
        cmd.configure(p)
        p.set_defaults(run=cmd.run)
        _share_options(p, shared, frozenset())
    return parser


# A subcommand's own copy of a repeatable top-level option collects under this prefix, to be
# appended to the top-level list; the attribute _TAKES holds (prog, dests) of the subcommand run.
_LATER = "later_"
_TAKES = "_takes"


def _share_options(p: argparse.ArgumentParser, shared: set, above: frozenset) -> None:
    """Stop p's copies of top-level options overwriting `hairry OPTION COMMAND`; note what each command takes."""
    # A subparser parses into a fresh namespace that then overwrites the top-level one,
    # defaults included, so its copies get no default (SUPPRESS).
    takes = above | {a.dest for a in p._actions if a.option_strings}
    subcommands = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
    for action in p._actions:
        if action.dest in shared and action.option_strings:
            action.default = argparse.SUPPRESS
            if isinstance(action, argparse._AppendAction):
                action.dest = _LATER + action.dest
    for action in subcommands:
        for q in {id(q): q for q in action.choices.values()}.values():
            _share_options(q, shared, takes)
    p.set_defaults(**{_TAKES: (p.prog, takes)})


def _merge_shared(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """Join the top-level and subcommand values of shared options; a usage error for one the command ignores."""
    prog, takes = getattr(args, _TAKES, (parser.prog, None))  # bare `hairry` takes them all
    given = {}
    for action in parser._actions:
        if not action.option_strings:
            continue
        later = getattr(args, _LATER + action.dest, None)
        if later is not None:
            setattr(args, action.dest, (getattr(args, action.dest, None) or []) + later)
            delattr(args, _LATER + action.dest)
        value = getattr(args, action.dest, argparse.SUPPRESS)
        if value is argparse.SUPPRESS or value == action.default or value is None:
            continue
        given[action.dest] = action
        # --domain is never ignored: main makes each one's directory a root for Lisp LOADs.
        if takes is not None and action.dest not in takes and action.dest != "domain":
            parser.error(f"argument {action.option_strings[0]}: not an option of {prog}")
    # The subcommand's own exclusive group cannot see the top level's options.
    for group in parser._mutually_exclusive_groups:
        both = [a for a in group._group_actions if a.dest in given]
        if len(both) > 1:
            parser.error(f"argument {both[1].option_strings[0]}: not allowed with argument "
                         f"{both[0].option_strings[0]}")
    if hasattr(args, _TAKES):
        delattr(args, _TAKES)


def parse_args(argv: Optional[List[str]] = None) -> argparse.Namespace:
    """The options and arguments of a command line, shared options joined (SystemExit on a usage error)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    _merge_shared(parser, args)
    return args


def main(argv: Optional[List[str]] = None) -> int:
    """Parse the arguments, run the command, turn user errors into messages and exit statuses."""
    try:
        args = parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2 from argparse)
        code = exc.code if isinstance(exc.code, int) else EX_USAGE
        return EX_USAGE if code == 2 else code
    run = getattr(args, "run", None) or default_command
    from .sandbox import command_line_roots

    try:
        # Lisp LOADs may reach the directories of the domain files the user named.
        with command_line_roots(os.path.dirname(os.path.abspath(f)) for f in getattr(args, "domain", None) or []):
            return run(args)
    except HairryError as err:
        print(err.format(_sources_of(err)), file=sys.stderr)
        return exit_status(err)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EX_INTERRUPTED
    except BrokenPipeError:
        return EX_OK


def entry() -> int:
    """The `hairry` command: main, in a process of its own."""
    import gc

    # What is loaded by now lives as long as the process: out of the collector's walks
    # (about 1% of Example I's instructions).  Not in main: tests call it many times.
    gc.freeze()
    return main()


def _sources_of(err: HairryError):
    """A SourceTable able to show the error's line (read back from its file if need be)."""
    from .errors import SourceTable

    table = SourceTable()
    if err.pos is not None and not err.pos.file.startswith("<"):
        try:
            with open(err.pos.file, encoding="utf-8") as f:
                table.add(err.pos.file, f.read())
        except (OSError, UnicodeDecodeError):
            pass
    return table
