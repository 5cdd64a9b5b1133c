"""The domain files: Appendix I's floor plan and Appendix II's operators, as read and as loaded."""

import re
from thesis_paths import THESIS_DIR
from pathlib import Path

import pytest

from interpreter.lisp.data import Cons, Symbol
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.operators import initial_facts_from_forms, operators_from_forms

ROOT = Path(__file__).resolve().parent.parent
FLOOR_PLAN = ROOT / "domains" / "thesis-floor-plan.lisp"
OPERATORS = ROOT / "domains" / "boxes-and-rooms.lisp"
FACTS_LIB = ROOT / "lib" / "facts.lisp"
APPENDIX_1 = THESIS_DIR / "appendix-1.lisp"

ROBOT = "HAIRRY-REASONER"


def read_file(path: Path) -> list:
    """Every form of a file, read with its name for positions."""
    return read_all(path.read_text(), str(path))


@pytest.fixture(scope="module")
def floor():
    """The facts the floor plan files in INITIAL."""
    return initial_facts_from_forms(read_file(FLOOR_PLAN))


@pytest.fixture(scope="module")
def operators():
    """The operators of the domain file."""
    return operators_from_forms(read_file(OPERATORS))


def of_kind(facts, head, last=None):
    """The facts with predicate `head` (and last element `last`, if given), as Python lists."""
    rows = [list(f) for f in facts if f.car == head]
    return [r for r in rows if last is None or r[-1] == last]


# ---------------------------------------------------------------------------
# The floor plan (Appendix I)
# ---------------------------------------------------------------------------


def test_floor_plan_counts(floor):
    assert len(of_kind(floor, "TYPE", "ROOM")) == 14
    assert len(of_kind(floor, "TYPE", "DOOR")) == 25
    assert len(of_kind(floor, "TYPE", "OBJECT")) == 8
    assert len(of_kind(floor, "PUSHABLE")) == 8
    assert len(of_kind(floor, "OPEN-INTO")) == 25
    assert len(of_kind(floor, "CONNECTS")) == 50


def test_floor_plan_is_the_cleaned_appendix(floor):
    source = read_all(APPENDIX_1.read_text(), str(APPENDIX_1))
    assert len(floor) == len(set(floor)) == len(source)
    assert set(floor) == set(source)
    # Same order within each kind, as the header promises.
    for head in ("TYPE", "INROOM", "CONNECTS", "OPEN-INTO", "PUSHABLE"):
        assert of_kind(floor, head) == of_kind(source, head)


def test_robot_and_boxes(floor):
    rooms = {r[1] for r in of_kind(floor, "TYPE", "ROOM")}
    boxes = {r[1] for r in of_kind(floor, "TYPE", "OBJECT")}
    where = {r[1]: r[2] for r in of_kind(floor, "INROOM")}
    assert where[ROBOT] == "R4"
    assert set(where) == boxes | {ROBOT}
    assert set(where.values()) <= rooms
    assert {r[1] for r in of_kind(floor, "PUSHABLE")} == boxes
    assert ROBOT not in boxes


def test_connects_is_symmetric_and_names_its_rooms(floor):
    doors = {r[1] for r in of_kind(floor, "TYPE", "DOOR")}
    rooms = {r[1] for r in of_kind(floor, "TYPE", "ROOM")}
    pairs = {(d, a, b) for _, d, a, b in of_kind(floor, "CONNECTS")}
    assert {d for d, _, _ in pairs} == doors
    for d, a, b in pairs:
        assert (d, b, a) in pairs
        assert {a, b} <= rooms and a != b
    for d in doors:
        joined = {a for e, a, _ in pairs if e == d}
        # Each door joins exactly two rooms, and is named after them (D4-7 joins R4 and R7).
        assert joined == {"R" + n for n in re.fullmatch(r"D(\d+)-(\d+)", d).groups()}


def test_every_door_opens_into_one_of_its_rooms(floor):
    rooms_of = {}
    for _, d, a, b in of_kind(floor, "CONNECTS"):
        rooms_of.setdefault(d, set()).update((a, b))
    into = of_kind(floor, "OPEN-INTO")
    assert sorted(d for _, d, _ in into) == sorted(rooms_of)
    for _, d, r in into:
        assert r in rooms_of[d]


def test_floor_plan_uses_add_facts_and_loads_the_helper():
    forms = read_file(FLOOR_PLAN)
    assert to_string(forms[0]) == '(LOAD "../lib/facts.lisp")'
    assert all(f.car == "ADD-FACTS" and f.cdr.car == "INITIAL" for f in forms[1:])
    (defun,) = read_file(FACTS_LIB)
    assert to_string(defun).startswith("(DEFUN ADD-FACTS (CONTEXT FACTS)")


# ---------------------------------------------------------------------------
# The operators (Appendix II)
# ---------------------------------------------------------------------------

# name, goal pattern, action form: as printed, with the scan's errors fixed.
OPERATOR_TABLE = [
    ("TO-NRB", "(NEXTTO HAIRRY-REASONER (!R ?BX BOX?))", "(GOTOB =?BX)"),
    ("TO-NRD", "(NEXTTO HAIRRY-REASONER (!R ?DX DOOR?))", "(GOTOD =?DX)"),
    ("TO-AR", "(AT HAIRRY-REASONER ?X ?Y)", "(GOTOL =?X =?Y)"),
    ("TO-NBB-1", "(NEXTTO (!R ?BX BOX?) (!R ?BY BOX?))", "(PUSHB =?BX =?BY)"),
    ("TO-NBB-2", "(NEXTTO (!R ?BY BOX?) (!R ?BX BOX?))", "(PUSHB =?BX =?BY)"),
    ("TO-NBD", "(NEXTTO (!R ?BX BOX?) (!R ?DX DOOR?))", "(PUSHD =?BX =?DX)"),
    ("TO-AB", "(AT (!R ?BX BOX?) ?X ?Y)", "(PUSHL =?BX =?X =?Y)"),
    ("TO-IRR", "(INROOM HAIRRY-REASONER (!R ?RX ROOM?))", "(GOTHRUDR =?DX =?RX)"),
    ("TO-IBR", "(INROOM (!R ?BX BOX?) (!R ?RX ROOM?))", "(PUSHTHRUDR =?BX =?DX =?RX)"),
    ("TO-SDO", "(STATE (!R ?DX DOOR?) OPEN)", "(OPEN =?DX)"),
    ("TO-SDC", "(STATE (!R ?DX DOOR?) CLOSED)", "(CLOSE =?DX)"),
]


def test_operator_names_patterns_and_actions(operators):
    got = [(str(op.name), to_string(op.pattern), to_string(op.action)) for op in operators]
    assert got == OPERATOR_TABLE
    # Eleven methods, ten actions: TO-NBB-1 and TO-NBB-2 are one PUSHB for the two orders of a goal.
    assert len({op.action.car for op in operators}) == 10


def my_sections(path: Path) -> list:
    """The forms of `path` above its "Ranks" section (the planner's sections follow it)."""
    forms = read_file(path)
    lines = path.read_text().splitlines()
    end = next((i + 1 for i, line in enumerate(lines) if line.startswith(";;; Ranks")), len(lines) + 1)
    return [f for f in forms if f.pos.line < end]


def test_every_operator_form_is_filed_under_to():
    methods = [f for f in my_sections(OPERATORS) if f.car == "ADD"]
    assert len(methods) == len(OPERATOR_TABLE)
    for form in methods:
        assert to_string(form.cdr.car).startswith("(QUOTE (IF-NEEDED ")
        assert to_string(form.cdr.cdr.car) == "(QUOTE TO)"


def figure_6_1_rank(cond):
    """The rank Figure 6-1 gives a condition (it depends on the predicate and on the object)."""
    head, first = cond.car, cond.cdr.car
    if head in ("TYPE", "CONNECTS", "PUSHABLE", "LOCINROOM", "OPEN-INTO"):
        return 5
    if head == "INROOM":
        return 2 if first == ROBOT else 4
    if head == "STATE":
        return 4
    if head in ("NEXTTO", "AT"):
        return 1 if first == ROBOT else 3
    raise AssertionError(f"no rank for {to_string(cond)}")


def test_ranks_are_figure_6_1s(operators):
    # The repaired rank numbers agree with Figure 6-1 everywhere but TO-AB's two
    # NEXTTO deletions, which Appendix II prints as 4.
    odd = []
    for op in operators:
        for clause in ("preconditions", "deletions", "additions"):
            for rank, cond in getattr(op, clause):
                if rank != figure_6_1_rank(cond):
                    odd.append((str(op.name), clause, rank, to_string(cond)))
    assert odd == [("TO-AB", "deletions", 4, "(NEXTTO =?BX ?)"),
                   ("TO-AB", "deletions", 4, "(NEXTTO ? =?BX)")]


def test_no_operator_alters_a_rank_5_fact(operators):
    # Figure 6-1's rank 5 is "cannot be altered by an operator".
    for op in operators:
        for _, form in op.deletions + op.additions:
            assert figure_6_1_rank(form) < 5, (op.name, to_string(form))


def symbols(x):
    """Every symbol inside x."""
    if type(x) is Symbol:
        yield x
    elif type(x) is Cons:
        for y in x:
            yield from symbols(y)


def variables(x, prefix):
    """The bare names of the variables written with `prefix` (?X or =?X) inside x."""
    out = []
    for s in symbols(x):
        if prefix == "?" and s[:1] == "?" and len(s) > 1:
            out.append(s[1:])
        elif prefix == "=?" and s[:2] == "=?":
            out.append(s[2:])
    return out


def test_every_value_is_bound_before_it_is_used(operators):
    # A =?X reads a value: the goal pattern, the action or an earlier ?X must have bound it.
    for op in operators:
        bound = set(variables(op.pattern, "?"))
        assert set(variables(op.action, "=?")) <= bound | set(op.vars), op.name
        for _, cond in op.preconditions:
            assert set(variables(cond, "=?")) <= bound, (op.name, to_string(cond))
            bound |= set(variables(cond, "?"))
        # The declared local variables are exactly those the preconditions bind.
        assert set(op.vars) == bound - set(variables(op.pattern, "?")), op.name
        for _, form in op.deletions + op.additions:
            assert set(variables(form, "=?")) <= bound, (op.name, to_string(form))
            assert variables(form, "?") == [], (op.name, to_string(form))


def test_no_scanning_error_is_left(operators):
    vocabulary = {"NEXTTO", "INROOM", "AT", "STATE", "TYPE", "CONNECTS", "OPEN-INTO", "LOCINROOM",
                  "DOOR", "OPEN", "CLOSED", ROBOT, "!R", "BOX?", "DOOR?", "ROOM?", "?"}
    for op in operators:
        for part in (op.pattern, op.preconditions, op.deletions, op.additions):
            forms = part if isinstance(part, tuple) else [(None, part)]
            for _, form in forms:
                for s in symbols(form):
                    assert s in vocabulary or re.fullmatch(r"=?\?[A-Z]+", s), (op.name, s)
        # (AT x ? ?) always has two places.
        for _, form in op.deletions:
            if form.car == "AT":
                assert len(list(form)) == 4, op.name


def test_each_scan_repair_is_marked():
    text = OPERATORS.read_text()
    for printed in ("HAIRRY-REA fixed", "TO -IRR fixed", "(!R ?EX BOX?) fixed", "('R ?BY BOX?)",
                    "NEXTIO fixed", "HAIRRY~REASONER fixed", "(AT HAIRRY-REASONER ?) fixed",
                    "= ?BX", "(ADD (IF-NEEDED fixed", "TO) fixed to 'TO)", "'TO) is lost"):
        assert printed in text, printed
    assert "(ACTION (GOTOB =?BX))" in text


@pytest.mark.parametrize("path", [FLOOR_PLAN, OPERATORS, FACTS_LIB], ids=lambda p: p.name)
def test_house_style(path):
    # A header comment, `;;; ====` section rules, and a comment line before each definition.
    lines = path.read_text().splitlines()
    assert lines[0].startswith(";;; ")
    assert any(line.startswith(";;; ====") for line in lines)
    for form in my_sections(path):
        if form.car == "LOAD":
            continue
        above = lines[form.pos.line - 2].strip()
        assert above.startswith(";;"), f"{path.name}:{form.pos.line}: no comment above"


def test_sections_for_the_planner_owner():
    # A section title is a line between two `;;; ====` rules; the planner's four follow ours.
    lines = OPERATORS.read_text().splitlines()
    titles = [lines[i].split(" (")[0] for i in range(1, len(lines) - 1)
              if lines[i - 1].startswith(";;; ====") and lines[i + 1].startswith(";;; ====")]
    wanted = iter(titles)
    for title in (";;; Type predicates", ";;; Operators", ";;; Ranks", ";;; Unknown theorems",
                  ";;; Observation environments", ";;; Assumption programs"):
        assert title in wanted, title


# ---------------------------------------------------------------------------
# Loaded into an interpreter (needs the evaluator and the CONNIVER layer)
# ---------------------------------------------------------------------------


def new_interpreter():
    """A fresh Interpreter with the CONNIVER layer."""
    from interpreter.conniver import Interpreter

    return Interpreter()


@pytest.fixture(scope="module")
def loaded():
    """An Interpreter with the floor plan, the type predicates and the operators loaded."""
    interp = new_interpreter()
    interp.load(str(FLOOR_PLAN))
    # Only this file's first sections, so that these tests do not hang on the planner's.
    for form in my_sections(OPERATORS):
        interp.eval(form)
    return interp


def test_whole_domain_loads():
    interp = new_interpreter()
    interp.load(str(FLOOR_PLAN))
    interp.load(str(OPERATORS))
    assert {str(m.name) for m in interp.db.methods("TO")} >= {name for name, _, _ in OPERATOR_TABLE}


@pytest.mark.slow
def test_loaded_floor_plan_answers_here(loaded):
    assert loaded.eval_text("(HERE '(INROOM BOX6 ?R) INITIAL)") is not None
    assert loaded.db.here(read_all("(INROOM BOX6 ?R)")[0], loaded.db.named("INITIAL")) == {"R": "R11"}


@pytest.mark.parametrize("call, truth", [
    ("(BOX? 'BOX3)", True), ("(BOX? 'HAIRRY-REASONER)", False), ("(BOX? 'D4-7)", False),
    ("(DOOR? 'D4-7)", True), ("(DOOR? 'R4)", False), ("(ROOM? 'R4)", True), ("(ROOM? 'BOX3)", False),
])
def test_loaded_type_predicates(loaded, call, truth):
    assert (loaded.eval_text(call) is not None) is truth


def test_loaded_methods_are_filed_under_to(loaded):
    names = [str(m.name) for m in loaded.db.methods("TO")]
    assert sorted(names) == sorted(name for name, _, _ in OPERATOR_TABLE)
