"""Possibilities of a precondition set aside or eliminated before they are developed (6.8.2, 6.8.3)."""

import re
from io import StringIO

import hy  # noqa: F401  (the planner is written in Hy)
import pytest

from interpreter.lisp.reader import read_all
from interpreter.planner.session import Session
from interpreter.planner.trace import Trace

FIGURE_6_6 = "(INROOM BOX6 R16)"


def traced_session():
    """A session tracing at level 2, and the stream its trace goes to."""
    out = StringIO()
    return Session(trace=Trace(2, out=out)), out


@pytest.fixture(scope="module")
def figure_6_6():
    """(session, completed alternatives, trace lines) of Figure 6-6's goal."""
    s, out = traced_session()
    alts = s.plan_goal(read_all(FIGURE_6_6)[0])
    return s, alts, out.getvalue().splitlines()


def test_a_door_from_a_room_a_goal_above_wants_the_box_in_is_set_aside(figure_6_6):
    """Pushing BOX6 into R13 for (INROOM BOX6 R16), the door D13-16 would bring it from R16:
    it is set aside as a backpoint, and no path goes on to need the main goal inside itself."""
    _, _, lines = figure_6_6
    assert any(re.search(r"backpoint: set aside 1 possibilities of PCS\d+ that need a goal above it", l)
               for l in lines)
    assert not [l for l in lines if re.search(r"alternative \d+: \(INROOM BOX6 R16\) in PCS", l)]


def test_the_search_keeps_no_set_aside_possibility_once_it_has_a_plan(figure_6_6):
    """They lead nowhere once a plan is found: a replan or the observer is not offered them."""
    s, alts, _ = figure_6_6
    assert len(alts) == 1
    assert all(a.possible is None for a in s.planner.set_aside)


def test_a_set_aside_possibility_taken_up_is_planned_in_a_frame_of_its_own():
    """Resumed on its own (as when every other lead has failed), the possibility becomes an
    EXTENSION with a new PCS frame, developed as it would have been (here it ends at its door,
    whose state is unknown: an unknown-failure)."""
    from interpreter.planner.hierarchical_planner import Alternative, Planner, SearchGroup
    s, out = traced_session()
    p = Planner(s)
    p.world = s.initial()
    roots = p.roots("MG", p.cgen("MG"), read_all(FIGURE_6_6)[0])
    g = SearchGroup([Alternative(r, s.domain.max_rank) for r in roots])
    aside = None
    p.searching, p.trace_steps, s.planner = True, True, p
    while aside is None and not g.finished:
        p.search_round(g)
        aside = next((a for bp in g.backpoints for a in bp if a.possible is not None), None)
    assert aside is not None
    name, _, hits = aside.possible
    assert len(hits) == 1
    out.seek(0)
    out.truncate()
    again = SearchGroup([aside.clone()])
    while not again.finished:
        p.search_round(again)
    text = out.getvalue()
    made = re.search(r"\(CONNECTS \?DX (R\d+) \?RY\) in (PCS\d+): database G\d+ \(CONNECTS (D[\d-]+) ", text)
    assert made and made.group(2) != name
    assert re.search(r"in PCS\d+: not satisfied: the alternative ends", text)
    assert not again.done


@pytest.mark.slow
def test_the_other_box_is_found_in_the_model_nearest_the_pushed_box():
    """9.1: (NEXTTO BOX5 BOX2), planned after (NEXTTO BOX4 BOX2), finds BOX2 in R3 (PCS136's
    model, two doors from BOX5 in R15) and not in R5 (PCS139's, three): no EXTENSION is made
    for the other model, as Figure 9-3's G245 is followed at once by PC246."""
    from interpreter.cli.plan import _plan_as_controller
    s, out = traced_session()
    goals = [read_all(g)[0] for g in ("(NEXTTO BOX5 BOX2)", "(NEXTTO BOX4 BOX2)", "(NEXTTO BOX6 BOX1)",
                                      "(INROOM BOX3 R5)")]
    plans = _plan_as_controller(s, goals, 20000)
    text = out.getvalue()
    found = re.findall(r"\(INROOM BOX2 \?RX\) in PCS\d+: database G\d+ \(INROOM BOX2 (R\d+)\)(, extensions \d+)?",
                       text)
    assert found[-1] == ("R3", "")
    (mg,) = [mg for g, _, mg in plans if str(g) == "(NEXTTO BOX5 BOX2)"]
    assert len(mg.alts) == 1
