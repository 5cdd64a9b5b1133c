"""The policy's fields read by the EXECUTOR, going to look and the observer: each changes a run.

Each test runs a small world under the default policy and with one field changed
(`Policy().changed(field=value)`, mostly to its thesis value), and checks what the field
is for.  The worlds are tests/test_random_runs.py's generated ones (by seed) or the
corridors of tests/test_run_behaviour.py.  Those over a third of a second are marked slow.
"""

import io

import pytest

import hy  # noqa: F401  -- the planning system is written in Hy
from interpreter.cli.solve import solve
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.policy import Policy
from tests.test_random_runs import DOMAIN, case
from tests.test_run_behaviour import corridor


def run_seed(seed, tmp_path, **changes):
    """The run of test_random_runs's case `seed` under the default policy with changes."""
    plan, goals = case(seed).plan()
    floor, world = plan.write(str(tmp_path))
    return solve(goals, [DOMAIN, floor], world, out=io.StringIO(), policy=Policy().changed(**changes))


def actions(r):
    return [to_string(a) for a in r.run.review]


def questions(r):
    return [(str(room), to_string(fact)) for room, fact, _ in r.run.observer.questions]


def begun(r):
    """The conditions of the EXECUTION PLANNING episodes, in order."""
    return [l[len("EXECUTION PLANNING BEGINNING "):] for l in r.run.transcript.lines
            if l.startswith("EXECUTION PLANNING BEGINNING ")]


@pytest.mark.slow
def test_go_to_look_off_leaves_a_planning_short_of_facts_failed(tmp_path):
    """Seed 161: (INROOM BOX1 R8) depends on doors the robot cannot see from R5.  By default
    it goes to R6 to look and meets every goal; with go_to_look off no trip to look is made
    and the planning's failure for want of facts stands, as in the thesis."""
    r = run_seed(161, tmp_path)
    assert r.satisfied() and "(INROOM HAIRRY-REASONER R6)" in begun(r)
    off = run_seed(161, tmp_path, go_to_look=False)
    assert not off.satisfied()
    assert not any(c.startswith("(INROOM HAIRRY-REASONER") for c in begun(off))
    assert any("it depends on facts not yet known" in l for l in off.run.transcript.lines)


def test_max_looks_zero_takes_no_look(tmp_path):
    """max_looks bounds the looks of one planning (and the CONTROLLER's loop of looks)."""
    assert run_seed(161, tmp_path).satisfied()
    off = run_seed(161, tmp_path, max_looks=0)
    assert off.run.looker.max_looks == 0
    assert not off.satisfied()
    assert not any(c.startswith("(INROOM HAIRRY-REASONER") for c in begun(off))


def test_max_look_depth_zero_keeps_execution_planning_from_looking(tmp_path):
    """Seed 987: by default a planning during execution lacks (STATE D2-5 OPEN) and the
    robot walks to R5 to see it before pushing BOX1; with no level of looking it does not."""
    r = run_seed(987, tmp_path)
    assert ("R5", "(STATE D2-5 OPEN)") in questions(r)
    assert actions(r).index("(GOTHRUDR D3-5 R5)") < actions(r).index("(GOTOB BOX1)")
    off = run_seed(987, tmp_path, max_look_depth=0)
    assert off.satisfied() and "(STATE D2-5 OPEN)" not in [f for _, f in questions(off)]
    assert actions(off)[0] == "(GOTOB BOX1)"


def test_look_rings_zero_tries_no_viewpoint(tmp_path):
    """look_rings bounds the rings of viewpoints a trip to look tries; with none, the
    robot of seed 987 is sent nowhere to look (the questions it asks come on its way)."""
    off = run_seed(987, tmp_path, look_rings=0)
    assert off.satisfied() and actions(off)[0] == "(GOTOB BOX1)"
    assert not any(c.startswith("(INROOM HAIRRY-REASONER") for c in begun(off))
    assert any(c.startswith("(INROOM HAIRRY-REASONER") for c in begun(run_seed(987, tmp_path)))


def test_skip_unreachable_viewpoints_saves_a_route_planning(tmp_path):
    """Seed 161: a failed route to one viewpoint passes another, which is then not planned
    for; with the rule off that second route is planned (and fails) too: one more
    EXECUTION PLANNING, the same actions."""
    r = run_seed(161, tmp_path)
    off = run_seed(161, tmp_path, skip_unreachable_viewpoints=False)
    assert actions(off) == actions(r)
    assert len(begun(off)) == len(begun(r)) + 1


@pytest.mark.slow
def test_end_trip_when_seen_stops_the_robot_where_it_learned(tmp_path):
    """Seed 74: the robot is sent to look and learns what it went for on entering R2; by
    default the trip ends there, with the rule off it walks on to R5, the room it was sent
    to, and comes back the same way, the rest of the run alike."""
    r = run_seed(74, tmp_path)
    off = run_seed(74, tmp_path, end_trip_when_seen=False)
    assert actions(off)[:5] == actions(r)[:5] and actions(r)[4] == "(GOTHRUDR D2-5 R2)"
    assert actions(off)[5:9] == ["(GOTOD D2-5)", "(GOTHRUDR D2-5 R5)", "(GOTOD D2-5)", "(GOTHRUDR D2-5 R2)"]
    assert actions(off)[9:] == actions(r)[5:]


@pytest.mark.slow
def test_retry_budget_zero_tries_no_planning_again(tmp_path):
    """retry_budget, in step limits, is what plannings tried again may spend; with none, no
    planning during execution is tried again after a look, and the look that seed 987's
    robot takes for (STATE D2-5 OPEN) does not lead to a new planning from R5."""
    r = run_seed(987, tmp_path)
    assert r.run.looker.retry_budget == 2 * r.run.max_steps and r.run.looker.retry_spent > 0
    off = run_seed(987, tmp_path, retry_budget=0)
    assert off.run.looker.retry_budget == 0 and off.run.looker.retry_spent == 0
    assert len(begun(off)) < len(begun(r))


def long_corridor(tmp_path, **changes):
    """Nine rooms in a row, every door open and opening towards the robot in R1, none known:
    the run of (STATE D8-9 CLOSED) with one look a planning (max_looks 1, unless changes say)."""
    doors = [f"D{i}-{i + 1}" for i in range(1, 9)]
    domain, w = corridor(tmp_path, 9, "a" * 8, doors)
    policy = Policy().changed(**{"max_looks": 1, **changes})
    return solve(["(state d8-9 closed)"], domain, w, out=io.StringIO(), policy=policy)


def test_a_look_that_bears_out_its_hypothesis_is_not_counted(tmp_path):
    """Each look down the corridor sees the next door open, as the hypothetical plan hoped:
    not counted, one look a planning takes the robot to R8 and the goal is met; counted
    (free_confirming_looks off), the planning gives up after its look, in R3."""
    on = long_corridor(tmp_path)
    assert on.satisfied() and actions(on)[-2:] == ["(GOTOD D8-9)", "(CLOSE D8-9)"]
    assert [str(room) for room, _, _ in on.run.observer.questions] == [f"R{i}" for i in range(1, 9)]
    off = long_corridor(tmp_path, free_confirming_looks=False)
    assert not off.satisfied()
    assert [str(room) for room, _, _ in off.run.observer.questions] == ["R1", "R2", "R3"]
    assert any(l.startswith("CANNOT SATISFY (STATE D8-9 CLOSED)") for l in off.run.transcript.lines)


def test_a_look_without_a_hypothetical_plan_is_counted(tmp_path):
    """Without hypothetical plans there is nothing for a look to bear out: every look counts,
    and the one look a planning leaves the corridor's goal unmet (with twelve, it is met)."""
    r = long_corridor(tmp_path, hypothesize_where_to_look=False)
    assert not r.satisfied() and [str(room) for room, _, _ in r.run.observer.questions] == ["R1", "R2", "R3"]
    assert long_corridor(tmp_path, hypothesize_where_to_look=False, max_looks=12).satisfied()


def box_down_a_corridor(tmp_path, **changes):
    """Nine rooms in a row, every door open and opening towards the robot in R1, none known,
    BOX1 with the robot: the run of (INROOM BOX1 R9) under the default policy with changes."""
    from domains.floorgen import Door, FloorPlan
    rooms = [f"R{i}" for i in range(1, 10)]
    doors = [Door(f"D{i}-{i + 1}", f"R{i}", f"R{i + 1}", f"R{i}") for i in range(1, 9)]
    plan = FloorPlan(0, {}, rooms, doors, ["BOX1"], "R1", {"BOX1": "R1"}, [d.name for d in doors], {})
    floor, world = plan.write(str(tmp_path))
    return solve(["(inroom box1 r9)"], [DOMAIN, floor], world, out=io.StringIO(),
                 policy=Policy().changed(**changes))


@pytest.mark.slow
def test_a_main_goals_look_that_bears_out_its_hypothesis_is_not_counted(tmp_path):
    """The main goal's planning looks its way down the corridor, door by door, each seen open
    as hoped: with one main look counted it is planned as with 64 (the same actions); with
    every look counted its planning gives up after the first, and the robot takes longer."""
    full = box_down_a_corridor(tmp_path)
    on = box_down_a_corridor(tmp_path, max_main_looks=1)
    assert on.satisfied() and actions(on) == actions(full)
    assert not any(l.startswith("NO PLAN FOUND FOR") for l in on.run.transcript.lines)
    off = box_down_a_corridor(tmp_path, max_main_looks=1, free_confirming_looks=False)
    assert any(l.startswith("NO PLAN FOUND FOR") for l in off.run.transcript.lines)
    assert len(actions(off)) > len(actions(on))


class CountingPlanners:
    """Records the hypothetical plannings looking.hy makes (their max_steps)."""

    def __init__(self, monkeypatch):
        from interpreter.planner import looking
        from interpreter.planner.hierarchical_planner import Planner
        self.made = made = []

        class Counting(Planner):
            def __init__(self, *args, **kw):
                if kw.get("hypothesize"):
                    made.append(kw.get("max_steps"))
                super().__init__(*args, **kw)

        monkeypatch.setattr(looking, "Planner", Counting)


@pytest.mark.slow
@pytest.mark.parametrize("changes", [{"hypothesize_where_to_look": False},
                                     {"hypothesis_step_fraction": 0.0},
                                     {"hypothesis_failures_max": 0}])
def test_without_hypotheses_no_hypothetical_plan_is_made(tmp_path, monkeypatch, changes):
    """Seed 2: before its trips to look the robot plans hypothetically where to look; with
    hypotheses off (or given no steps, or no failure allowed) it makes none."""
    counting = CountingPlanners(monkeypatch)
    r = run_seed(2, tmp_path)
    assert counting.made and r.satisfied()
    counting.made.clear()
    off = run_seed(2, tmp_path, **changes)
    assert counting.made == [] and off.satisfied()


def test_hypothesis_step_fraction_is_the_hypothetical_search_limit(tmp_path, monkeypatch):
    counting = CountingPlanners(monkeypatch)
    run_seed(2, tmp_path, hypothesis_step_fraction=0.05)
    assert counting.made and set(counting.made) == {1000}


def looker_on_corridor(tmp_path, policy):
    """A Run's Looker on 4 rooms in a row, every door opening towards the robot, none known."""
    from interpreter.world.answers import WorldAnswers
    from interpreter.planner.controller import Run
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript
    from interpreter.world.simulator import World

    domain, w = corridor(tmp_path, 4, "aaa", [])
    s = Session(domain, None, policy)
    world = World.from_file(w, list(s.initial().facts()))
    return Run(s, WorldAnswers(world), Transcript(None, False), world, 20000).looker


@pytest.mark.parametrize("keep", [True, False])
def test_keep_hypothesis_uses_the_last_hypothetical_plan_again(tmp_path, monkeypatch, keep):
    """Within one loop of looks, with keep_hypothesis the last hypothetical plan's facts are
    used again while none is found false; without it, the goal is planned hypothetically anew."""
    from interpreter.lisp.errors import PlanningError
    from interpreter.planner.hierarchical_planner import Planner

    looker = looker_on_corridor(tmp_path, Policy().changed(keep_hypothesis=keep))
    s = looker.session
    goal = read_all("(inroom hairry-reasoner r4)")[0]
    planner = Planner(s, phase="EXECUTION", min_rank=1)
    with pytest.raises(PlanningError):
        planner.plan("MG", goal, s.initial())
    counting = CountingPlanners(monkeypatch)
    kept = {}
    looker.hypotheses(planner, goal, kept)
    s.learn(read_all("(state d1-2 open)")[0])
    assert [to_string(h) for h in looker.hypotheses(planner, goal, kept)] == \
        ["(STATE D2-3 OPEN)", "(STATE D3-4 OPEN)"]
    assert len(counting.made) == (1 if keep else 2)
    assert looker.hypotheses_kept == (1 if keep else 0)


@pytest.mark.slow
def test_relax_protections_off_keeps_every_protection(tmp_path):
    """Seed 102: all three boxes end in R5 only if the protection of a goal met is set aside
    for a while; with relax_protections off the last goal is not met."""
    assert run_seed(102, tmp_path).satisfied()
    off = run_seed(102, tmp_path, relax_protections=False)
    assert not off.satisfied()
    assert off.run.looker.relaxations() == []


@pytest.mark.parametrize("remember", [True, False])
def test_remember_failed_plannings(tmp_path, remember):
    """A planning during execution that failed is not searched again in the same model while
    remember_failed_plannings is on; off, it is searched again."""
    domain, w = corridor(tmp_path, 4, "aaa", [])
    r = solve(["(state d1-2 closed)"], domain, w, out=io.StringIO(),
              policy=Policy().changed(remember_failed_plannings=remember))
    ex = r.run.executor
    goal = read_all("(inroom hairry-reasoner r4)")[0]
    first = ex.plan_for(goal)
    assert first.alts is None and first.searched
    again = ex.plan_for(goal)
    assert again.alts is None and again.searched is (not remember)


@pytest.mark.slow
def test_forbid_unmakeable_assumptions_off_gives_the_goal_up(tmp_path):
    """Seed 987: BOX1's plan assumed D1-2 open, seen closed and not to be opened from where
    the robot can go; by default BOX1 is planned again without that assumption (through
    D1-3), off the goal fails."""
    r = run_seed(987, tmp_path)
    assert r.satisfied() and "(PUSHTHRUDR BOX1 D1-3 R3)" in actions(r)
    off = run_seed(987, tmp_path, forbid_unmakeable_assumptions=False)
    assert not off.satisfied()
    assert any("cannot satisfy (STATE D1-2 OPEN)" in why for _, why in off.run.unmet)


def test_max_execution_depth_zero_allows_no_execution_planning(tmp_path):
    """Planning during execution nests at most max_execution_depth deep; at 0 none is made."""
    domain, w = corridor(tmp_path, 3, "bb", ["D1-2", "D2-3"])
    assert solve(["(state d2-3 closed)"], domain, w, out=io.StringIO()).satisfied()
    off = solve(["(state d2-3 closed)"], domain, w, out=io.StringIO(), policy=Policy().changed(max_execution_depth=0))
    assert not off.satisfied() and begun(off) == []
    assert any("execution planning nested too deep" in why for _, why in off.run.unmet)


def test_max_precondition_rounds_zero_performs_no_action(tmp_path):
    """An action's unmet preconditions are planned for at most max_precondition_rounds times."""
    domain, w = corridor(tmp_path, 3, "bb", ["D1-2", "D2-3"])
    off = solve(["(state d2-3 closed)"], domain, w, out=io.StringIO(),
                policy=Policy().changed(max_precondition_rounds=0))
    assert not off.satisfied() and off.run.review == []
    assert any("its preconditions cannot all be met" in why for _, why in off.run.unmet)
