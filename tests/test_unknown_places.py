"""Boxes whose room the floor plan leaves out: the robot searches for them (6.3's U-IBR)."""

import io
from pathlib import Path

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.conniver.matcher import instantiate
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.plan import plan_assumptions

DOMAINS = Path(__file__).parent.parent / "domains"
THREE = [str(DOMAINS / "boxes-and-rooms.lisp"), str(DOMAINS / "three-rooms.lisp")]


def session(*facts):
    """A session on the three rooms in a row, each fact of facts added to INITIAL."""
    from interpreter.planner.session import Session
    s = Session(THREE)
    for f in facts:
        s.interp.eval_text(f"(ADD '{f} INITIAL)")
    return s


@pytest.mark.parametrize("known, fact, env", [
    # Nothing seen: the room sought is CONCLUSIVE, every other room INCONCLUSIVE (6-3).
    ((), "(INROOM BOXA RA)", "(CONCLUSIVE (RA) INCONCLUSIVE (RB RC))"),
    # Asked where the box is: every room.
    ((), "(INROOM BOXA ?R)", "(CONCLUSIVE (RA RB RC))"),
    # A room seen without the box is left out of both environments.
    (("(NOT (INROOM BOXA RB))",), "(INROOM BOXA RA)", "(CONCLUSIVE (RA) INCONCLUSIVE (RC))"),
    (("(NOT (INROOM BOXA RB))",), "(INROOM BOXA ?R)", "(CONCLUSIVE (RA RC))"),
    # And is known: nothing is missing about it.
    (("(NOT (INROOM BOXA RB))",), "(INROOM BOXA RB)", None),
    # A box placed is never unknown.
    (("(INROOM BOXA RC)",), "(INROOM BOXA RA)", None),
])
def test_u_ibr_leaves_out_the_rooms_seen(known, fact, env):
    t = session(*known).unknown_test(read_all(fact)[0])
    assert (to_string(t.result) if t.missing else None) == env


@pytest.mark.parametrize("known, denied, implied", [
    ((), "(INROOM BOXA RA)", []),
    (("(NOT (INROOM BOXA RB))",), "(INROOM BOXA RA)", ["(INROOM BOXA RC)"]),
    (("(NOT (INROOM BOXA RB))", "(NOT (INROOM BOXA RA))"), "(INROOM BOXA RC)", []),
])
def test_a_no_that_leaves_one_room_places_the_box_there(known, denied, implied):
    s = session(*known)
    assert [to_string(f) for f in s.domain.denied(read_all(denied)[0])] == implied


BOXB_IN_RA = ("(TYPE BOXB OBJECT)", "(PUSHABLE BOXB)", "(INROOM BOXB RA)")


def test_plan_takes_the_box_to_be_in_each_room_it_may_be_in():
    """(NEXTTO BOXA BOXB): PUSHB asks where BOXA is, its room a variable; not seen in RB, BOXA
    may be in RA or RC, each an alternative resting on a SEARCH assumption, and the cheapest is
    kept: BOXA in RA, where BOXB is."""
    s = session("(NOT (INROOM BOXA RB))", *BOXB_IN_RA)
    alts = s.plan_goal(read_all("(NEXTTO BOXA BOXB)")[0])
    searched = {to_string(c) for alt in alts for (_, c, atype, _) in plan_assumptions(alt.root, instantiate)
                if atype == "SEARCH"}
    assert searched == {"(INROOM BOXA RA)"}


def test_without_the_search_no_plan_rests_on_where_the_box_may_be():
    from interpreter.lisp.errors import PlanningError
    from interpreter.planner.policy import Policy
    from interpreter.planner.session import Session
    s = Session(THREE, policy=Policy().changed(search_unknown_places=False))
    for f in ("(NOT (INROOM BOXA RB))",) + BOXB_IN_RA:
        s.interp.eval_text(f"(ADD '{f} INITIAL)")
    with pytest.raises(PlanningError, match="depends on facts not yet known"):
        s.plan_goal(read_all("(NEXTTO BOXA BOXB)")[0])


def run(world, goal, **changes):
    """A solve of goal on the three rooms against a world: (RunResult, transcript)."""
    from interpreter.cli.solve import solve
    from interpreter.planner.policy import Policy
    out = io.StringIO()
    r = solve([goal], THREE, str(DOMAINS / "worlds" / world) if "/" not in str(world) else str(world),
              out=out, policy=Policy().changed(**changes))
    return r, out.getvalue()


def questions(r):
    return [(str(room), to_string(fact), bool(yes)) for room, fact, yes in r.run.observer.questions]


@pytest.mark.slow
def test_the_box_two_rooms_away_is_found_and_brought_back():
    """RA - RB - RC, the robot in RB, BOXA in RC and its room left out, goal (INROOM BOXA RA):
    the robot asks in RB, then in RA, keeps both answers, and finds the box in RC."""
    r, text = run("boxa-in-rc.lisp", "(INROOM BOXA RA)")
    assert r.satisfied(), text
    asked = questions(r)
    inroom = [q for q in asked if q[1].startswith("(INROOM BOXA")]
    assert inroom[:2] == [("RB", "(INROOM BOXA RB)", False), ("RA", "(INROOM BOXA RA)", False)]
    # Each question is asked in the room it is about, and none twice.
    assert all(room == fact.split()[2][:-1] for room, fact, _ in inroom)
    assert len({f for _, f, _ in asked}) == len(asked)
    # Two rooms ruled out, the third is known: the box is never asked about in RC.
    assert "IS (INROOM BOXA RA) ?\n>>> no\n(INROOM BOXA RC)\n" in text
    assert "no plan found" not in text
    assert [to_string(a) for a in r.run.review][-2:] == ["(PUSHD BOXA DA-B)", "(PUSHTHRUDR BOXA DA-B RA)"]


@pytest.mark.slow
@pytest.mark.parametrize("box_in, doors, goal, review_ends", [
    # The box in the robot's room: found at once.
    ("RB", ("DA-B",), "(NEXTTO BOXA DA-B)", ["(GOTOB BOXA)", "(PUSHD BOXA DA-B)"]),
    # In RA, the doors closed: the robot opens DA-B to look, finds it, and pushes it to RC.
    ("RA", (), "(INROOM BOXA RC)", ["(GOTOD DA-B)", "(OPEN DA-B)", "(GOTHRUDR DA-B RA)", "(GOTOB BOXA)",
                                    "(PUSHD BOXA DA-B)", "(PUSHTHRUDR BOXA DA-B RB)", "(GOTOD DB-C)", "(OPEN DB-C)",
                                    "(GOTOB BOXA)", "(PUSHD BOXA DB-C)", "(PUSHTHRUDR BOXA DB-C RC)"]),
    # In RC, next to a door of another room asked for: pushed into RB first.
    ("RC", (), "(NEXTTO BOXA DA-B)", ["(PUSHTHRUDR BOXA DB-C RB)", "(PUSHD BOXA DA-B)"]),
])
def test_the_box_is_found_wherever_it_is(tmp_path, box_in, doors, goal, review_ends):
    world = tmp_path / "world.lisp"
    world.write_text("".join(f"(STATE {d} OPEN)\n" for d in doors) + f"(INROOM BOXA {box_in})\n")
    r, text = run(world, goal)
    assert r.satisfied(), text
    assert [to_string(a) for a in r.run.review][-len(review_ends):] == review_ends
    asked = [f for _, f, _ in questions(r)]
    assert len(set(asked)) == len(asked)


def test_the_generated_floor_plan_of_the_golden_is_floorgens():
    """domains/floorgen-lost-boxes.lisp and its world are what floorgen gives for the seed in its header."""
    from domains.floorgen import generate
    plan = generate(5003, rooms=7, boxes=2, layout="graph", p_unplaced=0.5)
    assert plan.unplaced == ["BOX1", "BOX2"]
    assert plan.floor_text(lib="facts.lisp") == (DOMAINS / "floorgen-lost-boxes.lisp").read_text()
    assert plan.world_text() == (DOMAINS / "worlds" / "floorgen-lost-boxes.lisp").read_text()
    assert "(INROOM BOX1" not in plan.floor_text() and "(INROOM BOX1 R1)" in plan.world_text()


def test_leaving_box_rooms_out_changes_nothing_else_of_the_plan():
    from domains.floorgen import generate
    a, b = generate(9, rooms=6, boxes=3), generate(9, rooms=6, boxes=3, p_unplaced=1.0)
    assert b.unplaced == b.boxes and (a.box_rooms, a.open_doors, a.box_nextto) == (b.box_rooms, b.open_doors, b.box_nextto)
    assert generate(9, rooms=6, boxes=3, p_unplaced=0.0).floor_text() == a.floor_text()
