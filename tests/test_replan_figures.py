"""Replanning (7.3) and planning in intermediate models (6.9) reproduce Figures 7-1 and 9-3 to 9-5."""

import pytest

from interpreter.lisp.data import Cons, Symbol
from interpreter.lisp.reader import read_all
from tests.test_planner_figures import figure, shape

WORLDS = "domains/worlds"


def run(goals, world):
    """A whole run, quietly: the RunResult (world: a path from the top directory, or absolute)."""
    import os
    from interpreter.lisp.paths import repo_root
    from interpreter.cli.solve import solve
    return solve(goals, None, os.path.join(repo_root(), world))


@pytest.fixture(scope="module")
def example_1():
    from interpreter.cli.solve import example_spec
    return run(*example_spec("1"))


@pytest.fixture(scope="module")
def example_2():
    from interpreter.cli.solve import example_spec
    return run(*example_spec("2"))


def entries(x, out=None):
    """The plan's entries in order (G, A, 1., EXECUTE and the SC headers), the nesting left out."""
    out = [] if out is None else out
    if type(x) is not Cons:
        return out
    head = x.car
    if type(head) is int or (type(head) is Symbol and head[:1] in "GA" and head[1:].isdigit()) \
            or (type(head) is Symbol and head.startswith("EXECUTE")):
        out.append(shape(x))
        return out
    if type(head) is Symbol and head.startswith("SC"):
        out.append(shape(Cons(head, Cons(x.cdr.car, Cons(x.cdr.cdr.car, None)))))
    while type(x) is Cons:
        entries(x.car, out)
        x = x.cdr
    return out


@pytest.mark.slow
def test_figure_7_1_replan_after_the_link_through_d4_11():
    """7.3: D4-11 seen open, the link to R11 breaks the LINKAID through D11-12; the replan
    pushes BOX6 by R15, with the old plan as shortcut SC592 and the new one through D15-16."""
    result = run(["(inroom box6 r16)"], f"{WORLDS}/d4-11-open.lisp")
    (name, outline), = result.run.replans
    assert shape(outline) == shape(figure("figure-7-1.lisp"))


@pytest.mark.slow
def test_figure_9_5_replan_of_example_2(example_2):
    (name, outline), = example_2.run.replans
    assert shape(outline) == shape(figure("figure-9-5.lisp"))


@pytest.mark.slow
def test_figure_9_4_replan_of_example_1(example_1):
    """Figure 9-4 exactly: the replan takes up the backpoint's alternative through D3-12, whose
    (STATE D3-12 OPEN) was assumed in the first planning (A90), and plans on from there."""
    (name, outline), = example_1.run.replans
    assert entries(outline) == entries(figure("figure-9-4.lisp"))


class Planned(Exception):
    """Raised to stop a run once its first class is planned."""


def first_class_plans():
    """The main-goal plans of Example I's first class, before any linking."""
    from interpreter.world.answers import WorldAnswers
    from interpreter.planner.controller import Run
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript
    from interpreter.cli.solve import example_spec
    from interpreter.world.simulator import World
    goals, world_file = example_spec("1")
    session = Session()
    world = World.from_file(world_file, list(session.initial().facts()))

    class Stop(Run):
        def execute_class(self, mgs):
            self.planned = mgs
            raise Planned

    r = Stop(session, WorldAnswers(world), Transcript(None), world)
    with pytest.raises(Planned):
        r.solve([read_all(g)[0] for g in goals])
    return session, r.planned


@pytest.mark.slow
def test_figure_9_3_plan_in_the_intermediate_model_of_mg132():
    """(NEXTTO BOX5 BOX2) is planned after each subplan of (NEXTTO BOX4 BOX2); the one after
    PCS136 wins, its facts tagged (MG132 PCS136), PCS139 is pruned, the shortcut goes by D3-12."""
    from interpreter.planner.plan import node_form
    from interpreter.conniver.matcher import instantiate
    session, mgs = first_class_plans()
    from interpreter.lisp.printer import to_string
    by_goal = {to_string(mg.goal): mg for mg in mgs}
    mg132, mg233 = by_goal["(NEXTTO BOX4 BOX2)"], by_goal["(NEXTTO BOX5 BOX2)"]
    assert len(mg132.alts) == 1 and mg233.deps == [mg132]
    forms = [shape(node_form(a.root, instantiate)) for a in mg233.alts]
    assert shape(figure("figure-9-3.lisp")) in forms


@pytest.mark.slow
def test_figure_9_3_is_the_only_subplan():
    """The subplan through R11 and R4 is as long but has no shortcut: inferior by 6.8, it is dropped."""
    session, mgs = first_class_plans()
    from interpreter.lisp.printer import to_string
    mg233 = [mg for mg in mgs if to_string(mg.goal) == "(NEXTTO BOX5 BOX2)"][0]
    assert len(mg233.alts) == 1
