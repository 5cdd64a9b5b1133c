"""The `hairry` command: parse the command line, run the subcommand it names from one table, one exit-status policy.

No traceback reaches the user: `main` turns every HairryError into its message
(its status from options.exit_status), and Ctrl-C, a closed pipe or a bug into one line.
"""

import argparse
import os
import sys
from typing import Dict, List, Optional

from interpreter.cli import draw, export_pddl, lisp, plan, repl, solve
from interpreter.cli.options import EX_INTERRUPTED, EX_OK, EX_SOFTWARE, EX_USAGE, Command, add_lisp_limits, exit_status
from interpreter.lisp.errors import HairryError
from interpreter.lisp.interrupts import escaping_cause

# The subcommands, in the order `hairry --help` lists them.
COMMANDS: Dict[str, Command] = {
    "lisp": lisp.LISP,
    "run": lisp.RUN,
    "draw": draw.DRAW,
    "export-pddl": export_pddl.EXPORT_PDDL,
    "plan": plan.PLAN,
    "repl": repl.REPL,
    "solve": solve.SOLVE,
    "example": solve.EXAMPLE,
}


def default_command(args: argparse.Namespace) -> int:
    """What `hairry` with no subcommand does: the planning REPL on the default domain."""
    return repl.repl_command(args)


# ============================================================ main


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one subparser per command of COMMANDS."""
    parser = argparse.ArgumentParser(
        prog="hairry",
        description="Weissman's 1976 planner and its CONNIVER-style Lisp.",
    )
    add_lisp_limits(parser)
    # `hairry` alone is the planning REPL, so it takes the REPL's options too.
    repl.configure(parser)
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
        drop_stdout()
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


def drop_stdout() -> None:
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
