"""The simulated real world: replaying the thesis's two runs, refusing illegal actions and bad worlds."""

import re
from thesis_paths import THESIS_DIR
from pathlib import Path

import pytest

from interpreter.lisp.errors import HairryError
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.operators import OperatorError, initial_facts_from_forms, operators_from_forms
from interpreter.world.simulator import ActionRefused, World, WorldError

ROOT = Path(__file__).resolve().parent.parent
DOMAINS = ROOT / "domains"
THESIS = THESIS_DIR

GOALS = ["(NEXTTO BOX5 BOX2)", "(NEXTTO BOX4 BOX2)", "(NEXTTO BOX6 BOX1)",
         "(STATE D6-7 CLOSED)", "(INROOM BOX3 R5)"]


def datum(text: str):
    """The one datum of `text`."""
    (x,) = read_all(text, "<test>")
    return x


def read_file(path: Path) -> list:
    """Every form of a file."""
    return read_all(path.read_text(), str(path))


@pytest.fixture(scope="module")
def floor():
    """The floor plan's INITIAL facts."""
    return initial_facts_from_forms(read_file(DOMAINS / "thesis-floor-plan.lisp"))


@pytest.fixture(scope="module")
def operators():
    """Appendix II's operators."""
    return operators_from_forms(read_file(DOMAINS / "boxes-and-rooms.lisp"))


def world(floor, example: int) -> World:
    """A fresh real world of Example I or II."""
    return World.from_file(DOMAINS / "worlds" / f"example-{example}.lisp", floor)


def transcript(example: int) -> list:
    """The events of a run's cleaned transcript, notes dropped: (line number, text)."""
    path = THESIS / f"example-{example}.transcript"
    return [(n, line.split("\t", 1)[1]) for n, line in enumerate(path.read_text().splitlines(), 1)
            if line and not line.startswith(";;")]


def review(example: int) -> list:
    """The actions of the run's REVIEW OF PLAN EXECUTED, in order."""
    return [m.group(1) for _, text in transcript(example)
            if (m := re.fullmatch(r"\(\d+\) (.*)", text))]


# ---------------------------------------------------------------------------
# Replaying the runs of section 9
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("example, count", [(1, 42), (2, 40)])
def test_review_is_the_executed_actions(example, count):
    executed = [text.split(": ", 1)[1] for _, text in transcript(example)
                if text.startswith("*****EXECUTE ACTION: ")]
    assert review(example) == executed
    assert len(executed) == count


@pytest.mark.slow
@pytest.mark.parametrize("example", [1, 2])
def test_replay_reaches_the_goals(floor, operators, example):
    w = world(floor, example)
    for action in review(example):
        w.execute(datum(f"({action})"), operators)
    assert [to_string(a) for a in w.executed] == [f"({a})" for a in review(example)]
    for goal in GOALS:
        assert w.holds(datum(goal)), goal


@pytest.mark.parametrize("example", [1, 2])
def test_replay_gives_every_answer_of_the_run(floor, operators, example):
    # Each "IS fact ?" is answered as the person answered it, at that point of the run.
    w = world(floor, example)
    events = transcript(example)
    asked = 0
    for i, (n, text) in enumerate(events):
        if text.startswith("*****EXECUTE ACTION: "):
            w.execute(datum("(" + text.split(": ", 1)[1] + ")"), operators)
        elif m := re.fullmatch(r"IS (\(.*\)) \?", text):
            answer = events[i + 1][1]
            assert answer in (">>> yes", ">>> no"), n
            assert w.observe(datum(m.group(1))) is (answer == ">>> yes"), f"line {n}: {text}"
            asked += 1
    assert asked == len(w.observations) > 10


def test_which_operator_applies(floor, operators):
    w = world(floor, 1)
    steps = [w.execute(datum(f"({a})"), operators) for a in review(1)[:16]]
    names = [str(s.operator.name) for s in steps]
    assert names[:8] == ["TO-NRD", "TO-IRR", "TO-NRD", "TO-SDO", "TO-IRR", "TO-NRB", "TO-NBD", "TO-IBR"]
    assert names[15] == "TO-NBB-1"
    # The bindings include what the preconditions found: OPEN D6-7 is made from R7.
    assert steps[3].bindings["RX"] == "R7" and steps[3].bindings["RY"] == "R6"
    # PUSHTHRUDR BOX3 D5-6 R5: from R6.
    assert steps[7].bindings["RY"] == "R6"


# ---------------------------------------------------------------------------
# Illegal actions are refused and change nothing
# ---------------------------------------------------------------------------

# example, actions first carried out, the illegal action, what the refusal names.
ILLEGAL = [
    # Through a door the robot is not next to.
    (1, [], "(GOTHRUDR D4-7 R7)", "(1. (NEXTTO HAIRRY-REASONER D4-7))"),
    # Through a closed door.
    (1, ["GOTOD D4-11"], "(GOTHRUDR D4-11 R11)", "(4. (STATE D4-11 OPEN))"),
    # Through a door into a room it does not lead to.
    (1, ["GOTOD D4-7"], "(GOTHRUDR D4-7 R5)", "(5. (CONNECTS D4-7 ?RY R5))"),
    # Opening a door from the side it opens into (D4-11 opens into R4).
    (1, ["GOTOD D4-11"], "(OPEN D4-11)", "(2. (INROOM HAIRRY-REASONER R11))"),
    # Opening a door that is open.
    (1, ["GOTOD D4-7"], "(OPEN D4-7)", "(4. (STATE D4-7 CLOSED))"),
    # Closing a door from the side it does not open into (D4-7 opens into R7).
    (1, ["GOTOD D4-7"], "(CLOSE D4-7)", "(2. (INROOM HAIRRY-REASONER R7))"),
    # Going to a door of another room.
    (1, [], "(GOTOD D5-6)", "(2. (INROOM HAIRRY-REASONER R6))"),
    # Going to a box in another room.
    (1, [], "(GOTOB BOX3)", "(2. (INROOM HAIRRY-REASONER R6))"),
    # Pushing a box the robot is not next to.
    (1, ["GOTOD D4-7", "GOTHRUDR D4-7 R7", "GOTOD D6-7", "OPEN D6-7", "GOTHRUDR D6-7 R6"],
     "(PUSHD BOX3 D5-6)", "(1. (NEXTTO HAIRRY-REASONER BOX3))"),
    # Pushing a box through a closed door (D2-6 is closed in Example I).
    (1, ["GOTOD D4-7", "GOTHRUDR D4-7 R7", "GOTOD D6-7", "OPEN D6-7", "GOTHRUDR D6-7 R6",
         "GOTOB BOX3", "PUSHD BOX3 D2-6"],
     "(PUSHTHRUDR BOX3 D2-6 R2)", "(4. (STATE D2-6 OPEN))"),
    # Pushing a box through an open door it is not next to.
    (1, ["GOTOD D4-7", "GOTHRUDR D4-7 R7", "GOTOD D6-7", "OPEN D6-7", "GOTHRUDR D6-7 R6",
         "GOTOB BOX3"],
     "(PUSHTHRUDR BOX3 D5-6 R5)", "(3. (NEXTTO BOX3 D5-6))"),
    # Pushing a box to a box in another room.
    (1, [], "(PUSHB BOX2 BOX4)", "(4. (INROOM BOX2 R3))"),
    # No LOCINROOM facts: nothing can go to a position.
    (1, [], "(GOTOL 1 2)", "(5. (LOCINROOM 1 2 ?RX))"),
    # Closing a door that is closed, from the right side (D4-11 opens into R4).
    (1, ["GOTOD D4-11"], "(CLOSE D4-11)", "(4. (STATE D4-11 OPEN))"),
]


@pytest.mark.parametrize("example, before, action, failed", ILLEGAL, ids=[row[2] for row in ILLEGAL])
def test_illegal_action_is_refused(floor, operators, example, before, action, failed):
    w = world(floor, example)
    for a in before:
        w.execute(datum(f"({a})"), operators)
    facts, executed = w.facts(), list(w.executed)
    with pytest.raises(ActionRefused) as info:
        w.execute(datum(action), operators)
    assert action in info.value.message and failed in info.value.message
    assert info.value.pos is not None
    assert w.facts() == facts and w.executed == executed


@pytest.mark.parametrize("action", ["(FLY R7)", "(GOTOD)", "(GOTOD D4-7 R7)", "GOTOD"])
def test_action_without_an_operator(floor, operators, action):
    w = world(floor, 1)
    with pytest.raises(ActionRefused, match="no operator has the action"):
        w.execute(datum(action), operators)


# ---------------------------------------------------------------------------
# World files
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("fact, truth", [
    ("(STATE D4-7 OPEN)", True), ("(STATE D4-7 CLOSED)", False),
    ("(STATE D4-11 CLOSED)", True), ("(STATE D4-11 OPEN)", False),      # asked, "no"
    ("(STATE D13-14 CLOSED)", True),                                    # never asked
    ("(NEXTTO BOX6 D11-12)", True), ("(NEXTTO BOX3 D5-6)", False),
    ("(INROOM BOX6 R11)", True), ("(INROOM HAIRRY-REASONER R4)", True),
    ("(CONNECTS D4-7 R4 R7)", True), ("(NEXTTO HAIRRY-REASONER ?)", False),
    ("(INROOM BOX6 ?R)", True), ("(STATE ? OPEN)", True), ("(INROOM ? R7)", False),
])
def test_example_1_world(floor, fact, truth):
    assert world(floor, 1).holds(datum(fact)) is truth


def test_every_door_has_one_state(floor):
    for example in (1, 2):
        w = world(floor, example)
        states = [f for f in w.facts() if f.car == "STATE"]
        assert len(states) == len({f.cdr.car for f in states}) == 25


def test_observe_logs_the_question(floor):
    w = world(floor, 2)
    assert w.observe(datum("(STATE D4-11 OPEN)")) is True
    assert w.observe(datum("(NEXTTO BOX6 D11-12)")) is False
    assert [(to_string(f), a) for f, a in w.observations] == [
        ("(STATE D4-11 OPEN)", True), ("(NEXTTO BOX6 D11-12)", False)]


@pytest.mark.parametrize("example", [1, 2])
def test_world_file_lists_exactly_the_yes_answers(floor, example):
    # Every "yes" of the run is a fact of its world file, and nothing else is.
    events = transcript(example)
    yes = {m.group(1) for i, (_, text) in enumerate(events)
           if (m := re.fullmatch(r"IS (\(.*\)) \?", text)) and events[i + 1][1] == ">>> yes"}
    listed = {to_string(f) for f in read_file(DOMAINS / "worlds" / f"example-{example}.lisp")}
    assert listed == yes


# world text, what the message says, the line it points at.
BAD_WORLDS = [
    ("(STATE D4-7 OPEN)\n(STATE D4-7 CLOSED)", "the world also says (STATE D4-7 OPEN)", 2),
    ("(STATE BOX3 OPEN)", "BOX3 is not a connection", 1),
    ("(STATE R4 CLOSED)", "R4 is not a connection", 1),
    ("(STATE D4-7 AJAR)", "AJAR is not an object of the floor plan", 1),
    ("(STATE D4-7)", "STATE holds one value, at argument 2", 1),
    ("(NEXTTO BOX9 D4-7)", "BOX9 is not an object of the floor plan", 1),
    ("(NEXTTO BOX3 BOX3)", "nothing is next to itself", 1),
    ("(NEXTTO BOX3 D4-7)", "BOX3 is in R6, which D4-7 does not connect", 1),
    ("(NEXTTO D4-7 BOX3)", "BOX3 is in R6, which D4-7 does not connect", 1),
    ("(NEXTTO BOX3 BOX4)", "BOX3 is in R6 and BOX4 in R3", 1),
    ("(NEXTTO BOX3 D3-6)\n(INROOM BOX3 R5)", "the floor plan says (INROOM BOX3 R6)", 2),
    ("(INROOM BOX3 R5)", "the floor plan says (INROOM BOX3 R6)", 1),
    ("(INROOM HAIRRY-REASONER R7)", "the floor plan says (INROOM HAIRRY-REASONER R4)", 1),
    ("(INROOM BOX3 D4-7)", "D4-7 is not a place", 1),
    ("(CONNECTS D4-7 R4 R5)", "CONNECTS is fixed (no operator changes it)", 1),
    ("(OPEN-INTO D4-7 R4)", "OPEN-INTO is fixed (no operator changes it)", 1),
    ("(TYPE BOX9 OBJECT)", "BOX9 is not an object of the floor plan", 1),
    ("(TYPE BOX3 DOOR)", "TYPE is fixed (no operator changes it)", 1),
    ("(STATE ?D OPEN)", "a world lists ground facts", 1),
    ("STATE", "a world lists ground facts", 1),
]


@pytest.mark.parametrize("text, message, line", BAD_WORLDS, ids=[row[0] for row in BAD_WORLDS])
def test_contradictory_world_is_refused(floor, text, message, line):
    with pytest.raises(WorldError) as info:
        World.from_text(text, floor, "bad-world.lisp")
    assert isinstance(info.value, HairryError)
    assert message in info.value.message
    if line is not None and info.value.pos is not None:
        assert (info.value.pos.file, info.value.pos.line) == ("bad-world.lisp", line)
    assert str(info.value).startswith(f"bad-world.lisp:{line}:") or info.value.pos is None


@pytest.mark.parametrize("text", [
    "",                                                   # every door closed
    "(STATE D4-7 OPEN) (STATE D4-7 OPEN)",                # said twice is said once
    "(STATE D4-7 CLOSED)",
    "(INROOM BOX3 R6) (NEXTTO BOX3 D5-6)",
    "(CONNECTS D4-7 R4 R7) (NEXTTO HAIRRY-REASONER D4-7)",
])
def test_consistent_world_is_accepted(floor, text):
    World.from_text(text, floor)


# ---------------------------------------------------------------------------
# The machinery knows nothing of boxes and rooms
# ---------------------------------------------------------------------------

LAMPS = """
(ADD '(IF-NEEDED TO-LIT (LIT ?L)
        ((?S)
         (ACTION (SWITCH =?L))
         (PRECONDITIONS (2. (LAMP =?L ?S)) (1. (WORKS =?S)))
         (DELETION (1. (DARK =?L)))
         (ADDITION (1. (LIT =?L)))))
     'TO)
(ADD '(IF-NEEDED NOT-AN-OPERATOR (LIT ?L) NIL) 'UNKNOWN)
(DEFUN NOT-A-METHOD () NIL)
"""


def test_a_domain_of_lamps():
    ops = operators_from_forms(read_all(LAMPS))
    assert [str(op.name) for op in ops] == ["TO-LIT"]
    assert ops[0].vars == ("S",)
    w = World([datum(f) for f in ("(LAMP L1 S1)", "(LAMP L1 S2)", "(WORKS S2)", "(DARK L1)")])
    step = w.execute(datum("(SWITCH L1)"), ops)
    assert step.bindings["S"] == "S2"            # found by backtracking past S1
    assert w.holds(datum("(LIT L1)")) and not w.holds(datum("(DARK L1)"))


@pytest.mark.parametrize("text, message", [
    ("(ADD '(IF-NEEDED TO-X (X) (() (PRECONDITIONS))) 'TO)", "has no (ACTION ...) clause"),
    ("(ADD '(IF-NEEDED TO-X (X) (() (ACTION (DO)) (PRECONDITIONS ((X))))) 'TO)", "want (rank. condition)"),
    ("(ADD '(IF-NEEDED TO-X (X) (() (ACTION (DO)) (EFFECTS))) 'TO)", "unknown clause EFFECTS"),
    ("(ADD '(IF-NEEDED TO-X (X)) 'TO)", "malformed operator"),
])
def test_malformed_operator(text, message):
    with pytest.raises(OperatorError, match=re.escape(message)):
        operators_from_forms(read_all(text))


def test_pattern_restrictions_with_an_interpreter(floor, operators):
    # With the domain loaded, the goal pattern's restrictions such as (!R ?BX BOX?) are checked.
    from interpreter.conniver import Interpreter

    interp = Interpreter()
    interp.load(str(DOMAINS / "thesis-floor-plan.lisp"))
    text = (DOMAINS / "boxes-and-rooms.lisp").read_text()
    for form in read_all(text[:text.index(";;; Ranks")]):
        interp.eval(form)
    w = world(floor, 1)
    # Without the interpreter only the preconditions guard an action: the robot is in a
    # room, so (GOTOB HAIRRY-REASONER) would pass them; BOX? refuses it.
    for action in ("(GOTOB D4-7)", "(GOTOB HAIRRY-REASONER)", "(GOTHRUDR D4-7 BOX3)"):
        with pytest.raises(ActionRefused, match="no operator has the action"):
            w.execute(datum(action), operators, interp)
    for action in review(1):
        w.execute(datum(f"({action})"), operators, interp)
    assert all(w.holds(datum(g)) for g in GOALS)


def test_a_door_state_the_floor_plan_gives_is_kept():
    """A floor plan may itself give a door's state: the world has that state only (not the
    closed default too), and a world file saying the other is refused."""
    floor = [datum(t) for t in ("(TYPE R1 ROOM)", "(TYPE R2 ROOM)", "(TYPE D1-2 DOOR)",
                                "(CONNECTS D1-2 R1 R2)", "(STATE D1-2 OPEN)")]
    w = World.from_text("", floor)
    assert sorted(to_string(f) for f in w.facts() if f.car == "STATE") == ["(STATE D1-2 OPEN)"]
    assert World.from_text("(STATE D1-2 OPEN)", floor).holds(datum("(STATE D1-2 OPEN)"))
    with pytest.raises(WorldError, match=re.escape("the floor plan says (STATE D1-2 OPEN)")):
        World.from_text("(STATE D1-2 CLOSED)", floor, "w.lisp")


def test_restrictions_in_preconditions_and_deletions_with_an_interpreter():
    """A domain of one's own may restrict a precondition's or a deletion's variable, (!R ?X THING?):
    with the interpreter holding the predicate the simulator checks it; without, it is a Lisp error."""
    from interpreter.lisp.errors import LispRuntimeError
    from interpreter.conniver import Interpreter
    interp = Interpreter()
    interp.eval_text("(DEFUN THING? (X) (MEMQ X '(A B)))")
    (op,) = operators_from_forms(read_all(
        "(ADD '(IF-NEEDED TO-TAKE (HELD ?X) (() (ACTION (TAKE =?X))"
        " (PRECONDITIONS (1 (ON (!R ?Y THING?) =?X))) (DELETION (1 (ON (!R ?Z THING?) =?X)))"
        " (ADDITION (1 (HELD =?X))))) 'TO)"))
    facts = [datum(t) for t in ("(ON A T1)", "(ON C T1)", "(ON B T2)")]
    w = World(facts)
    w.execute(datum("(TAKE T1)"), [op], interp)
    assert w.holds(datum("(HELD T1)"))
    # (ON A T1) is deleted; (ON C T1) is no THING's, so the restricted deletion leaves it.
    assert not w.holds(datum("(ON A T1)")) and w.holds(datum("(ON C T1)"))
    # Only C is left on T1, and it is no THING: the precondition fails.
    with pytest.raises(ActionRefused, match=r"precondition \(1\. \(ON \(!R \?Y THING\?\) T1\)\)"):
        w.execute(datum("(TAKE T1)"), [op], interp)
    with pytest.raises(LispRuntimeError, match="THING\\? is not defined"):
        World(facts).execute(datum("(TAKE T2)"), [op])


def test_patterns_by_first_argument_find_what_a_scan_finds_in_its_order():
    """A pattern whose first argument is a symbol finds the facts a scan of its predicate finds, in the
    same order, also after a fact is made false and true again."""
    from interpreter.conniver.matcher import instantiate, match
    facts = [datum(t) for t in ("(CONNECTS D1 R1 R2)", "(CONNECTS D2 R2 R3)", "(CONNECTS D1 R2 R1)",
                                "(CONNECTS (D1) R9 R9)", '(CONNECTS "D1" R5 R6)', "(INROOM BOX1 R1)")]
    w = World(facts)

    def scan(text):
        return [to_string(f) for f in w.facts() if match(datum(text), f, {}) is not None]

    def found(text):
        return [to_string(instantiate(datum(text), b)) for b in w._matches(datum(text), {})]

    for text in ("(CONNECTS D1 ?R ?S)", "(CONNECTS D2 ?R ?S)", "(CONNECTS ?D R2 ?S)", "(CONNECTS D7 ?R ?S)"):
        assert found(text) == scan(text), text
    w._delete(facts[0])
    w._insert(facts[0])
    assert found("(CONNECTS D1 ?R ?S)") == scan("(CONNECTS D1 ?R ?S)") == \
        ["(CONNECTS D1 R2 R1)", "(CONNECTS D1 R1 R2)"]
    assert w.holds(datum("(CONNECTS D1 R1 R2)")) and not w.holds(datum("(CONNECTS D1 R3 ?S)"))
