"""`hairry lisp` and `hairry run`: the Lisp's REPL, and a Lisp file evaluated."""

import argparse
import sys

from interpreter.cli.options import EX_OK, Command, add_lisp_limits, exit_status, make_interpreter
from interpreter.lisp.errors import HairryError
from interpreter.lisp.paths import read_input


def _configure_lisp(p: argparse.ArgumentParser) -> None:
    """Arguments of `hairry lisp`."""
    add_lisp_limits(p)


def lisp_command(args: argparse.Namespace) -> int:
    """Run the REPL on stdin."""
    from interpreter.lisp.repl import Repl

    return Repl(make_interpreter(args)).run()


def _configure_run(p: argparse.ArgumentParser) -> None:
    """Arguments of `hairry run`."""
    p.add_argument("file", metavar="FILE.lisp", help="the Lisp file to evaluate")
    add_lisp_limits(p)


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


LISP = Command("a read-eval-print loop for the bare Lisp (Ctrl-D leaves)", _configure_lisp, lisp_command)
RUN = Command("evaluate a Lisp file (exit 65 on a syntax error, 66 if unreadable, 70 on a run-time error)",
              _configure_run, run_command)
