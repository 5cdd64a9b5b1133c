"""bench/baselines.py on tiny generated worlds: Fast Downward's plans replay in hairry's World simulator.

A smoke test of the benchmark's baselines (bench/run uses them at scale); skipped
without the bench extra (pip install -e '.[bench]': up-fast-downward).
"""

import sys
from pathlib import Path

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

BENCH = Path(__file__).resolve().parent.parent / "bench"
sys.path.insert(0, str(BENCH))
import baselines  # noqa: E402
import worlds  # noqa: E402

from interpreter.planner.session import Session  # noqa: E402
from interpreter.lisp.reader import read_all  # noqa: E402
from interpreter.world.simulator import World  # noqa: E402

# Only after the project's modules, so that a broken one fails here rather than being skipped.  Not
# importorskip("up_fast_downward"): its __init__ imports unified_planning, which the bench extra does
# not install and the driver does not need, so that skipped the tests with Fast Downward installed.
if baselines.fd_driver() is None:
    pytest.skip("Fast Downward is not installed: pip install -e '.[bench]' (up-fast-downward)",
                allow_module_level=True)


def setup(tmp_path, seed, goals):
    """Session, true world and Task of generate(seed, rooms=5, boxes=2) with the given goals."""
    spec = worlds.Spec(5, len(goals), seed, "grid", boxes=2, chosen=tuple(goals))
    domain, world_file, goal_texts = spec.build(str(tmp_path))
    assert goal_texts == goals
    session = Session(domain)
    floor = list(session.initial().facts())
    truth = World.from_file(world_file, floor)
    parsed = read_all(" ".join(goals))
    task = baselines.Task(session, parsed, baselines.free_space_belief(floor), str(tmp_path / "fd"))
    return session, truth, parsed, task


def replay(plan, truth, session):
    """Execute every action in a copy of the true world (ActionRefused fails the test); the world after."""
    world = World(truth.facts())
    for action in plan:
        world.execute(action, session.domain.operators, session.interp)
    return world


# Two tiny worlds, the free-space plan of each contradicted on the way (one replan):
# seed 4 has to open D2-4, which it assumed open; seed 3 likewise opens D3-4.
CASES = [(4, ["(INROOM BOX2 R3)", "(STATE D1-2 CLOSED)"], 24),
         (3, ["(STATE D2-4 CLOSED)", "(NEXTTO BOX1 BOX2)"], 11)]


@pytest.mark.parametrize("seed, goals, optimum", CASES)
def test_baselines_plans_replay_in_the_simulator(tmp_path, seed, goals, optimum):
    session, truth, parsed, task = setup(tmp_path, seed, goals)
    assert not all(truth.holds(g) for g in parsed)

    opt = baselines.omniscient(task, truth.facts(), optimal_limit=10, anytime_limit=5)
    assert opt.status == "optimal" and opt.length == len(opt.plan) == opt.lower_bound == optimum
    after = replay(opt.plan, truth, session)
    assert all(after.holds(g) for g in parsed)

    world = World(truth.facts())
    rp = baselines.free_space_replanner(task, world)
    assert rp.satisfied, rp.why
    assert all(world.holds(g) for g in parsed)
    assert rp.replans >= 1                      # the closed door it had assumed open
    after = replay(rp.actions, truth, session)  # the actions it executed are legal from the start
    assert all(after.holds(g) for g in parsed)
    assert len(rp.actions) >= opt.length
    # One grounding served every search.
    assert task.translations == 1 and task.translate_cpu > 0


def stand_in(task, answer):
    """`task` whose searches answer `answer(state, goals asked for, limit)` with a status instead of
    searching when it returns one ("timeout", "unsolvable"), and search for real when it returns None."""
    real = task.plan_checked

    def plan_checked(facts, config, cpu_limit=None, reground_unsolvable=True, goals=None):
        asked = len(task.goals) if goals is None else len(goals)
        status = answer(World(list(facts)), asked, cpu_limit)
        if status is None:
            return real(facts, config, cpu_limit, reground_unsolvable, goals)
        return baselines.Search(status, None, None, 50.0, config)
    task.plan_checked = plan_checked
    return task


def test_replanner_plans_the_goals_one_at_a_time_when_a_search_for_all_runs_out(tmp_path):
    session, truth, parsed, task = setup(tmp_path, *CASES[0][:2])
    # Out of its limit for both goals while the box is not in its room: a search too big for its limit.
    stand_in(task, lambda w, asked, limit: "timeout" if asked == len(parsed) and not w.holds(parsed[0]) else None)
    world = World(truth.facts())
    rp = baselines.free_space_replanner(task, world)
    assert rp.satisfied, rp.why
    assert rp.stats["serialized"] == 1 and rp.stats["parts"] >= 1 and rp.stats["limit_doubled"] == 0
    # Every belief's search for both goals ran out before a part was tried, and only once: then the
    # goals one at a time came first.
    first_part = next(i for i, t in enumerate(rp.trace) if t["goals"] < len(parsed))
    assert first_part >= 1
    assert all(t["status"] == "timeout" for t in rp.trace[:first_part])
    assert rp.trace[first_part]["status"] == "solved"
    after = replay(rp.actions, truth, session)
    assert all(after.holds(g) for g in parsed)


def test_replanner_doubles_the_search_limit_when_every_search_runs_out(tmp_path):
    session, truth, parsed, task = setup(tmp_path, *CASES[0][:2])
    stand_in(task, lambda w, asked, limit: "timeout" if limit < 400 else None)
    world = World(truth.facts())
    rp = baselines.free_space_replanner(task, world, cpu_limit=120)
    assert rp.satisfied, rp.why
    assert rp.stats["limit_doubled"] == 2                       # 120, 240, then 480 CPU s
    assert {t["limit"] for t in rp.trace if t["status"] == "timeout"} == {120, 240}
    assert all(t["limit"] == 480 for t in rp.trace if t["status"] == "solved")


def test_replanner_stops_when_its_overall_budget_is_spent_and_says_so(tmp_path):
    session, truth, parsed, task = setup(tmp_path, *CASES[0][:2])
    stand_in(task, lambda w, asked, limit: "timeout")              # 50 CPU s a search
    rp = baselines.free_space_replanner(task, World(truth.facts()), cpu_budget=300)
    assert not rp.satisfied and not rp.actions
    assert rp.why == "its overall budget of 300 CPU s spent (300 CPU s of searches)"
    assert len(rp.trace) == 6 and rp.stats["limit_doubled"] >= 1


def test_replanner_gives_up_only_when_no_belief_has_a_plan_and_says_so(tmp_path):
    session, truth, parsed, task = setup(tmp_path, *CASES[0][:2])
    stand_in(task, lambda w, asked, limit: "unsolvable")
    rp = baselines.free_space_replanner(task, World(truth.facts()))
    assert not rp.satisfied
    assert rp.why == "no plan from any belief consistent with what it has seen (unsolvable)"
    # Every belief was asked for all the goals once; a proof of no plan leaves no part to try.
    tried = baselines.beliefs(baselines.free_space_belief(task.floor, parsed),
                              baselines.FloorInfo(task.floor).doors, parsed)
    assert [t["goals"] for t in rp.trace] == [len(parsed)] * len(rp.trace)
    assert len(rp.trace) <= len(tried) and rp.stats["serialized"] == 0


def test_replanner_goes_to_see_a_goal_door_it_takes_as_closed_unseen(tmp_path):
    """A belief that holds the goals the world does not (a goal door assumed closed, not seen) gives an
    empty plan: the robot goes to look at the door rather than plan the same nothing again."""
    session, truth, parsed, task = setup(tmp_path, 4, ["(STATE D1-2 CLOSED)"])
    # As if closing the door could not be planned: only a belief with it closed already has a plan.
    stand_in(task, lambda w, asked, limit: None if w.holds(parsed[0]) else "unsolvable")
    rp = baselines.free_space_replanner(task, World(truth.facts()))
    assert rp.stats["trips"] >= 1 and rp.stats["beliefs"] == 1
    assert [t["length"] for t in rp.trace if t["status"] == "solved"][0] == 0
    # It went into a room of the door (a trip for one room is a search for that room, not for the goal).
    info = baselines.FloorInfo(task.floor)
    assert any(str(a.car) in ("GOTHRUDR", "PUSHTHRUDR") and a.cdr.cdr.car in info.rooms_of[parsed[0].cdr.car]
               for a in rp.actions)
    # Seen open, it leaves no belief with a plan: the stop says so, after a handful of searches.
    assert rp.why == "no plan from any belief consistent with what it has seen (unsolvable)"
    assert len(rp.trace) < 12


def test_belief_assumes_unknown_doors_open_and_looks(tmp_path):
    session, truth, parsed, task = setup(tmp_path, 4, CASES[0][1])
    floor = list(session.initial().facts())
    belief = baselines.free_space_belief(floor, parsed)
    info = baselines.FloorInfo(floor)
    states = {f for f in belief if str(f.car) == "STATE"}
    assert len(info.doors) >= 4
    assert states == set(read_all(" ".join(f"(STATE {d} OPEN)" for d in info.doors)))
    assert not any(str(f.car) == "NEXTTO" for f in belief)
    # A door a goal wants OPEN is assumed closed, so that the robot goes to see.
    other = baselines.free_space_belief(floor, read_all("(STATE D2-4 OPEN)"))
    assert read_all("(STATE D2-4 CLOSED)")[0] in other
    # Looking in the robot's room copies its doors' states from the true world.
    room = baselines.robot_room(truth)
    seen, changed = baselines.look(truth, belief, room, info)
    for d in info.doors_of[room]:
        fact = read_all(f"(STATE {d} OPEN)")[0]
        assert (fact in seen) == truth.holds(fact)
    assert changed == sum(not truth.holds(read_all(f"(STATE {d} OPEN)")[0]) for d in info.doors_of[room]) * 2


def test_grounding_of_a_200_room_world_stays_small(tmp_path):
    """The export's "flags" encoding: Fast Downward grounds a 200-room, 6-box grid to a task of
    about 110,000 (12,800 operators); the expanded STRIPS encoding gave millions."""
    spec = worlds.Spec(200, 3, 1, "grid")
    domain, world_file, goal_texts = spec.build(str(tmp_path))
    session = Session(domain)
    floor = list(session.initial().facts())
    task = baselines.Task(session, read_all(" ".join(goal_texts)), baselines.free_space_belief(floor),
                          str(tmp_path / "fd"))
    doors = len(baselines.FloorInfo(floor).doors)
    assert doors > 200
    assert task.ground["operators"] < 20_000          # rooms x boxes x boxes pushes dominate
    assert task.ground["task size"] < 200_000


# ---------------------------------------------------------------------------
# bench/run's pieces and the Lab experiment, without running a planner
# ---------------------------------------------------------------------------


def bench_run():
    """bench/run (a script without .py) as a module."""
    import types
    # Compiled by hand: with Hy's import hooks a source loader takes a file without .py for Hy.
    path = BENCH / "run"
    module = types.ModuleType("bench_run")
    module.__file__ = str(path)
    exec(compile(path.read_text(), str(path), "exec"), module.__dict__)
    return module


def test_only_matches_whole_words_of_a_name():
    names = [s.name for s in worlds.matching(worlds.FULL, ["Example I"])]
    assert names == ["Example I"]                       # not Example II
    assert [s.name for s in worlds.matching(worlds.FULL, ["Example II"])] == ["Example II"]
    assert {s.name for s in worlds.matching(worlds.FULL, ["r200"])} == {"grid r200 s1 g3", "grid r200 s1 g9"}
    assert worlds.matching(worlds.FULL, None) == worlds.FULL


def test_growth_fits_the_exponent_of_planning_cpu_with_rooms():
    run = bench_run()
    rows = [{"name": f"w{n}", "rooms": n, "hairry": {"planning_cpu": 0.001 * n ** 2},
             "export_cpu": 0.0, "fd_translate_cpu": 0.01 * n, "replanner": {"retranslate_cpu": 0.0, "search_cpu": 0.0}}
            for n in (10, 20, 50, 100, 200)]
    fits = run.growths(rows)
    assert list(fits) == ["full"]
    assert abs(fits["full"]["hairry"]["exponent"] - 2.0) < 1e-9
    assert abs(fits["full"]["replanner"]["exponent"] - 1.0) < 1e-9
    assert fits["full"]["hairry"]["r2"] > 0.999
    line = run.growth_lines(rows, "lama-first")[0]
    assert "hairry ∝ rooms^2.00" in line and "rooms^1.00" in line and line.endswith("is larger.")
    xl = [dict(r, suite="xl", rooms=r["rooms"] * 10) for r in rows]
    assert list(run.growths(rows + xl)) == ["full", "xl", "full+xl"]
    # A world where hairry's run stopped with an error is left out of both fits, and named.
    stopped = dict(rows[-1], name="w400", rooms=400, hairry={"planning_cpu": 1e-3, "error": "a Lisp error"},
                   fd_translate_cpu=1e3)
    fit = run.growths(rows + [stopped])["full"]
    assert fit["left_out"] == ["w400"] and fit["hairry"]["worlds"] == fit["replanner"]["worlds"] == 5
    assert abs(fit["replanner"]["exponent"] - 1.0) < 1e-9
    assert "left out, hairry's run stopped by an error: w400" in run.growth_lines(rows + [stopped], "lama-first")[0]


def test_one_world_gives_the_replanner_the_search_limit_asked_for():
    run = bench_run()
    spec = next(s for s in worlds.FULL if s.name == "grid r14 s1 g1")
    row = run.measure((spec, "quick", baselines.SATISFICING, ("replanner",), 7))
    rp = row["replanner"]
    assert rp["satisfied"] and rp["trace"] and {t["limit"] for t in rp["trace"]} == {7}
    figures = run.figures(row, "replanner")
    assert figures["satisfied"] == 1 and "stopped" not in figures


def test_optimum_cell_says_proved_or_best_found():
    run = bench_run()
    row = {"name": "nowhere", "goals": ["(G)"], "replanner": {"satisfied": True, "actions": 40},
           "optimum": {"status": "optimal", "length": 35, "lower_bound": 35}}
    assert run.optimum_cell(row) == "35 (proved)"
    row["optimum"] = {"status": "best-found", "length": 37, "lower_bound": 31}
    assert run.optimum_cell(row) == "≤ 37 (best found; ≥ 31)"
    row["replanner"]["actions"] = 36                      # the replanner's plan is the better bound
    assert run.optimum_cell(row) == "≤ 36* (best found; ≥ 31)"


def test_cpu_rlimit_stops_a_child_by_its_cpu_time():
    import signal
    import subprocess
    p = subprocess.run([sys.executable, "-c", "while True: pass"], preexec_fn=baselines.cpu_rlimit(1))
    assert p.returncode in (-signal.SIGXCPU, -signal.SIGKILL)
    assert baselines.cpu_rlimit(None) is None


def test_cpu_rlimit_keeps_within_a_cap_the_parent_already_has():
    import resource
    import subprocess

    def under_cap(seconds):
        def preexec():
            resource.setrlimit(resource.RLIMIT_CPU, (4, 5))     # a harness's cap, as Lab sets one
            baselines.cpu_rlimit(seconds)()
        out = subprocess.run([sys.executable, "-c", "import resource; print(*resource.getrlimit(resource.RLIMIT_CPU))"],
                             preexec_fn=preexec, capture_output=True, text=True, check=True).stdout
        return tuple(int(x) for x in out.split())

    assert under_cap(100) == (5, 5)                # not raised above the cap
    assert under_cap(2) == (2, 3)                  # lowered below it


CANNED = """world: grid r14 s4 g3
planner: hairry
rooms: 14
goals: 3
actions: 49
goals_met: 3
satisfied: 1
planning_cpu: 0.172
questions: 14
capped: 0
"""


def lab_experiment():
    pytest.importorskip("lab", reason="Downward Lab is not installed: pip install -e '.[bench]'")
    import lab_experiment as module
    return module


def test_lab_parser_reads_the_figures_of_a_run(tmp_path):
    exp = lab_experiment()
    from lab import tools
    (tmp_path / "run.log").write_text(CANNED)
    props = tools.Properties(filename=str(tmp_path / "properties"))
    exp.make_parser().parse(str(tmp_path), props)
    assert props["actions"] == 49 and props["goals_met"] == 3 and props["satisfied"] == 1
    assert props["planning_cpu"] == 0.172 and props["questions"] == 14 and props["goals"] == 3
    assert "unexplained_errors" not in props or not props["unexplained_errors"]
    (tmp_path / "run.log").write_text(CANNED + "error: ASSUMPTION method A-S-R assumes (STATE D1-2 OPEN)\n")
    props = tools.Properties(filename=str(tmp_path / "properties"))
    exp.make_parser().parse(str(tmp_path), props)
    assert props["actions"] == 49 and any("A-S-R" in e for e in props["unexplained_errors"])
    # Why a baseline stopped short of its goals is kept as it says it, not taken for an error.
    (tmp_path / "run.log").write_text(CANNED + "stopped: action limit\n")
    props = tools.Properties(filename=str(tmp_path / "properties"))
    exp.make_parser().parse(str(tmp_path), props)
    assert props["stopped"] == "action limit" and not props.get("unexplained_errors")
    (tmp_path / "run.log").write_text("Traceback (most recent call last):\n")
    props = tools.Properties(filename=str(tmp_path / "properties"))
    exp.make_parser().parse(str(tmp_path), props)
    assert "actions" not in props and props["unexplained_errors"]


def test_lab_slurm_switch_builds_a_slurm_environment(tmp_path):
    exp = lab_experiment()
    from lab.environments import LocalEnvironment, SlurmEnvironment
    import argparse
    parser = argparse.ArgumentParser()
    exp.add_options(parser)
    local = exp.build(parser.parse_args(["--path", str(tmp_path / "local")]))
    assert type(local.environment) is LocalEnvironment
    assert len(local.runs) == len(exp.SMALL) * len(exp.PLANNERS)
    slurm = exp.build(parser.parse_args(["--slurm", "--partition", "p1", "--suite", "full",
                                         "--path", str(tmp_path / "grid")]))
    env = slurm.environment
    assert isinstance(env, SlurmEnvironment) and isinstance(env, exp.HairrySlurmEnvironment)
    assert env.partition == "p1" and env.qos == "normal"
    assert len(slurm.runs) == len(worlds.FULL) * len(exp.PLANNERS)
    assert [s.name for s in slurm.steps] == ["build", "start", "parse", "fetch", "report"]


def test_lab_slurm_switch_submits_array_jobs_with_sbatch(tmp_path):
    """--slurm writes Lab's job files and submits them with sbatch (a stand-in here that records its calls)."""
    import os
    import subprocess
    lab_experiment()
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    calls = tmp_path / "sbatch-calls"
    sbatch = bin_dir / "sbatch"
    sbatch.write_text(f"#!/bin/sh\necho \"$@\" >> {calls}\necho Submitted batch job 4$(wc -l < {calls})\n")
    sbatch.chmod(0o755)
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ['PATH']}")
    exp = tmp_path / "exp"
    p = subprocess.run([sys.executable, str(BENCH / "lab_experiment.py"), "--slurm", "--partition", "p1",
                        "--qos", "q1", "--worlds", "grid r14 s1 g1", "--path", str(exp), "--all"],
                       env=env, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    submitted = calls.read_text().splitlines()
    assert len(submitted) == 5                                  # build, start, parse, fetch, report
    assert all("--export PATH,VIRTUAL_ENV" in c for c in submitted)
    assert "afterany:41" in submitted[1]                        # each step waits for the one before
    jobs = sorted((tmp_path / "exp-grid-steps").iterdir())
    start = next(j for j in jobs if j.name.endswith("-start")).read_text()
    assert "#SBATCH --partition=p1" in start and "#SBATCH --qos=q1" in start
    assert "#SBATCH --array=1-3" in start                       # three runs: one a planner
    assert f'export PATH="{Path(sys.executable).parent}:$PATH"' in start
