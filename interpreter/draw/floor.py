"""Drawing a floor plan: rooms, doors and boxes, and a run's moves over them.

`Floor.from_facts(facts, vocabulary)` reads a floor plan from its ground facts, as the
INITIAL context of a planning session holds them, in the words the domain declares
(docs/domains.md): its places, the connections between them and the side each opens
into, which connections are passable, and where the agent and the other things are.  `grid_layout` places the rooms
on a grid from the door graph alone (the thesis's drawing, Figure 5-1, is lost):

1. pivot multidimensional scaling of the rooms' door-distances (breadth-first
   search from up to 32 pivot rooms; classical MDS on them, by subspace iteration),
   turned so that most doors run along the axes and scaled to one cell a door;
2. snapping each room, in breadth-first order, to the free grid cell nearest its
   position, so that no two rooms share a cell;
3. a few passes of local search, moving or swapping a room with a cell near its
   neighbours when that lowers a cost: doors between rooms that are not grid
   neighbours, corridors that run through another room, and corridors that cross.

Everything is deterministic (no clock, one seeded generator), and it takes about a
second for 200 rooms.  `render_floor(floor, run)` draws it onto a Canvas (svg.py):
rooms as labelled rectangles, each door on the line between its two rooms as a
door leaf and a quarter-circle swing into the room it opens into, coloured by its
state; boxes as small squares and the robot as a disc in their rooms.  A `RunTrace`
(from `hairry solve --json` output, a transcript, or a RunResult) adds the robot's
path numbered by action, each box's path, the doors the robot asked about (ringed
in the answer's colour), and lists the actions and questions beside the map.
"""

import json
import math
import random
import re
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

from interpreter.draw.items import items as _items
from interpreter.draw.svg import Canvas

# Colours of a door's state (passable: open; impassable: closed), of the robot's path,
# and of the boxes (one each, in turn).
STATE_COLOURS = {"open": "#1e8f3e", "closed": "#c0392b", "unknown": "#8c8c8c"}
ROBOT_COLOUR = "#1f5fbf"
BOX_COLOURS = ("#e67e22", "#8e44ad", "#16a085", "#d35400", "#2c3e50", "#c2185b", "#7f8c2b", "#795548",
               "#00838f", "#ad1457", "#558b2f", "#6d4c41")
ROOM_FILL, ROOM_STROKE = "#f8f5ec", "#4a4a4a"

# Pixel geometry: one grid cell, the room inside it, the doorway.
CELL = 170
ROOM_W, ROOM_H = 116, 92
DOORWAY = 22
MARGIN = 40


def natural_key(name: str) -> tuple:
    """R2 before R10: the name split into text and numbers."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", str(name)))


def _tokens(text: str) -> List[str]:
    """The words of a printed flat list: '(STATE D4-7 OPEN)' -> ['STATE', 'D4-7', 'OPEN']."""
    return text.strip().strip("()").upper().split()


# ===========================================================================
# The floor plan
# ===========================================================================


@dataclass
class Floor:
    """What the drawing needs of a floor plan: rooms, doors and what is where."""

    rooms: List[str] = field(default_factory=list)
    doors: Dict[str, Tuple[str, str]] = field(default_factory=dict)   # door -> its two rooms
    opens_into: Dict[str, str] = field(default_factory=dict)          # door -> the room it swings into
    states: Dict[str, str] = field(default_factory=dict)              # door -> open / closed, where known
    where: Dict[str, str] = field(default_factory=dict)               # robot or box -> its room
    robot: str = ""
    vocabulary: Any = None                                            # the domain's declaration

    @classmethod
    def from_facts(cls, facts: Iterable[Any], vocabulary: Any = None) -> "Floor":
        """Read the floor plan from ground facts (Lisp lists, or lists of strings) in the declared words."""
        # vocabulary: Domain.vocabulary; None reads the default domain's declaration.
        v = vocabulary if vocabulary is not None else _default_vocabulary()
        f = cls(robot=str(v.agent or ""), vocabulary=v)
        rooms = set()
        for fact in facts:
            fact = _lisp_fact(fact)
            if fact is None:
                continue
            place, joins, side = v.place_of(fact), v.connection(fact), v.opens_into(fact)
            state, placed = _state(v, fact), v.placed(fact)
            if place is not None:
                rooms.add(str(place))
            elif joins is not None:
                a, b = sorted(map(str, joins[1:]), key=natural_key)
                f.doors.setdefault(str(joins[0]), (a, b))
                rooms.update((a, b))
            elif side is not None:
                f.opens_into[str(side[0])] = str(side[1])
            elif state is not None:
                f.states[state[0]] = state[1]
            elif placed is not None:
                f.where.setdefault(str(placed[0]), str(placed[1]))
                rooms.add(str(placed[1]))
        f.rooms = sorted(rooms, key=natural_key)
        f.doors = dict(sorted(f.doors.items(), key=lambda kv: natural_key(kv[0])))
        return f

    def say(self, kind: str, n: int = 1) -> str:
        """The domain's word for n things of kind (PLACE, CONNECTION or THING), in lower case."""
        return (self.vocabulary if self.vocabulary is not None else _default_vocabulary()).noun(kind, n)

    def boxes(self) -> List[str]:
        """Everything in a room but the robot, in natural order."""
        return sorted((x for x in self.where if x != self.robot), key=natural_key)

    def pairs(self) -> List[Tuple[str, str]]:
        """The pairs of rooms joined by a door."""
        return list(self.doors.values())


def floor_from_session(session: Any) -> Floor:
    """The floor plan of a planning session's INITIAL context."""
    return Floor.from_facts(session.initial().facts(), session.domain.vocabulary)


def _default_vocabulary() -> Any:
    """The default domain's declaration (interpreter.world.simulator.default_vocabulary)."""
    from interpreter.world.simulator import default_vocabulary
    return default_vocabulary()


def _lisp_fact(fact: Any) -> Any:
    """`fact` as a Lisp list of symbols (from a Cons chain of symbols or a list of strings), else None."""
    from interpreter.lisp.data import Symbol, lisp_list
    items = _items(fact)
    if not items or not all(isinstance(i, str) for i in items):
        return None
    return lisp_list(*(Symbol(str(i).upper()) for i in items))


def _state(v: Any, fact: Any) -> Optional[Tuple[str, str]]:
    """(connection, "open" or "closed") for a fact the declaration calls passable or impassable, else None."""
    via = v.passable(fact)
    if via is not None:
        return str(via), "open"
    via = v.impassable(fact)
    return (str(via), "closed") if via is not None else None


def _effects(v: Any, action: List[str]) -> List[Any]:
    """The ground facts the first operator whose ACTION matches `action` (words) adds."""
    from interpreter.conniver.matcher import instantiate, is_ground, match
    act = _lisp_fact(action)
    for op in v.operators if act is not None else ():
        b = match(op.action, act, {})
        if b is not None:
            return [f for f in (instantiate(form, b) for _, form in op.additions) if is_ground(f)]
    return []


# ===========================================================================
# A run: the robot's actions and questions
# ===========================================================================


@dataclass
class RunTrace:
    """The actions a run executed (as word lists) and the questions it asked (room, fact words, answer)."""

    actions: List[List[str]] = field(default_factory=list)
    questions: List[Tuple[str, List[str], bool]] = field(default_factory=list)
    title: str = ""

    @classmethod
    def from_json(cls, obj: dict, title: str = "") -> "RunTrace":
        """From the object `hairry solve --json` prints."""
        actions = [str(a).upper().split() for a in obj.get("actions", [])]
        questions = [(str(q.get("room", "")).upper(), _tokens(str(q["fact"])), bool(q["answer"]))
                     for q in obj.get("questions", [])]
        return cls(actions, questions, title)

    @classmethod
    def from_transcript(cls, text: str, title: str = "", vocabulary: Any = None) -> "RunTrace":
        """From a transcript as `hairry solve` prints it (with or without --clock), its lines in the declared words."""
        from interpreter.lisp.data import Symbol
        v = vocabulary if vocabulary is not None else _default_vocabulary()
        # The line before each question, with a mark where the place stands.
        before, _, after = v.say_where(Symbol("PLACE-MARK")).partition("PLACE-MARK")
        where = re.compile(re.escape(before) + r"(\S+)" + re.escape(after.rstrip()))
        actions, questions = [], []
        room, asked = "", None
        for line in text.splitlines():
            m = re.search(r"\*\*\*\*\*EXECUTE ACTION:\s*(.+?)\s*$", line)
            if m:
                actions.append(m.group(1).upper().split())
                continue
            m = where.search(line)
            if m:
                room = m.group(1).upper()
                continue
            m = re.search(r"\bIS (\(.*\)) \?\s*$", line)
            if m:
                asked = _tokens(m.group(1))
                continue
            m = re.search(r">>> *(yes|no|y|n)\b", line, re.I)
            if m and asked is not None:
                questions.append((room, asked, m.group(1).lower().startswith("y")))
                asked = None
        return cls(actions, questions, title)

    @classmethod
    def from_file(cls, path: str, vocabulary: Any = None) -> "RunTrace":
        """From a file of `hairry solve --json` output or a transcript (its lines in the declared words)."""
        with open(path, encoding="utf-8") as f:
            text = f.read()
        try:
            obj = json.loads(text)
        except ValueError:
            return cls.from_transcript(text, f"run {path}", vocabulary)
        return cls.from_json(obj, f"run {path}")

    @classmethod
    def from_result(cls, result: Any, title: str = "") -> "RunTrace":
        """From a RunResult of run_command.solve."""
        return cls.from_json(result.as_json(), title)


@dataclass
class Move:
    """One action that took the robot from room to room (and maybe a box with it)."""

    number: int          # the action's number in the run, from 1
    action: List[str]
    door: str
    src: str
    dst: str
    box: Optional[str]


def trace_moves(floor: Floor, trace: RunTrace) -> List[Move]:
    """The robot's moves through doors: actions whose operator puts the agent in a room, through a door they name."""
    # GOTHRUDR door room, PUSHTHRUDR box door room in the thesis's domain: the box is the
    # other thing the operator puts in that room.
    v = floor.vocabulary if floor.vocabulary is not None else _default_vocabulary()
    moves = []
    here = floor.where.get(floor.robot)
    for n, act in enumerate(trace.actions, 1):
        if not act:
            continue
        added = _effects(v, act)
        dst = next((str(p) for p in map(v.agent_place, added) if p is not None), None)
        door = next((a for a in act[1:] if a in floor.doors), None)
        if dst is None or door is None:
            continue
        box = next((str(p[0]) for p in map(v.placed, added)
                    if p is not None and str(p[0]) != floor.robot and str(p[1]) == dst), None)
        rooms = floor.doors.get(door)
        src = here
        if rooms and dst in rooms:
            src = rooms[0] if rooms[1] == dst else rooms[1]
        moves.append(Move(n, act, door, src or dst, dst, box))
        here = dst
    return moves


def known_states(floor: Floor, trace: Optional[RunTrace]) -> Dict[str, str]:
    """Each door's state as the robot knows it after the run: the model's, then answers, then OPEN/CLOSE."""
    states = dict(floor.states)
    if trace is None:
        return states
    v = floor.vocabulary if floor.vocabulary is not None else _default_vocabulary()
    events = []  # questions and actions do not interleave in the trace; answers come first
    for _, fact, answer in trace.questions:
        said = _state(v, _lisp_fact(fact)) if _lisp_fact(fact) is not None else None
        if said is not None:
            events.append((said[0], said[1] if answer else ("closed" if said[1] == "open" else "open")))
    for act in trace.actions:
        events += [s for s in (_state(v, f) for f in _effects(v, act)) if s is not None]
    for door, value in events:
        states[door] = value
    return states


# ===========================================================================
# Layout on a grid
# ===========================================================================

_PASS = 6.0     # a corridor through another room
_CROSS = 4.0    # two corridors crossing
_HX, _HY = 0.37, 0.31   # half a room, in cells, with a little room to spare


def grid_layout(rooms: Sequence[str], pairs: Iterable[Tuple[str, str]], start: Optional[str] = None,
                passes: Optional[int] = None) -> Dict[str, Tuple[int, int]]:
    """A grid cell (column, row) for every room, one room a cell, from the door graph."""
    rooms = list(rooms)
    adj: Dict[str, List[str]] = {r: [] for r in rooms}
    for a, b in pairs:
        if a == b or a not in adj or b not in adj or b in adj[a]:
            continue
        adj[a].append(b)
        adj[b].append(a)
    comps = _components(rooms, adj, start)
    blocks = []
    for comp in comps:
        cells = _component_layout(comp, adj, start if start in comp else comp[0], passes)
        blocks.append(_normalise(cells))
    return _pack(blocks)


def _components(rooms: List[str], adj: Dict[str, List[str]], start: Optional[str]) -> List[List[str]]:
    """The connected groups of rooms, each in breadth-first order; start's first, then by size."""
    seen, comps = set(), []
    order = ([start] if start in adj else []) + rooms
    for r in order:
        if r in seen:
            continue
        comp, queue = [], deque([r])
        seen.add(r)
        while queue:
            x = queue.popleft()
            comp.append(x)
            for y in adj[x]:
                if y not in seen:
                    seen.add(y)
                    queue.append(y)
        comps.append(comp)
    head, rest = comps[:1], comps[1:]
    if start not in adj:
        head, rest = [], comps
    return head + sorted(rest, key=len, reverse=True)


def _bfs(adj: Dict[str, List[str]], src: str) -> Dict[str, int]:
    dist = {src: 0}
    queue = deque([src])
    while queue:
        x = queue.popleft()
        for y in adj[x]:
            if y not in dist:
                dist[y] = dist[x] + 1
                queue.append(y)
    return dist


def _component_layout(comp: List[str], adj: Dict[str, List[str]], start: str,
                      passes: Optional[int]) -> Dict[str, Tuple[int, int]]:
    """Cells for one connected group of rooms: MDS, snapping, local search."""
    n = len(comp)
    if n == 1:
        return {comp[0]: (0, 0)}
    if n == 2:
        return {comp[0]: (0, 0), comp[1]: (1, 0)}
    xy = _pivot_mds(comp, adj, start)
    cells = _snap(comp, xy)
    _improve(comp, adj, cells, passes if passes is not None else (10 if n <= 60 else 4))
    return cells


def _pivot_mds(comp: List[str], adj: Dict[str, List[str]], start: str) -> Dict[str, Tuple[float, float]]:
    """Pivot MDS of the door distances, turned to the axes and scaled to one cell a door."""
    n = len(comp)
    k = min(n, 32)
    rank = {r: i for i, r in enumerate(comp)}
    pivots = [start]
    dists = [_bfs(adj, start)]
    mind = dict(dists[0])
    while len(pivots) < k:
        far = max(comp, key=lambda r: (mind[r], -rank[r]))
        if mind[far] == 0:
            break
        pivots.append(far)
        d = _bfs(adj, far)
        dists.append(d)
        for r in comp:
            mind[r] = min(mind[r], d[r])
    k = len(pivots)
    sq = [[float(dists[j][r]) ** 2 for j in range(k)] for r in comp]   # n x k
    row = [sum(v) / k for v in sq]
    col = [sum(sq[i][j] for i in range(n)) / n for j in range(k)]
    grand = sum(row) / n
    c = [[-0.5 * (sq[i][j] - row[i] - col[j] + grand) for j in range(k)] for i in range(n)]
    b = [[sum(c[i][p] * c[i][q] for i in range(n)) for q in range(k)] for p in range(k)]
    rng = random.Random(1976)
    vs = [[rng.uniform(-1, 1) for _ in range(k)] for _ in range(2)]
    for _ in range(150):
        ws = [[sum(b[p][q] * v[q] for q in range(k)) for p in range(k)] for v in vs]
        vs = _orthonormal(ws)
    xs = [[sum(c[i][j] * v[j] for j in range(k)) for i in range(n)] for v in vs]
    pts = {r: (xs[0][i], xs[1][i]) for i, r in enumerate(comp)}
    spread = max(max(abs(p[0]) for p in pts.values()), max(abs(p[1]) for p in pts.values()))
    if spread < 1e-9:  # everything at one point (e.g. every room joins every other): fall back to layers
        dist = _bfs(adj, start)
        layer: Dict[int, int] = {}
        for r in comp:
            layer[dist[r]] = layer.get(dist[r], 0) + 1
            pts[r] = (float(layer[dist[r]]), float(dist[r]))
    # Turn so that the doors run along the axes: the angle that best fits cos 4(phi - theta).
    sx = sy = 0.0
    lengths = []
    for a in comp:
        for bb in adj[a]:
            if natural_key(a) < natural_key(bb):
                dx, dy = pts[bb][0] - pts[a][0], pts[bb][1] - pts[a][1]
                w = math.hypot(dx, dy)
                if w > 1e-12:
                    phi = math.atan2(dy, dx)
                    sx += w * math.cos(4 * phi)
                    sy += w * math.sin(4 * phi)
                    lengths.append(w)
    theta = math.atan2(sy, sx) / 4
    ct, st = math.cos(-theta), math.sin(-theta)
    lengths.sort()
    scale = 1.0 / (lengths[len(lengths) // 2] if lengths and lengths[len(lengths) // 2] > 1e-9 else 1.0)
    return {r: ((x * ct - y * st) * scale, (x * st + y * ct) * scale) for r, (x, y) in pts.items()}


def _orthonormal(vs: List[List[float]]) -> List[List[float]]:
    """Gram-Schmidt on the vectors."""
    out: List[List[float]] = []
    for v in vs:
        w = list(v)
        for u in out:
            d = sum(a * b for a, b in zip(w, u))
            w = [a - d * b for a, b in zip(w, u)]
        norm = math.sqrt(sum(a * a for a in w)) or 1.0
        out.append([a / norm for a in w])
    return out


def _snap(comp: List[str], xy: Dict[str, Tuple[float, float]]) -> Dict[str, Tuple[int, int]]:
    """Each room, in breadth-first order, to the free cell nearest its position."""
    occ: Dict[Tuple[int, int], str] = {}
    cells: Dict[str, Tuple[int, int]] = {}
    for r in comp:
        x, y = xy[r]
        cx, cy = round(x), round(y)
        best = None
        radius = 0
        while best is None or radius <= best[0] + 1:
            for dx in range(-radius, radius + 1):
                for dy in range(-radius, radius + 1):
                    if max(abs(dx), abs(dy)) != radius:
                        continue
                    cell = (cx + dx, cy + dy)
                    if cell in occ:
                        continue
                    d = math.hypot(cell[0] - x, cell[1] - y)
                    if best is None or (d, cell) < (best[1], best[2]):
                        best = (radius, d, cell)
            radius += 1
        cells[r] = best[2]
        occ[best[2]] = r
    return cells


def _seg_hits_cell(p: Tuple[float, float], q: Tuple[float, float], cell: Tuple[int, int]) -> bool:
    """True when the segment p-q passes through the room drawn in `cell`."""
    return _seg_hits_box(p, q, cell, _HX, _HY)


def _seg_hits_box(p, q, centre, hx: float, hy: float) -> bool:
    """True when the segment p-q passes through the box of half-sizes hx, hy at `centre` (Liang-Barsky)."""
    x0, y0 = p[0] - centre[0], p[1] - centre[1]
    dx, dy = q[0] - p[0], q[1] - p[1]
    t0, t1 = 0.0, 1.0
    for pp, qq in ((-dx, x0 + hx), (dx, hx - x0), (-dy, y0 + hy), (dy, hy - y0)):
        if pp == 0:
            if qq < 0:
                return False
        else:
            t = qq / pp
            if pp < 0:
                t0 = max(t0, t)
            else:
                t1 = min(t1, t)
            if t0 > t1:
                return False
    return True


class _Grid:
    """Rooms on cells, with an index from cells to the corridors whose bounding box covers them."""

    def __init__(self, comp: List[str], adj: Dict[str, List[str]], cells: Dict[str, Tuple[int, int]]) -> None:
        self.pos = cells
        self.occ = {c: r for r, c in cells.items()}
        self.edges: List[Tuple[str, str]] = []
        self.inc: Dict[str, List[int]] = {r: [] for r in comp}
        for a in comp:
            for b in adj[a]:
                if natural_key(a) < natural_key(b):
                    self.inc[a].append(len(self.edges))
                    self.inc[b].append(len(self.edges))
                    self.edges.append((a, b))
        self.box: List[List[Tuple[int, int]]] = [[] for _ in self.edges]
        self.index: Dict[Tuple[int, int], set] = {}
        for e in range(len(self.edges)):
            self._index(e)

    def _index(self, e: int) -> None:
        """Compute edge e's cells and file it under each."""
        (x1, y1), (x2, y2) = self.pos[self.edges[e][0]], self.pos[self.edges[e][1]]
        cells = [(x, y) for x in range(min(x1, x2), max(x1, x2) + 1) for y in range(min(y1, y2), max(y1, y2) + 1)]
        self.box[e] = cells
        for cell in cells:
            self.index.setdefault(cell, set()).add(e)

    def _unindex(self, e: int) -> None:
        for cell in self.box[e]:
            self.index[cell].discard(e)

    def length_cost(self, p: Tuple[int, int], q: Tuple[int, int]) -> float:
        """What a corridor from p to q costs by its length alone."""
        dx, dy = p[0] - q[0], p[1] - q[1]
        l2 = dx * dx + dy * dy
        return 0.0 if l2 == 1 else 0.3 if l2 == 2 else float(l2)

    def edge_cost(self, e: int) -> float:
        a, b = self.edges[e]
        p, q = self.pos[a], self.pos[b]
        cost = self.length_cost(p, q)
        if cost > 1:
            occ = self.occ
            for cell in self.box[e]:
                if cell != p and cell != q and cell in occ and _seg_hits_cell(p, q, cell):
                    cost += _PASS
        return cost

    def local_cost(self, nodes: Sequence[str]) -> float:
        """The cost of every corridor at the nodes, their crossings, and corridors through the nodes' rooms."""
        es = set()
        for n in nodes:
            es.update(self.inc[n])
        pos, edges, index = self.pos, self.edges, self.index
        total = 0.0
        for e in es:
            total += self.edge_cost(e)
            a, b = edges[e]
            (px, py), (qx, qy) = pos[a], pos[b]
            seen = set()
            for cell in self.box[e]:
                for f in index.get(cell, ()):
                    if f == e or f in seen:
                        continue
                    seen.add(f)
                    c, d = edges[f]
                    if c == a or c == b or d == a or d == b:
                        continue
                    (rx, ry), (sx, sy) = pos[c], pos[d]
                    o1 = (qx - px) * (ry - py) - (qy - py) * (rx - px)
                    o2 = (qx - px) * (sy - py) - (qy - py) * (sx - px)
                    if o1 * o2 >= 0:
                        continue
                    o3 = (sx - rx) * (py - ry) - (sy - ry) * (px - rx)
                    o4 = (sx - rx) * (qy - ry) - (sy - ry) * (qx - rx)
                    if o3 * o4 < 0:
                        total += _CROSS * (0.5 if f in es else 1.0)
        for n in nodes:
            cell = pos[n]
            for f in index.get(cell, ()):
                if f in es:
                    continue
                c, d = edges[f]
                if _seg_hits_cell(pos[c], pos[d], cell):
                    total += _PASS
        return total

    def move(self, u: str, cell: Tuple[int, int]) -> Optional[str]:
        """Put u on cell, swapping with the room there if any; return that room."""
        w = self.occ.get(cell)
        es = set(self.inc[u])
        if w:
            es.update(self.inc[w])
        for e in es:
            self._unindex(e)
        old = self.pos[u]
        self.pos[u] = cell
        self.occ[cell] = u
        if w:
            self.pos[w] = old
            self.occ[old] = w
        else:
            del self.occ[old]
        for e in es:
            self._index(e)
        return w


def _improve(comp: List[str], adj: Dict[str, List[str]], cells: Dict[str, Tuple[int, int]], passes: int) -> None:
    """Local search: move or swap rooms while the cost around them falls.

    Each room whose corridors cost anything (a long corridor, a crossing, a corridor
    through a room) tries the cells around it and around its neighbours.  The
    candidates are ranked by corridor length alone, which is cheap; the best few are
    tried in full (moved, costed, moved back) and the best of those is kept.
    """
    g = _Grid(comp, adj, cells)
    ring = [(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy]
    small = len(comp) <= 60
    budget = max(16 * len(comp), 1500)   # full evaluations, so that big plans stay quick
    floor_cost = 1e-9 if small else 1.0
    tries = 10 if small else 4
    pos = g.pos

    def length_of(n: str, at: Tuple[int, int], other: Optional[str] = None,
                  other_at: Optional[Tuple[int, int]] = None) -> float:
        total = 0.0
        for v in adj[n]:
            q = other_at if v == other else pos[v]
            total += g.length_cost(at, q)
        return total

    for _ in range(passes):
        improved = False
        for u in comp:
            if budget <= 0:
                return
            now = g.local_cost([u])
            if now < floor_cost:   # nothing to mend (on a big plan: diagonals are let be)
                continue
            here = pos[u]
            cands = set()
            for base in [here] + [pos[v] for v in adj[u]]:
                for dx, dy in ring:
                    cands.add((base[0] + dx, base[1] + dy))
            cands.discard(here)
            scored = []
            for cell in cands:
                w = g.occ.get(cell)
                before = length_of(u, here) + (length_of(w, cell) if w else 0.0)
                after = length_of(u, cell, w, here) + (length_of(w, here, u, cell) if w else 0.0)
                scored.append((after - before, cell))
            scored.sort()
            best, best_gain = None, 1e-9
            for _, cell in scored[:tries]:
                w = g.occ.get(cell)
                group = [u, w] if w else [u]
                before = g.local_cost(group)
                g.move(u, cell)
                after = g.local_cost(group)
                g.move(u, here)  # and back (a swap swaps back)
                budget -= 1
                if before - after > best_gain:
                    best, best_gain = cell, before - after
            if best is not None:
                g.move(u, best)
                improved = True
        if not improved:
            break


def _normalise(cells: Dict[str, Tuple[int, int]]) -> Dict[str, Tuple[int, int]]:
    """Shift the cells so that the smallest column and row are 0; wide rather than tall."""
    xs = [c[0] for c in cells.values()]
    ys = [c[1] for c in cells.values()]
    if max(ys) - min(ys) > max(xs) - min(xs):
        cells = {r: (y, x) for r, (x, y) in cells.items()}
        xs, ys = ys, xs
    return {r: (x - min(xs), y - min(ys)) for r, (x, y) in cells.items()}


def _pack(blocks: List[Dict[str, Tuple[int, int]]]) -> Dict[str, Tuple[int, int]]:
    """Lay the groups' blocks out in shelves, one empty cell between them."""
    if not blocks:
        return {}
    sizes = [(max(c[0] for c in b.values()) + 1, max(c[1] for c in b.values()) + 1) for b in blocks]
    area = sum((w + 1) * (h + 1) for w, h in sizes)
    limit = max(max(w for w, _ in sizes), int(math.ceil(math.sqrt(area) * 1.4)))
    out: Dict[str, Tuple[int, int]] = {}
    x = y = shelf = 0
    for block, (w, h) in zip(blocks, sizes):
        if x and x + w > limit:
            x, y, shelf = 0, y + shelf + 1, 0
        for r, (cx, cy) in block.items():
            out[r] = (cx + x, cy + y)
        x += w + 1
        shelf = max(shelf, h)
    return out


# ===========================================================================
# Drawing
# ===========================================================================


def _in_rect(p: Tuple[float, float], rc: Tuple[float, float], pad: float = 0.0) -> bool:
    return abs(p[0] - rc[0]) <= ROOM_W / 2 + pad and abs(p[1] - rc[1]) <= ROOM_H / 2 + pad


def _seg_hits_rect(p, q, rc, pad: float = 4.0) -> bool:
    """True when the pixel segment p-q passes through the room centred at rc, padded by `pad`."""
    return _seg_hits_box(p, q, rc, ROOM_W / 2 + pad, ROOM_H / 2 + pad)


def _corridors(floor: Floor, cells, centre):
    """door -> (door point, unit tangent, unit normal, corridor polyline from its first room to its second,
    the index of the polyline's segment the door is on).

    A corridor is the straight line between the rooms' centres, or, when that would
    run through another room, the gentlest bend (a quadratic curve to either side)
    that runs through fewest; its door stands in the middle of its longest stretch
    outside every room, nearest the middle of the corridor.
    """
    at_cell = {cell: r for r, cell in cells.items()}

    def rooms_near(pts, skip):
        xs = [p[0] for p in pts]
        ys = [p[1] for p in pts]
        lo = (math.floor((min(xs) - MARGIN) / CELL) - 1, math.floor((min(ys) - MARGIN) / CELL) - 1)
        hi = (math.ceil((max(xs) - MARGIN) / CELL) + 1, math.ceil((max(ys) - MARGIN) / CELL) + 1)
        out = []
        for (cx, cy), r in at_cell.items():
            if r not in skip and lo[0] <= cx <= hi[0] and lo[1] - 2 <= cy <= hi[1] + 2:
                out.append(centre(r))
        return out

    def hits(pts, others):
        return sum(1 for rc in others if any(_seg_hits_rect(p, q, rc) for p, q in zip(pts, pts[1:])))

    by_pair: Dict[Tuple[str, str], List[str]] = {}
    for d, pair in floor.doors.items():
        by_pair.setdefault(pair, []).append(d)
    out = {}
    for (a, b), ds in by_pair.items():
        pa, pb = centre(a), centre(b)
        dist = math.hypot(pb[0] - pa[0], pb[1] - pa[1]) or 1.0
        nrm0 = (-(pb[1] - pa[1]) / dist, (pb[0] - pa[0]) / dist)
        straight = [pa, pb]
        pts = straight
        if dist > CELL * 1.5:
            others = rooms_near([pa, pb], {a, b})
            best = (hits(straight, others), 0.0, straight)
            if best[0]:
                for k in (0.2, 0.32, 0.45, 0.6):
                    for sign in (1, -1):
                        ctrl = ((pa[0] + pb[0]) / 2 + nrm0[0] * sign * k * dist,
                                (pa[1] + pb[1]) / 2 + nrm0[1] * sign * k * dist)
                        curve = [((1 - t) ** 2 * pa[0] + 2 * (1 - t) * t * ctrl[0] + t * t * pb[0],
                                  (1 - t) ** 2 * pa[1] + 2 * (1 - t) * t * ctrl[1] + t * t * pb[1])
                                 for t in (i / 24 for i in range(25))]
                        h = hits(curve, rooms_near(curve, {a, b}))
                        if h < best[0]:
                            best = (h, k, curve)
                    if best[0] == 0:
                        break
            pts = best[2]
        for i, d in enumerate(ds):
            off = (i - (len(ds) - 1) / 2) * (DOORWAY + 10)
            m, u, seg = _door_point(pts, rooms_near(pts, set()))
            nrm = (-u[1], u[0])
            m = (m[0] + nrm[0] * off, m[1] + nrm[1] * off)
            line = [(x + nrm[0] * off, y + nrm[1] * off) for x, y in pts] if off else pts
            out[d] = (m, u, nrm, line, seg)
    return out


def _door_point(pts, rooms):
    """The door's place on a corridor polyline, the corridor's direction there, and the segment it is on."""
    # Sample the corridor finely; find runs of samples outside every room.
    samples = []
    for j, (p, q) in enumerate(zip(pts, pts[1:])):
        n = max(1, int(math.hypot(q[0] - p[0], q[1] - p[1]) / 4))
        for i in range(n):
            t = i / n
            samples.append(((p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t), j))
    samples.append((pts[-1], len(pts) - 2))
    free = [not any(_in_rect(s, rc, 6) for rc in rooms) for s, _ in samples]
    runs, start = [], None
    for i, f in enumerate(free + [False]):
        if f and start is None:
            start = i
        elif not f and start is not None:
            runs.append((start, i - 1))
            start = None
    mid = len(samples) / 2
    if runs:
        # The longest run, the one nearer the middle on a tie (runs shorter than a doorway lose).
        s0, s1 = max(runs, key=lambda r: (min(r[1] - r[0], 12), -abs((r[0] + r[1]) / 2 - mid)))
        k = (s0 + s1) // 2
    else:
        k = int(mid)
    m, j = samples[min(k, len(samples) - 1)]
    p, q = pts[j], pts[j + 1]
    dist = math.hypot(q[0] - p[0], q[1] - p[1]) or 1.0
    return m, ((q[0] - p[0]) / dist, (q[1] - p[1]) / dist), j


def render_floor(floor: Floor, trace: Optional[RunTrace] = None, title: str = "",
                 states: Optional[Dict[str, str]] = None, states_note: str = "") -> Canvas:
    """The floor plan (and the run, if any) on a Canvas."""
    start = floor.where.get(floor.robot)
    cells = grid_layout(floor.rooms, floor.pairs(), start)
    cols = max((c[0] for c in cells.values()), default=0) + 1
    rows = max((c[1] for c in cells.values()), default=0) + 1
    map_w, map_h = cols * CELL, rows * CELL
    top = MARGIN + 34
    moves = trace_moves(floor, trace) if trace else []
    states = dict(states if states is not None else known_states(floor, trace))
    panel = _Panel(floor, trace, moves)
    panel_x = MARGIN + map_w + 30
    width = panel_x + panel.width + MARGIN
    height = max(top + map_h, top + panel.height) + MARGIN
    c = Canvas(width, height, title=title or "floor plan")

    def centre(room: str) -> Tuple[float, float]:
        col, row = cells[room]
        return MARGIN + col * CELL + CELL / 2, top + row * CELL + CELL / 2

    boxes = floor.boxes()
    colour = {b: BOX_COLOURS[i % len(BOX_COLOURS)] for i, b in enumerate(boxes)}
    heading = title or "Floor plan"
    c.text(MARGIN, MARGIN + 4, heading, size=18, bold=True)
    say = floor.say
    c.text(MARGIN, MARGIN + 22, f"{len(floor.rooms)} {say('PLACE', len(floor.rooms))}, "
           f"{len(floor.doors)} {say('CONNECTION', len(floor.doors))}, {len(boxes)} {say('THING', len(boxes))}"
           + (f"; {len(trace.actions)} actions, {len(moves)} moves through {say('CONNECTION', 2)}, "
              f"{len(trace.questions)} questions"
              if trace else "") + (f"; {states_note}" if states_note else ""), size=11, fill="#555")

    # Corridors and door positions (bent round rooms they would cross), drawn under everything.
    door_at = _corridors(floor, cells, centre)
    c.begin(class_="corridors")
    for d in floor.doors:
        c.polyline(door_at[d][3], stroke="#c9c9c9", width=1.5)
    c.end()

    # Rooms.
    for r in floor.rooms:
        x, y = centre(r)
        c.begin(class_="room", data_room=r)
        c.rect(x - ROOM_W / 2, y - ROOM_H / 2, ROOM_W, ROOM_H, fill=ROOM_FILL, stroke=ROOM_STROKE, width=1.6, rx=3)
        c.text(x - ROOM_W / 2 + 6, y - ROOM_H / 2 + 16, r, size=13, bold=True, class_="room-label")
        c.end()

    # Doors: the doorway, the leaf and its swing into the room it opens into.
    for d, (a, b) in floor.doors.items():
        _door(c, d, door_at[d], floor.opens_into.get(d), a, b, states.get(d, "unknown"))

    # The run: the robot's path, the boxes' paths, the doors asked about.
    final = dict(floor.where)
    steps = []
    if trace:
        asked: Dict[str, bool] = {}
        v = floor.vocabulary if floor.vocabulary is not None else _default_vocabulary()
        for _, fact, answer in trace.questions:
            said = _state(v, _lisp_fact(fact)) if _lisp_fact(fact) is not None else None
            if said is not None and said[0] in door_at:
                asked[said[0]] = answer == (said[1] == "open")  # True: found open
        c.begin(class_="observed")
        for d, found_open in asked.items():
            m = door_at[d][0]
            c.circle(m[0], m[1], 15, stroke=STATE_COLOURS["open" if found_open else "closed"], width=1.6,
                     dash=(3, 2), class_="asked", data_door=d, data_answer="open" if found_open else "closed")
        c.end()
        for mv in moves:
            final[floor.robot] = mv.dst
            if mv.box:
                final[mv.box] = mv.dst

    # Where the boxes stand: along the bottom of their rooms (after a run, also where they end).
    contents: Dict[str, List[Tuple[str, bool]]] = {}
    for x in boxes:
        if floor.where.get(x) in cells:
            contents.setdefault(floor.where[x], []).append((x, False))
        if trace and final.get(x) != floor.where.get(x) and final.get(x) in cells:
            contents.setdefault(final[x], []).append((x, True))
    slots: Dict[Tuple[str, bool], Tuple[float, float]] = {}
    for r, things in contents.items():
        x, y = centre(r)
        for i, thing in enumerate(things[:_BOX_SLOTS]):
            slots[thing] = _slot(x, y, i)
    robot_at = {}
    if start in cells:
        x, y = centre(start)
        robot_at[False] = (x + ROOM_W / 2 - 14, y - ROOM_H / 2 + 14)
    end = final.get(floor.robot)
    if trace and end in cells and end != start:
        x, y = centre(end)
        robot_at[True] = (x + ROOM_W / 2 - 14, y - ROOM_H / 2 + 14)

    if trace:
        steps = _paths(c, floor, moves, centre, door_at, colour, robot_at, slots)
    for r, things in contents.items():
        x, y = centre(r)
        _boxes(c, x, y, things, colour, slots)
    for is_end, (x, y) in robot_at.items():
        _robot(c, x, y, floor.robot, is_end)

    _steps(c, steps)
    panel.draw(c, panel_x, top, colour)
    return c


def _door(c: Canvas, name: str, at, opens_into: Optional[str], a: str, b: str, state: str) -> None:
    """A door at m across the corridor a->b: doorway, leaf, swing, label."""
    m, u, nrm = at[:3]
    col = STATE_COLOURS.get(state, STATE_COLOURS["unknown"])
    half = DOORWAY / 2
    # The side it swings into: towards b along u, or towards a.
    s = u if opens_into == b else ((-u[0], -u[1]) if opens_into == a else None)
    hinge = (m[0] - nrm[0] * half, m[1] - nrm[1] * half)
    far = (m[0] + nrm[0] * half, m[1] + nrm[1] * half)
    c.begin(class_="door", data_door=name, data_state=state.lower(), data_opens_into=opens_into or "")
    # Jambs: short wall pieces either side of the doorway.
    for sign in (-1, 1):
        j1 = (m[0] + nrm[0] * sign * half, m[1] + nrm[1] * sign * half)
        j2 = (m[0] + nrm[0] * sign * (half + 7), m[1] + nrm[1] * sign * (half + 7))
        c.line(j1[0], j1[1], j2[0], j2[1], stroke=ROOM_STROKE, width=3)
    if s is not None:
        a1 = math.degrees(math.atan2(far[1] - hinge[1], far[0] - hinge[0]))
        a2 = math.degrees(math.atan2(s[1], s[0]))
        diff = (a2 - a1 + 180) % 360 - 180
        lo = a1 if diff >= 0 else a2
        c.arc(hinge[0], hinge[1], DOORWAY, lo, lo + abs(diff), stroke=col, width=1.2, dash=(3, 2))
        if state == "open":  # the leaf swung into the room
            tip = (hinge[0] + s[0] * DOORWAY, hinge[1] + s[1] * DOORWAY)
            c.line(hinge[0], hinge[1], tip[0], tip[1], stroke=col, width=3.5)
    if state != "open" or s is None:  # the leaf across the doorway
        c.line(hinge[0], hinge[1], far[0], far[1], stroke=col, width=4 if state == "closed" else 3,
               dash=None if state == "closed" else (4, 2))
    c.circle(hinge[0], hinge[1], 2.2, fill=ROOM_STROKE, stroke=None)
    # The label beside the doorway, away from the hinge.
    lx, ly = far[0] + nrm[0] * 9, far[1] + nrm[1] * 9
    anchor = "start" if nrm[0] > 0.35 else "end" if nrm[0] < -0.35 else "middle"
    if anchor == "middle":
        ly += 10 if nrm[1] > 0 else -3
    else:
        ly += 4
    c.text(lx, ly, name, size=10, fill="#222", anchor=anchor, halo=True, class_="door-label")
    c.end()


def _wall_point(centre_xy: Tuple[float, float], towards: Tuple[float, float], inward: float) -> Tuple[float, float]:
    """The point `inward` pixels inside the room at centre_xy, on the line to `towards`."""
    cx, cy = centre_xy
    dx, dy = towards[0] - cx, towards[1] - cy
    dist = math.hypot(dx, dy) or 1.0
    t = min(ROOM_W / 2 / abs(dx) if dx else math.inf, ROOM_H / 2 / abs(dy) if dy else math.inf)
    t = max(0.0, min(1.0, t - inward / dist))
    return cx + dx * t, cy + dy * t


def _paths(c: Canvas, floor: Floor, moves: List[Move], centre, door_at, colour, robot_at, slots) -> list:
    """The robot's path and each pushed box's path; returns where each move's number goes.

    Each move runs from a point just inside the room it leaves, through its door, to a
    point just inside the room it enters (where its number stands); moves through the
    same door keep to their own lanes, and inside a room the path joins one move's
    entry to the next move's exit.
    """
    if not moves:
        return []
    total: Dict[str, int] = {}
    for mv in moves:
        total[mv.door] = total.get(mv.door, 0) + 1
    LANE = 9.0

    def geometry(mv: Move, k: int, extra: float, depth: float):
        """The points of one move, from just inside the room it leaves to its entry point; and its wall point."""
        a, b = centre(mv.src), centre(mv.dst)
        if mv.door in door_at:
            m, u, nrm, line, i = door_at[mv.door]   # lanes are on the door's own normal, either way
            pre, post = line[1:i + 1], line[i + 1:-1]
            if floor.doors[mv.door][0] != mv.src:
                pre, post = post[::-1], pre[::-1]
            pre = [p for p in pre if not _in_rect(p, a) and not _in_rect(p, b)]
            post = [p for p in post if not _in_rect(p, a) and not _in_rect(p, b)]
        else:
            m, pre, post = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), [], []
            dist = math.hypot(b[0] - a[0], b[1] - a[1]) or 1.0
            nrm = (-(b[1] - a[1]) / dist, (b[0] - a[0]) / dist)
        off = (k - (total.get(mv.door, 1) - 1) / 2) * LANE + extra

        def shift(p):
            return p[0] + nrm[0] * off, p[1] + nrm[1] * off
        first = pre[0] if pre else m
        last = post[-1] if post else m
        wall = shift(_wall_point(b, last, 0))
        pts = ([shift(_wall_point(a, first, 12))] + [shift(p) for p in pre] + [shift(m)] + [shift(p) for p in post]
               + [wall, shift(_wall_point(b, last, depth))])
        return pts, wall

    # Boxes first, under the robot's path, in an outer lane.
    for i, b in enumerate(floor.boxes()):
        pushes = [mv for mv in moves if mv.box == b]
        if not pushes:
            continue
        counts: Dict[str, int] = {}
        pts = []
        for mv in moves:
            k = counts.get(mv.door, 0)
            counts[mv.door] = k + 1
            if mv.box != b:
                continue
            leg, _ = geometry(mv, k, -(total[mv.door] * LANE / 2 + 5 + 4 * (i % 3)), 22)
            pts += leg[:-2] + leg[-1:]
        # From the box's square where it starts to its square where it ends.
        if (b, False) in slots:
            pts.insert(0, slots[(b, False)])
        if (b, True) in slots:
            pts[-1] = slots[(b, True)]
        c.begin(class_="box-path", data_box=b)
        c.polyline(pts, stroke=colour[b], width=2.5, dash=(7, 4))
        c.arrow(pts[-1], pts[-2], size=9, fill=colour[b])
        c.end()

    c.begin(class_="robot-path")
    counts = {}
    legs = []
    pts = [robot_at[False]] if False in robot_at else []
    for mv in moves:
        k = counts.get(mv.door, 0)
        counts[mv.door] = k + 1
        leg, wall = geometry(mv, k, 0.0, 14 + 17 * k)
        pts += leg
        legs.append((mv, leg[-3], wall, leg[-1]))
    if True in robot_at:
        pts.append(robot_at[True])
    c.polyline(pts, stroke=ROBOT_COLOUR, width=2.2)
    for mv, before, wall, entry in legs:
        c.arrow(wall, before, size=8, fill=ROBOT_COLOUR)
    c.end()
    return [(mv, entry) for mv, _, _, entry in legs]


def _steps(c: Canvas, steps) -> None:
    """The action numbers of the robot's moves, on top of everything."""
    c.begin(class_="steps")
    for mv, (x, y) in steps:
        c.begin(class_="step", data_action=str(mv.number), data_door=mv.door, data_to=mv.dst)
        c.circle(x, y, 8.5, fill="#ffffff", stroke=ROBOT_COLOUR, width=1.5)
        c.text(x, y + 3.5, str(mv.number), size=9, bold=True, fill=ROBOT_COLOUR, anchor="middle")
        c.end()
    c.end()


_BOX_SLOTS = 6     # boxes shown in one room: two rows of three


def _slot(x: float, y: float, i: int) -> Tuple[float, float]:
    """The centre of the i-th box square of the room centred at (x, y)."""
    row, col = divmod(i, 3)
    return x - ROOM_W / 2 + 18.5 + col * 34, y + ROOM_H / 2 - 23.5 - row * 26


def _boxes(c: Canvas, x: float, y: float, things: List[Tuple[str, bool]], colour, slots) -> None:
    """Boxes as squares along the bottom of the room at (x, y); `True` marks where a box ends."""
    for b, is_end in things[:_BOX_SLOTS]:
        sx, sy = slots[(b, is_end)]
        bx, by = sx - 6.5, sy - 6.5
        c.begin(class_="box-end" if is_end else "box", data_box=b)
        if is_end:
            c.rect(bx, by, 13, 13, fill="#ffffff", stroke=colour[b], width=2, dash=(3, 2))
        else:
            c.rect(bx, by, 13, 13, fill=colour[b], stroke="#222", width=1)
        c.text(bx + 6.5, by + 24, b, size=8.5, anchor="middle", fill=colour[b] if is_end else "#222", halo=True)
        c.end()
    if len(things) > _BOX_SLOTS:
        c.text(x + ROOM_W / 2 - 6, y + ROOM_H / 2 - 4, f"+{len(things) - _BOX_SLOTS}", size=9, anchor="end")


def _robot(c: Canvas, x: float, y: float, name: str, is_end: bool) -> None:
    """The robot: a disc (where it starts) or a ring (where it ends)."""
    c.begin(class_="robot-end" if is_end else "robot", data_robot=name)
    if is_end:
        c.circle(x, y, 8, fill="#ffffff", stroke=ROBOT_COLOUR, width=2.5)
        c.text(x, y + 3, "R", size=8, bold=True, fill=ROBOT_COLOUR, anchor="middle")
    else:
        c.circle(x, y, 8, fill=ROBOT_COLOUR, stroke="#0b2f66", width=1.5)
        c.text(x, y + 3, "R", size=8, bold=True, fill="#ffffff", anchor="middle")
    c.end()


class _Panel:
    """The legend, and a run's actions and questions, beside the map."""

    LINE = 13.5
    ROW = 24

    def __init__(self, floor: Floor, trace: Optional[RunTrace], moves: List[Move]) -> None:
        self.floor, self.trace, self.moves = floor, trace, moves
        self.legend_h = 30 + self.ROW * (11 if trace else 6) + 6 + 30
        self.col_w = 270
        n_act = len(trace.actions) if trace else 0
        n_q = len(trace.questions) if trace else 0
        self.width = self.col_w * (2 if trace else 1)
        col1 = self.legend_h + ((n_q + 2) * self.LINE if trace else 0)
        col2 = (n_act + 2) * self.LINE
        self.height = max(col1, col2)

    def draw(self, c: Canvas, x: float, y: float, colour) -> None:
        c.begin(class_="legend")
        c.text(x, y + 4, "Legend", size=13, bold=True)
        yy = y + 30
        H = self.ROW

        def row(label: str) -> float:
            """Write a row's label; return the y of the middle of its glyph."""
            nonlocal yy
            c.text(x + 46, yy + 4, label, size=10.5)
            yy += H
            return yy - H

        def door_glyph(gy: float, state: str) -> None:
            # A door across a corridor running left to right, swinging into the right-hand room.
            col = STATE_COLOURS[state]
            c.line(x, gy, x + 38, gy, stroke="#c9c9c9", width=1.5)
            hinge = (x + 16, gy + 8)
            c.arc(hinge[0], hinge[1], 16, 270, 360, stroke=col, width=1.2, dash=(3, 2))
            if state == "open":
                c.line(hinge[0], hinge[1], hinge[0] + 16, hinge[1], stroke=col, width=3.5)
            else:
                c.line(hinge[0], hinge[1], hinge[0], hinge[1] - 16, stroke=col, width=4 if state == "closed" else 3,
                       dash=None if state == "closed" else (4, 2))
            c.circle(hinge[0], hinge[1], 2, fill=ROOM_STROKE, stroke=None)

        v, say = self.floor.vocabulary, self.floor.say
        door, thing, agent = say("CONNECTION"), say("THING"), self.floor.robot
        passable, impassable = v.state_word(True), v.state_word(False)
        for state, label in (("open", f"{door} known {passable}" + (" (its leaf swung in)" if self.floor.opens_into
                                                                     else "")),
                             ("closed", f"{door} known {impassable}"), ("unknown", f"{door} state unknown")):
            door_glyph(row(label), state)
        c.text(x + 46, yy + 4, "the dashed arc: the room it opens into", size=10.5)
        c.text(x + 46, yy + 4 + 13, "(here the one to the right)", size=10.5, fill="#555")
        yy += H + 6
        gy = row(f"a {thing} where it starts")
        c.rect(x + 12, gy - 6, 12, 12, fill=BOX_COLOURS[0], stroke="#222")
        gy = row(f"{self.floor.robot} where it starts")
        c.circle(x + 18, gy, 7, fill=ROBOT_COLOUR, stroke="#0b2f66")
        if self.trace is not None:
            gy = row(f"{agent}'s path; n = action number")
            c.line(x + 2, gy, x + 36, gy, stroke=ROBOT_COLOUR, width=2.2)
            c.circle(x + 18, gy, 7, fill="#fff", stroke=ROBOT_COLOUR, width=1.5)
            c.text(x + 18, gy + 3, "n", size=8, bold=True, fill=ROBOT_COLOUR, anchor="middle")
            gy = row(f"a {thing}'s path (moved by {agent})")
            c.line(x + 2, gy, x + 36, gy, stroke=BOX_COLOURS[0], width=2.5, dash=(7, 4))
            gy = row(f"where a {thing} / {agent} ends")
            c.rect(x + 4, gy - 6, 12, 12, fill="#fff", stroke=BOX_COLOURS[0], width=2, dash=(3, 2))
            c.circle(x + 30, gy, 6, fill="#fff", stroke=ROBOT_COLOUR, width=2.5)
            gy = row(f"asked: found {passable}")
            c.circle(x + 18, gy, 9, stroke=STATE_COLOURS["open"], width=1.6, dash=(3, 2))
            gy = row(f"asked: found {impassable}")
            c.circle(x + 18, gy, 9, stroke=STATE_COLOURS["closed"], width=1.6, dash=(3, 2))
        c.end()
        if self.trace is None:
            return
        # Questions under the legend; actions in the second column.
        yy = y + self.legend_h
        c.begin(class_="questions")
        c.text(x, yy, f"Questions ({len(self.trace.questions)})", size=12, bold=True)
        for i, (room, fact, answer) in enumerate(self.trace.questions, 1):
            yy += self.LINE
            c.text(x, yy, f"in {room}: ({' '.join(fact)})?", size=9.5, mono=True)
            c.text(x + self.col_w - 12, yy, "yes" if answer else "no", size=9.5, mono=True, anchor="end", bold=True,
                   fill=STATE_COLOURS["open" if answer else "closed"])
        c.end()
        ax = x + self.col_w
        yy = y + 4
        moved = {mv.number for mv in self.moves}
        c.begin(class_="actions")
        c.text(ax, yy, f"Actions ({len(self.trace.actions)})", size=12, bold=True)
        for n, act in enumerate(self.trace.actions, 1):
            yy += self.LINE
            is_move = n in moved
            c.text(ax + 22, yy, str(n), size=9.5, mono=True, anchor="end", bold=is_move,
                   fill=ROBOT_COLOUR if is_move else "#666")
            c.text(ax + 28, yy, " ".join(act), size=9.5, mono=True, bold=is_move,
                   fill=ROBOT_COLOUR if is_move else "#222")
        c.end()
