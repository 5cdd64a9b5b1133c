"""The planner runs a domain whose agent and place predicate are not the thesis's.

A copy of the boxes domain and of the small floor plan is written with the robot renamed
ROVER, the place predicate INROOM renamed LOCATED and the transcript's line before a
question said `ROVER IS AT r`: everything the planner knows of those words comes from
the copy's declaration (AGENT, SAY), so `hairry solve` asks the same questions, takes the
same actions and meets the same goals as the golden run of the original, in the copy's
words.
"""

import io
import re
from pathlib import Path

import pytest

from interpreter.cli.solve import solve
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "transcripts" / "small-floor-plan.transcript"
GOAL = "(nextto crate1 crate2)"


def renamed(text: str) -> str:
    """The boxes domain's text with the agent ROVER, the place predicate LOCATED and lib/ found from ROOT."""
    text = text.replace("HAIRRY-REASONER", "ROVER")
    text = re.sub(r"\bINROOM\b", "LOCATED", text)
    text = text.replace("(?AGENT IN ROOM ?PLACE)", "(?AGENT IS AT ?PLACE)")
    return text.replace('(LOAD "../lib/', f'(LOAD "{ROOT}/lib/')


def golden_renamed() -> list:
    """The golden transcript of the small floor plan in the renamed words, its runtime line left out."""
    text = GOLDEN.read_text(encoding="utf-8")
    text = text.replace("HAIRRY-REASONER IN ROOM", "ROVER IS AT").replace("HAIRRY-REASONER", "ROVER")
    text = re.sub(r"\bINROOM\b", "LOCATED", text)
    return [line for line in text.splitlines() if not line.startswith("TOTAL RUNTIME")]


@pytest.fixture(scope="module")
def rover_files(tmp_path_factory):
    """The renamed domain, floor plan and world file, written in a temporary directory."""
    d = tmp_path_factory.mktemp("rover")
    domain, floor, world = d / "rover.lisp", d / "floor.lisp", d / "world.lisp"
    domain.write_text(renamed((ROOT / "domains" / "boxes-and-rooms.lisp").read_text(encoding="utf-8")))
    floor.write_text(renamed((ROOT / "domains" / "small-floor-plan.lisp").read_text(encoding="utf-8")))
    world.write_text((ROOT / "domains" / "worlds" / "small-1.lisp").read_text(encoding="utf-8"))
    assert "HAIRRY-REASONER" not in domain.read_text() and "INROOM" not in floor.read_text()
    return [str(domain), str(floor)], str(world)


@pytest.fixture(scope="module")
def rover_run(rover_files):
    """The solve of the golden run's goal in the renamed domain: (result, transcript lines)."""
    domains, world = rover_files
    out = io.StringIO()
    result = solve([GOAL], domain=domains, world_file=world, out=out)
    return result, out.getvalue().splitlines()


def test_the_renamed_domain_declares_its_own_agent(rover_run):
    result, _ = rover_run
    domain = result.run.session.domain
    assert (str(domain.agent()), str(domain.place_predicate())) == ("ROVER", "LOCATED")
    assert str(result.run.session.robot_room()) == "RD"


def test_solve_asks_acts_and_meets_the_goal_in_the_domains_words(rover_run):
    result, lines = rover_run
    assert [line for line in lines if not line.startswith("TOTAL RUNTIME")] == golden_renamed()
    assert "ROVER IS AT RB" in lines and "IS (STATE DA-B OPEN) ?" in lines
    assert "*****EXECUTE ACTION: PUSHB CRATE1 CRATE2" in lines
    assert not any("HAIRRY-REASONER" in line or "INROOM" in line or "IN ROOM" in line for line in lines)
    session = result.run.session
    assert session.interp.db.here_item(read_all("(NEXTTO CRATE1 CRATE2)", "<t>")[0], session.initial())


def test_a_contradicting_answer_is_refused_in_the_domains_words(rover_run):
    import hy  # noqa: F401
    from interpreter.planner.observer import Observer
    from interpreter.planner.transcript import Transcript
    from interpreter.world.answers import ScriptAnswers

    result, _ = rover_run
    obs = Observer(result.run.session, ScriptAnswers(["no", "yes"]), Transcript(None))
    assert obs.ask(read_all("(STATE DC-D OPEN)", "<t>")[0]) is True
    assert obs.transcript.lines[:4] == ["ROVER IS AT RD", "IS (STATE DC-D OPEN) ?", ">>> no",
                                        "THAT CONTRADICTS WHAT ROVER HAS SEEN: (STATE DC-D OPEN)"]


def test_the_assumption_programs_primitives_read_the_declaration(rover_run):
    """WHERE-IS and PASSABLE-CONNECTION? find the renamed facts; the thesis's names are the domain's Lisp."""
    interp = rover_run[0].run.session.interp

    def value(src):
        """The printed value of src evaluated in the finished run's session."""
        return to_string(interp.eval_text(src, "<t>"))

    assert value("(WHERE-IS 'CRATE1)") == "(RD)" and value("(WHERE-IS 'ROVER)") == "(RD)"
    assert value("(OPEN-DOOR-X? 'RC 'DB-C)") == "DC-D" and value("(OPEN-DOOR-X? 'RC 'DC-D)") == "DB-C"
    assert value("(OPEN-DOOR-X? 'RA 'DB-C)") == "DA-B" and value("(OPEN-DOOR-X? 'RA 'DA-B)") == "NIL"
    # The goal met is protected (MAINGOAL); nothing protected is next to a door.
    assert value("(PROTECTED-NEXTTO? 'CRATE2)") == "((NEXTTO CRATE1 CRATE2) MAINGOAL)"
    assert value("(PROTECTED-NEXTTO? 'DC-D)") == "NIL"
