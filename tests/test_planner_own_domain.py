"""The planner on a floor plan of our own: nothing in it is tied to the thesis's examples."""

from pathlib import Path

import pytest

from interpreter.conniver.matcher import instantiate
from interpreter.lisp.errors import PlanningError
from interpreter.planner.plan import plan_actions, plan_assumptions
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all

DOMAINS = Path(__file__).parent.parent / "domains"


@pytest.fixture(scope="module")
def session():
    from interpreter.planner.session import Session
    return Session([str(DOMAINS / "boxes-and-rooms.lisp"), str(DOMAINS / "small-floor-plan.lisp")])


def plan(session, text):
    return session.plan_goal(read_all(text)[0])


@pytest.mark.slow
@pytest.mark.parametrize("goal, actions, link", [
    # Out of RA through DA-B (which opens into RA), then through DB-C (which opens into RC).
    ("(INROOM CRATE1 RC)", ["PUSHTHRUDR CRATE1 DA-B RB", "PUSHTHRUDR CRATE1 DB-C RC"],
     "(INROOM HAIRRY-REASONER RA)"),
    ("(INROOM CRATE2 RC)", ["PUSHTHRUDR CRATE2 DC-D RC"], "(INROOM HAIRRY-REASONER RD)"),
])
def test_box_plans(session, goal, actions, link):
    (alt,) = plan(session, goal)
    assert [to_string(a)[1:-1] for a in plan_actions(alt.root, instantiate)] == actions
    links = [to_string(c) for (_, c, t, _) in plan_assumptions(alt.root, instantiate) if t == "LINKAGE"]
    assert links == [link]


def test_nextto_keeps_only_the_assumable_subplan(session):
    """CRATE2 cannot be pushed from RC into RB: DB-C opens into RC, and the box would only
    get to RC by an action (Appendix III's second refusal).  So CRATE1 goes to CRATE2."""
    (alt,) = plan(session, "(NEXTTO CRATE1 CRATE2)")
    assert [to_string(a) for a in plan_actions(alt.root, instantiate)] == [
        "(PUSHTHRUDR CRATE1 DA-B RB)", "(PUSHTHRUDR CRATE1 DB-C RC)",
        "(PUSHTHRUDR CRATE1 DC-D RD)", "(PUSHB CRATE1 CRATE2)"]


def test_nextto_two_subplans_when_both_ways_are_open(session):
    """Once DB-C is known to be open, either box may go to the other: two subplans (OR)."""
    from interpreter.planner.session import Session
    s = Session([str(DOMAINS / "boxes-and-rooms.lisp"), str(DOMAINS / "small-floor-plan.lisp")])
    s.interp.eval_text("(ADD '(STATE DB-C OPEN) INITIAL)")
    alts = plan(s, "(NEXTTO CRATE1 CRATE2)")
    assert len(alts) == 2
    assert "(OR " in s.outline_text(alts, one_line=True)
    lasts = sorted(to_string(plan_actions(a.root, instantiate)[-1]) for a in alts)
    assert lasts == ["(PUSHB CRATE1 CRATE2)", "(PUSHB CRATE2 CRATE1)"]


def test_door_opening_into_source_gets_a_linkaid(session):
    """DC-D opens into RD, where CRATE2 stands: the robot must enter RD through DC-D,
    pushing it open, so the LINKCONDITION carries the LINKAID (DC-D) (Appendix III)."""
    (alt,) = plan(session, "(INROOM CRATE2 RC)")
    found = plan_assumptions(alt.root, instantiate)
    assert sorted(t for (_, _, t, _) in found) == ["DOMINANCE", "LINKAGE", "LOGIC"]
    (link,) = [e for (_, _, t, e) in found if t == "LINKAGE"]
    assert [to_string(ld) for ld in link.linkaids][0].endswith("(STATE DC-D OPEN) (DC-D))")


def test_unreachable_dead_end_is_reported(session):
    """A box in a room whose only door opens outwards cannot be fetched: a clear failure."""
    from interpreter.planner.session import Session
    s = Session([str(DOMAINS / "boxes-and-rooms.lisp"), str(DOMAINS / "small-floor-plan.lisp")])
    s.interp.eval_text("(REMOVE '(OPEN-INTO DC-D RD) INITIAL) (ADD '(OPEN-INTO DC-D RC) INITIAL)")
    with pytest.raises(PlanningError, match="no plan found for .INROOM CRATE2 RC.; it depends on"):
        plan(s, "(INROOM CRATE2 RC)")


@pytest.mark.parametrize("goal, message", [
    ("(INROOM CRATE9 RC)", "unknown object CRATE9"),
    ("(FLY HAIRRY-REASONER)", "unknown predicate FLY"),
    ("(INROOM CRATE1 ?R)", "must be ground"),
    ("INROOM", "must be a list"),
])
def test_bad_goals(session, goal, message):
    with pytest.raises(PlanningError, match=message):
        plan(session, goal)
