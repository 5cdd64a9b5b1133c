"""`hairry export-pddl`: write the domain, floor plan and world as STRIPS PDDL for classical planners."""

import argparse
import os

from interpreter.cli.options import Command, add_domain_option, check_readable, add_lisp_limits, make_interpreter
from interpreter.lisp.errors import PlanningError


def _configure(p: argparse.ArgumentParser) -> None:
    """The command's arguments."""
    p.add_argument("outdir", nargs="?", metavar="OUTDIR",
                   help="where to write domain.pddl, problem.pddl and problem-free-space.pddl")
    add_domain_option(p)
    p.add_argument("--world", metavar="FILE",
                   help="the true world (a world file); also writes the free-space problem")
    p.add_argument("--goals", nargs="+", metavar="GOAL",
                   help="the goals, each a list of the domain's words, '(PREDICATE ARG ...)' (OUTDIR may follow them)")
    p.add_argument("--encoding", choices=["strips", "flags"], default="strips",
                   help="strips (the default): plain STRIPS, each wildcard deletion expanded over the "
                        "objects, what pyperplan reads; flags: a flag and a cost-0 release action per "
                        "functional wildcard deletion, with :action-costs (what bench/run gives Fast "
                        "Downward; grounds near linearly in rooms x boxes)")
    p.add_argument("--no-costs", dest="costs", action="store_false",
                   help="write the flags encoding without :action-costs, for a planner without them "
                        "(pyperplan; a release then counts as a step); the strips encoding has none anyway")
    add_lisp_limits(p)


def _outdir_and_goals(args: argparse.Namespace):
    """OUTDIR and the goal texts; an OUTDIR written after --goals GOAL... is the last of them."""
    goals, outdir = list(args.goals or []), args.outdir
    if outdir is None and goals and not goals[-1].lstrip().startswith("("):
        outdir = goals.pop()
    if outdir is None:
        raise PlanningError("export-pddl needs an OUTDIR to write the PDDL files into")
    if not goals:
        raise PlanningError("export-pddl needs --goals GOAL..., each a list such as '(PREDICATE ARG ...)'")
    return outdir, goals


def export_pddl_command(args: argparse.Namespace) -> int:
    """Export, and print the paths of the files written."""
    import hy  # noqa: F401  -- the planning system is written in Hy
    from interpreter.export.pddl import export_session
    from interpreter.cli.plan import parse_goals
    from interpreter.planner.session import Session

    outdir, goal_texts = _outdir_and_goals(args)
    goals = parse_goals(goal_texts)
    check_readable(args.domain, "domain file")
    session = Session(args.domain, make_interpreter(args))
    stem = os.path.splitext(os.path.basename(args.domain[-1]))[0] if args.domain else "thesis-floor-plan"
    export = export_session(session, args.world, goals, name=stem, encoding=args.encoding, costs=args.costs)
    for path in export.write(outdir):
        print(path)
    return 0


EXPORT_PDDL = Command("write the domain and a world as STRIPS PDDL (domain.pddl, problem.pddl)",
                       _configure, export_pddl_command)
