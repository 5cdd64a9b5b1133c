"""World files checked against the domain's declaration, and the facts they leave unsaid."""

import subprocess
import sys

import pytest

import hy  # noqa: F401  -- the planner is written in Hy
from interpreter.lisp.printer import to_string
from interpreter.world.simulator import World, WorldError

# A domain of locks and keys: its words are none of the boxes domain's.
LOCKS = """
(ADD '(TYPE HALL SPOT) INITIAL)
(ADD '(TYPE YARD SPOT) INITIAL)
(ADD '(TYPE G1 GATE) INITIAL)
(ADD '(TYPE G2 GATE) INITIAL)
(ADD '(JOINS G1 HALL YARD) INITIAL)
(ADD '(JOINS G2 HALL YARD) INITIAL)
(ADD '(AT ROBBY HALL) INITIAL)
(ADD '(AT K1 YARD) INITIAL)
(ADD '(IF-NEEDED TO-UNLOCK (LOCKSTATE ?G UNLOCKED)
        ((?S)
         (ACTION (UNLOCK =?G))
         (PRECONDITIONS (2. (AT ROBBY ?S)) (1. (LOCKSTATE =?G LOCKED)))
         (DELETION (1. (LOCKSTATE =?G LOCKED)))
         (ADDITION (1. (LOCKSTATE =?G UNLOCKED)))))
     'TO)
(ADD '(IF-NEEDED TO-GO (AT ROBBY ?T)
        ((?G ?S)
         (ACTION (GO =?G =?T))
         (PRECONDITIONS (5. (JOINS ?G ?S =?T)) (4. (LOCKSTATE =?G UNLOCKED)) (2. (AT ROBBY =?S)))
         (DELETION (2. (AT ROBBY =?S)))
         (ADDITION (2. (AT ROBBY =?T)))))
     'TO)
(ADD '(IF-NEEDED WHO (AT ROBBY ?PLACE) T) 'AGENT)
(ADD '(IF-NEEDED ONE-AT (AT ?THING ?VALUE) T) 'ONE-VALUE)
(ADD '(IF-NEEDED ONE-LOCK (LOCKSTATE ?THING ?VALUE) T) 'ONE-VALUE)
(ADD '(IF-NEEDED SPOTS (TYPE ?PLACE SPOT) T) 'PLACE)
(ADD '(IF-NEEDED GATES (JOINS ?VIA ?FROM ?TO) T) 'CONNECTION)
(ADD '(IF-NEEDED GATE-OPEN (LOCKSTATE ?VIA UNLOCKED) T) 'PASSABLE)
(ADD '(IF-NEEDED GATE-SHUT (LOCKSTATE ?VIA LOCKED) T) 'IMPASSABLE)
(ADD '(IF-NEEDED UNLISTED-GATE (LOCKSTATE ?THING LOCKED) (TYPE ?THING GATE)) 'WORLD-DEFAULT)
"""


@pytest.fixture(scope="module")
def locks(tmp_path_factory):
    """A Session of the locks domain."""
    from interpreter.planner.session import Session
    d = tmp_path_factory.mktemp("locks")
    (d / "locks.lisp").write_text(LOCKS)
    return Session([str(d / "locks.lisp")])


def world(session, text):
    """The world of text on the session's floor plan, checked against its declaration."""
    return World.from_text(text, list(session.initial().facts()), "w.lisp", session.domain.vocabulary)


def test_unlisted_facts_default_as_the_domain_declares(locks):
    w = world(locks, "(LOCKSTATE G2 UNLOCKED)")
    states = sorted(to_string(f) for f in w.facts() if str(f.car) == "LOCKSTATE")
    assert states == ["(LOCKSTATE G1 LOCKED)", "(LOCKSTATE G2 UNLOCKED)"]


@pytest.mark.parametrize("text, message, line", [
    ("(LOCKSTATE G1 UNLOCKED)\n(COLOUR G1 RED)", "COLOUR is a predicate of neither the floor plan nor the domain", 2),
    ("(LOCKSTATE G9 UNLOCKED)", "G9 is not an object of the floor plan", 1),
    # HALL is an object, but never a gate's lock state.
    ("(LOCKSTATE G1 HALL)", "the domain never gives LOCKSTATE the value HALL (it takes LOCKED or UNLOCKED)", 1),
    ("\n(LOCKSTATE G1 UNLOCKED)\n(LOCKSTATE G1 LOCKED)", "the world also says (LOCKSTATE G1 UNLOCKED)", 3),
    ("(AT K1 HALL)", "the floor plan says (AT K1 YARD)", 1),
    ("(AT K1 G1)", "G1 is not a place", 1),
    ("(LOCKSTATE ROBBY LOCKED)", "ROBBY is not a connection", 1),
    ("(JOINS G1 YARD YARD)", "JOINS is fixed (no operator changes it)", 1),
])
def test_a_world_fact_the_domain_does_not_allow_is_a_positioned_error(locks, text, message, line):
    with pytest.raises(WorldError) as info:
        world(locks, text)
    assert message in info.value.message
    assert (info.value.pos.file, info.value.pos.line, info.value.pos.col) == ("w.lisp", line, 1)


def test_the_boxes_defaults_come_from_its_declaration():
    """Without a vocabulary the default domain's declaration is read: every unlisted door closed."""
    from interpreter.planner.session import Session
    floor = list(Session().initial().facts())
    w = World.from_text("(STATE D4-7 OPEN)", floor)
    states = {to_string(f) for f in w.facts() if str(f.car) == "STATE"}
    assert "(STATE D4-7 OPEN)" in states and "(STATE D6-7 CLOSED)" in states and len(states) == 25


@pytest.mark.slow
def test_solve_refuses_such_a_world_with_its_position(tmp_path):
    (tmp_path / "locks.lisp").write_text(LOCKS)
    (tmp_path / "w.lisp").write_text("(LOCKSTATE G1 AJAR)\n")
    r = subprocess.run([sys.executable, "-m", "interpreter", "solve", "(AT ROBBY YARD)", "--domain",
                        str(tmp_path / "locks.lisp"), "--world", str(tmp_path / "w.lisp")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 65, r.stderr
    assert "w.lisp:1:1: (LOCKSTATE G1 AJAR) contradicts the floor plan: AJAR is not an object" in r.stderr
    assert "Traceback" not in r.stderr


def test_the_free_space_problem_passes_the_declared_connections(locks, tmp_path):
    """export-pddl's free-space problem takes each gate the floor plan gives no state to be
    passable, in the locks domain's words: G1 (locked by default) is unlocked there."""
    from interpreter.export.pddl import export_session
    from interpreter.lisp.reader import read_all
    (tmp_path / "w.lisp").write_text("(LOCKSTATE G2 LOCKED)\n")
    ex = export_session(locks, str(tmp_path / "w.lisp"), read_all("(AT ROBBY YARD)"))
    assert "(lockstate g1 locked)" in ex.problem and "(lockstate g2 locked)" in ex.problem
    assert "(lockstate g1 unlocked)" in ex.free_space and "(lockstate g2 unlocked)" in ex.free_space
    assert "locked)" not in ex.free_space.replace("unlocked)", "")


def test_draw_floor_draws_the_places_and_connections_the_domain_declares(tmp_path):
    from interpreter.cli.draw import draw_floor
    (tmp_path / "locks.lisp").write_text(LOCKS)
    (tmp_path / "w.lisp").write_text("(LOCKSTATE G2 UNLOCKED)\n")
    svg = draw_floor(domain=[str(tmp_path / "locks.lisp")], world=str(tmp_path / "w.lisp")).svg()
    assert "2 places, 2 connections, 1 thing" in svg   # no NAME words declared: the kinds' own
    assert 'data-door="G1" data-state="closed"' in svg and 'data-door="G2" data-state="open"' in svg
    assert "ROBBY where it starts" in svg


def test_a_run_is_read_in_the_domain_s_words(locks):
    from interpreter.draw.floor import Floor, RunTrace, known_states, trace_moves
    v = locks.domain.vocabulary
    floor = Floor.from_facts(locks.initial().facts(), v)
    text = "ROBBY AT HALL\nIS (LOCKSTATE G1 UNLOCKED) ?\n>>> no\n*****EXECUTE ACTION: UNLOCK G1\n" \
           "*****EXECUTE ACTION: GO G1 YARD\n"
    t = RunTrace.from_transcript(text, "", v)
    assert t.questions == [("HALL", ["LOCKSTATE", "G1", "UNLOCKED"], False)]
    assert known_states(floor, t) == {"G1": "open"}      # no, then unlocked by the run
    (move,) = trace_moves(floor, t)
    assert (move.number, move.door, move.src, move.dst, move.box) == (2, "G1", "HALL", "YARD", None)
