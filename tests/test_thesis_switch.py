"""`--thesis`: Examples I and II under the thesis's own system (every extension off).

Both run exactly as with the default policy: their golden transcripts, the thesis's 42 and
40 actions.  The switch reaches the run all the same: on a generated world whose main goal
cannot be planned for want of facts, the default goes to look and the thesis's system does
not (docs/fidelity.md, "Going to look").
"""

import io

import pytest

import hy  # noqa: F401  -- the planning system is written in Hy
from interpreter.cli.goldens import golden_path, mask_clock, run_scenario
from interpreter.cli.solve import example_spec, solve
from interpreter.planner.policy import Policy
from interpreter.lisp.printer import to_string

pytestmark = pytest.mark.slow


def run(number, policy):
    """(actions as printed, masked transcript, all goals met) of Example number under policy."""
    goals, world = example_spec(number)
    out = io.StringIO()
    r = solve(goals, None, world, out=out, policy=policy)
    return [to_string(a) for a in r.run.review], mask_clock(out.getvalue()), r.satisfied()


def golden(number):
    """The golden transcript of Example number (clock masked)."""
    return golden_path(f"example-{number}").read_text(encoding="utf-8")


def test_example_2_under_the_thesis_is_its_golden_transcript():
    status, text = run_scenario(["example", "2", "--thesis"])
    assert status == 0
    assert text == golden(2)


def test_example_1_under_the_thesis_is_its_golden_transcript():
    status, text = run_scenario(["example", "1", "--thesis"])
    assert status == 0
    assert text == golden(1)


def test_example_1_under_the_thesis_runs_the_thesiss_actions_without_the_link_tie_break():
    """Figure 9-3 is the only subplan of (NEXTTO BOX5 BOX2): there is no tie for
    prefer_fewest_known_actions to break."""
    actions, _, ok = run("1", Policy.thesis())
    tie_broken, _, _ = run("1", Policy.thesis().changed(prefer_fewest_known_actions=True))
    assert ok and len(actions) == 42 and actions == tie_broken


def test_the_thesis_switch_reaches_the_run(tmp_path):
    from tests.test_random_runs import case
    plan, goals = case(28).plan()
    floor, world = plan.write(str(tmp_path))
    argv = ["solve", *goals, "--domain", "domains/boxes-and-rooms.lisp",
            "--domain", floor, "--world", world]
    _, default = run_scenario(argv)
    _, thesis = run_scenario(["--thesis", *argv])
    first = "INITIATING PLANNING MG1 (INROOM BOX1 R5)"
    assert first in default and first in thesis
    assert "NO PLAN FOUND FOR MG1 (INROOM BOX1 R5)" in thesis
    assert "NO PLAN FOUND FOR MG1 (INROOM BOX1 R5)" not in default
