"""The `hairry` command: subcommands registered in a table, one exit-status policy.

Every command ends with a status of STATUSES, and `exit_status` is the one place that
maps an error to its status.  No traceback reaches the user: `main` turns every
HairryError into its message, and Ctrl-C, a closed pipe or a bug into one line.
"""

import argparse
import os
import sys
from typing import Callable, Dict, List, NamedTuple, Optional

from interpreter.world.answers import EndOfAnswers
from interpreter.lisp.errors import HairryError, InputDataError, InputFileError, LispSyntaxError
from interpreter.lisp.interrupts import escaping_cause
from interpreter.lisp.paths import read_input

EX_OK = 0
EX_UNMET = 1
EX_USAGE = 64
EX_DATAERR = 65
EX_NOINPUT = 66
EX_SOFTWARE = 70
EX_INTERRUPTED = 130

# The exit statuses of every command (sysexits.h's numbers where it has one); README.md shows this table.
STATUSES = (
    (EX_OK, "done: the program ran, every goal holds (or --help)"),
    (EX_UNMET, "a goal is left unmet: the run ended without it, ran out of answers, or reached --run-seconds"),
    (EX_USAGE, "usage: an unknown command or option, or an option's value out of its range"),
    (EX_DATAERR, "bad input data: a syntax error in Lisp, a malformed world or answers file"),
    (EX_NOINPUT, "cannot open input: a file named on the command line is missing, unreadable or not UTF-8"),
    (EX_SOFTWARE, "error in the Lisp program or the planning: a run-time error, a bad goal, a search limit"),
    (EX_INTERRUPTED, "interrupted by Ctrl-C"),
)

class RunLimitError(HairryError):
    """A whole run reached its --run-seconds bound; its goals are left unmet (exit 1)."""


# Error kind -> status, the first that matches; any other HairryError is EX_SOFTWARE.
_ERROR_STATUS = (
    (InputFileError, EX_NOINPUT),
    (LispSyntaxError, EX_DATAERR),
    (InputDataError, EX_DATAERR),
    (EndOfAnswers, EX_UNMET),
    (RunLimitError, EX_UNMET),
)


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
    for kind, status in _ERROR_STATUS:
        if isinstance(err, kind):
            return status
    return EX_SOFTWARE


def check_readable(paths, what: str) -> None:
    """InputFileError (exit 66) unless every path (None ones skipped) is a readable UTF-8 file."""
    for path in paths or ():
        if path is not None:
            read_input(path, what)


def make_interpreter(args: argparse.Namespace):
    """A fresh Lisp world configured from the common options."""
    from interpreter.conniver import Interpreter

    interp = Interpreter()
    depth = getattr(args, "max_depth", None)
    if depth is not None:
        interp.max_depth = depth
    steps = getattr(args, "max_eval_steps", None)
    if steps is not None:
        interp.max_steps = steps
    return interp


def _number(kind: type, low, high) -> Callable[[str], object]:
    """An argparse type: a number of `kind` (int or float) from low to high, else a usage error."""
    what = ("a positive whole number" if low == 1 else "a whole number") if kind is int else "a number"

    def parse(text: str):
        try:
            n = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {what}") from None
        if not low <= n <= high:  # also refuses nan
            raise argparse.ArgumentTypeError(f"{text} is out of range: give {what} from {low} to {high}")
        return n

    return parse


def add_number(p, flag: str, kind: type, low, high, help: str, default=argparse.SUPPRESS, metavar: str = "N",
               shown_default=None) -> None:
    """Add a numeric option whose range (and default) its help states; a value outside it is a usage error."""
    shown = default if shown_default is None else shown_default
    tail = f"{low} to {high}" + ("" if shown is argparse.SUPPRESS else f"; default {shown}")
    p.add_argument(flag, type=_number(kind, low, high), default=default, metavar=metavar,
                   help=f"{help} ({metavar} from {tail})")


def add_search_limit(p: argparse.ArgumentParser, each: str = "") -> None:
    """--max-steps N, the planner's search limit in steps."""
    add_number(p, "--max-steps", int, 1, 100_000_000, f"the planner's search limit in steps{each}",
               default=20000)


def add_domain_option(p: argparse.ArgumentParser) -> None:
    """Add --domain FILE (repeatable), the domain files a command loads instead of the default."""
    p.add_argument("--domain", action="append", metavar="FILE",
                   help="a domain file to load (repeatable; replaces the default "
                        "domains/boxes-and-rooms.lisp + domains/thesis-floor-plan.lisp)")


def add_lisp_limits(p: argparse.ArgumentParser) -> None:
    """--max-depth N and --max-eval-steps N, the Lisp evaluation limits (read them with make_interpreter)."""
    from interpreter.lisp.evaluator import DEFAULT_MAX_DEPTH, DEFAULT_MAX_STEPS

    # SUPPRESS: a subcommand's parser must not overwrite `hairry --max-depth N cmd` with None.
    add_number(p, "--max-depth", int, 1, 100_000, "limit on the depth of Lisp evaluation",
               shown_default=DEFAULT_MAX_DEPTH)
    add_number(p, "--max-eval-steps", int, 1, 10**12, "limit on the steps of each top-level Lisp evaluation",
               shown_default=DEFAULT_MAX_STEPS)


# ============================================================ subcommands


def _configure_lisp(p: argparse.ArgumentParser) -> None:
    """Arguments of `hairry lisp`."""
    add_lisp_limits(p)


@command("lisp", "a read-eval-print loop for the bare Lisp (Ctrl-D leaves)", _configure_lisp)
def lisp_command(args: argparse.Namespace) -> int:
    """Run the REPL on stdin."""
    from interpreter.lisp.repl import Repl

    return Repl(make_interpreter(args)).run()


def _configure_run(p: argparse.ArgumentParser) -> None:
    """Arguments of `hairry run`."""
    p.add_argument("file", metavar="FILE.lisp", help="the Lisp file to evaluate")
    add_lisp_limits(p)


@command("run", "evaluate a Lisp file (exit 65 on a syntax error, 66 if unreadable, 70 on a run-time error)",
         _configure_run)
def run_command(args: argparse.Namespace) -> int:
    """Evaluate every form of a file."""
    from interpreter.lisp.repl import run_source

    text = read_input(args.file, "file")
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
    from interpreter.cli.repl import repl_command

    return repl_command(args)


# ============================================================ main


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one subparser per registered command."""
    from interpreter.cli import draw as draw_command, export_pddl as pddl_command, plan as plan_command, repl as planning_repl, solve as run_command  # noqa: F401  -- they register commands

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
    """Parse the arguments, run the command, turn every way it ends into a message and an exit status."""
    try:
        try:
            return _run(argv)
        except HairryError as err:
            _say(err.format(_sources_of(err)))
            return exit_status(err)
        except Exception as exc:
            cause = escaping_cause(exc)  # a Ctrl-C or closed pipe that a library wrapped in its own error
            if cause is None:
                return _internal_error(exc)
            raise cause from None
    except KeyboardInterrupt:
        _say("interrupted")
        return EX_INTERRUPTED
    except BrokenPipeError:
        # The reader of our output has gone (`hairry example 1 | head`): nothing is wrong.
        _drop_stdout()
        return EX_OK


def _run(argv: Optional[List[str]]) -> int:
    """Parse the arguments and run the command."""
    try:
        args = parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2 from argparse)
        code = exc.code if isinstance(exc.code, int) else EX_USAGE
        return EX_USAGE if code == 2 else code
    run = getattr(args, "run", None) or default_command
    from interpreter.lisp.sandbox import command_line_roots

    # Lisp LOADs may reach the directories of the domain files the user named.
    with command_line_roots(os.path.dirname(os.path.abspath(f)) for f in getattr(args, "domain", None) or []):
        return run(args)


def _say(text: str) -> None:
    """One message on stderr; a Ctrl-C or a closed stderr while writing it does not stop the exit."""
    try:
        sys.stdout.flush()
    except (OSError, ValueError, KeyboardInterrupt):
        pass
    try:
        print(text, file=sys.stderr)
    except (OSError, ValueError, KeyboardInterrupt):
        pass


def _internal_error(exc: Exception) -> int:
    """A bug of hairry's: one line (the traceback too with HAIRRY_TRACEBACK=1), status 70."""
    if os.environ.get("HAIRRY_TRACEBACK") == "1":
        import traceback
        _say("".join(traceback.format_exception(exc)).rstrip("\n"))
    _say(f"hairry: internal error: {type(exc).__name__}: {exc} (HAIRRY_TRACEBACK=1 shows where)")
    return EX_SOFTWARE


def _drop_stdout() -> None:
    """Point stdout at the null device, so that writing out what is left at exit cannot fail."""
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, sys.stdout.fileno())
        os.close(null)
    except (OSError, ValueError, AttributeError):  # not a real file (a test's capture)
        pass


def _forgiving_stdio() -> None:
    """Read stdin's bytes that are not UTF-8 (or the locale's encoding) as U+FFFD; write what cannot be shown escaped."""
    for stream, errors in ((sys.stdin, "replace"), (sys.stdout, "backslashreplace"), (sys.stderr, "backslashreplace")):
        try:
            stream.reconfigure(errors=errors)
        except (AttributeError, ValueError, OSError):  # closed, or not a text file of the process
            pass


def entry() -> int:
    """The `hairry` command: main, in a process of its own; Ctrl-C at any moment is status 130 and one line."""
    import gc
    import signal

    status = EX_INTERRUPTED
    try:
        _forgiving_stdio()
        # What is loaded by now lives as long as the process: out of the collector's walks
        # (about 1% of Example I's instructions).  Not in main: tests call it many times.
        gc.freeze()
        status = main()
    except KeyboardInterrupt:  # between the steps main guards
        _say("interrupted")
    finally:
        # The process is ending: a Ctrl-C now would only interrupt its exit with a traceback.
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    return status


def _sources_of(err: HairryError):
    """A SourceTable able to show the error's line (read back from its file if need be)."""
    from interpreter.lisp.errors import SourceTable

    table = SourceTable()
    if err.pos is not None and not err.pos.file.startswith("<"):
        try:
            with open(err.pos.file, encoding="utf-8") as f:
                table.add(err.pos.file, f.read())
        except (OSError, UnicodeDecodeError):
            pass
    return table
