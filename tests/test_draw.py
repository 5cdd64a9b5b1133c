"""Pictures (issue 7): `hairry draw floor` and `hairry draw plan`, and the text tree of a plan."""

import json
import random
import re
import xml.etree.ElementTree as ET

import pytest

import hy  # noqa: F401  -- the planning system is written in Hy
from interpreter.cli.main import main
from interpreter.draw import Floor, RunTrace, grid_layout, parse_outline, plan_tree_text, render_floor
from interpreter.draw.floor import STATE_COLOURS, trace_moves
from interpreter.draw.plantree import ASSUMPTION_COLOURS
from interpreter.draw.svg import Canvas, dashed
from interpreter.cli.draw import draw_floor, draw_plans
from interpreter.lisp.paths import domains_dir
from interpreter.lisp.reader import read_all

DOMAINS = domains_dir()

SVG = "{http://www.w3.org/2000/svg}"


def parse(canvas_or_text):
    """The SVG's root element (fails on a document that is not well formed)."""
    text = canvas_or_text if isinstance(canvas_or_text, str) else canvas_or_text.svg()
    return ET.fromstring(text.encode("utf-8"))


def groups(root, cls):
    """The <g> elements whose class list holds `cls`."""
    return [g for g in root.iter(SVG + "g") if cls in g.get("class", "").split()]


def texts(root):
    return [t.text for t in root.iter(SVG + "text")]


@pytest.fixture(scope="module")
def thesis_floor():
    from interpreter.planner.session import Session
    return Floor.from_facts(Session().initial().facts())


# ---------------------------------------------------------------------------
# The thesis's floor plan
# ---------------------------------------------------------------------------


def test_thesis_floor_is_read_from_the_domain(thesis_floor):
    f = thesis_floor
    assert len(f.rooms) == 14 and len(f.doors) == 25 and len(f.boxes()) == 8
    assert f.where["HAIRRY-REASONER"] == "R4" and f.where["BOX6"] == "R11"
    assert f.doors["D13-16"] == ("R13", "R16") and f.opens_into["D13-16"] == "R16"


def test_thesis_floor_svg_is_well_formed_and_names_every_room_and_door(thesis_floor):
    root = parse(draw_floor())
    words = texts(root)
    for room in thesis_floor.rooms:
        assert room in words
    for door in thesis_floor.doors:
        assert door in words
    assert {g.get("data-room") for g in groups(root, "room")} == set(thesis_floor.rooms)
    doors = {g.get("data-door"): g for g in groups(root, "door")}
    assert set(doors) == set(thesis_floor.doors)
    for d, g in doors.items():
        assert g.get("data-opens-into") == thesis_floor.opens_into[d]
        assert g.get("data-state") == "unknown"   # the thesis's model knows no door's state
    assert {g.get("data-box") for g in groups(root, "box")} == set(thesis_floor.boxes())
    assert len(groups(root, "robot")) == 1


def test_thesis_layout_puts_rooms_next_to_the_rooms_they_open_onto(thesis_floor):
    cells = grid_layout(thesis_floor.rooms, thesis_floor.pairs(), "R4")
    assert len(set(cells.values())) == 14
    near = [max(abs(cells[a][0] - cells[b][0]), abs(cells[a][1] - cells[b][1])) == 1
            for a, b in thesis_floor.pairs()]
    assert all(near)    # every door joins two neighbouring cells
    assert cells == grid_layout(thesis_floor.rooms, thesis_floor.pairs(), "R4")   # deterministic


def test_world_file_gives_the_doors_states():
    root = parse(draw_floor(world=f"{DOMAINS}/worlds/example-1.lisp"))
    state = {g.get("data-door"): g.get("data-state") for g in groups(root, "door")}
    assert state["D4-7"] == "open" and state["D11-15"] == "open"
    assert state["D4-11"] == "closed"                 # not listed: closed
    assert set(state.values()) == {"open", "closed"}


# ---------------------------------------------------------------------------
# Example I's run over it
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def example_1():
    """Example I run once: (RunResult, its JSON object)."""
    from interpreter.cli.solve import example_spec, solve
    goals, world = example_spec("1")
    result = solve(goals, None, world, None, None)
    return result, result.as_json()


@pytest.mark.slow
def test_run_overlay_numbers_one_step_per_robot_move(example_1, thesis_floor, tmp_path):
    result, obj = example_1
    moves = [n for n, a in enumerate(obj["actions"], 1) if a.split()[0] in ("GOTHRUDR", "PUSHTHRUDR")]
    assert moves
    path = tmp_path / "run.json"
    path.write_text(json.dumps(obj))
    root = parse(draw_floor(run=str(path)))
    steps = groups(root, "step")
    assert [int(g.get("data-action")) for g in steps] == moves
    for g in steps:   # the number is written in the step, and the step goes into the action's room
        n = int(g.get("data-action"))
        assert g.find(SVG + "text").text == str(n)
        assert g.get("data-to") == obj["actions"][n - 1].split()[-1]
    pushed = {a.split()[1] for a in obj["actions"] if a.startswith("PUSHTHRUDR")}
    assert {g.get("data-box") for g in groups(root, "box-path")} == pushed
    asked = {q["fact"].strip("()").split()[1] for q in obj["questions"] if q["fact"].startswith("(STATE")}
    rings = {g.get("data-door"): g.get("data-answer") for g in root.iter(SVG + "circle") if g.get("class") == "asked"}
    assert set(rings) == asked
    for q in obj["questions"]:
        if q["fact"].startswith("(STATE") and q["fact"].endswith("OPEN)"):
            assert rings[q["fact"].split()[1]] == ("open" if q["answer"] else "closed")
    # The robot ends where its last move took it.
    assert len(groups(root, "robot-end")) == (1 if moves and obj["actions"][moves[-1] - 1].split()[-1] != "R4" else 0)


@pytest.mark.slow
def test_run_from_a_result_and_from_its_json_agree(example_1, thesis_floor):
    result, obj = example_1
    a, b = RunTrace.from_result(result), RunTrace.from_json(obj)
    assert a.actions == b.actions and a.questions == b.questions
    moves = trace_moves(thesis_floor, a)
    # Each move leaves the room the one before entered.
    here = "R4"
    for mv in moves:
        assert mv.src == here
        here = mv.dst


def test_run_from_a_transcript():
    text = ("HAIRRY-REASONER IN ROOM R4\nIS (STATE D4-7 OPEN) ?\n>>> yes\n(STATE D4-7 OPEN)\n"
            "6:40:41 *****EXECUTE ACTION: GOTOD D4-7\n*****EXECUTE ACTION: GOTHRUDR D4-7 R7\n"
            "HAIRRY-REASONER IN ROOM R7\nIS (STATE D6-7 OPEN) ?\n>>> no\n")
    t = RunTrace.from_transcript(text)
    assert t.actions == [["GOTOD", "D4-7"], ["GOTHRUDR", "D4-7", "R7"]]
    assert t.questions == [("R4", ["STATE", "D4-7", "OPEN"], True), ("R7", ["STATE", "D6-7", "OPEN"], False)]


def test_known_states_follow_answers_then_actions(thesis_floor):
    from interpreter.draw.floor import known_states
    t = RunTrace([["OPEN", "D6-7"], ["CLOSE", "D4-7"]],
                 [("R4", ["STATE", "D4-7", "OPEN"], True), ("R7", ["STATE", "D6-7", "OPEN"], False),
                  ("R4", ["STATE", "D3-4", "OPEN"], True)])
    s = known_states(thesis_floor, t)
    assert s == {"D4-7": "closed", "D6-7": "open", "D3-4": "open"}
    root = parse(render_floor(thesis_floor, t))
    state = {g.get("data-door"): g.get("data-state") for g in groups(root, "door")}
    assert state["D6-7"] == "open" and state["D4-7"] == "closed" and state["D1-2"] == "unknown"


# ---------------------------------------------------------------------------
# A generated plan of 200 rooms
# ---------------------------------------------------------------------------


def grid_floor_text(cols, rows, boxes=12, seed=7, keep=0.85):
    """A floor plan in the thesis's format: rooms on a grid, most neighbours joined by a door."""
    rng = random.Random(seed)
    n = cols * rows

    def name(i):
        return f"R{i + 1}"
    facts = [f"(TYPE {name(i)} ROOM)" for i in range(n)]
    doors = []
    for r in range(rows):
        for c in range(cols):
            i = r * cols + c
            for j in ([i + 1] if c + 1 < cols else []) + ([i + cols] if r + 1 < rows else []):
                if rng.random() < keep or r == 0 or c == 0:   # the first row and column keep it connected
                    doors.append((i, j))
    for i, j in doors:
        d = f"D{i + 1}-{j + 1}"
        facts += [f"(TYPE {d} DOOR)", f"(CONNECTS {d} {name(i)} {name(j)})", f"(CONNECTS {d} {name(j)} {name(i)})",
                  f"(OPEN-INTO {d} {name(rng.choice((i, j)))})"]
    for k in range(boxes):
        facts += [f"(TYPE BOX{k + 1} OBJECT)", f"(PUSHABLE BOX{k + 1})",
                  f"(INROOM BOX{k + 1} {name(rng.randrange(n))})"]
    facts.append(f"(INROOM HAIRRY-REASONER {name(0)})")
    text = '(LOAD "facts.lisp")\n(ADD-FACTS INITIAL\n  \'(' + "\n    ".join(facts) + "))\n"
    return text, [name(i) for i in range(n)], [f"D{i + 1}-{j + 1}" for i, j in doors]


def rects(root):
    """(room, x, y, w, h) of every room."""
    out = []
    for g in groups(root, "room"):
        r = g.find(SVG + "rect")
        out.append((g.get("data-room"), float(r.get("x")), float(r.get("y")),
                    float(r.get("width")), float(r.get("height"))))
    return out


@pytest.mark.slow
def test_200_room_plan_renders_without_overlapping_rooms(tmp_path):
    text, rooms, doors = grid_floor_text(20, 10)
    path = tmp_path / "floor-200.lisp"
    path.write_text(text)
    # Its speed is bench/bench_sizes.py's (timed unit tests are against our rules).
    canvas = draw_floor(domain=[str(path)])
    root = parse(canvas.svg())
    rs = rects(root)
    assert sorted(r[0] for r in rs) == sorted(rooms)
    for i in range(len(rs)):
        _, x1, y1, w1, h1 = rs[i]
        assert 0 <= x1 and x1 + w1 <= canvas.width and 0 <= y1 and y1 + h1 <= canvas.height
        for _, x2, y2, w2, h2 in rs[i + 1:]:
            assert x1 + w1 <= x2 or x2 + w2 <= x1 or y1 + h1 <= y2 or y2 + h2 <= y1
    words = set(texts(root))
    assert set(rooms) <= words and set(doors) <= words


def test_grid_plan_comes_out_as_a_grid():
    # A full 12 x 12 grid: nearly every door joins two neighbouring cells.
    rooms = [f"R{i}" for i in range(144)]
    pairs = [(rooms[i], rooms[i + 1]) for i in range(144) if i % 12 != 11]
    pairs += [(rooms[i], rooms[i + 12]) for i in range(132)]
    cells = grid_layout(rooms, pairs, rooms[0])
    assert len(set(cells.values())) == 144
    near = sum(max(abs(cells[a][0] - cells[b][0]), abs(cells[a][1] - cells[b][1])) == 1 for a, b in pairs)
    assert near / len(pairs) > 0.9


def test_layout_of_disconnected_and_tiny_plans():
    cells = grid_layout(["A", "B", "C", "D", "E"], [("A", "B"), ("C", "D")], "A")
    assert len(set(cells.values())) == 5
    assert grid_layout([], []) == {}


# ---------------------------------------------------------------------------
# Plans
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def box6_plan():
    """(canvas, text tree, outline datum) of the plan for (INROOM BOX6 R16)."""
    from interpreter.draw.plantree import frame_goals
    from interpreter.planner.session import Session
    from interpreter.cli.plan import parse_goals
    s = Session()
    alts = s.plan_goal(parse_goals(["(INROOM BOX6 R16)"])[0])
    outline = s.outline(alts)
    canvas, _ = draw_plans(["(INROOM BOX6 R16)"])
    return canvas, plan_tree_text(outline, frame_goals(alts)), outline


def frames_of(datum, out=None):
    """Every frame name in an outline: the first element of (NAME PROG|FACT|ASSUMPTION|IF|ACTION ...)."""
    out = [] if out is None else out
    items = []
    x = datum
    while x is not None and hasattr(x, "car"):
        items.append(x.car)
        x = x.cdr
    if len(items) >= 2 and isinstance(items[0], str) and str(items[1]) in ("PROG", "FACT", "ASSUMPTION", "IF",
                                                                          "ACTION"):
        out.append(str(items[0]))
    for i in items:
        if hasattr(i, "car"):
            frames_of(i, out)
    return out


def test_plan_tree_svg_dashes_the_shortcut_and_colours_assumptions(box6_plan):
    canvas, _, _ = box6_plan
    root = parse(canvas)
    nodes = groups(root, "node")
    sc = [g for g in nodes if g.get("data-kind") == "SC"]
    assert sc
    for g in sc:
        assert g.find(SVG + "rect").get("stroke-dasharray")
        assert any(t.startswith("IF (STATE") for t in texts(g))
    assert groups(root, "shortcut-frame") or root.findall(f".//{SVG}rect[@class='shortcut-frame']")
    seen = set()
    for g in nodes:
        t = g.get("data-type")
        if g.get("data-kind") in ("A", "PENDING"):
            assert g.find(SVG + "rect").get("fill") == ASSUMPTION_COLOURS[t]
            seen.add(t)
    assert {"LOGIC", "DOMINANCE", "LINKAGE", "CRITICALITY"} <= seen
    kinds = {g.get("data-kind") for g in nodes}
    assert {"COND", "EX", "PCS", "G", "A", "SC", "EXECUTE"} <= kinds
    # The nodes inside the shortcut's alternative are dashed too; the main plan's are not.
    main = [g for g in nodes if g.get("data-frame") == "MG1"]
    assert main and not main[0].find(SVG + "rect").get("stroke-dasharray")


def test_plan_tree_text_lists_every_frame(box6_plan):
    _, text, outline = box6_plan
    lines = text.splitlines()
    assert lines[0] == "MG1 (INROOM BOX6 R16)"
    assert lines[1].startswith("  EX2 PUSHTHRUDR BOX6 ")
    words = set(re.findall(r"[A-Z]+\d+", text))
    frames = frames_of(outline)
    assert frames and set(frames) <= words
    assert any(re.match(r"^ +A\d+ LOGIC \(STATE ", l) for l in lines)
    assert any(re.match(r"^ +G\d+ FACT \(CONNECTS ", l) for l in lines)
    assert any(re.match(r"^ +SC\d+ IF \(STATE .*\) REPLACE MG1$", l) for l in lines)


OUTLINE = """
(MG23 PROG
 (OR (EX26 PROG (PCS27 PROG (G28 FACT (INROOM BOX6 R11) INITIAL)
                            (A29 ASSUMPTION (STATE D1-2 OPEN) OBSERVATION)
                            (1 (NEXTTO HAIRRY-REASONER BOX6))
                            (EXECUTE30 ACTION (PUSHB BOX6 BOX1))))
     (EX31 PROG (PCS32 PROG (PC33 PROG (EX34 PROG (PCS35 PROG (EXECUTE36 ACTION (GOTHRUDR D1-2 R2)))))
                            (SC37 IF (STATE D2-3 OPEN) (REPLACE MG23 (EX38 PROG (PCS39 PROG
                                     (EXECUTE40 ACTION (GOTHRUDR D2-3 R2))))))
                            (EXECUTE41 ACTION (PUSHB BOX1 BOX6))))))
"""


def test_plan_tree_text_of_or_and_shortcut():
    outline = read_all(OUTLINE, "<outline>")[0]
    text = plan_tree_text(outline, {"MG23": "(NEXTTO BOX6 BOX1)", "PC33": "(INROOM HAIRRY-REASONER R2)"})
    assert text.splitlines() == [
        "MG23 (NEXTTO BOX6 BOX1)",
        "  OR (2 subplans)",
        "    EX26 PUSHB BOX6 BOX1  [PCS27 EXECUTE30]",
        "      G28 FACT (INROOM BOX6 R11) INITIAL",
        "      A29 OBSERVATION (STATE D1-2 OPEN)",
        "      1. CRITICALITY (NEXTTO HAIRRY-REASONER BOX6)",
        "    EX31 PUSHB BOX1 BOX6  [PCS32 EXECUTE41]",
        "      PC33 (INROOM HAIRRY-REASONER R2)",
        "        EX34 GOTHRUDR D1-2 R2  [PCS35 EXECUTE36]",
        "      SC37 IF (STATE D2-3 OPEN) REPLACE MG23",
        "        EX38 GOTHRUDR D2-3 R2  [PCS39 EXECUTE40]",
    ]
    # The main goal alone may be given in place of the mapping.
    assert plan_tree_text(outline, "(NEXTTO BOX6 BOX1)").splitlines()[0] == "MG23 (NEXTTO BOX6 BOX1)"
    tree = parse_outline(outline)
    assert [n.kind for n in tree.walk()][:3] == ["COND", "OR", "EX"]
    from interpreter.draw.plantree import render_plans
    root = parse(render_plans([("or", tree)]))
    assert len([g for g in groups(root, "node") if g.get("data-kind") == "OR"]) == 1
    assert [g.get("data-dashed") for g in groups(root, "node") if g.get("data-frame") == "EX38"] == ["true"]


# ---------------------------------------------------------------------------
# The command line and the canvas
# ---------------------------------------------------------------------------


def test_cli_draws_floor_and_plan(tmp_path, capsys):
    out = tmp_path / "small.svg"
    assert main(["draw", "floor", "--domain", f"{DOMAINS}/boxes-and-rooms.lisp",
                 "--domain", f"{DOMAINS}/small-floor-plan.lisp", str(out)]) == 0
    root = parse(out.read_text())
    assert {g.get("data-room") for g in groups(root, "room")} == {"RA", "RB", "RC", "RD", "RE"}
    plan = tmp_path / "plan.svg"
    assert main(["draw", "plan", "(INROOM CRATE1 RB)", "--domain", f"{DOMAINS}/boxes-and-rooms.lisp",
                 "--domain", f"{DOMAINS}/small-floor-plan.lisp", "--text", str(plan)]) == 0
    parse(plan.read_text())
    assert capsys.readouterr().out.startswith("MG1 (INROOM CRATE1 RB)\n")


def test_cli_errors(tmp_path, capsys):
    assert main(["draw", "floor", "--run", str(tmp_path / "missing.json"), str(tmp_path / "x.svg")]) == 66
    assert main(["draw", "floor", "--example", "1", "--domain", f"{DOMAINS}/small-floor-plan.lisp",
                 str(tmp_path / "x.svg")]) != 0
    assert main(["draw"]) == 64
    assert main(["draw", "plan", str(tmp_path / "x.svg")]) == 64   # no goal
    capsys.readouterr()


def test_png_output(tmp_path):
    pytest.importorskip("PIL")
    out = tmp_path / "small.png"
    assert main(["draw", "floor", "--domain", f"{DOMAINS}/boxes-and-rooms.lisp",
                 "--domain", f"{DOMAINS}/small-floor-plan.lisp", str(out)]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    from PIL import Image
    with Image.open(out) as im:
        assert im.size[0] > 800 and im.size[1] > 400
        assert len(im.convert("RGB").getcolors(maxcolors=1 << 20) or []) > 10   # not blank


def test_canvas_escapes_text_and_dashes():
    c = Canvas(100, 50, title="a < b & c")
    c.begin(class_="g", data_x='say "hi"')
    c.text(5, 20, "<R1> & D1-2", halo=True)
    c.rect(1, 1, 10, 10, dash=(2, 2))
    c.end()
    c.arc(50, 25, 10, 0, 90)
    root = parse(c)
    assert texts(root) == ["<R1> & D1-2"]
    assert groups(root, "g")[0].get("data-x") == 'say "hi"'
    pieces = dashed([(0, 0), (10, 0)], (2, 3))
    assert [(round(p[0][0], 6), round(p[-1][0], 6)) for p in pieces] == [(0, 2), (5, 7)]
    assert STATE_COLOURS["open"] != STATE_COLOURS["closed"] != STATE_COLOURS["unknown"]
