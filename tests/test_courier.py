"""The courier domain (domains/courier.lisp): a second domain with its own agent, place predicate and operators."""

from pathlib import Path

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.conniver.matcher import instantiate
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.plan import plan_actions, plan_assumptions

DOMAINS = Path(__file__).parent.parent / "domains"
COURIER = [str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / "ring.lisp")]
WORLDS = DOMAINS / "courier" / "worlds"


def session(*lisp):
    """A session of the courier on its ring floor plan, each Lisp text of lisp evaluated after loading."""
    from interpreter.planner.session import Session
    s = Session(COURIER)
    for text in lisp:
        s.interp.eval_text(text)
    return s


def actions(alt):
    return [to_string(a) for a in plan_actions(alt.root, instantiate)]


def test_the_declaration_names_the_couriers_own_words():
    d = session().domain
    assert (str(d.agent()), str(d.place_predicate())) == ("COURIER", "AT")
    assert d.one_value(read_all("LOCK")[0]) == 2


def test_plan_carries_the_package_either_way_round_the_ring():
    (goal,) = read_all("(AT PKG1 RC)")
    alts = session().plan_goal(goal)
    assert sorted(tuple(actions(a)) for a in alts) == [
        ("(PICKUP PKG1)", "(MOVE DAB RB)", "(MOVE DBC RC)", "(PUTDOWN PKG1)"),
        ("(PICKUP PKG1)", "(MOVE DAD RD)", "(MOVE DCD RC)", "(PUTDOWN PKG1)")]
    for a in alts:   # every lock on the way is assumed open (LOGIC), none is known
        types = sorted(t for (_, _, t, _) in plan_assumptions(a.root, instantiate))
        assert types == ["LOGIC", "LOGIC"]


def test_an_assumed_place_replaces_the_agents_initial_place():
    """The package is fetched from RB: the LINKAGE assumption puts the courier in RB, so it
    must walk back to RA to put the package down (the initial (AT COURIER RA) no longer holds)."""
    s = session("(REMOVE '(AT PKG1 RA) INITIAL) (ADD '(AT PKG1 RB) INITIAL)")
    (alt,) = s.plan_goal(read_all("(AT PKG1 RA)")[0])
    assert actions(alt) == ["(PICKUP PKG1)", "(MOVE DAB RA)", "(PUTDOWN PKG1)"]
    links = [to_string(c) for (_, c, t, _) in plan_assumptions(alt.root, instantiate) if t == "LINKAGE"]
    assert links == ["(AT COURIER RB)"]
