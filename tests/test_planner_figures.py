"""Main-goal planning reproduces the thesis's plan figures (frame numbers aside)."""

import re
import pytest

from interpreter.lisp.data import Cons, Symbol, from_iter
from interpreter.lisp.reader import read_all
from tests.thesis_paths import FIGURES_DIR

GOLDEN = FIGURES_DIR
FRAME = re.compile(r"^(MG|EX|PCS|PC|G|A|SC|EXECUTE|LINK)\d+$")


def shape(x):
    """The outline with every frame name replaced by its prefix (numbers may differ)."""
    if type(x) is Cons:
        return from_iter(shape(e) for e in x)
    if type(x) is Symbol:
        m = FRAME.match(x)
        return Symbol(m.group(1)) if m else x
    return x


def figure(name):
    """The cleaned figure's outline, read as one datum."""
    (datum,) = read_all((GOLDEN / name).read_text(), name)
    return datum


@pytest.fixture(scope="module")
def session():
    from interpreter.planner.session import Session
    return Session()


def plan(session, goal):
    alts = session.plan_goal(read_all(goal)[0])
    return session.outline(alts)


def without_shortcuts(x):
    """The outline with its (SCn IF ...) entries taken out: the plan before 6.7.2 ran."""
    if type(x) is not Cons:
        return x
    return from_iter(without_shortcuts(e) for e in x
                     if not (type(e) is Cons and type(e.car) is Symbol and e.car.startswith("SC")
                             and type(e.cdr) is Cons and e.cdr.car == "IF"))


@pytest.mark.slow
@pytest.mark.parametrize("goal, fig", [
    ("(INROOM BOX6 R16)", "figure-6-6.lisp"),
    ("(NEXTTO BOX6 BOX1)", "figure-9-1.lisp"),
    ("(NEXTTO BOX4 BOX2)", "figure-9-2.lisp"),
])
def test_outline_matches_figure(session, goal, fig):
    assert shape(plan(session, goal)) == shape(figure(fig))


def test_figure_6_4_is_figure_6_6_before_its_shortcut(session):
    """Figure 6-4 is the plan as first made; 6.7.2 then adds SC79 and nothing else."""
    outline = plan(session, "(INROOM BOX6 R16)")
    assert shape(without_shortcuts(outline)) == shape(figure("figure-6-4.lisp"))
    assert shape(outline) != shape(without_shortcuts(outline))


def test_no_shortcut_through_d15_16(session):
    """(STATE D15-16 OPEN) cannot be observed before the goal is reached (6.7.2, (6-23))."""
    from interpreter.lisp.printer import to_string
    text = to_string(plan(session, "(INROOM BOX6 R16)"))
    assert "IF (STATE D12-16 OPEN)" in text
    assert "IF (STATE D15-16 OPEN)" not in text


def test_the_shortcut_goes_on_in_the_frame_that_failed(session):
    """Figure 6-6's SC79 EX80 holds PCS10, G12 and G17, named by the search before the
    shortcut (6.7: the planning environment of an unknown-failure "is maintained"): the
    shortcut's PCS frame and its two database entries are older than its SC frame, the
    rest of it newer."""
    outline = plan(session, "(INROOM BOX6 R16)")
    num = lambda x: int(re.sub(r"^[A-Z]+", "", str(x)))
    def find_sc(x):
        if type(x) is Cons:
            if type(x.car) is Symbol and x.car.startswith("SC") and type(x.cdr) is Cons and x.cdr.car == "IF":
                return x
            for e in x:
                found = find_sc(e)
                if found is not None:
                    return found
        return None
    sc = find_sc(outline)
    replace = sc.cdr.cdr.cdr.car                   # (REPLACE MG1 (EXn PROG (PCSm PROG entries...)))
    ex = replace.cdr.cdr.car
    pcs = ex.cdr.cdr.car
    entries = list(pcs.cdr.cdr)
    assert num(ex.car) == num(sc.car) + 1 and num(pcs.car) < num(sc.car)
    assert [str(e.cdr.car) for e in entries[:3]] == ["FACT", "FACT", "ASSUMPTION"]
    assert all(num(e.car) < num(sc.car) for e in entries[:2])
    assert all(num(e.car) > num(sc.car) for e in entries[2:] if str(e.car)[0] in "AG")


def test_figure_6_4_linkcondition_and_linkaid(session):
    """(INROOM HAIRRY-REASONER R11) is the LINKCONDITION, to be entered through D11-12 (7-2)."""
    from interpreter.planner.plan import plan_assumptions
    from interpreter.conniver.matcher import instantiate
    alts = session.plan_goal(read_all("(INROOM BOX6 R16)")[0])
    (alt,) = alts
    links = [(c, e) for (_, c, t, e) in plan_assumptions(alt.root, instantiate) if t == "LINKAGE"]
    from interpreter.lisp.printer import to_string
    assert [to_string(c) for c, _ in links] == ["(INROOM HAIRRY-REASONER R11)"]
    (_, entry), = links
    doors = [ld.cdr.cdr.car for ld in entry.linkaids]
    assert any(d is not None and d.car == "D11-12" for d in doors)


def test_thesis_text_prints_ranks_with_point(session):
    alts = session.plan_goal(read_all("(INROOM BOX6 R16)")[0])
    text = session.outline_text(alts, one_line=True)
    assert "(1. (NEXTTO HAIRRY-REASONER BOX6))" in text
    assert text.startswith("(MG")


@pytest.mark.slow
def test_draw_plan_plans_several_goals_as_the_controller():
    """`hairry draw plan` with Example I's five goals plans them as `hairry plan` does: goal
    classes and order, (NEXTTO BOX5 BOX2) after MG132's plan, in its intermediate model, with
    Figure 9-3's shortcut through D3-12."""
    from interpreter.cli.draw import draw_plans
    goals = ["(nextto box5 box2)", "(nextto box4 box2)", "(nextto box6 box1)", "(state d6-7 closed)",
             "(inroom box3 r5)"]
    _, texts = draw_plans(goals)
    heads = [t.splitlines()[0].split(" ", 1)[1] for t in texts]
    assert heads == ["(INROOM BOX3 R5)", "(NEXTTO BOX6 BOX1)", "(NEXTTO BOX4 BOX2)", "(NEXTTO BOX5 BOX2)",
                     "(STATE D6-7 CLOSED)"]
    mg132 = texts[2].split(" ", 1)[0]
    assert re.search(rf"G\d+ FACT \(INROOM BOX2 R3\) \({mg132} PCS\d+\)", texts[3])
    assert re.search(r"SC\d+ IF \(STATE D3-12 OPEN\) REPLACE PC\d+", texts[3])
