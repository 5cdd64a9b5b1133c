"""A plan that cuts off a sure way to another plan's start waits, and the robot first makes
another way (docs/fidelity.md, "A plan that cuts off a sure way to another plan goes last";
the boxes domain's REACHABLE and WAY-BACK methods, docs/domains.md)."""

import os

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.cli.solve import solve
from interpreter.lisp.printer import to_string
from interpreter.planner.policy import Policy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GOALS = ["(STATE D2-3 CLOSED)", "(STATE D1-2 CLOSED)"]


KNOWN = "(STATE D2-3 OPEN) (STATE D1-2 OPEN) (STATE D2-4 OPEN)"


def dead_end_world(tmp_path, known=KNOWN, open_doors=("D1-2", "D2-3", "D2-4")):
    """(domain files, world file): the robot in R3.  D2-3 (to be closed, from R3) is its sure
    way to R2 and on to R1, a dead end whose one door D1-2 (to be closed, from R1: it opens
    into R1) shuts the robot in.  The other way back from R3, D3-4, opens towards R3, is unseen
    and closed: from R3 it cannot be opened, from R4 it can.  D1-2, D2-3 and D2-4 are known open."""
    return four_rooms(tmp_path, "R3", "R3", known, open_doors)


def four_rooms(tmp_path, robot, d34_into, known, open_doors):
    """(domain files, world file) of R1 to R4, doors D1-2, D2-3, D2-4 and D3-4 (opening into
    R1, R3, R2 and d34_into), the robot in robot, known and open_doors as the facts given and
    the doors open in the true world."""
    from domains.floorgen import Door, FloorPlan

    doors = [Door("D1-2", "R1", "R2", "R1"), Door("D2-3", "R2", "R3", "R3"),
             Door("D2-4", "R2", "R4", "R2"), Door("D3-4", "R3", "R4", d34_into)]
    plan = FloorPlan(0, {}, ["R1", "R2", "R3", "R4"], doors, [], robot, {}, list(open_doors), {})
    floor, w = plan.write(str(tmp_path))
    with open(floor, "a", encoding="utf-8") as f:
        f.write(f"(ADD-FACTS INITIAL '({known}))\n")
    return [os.path.join(ROOT, "domains", "boxes-and-rooms.lisp"), floor], w


def actions(r):
    return [to_string(a) for a in r.run.review]


def all_met(goals, domain, w):
    """The actions of a run of goals that meets them all."""
    r = solve(goals, domain, w)
    assert r.satisfied() and not r.run.unmet
    return actions(r)


def test_the_robot_opens_another_way_before_closing_its_sure_one(tmp_path):
    domain, w = dead_end_world(tmp_path)
    acts = all_met(GOALS, domain, w)
    # D3-4 is opened from R4 before D2-3 is closed; the dead end's door goes last.
    assert acts.index("(OPEN D3-4)") < acts.index("(CLOSE D2-3)")
    assert acts[-1] == "(CLOSE D1-2)"
    assert len(acts) == 17


def test_without_the_field_the_robot_shuts_itself_in(tmp_path):
    """Both plans cut the other off; without the foresight the robot closes D1-2 behind
    itself in R1 and D2-3 is left unmet."""
    domain, w = dead_end_world(tmp_path)
    r = solve(GOALS, domain, w, policy=Policy(sure_way_on=False))
    assert actions(r)[-1] == "(CLOSE D1-2)" and "(OPEN D3-4)" not in actions(r)
    assert [to_string(g) for g, _ in r.run.unmet] == ["(STATE D2-3 CLOSED)"]


# D2-4, R4's door from R2, unseen: it opens into R2, so the way back by R4 is only hoped for.
UNSEEN = "(STATE D2-3 OPEN) (STATE D1-2 OPEN)"


def test_the_robot_goes_by_a_hoped_way_to_open_another(tmp_path):
    """R4 is not sure from R3 (D2-4 unseen, opening towards R2); the robot goes to open D3-4
    from R4 all the same, seeing D2-4 open on the way, before it closes D2-3."""
    domain, w = dead_end_world(tmp_path, UNSEEN)
    acts = all_met(GOALS, domain, w)
    assert acts.index("(GOTHRUDR D2-4 R4)") < acts.index("(OPEN D3-4)") < acts.index("(CLOSE D2-3)")
    assert acts[-1] == "(CLOSE D1-2)"


def test_without_a_hoped_way_back_the_robot_shuts_itself_in(tmp_path):
    domain, w = dead_end_world(tmp_path, UNSEEN)
    r = solve(GOALS, domain, w, policy=Policy(hoped_way_back=False))
    assert "(OPEN D3-4)" not in actions(r)
    assert [to_string(g) for g, _ in r.run.unmet] == ["(STATE D1-2 CLOSED)"]


def test_a_hope_seen_false_leaves_the_plan_to_run(tmp_path):
    """D2-4 is closed in the true world: the robot sees it so from R2, makes no way by R4
    and runs its plans as it would have without the hope."""
    domain, w = dead_end_world(tmp_path, UNSEEN, open_doors=("D1-2", "D2-3"))
    r = solve(GOALS, domain, w)
    assert "(OPEN D3-4)" not in actions(r)
    assert [to_string(g) for g, _ in r.run.unmet] == ["(STATE D1-2 CLOSED)"]


@pytest.mark.parametrize("known, rooms", [
    # D2-4 and D3-4 seen closed, both opening towards the robot on its way: no R4.
    ("(STATE D2-4 CLOSED) (STATE D3-4 CLOSED)", {"R1", "R2", "R3"}),
    # D2-3 unseen: hoped open, and everything beyond it.
    ("(STATE D1-2 OPEN)", {"R1", "R2", "R3", "R4"}),
])
def test_the_rooms_the_robot_may_reach_as_hoped(tmp_path, known, rooms):
    from interpreter.planner.controller import Run
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript

    domain, _ = dead_end_world(tmp_path, known)
    session = Session(domain)
    run = Run(session, None, Transcript(None, False))
    assert run.linker.sure_places(session.initial(), [], hope=True) == rooms


@pytest.mark.parametrize("known, rooms", [
    # From R3: R2 by D2-3, then R1 by D1-2 and R4 by D2-4, all open; D3-4 opens towards R3.
    (KNOWN, {"R1", "R2", "R3", "R4"}),
    # D2-4 unseen: it opens into R2, so R4 is not sure from there.
    ("(STATE D2-3 OPEN) (STATE D1-2 OPEN)", {"R1", "R2", "R3"}),
    # D2-3 unseen and opening into R3: from R3 nothing is sure.
    ("(STATE D1-2 OPEN)", {"R3"}),
])
def test_the_rooms_the_robot_is_sure_to_reach(tmp_path, known, rooms):
    from interpreter.planner.controller import Run
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript

    domain, _ = dead_end_world(tmp_path, known)
    session = Session(domain)
    run = Run(session, None, Transcript(None, False))
    assert run.linker.sure_places(session.initial(), []) == rooms


def later_way_world(tmp_path):
    """(domain files, world file): the robot in R4, every door known open.  D2-3 is closed from
    R3 (it opens into R3), which leaves the robot in R3 with one way back to R2 and on to the dead
    end R1: by D3-4, which is closed from R4, and D2-4.  So D3-4 must wait for D2-3."""
    names = ["D1-2", "D2-3", "D2-4", "D3-4"]
    return four_rooms(tmp_path, "R4", "R4", " ".join(f"(STATE {d} OPEN)" for d in names), names)


LATER_GOALS = ["(STATE D3-4 CLOSED)", "(STATE D2-3 CLOSED)", "(STATE D1-2 CLOSED)"]


def test_a_plan_that_cuts_the_way_another_will_need_waits(tmp_path):
    domain, w = later_way_world(tmp_path)
    acts = all_met(LATER_GOALS, domain, w)
    assert acts.index("(CLOSE D2-3)") < acts.index("(CLOSE D3-4)")
    assert acts[-1] == "(CLOSE D1-2)" and len(acts) == 14


def test_without_looking_past_the_other_plan_the_robot_shuts_itself_in(tmp_path):
    """D3-4, closed first, leaves every link plannable; the robot then shuts itself in R1."""
    domain, w = later_way_world(tmp_path)
    r = solve(LATER_GOALS, domain, w, policy=Policy(sure_way_after_others=False))
    acts = actions(r)
    assert acts[1] == "(CLOSE D3-4)" and acts[-1] == "(CLOSE D1-2)"
    assert [to_string(g) for g, _ in r.run.unmet] == ["(STATE D2-3 CLOSED)"]
