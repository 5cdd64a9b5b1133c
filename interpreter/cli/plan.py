"""`hairry plan`: plan main goals from the initial world, as the CONTROLLER does, and print their outlines."""

import argparse
import json

from interpreter.cli.options import (Command, add_domain_option, check_readable, add_lisp_limits, add_planning_options,
                                     add_search_limit, make_interpreter, planning_options)
from interpreter.lisp.errors import PlanningError
from interpreter.lisp.interrupts import pass_on
from interpreter.lisp.printer import pretty, to_string
from interpreter.lisp.reader import read_all


DESCRIPTION = (
    "Plan main goals from the initial world and print their outlines, linking and executing nothing. "
    "One goal is planned on its own. Several are planned as `hairry solve` plans them: in goal classes "
    "(GOAL-CLASS), in a class by rank, GOAL-ORDER and last typed first, each in the intermediate model "
    "of the earlier plan that last changes its objects, the earlier goals protected; a later class is "
    "planned after the earlier classes' plans, as nothing is executed. The outlines are printed in "
    "the order the goals were planned, each after a line naming its MG frame, goal and class.")


def _configure(p: argparse.ArgumentParser) -> None:
    p.description = DESCRIPTION
    p.add_argument("goals", nargs="+", metavar="GOAL", help="a main goal, a list such as '(INROOM BOX6 R16)' in the default domain")
    add_domain_option(p)
    p.add_argument("--reasons", action="store_true", help="also print each plan's reasons")
    p.add_argument("--why", action="append", metavar="FRAME", default=[],
                   help="say which goal a step serves, up to the main goal; FRAME is a frame name "
                        "(EXECUTE24, PC22, A43, ...) or an action, e.g. 'PUSHTHRUDR BOX6 D12-13 R13' "
                        "in the default domain (repeatable)")
    p.add_argument("--rests-on", action="append", metavar="FRAME", default=[],
                   help="list the assumptions a step depends on, with their types and LINKAIDs (repeatable)")
    p.add_argument("--unknowns", action="store_true",
                   help="list each unknown-failure of the planning and whether it became a shortcut")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--one-line", action="store_true", help="print each outline on one line, as the thesis does")
    add_search_limit(p)
    add_planning_options(p)
    add_lisp_limits(p)


# A goal is one condition of the domain: a short list, a few levels deep at most.  The
# bounds keep a huge or deeply nested one from reaching the planner's recursive code.
MAX_GOAL_DEPTH = 100
MAX_GOAL_CELLS = 10_000


def parse_goals(texts):
    """Read each goal text as one Lisp datum (positioned errors on bad input)."""
    goals = []
    for n, text in enumerate(texts, 1):
        data = read_all(text, f"<goal {n}>")
        if len(data) != 1:
            raise PlanningError(f"goal {n} must be exactly one list, such as (PREDICATE OBJECT ...); got {text!r}")
        check_goal_size(data[0])
        goals.append(data[0])
    return goals


def check_goal_size(goal) -> None:
    """A PlanningError at the goal's position if it nests deeper than MAX_GOAL_DEPTH or has more than MAX_GOAL_CELLS cells."""
    from interpreter.lisp.data import Cons

    cells, stack = 0, [(goal, 1)]
    while stack:  # iterative: a goal too deep to recurse over must still be refused
        x, depth = stack.pop()
        while type(x) is Cons:
            cells += 1
            if depth > MAX_GOAL_DEPTH or cells > MAX_GOAL_CELLS:
                what = (f"nested more than {MAX_GOAL_DEPTH} lists deep" if depth > MAX_GOAL_DEPTH
                        else f"longer than {MAX_GOAL_CELLS} elements")
                raise PlanningError(f"a goal {what} cannot be planned; a goal is one condition, "
                                    "a short list of atoms", getattr(goal, "pos", None))
            if type(x.car) is Cons:
                stack.append((x.car, depth + 1))
            x = x.cdr


def _reasons(session, alt):
    """The reasons (6.7.1, Figure 6-5) of one subplan, as Lisp forms."""
    from interpreter.planner.reasons import plan_reasons
    from interpreter.conniver.matcher import instantiate
    return plan_reasons(alt.root, instantiate)


def _print_reasons(session, alts):
    """Print each subplan's reasons after its outline, one reason a line (as Figure 6-5 lists them)."""
    for alt in alts:
        if len(alts) > 1:
            print(f";; reasons of {alt.root.ex.name}")
        for r in _reasons(session, alt):
            print(to_string(r))


def _explain(what, alts, step):
    """The lines of one explanation (--why or --rests-on) of step in a goal's plan; None if it has no such step."""
    from interpreter.planner import explain
    do = explain.explain_why if what == "why" else explain.explain_rests_on
    try:
        return do(alts, step)
    except explain.UnknownStep:
        return None


def _explanations(args):
    """The (what, step) pairs asked for, in the order of the options' names."""
    return [("why", s) for s in args.why] + [("rests-on", s) for s in args.rests_on]


def _print_explanations(session, alts, args, found, planner=None):
    """Print --why, --rests-on and --unknowns for one goal's plan; note in found the steps it has."""
    from interpreter.planner.explain import explain_unknowns
    several = len(args.goals) > 1
    for what, step in _explanations(args):
        lines = _explain(what, alts, step)
        if lines is None:
            if several:
                print(f";; {what} {step}: no such step in the plan of {to_string(alts[0].root.goal)}")
            continue
        found.add((what, step))
        print(f";; {what} {step}")
        for line in lines:
            print(line)
    if args.unknowns:
        print(";; unknowns")
        for line in explain_unknowns(planner or session.planner, alts):
            print(line)


def _check_found(plans, args, found):
    """Raise an error naming a frame for each step that is in no goal's plan."""
    from interpreter.planner.explain import valid_names
    for what, step in _explanations(args):
        if (what, step) not in found and not plans:
            raise PlanningError(f"--{what} {step}: no goal needed a plan, each holds in the initial model")
        if (what, step) not in found:
            raise PlanningError(f"--{what} {step}: no such step in the plan of "
                                + ", ".join(to_string(a[0].root.goal) for a in plans)
                                + f"; give a frame name such as {valid_names(plans[0])}")


def _plan_json(session, alts, reasons=False, args=None, found=None, planner=None):
    """The JSON object of one planned goal; its reasons and explanations if asked."""
    from interpreter.planner.plan import plan_actions, plan_assumptions, plan_shortcuts
    from interpreter.conniver.matcher import instantiate

    def action_text(a):
        return to_string(a)[1:-1]

    def one(alt):
        node = alt.root
        assumptions = plan_assumptions(node, instantiate)
        obj = {
            "frame": node.name,
            "goal": to_string(node.goal),
            "outline": session.outline_text([alt], one_line=True),
            "actions": [action_text(a) for a in plan_actions(node, instantiate)],
            "linkconditions": [to_string(c) for (_, c, t, _) in assumptions if t == "LINKAGE"],
            "assumptions": [{"frame": n, "fact": to_string(c), "type": t} for (n, c, t, _) in assumptions],
            "shortcuts": [{"frame": n, "if": to_string(c), "replaces": r,
                           "actions": [action_text(a) for a in acts]}
                          for (n, c, r, acts) in plan_shortcuts(node, instantiate)],
        }
        if reasons:
            obj["reasons"] = [to_string(r) for r in _reasons(session, alt)]
        if args is not None:
            for what, step in _explanations(args):
                lines = _explain(what, [alt], step)
                if lines is not None:
                    found.add((what, step))
                obj.setdefault(what.replace("-", "_"), {})[step] = lines or []
            if args.unknowns:
                from interpreter.planner.explain import explain_unknowns
                obj["unknowns"] = explain_unknowns(planner or session.planner, [alt])
        return obj
    if len(alts) == 1:
        return one(alts[0])
    first = alts[0].root
    return {"frame": first.name, "goal": to_string(first.goal),
            "outline": session.outline_text(alts, one_line=True),
            "subplans": [one(a) for a in alts]}


def _plan_one(session, goal, max_steps):
    """Plan one goal on its own: its subplans."""
    limit = {} if max_steps is None else {"max_steps": max_steps}  # None: the session's, by the floor plan
    return _guarded(lambda: session.plan_goal(goal, **limit), goal)


def _guarded(planning, goal):
    """planning()'s value; a fault inside the planner is reported as a message about goal, not a traceback."""
    from interpreter.lisp.errors import HairryError
    try:
        return planning()
    except HairryError:
        raise
    except RecursionError:
        raise PlanningError(f"planning {to_string(goal)} went too deep", getattr(goal, "pos", None))
    except Exception as exc:  # a planner bug or a domain the planner cannot read
        pass_on(exc)
        raise PlanningError(f"internal error while planning {to_string(goal)}: "
                            f"{type(exc).__name__}: {exc}", getattr(goal, "pos", None))


def _plan_as_controller(session, goals, max_steps):
    """Plan goals as the CONTROLLER does, executing nothing: [(goal class MainGoal-or-None) ...] in planning order."""
    from interpreter.planner.controller import Run
    from interpreter.planner.transcript import Transcript
    run = Run(session, None, Transcript(None), None, max_steps)
    classes, mgs = _guarded(lambda: run.plan_only(goals), goals[0])
    for goal, why in run.unmet:
        raise PlanningError(f"no plan found for {to_string(goal)}: {why}", getattr(goal, "pos", None))
    by_goal = {id(mg.goal): mg for mg in mgs}
    return [(g, k, by_goal.get(id(g))) for k, members in classes for g in members]


def _heading(goal, klass, mg):
    """The line before a goal's outline: its MG frame, goal and class, and the plans it is planned after."""
    if mg is None:
        return f";; {to_string(goal)}, class {klass}: holds in the initial model, nothing to plan"
    after = f", after {' '.join(d.name for d in mg.deps)}" if mg.deps else ""
    return f";; {mg.name} {to_string(goal)}, class {klass}{after}"


def _print_plan(session, alts, args, found, planner=None):
    """Print one goal's outline, and its reasons and explanations if asked."""
    print(session.outline_text(alts, one_line=args.one_line))
    if args.reasons:
        _print_reasons(session, alts)
    _print_explanations(session, alts, args, found, planner)


def plan_command(args: argparse.Namespace) -> int:
    """Plan the goals (several as the CONTROLLER does), print the outlines (or JSON)."""
    from interpreter.planner.session import Session
    goals = parse_goals(args.goals)
    check_readable(args.domain, "domain file")
    session = Session(args.domain, make_interpreter(args), **planning_options(args))
    plans, objects, found = [], [], set()
    if len(goals) == 1:
        alts = _plan_one(session, goals[0], args.max_steps)
        plans.append(alts)
        if args.json:
            objects.append(_plan_json(session, alts, args.reasons, args, found))
        else:
            _print_plan(session, alts, args, found)
    else:
        for goal, klass, mg in _plan_as_controller(session, goals, args.max_steps):
            if mg is not None:
                plans.append(mg.alts)
            if args.json:
                obj = ({"goal": to_string(goal), "holds": True} if mg is None else
                       _plan_json(session, mg.alts, args.reasons, args, found, mg.planner))
                obj.update({"class": klass, "after": [d.name for d in mg.deps] if mg else []})
                objects.append(obj)
                continue
            print(_heading(goal, klass, mg))
            if mg is not None:
                _print_plan(session, mg.alts, args, found, mg.planner)
    _check_found(plans, args, found)
    if args.json:
        print(json.dumps({"plans": objects}, indent=1))
    return 0


PLAN = Command("plan main goals from the initial world, as the CONTROLLER does, and print their outlines",
               _configure, plan_command)
