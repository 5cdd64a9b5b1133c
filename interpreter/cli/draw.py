"""`hairry draw floor` and `hairry draw plan`: pictures of a floor plan (with a run) and of plans.

    hairry draw floor [--domain FILE]... [--world FILE] [--run FILE | --example N] OUT.svg
    hairry draw plan GOAL... [--domain FILE]... [--text] OUT.svg

OUT ending in .png writes a PNG instead (needs Pillow: pip install -e '.[draw]');
OUT '-' writes the SVG to standard output.  Both take --max-depth N and --max-eval-steps N,
the Lisp limits of the domain files' evaluation.  See docs/pictures.md.
"""

import argparse
import os
import sys

from interpreter.cli.options import Command, add_domain_option, add_lisp_limits, add_number, add_search_limit, check_readable, make_interpreter
from interpreter.lisp.errors import HairryError, PlanningError


def _configure(p: argparse.ArgumentParser) -> None:
    # (--run is stored as run_file: `run` is the attribute that names the command to run.)
    sub = p.add_subparsers(dest="kind", metavar="KIND", required=True)
    f = sub.add_parser("floor", help="the floor plan as an SVG, with a run's moves if given",
                       description="Draw the floor plan in the domain's words: places, connections (the side they open "
                                   "into, their state), things and the agent (in the default domain: rooms, doors, boxes "
                                   "and the robot); with --run or --example, the agent's path numbered by action, the "
                                   "things' paths and the connections asked about.")
    add_domain_option(f)
    f.add_argument("--world", metavar="FILE",
                   help="a world file: draw the connections as that world has them (unlisted ones as the domain declares), "
                        "or, with --run, the world the run was made in")
    run = f.add_mutually_exclusive_group()
    run.add_argument("--run", dest="run_file", metavar="FILE", help="a run to draw: `hairry solve ... --json` output or a transcript")
    run.add_argument("--example", choices=["1", "2"], metavar="N",
                     help="run the thesis's Example N (1 or 2) against its world and draw it")
    f.add_argument("--title", help="the picture's heading")
    _add_scale(f)
    f.add_argument("out", metavar="OUT.svg", help="the file to write (.svg, .png, or - for standard output)")
    add_lisp_limits(f)

    pl = sub.add_parser("plan", help="plan goals and draw their outlines as trees",
                        description="Plan the goals as `hairry plan` does (one goal from the initial world; "
                                    "several as the CONTROLLER plans them, executing nothing: goal classes and "
                                    "order, each in the intermediate model of the plans before it) and draw each "
                                    "outline as a tree: MG, EX, PCS, PC, G, A (coloured by type), SC (dashed) "
                                    "and OR.  A goal that holds in the initial model is left out.")
    pl.add_argument("goals", nargs="+", metavar="GOAL", help="a main goal, a list of the domain's words, '(PREDICATE ARG ...)'")
    add_domain_option(pl)
    pl.add_argument("--text", action="store_true", help="also print each plan as an indented text tree")
    add_search_limit(pl)
    _add_scale(pl)
    pl.add_argument("out", metavar="OUT.svg", help="the file to write (.svg, .png, or - for standard output)")
    add_lisp_limits(pl)


def _add_scale(p: argparse.ArgumentParser) -> None:
    """--scale S, the size of a PNG."""
    add_number(p, "--scale", float, 0.1, 20, "pixels per SVG unit of a PNG", default=1.5, metavar="S")


def _write(canvas, out: str, scale: float) -> None:
    """Write the canvas as SVG or PNG; '-' is standard output."""
    if out == "-":
        sys.stdout.write(canvas.svg())
        return
    try:
        canvas.save(out, scale)
    except RuntimeError as exc:  # no Pillow for a PNG
        raise HairryError(str(exc))
    except OSError as exc:
        raise HairryError(f"cannot write {out}: {exc.strerror or exc}")


def draw_floor(domain=None, world=None, run=None, example=None, title=None, make_interp=lambda: None):
    """The Canvas of `hairry draw floor` (for tests and the REPL); make_interp() is each session's Lisp (None: a default one)."""
    import hy  # noqa: F401  -- the planning system is written in Hy
    from interpreter.draw.floor import Floor, RunTrace, known_states, render_floor
    from interpreter.planner.session import Session

    check_readable(domain, "domain file")
    check_readable([world], "world file")
    check_readable([run], "run file")
    trace, note = None, ""
    if example is not None:
        if domain:
            raise PlanningError("--example runs on the default domain; leave out --domain")
        from interpreter.cli.solve import example_spec, solve
        goals, example_world = example_spec(str(example))
        if world and os.path.abspath(world) != os.path.abspath(example_world):
            raise PlanningError("--example runs against its own world; leave out --world")
        result = solve(goals, None, example_world, None, None, interp=make_interp())
        trace = RunTrace.from_result(result)
        world = example_world
        title = title or f"Example {'I' * int(example)}: the floor plan and the robot's run"
    session = Session(domain, make_interp())
    facts = list(session.initial().facts())
    vocabulary = session.domain.vocabulary
    if not vocabulary.declared:
        # A floor plan loaded without its domain is drawn in the default domain's words.
        from interpreter.world.simulator import default_vocabulary
        vocabulary = default_vocabulary()
    floor = Floor.from_facts(facts, vocabulary)
    if run:
        trace = RunTrace.from_file(run, vocabulary)
    states = None
    if world:
        from interpreter.world.simulator import World
        w = World.from_file(world, facts, vocabulary)
        real = Floor.from_facts(w.facts(), vocabulary)
        for x, r in real.where.items():
            floor.where.setdefault(x, r)  # a world may place what the floor plan does not
        if trace is None:
            states, note = real.states, f"{floor.say('CONNECTION', 2)} as in {os.path.basename(world)} (unlisted ones as the domain declares)"
    if trace is not None:
        states = known_states(floor, trace)
        note = f"{floor.say('CONNECTION', 2)} as {floor.robot} knew them at the end of the run"
    return render_floor(floor, trace, title or "Floor plan", states, note)


def draw_plans(goal_texts, domain=None, max_steps=None, interp=None):
    """Plan each goal (in interp, if given); return (canvas, [text tree per goal])."""
    import hy  # noqa: F401
    from interpreter.draw.plantree import frame_goals, parse_outline, plan_tree_text, render_plans
    from interpreter.cli.plan import _plan_as_controller, _plan_one, parse_goals
    from interpreter.planner.session import Session
    from interpreter.lisp.printer import to_string

    check_readable(domain, "domain file")
    goals = parse_goals(goal_texts)
    session = Session(domain, interp)
    if len(goals) == 1:
        planned = [(f"Plan for {to_string(goals[0])}", _plan_one(session, goals[0], max_steps))]
    else:
        planned = [(f"Plan {mg.name} for {to_string(g)}, class {k}"
                    + (f", after {' '.join(d.name for d in mg.deps)}" if mg.deps else ""), mg.alts)
                   for g, k, mg in _plan_as_controller(session, goals, max_steps) if mg is not None]
    plans, texts = [], []
    for title, alts in planned:
        tree = parse_outline(session.outline(alts), frame_goals(alts))
        plans.append((title, tree))
        texts.append(plan_tree_text(tree))
    return render_plans(plans, "plans"), texts


def draw_command(args: argparse.Namespace) -> int:
    """Draw a floor plan or plans."""
    texts = []
    if args.kind == "floor":
        canvas = draw_floor(args.domain, args.world, args.run_file, args.example, args.title,
                            lambda: make_interpreter(args))
    else:
        canvas, texts = draw_plans(args.goals, args.domain, args.max_steps, make_interpreter(args))
    _write(canvas, args.out, args.scale)
    if getattr(args, "text", False):
        print("\n\n".join(texts), file=sys.stderr if args.out == "-" else sys.stdout)
    return 0


DRAW = Command("draw the floor plan (with a run) or plans as SVG: draw floor | draw plan",
                _configure, draw_command)
