"""The domain's declaration of its words (docs/domains.md, "The declaration") and its reader."""

import re
from pathlib import Path

import pytest

import hy  # noqa: F401  -- the planner is written in Hy
from interpreter.lisp.errors import LispRuntimeError, PlanningError
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.domain import Vocabulary
from interpreter.planner.operators import operators_from_forms

ROOT = Path(__file__).resolve().parent.parent
DOMAINS = ROOT / "domains"


def datum(text):
    """The one datum of text."""
    (x,) = read_all(text, "<test>")
    return x


@pytest.fixture(scope="module")
def session():
    from interpreter.planner.session import Session
    return Session()


def test_the_boxes_domain_declares_the_thesis_words(session):
    d = session.domain
    assert (d.agent(), d.place_predicate()) == ("HAIRRY-REASONER", "INROOM")
    assert to_string(d.agent_at(datum("R4"))) == "(INROOM HAIRRY-REASONER R4)"
    assert d.agent_place(datum("(INROOM HAIRRY-REASONER R7)")) == "R7"
    assert d.agent_place(datum("(INROOM BOX3 R7)")) is None
    assert d.one_value(datum("STATE")) == 2 and d.one_value(datum("INROOM")) == 2
    assert d.one_value(datum("NEXTTO")) is None
    # The line the observer says before each question (Examples I and II).
    assert d.say_where(datum("R4")) == "HAIRRY-REASONER IN ROOM R4"
    ((pattern, selector),) = d.world_default(datum("STATE"))
    assert (to_string(pattern), to_string(selector)) == ("(STATE ?THING CLOSED)", "(TYPE ?THING DOOR)")


def test_the_declaration_reads_the_same_from_the_file_and_from_the_database(session):
    forms = read_all((DOMAINS / "boxes-and-rooms.lisp").read_text(), "boxes-and-rooms.lisp")
    v = Vocabulary.from_forms(forms, operators_from_forms(forms))
    w = session.domain.vocabulary
    assert (v.agent, v.place_predicate, v.one_values) == (w.agent, w.place_predicate, w.one_values)
    assert [(d.cls, str(d.name)) for d in v.declared] == [(d.cls, str(d.name)) for d in w.declared]
    assert v.constants() == w.constants()


def test_the_vocabulary_reads_places_connections_and_states(session):
    v = session.domain.vocabulary
    assert v.place_of(datum("(TYPE R4 ROOM)")) == "R4" and v.place_of(datum("(TYPE D4-7 DOOR)")) is None
    assert v.connection(datum("(CONNECTS D4-7 R4 R7)")) == ("D4-7", "R4", "R7")
    assert v.opens_into(datum("(OPEN-INTO D4-7 R7)")) == ("D4-7", "R7")
    assert v.passable(datum("(STATE D4-7 OPEN)")) == "D4-7" and v.passable(datum("(STATE D4-7 CLOSED)")) is None
    assert v.impassable(datum("(STATE D4-7 CLOSED)")) == "D4-7"
    assert to_string(v.passable_fact(datum("D1-2"), False)) == "(STATE D1-2 CLOSED)"
    assert v.one_value_key(datum("(STATE D4-7 OPEN)")) == v.one_value_key(datum("(STATE D4-7 CLOSED)"))
    floor = [datum(t) for t in ("(TYPE D1 DOOR)", "(TYPE D2 DOOR)", "(TYPE R1 ROOM)")]
    given = [datum("(STATE D2 OPEN)")]
    assert [to_string(f) for f in v.world_defaults(floor, given)] == ["(STATE D1 CLOSED)"]


LOCKS = """
(ADD '(TYPE D24 DOOR) INITIAL)
(ADD '(TYPE K1 KEY) INITIAL)
(ADD '(HOLDS ROBBY K1) INITIAL)
(ADD '(IF-NEEDED TO-UNLOCK (LOCKSTATE ?D UNLOCKED)
        ((?K)
         (ACTION (UNLOCK =?D =?K))
         (PRECONDITIONS (2. (HOLDS ROBBY ?K)) (1. (LOCKSTATE =?D LOCKED)))
         (DELETION (1. (LOCKSTATE =?D LOCKED)))
         (ADDITION (1. (LOCKSTATE =?D UNLOCKED)))))
     'TO)
(ADD '(IF-NEEDED AGENT-WHERE (AT ROBBY ?PLACE) T) 'AGENT)
(ADD '(IF-NEEDED ONE-LOCK (LOCKSTATE ?THING ?VALUE) T) 'ONE-VALUE)
"""


@pytest.fixture(scope="module")
def locks(tmp_path_factory):
    from interpreter.planner.session import Session
    path = tmp_path_factory.mktemp("locks") / "locks.lisp"
    path.write_text(LOCKS)
    return Session([str(path)])


def test_a_goal_value_is_any_constant_an_operator_adds(locks):
    """UNLOCKED is a constant TO-UNLOCK adds: a goal may ask for it, though no fact states it."""
    locks.domain.check_goal(datum("(LOCKSTATE D24 UNLOCKED)"))
    assert locks.domain.agent() == "ROBBY" and locks.domain.place_predicate() == "AT"
    assert locks.domain.one_value(datum("LOCKSTATE")) == 2
    # A domain without a SAY method still words the line before a question.
    assert locks.domain.say_where(datum("HALL")) == "ROBBY AT HALL"


@pytest.mark.parametrize("goal, message", [
    ("(LOCKSTATE D24 AJAR)", "unknown object AJAR in goal"),
    # OPEN is the boxes domain's word: this domain never adds it.
    ("(LOCKSTATE D24 OPEN)", "unknown object OPEN in goal"),
])
def test_a_goal_value_no_operator_adds_is_refused(locks, goal, message):
    with pytest.raises(PlanningError, match=message):
        locks.domain.check_goal(datum(goal))


def test_the_boxes_goal_values_are_still_known(session):
    for goal in ("(STATE D6-7 CLOSED)", "(STATE D6-7 OPEN)", "(INROOM BOX3 R5)"):
        session.domain.check_goal(datum(goal))
    with pytest.raises(PlanningError, match="unknown object AJAR"):
        session.domain.check_goal(datum("(STATE D6-7 AJAR)"))


@pytest.mark.parametrize("text, message", [
    ("(ADD '(IF-NEEDED A1 (AT ROBBY ?WHERE) T) 'AGENT)", "must mark the PLACE with ?PLACE"),
    ("(ADD '(IF-NEEDED A1 (AT ?WHO ?PLACE) T) 'AGENT)", "must name the agent"),
    ("(ADD '(IF-NEEDED A1 (AT ROBBY ?PLACE) T) 'AGENT) (ADD '(IF-NEEDED A2 (IN ROBBY ?PLACE) T) 'AGENT)",
     "a domain declares one agent"),
    ("(ADD '(IF-NEEDED O1 (LOCKSTATE ?THING ?V) T) 'ONE-VALUE)", "must mark the VALUE"),
    ("(ADD '(IF-NEEDED C1 (JOINS ?VIA ?FROM ?X) T) 'CONNECTION)", "must mark the TO"),
    ("(ADD '(IF-NEEDED W1 (LOCKSTATE ?THING LOCKED) T) 'WORLD-DEFAULT)", "its body must be the pattern"),
    ("(ADD '(IF-NEEDED O1 (?P ?THING ?VALUE) T) 'ONE-VALUE)", "must start with a predicate"),
])
def test_a_malformed_declaration_is_a_positioned_error(tmp_path, text, message):
    from interpreter.planner.session import Session
    path = tmp_path / "bad.lisp"
    path.write_text("\n" + text + "\n")
    with pytest.raises(LispRuntimeError, match=re.escape(message)) as info:
        Session([str(path)])
    assert info.value.pos is not None and (info.value.pos.file.endswith("bad.lisp"), info.value.pos.line) == (True, 2)
