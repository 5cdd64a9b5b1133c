"""A plan that shuts the robot in whatever it learns goes last (docs/fidelity.md): the LINKER
hopes every unknown fact true to tell a plan that cuts off a link for good from one that cuts
off only links it cannot plan now anyway, and looks by the nearest hoped link first."""

import os

import hy  # noqa: F401  -- the planning system is written in Hy

from interpreter.cli.solve import solve
from interpreter.lisp.printer import to_string
from interpreter.planner.policy import Policy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GOALS = ["(state d1-2 closed)", "(state d1-3 closed)", "(state d5-6 closed)"]


def shut_in_world(tmp_path):
    """(domain files, world file): the robot in R1, whose two doors, D1-2 and D1-3, open into
    it and are known open; R3 is a dead end.  D5-6, to be closed from R5, lies beyond D2-4 and
    D4-5, which open towards the robot and are unseen (open in the real world): no link to R5
    can be planned before the robot has looked at them.  Closing both doors of R1 shuts the
    robot in, whatever it learns."""
    from domains.floorgen import Door, FloorPlan

    doors = [Door("D1-2", "R1", "R2", "R1"), Door("D1-3", "R1", "R3", "R1"), Door("D2-4", "R2", "R4", "R2"),
             Door("D4-5", "R4", "R5", "R4"), Door("D5-6", "R5", "R6", "R5")]
    plan = FloorPlan(0, {}, [f"R{i}" for i in range(1, 7)], doors, [], "R1", {},
                     ["D1-2", "D1-3", "D2-4", "D4-5", "D5-6"], {})
    floor, w = plan.write(str(tmp_path))
    with open(floor, "a", encoding="utf-8") as f:
        f.write("(ADD-FACTS INITIAL '((STATE D1-2 OPEN) (STATE D1-3 OPEN)))\n")
    return [os.path.join(ROOT, "domains", "boxes-and-rooms.lisp"), floor], w


def test_the_plan_that_shuts_the_robot_in_goes_last(tmp_path):
    domain, w = shut_in_world(tmp_path)
    r = solve(GOALS, domain, w)
    assert r.satisfied() and not r.run.unmet
    acts = [to_string(a) for a in r.run.review]
    assert acts.index("(CLOSE D5-6)") < acts.index("(CLOSE D1-2)")
    assert acts[-1] in ("(CLOSE D1-2)", "(CLOSE D1-3)")


def test_without_hoping_the_robot_shuts_itself_in(tmp_path):
    """Both plans in R1 strand the robot only blindly (no link to R5 now or after): one runs,
    then the other, and D5-6 is left unmet."""
    domain, w = shut_in_world(tmp_path)
    r = solve(GOALS, domain, w, policy=Policy(hoped_stranding=False))
    acts = [to_string(a) for a in r.run.review]
    assert "(CLOSE D1-2)" in acts and "(CLOSE D1-3)" in acts and "(CLOSE D5-6)" not in acts
    assert [to_string(g) for g, _ in r.run.unmet] == ["(STATE D5-6 CLOSED)"]


def test_the_look_before_it_goes_by_the_hoped_link(tmp_path):
    """Before closing D1-2, the robot looks for what the link to R5 lacks: by the route the
    nearest hoped link takes (through D2-4, unseen), straight for R5; without
    hope_before_linking, ring by ring (R4, then R2, whose route is known)."""
    domain, w = shut_in_world(tmp_path)
    routes = lambda r: [l for l in r.run.transcript.lines if l.startswith("EXECUTION PLANNING BEGINNING (INROOM")]
    hoped = solve(GOALS, domain, w)
    rings = solve(GOALS, domain, w, policy=Policy(hope_before_linking=False))
    assert hoped.satisfied() and rings.satisfied()
    assert not any("R2)" in l or "R4)" in l for l in routes(hoped)[:4])
    assert routes(rings)[1:3] == ["EXECUTION PLANNING BEGINNING (INROOM HAIRRY-REASONER R4)",
                                  "EXECUTION PLANNING BEGINNING (INROOM HAIRRY-REASONER R2)"]


def way_out_world(tmp_path):
    """(domain files, world file): the robot in R1, whose doors D1-2 and D1-3 open into it;
    D1-2 is known open, D1-3 unseen (closed in the real world).  D2-3 joins R2 and R3 and is
    known open; D2-5, to be closed, opens into R2.  Closing D1-2 leaves a way to R2 only
    through D1-3, which the robot cannot push open from R1."""
    from domains.floorgen import Door, FloorPlan

    doors = [Door("D1-2", "R1", "R2", "R1"), Door("D1-3", "R1", "R3", "R1"), Door("D2-3", "R2", "R3", "R2"),
             Door("D2-5", "R2", "R5", "R2")]
    plan = FloorPlan(0, {}, [f"R{i}" for i in range(1, 6)], doors, [], "R1", {}, ["D1-2", "D2-3", "D2-5"], {})
    floor, w = plan.write(str(tmp_path))
    with open(floor, "a", encoding="utf-8") as f:
        f.write("(ADD-FACTS INITIAL '((STATE D1-2 OPEN) (STATE D2-3 OPEN)))\n")
    return [os.path.join(ROOT, "domains", "boxes-and-rooms.lisp"), floor], w


def _linker_after_planning(tmp_path, policy):
    """The LINKER of a run that has planned (STATE D1-2 CLOSED) and (STATE D2-5 CLOSED), and the two main goals."""
    from interpreter.planner.controller import Run
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript
    from interpreter.lisp.reader import read_all

    domain, _ = way_out_world(tmp_path)
    run = Run(Session(domain, policy=policy), None, Transcript(None))
    goals = read_all("(state d1-2 closed) (state d2-5 closed)")
    run.goals = list(goals)
    mgs = run.plan_class(list(goals), [])
    return run.linker, mgs


def test_the_new_hopes_of_the_way_on_after_a_plan_are_looked_at_first(tmp_path):
    """After closing D1-2 the hoped way to R2 rests on (STATE D1-3 OPEN), which the way now
    (through D1-2) does not: before such a plan the robot looks at it (look_at_way_out)."""
    from interpreter.planner.linker import Choice

    linker, (close12, close25) = _linker_after_planning(tmp_path, Policy())
    assert linker.hyx_strandsXquestion_markX(close12, close12.alts[0], None, [close12, close25]) == 2
    choice = linker.with_look(Choice(close12, close12.alts[0], None), 2, [close12, close25])
    assert choice.look_first and [to_string(f) for f in linker.way_out] == ["(STATE D1-3 OPEN)"]
    linker, (close12, close25) = _linker_after_planning(tmp_path, Policy(look_at_way_out=False))
    linker.hyx_strandsXquestion_markX(close12, close12.alts[0], None, [close12, close25])
    choice = linker.with_look(Choice(close12, close12.alts[0], None), 2, [close12, close25])
    assert not choice.look_first and linker.way_out == []
