"""Whole runs (chapters 7 and 8): linking, caveats, execution, observation, the CLI's shape."""

import json
import os

import pytest

from interpreter.cli.main import main
from interpreter.lisp.errors import HairryError, PlanningError
from interpreter.lisp.paths import repo_root
from interpreter.lisp.printer import to_string
from interpreter.cli.solve import example_spec, solve

ROOT = repo_root()


def world(name):
    return os.path.join(ROOT, "domains", "worlds", name)


def actions(result):
    return [to_string(a) for a in result.run.review]


@pytest.mark.slow
def test_caveat_keeps_the_link_on_its_linkaid():
    """7.2: D2-3 is seen open in R3, but taking the link's shortcut through it would bring
    the robot into R2 other than through D2-12, which the plan's assumption needs."""
    r = solve(["(inroom box1 r12)"], None, world("section-7-2.lisp"))
    acts = actions(r)
    assert "(GOTHRUDR D3-12 R12)" in acts and "(GOTHRUDR D2-12 R2)" in acts
    assert "(GOTHRUDR D2-3 R2)" not in acts
    assert r.run.stats.shortcuts == 0
    assert any(to_string(f) == "(STATE D2-3 OPEN)" and ans for _, f, ans in r.run.observer.questions)
    assert r.satisfied()


def test_goals_already_true_are_reported_and_not_planned():
    r = solve(["(inroom box3 r6)", "(inroom box2 r5)"], None, world("example-1.lisp"))
    lines = r.run.transcript.lines
    assert sum("SATISFIED IN PRESENT" in l for l in lines) == 2
    assert not any(l.startswith("INITIATING PLANNING") for l in lines)
    assert r.run.review == [] and r.satisfied()


def test_a_goal_whose_truth_is_unknown_is_looked_at():
    """(STATE D6-7 CLOSED) cannot be planned unknown; the robot goes where it can see D6-7."""
    r = solve(["(state d6-7 closed)"], None, world("example-2.lisp"))
    assert r.satisfied()
    rooms = [str(room) for room, f, _ in r.run.observer.questions if to_string(f) == "(STATE D6-7 OPEN)"]
    assert rooms and rooms[0] in ("R6", "R7")


@pytest.mark.slow
def test_every_question_is_asked_once_and_in_its_room():
    goals, w = example_spec("1")
    r = solve(goals, None, w)
    facts = [to_string(f) for _, f, _ in r.run.observer.questions]
    assert len(facts) == len(set(facts))
    for room, fact, _ in r.run.observer.questions:
        if fact.car == "STATE":
            door = str(fact.cdr.car)
            assert str(room) in ["R" + x for x in door[1:].split("-")], (room, to_string(fact))


@pytest.mark.slow
def test_json_of_example_1(capsys):
    assert main(["example", "1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["satisfied"] is True and len(out["actions"]) == 42
    assert out["actions"][0] == "GOTOD D4-7" and out["actions"][-1] == "CLOSE D6-7"
    assert out["questions"][0] == {"room": "R4", "fact": "(STATE D4-11 OPEN)", "answer": False}
    assert out["stats"]["shortcuts_taken"] == 1
    assert out["stats"]["preconditions_satisfied_by_planning_during_execution"] == 17
    assert out["goals"][0] == "(NEXTTO BOX5 BOX2)"


def test_bad_goal_is_a_message_not_a_traceback(capsys):
    assert main(["solve", "(inroom box99 r5)", "--world", world("example-1.lisp")]) == 70
    err = capsys.readouterr().err
    assert "unknown object BOX99" in err and "Traceback" not in err


def test_answer_script_that_runs_out(tmp_path, capsys):
    script = tmp_path / "few.answers"
    script.write_text("no\n")
    status = main(["solve", "(inroom box3 r5)", "--answers", str(script)])
    assert status != 0
    assert "ran out at question 2" in capsys.readouterr().err


def test_answer_script_rejects_a_word_that_is_not_yes_or_no(tmp_path, capsys):
    script = tmp_path / "bad.answers"
    script.write_text("yes\nmaybe\n")
    assert main(["solve", "(inroom box3 r5)", "--answers", str(script)]) != 0
    err = capsys.readouterr().err
    assert "bad.answers:2:1" in err and "maybe" in err


@pytest.mark.slow
def test_world_that_contradicts_the_floor_plan(tmp_path, capsys):
    bad = tmp_path / "bad.lisp"
    bad.write_text("(INROOM BOX3 R99)\n")
    assert main(["solve", "(inroom box3 r5)", "--world", str(bad)]) != 0
    err = capsys.readouterr().err
    assert "bad.lisp" in err and "Traceback" not in err


@pytest.mark.slow
def test_clock_stamps_lines(capsys):
    assert main(["solve", "(inroom box3 r6)", "--world", world("example-1.lisp"), "--clock"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    import re
    assert re.match(r"^\d+:\d+:\d+\tINITIAL SPECIFICATIONS -D TO EXIT$", first)


def test_box_by_a_door_is_planned_before_boxes_together():
    """6.8.3: (6-28) (NEXTTO BOX2 DOOR) goes before (6-27) (NEXTTO BOX1 BOX2), whatever the
    order typed, and both hold at the end."""
    r = solve(["(nextto box1 box2)", "(nextto box2 d2-5)"], None, world("example-1.lisp"))
    planned = [l.split(" ", 3)[3] for l in r.run.transcript.lines if l.startswith("INITIATING PLANNING")]
    assert planned == ["(NEXTTO BOX2 D2-5)", "(NEXTTO BOX1 BOX2)"]
    assert r.satisfied()


def test_planning_stops_at_its_cpu_limit(monkeypatch):
    # A clock that moves a second a reading: the limit is past at the first check, whatever
    # the machine's load (with the real clock, a fast first planning could end before it).
    import itertools
    import time

    ticks = itertools.count()
    monkeypatch.setattr(time, "process_time", lambda: float(next(ticks)))
    r = solve(["(nextto box5 box2)"], None, world("example-1.lisp"), max_seconds=0.0001)
    assert not r.ok
    (goal, why), = r.run.unmet
    assert "search limit of 0.0001 CPU seconds reached" in why
    assert "NO PLAN FOUND FOR MG1 (NEXTTO BOX5 BOX2)" in r.run.transcript.lines


def test_planning_stops_at_its_step_limit(capsys):
    assert main(["solve", "(nextto box5 box2)", "--world", world("example-1.lisp"), "--max-steps", "3"]) == 1
    out = capsys.readouterr().out
    assert "NO PLAN FOUND FOR MG1 (NEXTTO BOX5 BOX2)" in out


# ---------------------------------------------------------------------------
# Floor plans nobody has seen (docs/fidelity.md, "Beyond the thesis")
# ---------------------------------------------------------------------------


def corridor(tmp_path, n, into, open_doors, known=()):
    """Rooms R1..Rn in a row, the robot in R1; door Di-(i+1) opens into the higher room when
    into[i-1] is 'b', else into the lower one; the doors of open_doors are open in the true
    world, the facts of known are known from the start.  The domain files and the world file."""
    from domains.floorgen import Door, FloorPlan

    rooms = [f"R{i}" for i in range(1, n + 1)]
    doors = [Door(f"D{i}-{i + 1}", f"R{i}", f"R{i + 1}", f"R{i + 1}" if into[i - 1] == "b" else f"R{i}")
             for i in range(1, n)]
    plan = FloorPlan(0, {}, rooms, doors, [], "R1", {}, list(open_doors), {})
    floor, world_file = plan.write(str(tmp_path))
    if known:
        with open(floor, "a", encoding="utf-8") as f:
            f.write("(ADD-FACTS INITIAL '(" + " ".join(known) + "))\n")
    return [os.path.join(ROOT, "domains", "boxes-and-rooms.lisp"), floor], world_file


@pytest.mark.parametrize("d23_open", [True, False])
def test_a_door_whose_state_is_unknown_is_planned_to_be_closed(tmp_path, d23_open):
    """6.4.2's logical assumption for (STATE D2-3 OPEN) "as a precondition to close the door":
    the goal is planned at once; seen open, the door is closed; seen closed, the goal holds and
    the plan (and the link into it) is dropped."""
    domain, w = corridor(tmp_path, 3, "bb", ["D1-2", "D2-3"] if d23_open else ["D1-2"])
    r = solve(["(state d2-3 closed)"], domain, w)
    assert r.satisfied() and not r.run.unmet
    assert "FINISHED PLANNING MG1 (STATE D2-3 CLOSED)" in r.run.transcript.lines
    acts = actions(r)
    if d23_open:
        assert acts[-2:] == ["(GOTOD D2-3)", "(CLOSE D2-3)"]
    else:
        assert acts == ["(GOTOD D1-2)", "(GOTHRUDR D1-2 R2)"]


def test_the_robot_looks_its_way_down_a_corridor(tmp_path):
    """Every door opens towards the robot and none is known: no route can be planned, or
    assumed, past the next door; the robot goes to each in turn, looks, and plans again."""
    domain, w = corridor(tmp_path, 6, "aaaaa", ["D1-2", "D2-3", "D3-4", "D4-5", "D5-6"])
    r = solve(["(state d5-6 closed)"], domain, w)
    assert r.satisfied() and not r.run.unmet
    assert actions(r)[-2:] == ["(GOTOD D5-6)", "(CLOSE D5-6)"]
    assert [str(room) for room, _, _ in r.run.observer.questions] == ["R1", "R2", "R3", "R4", "R5"]


@pytest.mark.slow
def test_a_plan_that_would_shut_the_robot_in_waits(tmp_path):
    """Both doors open into R1 and R2: closing D1-2 from R1 (its plan needs no link) would
    leave the robot no way to R2, where D2-3 is closed, so that plan goes second."""
    domain, w = corridor(tmp_path, 3, "aa", ["D1-2", "D2-3"], ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)"])
    r = solve(["(state d2-3 closed)", "(state d1-2 closed)"], domain, w)
    assert r.satisfied() and not r.run.unmet
    assert actions(r) == ["(GOTOD D1-2)", "(GOTHRUDR D1-2 R2)", "(GOTOD D2-3)", "(CLOSE D2-3)",
                          "(GOTOD D1-2)", "(GOTHRUDR D1-2 R1)", "(GOTOD D1-2)", "(CLOSE D1-2)"]


def cut_off_world(tmp_path):
    """(goals, domain files, world file) of a floor plan where every plan strands the robot:
    closing D1-2 from R1 for good (R2 is cut off), opening D2-3 only blindly (no link to R5,
    behind D4-5 which opens towards it unseen, can be planned before or after either)."""
    from domains.floorgen import Door, FloorPlan

    doors = [Door("D1-2", "R1", "R2", "R1"), Door("D2-3", "R2", "R3", "R3"), Door("D1-4", "R1", "R4", "R4"),
             Door("D4-5", "R4", "R5", "R4"), Door("D5-6", "R5", "R6", "R5")]
    plan = FloorPlan(0, {}, [f"R{i}" for i in range(1, 7)], doors, [], "R1", {},
                     ["D1-2", "D1-4", "D4-5", "D5-6"], {})
    floor, w = plan.write(str(tmp_path))
    with open(floor, "a", encoding="utf-8") as f:
        f.write("(ADD-FACTS INITIAL '((STATE D1-2 OPEN) (STATE D1-4 OPEN)))\n")
    goals = ["(state d1-2 closed)", "(state d2-3 open)", "(state d5-6 closed)"]
    return goals, [os.path.join(ROOT, "domains", "boxes-and-rooms.lisp"), floor], w


def test_a_plan_that_cuts_off_a_link_the_robot_could_take_goes_last(tmp_path):
    """Closing D1-2 from R1 (no link needed) cuts off R2, whose door D2-3 is to be opened and
    which the robot could reach now; every plan "strands" it, since no link to R5 can be
    planned before or after (D4-5 opens towards it, unseen), so the plan that cuts off only
    that blind link, opening D2-3, goes before the one that closes a way for good."""
    r = solve(*cut_off_world(tmp_path))
    assert r.satisfied() and not r.run.unmet
    acts = actions(r)
    assert acts.index("(OPEN D2-3)") < acts.index("(CLOSE D1-2)")


@pytest.mark.slow
def test_a_saved_link_through_a_door_closed_since_is_planned_again(tmp_path):
    """A link is saved and reused (7.2) while none of its assumptions is known false; a door
    it found open in the real world and passed, closed since, makes it stale too."""
    import hy  # noqa: F401
    from interpreter.planner.hierarchical_planner import Planner
    from interpreter.lisp.reader import read_all

    domain, w = corridor(tmp_path, 3, "bb", ["D1-2", "D2-3"], ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)"])
    r = solve(["(state d1-2 open)"], domain, w)
    session, linker = r.run.session, r.run.linker
    goal, door = read_all("(inroom hairry-reasoner r3) (state d1-2 open)")
    alts = Planner(session, phase="LINK", min_rank=2).plan("LINK", goal, session.initial())
    assert alts and all(linker.hyx_still_validXquestion_markX(la) for la in alts)
    session.unlearn(door)
    assert not any(linker.hyx_still_validXquestion_markX(la) for la in alts)


def test_two_door_goals_are_about_different_doors(tmp_path):
    """A goal's objects are what the initial model types (boxes, doors, rooms): the CLOSED of
    (STATE D1-2 CLOSED) is no object, so that goal's plan is not made in the model of the other
    door's plan, nor made to wait for it (6.9.1)."""
    domain, w = corridor(tmp_path, 3, "aa", ["D1-2", "D2-3"], ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)"])
    r = solve(["(state d2-3 closed)", "(state d1-2 closed)"], domain, w)
    assert all(not mg.deps for mg in r.run.mgs)


def test_a_planning_that_failed_is_not_searched_again_in_the_same_model():
    """Not in the thesis: planning during execution that failed is remembered with the
    model it failed in (its contents and the protections); tried again in that model,
    it fails at once, without a search."""
    from interpreter.lisp.reader import read_all
    r = solve(["(state d6-7 closed)"], None, world("example-2.lisp"))
    ex = r.run.executor
    goal = read_all("(inroom box1 r14)")[0]
    first = ex.plan_for(goal)
    assert first.alts is None and first.searched and first.planner.steps > 0
    again = ex.plan_for(goal)
    assert again.alts is None and not again.searched
    assert again.planner is first.planner and again.err is first.err


@pytest.mark.slow
def test_a_failed_planning_is_searched_again_when_the_protections_changed():
    """The memory of failed plannings keys the model by its contents, not by counts: one
    protection set aside and another added in between (as many as before) is a new model."""
    from interpreter.lisp.reader import read_all
    r = solve(["(state d6-7 closed)"], None, world("example-2.lisp"))
    ex, session = r.run.executor, r.run.session
    goal = read_all("(inroom box1 r14)")[0]
    first = ex.plan_for(goal)
    assert first.alts is None and first.searched
    session.protected[:] = [read_all("((state d1-2 open) MAINGOAL)")[0]] * len(session.protected or [1])
    assert ex.plan_for(goal).searched
    # And a fact learned (or forgotten) is a new model, whatever the counts say.
    assert not ex.plan_for(goal).searched
    session.unlearn(read_all("(state d1-2 open)")[0])
    assert ex.plan_for(goal).searched


@pytest.mark.slow
def test_plannings_tried_again_share_a_budget():
    """Not in the thesis: once the run's budget of search steps for plannings tried again
    (after a look, or with protections set aside) is spent, none is tried again, and the
    goal's failure says so."""
    from interpreter.planner.executor import ExecutionError
    from interpreter.lisp.reader import read_all
    r = solve(["(state d6-7 closed)"], None, world("example-2.lisp"))
    ex = r.run.looker
    assert ex.retry_budget == 2 * r.run.max_steps and 0 <= ex.retry_spent <= ex.retry_budget
    ex.retry_spent = ex.retry_budget
    with pytest.raises(ExecutionError, match="budget of .* search steps for plannings tried again is spent"):
        ex.plan_or_look(read_all("(inroom box1 r14)")[0], 0)


def test_a_hypothetical_plan_names_the_unknown_facts_it_rests_on(tmp_path):
    """Not in the thesis: every door opens towards the robot and none is known, so no route
    can be planned or assumed; planned with hypothesize, the route takes each unknown door as
    open (HYPOTHESIS), and those are what the robot goes to look at first, in route order."""
    import hy  # noqa: F401
    from interpreter.planner.plan import hypothesized
    from interpreter.planner.hierarchical_planner import Planner
    from interpreter.planner.session import Session
    from interpreter.conniver.matcher import instantiate
    from interpreter.lisp.reader import read_all

    domain, _ = corridor(tmp_path, 4, "aaa", [])
    s = Session(domain)
    goal = read_all("(inroom hairry-reasoner r4)")[0]
    with pytest.raises(PlanningError, match="facts not yet known"):
        Planner(s, phase="EXECUTION", min_rank=1).plan("MG", goal, s.initial())
    done = Planner(s, phase="EXECUTION", min_rank=1, hypothesize=True).plan("MG", goal, s.initial())
    assert [to_string(c) for c in hypothesized(done[0].root, instantiate)] == \
        ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)", "(STATE D3-4 OPEN)"]


def test_a_hypothetical_plan_is_kept_while_none_of_its_facts_is_found_false(tmp_path):
    """Not in the thesis: between the looks of one loop, the facts of the last hypothetical
    plan are used again while each is true or still unknown and some are unknown; once one
    is found false, or all are known, the goal is planned hypothetically again."""
    import hy  # noqa: F401
    from interpreter.world.answers import WorldAnswers
    from interpreter.planner import looking
    from interpreter.planner.controller import Run
    from interpreter.planner.hierarchical_planner import Planner
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript
    from interpreter.lisp.reader import read_all
    from interpreter.world.simulator import World

    domain, w = corridor(tmp_path, 4, "aaa", [])
    s = Session(domain)
    world = World.from_file(w, list(s.initial().facts()))
    ex = Run(s, WorldAnswers(world), Transcript(None, False), world, 20000).looker
    goal = read_all("(inroom hairry-reasoner r4)")[0]
    planner = Planner(s, phase="EXECUTION", min_rank=1)
    with pytest.raises(PlanningError):
        planner.plan("MG", goal, s.initial())
    made = []

    class Counting(Planner):
        def __init__(self, *args, **kw):
            made.append(kw.get("hypothesize"))
            super().__init__(*args, **kw)

    old, looking.Planner = looking.Planner, Counting
    try:
        kept = {}
        names = lambda hs: [to_string(h) for h in hs]
        assert names(ex.hypotheses(planner, goal, kept)) == \
            ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)", "(STATE D3-4 OPEN)"]
        s.learn(read_all("(state d1-2 open)")[0])
        assert names(ex.hypotheses(planner, goal, kept)) == ["(STATE D2-3 OPEN)", "(STATE D3-4 OPEN)"]
        assert made == [True] and ex.hypotheses_kept == 1
        s.learn(read_all("(state d2-3 closed)")[0])
        s.unlearn(read_all("(state d2-3 open)")[0])
        ex.hypotheses(planner, goal, kept)
        assert made == [True, True]
        ex.hypotheses(planner, goal, {})     # a loop of its own keeps nothing from another
        assert made == [True, True, True]
    finally:
        looking.Planner = old


@pytest.mark.slow
def test_a_search_step_carries_on_the_last_steps_world_as_replay_would_build_it(monkeypatch):
    """Every local world a search step carries on from the alternative's last step has the
    facts, marks and order that replaying the plan from its root gives (Example I's run)."""
    import hy  # noqa: F401
    from interpreter.planner.hierarchical_planner import Planner

    carried = []
    orig = Planner.carry_world

    def checked(self, alt, pcs, i):
        w = orig(self, alt, pcs, i)
        if w is not None:
            ctx, added = self.world.push(), set()
            self.replay(alt.root, ctx, added, pcs, i)
            marks = lambda c: [(k, v) for k, v in c.layers[0].entries.items()]
            assert marks(w[0]) == marks(ctx) and w[1] == added
            carried.append(i)
        return w

    monkeypatch.setattr(Planner, "carry_world", checked)
    goals, w = example_spec("1")
    r = solve(goals, None, w)
    assert r.satisfied() and len(carried) > 100


def test_a_trip_to_look_ends_once_what_it_went_for_is_known():
    """Not in the thesis: a trip to look (look-for) is unwound when one of its facts is
    known, wherever the robot is then; a trip whose facts are all still unknown goes on."""
    from interpreter.planner.looking import LookDone, Trip
    from interpreter.lisp.reader import read_all
    r = solve(["(state d6-7 closed)"], None, world("example-2.lisp"))
    ex = r.run.looker
    known, unknown = read_all("(state d6-7 closed)")[0], read_all("(nextto box1 d1-2)")[0]
    assert ex.known(known) == "TRUE" and ex.known(unknown) == "UNKNOWN"
    trip = Trip([unknown])
    ex.trips = [trip]
    ex.check_trips()
    trip.facts.append(known)
    with pytest.raises(LookDone) as done:
        ex.check_trips()
    assert done.value.trip is trip


@pytest.mark.slow
def test_a_goal_is_planned_in_the_model_of_the_chain_of_plans_before_it():
    """Not in the thesis's words (6.9.1): (NEXTTO BOX4 BOX3) is planned after (NEXTTO BOX6
    BOX3), which was planned after (INROOM BOX3 R14); the model it is planned in is the
    second plan's, built on the first's, so BOX3 is in R14 there and BOX4 is the box pushed."""
    import sys
    import tempfile
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import worlds
    from interpreter.conniver.matcher import instantiate
    from interpreter.planner.plan import plan_actions
    spec = next(s for s in worlds.FULL if s.name == "graph r14 s1 g10 p0.8")
    with tempfile.TemporaryDirectory() as tmp:
        domain, w, goals = spec.build(tmp)
        r = solve(goals, domain, w)
    mg = next(m for m in r.run.mgs if to_string(m.goal) == "(NEXTTO BOX4 BOX3)")
    assert [to_string(d.goal) for d in mg.deps] == ["(NEXTTO BOX6 BOX3)"]
    pushes = [to_string(a) for a in plan_actions(mg.alts[0].root, instantiate) if "PUSHTHRUDR" in to_string(a)]
    assert pushes and all("BOX4" in p for p in pushes)
    assert r.satisfied()


def _bench_world(name, directory):
    """(domain files, world file, goals) of a bench/worlds.py world, written into directory."""
    import sys
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import worlds
    spec = next(s for s in worlds.FULL if s.name == name)
    return spec.build(str(directory))


def _r25_knowing(directory, robot_room, known):
    """graph r25 s1's domain files, the robot in robot_room and the facts of known known from the start."""
    domain, _, _ = _bench_world("graph r25 s1 g5", directory)
    with open(domain[1], encoding="utf-8") as f:
        text = f.read()
    assert "(INROOM HAIRRY-REASONER R2)" in text
    with open(domain[1], "w", encoding="utf-8") as f:
        f.write(text.replace("(INROOM HAIRRY-REASONER R2)", f"(INROOM HAIRRY-REASONER {robot_room}) {known}"))
    return domain


@pytest.mark.slow
def test_a_route_set_aside_on_a_backpoint_that_ends_shorter_is_taken(tmp_path):
    """Not in the thesis: with the robot in R7, D4-7 and D4-22 known open and D7-9 known
    closed, (INROOM BOX4 R22) from R19 is planned round a ring of nine doors, because the
    route through R7 and R4 needs an action (opening D7-9) early and is set aside on a
    backpoint (6.8.2) while the ring goes on by assumptions.  Searching on the set-aside
    routes that could still end shorter finds the four-door route."""
    import hy  # noqa: F401
    from interpreter.conniver.matcher import instantiate
    from interpreter.planner.plan import plan_actions
    from interpreter.planner.hierarchical_planner import Planner
    from interpreter.planner.session import Session
    from interpreter.lisp.reader import read_all

    domain = _r25_knowing(tmp_path, "R7", "(STATE D4-7 OPEN) (STATE D4-22 OPEN) (STATE D2-4 OPEN) "
                          "(STATE D7-9 CLOSED) (STATE D7-15 CLOSED)")
    s = Session(domain)
    goal = read_all("(inroom box4 r22)")[0]

    def pushes(**kw):
        done = Planner(s, **kw).plan("MG", goal, s.initial())
        return [to_string(a) for a in plan_actions(done[0].root, instantiate) if "PUSHTHRUDR" in to_string(a)]

    assert len(pushes()) == 9
    assert pushes(shorten=2) == ["(PUSHTHRUDR BOX4 D9-19 R9)", "(PUSHTHRUDR BOX4 D7-9 R7)",
                                 "(PUSHTHRUDR BOX4 D4-7 R4)", "(PUSHTHRUDR BOX4 D4-22 R22)"]


@pytest.mark.slow
def test_a_search_on_set_aside_routes_that_finds_nothing_shorter_leaves_no_trace(tmp_path):
    """When the routes set aside that could end shorter do not (here one, for (NEXTTO BOX5
    BOX1) with the robot in R15), the plan is the one found first, and the frame names the
    extra search took are given out again: the run's names are those of the plans it keeps."""
    import hy  # noqa: F401
    from interpreter.planner.hierarchical_planner import Planner
    from interpreter.planner.session import Session
    from interpreter.lisp.reader import read_all

    domain = _r25_knowing(tmp_path, "R15", "(STATE D1-18 CLOSED) (STATE D1-21 CLOSED) (STATE D1-25 OPEN) "
                          "(STATE D1-3 CLOSED) (STATE D1-5 OPEN) (STATE D11-23 OPEN) (STATE D13-22 OPEN) "
                          "(STATE D16-18 OPEN) (STATE D19-21 CLOSED) (STATE D4-22 CLOSED) (STATE D4-6 OPEN) "
                          "(STATE D4-7 CLOSED) (STATE D8-17 CLOSED) (STATE D8-22 OPEN) (STATE D8-25 OPEN)")
    goal = read_all("(nextto box5 box1)")[0]
    searched = []
    shorten = Planner.shorten_from_backpoints

    def spy(self, g):
        steps = self.steps
        shorten(self, g)
        searched.append(self.steps - steps)

    runs = []
    for kw in ({}, {"shorten": 2}):
        s = Session(domain)
        Planner.shorten_from_backpoints = spy
        try:
            done = Planner(s, **kw).plan("MG", goal, s.initial())
        finally:
            Planner.shorten_from_backpoints = shorten
        runs.append((s.outline_text(done), s.interp.db.frames.counter))
    assert searched[-1] > 0            # the set-aside routes were searched on
    assert runs[0] == runs[1]


@pytest.mark.slow
def test_a_goal_about_two_boxes_sees_each_where_its_last_plan_leaves_it(tmp_path):
    """Not in the thesis (6.9.1 names one earlier plan): in graph r14 s1 g10, (NEXTTO BOX3
    BOX1) comes after (NEXTTO BOX5 BOX1), the last plan to change BOX1, whose model has BOX3
    where the initial model has it (R8); (NEXTTO BOX4 BOX3), the last plan to change BOX3,
    leaves it in R14.  Planned in a model with each box where its own last plan leaves it,
    the goal needs no box pushed through a door, and both plans go first."""
    from interpreter.conniver.matcher import instantiate
    from interpreter.planner.plan import plan_actions
    domain, w, goals = _bench_world("graph r14 s1 g10 p0.8", tmp_path)
    r = solve(goals, domain, w)
    mg = next(m for m in r.run.mgs if to_string(m.goal) == "(NEXTTO BOX3 BOX1)")
    assert sorted(to_string(d.goal) for d in mg.deps) == ["(NEXTTO BOX4 BOX3)", "(NEXTTO BOX5 BOX1)"]
    acts = [to_string(a) for a in plan_actions(mg.alts[0].root, instantiate)]
    assert acts and not any("PUSHTHRUDR" in a for a in acts)
    assert r.satisfied() and len(r.run.review) < 120


@pytest.mark.slow
def test_when_no_link_can_be_planned_a_goal_of_unknown_truth_is_looked_at_first(tmp_path):
    """Not in the thesis: in graph r25 s1 g5 the last goal, (STATE D8-17 OPEN), is planned by
    the door-state assumption (6.4.2) to be opened from R17, but no link from R22 to R17 can
    be planned for want of door states.  Looking at the goal itself first, the robot goes to
    R8 next door (learning on the way that D8-22 is open) and sees D8-17 open: the goal holds
    and the plan is dropped, instead of a walk round to R17 to look from there."""
    domain, w, goals = _bench_world("graph r25 s1 g5", tmp_path)
    r = solve(goals, domain, w)
    asked = [(str(room), to_string(f)) for room, f, _ in r.run.observer.questions]
    assert ("R8", "(STATE D8-17 OPEN)") in asked
    assert actions(r)[-2:] == ["(GOTOD D8-22)", "(GOTHRUDR D8-22 R8)"]
    assert r.satisfied() and not r.run.unmet


@pytest.mark.slow
def test_the_hypothetical_plan_that_chooses_where_to_look_takes_a_shorter_route_set_aside(tmp_path):
    """Not in the thesis: the hypothetical planning (looking.hy hypotheses) searches on its
    set-aside routes too, so the robot looks along the shorter route; on this generated
    world (bench/bench_actions.py's mid set) the run takes 22 actions instead of 27, the
    robot going to look by known routes only (hope_on_routes_to_look off); by default it
    sets out by a hoped route and takes 14."""
    from domains.floorgen import generate
    from interpreter.planner.policy import Policy
    plan = generate(1051, rooms=12, boxes=3, layout="grid")
    floor, w = plan.write(str(tmp_path))
    files = [os.path.join(ROOT, "domains", "boxes-and-rooms.lisp"), floor]
    r = solve(plan.goals(2), files, w, policy=Policy().changed(hope_on_routes_to_look=False))
    assert r.satisfied() and not r.run.unmet
    assert len(r.run.review) == 22
    hoped = solve(plan.goals(2), files, w)
    assert hoped.satisfied() and not hoped.run.unmet
    assert len(hoped.run.review) == 14


@pytest.mark.slow
def test_plannable_ends_its_search_at_the_first_completed_plan():
    """The linker's look-ahead (can-link?) asks only whether a link can be planned: the
    search stops with the round of the first completed plan (never later than plan) and
    makes no shortcuts; a goal no plan reaches is no."""
    import hy  # noqa: F401
    from interpreter.planner.hierarchical_planner import Planner
    from interpreter.planner.session import Session
    from interpreter.lisp.reader import read_all

    s = Session()
    goal = read_all("(nextto hairry-reasoner box3)")[0]
    full = Planner(s, phase="LINK", min_rank=2)
    assert full.plan("LINK", goal, s.initial())
    quick = Planner(s, phase="LINK", min_rank=2)
    assert quick.hyx_plannableXquestion_markX("LINK", goal, s.initial()) is True
    assert 0 < quick.steps <= full.steps
    nowhere = read_all("(inroom box3 r99)")[0]
    assert Planner(s, phase="LINK", min_rank=2).hyx_plannableXquestion_markX("LINK", nowhere, s.initial()) is False
