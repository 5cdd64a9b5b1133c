"""The policy fields read by the CONTROLLER, the MAINGOAL planner and the LINKER: each set to
its thesis value (Policy().changed(field=thesis)) changes the run where the extension matters.

The worlds are those of tests/test_run_behaviour.py (a corridor, a small floor plan, bench
worlds) and of tests/test_random_runs.py (seeded floor plans of 4-9 rooms).  Two fields are
not shown on a small world: look_before_stranding (docs/fidelity.md's case is grid r200 s1
g9) and link_rounds, whose thesis value is its default (it is a bound, kept under --thesis);
link_rounds=0 shows that the class reads it.
"""

import tempfile

import pytest

from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.cli.solve import solve
from interpreter.planner.policy import FIELDS, Policy
from tests.test_random_runs import DOMAIN, case
from tests.test_run_behaviour import _bench_world, actions, corridor, cut_off_world

THESIS = {f.name: f.thesis for f in FIELDS}


def thesis(*names):
    """The default policy with the named fields at their thesis values."""
    return Policy().changed(**{n: THESIS[n] for n in names})


def seeded(seed, policy, tmp_path):
    """The run of tests/test_random_runs.py's case `seed` under policy."""
    plan, goals = case(seed).plan()
    floor, w = plan.write(str(tmp_path))
    return solve(goals, [DOMAIN, floor], w, policy=policy)


def lines_after(r, prefix):
    """The transcript's lines after the first that starts with prefix."""
    lines = r.run.transcript.lines
    i = next(k for k, l in enumerate(lines) if l.startswith(prefix))
    return lines[i + 1:]


# ---------------------------------------------------------------------------
# LINKER
# ---------------------------------------------------------------------------


@pytest.mark.slow
def test_avoid_stranding_off_lets_the_plan_shut_the_robot_in(tmp_path):
    """Both doors open into R1 and R2: closing D1-2 first leaves no way to R2 (D2-3 unmet)."""
    domain, w = corridor(tmp_path, 3, "aa", ["D1-2", "D2-3"], ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)"])
    goals = ["(state d2-3 closed)", "(state d1-2 closed)"]
    assert solve(goals, domain, w).satisfied()
    r = solve(goals, domain, w, policy=thesis("avoid_stranding"))
    assert actions(r) == ["(GOTOD D1-2)", "(CLOSE D1-2)"]
    assert [to_string(g) for g, _ in r.run.unmet] == ["(STATE D2-3 CLOSED)"]


def test_stranding_grades_off_closes_the_way_for_good_first(tmp_path):
    """Without the two grades every plan strands the robot alike, and the plan already linked
    (closing D1-2) goes first: R2, where D2-3 is to be opened, is cut off."""
    goals, domain, w = cut_off_world(tmp_path)
    r = solve(goals, domain, w, policy=thesis("stranding_grades"))
    acts = actions(r)
    assert acts[:2] == ["(GOTOD D1-2)", "(CLOSE D1-2)"] and "(OPEN D2-3)" not in acts
    assert [to_string(g) for g, _ in r.run.unmet] == ["(STATE D2-3 OPEN)"]


@pytest.mark.slow
def test_stale_saved_links_off_keeps_a_link_through_a_door_closed_since(tmp_path):
    """7.2's rule alone: a saved link stays valid while none of its assumptions is false,
    though a door it found open in the real world is closed now."""
    import hy  # noqa: F401
    from interpreter.planner.hierarchical_planner import Planner

    domain, w = corridor(tmp_path, 3, "bb", ["D1-2", "D2-3"], ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)"])
    r = solve(["(state d1-2 open)"], domain, w, policy=thesis("stale_saved_links"))
    session, linker = r.run.session, r.run.linker
    goal, door = read_all("(inroom hairry-reasoner r3) (state d1-2 open)")
    alts = Planner(session, phase="LINK", min_rank=2).plan("LINK", goal, session.initial())
    session.unlearn(door)
    assert alts and all(linker.hyx_still_validXquestion_markX(la) for la in alts)
    session.policy = Policy()
    assert not any(linker.hyx_still_validXquestion_markX(la) for la in alts)


@pytest.mark.parametrize("policy, linkable", [(Policy(), False), (thesis("link_not_assuming_own_goal"), True)])
def test_a_trial_link_may_assume_its_plans_goal_only_with_the_rule_off(tmp_path, policy, linkable):
    """D1-2 opens into R2 and its state is unknown: a link to R2, the room the door is opened
    from, can be planned only by assuming the door open -- the goal of the plan it leads into."""
    import hy  # noqa: F401
    from interpreter.planner.controller import Run
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript

    domain, _ = corridor(tmp_path, 2, "b", [])
    s = Session(domain, policy=policy)
    linker = Run(s, None, Transcript(None, False), None, 20000).linker
    room, door = read_all("(inroom hairry-reasoner r2) (state d1-2 open)")
    assert linker.hyx_can_linkXquestion_markX(room, s.initial(), [door]) is linkable


def test_prefer_fewest_known_actions_off_takes_the_first_link_of_the_shortest(tmp_path):
    """Seed 65: among the shortest links, the one into the subplan with the fewest actions as
    the world is known now runs in 18 actions; without the tie-break the run takes 19."""
    base = actions(seeded(65, Policy(), tmp_path))
    other = actions(seeded(65, thesis("prefer_fewest_known_actions"), tmp_path))
    assert (len(base), len(other)) == (18, 19)


# ---------------------------------------------------------------------------
# CONTROLLER
# ---------------------------------------------------------------------------


def test_look_at_unknown_goals_off_looks_only_for_what_the_links_lacked(tmp_path):
    """Seed 4, (STATE D3-4 OPEN): no link to R4 can be planned; the robot first goes to look at
    the goal itself (from R3), and without the rule only for the facts the link lacked."""
    first = lambda r: lines_after(r, "INITIATE LINK PLANNING")[0]
    assert first(seeded(4, Policy(), tmp_path)) == "EXECUTION PLANNING BEGINNING (INROOM HAIRRY-REASONER R3)"
    assert first(seeded(4, thesis("look_at_unknown_goals"), tmp_path)) == \
        "EXECUTION PLANNING BEGINNING (INROOM HAIRRY-REASONER R2)"


def test_restore_rounds_off_leaves_a_failed_goal_as_it_is(tmp_path):
    """Seed 16: the plan of (NEXTTO BOX2 BOX1) fails while running; the restore rounds plan it
    again from the present world (in vain here), and with none the run ends there."""
    again = "EXECUTION PLANNING BEGINNING (NEXTTO BOX2 BOX1)"
    r = seeded(16, Policy(), tmp_path)
    assert lines_after(r, "EXECUTION OF MG1 (NEXTTO BOX2 BOX1) FAILED")[0] == again
    r = seeded(16, thesis("restore_rounds"), tmp_path)
    assert lines_after(r, "EXECUTION OF MG1 (NEXTTO BOX2 BOX1) FAILED")[0] == "REVIEW OF PLAN EXECUTED"


def test_link_rounds_bounds_the_linking_of_a_class(tmp_path):
    """link_rounds is a bound (the thesis's value is its default); with none, no link is
    planned: the class gives up on its goal at once (the restore round then plans it alone)."""
    domain, w = corridor(tmp_path, 3, "bb", ["D1-2", "D2-3"], ["(STATE D1-2 OPEN)"])
    linked = lambda r: any(l.startswith("INITIATE LINK PLANNING") for l in r.run.transcript.lines)
    assert linked(solve(["(state d2-3 closed)"], domain, w))
    r = solve(["(state d2-3 closed)"], domain, w, policy=Policy().changed(link_rounds=0))
    assert lines_after(r, "FINISHED PLANNING MG1")[0] == "NO LINK FOUND FOR MG1 (STATE D2-3 CLOSED)"
    assert not linked(r)


# ---------------------------------------------------------------------------
# MAINGOAL
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("field", ["go_to_look", "max_main_looks", "main_retry_budget"])
def test_a_main_goal_that_cannot_be_planned_for_want_of_facts_looks_only_with_the_policy(tmp_path, field):
    """Seed 28, (INROOM BOX1 R5): the first planning fails for want of door states; the
    MAINGOAL planner goes to look and plans again (MG76).  With going to look off, or no looks
    or no retry budget for main goals, the failure stands and execution planning takes over."""
    r = seeded(28, Policy(), tmp_path)
    assert "NO PLAN FOUND FOR MG1 (INROOM BOX1 R5)" not in r.run.transcript.lines
    assert "INITIATING PLANNING MG76 (INROOM BOX1 R5)" in r.run.transcript.lines
    r = seeded(28, thesis(field), tmp_path)
    assert lines_after(r, "INITIATING PLANNING MG1 (INROOM BOX1 R5)")[0] == "NO PLAN FOUND FOR MG1 (INROOM BOX1 R5)"


@pytest.mark.slow
def test_backpoint_shortening_off_keeps_the_first_plan_found(tmp_path):
    """bench/bench_actions.py's mid world 1051, the robot going to look by known routes only
    (hope_on_routes_to_look off, which takes 14 either way): 22 actions with the routes set
    aside searched on (tests/test_run_behaviour.py), 27 with the plans found first."""
    from domains.floorgen import generate
    plan = generate(1051, rooms=12, boxes=3, layout="grid")
    floor, w = plan.write(str(tmp_path))
    r = solve(plan.goals(2), [DOMAIN, floor], w, policy=thesis("backpoint_shortening", "hope_on_routes_to_look"))
    assert r.run.shorten is None and r.satisfied() and len(r.run.review) == 27


def _r14(policy):
    """graph r14 s1 g10 p0.8 (bench) under policy: the run and two of its main goals."""
    with tempfile.TemporaryDirectory() as tmp:
        domain, w, goals = _bench_world("graph r14 s1 g10 p0.8", tmp)
        r = solve(goals, domain, w, policy=policy)
    mgs = {to_string(m.goal): m for m in r.run.mgs}
    return r, mgs["(NEXTTO BOX4 BOX3)"], mgs["(NEXTTO BOX3 BOX1)"]


def _pushes(mg):
    import hy  # noqa: F401
    from interpreter.conniver.matcher import instantiate
    from interpreter.planner.plan import plan_actions
    return [to_string(a) for a in plan_actions(mg.alts[0].root, instantiate) if "PUSHTHRUDR" in to_string(a)]


@pytest.mark.slow
def test_chain_intermediate_models_off_reads_the_earlier_plan_from_the_initial_model():
    """(NEXTTO BOX4 BOX3) comes after (NEXTTO BOX6 BOX3), planned after (INROOM BOX3 R14):
    read on the initial model, BOX3 is still in R8, and BOX4 is pushed there."""
    _, mg, _ = _r14(thesis("chain_intermediate_models"))
    assert _pushes(mg) == ["(PUSHTHRUDR BOX4 D5-8 R8)"]


@pytest.mark.slow
def test_overlay_objects_off_plans_a_goal_after_one_earlier_plan_only():
    """(NEXTTO BOX3 BOX1) after (NEXTTO BOX5 BOX1) only, BOX3 where the initial model has it:
    BOX1 is pushed to BOX3 (with the overlay, no push: each box where its last plan leaves it)."""
    r, _, mg = _r14(thesis("overlay_objects"))
    assert [to_string(d.goal) for d in mg.deps] == ["(NEXTTO BOX5 BOX1)"]
    assert _pushes(mg) and all("BOX1" in p for p in _pushes(mg))
    assert len(r.run.review) == 142
