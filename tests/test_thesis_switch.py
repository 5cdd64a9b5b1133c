"""`--thesis`: Examples I and II under the thesis's own system (every extension off).

Example II runs exactly as with the default policy. Example I needs one extension to run
the thesis's 42 actions: `prefer_fewest_known_actions`, the tie-break among the shortest
links that picks Figure 9-3's subplan for (NEXTTO BOX5 BOX2) over the extra one hairry
keeps (docs/fidelity.md, "Among the shortest links, the fewest actions as the world is
known now"). Without it the robot still meets every goal, by the other subplan, in 46.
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


def test_example_1_under_the_thesis_needs_only_the_link_tie_break():
    _, text, ok = run("1", Policy.thesis().changed(prefer_fewest_known_actions=True))
    assert ok and text == golden(1)


def test_example_1_under_the_thesis_takes_the_other_subplan_of_nextto_box5_box2():
    actions, text, ok = run("1", Policy.thesis())
    default, _, _ = run("1", Policy())
    assert ok and len(default) == 42 and len(actions) == 46
    # The runs are the same up to the plan for (NEXTTO BOX5 BOX2), the fourth box goal.
    same = next(i for i, (a, b) in enumerate(zip(actions, default)) if a != b)
    assert actions[:same] == default[:same] and same > 20
    assert "(NEXTTO BOX5 BOX2)" in text


def test_the_thesis_switch_reaches_the_run():
    status, text = run_scenario(["example", "1", "--thesis"])
    assert status == 0 and text != golden(1)
