"""The trace of the EXECUTOR, the observer and going to look (`--trace N`, interpreter/planner/trace.hy)."""

import io
import re

import pytest

import hy  # noqa: F401  -- the planning system is written in Hy
from interpreter.cli.main import main
from interpreter.cli.solve import example_spec, solve
from interpreter.planner.trace import Trace
from tests.test_random_runs import DOMAIN, case
from tests.test_run_behaviour import corridor


def own_lines(text):
    """The EXECUTOR and OBSERVER lines of a trace, indented from the shallowest of them.

    The CONTROLLER's lines nest them all by the same steps; what these tests check is how
    the executor's own lines nest among themselves."""
    lines = [l for l in text.splitlines() if l.startswith(("EXECUTOR ", "OBSERVER "))]
    col = len("CONTROLLER ")
    least = min((len(l) - len(l[col:].lstrip(" ")) - col for l in lines), default=0)
    return [l[:col] + l[col + least:] for l in lines]


def traced(level, goals, domain, world):
    """The executor's and observer's trace lines of a run at level, and the run."""
    out = io.StringIO()
    r = solve(goals, domain, world, out=io.StringIO(), trace=Trace(level, out=out))
    return own_lines(out.getvalue()), r


@pytest.mark.slow
def test_example_1_traced_at_level_2():
    """Example I's first question and its answer, what was learned, its first action, an
    execution planning nested under the plan that needed it, and level 2's conditions and
    reasons for asking."""
    goals, w = example_spec("1")
    lines, r = traced(2, goals, None, w)
    assert r.satisfied()
    # The first questions are asked while the links are planned, nested deeper than the
    # execution: they are found by their words, whatever their indent.
    flat = [" ".join(l.split()) for l in lines]
    asked = flat.index("OBSERVER IS (STATE D4-11 OPEN) ? IN R4: NO")
    assert flat[asked + 1:asked + 3] == ["OBSERVER LEARNED (NOT (STATE D4-11 OPEN))",
                                         "OBSERVER LEARNED (STATE D4-11 CLOSED)"]
    assert flat[asked - 1] == "OBSERVER (STATE D4-11 OPEN): ASKED, VISIBLE HERE IN R4"
    assert "OBSERVER (STATE D6-7 OPEN): NOT ASKED, NOT VISIBLE HERE IN R4" in flat
    assert any(re.fullmatch(r"OBSERVER \S.*: NOT ASKED, ASKED BEFORE .*IN R\d+", l) for l in flat)
    actions = [l for l in lines if " ACTION " in l]
    assert len(actions) == len(r.run.review) == 42
    assert actions[0] == "EXECUTOR     ACTION (GOTOD D4-7) IN R4"   # planned during execution: nested
    first = lines.index(actions[0])
    assert lines[first - 6:first - 4] == ["EXECUTOR   EXECUTION PLANNING (NEXTTO HAIRRY-REASONER D4-7)",
                                          "EXECUTOR     PLANNED MG637 (NEXTTO HAIRRY-REASONER D4-7)"]
    assert lines[0].startswith("EXECUTOR   EXECUTING LINK") or lines[0].startswith("OBSERVER")
    assert "EXECUTOR   CONDITION (NEXTTO HAIRRY-REASONER D4-7): FALSE" in lines
    assert sum(l.startswith("EXECUTOR") and "EXECUTION PLANNING (" in l for l in lines) == 17
    assert sum("SHORTCUT TAKEN" in l for l in lines) == 1


@pytest.mark.slow
def test_example_1_transcript_is_the_same_with_the_trace(capsys):
    """--trace writes to stderr only: standard output is byte-identical but for the CPU time."""
    runtime = re.compile(r"TOTAL RUNTIME: [0-9.]+ seconds")
    assert main(["example", "1"]) == 0
    plain = capsys.readouterr()
    assert main(["example", "1", "--trace", "1"]) == 0
    with_trace = capsys.readouterr()
    assert runtime.sub("", with_trace.out) == runtime.sub("", plain.out)
    err = own_lines(with_trace.err)
    assert "OBSERVER IS (STATE D4-11 OPEN) ? IN R4: NO" in [" ".join(l.split()) for l in err]
    assert "EXECUTOR     ACTION (GOTOD D4-7) IN R4" in err
    assert plain.err == ""


def test_level_0_writes_nothing_and_level_1_no_conditions(tmp_path):
    domain, w = corridor(tmp_path, 3, "bb", ["D1-2", "D2-3"])
    assert traced(0, ["(state d2-3 closed)"], domain, w)[0] == []
    lines, _ = traced(1, ["(state d2-3 closed)"], domain, w)
    assert "EXECUTOR   ACTION (CLOSE D2-3) IN R3" in lines
    assert not any("CONDITION" in l or "NOT ASKED" in l for l in lines)


@pytest.mark.slow
def test_trips_to_look_and_protections_set_aside_are_traced(tmp_path):
    """Seed 161's robot goes to R4 to look, the trip ending when (STATE D1-4 OPEN) is seen;
    seed 102 sets protections aside during execution."""
    out = io.StringIO()
    plan, goals = case(161).plan()
    floor, world = plan.write(str(tmp_path))
    solve(goals, [DOMAIN, floor], world, out=io.StringIO(), trace=Trace(1, out=out))
    lines = own_lines(out.getvalue())
    flat = [" ".join(l.split()) for l in lines]
    indent = [len(l) - len(l[len("CONTROLLER "):].lstrip(" ")) for l in lines]
    assert any(l.startswith("EXECUTOR GOING TO LOOK FOR ") and "(STATE D1-4 OPEN)" in l for l in flat)
    trip = next(i for i, l in enumerate(flat) if l.startswith("EXECUTOR TRIP TO LOOK: TO R4 BY MG"))
    assert "(STATE D1-4 OPEN)" in flat[trip]
    ended = next(i for i, l in enumerate(flat) if "TRIP TO LOOK ENDED" in l)
    assert ended > trip and flat[ended] == "EXECUTOR TRIP TO LOOK ENDED, NOW KNOWN: (STATE D1-4 OPEN)"
    assert indent[ended] == indent[trip] + 2   # the trip's own lines are nested under it
    assert any(l.startswith("EXECUTOR NO ROUTE TO R6 TO LOOK FROM: ") for l in flat)

    plan, goals = case(102).plan()
    (tmp_path / "102").mkdir()
    floor, world = plan.write(str(tmp_path / "102"))
    out = io.StringIO()
    solve(goals, [DOMAIN, floor], world, out=io.StringIO(), trace=Trace(1, out=out))
    assert re.search(r"EXECUTOR +(PROTECTIONS OF GOALS RANKED BELOW \d+|EVERY PROTECTION) SET ASIDE TO PLAN \(",
                     out.getvalue())
