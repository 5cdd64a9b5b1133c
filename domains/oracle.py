"""The oracle of the random runs: can a generated plan's goals be met in its true world?

`Oracle(plan, goals).decide()` answers by a breadth-first search over the true world
of a domains.floorgen plan (every box's room known, whether or not the floor plan
gives it), within a node limit: True, False, or None when the limit is reached.
tests/test_random_runs.py checks its reductions against a plain search, and
bench/bench_unknown_places.py measures runs against it.
"""

from collections import deque
from typing import Dict, FrozenSet, List, Optional, Tuple

from domains.floorgen import FloorPlan
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all

# A breadth-first search over abstract states (robot's room, each box's room, the
# NEXTTO pairs of boxes, the open doors) with the domain's actions: go through an
# open door; open a closed door from the room it does not open into; close an open
# door from the room it opens into; push a box through an open door (the robot goes
# along); push one box next to another in the robot's room.  The robot's own NEXTTO
# and the boxes' NEXTTO doors are left out: GOTOB, GOTOD and PUSHD can always make them
# in the room, and they matter to no goal.  PUSHB X Y deletes every NEXTTO of X and adds
# X-Y both ways (Appendix II), so the pairs are unordered.  Three reductions keep the
# search small and exact:
#   * a door no goal wants CLOSED is never closed (an open door only adds moves);
#   * such doors are opened as soon as the robot can reach them (walking there and back
#     costs nothing, and opening only adds moves), so a state is "saturated";
#   * the robot stands for its whole component of rooms joined by open doors (it can
#     walk anywhere in it and back), named by its least room.


class Oracle:
    """Decides whether the goals can all hold at once in the true world, within a node limit."""

    def __init__(self, plan: FloorPlan, goals: List[str], limit: int = 200_000) -> None:
        self.plan, self.limit = plan, limit
        self.rooms = {r: i for i, r in enumerate(plan.rooms)}
        self.boxes = {b: i for i, b in enumerate(plan.boxes)}
        self.doors = plan.doors
        self.door_index = {d.name: i for i, d in enumerate(self.doors)}
        # per room: (door index, other room, opens into other room?)
        self.adj: List[List[Tuple[int, int, bool]]] = [[] for _ in plan.rooms]
        for i, d in enumerate(self.doors):
            a, b = self.rooms[d.a], self.rooms[d.b]
            into = self.rooms[d.opens_into]
            self.adj[a].append((i, b, into == b))
            self.adj[b].append((i, a, into == a))
        self.inroom: Dict[int, int] = {}
        self.pairs: List[FrozenSet[int]] = []
        self.want_open, self.want_closed = set(), set()
        for g in goals:
            items = to_string(read_all(g)[0])[1:-1].split()
            if items[0] == "INROOM":
                self.inroom[self.boxes[items[1]]] = self.rooms[items[2]]
            elif items[0] == "NEXTTO":
                self.pairs.append(frozenset((self.boxes[items[1]], self.boxes[items[2]])))
            elif items[0] == "STATE":
                (self.want_open if items[2] == "OPEN" else self.want_closed).add(self.door_index[items[1]])
            else:
                raise ValueError(f"the oracle knows no goal {g}")

    def component(self, room: int, open_: FrozenSet[int]) -> List[int]:
        """The rooms reachable from `room` through open doors."""
        seen, todo = {room}, [room]
        while todo:
            r = todo.pop()
            for d, other, _ in self.adj[r]:
                if d in open_ and other not in seen:
                    seen.add(other)
                    todo.append(other)
        return sorted(seen)

    def saturate(self, room: int, open_: FrozenSet[int]) -> Tuple[int, FrozenSet[int], List[int]]:
        """Open every door the robot can reach and open, except those wanted CLOSED; (rep, open, comp)."""
        open_ = set(open_)
        while True:
            comp = self.component(room, frozenset(open_))
            new = [d for r in comp for d, _, into_other in self.adj[r]
                   if into_other and d not in open_ and d not in self.want_closed]
            if not new:
                return comp[0], frozenset(open_), comp
            open_.update(new)

    def within_reach(self) -> bool:
        """False when some goal needs a room the robot can never enter; True says only that none does.

        A necessary condition, cheap on any floor plan: the rooms the robot can ever
        enter are its component with every door it can reach opened (closing only cuts
        it off, and only the robot moves boxes).  A box to be moved must stand there and
        go to a room there; a door is opened from the room it does not open into and
        closed from the one it does, one of which must be there unless the door is
        already as wanted.
        """
        plan = self.plan
        open0 = frozenset(self.door_index[d] for d in plan.open_doors)
        saved, self.want_closed = self.want_closed, set()
        try:
            _, _, comp = self.saturate(self.rooms[plan.robot_room], open0)
        finally:
            self.want_closed = saved
        reach = set(comp)
        where = [self.rooms[plan.box_rooms[b]] for b in plan.boxes]
        for b, r in self.inroom.items():
            if where[b] != r and (where[b] not in reach or r not in reach):
                return False
        if any(where[b] not in reach for p in self.pairs for b in p):
            return False
        for d in self.want_open | self.want_closed:
            door = self.doors[d]
            into = self.rooms[door.opens_into]
            other = self.rooms[door.other(door.opens_into)]
            if d in self.want_open and d not in open0 and other not in reach:
                return False
            if d in self.want_closed and d in open0 and into not in reach:
                return False
        return True

    def satisfied(self, boxes: Tuple[int, ...], pairs: FrozenSet[FrozenSet[int]], open_: FrozenSet[int]) -> bool:
        """True when every goal holds in the state."""
        return (all(boxes[b] == r for b, r in self.inroom.items())
                and all(p in pairs for p in self.pairs)
                and all(d in open_ for d in self.want_open)
                and not any(d in open_ for d in self.want_closed))

    def decide(self) -> Optional[bool]:
        """True (the goals can be met), False (they cannot), None (the node limit was reached)."""
        plan = self.plan
        open0 = frozenset(self.door_index[d] for d in plan.open_doors)
        boxes0 = tuple(self.rooms[plan.box_rooms[b]] for b in plan.boxes)
        start = self.state(self.rooms[plan.robot_room], boxes0, frozenset(), open0)
        seen = {start[:4]}
        queue = deque([start])
        while queue:
            rep, boxes, pairs, open_, comp = queue.popleft()
            if self.satisfied(boxes, pairs, open_):
                return True
            for nxt in self.successors(comp, boxes, pairs, open_):
                if nxt[:4] not in seen:
                    if len(seen) >= self.limit:
                        return None
                    seen.add(nxt[:4])
                    queue.append(nxt)
        return False

    def state(self, room, boxes, pairs, open_):
        """The saturated, canonical state with the robot in `room`: (rep, boxes, pairs, open, comp)."""
        rep, open_, comp = self.saturate(room, open_)
        return rep, boxes, pairs, open_, comp

    def successors(self, comp, boxes, pairs, open_):
        """The states one action away, the robot acting from any room of its component."""
        for r in comp:
            for d, other, into_other in self.adj[r]:
                if d in self.want_closed:
                    if d not in open_ and into_other:
                        yield self.state(r, boxes, pairs, open_ | {d})            # OPEN d
                    if d in open_ and not into_other:
                        yield self.state(r, boxes, pairs, open_ - {d})            # CLOSE d
                if d in open_:
                    for b, where in enumerate(boxes):                             # PUSHTHRUDR b d other
                        if where == r:
                            moved = boxes[:b] + (other,) + boxes[b + 1:]
                            yield self.state(other, moved, frozenset(p for p in pairs if b not in p), open_)
            here = [b for b, where in enumerate(boxes) if where == r]
            for x in here:                                                        # PUSHB x y
                for y in here:
                    if x != y:
                        kept = frozenset(p for p in pairs if x not in p) | {frozenset((x, y))}
                        yield self.state(r, boxes, kept, open_)
