"""What every command module shares: the exit statuses, the common options, the Lisp world they start from.

Every command ends with a status of STATUSES, and `exit_status` is the one place that
maps an error to its status.  Each command module describes its commands as `Command`
records; main.py lists them in its table.
"""

import argparse
from typing import Callable, NamedTuple

from interpreter.world.answers import EndOfAnswers
from interpreter.lisp.errors import HairryError, InputDataError, InputFileError, LispSyntaxError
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


# How the default search limits grow with the floor plan, for the help texts
# (Session.scaled, the policy's limit_places).
SCALED = "on up to 14 places, times places/14 on more"


def add_search_limit(p: argparse.ArgumentParser, each: str = "") -> None:
    """--max-steps N, the planner's search limit in steps (None when not given: the session's, by the floor plan)."""
    add_number(p, "--max-steps", int, 1, 100_000_000, f"the planner's search limit in steps{each}",
               default=None, shown_default=f"20000 {SCALED}")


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


def add_planning_options(p: argparse.ArgumentParser) -> None:
    """--thesis and --trace N, the planning system's policy and trace (read them with planning_options)."""
    # SUPPRESS: a subcommand's parser must not overwrite `hairry --thesis cmd` with its default.
    p.add_argument("--thesis", action="store_true", default=argparse.SUPPRESS,
                   help="run the thesis's own system: every extension of the policy off (docs/fidelity.md)")
    add_number(p, "--trace", int, 0, 3,
               "write what each component does to stderr: 1 its decisions, 2 the search's steps, "
               "3 every database lookup", shown_default=0)


def planning_options(args: argparse.Namespace) -> dict:
    """The policy and trace of the options, as Session keywords."""
    from interpreter.planner.policy import Policy
    from interpreter.planner.trace import Trace

    policy = Policy.thesis() if getattr(args, "thesis", False) else Policy()
    return {"policy": policy, "trace": Trace(getattr(args, "trace", 0))}
