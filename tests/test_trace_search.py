"""The planner's trace: PLANNER, UNKNOWN, ASSUME and SHORTCUT lines by level, the database's lookups at 3, and the same plan."""

import re
from io import StringIO

import hy  # noqa: F401  (the planner is written in Hy)
import pytest

from interpreter.conniver import Interpreter
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.session import Session
from interpreter.planner.trace import Trace

GOAL = "(INROOM BOX6 R16)"


def planned(level):
    """(outline text, trace lines) of GOAL planned in a fresh session tracing at level."""
    out = StringIO()
    s = Session(trace=Trace(level, out=out))
    alts = s.plan_goal(read_all(GOAL)[0])
    return s.outline_text(alts), out.getvalue().splitlines()


@pytest.fixture(scope="module")
def runs():
    """GOAL planned at each level 0 to 3."""
    return {level: planned(level) for level in range(4)}


def tagged(lines, tag):
    """The texts of the lines tagged tag, without the tag and the indent."""
    return [line[len(tag):].strip() for line in lines if line.split(" ", 1)[0] == tag]


def test_the_plan_is_the_same_at_every_level(runs):
    assert runs[1][0] == runs[0][0] and runs[2][0] == runs[0][0] and runs[3][0] == runs[0][0]


def test_nothing_at_level_0(runs):
    assert runs[0][1] == []


def test_level_1_says_the_planning_begun_and_ended_and_the_shortcut_made(runs):
    outline, lines = runs[1]
    planner = tagged(lines, "PLANNER")
    assert planner[0] == f"MAINGOAL planning begun: {GOAL}"
    ended = [t for t in planner if t.startswith("MAINGOAL planning ended")]
    assert len(ended) == 1 and re.fullmatch(r"MAINGOAL planning ended: steps \d+, plans found 1", ended[0])
    made = tagged(lines, "SHORTCUT")
    assert made and all(" IF " in t and " REPLACE " in t for t in made)
    name = made[0].split()[0]
    assert name.startswith("SC") and f"({name} IF" in outline
    assert not tagged(lines, "UNKNOWN") and not tagged(lines, "ASSUME")
    assert not [t for t in planner if t.startswith("step ")]


def test_level_2_says_each_step_unknown_test_and_assumption(runs):
    outline, lines = runs[2]
    steps = [t for t in tagged(lines, "PLANNER") if t.startswith("step ")]
    assert steps[0].startswith(f"step 1 alternative 1: ")
    hows = " ".join(steps)
    assert "database G" in hows and "assumption A" in hows and "action, operators" in hows
    assert any(t.startswith("backpoint: set aside") for t in tagged(lines, "PLANNER"))
    unknown = tagged(lines, "UNKNOWN")
    assert unknown and all(re.search(r" in PCS\d+: (KNOWN|MISSING|PROTECTED)", t) for t in unknown)
    assume = tagged(lines, "ASSUME")
    assert assume
    # Each assumption's frame name and type as the printed plan has them, where the plan kept it.
    kept = [t.split()[:2] for t in assume if f"({t.split()[0]} ASSUMPTION" in outline]
    assert kept
    for name, atype in kept:
        assert re.search(rf"\({name} ASSUMPTION .* {atype}\)", outline)
    assert not [t for t in tagged(lines, "PLANNER") if t.startswith("lookup ")]


def test_level_3_says_every_database_lookup(runs):
    lookups = [t for t in tagged(runs[3][1], "PLANNER") if t.startswith("lookup ")]
    assert lookups and all(re.fullmatch(r"lookup \(.*\): answers \d+", t) for t in lookups)
    assert f"lookup (CONNECTS ?DX R16 ?RY): answers 4" in lookups


def test_the_lookup_hook_is_off_after_the_planning():
    s = Session(trace=Trace(3, out=StringIO()))
    s.plan_goal(read_all(GOAL)[0])
    assert s.interp.db.on_lookup is None


def test_the_database_calls_its_lookup_hook_with_the_pattern_and_the_answers():
    interp = Interpreter()
    interp.eval_text("(ADD '(ON A B)) (ADD '(ON C B))")
    seen = []
    interp.db.on_lookup = lambda pattern, ctx, answers: seen.append((to_string(pattern), len(answers)))
    interp.eval_text("(GETALL '(ON ?X B))")
    interp.eval_text("(FETCH '(ON ?X D))")
    assert seen[0] == ("(ON ?X B)", 2) and ("(ON ?X D)", 0) in seen
