"""The worlds bench/run measures: the thesis's Examples I and II, and seeded generated floor plans.

A generated world is `domains.floorgen.generate(seed, rooms, boxes, layout)` with
`plan.goals(k)` (the thesis's three goal families: INROOM of a box, NEXTTO of two
boxes, STATE of a door), written to floor.lisp and world.lisp.  The same Spec always
gives the same files.  Whether its goals can be met in the true world is decided in
the run by the omniscient planner (bench/baselines.py): a world it proves
unsolvable, or cannot solve within its limits, is skipped and listed as skipped;
so is a world whose goals already hold.

The seeds of the suites below were picked by `bench/run --select` (which draws
seeds in order for each size and goal count and keeps the first ones that the
omniscient planner solves), so that the suites hold solvable worlds; the run checks
them again.  Random sets of many goals are rarely solvable together; the ten-goal
world's goals were grown by `bench/run --select ... --grow`: drawn in plan.goals'
order and each kept only if the omniscient planner still solves the set.
"""

import os
import re
from dataclasses import dataclass
from typing import List, Optional, Tuple

from domains.floorgen import generate
from interpreter.lisp.paths import repo_root
from interpreter.cli.solve import example_spec

DOMAIN = os.path.join(repo_root(), "domains", "boxes-and-rooms.lisp")
THESIS_FLOOR = os.path.join(repo_root(), "domains", "thesis-floor-plan.lisp")

# The thesis's run (chapter 9): actions executed and seconds of the PDP-10 run.
THESIS = {"1": (42, 775.8), "2": (40, 726.2)}

BOXES = 6          # boxes in every generated world (the thesis's floor has 8 in 14 rooms)


@dataclass(frozen=True)
class Spec:
    """One benchmark world: a thesis example, or a generated floor plan and k goals."""

    rooms: int
    goals: int = 0
    seed: int = 0
    layout: str = "grid"
    boxes: int = BOXES
    p_open: float = 0.5                # the chance that a door is open in the true world
    example: Optional[str] = None      # "1" or "2" for the thesis's examples
    chosen: Tuple[str, ...] = ()       # goals picked by `bench/run --select --grow` (else plan.goals(goals))

    @property
    def name(self) -> str:
        if self.example:
            return f"Example {'I' * int(self.example)}"
        po = "" if self.p_open == 0.5 else f" p{self.p_open:g}"
        return f"{self.layout} r{self.rooms} s{self.seed} g{self.goals}{po}"

    def build(self, directory: str) -> Tuple[List[str], str, List[str]]:
        """(domain files, world file, goal texts), writing a generated world's files into `directory`."""
        if self.example:
            goals, world = example_spec(self.example)
            return [DOMAIN, THESIS_FLOOR], world, goals
        plan = generate(self.seed, rooms=self.rooms, boxes=self.boxes, layout=self.layout, p_open=self.p_open)
        floor, world = plan.write(directory)
        return [DOMAIN, floor], world, list(self.chosen) if self.chosen else plan.goals(self.goals)


EXAMPLES = [Spec(14, 5, example="1"), Spec(14, 5, example="2")]


def _g(rooms: int, goals: int, seed: int, layout: str = "grid") -> Spec:
    return Spec(rooms, goals, seed, layout)


# Quick: under 2 minutes on the 2-core machine.
QUICK: List[Spec] = EXAMPLES + [
    _g(14, 1, 1), _g(14, 3, 4), _g(25, 5, 1, "graph"), _g(50, 3, 1),
]

# Ten goals on a 14-room graph, picked by `bench/run --select 14:10:graph:0.8 --grow --select-limit 10`.
TEN = ("(NEXTTO BOX3 BOX1)", "(NEXTTO BOX5 BOX1)", "(NEXTTO BOX4 BOX3)", "(NEXTTO BOX6 BOX3)", "(STATE D1-2 OPEN)",
       "(INROOM BOX3 R14)", "(INROOM BOX1 R14)", "(STATE D1-3 CLOSED)", "(STATE D1-5 CLOSED)", "(STATE D1-12 CLOSED)")

# Goals grown by `bench/run --select ROOMS:20 --grow --tries 1 --select-limit S` (plan.goals(60)'s
# mix, then 60 door goals, each kept if lama-first still solves the set from the true world; the
# run checks the set again).  A prefix of a solvable set is solvable: the suite takes prefixes.
# 200 rooms (S = 20): 9 of the 120 candidates kept -- the rest unsolvable with the others, or
# lama-first out of its 20 s on this loaded machine (plans of 330-350 steps).
GRID200 = ("(INROOM BOX4 R144)", "(NEXTTO BOX6 BOX5)", "(STATE D178-192 CLOSED)", "(INROOM BOX6 R193)",
           "(NEXTTO BOX6 BOX2)", "(STATE D43-44 CLOSED)", "(STATE D162-163 CLOSED)", "(STATE D71-85 OPEN)",
           "(STATE D166-167 CLOSED)")
# 50 rooms (S = 10): 16 kept.
GRID50 = ("(NEXTTO BOX3 BOX1)", "(NEXTTO BOX1 BOX2)", "(NEXTTO BOX6 BOX3)", "(INROOM BOX3 R23)",
          "(STATE D32-39 CLOSED)", "(STATE D23-30 OPEN)", "(STATE D43-50 CLOSED)", "(STATE D22-23 CLOSED)",
          "(STATE D30-31 OPEN)", "(STATE D37-44 CLOSED)", "(STATE D46-47 CLOSED)", "(STATE D8-15 OPEN)",
          "(STATE D17-24 CLOSED)", "(STATE D31-32 OPEN)", "(STATE D45-46 CLOSED)", "(STATE D16-17 CLOSED)")

# 70 rooms (`--select 70:20 --grow --tries 1 --select-limit 10`): 20 kept of the first 55 candidates tried.
GRID70 = ("(STATE D57-65 CLOSED)", "(STATE D34-35 CLOSED)", "(STATE D25-33 CLOSED)", "(STATE D49-57 CLOSED)",
          "(STATE D57-58 OPEN)", "(STATE D9-17 OPEN)", "(STATE D68-69 OPEN)", "(STATE D60-61 CLOSED)",
          "(STATE D69-70 CLOSED)", "(NEXTTO BOX5 BOX4)", "(STATE D46-47 OPEN)", "(STATE D45-53 OPEN)",
          "(STATE D59-67 OPEN)", "(STATE D65-66 CLOSED)", "(STATE D58-66 CLOSED)", "(STATE D1-9 CLOSED)",
          "(STATE D59-60 CLOSED)", "(STATE D43-44 CLOSED)", "(STATE D54-55 CLOSED)", "(STATE D58-59 OPEN)")


def _chosen(rooms: int, seed: int, layout: str, goals: Tuple[str, ...], p_open: float = 0.5) -> Spec:
    return Spec(rooms, len(goals), seed, layout, p_open=p_open, chosen=goals)


# Full: under 30 minutes.  Sizes 14 to 200 rooms, 1 to 20 goals.
FULL: List[Spec] = EXAMPLES + [
    _g(14, 1, 1), _g(14, 3, 4), Spec(14, 10, 1, "graph", p_open=0.8, chosen=TEN),
    _g(25, 5, 1, "graph"), _g(50, 3, 1), _chosen(50, 1, "grid", GRID50),
    _chosen(70, 1, "grid", GRID70), _g(100, 3, 1),
    _chosen(200, 1, "grid", GRID200[:3]), _chosen(200, 1, "grid", GRID200),
]


# XL: 500 rooms, 10 goals grown by `bench/run --select 500:10 --grow --first-seed 3 --tries 1
# --select-limit 30` (10 kept of the first 35 candidates).  Seeds 1 and 2 leave the robot 56 and
# 28 of the 500 rooms it can reach at all (doors closed against it) with one box; seed 3, 185
# rooms and two boxes, so most candidates are unsolvable there too.  `bench/run --xl`.
GRID500 = ("(STATE D444-466 OPEN)", "(STATE D320-321 CLOSED)", "(STATE D453-475 OPEN)", "(STATE D297-319 CLOSED)",
           "(STATE D450-472 CLOSED)", "(INROOM BOX3 R446)", "(STATE D249-271 CLOSED)", "(STATE D445-467 OPEN)",
           "(STATE D292-293 OPEN)", "(STATE D476-477 OPEN)")
# 1000 rooms, 10 goals grown by `bench/run --select 1000:10 --grow --first-seed 2 --tries 1
# --select-limit 30` (10 kept of the first 21 candidates within the robot's reach, 2 of them out of
# lama-first's 30 s; 44 of the 65 drawn were out of its reach).  Seed 2 leaves the robot 471 of the
# 1000 rooms and two boxes (seed 1: 20 rooms and no box).
GRID1000 = ("(STATE D346-378 CLOSED)", "(STATE D569-601 OPEN)", "(INROOM BOX5 R407)", "(NEXTTO BOX4 BOX5)",
            "(STATE D232-264 CLOSED)", "(STATE D821-822 OPEN)", "(STATE D376-408 OPEN)", "(STATE D457-458 CLOSED)",
            "(STATE D439-440 CLOSED)", "(STATE D555-556 CLOSED)")
XL: List[Spec] = [_chosen(500, 3, "grid", GRID500), _chosen(1000, 2, "grid", GRID1000)]


def matching(specs: List[Spec], only: Optional[List[str]]) -> List[Spec]:
    """The specs whose name contains one of `only` as whole words ("Example I" is not "Example II"); all without `only`."""
    if not only:
        return list(specs)
    pats = [re.compile(r"(?<!\S)" + re.escape(o.strip()) + r"(?!\S)") for o in only]
    return [s for s in specs if any(p.search(s.name) for p in pats)]
