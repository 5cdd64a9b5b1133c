"""Whole runs on random floor plans (domains.floorgen): properties every run must have.

For each seed a small plan (4-9 rooms, 1-3 boxes) and 1-3 random goals are drawn, and
`solve` runs them against the plan's true world; the unplaced cases are the same plans with
each box's room left out of the floor plan with chance 1/2 (only the true world gives it),
so that the robot must search for the box.  Then:

* every executed action was legal: nothing refused, and the REVIEW replays on a fresh
  World built from the same texts;
* every question was asked from inside the fact's observation environment (a door's
  state from one of its two rooms, a box's NEXTTO a door from the room holding both, a
  box's room from that room),
  the robot's and the boxes' rooms being tracked by replaying the transcript's actions
  in order between its questions; and the world's answer is the one recorded;
* no fact was asked about twice;
* when the goals can be met in the true world (decided by a breadth-first search over
  the true world, domains/oracle.py), the run ends with every goal holding; when they cannot, it
  ends without, and without an error;
* a goal naming an object that does not exist is refused with a PlanningError.

A failure names the seed and prints the commands that reproduce the run.
"""

import os
import random
import time
from collections import deque
from typing import Dict, List, NamedTuple, Optional, Tuple

import pytest

from interpreter.lisp.errors import HairryError, PlanningError
from domains.floorgen import ROBOT, FloorPlan, generate
from domains.oracle import Oracle
from interpreter.lisp.paths import repo_root
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.cli.solve import solve
from interpreter.planner.operators import initial_facts_from_forms, operators_from_forms
from interpreter.world.simulator import World

# Whole runs on random worlds: left out of the quick loop (pytest -m "not slow"), run in full by .ci/run.
pytestmark = pytest.mark.slow

DOMAIN = os.path.join(repo_root(), "domains", "boxes-and-rooms.lisp")

# ---------------------------------------------------------------------------
# The cases: one a seed, and a few tiny plans kept as minimal reproductions
# ---------------------------------------------------------------------------


class Case(NamedTuple):
    """One run: its test id, the generate() seed and options, and how many goals."""

    name: str
    seed: int
    opts: dict
    k: int

    def plan(self) -> Tuple[FloorPlan, List[str]]:
        """The plan and its goals."""
        plan = generate(self.seed, **self.opts)
        return plan, plan.goals(self.k)

    def reproduction(self) -> str:
        """The commands that reproduce the run."""
        o = self.opts
        unplaced = f" --p-unplaced {o['p_unplaced']}" if o.get("p_unplaced") else ""
        return (f"reproduce: .venv/bin/python -m domains.floorgen {self.seed} --rooms {o['rooms']} "
                f"--boxes {o['boxes']} --layout {o['layout']}{unplaced} --goals {self.k} --out /tmp/hairry-{self.name}"
                f"  (it prints the hairry solve command to run), or: .venv/bin/python -m pytest -q "
                f"tests/test_random_runs.py -k '{self.name}]'")


def case(seed: int) -> Case:
    """The case of `seed`: 4-9 rooms, 1-3 boxes, 1-3 goals, grid for even seeds and graph for odd."""
    rng = random.Random(f"test-random-runs:{seed}")
    opts = {"rooms": rng.randint(4, 9), "boxes": rng.randint(1, 3),
            "layout": "grid" if seed % 2 == 0 else "graph"}
    return Case(f"seed{seed}", seed, opts, rng.randint(1, 3))


# HAIRRY_FUZZ_WORLDS=N runs seeds 0..N-1 (the README's reliability section gives the long run).
SEEDS = list(range(int(os.environ.get("HAIRRY_FUZZ_WORLDS", "40"))))


def unplaced_case(seed: int) -> Case:
    """The case of `seed` with each box's room left out of the floor plan with chance 1/2: the robot searches."""
    c = case(seed)
    return Case(f"unplaced{seed}", seed, dict(c.opts, p_unplaced=0.5), c.k)


# Worlds whose floor plans leave out box rooms: HAIRRY_FUZZ_UNPLACED=N runs those of seeds 0..N-1
# that leave out at least one.
UNPLACED_SEEDS = list(range(int(os.environ.get("HAIRRY_FUZZ_UNPLACED", "40"))))

# Tiny plans found by running many seeds, each the smallest seen to show one of the
# failures below; kept as their minimal reproductions.
TINY = [
    Case("tiny-loop", 227, {"rooms": 4, "boxes": 2, "layout": "graph"}, 1),
    Case("tiny-no-look", 7, {"rooms": 3, "boxes": 1, "layout": "graph"}, 1),
    Case("tiny-ask-outside", 237, {"rooms": 5, "boxes": 1, "layout": "graph"}, 2),
]

# Runs that show a bug outside this test (in the planner or the run), by case name;
# each is reported with its reproduction, and xfail(strict) so that a fix shows up.
LOOP = ("the run never ends: execute-class links, replans (INITIATING REPLAN / FINISHED REPLAN), "
        "the replanned plan does not accept the link, and the same link is planned again, forever "
        "(stopped by this test's watchdog)")
NO_LOOK = ("the goals can be met in the true world, but the run gives up: a plan depends on door "
           "states (or NEXTTO facts) the robot does not know and cannot see from where it is "
           "(\"it depends on facts not yet known\", \"no link into its plan could be planned\"), "
           "and it does not go to look")
ASK_OUTSIDE = ("IS (NEXTTO box door) ? is asked in a room the box is not in: the observation "
               "environment comes from the planner's hypothetical world (U-NBD reads INROOM from "
               "PRESENT), not from the real-world model")
KNOWN_FAILURES: Dict[str, str] = {}

# Seeds that once ended with solvable goals unmet, each kept (beyond the CI range too) with
# what went wrong; docs/fidelity.md, "Beyond the thesis", says what the planner does now.
REGRESSIONS: Dict[int, str] = {
    15: ("the robot shut itself in: it closed D1-6 from R6 (both of R6's doors open into R6) "
         "before going to close D1-3; and (STATE D1-3 CLOSED) was planned in the model of the "
         "D1-6 plan, CLOSED being taken for an object the two goals share"),
    39: ("three goals that interact -- BOX3 in R5, BOX1 next to BOX3 and next to BOX2 -- can only "
         "all hold with the three boxes in R5; the NEXTTO goals were met in R1 first, and BOX3 could "
         "not be moved without undoing them"),
    102: ("all three boxes must end in R1; restoring the goals undone pushed the same box back and "
          "forth, every protection being set aside at once, and a goal being planned for again "
          "counted as protected where it did not hold"),
    115: ("(NEXTTO BOX1 BOX3), planned after (INROOM BOX1 R2), pushes BOX1 to BOX3 in R9 (ASSUMPTION-S-B's "
          "WHERE-IS finds BOX1 where the real world has it, R1, not in R2 where the earlier plan "
          "leaves it), and restoring the goals then pushed BOX1 back and forth; it still plans so, "
          "and the restoring now brings BOX3 to BOX1"),
    129: "the same box pushed to and fro between two goals' rooms",
    161: ("no link into the plan of (INROOM BOX1 R8) could be planned for want of door states the "
          "robot could not see, and it did not go to look; going to look for the goal later, the "
          "planning was not tried again after the last look"),
    183: ("planning during execution set the satisfied goals' protections aside before looking for "
          "a box's NEXTTO facts it could not see, and undid (INROOM BOX1 R1) over and over"),
    238: "BOX1 pushed out of R2 and back for the NEXTTO goals (protections all set aside at once)",
    # 312, 518, 568, 861: from the 1,000-world run.
    312: ("the robot closed D2-4 from R2 first and could not get back into R4 to open D3-4: the "
          "check that a plan leaves a way on let the link to R4 assume (STATE D3-4 OPEN), the goal "
          "of the plan it leads into, and the link into the other plan, planned together with the "
          "shorter one, had not been found"),
    518: "as 312: D2-5 closed first, then no way into R1 to open D1-2",
    568: "as 312: D7-8 closed first, then no link into R3 for (STATE D3-6 CLOSED)",
    861: "as 312: D3-7 closed first, then no link into R7 for (STATE D7-8 CLOSED)",
    987: ("BOX1 was to be pushed to R5 through D1-2, assumed open while it is pushed through; D1-2 "
          "was closed and could be opened only from R2, which the robot could not reach, and the "
          "goal was given up instead of planned again through D1-3 without that assumption"),
}


def cases() -> List[Case]:
    """Every run case: the seeds, the regression seeds not among them, the tiny reproductions, then the unplaced seeds."""
    return ([case(s) for s in SEEDS] + [case(s) for s in REGRESSIONS if s not in SEEDS] + TINY
            + [c for c in map(unplaced_case, UNPLACED_SEEDS) if c.plan()[0].unplaced])


def case_params():
    """The cases as pytest params, the known failures marked xfail(strict)."""
    out = []
    for c in cases():
        reason = KNOWN_FAILURES.get(c.name)
        marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
        out.append(pytest.param(c, marks=marks, id=c.name))
    return out


def plain_search(plan: FloorPlan, goals: List[str], limit: int = 500_000):
    """The oracle's question by a plain breadth-first search, without its reductions (a check on them).

    Returns (verdict, actions): verdict True, False or None (node limit), and when True
    the domain's actions of a shortest plan, each as text: (GOTOD D1-2), (OPEN D1-2), ...
    """
    o = Oracle(plan, goals)
    rooms, boxes_, doors = plan.rooms, plan.boxes, [d.name for d in plan.doors]
    open0 = frozenset(o.door_index[d] for d in plan.open_doors)
    boxes0 = tuple(o.rooms[plan.box_rooms[b]] for b in plan.boxes)
    start = (o.rooms[plan.robot_room], boxes0, frozenset(), open0)
    parent = {start: None}
    queue = deque([start])
    while queue:
        state = queue.popleft()
        r, boxes, pairs, open_ = state
        if o.satisfied(boxes, pairs, open_):
            actions = []
            while parent[state] is not None:
                state, steps = parent[state]
                actions[:0] = steps
            return True, actions
        nxt = []
        for d, other, into_other in o.adj[r]:
            dn, on = doors[d], rooms[other]
            if d in open_:
                nxt.append(((other, boxes, pairs, open_), [f"(GOTOD {dn})", f"(GOTHRUDR {dn} {on})"]))
                if not into_other:
                    nxt.append(((r, boxes, pairs, open_ - {d}), [f"(GOTOD {dn})", f"(CLOSE {dn})"]))
                for b, where in enumerate(boxes):
                    if where == r:
                        bn = boxes_[b]
                        nxt.append(((other, boxes[:b] + (other,) + boxes[b + 1:],
                                     frozenset(p for p in pairs if b not in p), open_),
                                    [f"(GOTOB {bn})", f"(PUSHD {bn} {dn})", f"(PUSHTHRUDR {bn} {dn} {on})"]))
            elif into_other:
                nxt.append(((r, boxes, pairs, open_ | {d}), [f"(GOTOD {dn})", f"(OPEN {dn})"]))
        here = [b for b, where in enumerate(boxes) if where == r]
        for x in here:
            for y in here:
                if x != y:
                    nxt.append(((r, boxes, frozenset(p for p in pairs if x not in p) | {frozenset((x, y))}, open_),
                                [f"(GOTOB {boxes_[x]})", f"(PUSHB {boxes_[x]} {boxes_[y]})"]))
        for n, steps in nxt:
            if n not in parent:
                if len(parent) >= limit:
                    return None, None
                parent[n] = (state, steps)
                queue.append(n)
    return False, None


def test_oracle_agrees_with_plain_search():
    """The oracle's reductions change no verdict: a plain search decides the same on small plans,
    and its plans, executed in the simulated World, meet the goals (the model is the World's)."""
    decided = 0
    for seed in range(80):
        rng = random.Random(f"oracle-check:{seed}")
        plan = generate(seed, rooms=rng.randint(3, 7), boxes=rng.randint(1, 3),
                        layout=rng.choice(("grid", "graph")), p_open=rng.choice((0.2, 0.5, 0.8)))
        goals = plan.goals(rng.randint(1, 3))
        a, (b, actions) = Oracle(plan, goals).decide(), plain_search(plan, goals)
        if a is None or b is None:
            continue
        decided += 1
        assert a == b, (seed, plan.describe(), goals, a, b)
        if b:
            world, ops = fresh_world(plan)
            for act in actions:
                world.execute(read_all(act)[0], ops)
            assert all(world.holds(read_all(g)[0]) for g in goals), (seed, goals, actions)
    assert decided >= 70


def test_within_reach_is_necessary_and_rejects():
    """within_reach never rejects goals the oracle can meet, and rejects some it cannot (a goal out of reach)."""
    rejected = 0
    for seed in range(120):
        rng = random.Random(f"reach-check:{seed}")
        plan = generate(seed, rooms=rng.randint(3, 7), boxes=rng.randint(1, 3),
                        layout=rng.choice(("grid", "graph")), p_open=rng.choice((0.2, 0.5)))
        goals = plan.goals(rng.randint(1, 2))
        o = Oracle(plan, goals)
        reach, verdict = o.within_reach(), o.decide()
        if verdict:
            assert reach, (seed, plan.describe(), goals)
        if not reach:
            assert verdict is False, (seed, plan.describe(), goals)
            rejected += 1
    assert rejected >= 5


# ---------------------------------------------------------------------------
# Running and checking
# ---------------------------------------------------------------------------


def write_plan(plan: FloorPlan, tmp_path) -> Tuple[str, str]:
    """The plan's floor and world files, written under tmp_path."""
    return plan.write(str(tmp_path))


def room_of(world: World, obj: str) -> Optional[str]:
    """The room `obj` is in, by the world's INROOM facts."""
    for f in world.facts():
        items = to_string(f)[1:-1].split()
        if items[0] == "INROOM" and items[1] == obj:
            return items[2]
    return None


def fresh_world(plan: FloorPlan) -> Tuple[World, list]:
    """A new simulated World from the plan's floor and world texts, and the domain's operators."""
    floor = initial_facts_from_forms(read_all(plan.floor_text(), "<floor>"))
    world = World.from_text(plan.world_text(), floor, "<world>")
    with open(DOMAIN, encoding="utf-8") as f:
        ops = operators_from_forms(read_all(f.read(), DOMAIN))
    return world, ops


def tail(lines: List[str], n: int = 40) -> str:
    """The last n transcript lines, for a failure message."""
    return "\n".join(lines[-n:])


class Failure(AssertionError):
    """A property violated, with the seed and how to reproduce it."""


def check_run(plan: FloorPlan, result, lines: List[str]) -> List[str]:
    """Every property of a finished run; the list of violations (empty when all hold)."""
    run = result.run
    bad: List[str] = []

    # Legal actions: nothing refused, and the REVIEW replays on a fresh world.
    for g, why in run.unmet:
        if "refused" in why.lower():
            bad.append(f"the world refused an action: {to_string(g)}: {why}")
    world, ops = fresh_world(plan)
    interp = run.session.interp
    for i, action in enumerate(run.review, 1):
        try:
            world.execute(action, ops, interp)
        except HairryError as err:
            bad.append(f"REVIEW action ({i}) {to_string(action)} is illegal on replay: {err.message}")
            break

    # Questions, interleaved with the actions as the transcript prints them.
    world, ops = fresh_world(plan)
    door_rooms = {d.name: d.rooms() for d in plan.doors}
    asked: List[Tuple[str, str, bool]] = []
    executed = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("*****EXECUTE ACTION: "):
            action = read_all("(" + line[len("*****EXECUTE ACTION: "):] + ")", "<action>")[0]
            executed.append(to_string(action))
            try:
                world.execute(action, ops, interp)
            except HairryError as err:
                bad.append(f"executed action {to_string(action)} is illegal in the world: {err.message}")
                break
        elif (line.startswith(f"{ROBOT} IN ROOM ") and i + 1 < len(lines)
              and lines[i + 1].startswith("IS ") and lines[i + 1].endswith(" ?")):
            said_room = line[len(f"{ROBOT} IN ROOM "):]
            text = lines[i + 1][3:-2]
            fact = read_all(text, "<question>")[0]
            items = text[1:-1].split()
            here = room_of(world, ROBOT)
            answer = world.holds(fact)
            asked.append((said_room, text, answer))
            if said_room != here:
                bad.append(f"question {text}: the transcript puts the robot in {said_room}, the world in {here}")
            if items[0] == "STATE" and items[1] in door_rooms:
                if here not in door_rooms[items[1]]:
                    bad.append(f"IS {text} ? asked in {here}, not in a room of {items[1]} {door_rooms[items[1]]}")
            elif items[0] == "NEXTTO" and len(items) == 3 and items[2] in door_rooms:
                box_room = room_of(world, items[1])
                if not (box_room == here and here in door_rooms[items[2]]):
                    bad.append(f"IS {text} ? asked in {here}; the box is in {box_room}, "
                               f"the door joins {door_rooms[items[2]]}")
            elif items[0] == "INROOM" and len(items) == 3:
                if here != items[2]:
                    bad.append(f"IS {text} ? asked in {here}")
            else:
                bad.append(f"IS {text} ? is a question of a kind no observation environment is known for")
            i += 1
        i += 1
    if executed != [to_string(a) for a in run.review]:
        bad.append(f"the transcript's executed actions differ from the REVIEW: {executed} vs "
                   f"{[to_string(a) for a in run.review]}")
    recorded = [(str(room), to_string(fact), bool(ans)) for room, fact, ans in run.observer.questions]
    if recorded != asked:
        bad.append(f"the recorded questions {recorded} differ from the transcript's, "
                   f"with the world's answers {asked}")

    # No fact asked twice (a door's OPEN and CLOSED are one fact: one answer settles both).
    keys = []
    for _, text, _ in recorded:
        items = text[1:-1].split()
        keys.append(f"(STATE {items[1]})" if items[0] == "STATE" else text)
    twice = sorted({k for k in keys if keys.count(k) > 1})
    if twice:
        bad.append(f"asked more than once: {twice}")
    return bad


class RunawayRun(Exception):
    """Raised from the transcript when a run goes on too long (not a HairryError: nothing catches it)."""


class Watchdog:
    """A transcript stream that stops a run after too many lines or seconds (from its first line)."""

    def __init__(self, max_lines: int = 500, max_seconds: float = 60.0) -> None:
        self.lines: List[str] = []
        self.max_lines, self.max_seconds = max_lines, max_seconds
        self.deadline: Optional[float] = None

    def write(self, text: str) -> None:
        """Keep the text; give up when a limit is passed."""
        if self.deadline is None:      # the session is loaded (and Hy compiled) by now
            self.deadline = time.perf_counter() + self.max_seconds
        self.lines.extend(text.splitlines())
        if len(self.lines) > self.max_lines:
            raise RunawayRun(f"the run printed more than {self.max_lines} transcript lines")
        if time.perf_counter() > self.deadline:
            raise RunawayRun(f"the run took more than {self.max_seconds} seconds")

    def flush(self) -> None:
        """Nothing to flush."""


def run_case(c: Case, tmp_path):
    """Run the case's goals; (plan, goals, result, lines), or raise Failure on any exception."""
    plan, goals = c.plan()
    floor, world = write_plan(plan, tmp_path)
    dog = Watchdog()
    try:
        result = solve(goals, domain=[DOMAIN, floor], world_file=world, out=dog)
    except Exception as err:  # noqa: BLE001 -- any exception is the failure reported
        raise Failure(f"{c.name} ({plan.describe()}), goals {goals}: solve raised "
                      f"{type(err).__name__}: {err}\n{c.reproduction()}\n"
                      f"transcript tail:\n{tail(dog.lines)}") from err
    return plan, goals, result, result.run.transcript.lines


@pytest.mark.parametrize("c", case_params())
def test_random_run(c, tmp_path):
    """A whole run on the case's plan keeps every property; solvable goals end satisfied."""
    plan, goals, result, lines = run_case(c, tmp_path)
    bad = check_run(plan, result, lines)
    verdict = Oracle(plan, goals).decide()
    if verdict is True and not result.satisfied():
        bad.append(f"the goals can be met in the true world, but the run ends with unmet goals: "
                   f"{[(to_string(g), why) for g, why in result.run.unmet]}")
    if verdict is False and result.satisfied():
        bad.append("the oracle says the goals cannot be met, yet the run ends with them all holding")
    if bad:
        raise Failure(f"{c.name} ({plan.describe()}), goals {goals}:\n  - " + "\n  - ".join(bad)
                      + f"\n{c.reproduction()}\ntranscript tail:\n{tail(lines)}")
    if verdict is None:
        pytest.skip(f"{c.name}: the oracle could not decide within its node limit")


# ---------------------------------------------------------------------------
# Goals naming objects that do not exist
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_unknown_object_is_a_planning_error(seed, tmp_path):
    """A goal about a box, room or door the plan lacks gives a PlanningError, no other exception."""
    c = case(seed)
    plan, _ = c.plan()
    floor, world = write_plan(plan, tmp_path)
    box, room, door = plan.boxes[0], plan.rooms[0], plan.doors[0].name
    for goal in (f"(INROOM BOX99 {room})", f"(INROOM {box} R99)", f"(NEXTTO {box} BOX99)",
                 "(STATE D98-99 OPEN)", f"(NEXTTO BOX98 {door})"):
        try:
            solve([goal], domain=[DOMAIN, floor], world_file=world)
        except PlanningError as err:
            assert "unknown object" in err.message, (seed, goal, err.message)
        except Exception as err:  # noqa: BLE001
            raise Failure(f"seed {seed}: goal {goal} raised {type(err).__name__}: {err}, "
                          f"not a PlanningError\n{c.reproduction()}") from err
        else:
            raise Failure(f"seed {seed}: goal {goal} names an object that does not exist, "
                          f"yet solve raised no error\n{c.reproduction()}")


# ---------------------------------------------------------------------------
# The generator itself
# ---------------------------------------------------------------------------


def test_generator_is_deterministic_and_connected():
    """The same seed gives the same texts and goals; the doors join every room; names as the thesis's."""
    for seed in range(20):
        c = case(seed)
        a, b = generate(seed, **c.opts), generate(seed, **c.opts)
        assert (a.floor_text(), a.world_text(), a.goals(c.k)) == (b.floor_text(), b.world_text(), b.goals(c.k))
        comp = {a.rooms[0]}
        changed = True
        while changed:
            changed = False
            for d in a.doors:
                if (d.a in comp) != (d.b in comp):
                    comp.update(d.rooms())
                    changed = True
        assert comp == set(a.rooms), seed
        for d in a.doors:
            i, j = (int(r[1:]) for r in d.rooms())
            assert d.name == f"D{i}-{j}" and i < j and d.opens_into in d.rooms()
    assert generate(1, rooms=6).floor_text() != generate(2, rooms=6).floor_text()


def test_generated_files_load_anywhere(tmp_path):
    """The floor text loads from any directory, and its world file agrees with it."""
    plan = generate(5, rooms=7, boxes=3, layout="graph")
    floor, world_file = plan.write(str(tmp_path / "deep" / "er"))
    facts = initial_facts_from_forms(read_all(plan.floor_text()))
    world = World.from_file(world_file, facts)
    for d in plan.open_doors:
        assert world.holds(read_all(f"(STATE {d} OPEN)")[0])
    result = solve([f"(INROOM {plan.boxes[0]} {plan.box_rooms[plan.boxes[0]]})"],
                   domain=[DOMAIN, floor], world_file=world_file)
    assert result.satisfied()


def test_large_plans_are_generated():
    """Benchmark sizes: 200 rooms in either layout (their speed is bench/bench_sizes.py's, not timed here)."""
    for layout in ("grid", "graph"):
        plan = generate(11, rooms=200, boxes=20, layout=layout)
        text = plan.floor_text() + plan.world_text()
        assert len(plan.rooms) == 200 and len(plan.doors) >= 199 and "BOX20" in text
