"""`hairry solve` and `hairry example`: whole runs -- plan, link, execute, observe.

Both print the run in the thesis's words (chapter 9) or, with --json, one JSON
object.  The robot's questions are answered by a simulated real world (--world),
a script of yes/no answers (--answers) or, failing both, the person at the
terminal.
"""

import argparse
import json
import os
import sys
import time
from typing import List, Optional

from interpreter.world.answers import ScriptAnswers, TerminalAnswers, WorldAnswers
from interpreter.cli.options import SCALED, Command, RunLimitError, add_domain_option, check_readable, add_lisp_limits, add_number, add_planning_options, add_search_limit, make_interpreter, planning_options
from interpreter.lisp.errors import HairryError, PlanningError
from interpreter.lisp.interrupts import RunTimeUp, cpu_time_bound, pass_on
from interpreter.lisp.paths import read_input, repo_root
from interpreter.cli.plan import parse_goals
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all


# The default bound on a whole run's CPU time grows with its goals: Example I's 7 goals take
# a few seconds; a run of hundreds of goals must still end.
RUN_SECONDS_BASE = 120.0
RUN_SECONDS_PER_GOAL = 20.0
RUN_SECONDS_MOST = 1800.0


def default_run_seconds(goals: int) -> float:
    """The CPU-time bound on a run of that many goals when --run-seconds is not given."""
    return min(RUN_SECONDS_BASE + RUN_SECONDS_PER_GOAL * goals, RUN_SECONDS_MOST)


def _common(p: argparse.ArgumentParser) -> None:
    """Options shared by solve and example."""
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the transcript")
    p.add_argument("--clock", action="store_true", help="stamp each transcript line with the clock, as the thesis does")
    add_search_limit(p, ", per planning")
    add_number(p, "--max-seconds", float, 0.01, 86400, "the planner's limit in CPU seconds, per planning",
               default=None, metavar="S", shown_default=f"60 {SCALED}")
    add_number(p, "--run-seconds", float, 0.01, 86400,
               "the bound on the whole run's CPU seconds; reaching it ends the run, its goals unmet (exit 1)",
               default=None, metavar="S",
               shown_default=f"{RUN_SECONDS_BASE:g} + {RUN_SECONDS_PER_GOAL:g} per goal, at most {RUN_SECONDS_MOST:g}")
    add_planning_options(p)
    add_lisp_limits(p)


def _configure_solve(p: argparse.ArgumentParser) -> None:
    p.add_argument("goals", nargs="+", metavar="GOAL", help="a main goal, e.g. '(INROOM BOX3 R5)' in the default domain")
    add_domain_option(p)
    source = p.add_mutually_exclusive_group()
    source.add_argument("--world", metavar="FILE", help="answer from the real world in this world file")
    source.add_argument("--answers", metavar="FILE", help="answer from this script of yes/no lines")
    _common(p)


def _configure_example(p: argparse.ArgumentParser) -> None:
    p.add_argument("number", choices=["1", "2"], help="1 for Example I (9.1), 2 for Example II (9.2)")
    _common(p)


class RunResult:
    """What a whole run did, for printing as JSON or checking in tests."""

    def __init__(self, run, goals, world, ok: bool, seconds: float) -> None:
        self.run, self.goals, self.world, self.ok, self.seconds = run, goals, world, ok, seconds

    def satisfied(self) -> bool:
        """True when every goal holds at the end: in the simulated world if any, else in the model."""
        if self.world is not None:
            return all(self.world.holds(g) for g in self.goals)
        return self.ok

    def as_json(self) -> dict:
        """The object `--json` prints."""
        r = self.run
        return {
            "goals": [to_string(g) for g in self.goals],
            "actions": [to_string(a)[1:-1] for a in r.review],
            "questions": [{"room": str(room), "fact": to_string(fact), "answer": bool(ans)}
                          for room, fact, ans in r.observer.questions],
            "satisfied": self.satisfied(),
            "unsatisfied": [{"goal": to_string(g), "why": why} for g, why in r.unmet],
            "stats": {"preconditions_satisfied_in_database": r.stats.database,
                      "preconditions_satisfied_by_planning_during_execution": r.stats.planned,
                      "shortcuts_taken": r.stats.shortcuts,
                      "search_limits_reached": r.session.limits_reached,
                      "max_steps": r.max_steps,
                      "max_seconds": r.session.max_seconds,
                      "planning_seconds": round(r.session.planning_seconds, 3),
                      "total_seconds": round(self.seconds, 3)},
        }


def solve(goal_texts: List[str], domain: Optional[List[str]] = None, world_file: Optional[str] = None,
          answers=None, out=None, clock: bool = False, max_steps: Optional[int] = None,
          max_seconds: Optional[float] = None, interp=None, run_seconds: Optional[float] = None,
          policy=None, trace=None) -> RunResult:
    """Run the goals on a fresh session (in interp, if given); answers default to the world file's.

    policy and trace are the Session's (None: the default policy, no trace).  max_steps and
    max_seconds limit each planning; None: the session's defaults, which grow with the floor plan.

    The run stops with RunLimitError after run_seconds of CPU time (None: default_run_seconds).
    """
    import hy  # noqa: F401  -- the planning system is written in Hy
    from interpreter.planner.session import Session
    from interpreter.planner.controller import Run
    from interpreter.planner.transcript import Transcript
    from interpreter.world.simulator import World

    start = time.perf_counter()
    goals = parse_goals(goal_texts)
    check_readable(domain, "domain file")
    session = Session(domain or None, interp, policy, trace)
    session.max_seconds = session.default_seconds() if max_seconds is None else max_seconds
    session.domain.vocabulary.require_agent("solving (observing and acting)")
    world = None
    if world_file is not None:
        world = World.from_file(world_file, list(session.initial().facts()), session.domain.vocabulary)
    if answers is None:
        answers = WorldAnswers(world) if world is not None else _terminal()
    transcript = Transcript(out, clock)
    transcript.say("INITIAL SPECIFICATIONS -D TO EXIT")
    for g in goals:
        transcript.say(">>> " + to_string(g).lower())
    run = Run(session, answers, transcript, world, max_steps)
    if run_seconds is None:
        run_seconds = default_run_seconds(len(goals))
    try:
        ok = _bounded_run(run, goals, run_seconds)
    except RunTimeUp:
        raise RunLimitError(f"the run reached its bound of {run_seconds:g} CPU seconds and was stopped; "
                            "its goals are left unmet (--run-seconds S sets the bound)") from None
    return RunResult(run, goals, world, ok, time.perf_counter() - start)


def _bounded_run(run, goals, seconds: float) -> bool:
    """run.solve(goals) within seconds of CPU time; a fault of the planning system is a message, not a traceback."""
    try:
        with cpu_time_bound(seconds):
            return run.solve(goals)
    except (HairryError, KeyboardInterrupt, RunTimeUp):
        raise
    except RecursionError:
        raise PlanningError("the run went too deep (a planning or execution loop)")
    except Exception as exc:  # a bug in the planning system: a message, not a traceback
        pass_on(exc)
        raise PlanningError(f"internal error during the run: {type(exc).__name__}: {exc}")


def _terminal() -> TerminalAnswers:
    """Answers typed at the terminal (prompts on stdout)."""
    def read(prompt: str) -> str:
        sys.stdout.write(prompt)
        sys.stdout.flush()
        line = sys.stdin.readline()
        if not line:
            raise EOFError
        return line
    return TerminalAnswers(read, lambda text: (sys.stdout.write(text), sys.stdout.flush()))


def example_spec(number: str):
    """The goals (as typed) and world file of the thesis's Example I or II."""
    path = os.path.join(repo_root(), "domains", "examples", f"example-{number}.lisp")
    with open(path, encoding="utf-8") as f:
        forms = read_all(f.read(), path)
    goals, world = None, None
    for form in forms:
        if form.car == "GOALS":
            goals = [to_string(g).lower() for g in _items(form.cdr)]
        elif form.car == "WORLD":
            world = os.path.normpath(os.path.join(os.path.dirname(path), form.cdr.car))
    if goals is None or world is None:
        raise PlanningError(f"{path} needs a (GOALS ...) and a (WORLD \"file\") form")
    return goals, world


def _items(x):
    """The elements of a Lisp list."""
    out = []
    while x is not None:
        out.append(x.car)
        x = x.cdr
    return out


def _answers_from(path: str) -> ScriptAnswers:
    """A script of answers read from a file."""
    return ScriptAnswers.from_text(read_input(path, "answers file"), path)


def _finish(result: RunResult, args: argparse.Namespace) -> int:
    """Print the JSON if asked; exit 0 when every goal holds, 1 otherwise."""
    if args.json:
        print(json.dumps(result.as_json(), indent=1))
    return 0 if result.satisfied() else 1


def solve_command(args: argparse.Namespace) -> int:
    """Run the goals; exit 0 when all hold at the end."""
    answers = _answers_from(args.answers) if args.answers else None
    out = None if args.json else sys.stdout
    result = solve(args.goals, args.domain, args.world, answers, out, args.clock, args.max_steps,
                   args.max_seconds, make_interpreter(args), args.run_seconds, **planning_options(args))
    return _finish(result, args)


def example_command(args: argparse.Namespace) -> int:
    """Replay Example I or II."""
    if args.domain:  # only `hairry --domain F example N` can give one, and the example ignores it
        raise PlanningError("example runs on the default domain; leave out --domain")
    goals, world = example_spec(args.number)
    out = None if args.json else sys.stdout
    result = solve(goals, None, world, None, out, args.clock, args.max_steps, args.max_seconds,
                   make_interpreter(args), args.run_seconds, **planning_options(args))
    return _finish(result, args)


SOLVE = Command("plan, link and execute goals, answering the robot from a world, a script or you",
                 _configure_solve, solve_command)
EXAMPLE = Command("re-run the thesis's Example I or II against its real world",
                   _configure_example, example_command)
