"""Random floor plans for the boxes-and-rooms domain, seeded and reproducible.

`generate(seed, rooms=N, boxes=K)` lays out N rooms in a grid (some doors left out,
the rooms kept connected) or as a random connected graph, turns each door to open
into one of its two rooms, and puts the boxes and HAIRRY-REASONER in rooms.  It
also draws the true world the robot does not know: which doors are open, which
boxes stand next to a door of their room, and (with `p_unplaced`) the rooms of the
boxes the floor plan leaves out, which the robot must search for.  The same seed and options always give
the same plan (one `random.Random(seed)`); generation is linear in the number of
rooms and doors, for benchmarks of a few hundred rooms.

    plan = generate(7, rooms=6, boxes=2)
    plan.floor_text()   # a domain file, like domains/small-floor-plan.lisp
    plan.world_text()   # a world file, like domains/worlds/example-1.lisp
    plan.goals(2)       # e.g. ['(INROOM BOX1 R4)', '(STATE D2-5 CLOSED)']

Names follow the thesis: rooms R1.., doors D<a>-<b> after the rooms they join
(a < b), boxes BOX1...  From the command line,

    python -m domains.floorgen 7 --rooms 6 --boxes 2 --goals 2 --out /tmp/plan7

writes floor.lisp and world.lisp there and prints the `hairry solve` command.
"""

import argparse
import os
import random
import sys
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

from interpreter.lisp.paths import repo_root

ROBOT = "HAIRRY-REASONER"
LAYOUTS = ("grid", "graph")


@dataclass(frozen=True)
class Door:
    """A door: its name, the two rooms it joins (by number, a < b), and the room it opens into."""

    name: str
    a: str
    b: str
    opens_into: str

    def rooms(self) -> Tuple[str, str]:
        """The two rooms the door joins."""
        return self.a, self.b

    def other(self, room: str) -> str:
        """The room on the other side of the door from `room`."""
        return self.b if room == self.a else self.a


@dataclass
class FloorPlan:
    """A generated floor plan and the true world on top of it."""

    seed: int
    options: Dict[str, object]
    rooms: List[str]
    doors: List[Door]
    boxes: List[str]
    robot_room: str
    box_rooms: Dict[str, str]
    open_doors: List[str]                 # the doors open in the true world; the rest are closed
    box_nextto: Dict[str, str]            # box -> the door of its room it stands next to
    unplaced: List[str] = field(default_factory=list)   # the boxes whose room the floor plan leaves out
    _doors_of: Dict[str, List[Door]] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        for d in self.doors:
            for r in d.rooms():
                self._doors_of.setdefault(r, []).append(d)

    # -- looking -------------------------------------------------------------

    def doors_of(self, room: str) -> List[Door]:
        """The doors of `room`, in the order they were made."""
        return list(self._doors_of.get(room, ()))

    def door(self, name: str) -> Door:
        """The door called `name`."""
        for d in self.doors:
            if d.name == name:
                return d
        raise KeyError(name)

    def describe(self) -> str:
        """How to make this plan again: the generate() call."""
        opts = ", ".join(f"{k}={v!r}" for k, v in self.options.items())
        return f"generate({self.seed}, {opts})"

    # -- the files -----------------------------------------------------------

    def floor_text(self, lib: Optional[str] = None) -> str:
        """The floor plan as a domain file, in the format of domains/small-floor-plan.lisp.

        It LOADs lib/facts.lisp by its absolute path (`lib`, default the repository's),
        so that the file works wherever it is written.
        """
        lib = lib or os.path.join(repo_root(), "lib", "facts.lisp")
        out = [
            f";;; A generated floor plan: domains.floorgen.{self.describe()}.",
            f";;; {len(self.rooms)} rooms, {len(self.doors)} doors, {len(self.boxes)} boxes; "
            f"{ROBOT} starts in {self.robot_room}.",
            ";;; Door states and NEXTTO facts are not given: the world file holds them.",
        ] + ([f";;; Left out, for the robot to look for: the rooms of {', '.join(self.unplaced)}."]
             if self.unplaced else []) + [

            "",
            f"(LOAD {_lisp_string(lib)})",
            "",
            ";; The rooms.",
            _add_facts(f"(TYPE {r} ROOM)" for r in self.rooms),
            "",
            ";; The doors, named after the rooms they join.",
            _add_facts(f"(TYPE {d.name} DOOR)" for d in self.doors),
            "",
            ";; The boxes: every box is an OBJECT and PUSHABLE.",
            _add_facts([f"(TYPE {b} OBJECT)" for b in self.boxes] + [f"(PUSHABLE {b})" for b in self.boxes]),
            "",
            ";; Each door joins two rooms; CONNECTS is stated in both directions.",
            _add_facts(f"(CONNECTS {d.name} {d.a} {d.b}) (CONNECTS {d.name} {d.b} {d.a})" for d in self.doors),
            "",
            ";; The room each door opens into: it opens from the other room and closes from this one.",
            _add_facts(f"(OPEN-INTO {d.name} {d.opens_into})" for d in self.doors),
            "",
            ";; Where the robot and the boxes start.",
            _add_facts([f"(INROOM {ROBOT} {self.robot_room})"]
                       + [f"(INROOM {b} {self.box_rooms[b]})" for b in self.boxes if b not in self.unplaced]),
        ]
        return "\n".join(out) + "\n"

    def world_text(self) -> str:
        """The true world as a world file: the open doors and the boxes next to doors."""
        out = [
            f";;; The true world of domains.floorgen.{self.describe()}.",
            ";;; A door whose STATE is not listed is CLOSED; a NEXTTO not listed is false.",
            "",
        ]
        out += [f"(STATE {d} OPEN)" for d in self.open_doors]
        out += [f"(NEXTTO {b} {self.box_nextto[b]})" for b in self.boxes if b in self.box_nextto]
        out += [f"(INROOM {b} {self.box_rooms[b]})" for b in self.unplaced]
        return "\n".join(out) + "\n"

    def write(self, directory: str) -> Tuple[str, str]:
        """Write floor.lisp and world.lisp into `directory`; return their paths."""
        os.makedirs(directory, exist_ok=True)
        floor, world = os.path.join(directory, "floor.lisp"), os.path.join(directory, "world.lisp")
        with open(floor, "w", encoding="utf-8") as f:
            f.write(self.floor_text())
        with open(world, "w", encoding="utf-8") as f:
            f.write(self.world_text())
        return floor, world

    # -- goals ---------------------------------------------------------------

    def goals(self, k: int, seed: Optional[object] = None,
              families: Sequence[str] = ("INROOM", "NEXTTO", "STATE")) -> List[str]:
        """k random main goals from the thesis's families, as text: (INROOM box room),
        (NEXTTO box box), (STATE door OPEN|CLOSED).

        Deterministic per plan seed and k (or per `seed`).  The goals are distinct and
        never plainly contradict each other (one INROOM a box, one STATE a door), but
        they may well be impossible in the true world.
        """
        rng = random.Random(f"floorgen-goals:{self.seed if seed is None else seed}:{k}")
        fams = [f for f in families if f != "NEXTTO" or len(self.boxes) >= 2]
        if not fams or k <= 0:
            return []
        out: List[str] = []
        placed, set_doors, pairs = set(), set(), set()
        # Enough tries to find k goals in any plan with a box or a door; a tiny plan may give fewer.
        for _ in range(50 * k):
            if len(out) == k:
                break
            fam = rng.choice(fams)
            if fam == "INROOM" and self.boxes:
                box = rng.choice(self.boxes)
                if box not in placed:
                    placed.add(box)
                    out.append(f"(INROOM {box} {rng.choice(self.rooms)})")
            elif fam == "NEXTTO":
                x, y = rng.sample(self.boxes, 2)
                if frozenset((x, y)) not in pairs:
                    pairs.add(frozenset((x, y)))
                    out.append(f"(NEXTTO {x} {y})")
            elif fam == "STATE" and self.doors:
                door = rng.choice(self.doors).name
                if door not in set_doors:
                    set_doors.add(door)
                    out.append(f"(STATE {door} {rng.choice(('OPEN', 'CLOSED'))})")
        return out


# ---------------------------------------------------------------------------
# Generation
# ---------------------------------------------------------------------------


def generate(seed: int, rooms: int = 6, boxes: int = 2, layout: str = "grid", cols: Optional[int] = None,
             extra_doors: float = 0.3, p_open: float = 0.5, p_nextto: float = 0.3,
             p_unplaced: float = 0.0) -> FloorPlan:
    """A random floor plan with its true world, the same for the same arguments.

    rooms        how many rooms (at least 1)
    boxes        how many boxes (at least 0)
    layout       "grid": rooms in rows of `cols` (default about sqrt(rooms)), each
                 joined to a neighbour by a door; a random spanning tree of the grid's
                 doors is kept and each other door with probability `extra_doors`.
                 "graph": a random tree (each room joined to an earlier one) plus
                 about extra_doors * rooms further doors between random rooms.
    p_open       the chance that a door is open in the true world
    p_nextto     the chance that a box stands next to one of its room's doors
    p_unplaced   the chance that a box's room is left out of the floor plan (the world
                 file gives it); at 0 the plan is the same as without the option
    """
    if rooms < 1:
        raise ValueError("a floor plan needs at least one room")
    if boxes < 0:
        raise ValueError("the number of boxes cannot be negative")
    if layout not in LAYOUTS:
        raise ValueError(f"layout must be one of {', '.join(LAYOUTS)}, not {layout!r}")
    rng = random.Random(seed)
    names = [f"R{i}" for i in range(1, rooms + 1)]
    if layout == "grid":
        pairs = _grid_pairs(rng, rooms, cols or max(1, int(round(rooms ** 0.5))), extra_doors)
    else:
        pairs = _graph_pairs(rng, rooms, extra_doors)
    doors = []
    for i, j in pairs:                               # room numbers, i < j
        a, b = names[i - 1], names[j - 1]
        doors.append(Door(f"D{i}-{j}", a, b, rng.choice((a, b))))
    box_names = [f"BOX{i}" for i in range(1, boxes + 1)]
    robot_room = rng.choice(names)
    box_rooms = {b: rng.choice(names) for b in box_names}
    open_doors = [d.name for d in doors if rng.random() < p_open]
    plan = FloorPlan(seed, {"rooms": rooms, "boxes": boxes, "layout": layout, "cols": cols,
                            "extra_doors": extra_doors, "p_open": p_open, "p_nextto": p_nextto},
                     names, doors, box_names, robot_room, box_rooms, open_doors, {})
    for b in box_names:
        here = plan.doors_of(box_rooms[b])
        if here and rng.random() < p_nextto:
            plan.box_nextto[b] = rng.choice(here).name
    if p_unplaced > 0:
        # Drawn last, so that the rest of the plan is the one the seed gives without them.
        plan.options["p_unplaced"] = p_unplaced
        plan.unplaced = [b for b in box_names if rng.random() < p_unplaced]
    return plan


def _grid_pairs(rng: random.Random, n: int, cols: int, extra: float) -> List[Tuple[int, int]]:
    """The doors of a grid of n rooms in rows of `cols`: a random spanning tree plus some others."""
    # Room k (1-based) sits at row (k-1) // cols, column (k-1) % cols; a short last row is
    # left-aligned, so every room has a neighbour above or to the left.
    candidates = []
    for k in range(1, n + 1):
        if (k - 1) % cols != cols - 1 and k + 1 <= n:
            candidates.append((k, k + 1))
        if k + cols <= n:
            candidates.append((k, k + cols))
    rng.shuffle(candidates)
    parent = list(range(n + 1))

    def find(x: int) -> int:
        """The representative of x's set (union-find with path halving)."""
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    kept = []
    for i, j in candidates:
        ri, rj = find(i), find(j)
        if ri != rj:
            parent[ri] = rj
            kept.append((i, j))
        elif rng.random() < extra:
            kept.append((i, j))
    return sorted(kept)


def _graph_pairs(rng: random.Random, n: int, extra: float) -> List[Tuple[int, int]]:
    """The doors of a random connected graph on n rooms: a random tree plus about extra * n others."""
    kept = set()
    for j in range(2, n + 1):
        kept.add((rng.randint(1, j - 1), j))
    possible = n * (n - 1) // 2
    want = min(possible, len(kept) + int(round(extra * n)))
    tries = 0
    while len(kept) < want and tries < 20 * n:
        tries += 1
        i, j = rng.randint(1, n), rng.randint(1, n)
        if i != j:
            kept.add((min(i, j), max(i, j)))
    return sorted(kept)


# ---------------------------------------------------------------------------
# Lisp text
# ---------------------------------------------------------------------------


def _lisp_string(text: str) -> str:
    """`text` as a Lisp string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _add_facts(facts) -> str:
    """One (ADD-FACTS INITIAL '(...)) form, a line per fact (or per given group of facts)."""
    facts = list(facts)
    if not facts:
        return ";; (none)"
    head = "(ADD-FACTS INITIAL '("
    pad = " " * len(head)
    lines = [head + facts[0]] + [pad + f for f in facts[1:]]
    return "\n".join(lines) + "))"


# ---------------------------------------------------------------------------
# Command line
# ---------------------------------------------------------------------------


def main(argv: Optional[List[str]] = None) -> int:
    """Write a generated plan's floor.lisp and world.lisp, and print the goals and a solve command."""
    p = argparse.ArgumentParser(prog="python -m domains.floorgen", description=__doc__.split("\n\n")[0])
    p.add_argument("seed", type=int)
    p.add_argument("--rooms", type=int, default=6)
    p.add_argument("--boxes", type=int, default=2)
    p.add_argument("--layout", choices=LAYOUTS, default="grid")
    p.add_argument("--cols", type=int, default=None)
    p.add_argument("--extra-doors", type=float, default=0.3)
    p.add_argument("--p-open", type=float, default=0.5)
    p.add_argument("--p-nextto", type=float, default=0.3)
    p.add_argument("--p-unplaced", type=float, default=0.0,
                   help="the chance that a box's room is left out of the floor plan")
    p.add_argument("--goals", type=int, default=2, metavar="K", help="how many random goals to print")
    p.add_argument("--out", metavar="DIR", help="write floor.lisp and world.lisp here (default: print them)")
    args = p.parse_args(argv)
    plan = generate(args.seed, rooms=args.rooms, boxes=args.boxes, layout=args.layout, cols=args.cols,
                    extra_doors=args.extra_doors, p_open=args.p_open, p_nextto=args.p_nextto,
                    p_unplaced=args.p_unplaced)
    goals = plan.goals(args.goals)
    if args.out:
        floor, world = plan.write(args.out)
        domain = os.path.join(repo_root(), "domains", "boxes-and-rooms.lisp")
        quoted = " ".join(f"'{g}'" for g in goals)
        print(f"hairry solve {quoted} --domain {domain} --domain {floor} --world {world}")
    else:
        sys.stdout.write(plan.floor_text() + "\n" + plan.world_text() + "\n;; goals: " + " ".join(goals) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
