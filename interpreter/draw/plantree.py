"""A plan outline as a tree: an indented text tree, and a drawing.

The outline is the Lisp datum `Session.outline(alts)` returns (Figures 6-4, 9-1):

    (MG1 PROG (EX2 PROG (PCS6 PROG entry ... (EXECUTE3 ACTION (PUSHTHRUDR ...)))))
    (MG23 PROG (OR (EX26 PROG ...) (EX29 PROG ...)))

with the entries (G7 FACT cond INITIAL), (A17 ASSUMPTION cond LOGIC), (1 cond) for a
precondition of rank below the criticality threshold, a sub-plan (PC22 PROG (EX23 ...)),
and a shortcut (SC79 IF cond (REPLACE MG1 (EX80 PROG ...))).  `parse_outline` turns it
into `PlanNode`s; `plan_tree_text` prints them one frame a line, indented by depth;
`render_plans` draws them on a Canvas (svg.py).

The drawing runs top-down: a goal frame (MG, PC) above its EXECUTE frame, that above
its PCS frame, and the PCS frame's entries below it in execution order, each as a box.
A sub-plan's own EX/PCS column hangs to the right of the entry that needs it, so the
main column reads as the plan's steps in order and a deep plan stays narrow.  OR's
subplans stand side by side below it.  A shortcut (SC) is a dashed box with its IF
condition, and the alternative plan it would run is drawn dashed, in a dashed frame.
Assumptions are coloured by type (ASSUMPTION_COLOURS).
"""

import re
from typing import Any, Dict, List, Optional, Sequence, Tuple

from interpreter.draw.items import items as _items
from interpreter.draw.svg import Canvas

# The colours of assumptions by type; a (1 cond) entry -- a precondition of low rank,
# left for execution by the criticality levels -- is drawn as CRITICALITY.
ASSUMPTION_COLOURS = {
    "CRITICALITY": "#f5b7b1",
    "LOGIC": "#aed6f1",
    "DOMINANCE": "#f9d56e",
    "LINKAGE": "#d2b4de",
    "OBSERVATION": "#a9dfbf",
}
NODE_STYLES = {  # kind -> (fill, stroke, text colour)
    "GOAL": ("#2e4053", "#1b2631", "#ffffff"),
    "SUBGOAL": ("#566573", "#2e4053", "#ffffff"),
    "EX": ("#fdebd0", "#b9770e", "#222222"),
    "PCS": ("#eaeded", "#839192", "#222222"),
    "G": ("#ffffff", "#a6acaf", "#222222"),
    "EXECUTE": ("#f8c471", "#9c640c", "#222222"),
    "SC": ("#ffffff", "#c0392b", "#922b21"),
    "OR": ("#ffffff", "#2e4053", "#2e4053"),
    "OTHER": ("#ffffff", "#888888", "#222222"),
}
SHORTCUT_COLOUR = "#c0392b"


class PlanNode:
    """One frame of an outline: its kind, name, condition or action, and children."""

    def __init__(self, kind: str, name: str, cond: str = "", **kw: Any) -> None:
        self.kind = kind            # COND (MG, PC, LINK ...), OR, EX, PCS, G, A, PENDING, SC, EXECUTE, OTHER
        self.name = name            # frame name: MG1, EX2, A17, ... ("1." for a pending entry)
        self.cond = cond            # printed condition, action, or other text
        self.db = kw.get("db", "")            # G: the context it holds in
        self.atype = kw.get("atype", "")      # A: LOGIC, DOMINANCE, ...; PENDING: CRITICALITY
        self.rank = kw.get("rank")            # PENDING: the precondition's rank
        self.replace = kw.get("replace", "")  # SC: the frame it replaces
        self.action = kw.get("action", "")    # EX: its action
        self.pcs = kw.get("pcs", "")          # EX: its PCS frame's name
        self.execute = kw.get("execute", "")  # EX: its EXECUTE frame's name
        self.children: List["PlanNode"] = []

    def prefix(self) -> str:
        """The letters of the frame name: MG, PC, LINK, ..."""
        m = re.match(r"[A-Z]+", self.name)
        return m.group(0) if m else ""

    def walk(self):
        """This node and every node below it, depth first."""
        yield self
        for ch in self.children:
            yield from ch.walk()

    def __repr__(self) -> str:
        return f"PlanNode({self.kind} {self.name} {self.cond!r}, {len(self.children)} children)"


def _show(x: Any) -> str:
    from interpreter.lisp.printer import to_string
    return to_string(x)


def _is(x: Any, word: str) -> bool:
    return isinstance(x, str) and x.upper() == word


# ---------------------------------------------------------------------------
# Reading an outline
# ---------------------------------------------------------------------------


def parse_outline(outline: Any, goals: Optional[Dict[str, Any]] = None) -> PlanNode:
    """The tree of an outline datum; `goals` maps frame names to their conditions (see frame_goals)."""
    goals = {str(k): (v if isinstance(v, str) else _show(v)) for k, v in (goals or {}).items()}
    return _cond(outline, goals)


def _cond(datum: Any, goals: Dict[str, str]) -> PlanNode:
    """(NAME PROG ex) or (NAME PROG (OR ex ...))."""
    items = _items(datum) or []
    if len(items) < 3 or not _is(items[1], "PROG"):
        return PlanNode("OTHER", "", _show(datum))
    name = str(items[0])
    node = PlanNode("COND", name, goals.get(name, ""))
    body = _items(items[2]) or []
    if body and _is(body[0], "OR"):
        alt = PlanNode("OR", "OR", f"{len(body) - 1} subplans")
        alt.children = [_ex(x, goals) for x in body[1:]]
        node.children = [alt]
    else:
        node.children = [_ex(x, goals) for x in items[2:]]
    return node


def _ex(datum: Any, goals: Dict[str, str]) -> PlanNode:
    """(EXn PROG (PCSn PROG entry ... (EXECUTEn ACTION action)))."""
    items = _items(datum) or []
    if len(items) < 3 or not _is(items[1], "PROG"):
        return _entry(datum, goals)
    ex = PlanNode("EX", str(items[0]))
    pcs_items = _items(items[2]) or []
    if len(pcs_items) < 2 or not _is(pcs_items[1], "PROG"):
        ex.children = [_entry(x, goals) for x in items[2:]]
        return ex
    pcs = PlanNode("PCS", str(pcs_items[0]), "preconditions")
    pcs.children = [_entry(x, goals) for x in pcs_items[2:]]
    for e in pcs.children:
        if e.kind == "EXECUTE":
            ex.action, ex.execute = e.cond, e.name
    ex.pcs = pcs.name
    ex.cond = ex.action[1:-1] if ex.action.startswith("(") else ex.action
    ex.children = [pcs]
    return ex


def _entry(datum: Any, goals: Dict[str, str]) -> PlanNode:
    """One entry of a PCS frame."""
    items = _items(datum)
    if not items:
        return PlanNode("OTHER", "", _show(datum))
    head = items[0]
    if isinstance(head, int) and not isinstance(head, bool):
        return PlanNode("PENDING", f"{head}.", _show(items[1]) if len(items) > 1 else "", rank=head,
                        atype="CRITICALITY")
    if len(items) >= 2 and isinstance(items[1], str):
        tag = items[1].upper()
        if tag == "FACT" and len(items) >= 3:
            return PlanNode("G", str(head), _show(items[2]), db=_show(items[3]) if len(items) > 3 else "")
        if tag == "ASSUMPTION" and len(items) >= 3:
            return PlanNode("A", str(head), _show(items[2]), atype=str(items[3]).upper() if len(items) > 3 else "")
        if tag == "PROG":
            return _cond(datum, goals)
        if tag == "IF" and len(items) >= 4:
            sc = PlanNode("SC", str(head), _show(items[2]))
            rep = _items(items[3]) or []
            if rep and _is(rep[0], "REPLACE"):
                sc.replace = str(rep[1]) if len(rep) > 1 else ""
                sc.children = [_ex(x, goals) for x in rep[2:]]
            else:
                sc.children = [_entry(items[3], goals)]
            return sc
        if tag == "ACTION" and len(items) >= 3:
            return PlanNode("EXECUTE", str(head), _show(items[2]))
    return PlanNode("OTHER", "", _show(datum))


def frame_goals(alts: Sequence[Any]) -> Dict[str, Any]:
    """The condition of each goal frame (MG, PC, LINK ...) of planned alternatives, by frame name."""
    from interpreter.conniver.matcher import instantiate
    goals: Dict[str, Any] = {}

    def walk_ex(ex: Any) -> None:
        pcs = ex.pcs
        for e in pcs.entries:
            if e.kind == "SUB" and e.sub is not None:
                goals[e.sub.name] = instantiate(e.cond, pcs.bindings)
                walk_ex(e.sub.ex)
            elif e.kind == "SHORTCUT" and e.sub is not None:
                walk_ex(e.sub)

    for alt in alts:
        goals.setdefault(alt.root.name, alt.root.goal)
        walk_ex(alt.root.ex)
    return goals


# ---------------------------------------------------------------------------
# Text
# ---------------------------------------------------------------------------


def plan_tree_text(outline: Any, goals: Any = None, indent: str = "  ") -> str:
    """The outline as an indented tree, one frame a line.

    `outline` is an outline datum (or a PlanNode); `goals` maps frame names to their
    conditions (frame_goals(alts)), or is the main goal itself.

        MG1 (INROOM BOX6 R16)
          EX2 PUSHTHRUDR BOX6 D13-16 R16  [PCS6 EXECUTE3]
            G7 FACT (CONNECTS D13-16 R16 R13) INITIAL
            PC22 (INROOM BOX6 R13)
              EX23 ...
            A17 LOGIC (STATE D13-16 OPEN)
            1. CRITICALITY (NEXTTO HAIRRY-REASONER BOX6)
            SC79 IF (STATE D12-16 OPEN) REPLACE MG1
              EX80 PUSHTHRUDR BOX6 D12-16 R16  [PCS81 EXECUTE82]
    """
    if isinstance(outline, PlanNode):
        root = outline
    else:
        if goals is not None and not isinstance(goals, dict):
            items = _items(outline) or []
            goals = {str(items[0]): goals} if items else {}
        root = parse_outline(outline, goals)
    lines: List[str] = []
    _text(root, 0, indent, lines)
    return "\n".join(lines)


def node_line(n: PlanNode) -> str:
    """The one line of text for a node."""
    if n.kind == "COND":
        return f"{n.name} {n.cond}".rstrip()
    if n.kind == "OR":
        return f"OR ({n.cond})"
    if n.kind == "EX":
        frames = " ".join(x for x in (n.pcs, n.execute) if x)
        return f"{n.name} {n.cond}" + (f"  [{frames}]" if frames else "")
    if n.kind == "G":
        return f"{n.name} FACT {n.cond} {n.db}".rstrip()
    if n.kind == "A":
        return f"{n.name} {n.atype} {n.cond}"
    if n.kind == "PENDING":
        return f"{n.name} CRITICALITY {n.cond}"
    if n.kind == "SC":
        return f"{n.name} IF {n.cond}" + (f" REPLACE {n.replace}" if n.replace else "")
    if n.kind == "EXECUTE":
        return f"{n.name} ACTION {n.cond}"
    if n.kind == "PCS":
        return f"{n.name} PRECONDITIONS"
    return f"{n.name} {n.cond}".strip()


def _text(n: PlanNode, depth: int, indent: str, lines: List[str]) -> None:
    # An EX line names its PCS and EXECUTE frames, so their lines are left out: the
    # entries of the PCS stand one level below the EX.
    if n.kind == "EX" and n.children and n.children[0].kind == "PCS":
        lines.append(indent * depth + node_line(n))
        for e in n.children[0].children:
            if e.kind != "EXECUTE":
                _text(e, depth + 1, indent, lines)
        return
    lines.append(indent * depth + node_line(n))
    for ch in n.children:
        _text(ch, depth + 1, indent, lines)


# ---------------------------------------------------------------------------
# Drawing
# ---------------------------------------------------------------------------

CHAR = 6.02          # advance of the 10 px monospace font
BOX_H = 32
ROW = 40             # vertical step between boxes
GAP = 26             # between a column and the column to its right
STACK_INDENT = 18    # entries sit this far right of their PCS


class _Box:
    __slots__ = ("node", "x", "y", "w", "h", "dashed")

    def __init__(self, node: PlanNode, x: float, y: float, w: float, dashed: bool) -> None:
        self.node, self.x, self.y, self.w, self.h, self.dashed = node, x, y, w, BOX_H, dashed


def _labels(n: PlanNode) -> Tuple[str, str]:
    """The two lines of a node's box: frame and kind; condition or action."""
    if n.kind == "COND":
        return n.name + ("  MAIN GOAL" if n.prefix() == "MG" else "  GOAL"), n.cond
    if n.kind == "OR":
        return "OR", n.cond
    if n.kind == "EX":
        return f"{n.name}  EXECUTE FRAME", n.cond
    if n.kind == "PCS":
        return f"{n.name}  PRECONDITIONS", ""
    if n.kind == "G":
        return f"{n.name}  FACT in {n.db}", n.cond
    if n.kind == "A":
        return f"{n.name}  ASSUMPTION {n.atype}", n.cond
    if n.kind == "PENDING":
        return f"rank {n.rank}  CRITICALITY (later)", n.cond
    if n.kind == "SC":
        return f"{n.name}  SHORTCUT, REPLACE {n.replace}", f"IF {n.cond}"
    if n.kind == "EXECUTE":
        return f"{n.name}  ACTION", n.cond
    return n.name or "?", n.cond


def _width(n: PlanNode) -> float:
    a, b = _labels(n)
    return max(len(a), len(b), 4) * CHAR + 14


class _Layout:
    """Places boxes: columns top-down, sub-plans to the right of the entries that need them."""

    def __init__(self) -> None:
        self.boxes: List[_Box] = []
        self.links: List[Tuple[List[Tuple[float, float]], bool]] = []   # (points, dashed)
        self.frames: List[Tuple[float, float, float, float, str]] = []   # dashed frames round shortcuts

    def box(self, n: PlanNode, x: float, y: float, dashed: bool) -> _Box:
        b = _Box(n, x, y, _width(n), dashed)
        self.boxes.append(b)
        return b

    def goal(self, n: PlanNode, x: float, y: float, dashed: bool = False) -> Tuple[float, float]:
        """A goal frame with what hangs below it; returns (right, bottom)."""
        b = self.box(n, x, y, dashed)
        right, bottom = x + b.w, y + BOX_H
        r, bt = self.below(b, n.children, x, y + ROW, dashed)
        return max(right, r), max(bottom, bt)

    def below(self, parent: _Box, kids: List[PlanNode], x: float, y: float, dashed: bool) -> Tuple[float, float]:
        """The children of a goal or OR box, side by side below it."""
        right, bottom = x, y
        cx = x
        for k in kids:
            px, py = parent.x + 10, parent.y + BOX_H
            self.links.append(([(px, py), (px, y - 8), (cx + 10, y - 8), (cx + 10, y)], dashed))
            r, bt = self.node(k, cx, y, dashed)
            right, bottom = max(right, r), max(bottom, bt)
            cx = r + GAP
        return right, bottom

    def ex(self, n: PlanNode, x: float, y: float, dashed: bool) -> Tuple[float, float]:
        """An EX frame, its PCS below, the entries below that; sub-plans to the right."""
        eb = self.box(n, x, y, dashed)
        pcs = n.children[0] if n.children and n.children[0].kind == "PCS" else None
        if pcs is None:
            return x + eb.w, y + BOX_H
        pb = self.box(pcs, x, y + ROW, dashed)
        self.links.append(([(x + 10, y + BOX_H), (x + 10, y + ROW)], dashed))
        entries = pcs.children
        sx = x + STACK_INDENT
        col_right = max([eb.x + eb.w, pb.x + pb.w] + [sx + _width(e) for e in entries])
        ey = y + 2 * ROW
        right, side_y = col_right, y   # sub-plans go right of the column, each below the one before
        spine = x + 8
        last_mid = pb.y + BOX_H
        for e in entries:
            b = self.box(e, sx, ey, dashed or e.kind == "SC")
            mid = ey + BOX_H / 2
            self.links.append(([(spine, last_mid), (spine, mid), (sx, mid)], dashed))
            last_mid = mid
            if e.kind in ("COND", "SC") and e.children:
                bx = col_right + GAP + 12
                by = max(ey, side_y)
                is_sc = dashed or e.kind == "SC"
                self.links.append(([(sx + b.w, mid), (bx - 12, mid), (bx - 12, by + BOX_H / 2),
                                    (bx, by + BOX_H / 2)], is_sc))
                r, bt = self.below_first(e.children, bx, by, is_sc)
                if e.kind == "SC":
                    self.frames.append((bx - 6, by - 6, r + 6 - (bx - 6), bt + 6 - (by - 6), e.name))
                    r, bt = r + 6, bt + 6
                right, side_y = max(right, r), bt + 16
            ey += ROW
        bottom = max(ey - ROW + BOX_H, side_y - 16)
        return right, bottom

    def below_first(self, kids: List[PlanNode], x: float, y: float, dashed: bool) -> Tuple[float, float]:
        """What a sub-plan entry hangs to its right: its EX column, or OR and its subplans."""
        right, bottom, cx = x, y, x
        for k in kids:
            r, bt = self.node(k, cx, y, dashed)
            right, bottom = max(right, r), max(bottom, bt)
            cx = r + GAP
        return right, bottom

    def node(self, k: PlanNode, x: float, y: float, dashed: bool) -> Tuple[float, float]:
        """One child drawn at (x, y): an EX with its column, an OR with its alternatives below, else a box."""
        if k.kind == "EX":
            return self.ex(k, x, y, dashed)
        b = self.box(k, x, y, dashed)
        if k.kind == "OR":
            r, bt = self.below(b, k.children, x, y + ROW, dashed)
            return max(r, x + b.w), bt
        return x + b.w, y + BOX_H


def _style(n: PlanNode) -> Tuple[str, str, str]:
    if n.kind == "COND":
        return NODE_STYLES["GOAL" if n.prefix() == "MG" else "SUBGOAL"]
    if n.kind in ("A", "PENDING"):
        fill = ASSUMPTION_COLOURS.get(n.atype, "#dddddd")
        return fill, "#5d6d7e", "#222222"
    return NODE_STYLES.get(n.kind, NODE_STYLES["OTHER"])


def render_plans(plans: Sequence[Tuple[str, PlanNode]], title: str = "") -> Canvas:
    """Draw each (heading, tree) one below the other, with a legend on top."""
    margin = 30
    legend_h = 74
    layouts = []
    y = margin + legend_h + 20
    width = 900.0
    for heading, root in plans:
        lay = _Layout()
        right, bottom = lay.goal(root, margin, y + 26)
        layouts.append((heading, y, lay))
        width = max(width, right + margin)
        y = bottom + 50
    c = Canvas(width, y, title=title or "plan")
    _legend(c, margin, margin)
    for heading, top, lay in layouts:
        c.text(margin, top + 10, heading, size=14, bold=True)
        _draw_layout(c, lay)
    return c


def _legend(c: Canvas, x: float, y: float) -> None:
    c.begin(class_="legend")
    c.text(x, y + 10, "Plan outline: goal frames (MG, PC) above their EXECUTE frame (EX), its preconditions (PCS) "
           "and their entries in order; a sub-plan hangs to the right", size=11)
    items = [("fact (G)", NODE_STYLES["G"][0], False), ("action", NODE_STYLES["EXECUTE"][0], False)]
    items += [(t.lower() + (" (rank 1, later)" if t == "CRITICALITY" else ""), ASSUMPTION_COLOURS[t], False)
              for t in ASSUMPTION_COLOURS]
    items += [("shortcut (SC)", "#ffffff", True)]
    cx = x
    for label, fill, dashed in items:
        c.rect(cx, y + 24, 18, 14, fill=fill, stroke=SHORTCUT_COLOUR if dashed else "#5d6d7e",
               dash=(4, 2) if dashed else None, width=1.5 if dashed else 1)
        c.text(cx + 24, y + 35, label, size=10.5)
        cx += 24 + len(label) * 6.4 + 18
    c.text(x, y + 60, "Assumptions are coloured by type; a rank-1 precondition left for execution is CRITICALITY. "
           "A shortcut's alternative plan is dashed.", size=10.5, fill="#444")
    c.end()


def _draw_layout(c: Canvas, lay: _Layout) -> None:
    for (x, y, w, h, name) in lay.frames:
        c.rect(x, y, w, h, fill="#fdf2f0", stroke=SHORTCUT_COLOUR, width=1.2, dash=(6, 4), rx=6,
               class_="shortcut-frame", data_shortcut=name)
    for pts, dashed in lay.links:
        c.polyline(pts, stroke=SHORTCUT_COLOUR if dashed else "#7f8c8d", width=1.3, dash=(5, 3) if dashed else None)
    for b in lay.boxes:
        n = b.node
        fill, stroke, ink = _style(n)
        sc = n.kind == "SC"
        c.begin(class_=f"node node-{n.kind.lower()}", data_frame=n.name, data_kind=n.kind,
                data_type=n.atype or None, data_dashed="true" if (b.dashed or sc) else None)
        c.rect(b.x, b.y, b.w, b.h, fill=fill, stroke=SHORTCUT_COLOUR if sc else stroke,
               width=1.8 if sc else 1.1, dash=(5, 3) if (b.dashed or sc) else None, rx=4)
        top, second = _labels(n)
        c.text(b.x + 7, b.y + 13, top, size=10, bold=True, mono=True, fill=ink)
        if second:
            c.text(b.x + 7, b.y + 26, second, size=10, mono=True, fill=ink)
        c.end()
