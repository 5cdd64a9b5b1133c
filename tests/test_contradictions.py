"""Answers that contradict what the robot has seen (issue 8, item 4): refused with a
message, and the question asked again; the model is unchanged by the refused answer.

The robot asks only about facts its real-world model leaves unknown, so in a run no
answer contradicts the model: the tests below force such questions on the Observer of
a finished run, after the robot went through a door; the last ones show that real runs
never ask about a fact the model already decides.
"""

import io
import os
import random

import pytest

from interpreter.world.answers import EndOfAnswers, ScriptAnswers, TerminalAnswers, WorldAnswers
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.cli.solve import example_spec, solve
from interpreter.world.simulator import WorldError

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORLD1 = os.path.join(REPO, "domains", "worlds", "example-1.lisp")
DOMAIN = os.path.join(REPO, "domains", "boxes-and-rooms.lisp")
SEEN = "THAT CONTRADICTS WHAT HAIRRY-REASONER HAS SEEN: "


def datum(text):
    """One datum read from text."""
    return read_all(text, "<test>")[0]


@pytest.fixture(scope="module")
def finished():
    """A finished run of (INROOM BOX3 R5) in Example I's world, and the door the robot last went through."""
    run = solve(["(inroom box3 r5)"], world_file=WORLD1).run
    doors = [str(a.cdr.car) for a in run.review if str(a.car) == "GOTHRUDR"]
    assert doors, [to_string(a) for a in run.review]
    return run, doors[-1]


def model(session):
    """The real-world model's facts, as text."""
    return sorted(to_string(f) for f in session.initial().facts())


def observer(run, answers):
    """A fresh Observer on the run's session, asking answers, keeping its transcript lines only."""
    import hy  # noqa: F401
    from interpreter.planner.observer import Observer
    from interpreter.planner.transcript import Transcript

    return Observer(run.session, answers, Transcript(None))


@pytest.mark.slow
def test_the_door_gone_through_is_known_open(finished):
    run, door = finished
    assert run.session.known(datum(f"(STATE {door} OPEN)")) == "TRUE"
    assert run.session.known(datum(f"(STATE {door} CLOSED)")) == "FALSE"


@pytest.mark.slow
def test_a_no_to_the_door_gone_through_is_refused_and_asked_again(finished):
    """Saying the door is not open (so closed) right after the robot went through it."""
    run, door = finished
    before = model(run.session)
    script = ScriptAnswers(["no", "yes"])
    obs = observer(run, script)
    assert obs.ask(datum(f"(STATE {door} OPEN)")) is True
    room = run.session.robot_room()
    assert obs.transcript.lines == [
        f"HAIRRY-REASONER IN ROOM {room}",
        f"IS (STATE {door} OPEN) ?",
        ">>> no",
        f"{SEEN}(STATE {door} OPEN)",
        f"IS (STATE {door} OPEN) ?",
        ">>> yes",
        f"(STATE {door} OPEN)",
    ]
    assert script.used == 2
    # Only the accepted answer is recorded, and it changed nothing the robot knew.
    assert [(to_string(f), a) for _, f, a in obs.questions] == [(f"(STATE {door} OPEN)", True)]
    assert model(run.session) == before


def test_a_yes_to_the_door_closed_is_refused_by_what_a_no_implies(finished):
    """IS (STATE door CLOSED) ? answered yes: its DENIED fact, the door open, was seen."""
    run, door = finished
    before = model(run.session)
    snapshots = []
    typed = iter(["maybe", "yes", "yes", "no"])

    def read(prompt):
        snapshots.append(model(run.session))
        return next(typed)

    shown = io.StringIO()
    obs = observer(run, TerminalAnswers(read, shown.write))
    obs.transcript.out = shown
    assert obs.ask(datum(f"(STATE {door} CLOSED)")) is False
    text = shown.getvalue()
    assert text.count("PLEASE ANSWER yes OR no") == 1
    refusal = f"{SEEN}(STATE {door} OPEN)\nIS (STATE {door} CLOSED) ?\n"
    assert text.count(refusal) == 2, text  # each yes refused, the question asked again
    # Every time the person was asked, the model was as before the question.
    assert snapshots == [before] * 4
    # The no is taken: the door is not closed, so open -- what the robot saw.
    assert run.session.known(datum(f"(STATE {door} OPEN)")) == "TRUE"
    assert obs.transcript.lines[-2:] == [">>> no", f"(STATE {door} OPEN)"]


def test_a_yes_to_a_second_room_for_a_box_is_refused(finished):
    """BOX3 was pushed into R5: a yes to IS (INROOM BOX3 R6) ? would put it in two rooms."""
    run, _ = finished
    before = model(run.session)
    obs = observer(run, ScriptAnswers(["yes", "no"]))
    assert obs.ask(datum("(INROOM BOX3 R6)")) is False
    assert f"{SEEN}(NOT (INROOM BOX3 R6))" in obs.transcript.lines
    assert obs.transcript.lines.count("IS (INROOM BOX3 R6) ?") == 2
    assert run.session.known(datum("(INROOM BOX3 R5)")) == "TRUE"
    after = model(run.session)
    assert set(after) - set(before) <= {"(NOT (INROOM BOX3 R6))"} and set(before) <= set(after)


def test_a_no_to_where_the_box_was_pushed_is_refused(finished):
    run, _ = finished
    before = model(run.session)
    obs = observer(run, ScriptAnswers(["n", "nil", "t"]))
    assert obs.ask(datum("(INROOM BOX3 R5)")) is True
    assert obs.transcript.lines.count(f"{SEEN}(INROOM BOX3 R5)") == 2
    assert model(run.session) == before


def test_a_script_that_runs_out_after_a_refusal(finished):
    run, door = finished
    before = model(run.session)
    obs = observer(run, ScriptAnswers(["no"], "few.answers"))
    with pytest.raises(EndOfAnswers, match="ran out at question 1"):
        obs.ask(datum(f"(STATE {door} OPEN)"))
    assert model(run.session) == before


def test_a_world_that_contradicts_what_was_seen_is_an_error(finished):
    """The world cannot be asked again: a world closing a door the robot went through is an error."""
    run, door = finished

    class ClosedDoors:
        def observe(self, fact):
            return False

    before = model(run.session)
    obs = observer(run, WorldAnswers(ClosedDoors()))
    with pytest.raises(WorldError) as info:
        obs.ask(datum(f"(STATE {door} OPEN)"))
    assert str(info.value) == f"error: the world file answers no to IS (STATE {door} OPEN) ?: {SEEN}(STATE {door} OPEN)"
    assert model(run.session) == before


def test_an_unknown_fact_takes_either_answer():
    """On a fresh session D4-11 has not been seen: neither answer contradicts anything."""
    import hy  # noqa: F401
    from interpreter.planner.observer import Observer
    from interpreter.planner.session import Session
    from interpreter.planner.transcript import Transcript

    session = Session(None)
    obs = Observer(session, ScriptAnswers([]), Transcript(None))
    fact = datum("(STATE D4-11 OPEN)")
    assert session.known(fact) == "UNKNOWN"
    assert obs.contradiction(fact, True) is None and obs.contradiction(fact, False) is None
    assert obs.contradiction(datum("(STATE D4-11 CLOSED)"), True) is None


# ---------------------------------------------------------------------------
# In real runs the robot never asks about a fact the model already decides
# ---------------------------------------------------------------------------


@pytest.fixture
def asked(monkeypatch):
    """Every (fact, what the model said of it, refused?) the Observer is asked, in the runs that follow."""
    import hy  # noqa: F401
    from interpreter.planner.observer import Observer

    log = []
    ask, contradiction = Observer.ask, Observer.contradiction

    def checked_ask(self, c):
        log.append([to_string(c), self.session.known(c), False])
        return ask(self, c)

    def checked_contradiction(self, c, yes):
        refusal = contradiction(self, c, yes)
        if refusal is not None:
            log[-1][2] = True
        return refusal

    monkeypatch.setattr(Observer, "ask", checked_ask)
    monkeypatch.setattr(Observer, "contradiction", checked_contradiction)
    return log


@pytest.mark.slow
@pytest.mark.parametrize("example", ["1", "2"])
def test_the_examples_ask_only_about_unknown_facts(asked, example):
    goals, world = example_spec(example)
    result = solve(goals, None, world)
    assert asked and result.satisfied()
    assert [a for a in asked if a[1] != "UNKNOWN" or a[2]] == []
    assert not any(line.startswith("THAT CONTRADICTS") for line in result.run.transcript.lines)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(int(os.environ.get("HAIRRY_FUZZ_WORLDS", "40")) // 8))
def test_random_worlds_ask_only_about_unknown_facts(asked, seed, tmp_path):
    from domains.floorgen import generate

    rng = random.Random(f"test-contradictions:{seed}")
    plan = generate(seed, rooms=rng.randint(4, 7), boxes=rng.randint(1, 2),
                    layout="grid" if seed % 2 == 0 else "graph")
    floor, world = plan.write(str(tmp_path))
    try:
        solve(plan.goals(rng.randint(1, 2)), domain=[DOMAIN, floor], world_file=world, max_seconds=30)
    except Exception:  # noqa: BLE001 -- a run that fails is test_random_runs's business;
        pass           # the questions it asked before failing are checked all the same
    assert [a for a in asked if a[1] != "UNKNOWN" or a[2]] == []
