"""Baselines for bench/run: Fast Downward (from PyPI's up-fast-downward) on hairry's PDDL export.

No planner is written here.  Fast Downward does the planning; this module only
writes the PDDL (interpreter/export/pddl.py's `export`, from the domain's own
operators), runs Fast Downward's driver in a subprocess, reads its plans back as
hairry actions (`Export.action`) and executes them in hairry's World simulator.

Two baselines:

* `omniscient(task, true_facts)`: the shortest plan in the true world.  A* with
  LM-cut under a CPU limit; if it does not finish, LAMA (anytime,
  seq-sat-lama-2011) under a CPU limit gives the best plan found, and the
  A* search's last completed f-layer (or LM-cut's value of the initial state)
  is a lower bound on the optimum.

* `free_space_replanner(...)`: the robot knows what hairry knows at the start
  (the floor plan: rooms, doors, CONNECTS, OPEN-INTO, where the boxes and the
  robot are).  It assumes every door whose state it does not know is OPEN and
  that no box stands next to anything (a NEXTTO it has not seen is false).  It
  plans (Fast Downward, lama-first by default), executes the plan action by
  action in the true World, and each time it is in a room it has not just been
  in (and at the start) it looks around: the STATE of every door of the room and
  every NEXTTO between a box in the room and a door of the room or another box in
  it are copied from the true world into its belief.  When a look changes the
  belief, the rest of the plan is replayed on the belief (hairry's simulator); if
  it no longer executes or no longer reaches the goals, the robot replans from
  the belief.  A discovery that only helps (a box found next to its door) leaves
  a still valid plan alone.  When the belief has no plan it tries the other
  beliefs consistent with what it has seen (`beliefs`: every unseen door open;
  then the unseen doors that goals want closed closed).  A search that reaches
  its CPU limit proves nothing: the next belief is tried, and once a search for
  all the goals has run out, the unmet goals are planned for one at a time (each
  with the goals the belief already holds, a far smaller search), first from then
  on; when every search for all the goals runs out, the limit is doubled.  It
  gives up only when every belief's search proves no plan, or when its overall
  CPU budget is spent, and says which (`Replanning.why`).  It keeps out of the domain's dead ends (a door closed from
  the room it opens into cannot be opened from there): needless CLOSE steps are
  cut from its plans, and a door a goal wants closed is closed only if the goals
  still have a plan with every unseen door closed; else that goal waits while
  others are unmet, and when only such goals are left the robot first goes to see
  the unseen doors its plan or its goals rely on.

Grounding.  Fast Downward's translator grounds the exported task once per
(floor plan, goals): `Task` translates the free-space problem (every unknown door
open, goal doors included: build it from `free_space_belief(floor)`) and keeps the SAS
file; each later planning (the replanner's replans from its current belief, the
omniscient planner from the true world) writes the same SAS task with another
initial state.  The free-space initial state relaxedly reaches every atom the
true world or a belief can hold (all doors open: every room, every door state,
every NEXTTO can be reached), so no variable is missing; every plan is still
replayed in the simulator before it is used, and if a patched task ever gives a
plan that does not replay, the task is translated again from that state.

CPU seconds are measured with getrusage(RUSAGE_CHILDREN) around each Fast
Downward call (driver, translator and search processes together), plus the
export's own CPU in this process.
"""

import importlib.util
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple

from interpreter.lisp.data import Cons, Symbol, lisp_list
from interpreter.export.pddl import export
from interpreter.world.simulator import ActionRefused, World

ROBOT = Symbol("HAIRRY-REASONER")
S_STATE, S_OPEN, S_CLOSED = Symbol("STATE"), Symbol("OPEN"), Symbol("CLOSED")
S_INROOM, S_NEXTTO, S_CONNECTS, S_TYPE = Symbol("INROOM"), Symbol("NEXTTO"), Symbol("CONNECTS"), Symbol("TYPE")
S_DOOR, S_OBJECT = Symbol("DOOR"), Symbol("OBJECT")
S_CLOSE, S_GOTHRUDR, S_PUSHTHRUDR = Symbol("CLOSE"), Symbol("GOTHRUDR"), Symbol("PUSHTHRUDR")

# The export's encoding: "flags" keeps the grounding small (interpreter/export/pddl.py); Fast Downward
# reads its :action-costs (release steps cost 0), so plan costs and A*'s bounds count hairry actions.
ENCODING = "flags"

OPTIMAL = "astar(lmcut())"
SATISFICING = "lama-first"          # an alias: LAMA's first iteration (lazy greedy, FF + landmarks)
ANYTIME = "seq-sat-lama-2011"       # an alias: LAMA, improving its plan until the limit


class BaselineError(RuntimeError):
    """Fast Downward is missing or failed in a way that is not "no plan"."""


# ---------------------------------------------------------------------------
# Fast Downward
# ---------------------------------------------------------------------------


def fd_driver() -> Optional[str]:
    """The path of Fast Downward's driver script shipped in up-fast-downward, or None if not installed."""
    # Found without importing the package: its __init__ imports unified_planning, which
    # up-fast-downward does not require, and the driver script needs neither.
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    for base in spec.submodule_search_locations:
        path = os.path.join(base, "downward", "fast-downward.py")
        if os.path.exists(path):
            return path
    return None


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


# CPU seconds the driver and each process it starts may use beyond a search's own limit before the
# kernel stops them (the driver's start-up, reading the task): a backstop, not the limit.
CPU_MARGIN = 60


def cpu_rlimit(seconds: Optional[float]) -> Optional[Callable[[], None]]:
    """A preexec_fn that caps the child's CPU time at `seconds` (RLIMIT_CPU, inherited by its children), or None."""
    if seconds is None:
        return None
    wanted = max(1, int(seconds + 0.999))

    def limit() -> None:
        # Under a harness that caps this process already (Downward Lab's runs), the hard limit can
        # only be lowered: keep within it.
        _, cap = resource.getrlimit(resource.RLIMIT_CPU)
        hard = wanted + 1 if cap == resource.RLIM_INFINITY else min(wanted + 1, cap)
        resource.setrlimit(resource.RLIMIT_CPU, (min(wanted, hard), hard))
    return limit


def run_fd(args: Sequence[str], cwd: str, cpu_limit: Optional[float] = None) -> Tuple[int, str, float]:
    """Run Fast Downward's driver with `args` in `cwd`: (exit code, output, CPU seconds of its processes).

    `cpu_limit` caps the CPU time of the driver and of each process it starts (RLIMIT_CPU); no
    wall-clock limit, so that a loaded machine, which stretches wall time, does not end a search
    early.  The search's own limit (`--search-time-limit`) is RLIMIT_CPU too, set by the driver."""
    driver = fd_driver()
    if driver is None:
        raise BaselineError("Fast Downward is not installed: pip install -e '.[bench]' (up-fast-downward)")
    before = _children_cpu()
    p = subprocess.run([sys.executable, driver, *args], cwd=cwd, capture_output=True, text=True,
                       preexec_fn=cpu_rlimit(cpu_limit))
    rc, out = p.returncode, p.stdout + p.stderr
    if rc == -signal.SIGXCPU or rc == -signal.SIGKILL:
        rc = 23          # the driver itself reached the backstop: out of time, as Fast Downward says it
    return rc, out, _children_cpu() - before


# Fast Downward's exit codes (https://www.fast-downward.org/ExitCodes).
_SOLVED = {0, 1, 2, 3}
_UNSOLVABLE = {10, 11}
_INCOMPLETE = {12}
_OUT_OF_TIME = {21, 23, 24}
_OUT_OF_MEMORY = {20, 22}


@dataclass
class Search:
    """One Fast Downward search: its plan (hairry actions), status and cost."""

    status: str                    # solved | unsolvable | timeout | memout | error
    plan: Optional[List[Any]]      # hairry actions, None without a plan
    steps: Optional[List[str]]     # the PDDL steps
    cpu: float                     # CPU seconds of the Fast Downward processes
    config: str
    lower_bound: Optional[int] = None
    log: str = ""


def _status(rc: int, have_plan: bool) -> str:
    if have_plan or rc in _SOLVED:
        return "solved" if have_plan else "error"
    if rc in _UNSOLVABLE or rc in _INCOMPLETE:
        return "unsolvable"
    if rc in _OUT_OF_TIME:
        return "timeout"
    if rc in _OUT_OF_MEMORY:
        return "memout"
    return "error"


def _read_plan(path: Path) -> List[str]:
    return [line.strip() for line in path.read_text().splitlines() if line.strip() and not line.startswith(";")]


def _lower_bound(log: str) -> Optional[int]:
    """The best lower bound an A* log proves: its last completed f-layer or the initial h value."""
    bounds = [int(m) for m in re.findall(r"\bf = (\d+)", log)]
    bounds += [int(m) for m in re.findall(r"Initial heuristic value for \w+: (\d+)", log)]
    return max(bounds) if bounds else None


# ---------------------------------------------------------------------------
# A task grounded once, planned from many initial states
# ---------------------------------------------------------------------------


class Task:
    """The export of one floor plan and goal list, translated once by Fast Downward."""

    def __init__(self, session: Any, goals: Sequence[Any], facts: Iterable[Any], workdir: str,
                 keep_all: bool = False) -> None:
        # keep_all: the translator keeps the variables the goals do not need, so that
        # `search(goals=...)` can plan for other goals on the same grounding (bench/run --grow).
        self.keep_all = keep_all
        self.session, self.goals = session, list(goals)
        self.operators, self.interp = session.domain.operators, session.interp
        self.floor = list(session.initial().facts())
        self.dir = Path(workdir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.translate_cpu = 0.0
        self.export_cpu = 0.0
        self.translations = 0
        self.why_translated: List[str] = []     # why each later grounding was needed
        self._searches = 0
        self.translate(facts)

    # -- grounding -------------------------------------------------------------

    def translate(self, facts: Iterable[Any]) -> None:
        """Export the problem with initial state `facts` and translate it; later searches patch its init."""
        facts = list(facts)
        t = time.process_time()
        self._translated_from = frozenset(facts)
        self.export = export(self.operators, self.floor, list(facts), self.goals, self.interp,
                             free_space=False, name="bench", encoding=ENCODING)
        (self.dir / "domain.pddl").write_text(self.export.domain)
        (self.dir / "problem.pddl").write_text(self.export.problem)
        self.export_cpu += time.process_time() - t
        args = ["--translate", "--sas-file", "task.sas", "domain.pddl", "problem.pddl"]
        if self.keep_all:
            args += ["--translate-options", "--keep-unimportant-variables"]
        rc, out, cpu = run_fd(args, str(self.dir))
        self.translate_cpu += cpu
        self.translations += 1
        # The grounded task's size, as the translator reports it.
        self.ground = {k: int(v) for k, v in re.findall(r"Translator (operators|task size|variables): (\d+)", out)}
        if rc != 0:
            raise BaselineError(f"Fast Downward's translator failed (exit {rc}):\n{out[-2000:]}")
        self._read_sas((self.dir / "task.sas").read_text())

    def _read_sas(self, text: str) -> None:
        """Keep the SAS text around its initial state, and each variable's values as atom strings."""
        lines = text.split("\n")
        self._variables: List[List[str]] = []
        i = 0
        while i < len(lines):
            if lines[i] == "begin_variable":
                n = int(lines[i + 3])
                self._variables.append(lines[i + 4:i + 4 + n])
                i += 4 + n
            elif lines[i] == "begin_state":
                self._head = "\n".join(lines[:i + 1])
                j = lines.index("end_state", i)
                self._init_values = lines[i + 1:j]
                self._tail = "\n".join(lines[j:])
                break
            else:
                i += 1
        # For each variable, its values that are atoms: "Atom nextto(a, b)" -> index; and the "none" value.
        self._atom_values: List[Dict[str, int]] = []
        self._none_value: List[Optional[int]] = []
        for values in self._variables:
            atoms, none = {}, None
            for k, v in enumerate(values):
                if v.startswith("Atom "):
                    atoms[v[5:]] = k
                else:
                    none = k
            self._atom_values.append(atoms)
            self._none_value.append(none)

    def sas_with(self, facts: Iterable[Any], goals: Optional[Sequence[Any]] = None) -> Optional[str]:
        """The SAS task with initial state `facts` (and goals, if given); None if it cannot say them."""
        # The state's atoms as Fast Downward names them, pred(a, b), the encoding's flags included.
        true = {f"{p}({', '.join(args)})" for p, args in self.export.state(facts)}
        values = []
        for atoms, none, init in zip(self._atom_values, self._none_value, self._init_values):
            if any(a.startswith("dummy(") for a in atoms):
                values.append(init)      # the translator's stand-in task for a goal it proved unreachable
                continue
            hit = [k for a, k in atoms.items() if a in true]
            if len(hit) > 1:
                return None
            if hit:
                values.append(hit[0])
            elif none is not None:
                values.append(none)
            else:
                return None              # a variable with no "none of those" value and no true atom
        tail = self._tail
        if goals is not None:
            pairs = []
            # Only the goals' own predicates: state() also derives the encoding's flags (none-nextto-...)
            # and statics from the facts it is given, which are no goals.
            named = {str(_items(g)[0]).lower() for g in goals}
            for p, args in self.export.state(goals):
                if self.export.predicates.get(p) is None or p not in named:
                    continue
                atom = f"{p}({', '.join(args)})"
                hit = [(i, atoms[atom]) for i, atoms in enumerate(self._atom_values) if atom in atoms]
                if not hit:
                    return None
                pairs.append(hit[0])
            body = f"begin_goal\n{len(pairs)}\n" + "".join(f"{i} {v}\n" for i, v in pairs) + "end_goal"
            tail = re.sub(r"begin_goal\n.*?end_goal", body, tail, count=1, flags=re.S)
        return self._head + "\n" + "\n".join(map(str, values)) + "\n" + tail

    # -- searching -------------------------------------------------------------

    def search(self, facts: Sequence[Any], config: str, cpu_limit: Optional[float] = None,
               goals: Optional[Sequence[Any]] = None) -> Search:
        """Plan from the state `facts` with a search configuration (an --alias name or a --search string)."""
        facts = list(facts)
        if goals is not None:
            text = self.sas_with(facts, goals)
            if text is None:
                return Search("error", None, None, 0.0, config, log="goals not in the grounded task")
            return self._run(text, config, cpu_limit)
        text = self.sas_with(facts)
        if text is None:                 # the grounded task cannot hold this state: ground again from it
            self.why_translated.append("state not representable")
            self.translate(facts)
            text = self.sas_with(facts)
            if text is None:
                raise BaselineError("the translated task cannot represent the state it was translated from")
        return self._run(text, config, cpu_limit)

    def _run(self, text: str, config: str, cpu_limit: Optional[float]) -> Search:
        self._searches += 1
        tag = f"s{self._searches}"
        sas = self.dir / f"{tag}.sas"
        sas.write_text(text)
        plan_file = self.dir / f"{tag}.plan"
        args = ["--plan-file", str(plan_file.name)]
        if cpu_limit is not None:
            args += ["--search-time-limit", f"{max(1, int(round(cpu_limit)))}s"]
        if config.startswith(("lama", "seq-")):
            args = ["--alias", config] + args + [sas.name]
        else:
            args += [sas.name, "--search", config]
        rc, out, cpu = run_fd(args, str(self.dir), None if cpu_limit is None else cpu_limit + CPU_MARGIN)
        plans = sorted(self.dir.glob(f"{tag}.plan*"), key=lambda p: (len(p.name), p.name))
        steps = _read_plan(plans[-1]) if plans else None
        for p in plans:
            p.unlink()
        sas.unlink()
        status = _status(rc, steps is not None)
        # The encoding's release steps (cost 0) are no hairry action: left out.
        plan = [a for a in map(self.export.action, steps) if a is not None] if steps is not None else None
        lb = _lower_bound(out) if "lmcut" in config or "astar" in config else None
        return Search(status, plan, steps, cpu, config, lb, out[-4000:])

    def replays(self, facts: Sequence[Any], plan: Sequence[Any], goals: Optional[Sequence[Any]] = None) -> bool:
        """True if `plan` executes from `facts` in hairry's simulator and ends with the goals holding."""
        world = World(list(facts))
        try:
            for a in plan:
                world.execute(a, self.operators, self.interp)
        except ActionRefused:
            return False
        return all(world.holds(g) for g in (self.goals if goals is None else goals))

    def plan_checked(self, facts: Sequence[Any], config: str, cpu_limit: Optional[float] = None,
                     reground_unsolvable: bool = True, goals: Optional[Sequence[Any]] = None) -> Search:
        """`search`, its plan replayed in the simulator; if it does not replay, ground again from `facts`.

        If the search from a patched state finds no plan, the task is grounded again from
        `facts` and searched again (unless `reground_unsolvable` is false: the caller has
        a reason to expect no plan, and something else to try first).  With `goals` (a
        part of the task's goals) nothing is grounded again: a plan that does not replay
        is dropped.
        """
        if goals is not None:
            r = self.search(facts, config, cpu_limit, goals=goals)
            if r.plan is not None and not self.replays(facts, r.plan, goals):
                r.plan, r.status = None, "error"
            return r
        r = self.search(facts, config, cpu_limit)
        if r.status == "unsolvable" and reground_unsolvable and frozenset(facts) != self._translated_from:
            # The task grounded from another state may lack what this one needs: ground it from this one.
            cpu = r.cpu
            self.why_translated.append(f"{config}: no plan from a patched state")
            self.translate(facts)
            r = self.search(facts, config, cpu_limit)
            r.cpu += cpu
        if r.plan is not None and not self.replays(facts, r.plan):
            cpu = r.cpu
            self.why_translated.append(f"{config}: plan from a patched state does not replay")
            self.translate(facts)
            r = self.search(facts, config, cpu_limit)
            r.cpu += cpu
            if r.plan is not None and not self.replays(facts, r.plan):
                raise BaselineError(f"Fast Downward's plan does not replay in the simulator: {r.steps}")
        return r


# ---------------------------------------------------------------------------
# What the robot knows, and sees
# ---------------------------------------------------------------------------


def _items(x: Any) -> List[Any]:
    out = []
    while type(x) is Cons:
        out.append(x.car)
        x = x.cdr
    return out


class FloorInfo:
    """The floor plan's doors, rooms and boxes, read from its facts."""

    def __init__(self, floor: Sequence[Any]) -> None:
        self.doors_of: Dict[Any, List[Any]] = {}
        self.doors: List[Any] = []
        self.boxes: List[Any] = []
        self.known_state: Dict[Any, Any] = {}
        self.rooms_of: Dict[Any, List[Any]] = {}     # door -> the two rooms it joins
        for f in floor:
            it = _items(f)
            if len(it) == 4 and it[0] == S_CONNECTS:
                lst = self.doors_of.setdefault(it[2], [])
                if it[1] not in lst:
                    lst.append(it[1])
                rooms = self.rooms_of.setdefault(it[1], [])
                if it[2] not in rooms:
                    rooms.append(it[2])
            elif len(it) == 3 and it[0] == S_TYPE and it[2] == S_DOOR:
                self.doors.append(it[1])
            elif len(it) == 3 and it[0] == S_TYPE and it[2] == S_OBJECT:
                self.boxes.append(it[1])
            elif len(it) == 3 and it[0] == S_STATE:
                self.known_state[it[1]] = it[2]


def free_space_belief(floor: Sequence[Any], goals: Sequence[Any] = ()) -> List[Any]:
    """What the robot believes at the start: the floor plan, every door of unknown state OPEN, no NEXTTO.

    Except a door that a goal wants OPEN: it is assumed CLOSED, so that the plan goes
    there (and looks) rather than take the goal as met on an assumption.
    """
    info = FloorInfo(floor)
    want_open = {_items(g)[1] for g in goals
                 if len(_items(g)) == 3 and _items(g)[0] == S_STATE and _items(g)[2] == S_OPEN}
    return list(floor) + [lisp_list(S_STATE, d, S_CLOSED if d in want_open else S_OPEN)
                          for d in info.doors if d not in info.known_state]


def robot_room(world: World) -> Any:
    for f in world.facts():
        it = _items(f)
        if len(it) == 3 and it[0] == S_INROOM and it[1] == ROBOT:
            return it[2]
    return None


def look(truth: World, belief: List[Any], room: Any, info: FloorInfo) -> Tuple[List[Any], int]:
    """The belief after looking around `room` in the true world, and how many facts it corrected."""
    doors = info.doors_of.get(room, [])
    boxes = [b for b in info.boxes if truth.holds(lisp_list(S_INROOM, b, room))]
    seen = set(doors) | set(boxes)

    def about(f: Any) -> bool:
        it = _items(f)
        if len(it) == 3 and it[0] == S_STATE and it[1] in doors:
            return True
        return len(it) == 3 and it[0] == S_NEXTTO and it[1] in boxes and it[2] in seen

    old = {f for f in belief if about(f)}
    new = set()
    for d in doors:
        new.add(lisp_list(S_STATE, d, S_OPEN if truth.holds(lisp_list(S_STATE, d, S_OPEN)) else S_CLOSED))
    for b in boxes:
        for x in seen:
            if x != b and truth.holds(lisp_list(S_NEXTTO, b, x)):
                new.add(lisp_list(S_NEXTTO, b, x))
    changed = len(old ^ new)
    if not changed:
        return belief, 0
    kept = [f for f in belief if f not in old]
    have = set(kept)
    return kept + [f for f in new if f not in have], changed


def door_goals(goals: Sequence[Any], state: Any) -> Dict[Any, Any]:
    """The goals (STATE door `state`), by door."""
    out = {}
    for g in goals:
        it = _items(g)
        if len(it) == 3 and it[0] == S_STATE and it[2] == state:
            out[it[1]] = g
    return out


def with_doors(belief: Sequence[Any], doors: Iterable[Any], state: Any) -> List[Any]:
    """The belief with each of `doors` in `state`."""
    doors = set(doors)
    kept = [f for f in belief if not (_items(f)[0] == S_STATE and _items(f)[1] in doors)]
    return kept + [lisp_list(S_STATE, d, state) for d in sorted(doors, key=str)]


def beliefs(belief: Sequence[Any], unknown: Iterable[Any], goals: Sequence[Any]) -> List[Tuple[str, List[Any]]]:
    """The beliefs consistent with what the robot has seen, in the order the replanner tries them.

    Only the doors in `unknown` (never seen) vary.  A door no goal names is best assumed OPEN
    (whatever a plan does with it closed it can do with it open, minus the opening); a door a
    goal wants OPEN likewise.  A door a goal wants CLOSED is not: closed, the goal holds; open,
    it can be passed.  So after the belief as it is: every unknown door OPEN; then every unknown
    door OPEN except those a goal wants CLOSED, which are CLOSED.
    """
    unknown = set(unknown)
    want_closed = set(door_goals(goals, S_CLOSED)) & unknown
    out = [("as believed", list(belief)),
           ("every unknown door open", with_doors(belief, unknown, S_OPEN)),
           ("goal doors to close assumed closed",
            with_doors(with_doors(belief, unknown - want_closed, S_OPEN), want_closed, S_CLOSED))]
    seen, kept = set(), []
    for why, b in out:
        key = frozenset(b)
        if key not in seen:
            seen.add(key)
            kept.append((why, b))
    return kept


def prune_closes(task: "Task", belief: Sequence[Any], plan: List[Any], keep: Iterable[Any],
                 goals: Optional[Sequence[Any]] = None) -> List[Any]:
    """The plan without the closing of doors not in `keep` (and their later re-opening), where it still works.

    A satisficing search's plans carry steps no goal needs; a needless CLOSE is the one that
    can do harm: from the room a door opens into, a closed door cannot be opened again, and a
    robot that assumed a way round can shut itself off from its goals."""
    keep = set(keep)
    i = 0
    while i < len(plan):
        it = _items(plan[i])
        if it and it[0] == S_CLOSE and it[1] not in keep:
            cut = [i]
            for j in range(i + 1, len(plan)):
                jt = _items(plan[j])
                if len(jt) == 2 and jt[1] == it[1] and jt[0] in (S_CLOSE, Symbol("OPEN")):
                    if jt[0] == Symbol("OPEN"):
                        cut.append(j)
                    break
            candidate = [a for k, a in enumerate(plan) if k not in cut]
            if task.replays(belief, candidate, goals):
                plan = candidate
                continue
        i += 1
    return plan


# ---------------------------------------------------------------------------
# The two baselines
# ---------------------------------------------------------------------------


@dataclass
class Optimum:
    """The omniscient planner's answer for the true world."""

    status: str                  # optimal | best-found | unsolvable | unknown
    length: Optional[int]        # the plan's length (optimal, or the best found)
    lower_bound: Optional[int]   # a proven lower bound on the optimum (= length when optimal)
    cpu: float                   # CPU seconds of its searches (the translation is counted in Task)
    plan: Optional[List[Any]] = None
    searches: List[Search] = field(default_factory=list)


def omniscient(task: Task, true_facts: Sequence[Any], optimal_limit: float = 30.0,
               anytime_limit: float = 30.0, first_limit: float = 600.0) -> Optimum:
    """The shortest plan in the true world, or the best found and a lower bound.

    First lama-first (is there a plan at all?  Its CPU time also measures what any
    search of this task spends reading and preparing it); then A* with LM-cut under
    `optimal_limit` CPU seconds on top of that; if A* does not finish, LAMA anytime
    under `anytime_limit` on top of it, and A*'s last completed f-layer is the bound.
    """
    first = task.plan_checked(true_facts, SATISFICING, first_limit)
    if first.plan is None:
        status = "unsolvable" if first.status == "unsolvable" else "unknown"
        return Optimum(status, None, None, first.cpu, None, [first])
    setup = first.cpu
    a = task.plan_checked(true_facts, OPTIMAL, optimal_limit + setup)
    if a.status == "solved":
        return Optimum("optimal", len(a.plan), len(a.plan), first.cpu + a.cpu, a.plan, [first, a])
    s = task.plan_checked(true_facts, ANYTIME, anytime_limit + setup)
    cpu = first.cpu + a.cpu + s.cpu
    best = min([p for p in (first.plan, s.plan) if p is not None], key=len)
    lb = a.lower_bound
    if lb is not None and lb >= len(best):
        return Optimum("optimal", len(best), len(best), cpu, best, [first, a, s])
    return Optimum("best-found", len(best), lb, cpu, best, [first, a, s])


@dataclass
class Replanning:
    """What the free-space replanner did."""

    actions: List[Any]
    replans: int                 # plans made after the first
    looks: int                   # facts corrected by looking
    cpu: float                   # CPU seconds of its searches (the translation is counted in Task)
    satisfied: bool
    why: str = ""                # why it stopped short, if it did
    searches: List[Search] = field(default_factory=list)
    # beliefs: plans made on a belief other than the one it held; deferred: door goals that
    # waited because closing was not yet safe; forced: closings done unsafe, nothing else left;
    # pruned: needless steps cut from plans; checks: searches that judged a closing safe or not
    # (in `cpu`, not in `replans`).
    stats: Dict[str, int] = field(default_factory=dict)
    trace: List[Dict[str, Any]] = field(default_factory=list)     # every search: belief, goals, status, CPU, limit


def free_space_replanner(task: Task, truth: World, config: str = SATISFICING,
                         cpu_limit: Optional[float] = 120.0, max_actions: int = 2000,
                         max_replans: int = 500, cpu_budget: Optional[float] = 7200.0) -> Replanning:
    """Plan on the free-space belief, execute in `truth`, look in each room entered, replan on contradiction.

    When the belief has no plan it tries the other beliefs consistent with what it has seen
    (`beliefs`).  A search out of `cpu_limit` goes on to the next belief; then the unmet goals
    are planned for one at a time; when every search for all the goals ran out, the limit is
    doubled.  It gives up only when no belief has a plan (every search proved none) or when its
    searches have spent `cpu_budget` CPU seconds, and `why` says which.  It keeps out of dead ends it can
    foresee: needless CLOSE steps are cut from each plan (`prune_closes`), and a door a goal
    wants closed is closed only when that is safe (`safe_close`); otherwise that goal waits
    while other goals are unmet.
    """
    info = FloorInfo(task.floor)
    belief = free_space_belief(task.floor, task.goals)
    start_belief = frozenset(free_space_belief(task.floor))   # what bench/run grounds the task from
    done: List[Any] = []
    searches: List[Search] = []
    looks = 0
    room = robot_room(truth)
    belief, n = look(truth, belief, room, info)
    looks += n
    seen = set(info.doors_of.get(room, [])) | set(info.known_state)
    goal_closed = door_goals(task.goals, S_CLOSED)
    deferred: List[Any] = []          # goals whose door it was not yet safe to close
    stats = {"beliefs": 0, "deferred": 0, "trips": 0, "forced": 0, "pruned": 0, "checks": 0,
             "serialized": 0, "parts": 0, "limit_doubled": 0}
    spent = [0.0]                     # CPU seconds of every search so far
    trace: List[Dict[str, Any]] = []  # each search: belief, goals asked for, status, CPU, limit
    target: List[Any] = list(task.goals)
    exploring = False                 # every goal left waits: looking before a closing

    limit = [cpu_limit]               # the search limit now: doubled when every search ran out of it
    serial = [False]                  # a search for all the goals ran out of its limit: goals one at a time
    stop: List[str] = []              # why planning gave up, once it has
    part = [False]                    # `target` is a part of the goals that plan() chose to plan for alone

    def search(b: Sequence[Any], goals: Optional[Sequence[Any]], why: str) -> Search:
        """One search from belief `b` for `goals` (None: all the task's), recorded in `trace`."""
        r = task.plan_checked(b, config, limit[0], reground_unsolvable=False, goals=goals)
        spent[0] += r.cpu
        trace.append({"belief": why, "goals": len(task.goals) if goals is None else len(goals),
                      "status": r.status, "cpu": round(r.cpu, 2), "limit": limit[0],
                      "length": None if r.plan is None else len(r.plan)})
        return r

    def over_budget() -> bool:
        if cpu_budget is not None and spent[0] >= cpu_budget:
            stop[:] = [f"its overall budget of {cpu_budget:g} CPU s spent ({spent[0]:.0f} CPU s of searches)"]
            return True
        return False

    def asks(tried: Sequence[Tuple[str, List[Any]]], sub: Optional[List[Any]]) -> Iterable[Tuple[int, Any, Any]]:
        """The searches of one round, in order: (belief index, goals, True if all of `target`)."""
        whole = [(k, sub, True) for k in range(len(tried))]
        parts = []
        for k, (_, b) in enumerate(tried):
            w = World(b)
            held = [g for g in target if w.holds(g)]
            parts += [(k, held + [g], False) for g in target if g not in held and len(held) + 1 < len(target)]
        # Serialized goals: each unmet goal with those the belief holds kept, a far smaller search than
        # all of them at once; tried first once a search for all of them has run out of its limit.
        return parts + whole if serial[0] else whole + parts

    def plan() -> Optional[List[Any]]:
        """A plan for `target` from the first belief consistent with what was seen that has one.

        If no belief has a plan for all of `target` within the search limit, the unmet goals are
        planned for one at a time; if every search for all of them ran out of the limit, the limit is
        doubled and all is tried again, until the overall budget is spent."""
        nonlocal belief
        sub = None if target == task.goals else list(target)
        tried = beliefs(belief, set(info.doors) - seen, task.goals)
        cpu_before = spent[0]
        stop.clear()
        last_whole = "error"
        r = Search("error", None, None, 0.0, config, log="no search made")
        found = None
        while found is None and not stop:
            out_of_limit = False
            for again in (False, True):
                if again:
                    # A task grounded again from a later state (a plan that did not replay) may lack atoms
                    # the free-space start reaches: ground from the start once more and try again.
                    if task._translated_from == start_belief:
                        break
                    task.why_translated.append("no belief has a plan on a task grounded from a later state")
                    task.translate(start_belief)
                whole_ran_out = False
                for k, goals, whole in asks(tried, sub):
                    if not whole and not (serial[0] or whole_ran_out):
                        break                # parts only after a search for all the goals ran out
                    if over_budget():
                        break
                    r = search(tried[k][1], goals, tried[k][0])
                    if r.plan is not None:
                        found = (k, goals)
                        break
                    if whole:
                        last_whole = r.status
                    if whole and r.status in ("timeout", "memout"):
                        whole_ran_out = out_of_limit = True
                        if not serial[0]:
                            serial[0] = True
                            stats["serialized"] += 1
                if found or stop or out_of_limit:
                    break
            if found is None and not stop:
                if not out_of_limit:
                    stop[:] = [f"no plan from any belief consistent with what it has seen ({last_whole})"]
                elif limit[0] is None:
                    stop[:] = [f"a search without a limit ended {r.status}"]
                else:
                    limit[0] *= 2            # every search for all the goals ran out: allow them more
                    stats["limit_doubled"] += 1
        r.cpu = spent[0] - cpu_before
        searches.append(r)
        if found is None:
            return None
        k, goals = found
        if k:
            stats["beliefs"] += 1
        belief = tried[k][1]
        if goals is not None and len(goals) < len(target):
            target[:] = goals                # a part of the goals: the plan is checked against that part
            part[0] = True
            stats["parts"] += 1
        keep = [d for d, g in goal_closed.items() if g in target]
        sub = None if target == task.goals else target
        pruned = prune_closes(task, belief, list(r.plan), keep, sub)
        stats["pruned"] += len(r.plan) - len(pruned)
        return pruned

    verdicts: Dict[Any, bool] = {}

    def safe_close(action: Any) -> bool:
        """True if, after closing the door, the goals have a plan from the belief with every unseen door closed.

        Doors are the only dead ends of the domain: from the room a door opens into, a closed
        door cannot be opened again, and the free-space belief always sees a way round."""
        key = (frozenset(belief), action)
        if key in verdicts:
            return verdicts[key]
        b = World(belief)
        b.execute(action, task.operators, task.interp)
        pessimistic = with_doors(b.facts(), set(info.doors) - seen, S_CLOSED)
        # No grounding again from this state: a task grounded from it would lack what the others need.
        r = search(pessimistic, None, "every unseen door closed")
        searches.append(r)
        stats["checks"] += 1
        ok = r.plan is not None
        verdicts[key] = ok
        return ok

    def trip(plan_rest: Sequence[Any]) -> List[Any]:
        """Rooms to go and look from: where `plan_rest` first goes through a door the robot has not
        seen, then the rooms of the unseen doors that goals name (goals it takes as met on an assumption)."""
        rooms: List[Any] = []
        w = World(belief)
        for a in plan_rest:
            it = _items(a)
            if it[0] in (S_GOTHRUDR, S_PUSHTHRUDR) and it[-2] not in seen:
                rooms.append(robot_room(w))
                break
            try:
                w.execute(a, task.operators, task.interp)
            except ActionRefused:
                break
        for state in (S_OPEN, S_CLOSED):
            for d in door_goals(task.goals, state):
                if d not in seen:
                    rooms += info.rooms_of.get(d, [])
        return rooms

    def look_trip(plan_rest: Sequence[Any]) -> Optional[List[Any]]:
        """A plan to the first of `trip(plan_rest)`'s rooms (of its first four) that has one, or None."""
        for room in trip(plan_rest)[:4]:
            target[:] = [lisp_list(S_INROOM, ROBOT, room)]
            trip_plan = plan()
            if trip_plan:
                stats["trips"] += 1
                return trip_plan
        return None

    def result(ok: bool, why: str = "") -> Replanning:
        return Replanning(done, max(0, len(searches) - stats["checks"] - 1), looks, sum(s.cpu for s in searches), ok, why,
                          searches, dict(stats), trace)

    def met(goals: Sequence[Any]) -> bool:
        return all(truth.holds(g) for g in goals)

    def replan() -> Optional[List[Any]]:
        target[:] = [g for g in task.goals if g not in deferred] or list(task.goals)
        part[0] = False
        return plan()

    if met(task.goals):
        return result(True)
    rest = plan()
    while True:
        if rest is None:
            if deferred:                     # no plan for the goals that did not wait: plan for all
                deferred.clear()
                rest = replan()
                continue
            return result(False, stop[0] if stop else "no plan")
        if not rest:
            if met(task.goals):
                return result(True)
            if len(searches) > max_replans:
                return result(False, "too many replans")
            if met(target):
                deferred.clear()
            elif all(World(belief).holds(g) for g in target):
                # The belief holds goals the world does not: doors a goal names, assumed as the goal
                # wants them and not seen.  Planning again would give the same empty plan: go and see.
                rest = look_trip([])
                if rest:
                    continue
            rest = replan()
            continue
        action = rest[0]
        it = _items(action)
        if it[0] == S_CLOSE and it[1] in goal_closed and goal_closed[it[1]] in target:
            others = [g for g in task.goals if g is not goal_closed[it[1]] and not World(belief).holds(g)]
            if others and not safe_close(action):
                if len(searches) > max_replans:
                    return result(False, "too many replans")
                if not exploring and any(g not in deferred for g in others):
                    deferred.append(goal_closed[it[1]])      # do the other goals first
                    stats["deferred"] += 1
                    rest = replan()
                    continue
                # (A target made smaller by goals that wait; a part of the goals planned for alone is
                # as small as it gets, and planning again would give the same part.)
                if not exploring or (len(target) < len(task.goals) and not part[0]):
                    # Every goal left waits: plan for them all, and look before closing.
                    exploring = True
                    deferred.clear()
                    rest = replan()
                    continue
                # Go and see a door the rest of the plan passes on an assumption, or a door a goal
                # names that it has not seen, and plan again; with none left, close it anyway.
                trip_plan = look_trip(rest)
                if trip_plan:
                    rest = trip_plan
                    continue
                target[:] = list(task.goals)
                stats["forced"] += 1
            exploring = False
        rest.pop(0)
        try:
            truth.execute(action, task.operators, task.interp)
        except ActionRefused:
            # Cannot happen while the robot sees its own room; replan from what it believes.
            if len(searches) > max_replans:
                return result(False, "too many replans")
            rest = replan()
            continue
        done.append(action)
        b = World(belief)
        b.execute(action, task.operators, task.interp)
        belief = b.facts()
        if len(done) >= max_actions:
            return result(met(task.goals), "action limit")
        here = robot_room(truth)
        if here != room:
            room = here
            seen.update(info.doors_of.get(room, []))
            belief, n = look(truth, belief, room, info)
            looks += n
            if n and not task.replays(belief, rest, target):
                if len(searches) > max_replans:
                    return result(False, "too many replans")
                rest = replan()
