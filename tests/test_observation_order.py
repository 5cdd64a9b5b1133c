"""The order in which the robot looks at what open plans rest on (observer.hy relevant-facts)."""

import hy  # noqa: F401  (the planner is Hy)

from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.observer import Observer
from interpreter.planner.plan import ASSUMPTION, CondNode, Entry, ExNode, PcsNode


def plan(name, *conds):
    """A one-step plan whose PCS assumes conds, in that order."""
    entries = [Entry(ASSUMPTION, 1, read_all(c, "<t>")[0], name=f"A{i}", atype="LOGIC")
               for i, c in enumerate(conds)]
    return CondNode("MG", name, read_all("(G)", "<t>")[0],
                    ExNode(f"EX-{name}", f"EXECUTE-{name}", None, PcsNode(f"PCS-{name}", None, {}, entries)))


def facts(plans):
    """The printed conditions the observer would look at, in order."""
    return [to_string(c) for c in Observer(None, None, None).relevant_facts(plans)]


def test_plans_in_order_each_in_execution_order_once():
    """Plain plans: each plan's conditions in its order, plan after plan, a condition met again not repeated."""
    a = plan("A", "(STATE D1 OPEN)", "(AT X D1)")
    b = plan("B", "(STATE D2 OPEN)", "(STATE D1 OPEN)")
    assert facts([a, b]) == ["(STATE D1 OPEN)", "(AT X D1)", "(STATE D2 OPEN)"]


def test_unresolved_subplans_what_decides_between_them_first():
    """A goal's unresolved subplans (a tuple): the conditions only some rest on first, then those all rest on."""
    a = plan("A", "(STATE D1 OPEN)", "(AT X D1)")
    b = plan("B", "(STATE D1 OPEN)", "(AT Y D1)")
    assert facts([(a, b)]) == ["(AT X D1)", "(AT Y D1)", "(STATE D1 OPEN)"]
    # The same plans looked at one by one keep each plan's own order.
    assert facts([a, b]) == ["(STATE D1 OPEN)", "(AT X D1)", "(AT Y D1)"]


def test_unresolved_subplans_after_what_came_before():
    """A condition an earlier plan already gave keeps its earlier place."""
    first = plan("F", "(STATE D1 OPEN)")
    a = plan("A", "(STATE D1 OPEN)", "(AT X D1)")
    b = plan("B", "(STATE D2 OPEN)")
    assert facts([first, (a, b)]) == ["(STATE D1 OPEN)", "(AT X D1)", "(STATE D2 OPEN)"]
