"""The words a domain declares for its pictures and summaries, and the agent that solving needs."""

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.reader import read_all

ROOT = Path(__file__).resolve().parent.parent
DOMAINS = ROOT / "domains"
COURIER = [str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / "ring.lisp")]


def vocabulary(text):
    """The Vocabulary declared by the forms of a Lisp text, read without running them."""
    from interpreter.planner.domain import Vocabulary
    return Vocabulary.from_forms(read_all(text))


def texts(svg):
    """The words of every text element of an SVG, in document order."""
    root = ET.fromstring(svg.encode())
    return ["".join(t.itertext()) for t in root.iter("{http://www.w3.org/2000/svg}text")]


def test_a_noun_is_the_say_methods_singular_or_plural():
    v = vocabulary("(ADD '(IF-NEEDED SAY-C (NAME CONNECTION) (DOORWAY DOORWAYS)) 'SAY)")
    assert v.noun("CONNECTION", 1) == "doorway"
    assert v.noun("CONNECTION", 0) == "doorways"
    assert v.noun("CONNECTION", 7) == "doorways"


def test_without_a_say_method_a_noun_is_the_kinds_own_word():
    v = vocabulary("")
    assert (v.noun("PLACE"), v.noun("PLACE", 3), v.noun("THING", 2)) == ("place", "places", "things")


def test_a_say_body_that_is_not_words_falls_back_to_the_kinds_word():
    v = vocabulary("(ADD '(IF-NEEDED SAY-T (NAME THING) (1 2)) 'SAY)")
    assert v.noun("THING", 2) == "things"


def test_state_words_are_the_passable_and_impassable_facts_values():
    v = vocabulary("(ADD '(IF-NEEDED P (LOCK ?VIA UNLOCKED) T) 'PASSABLE)\n"
                   "(ADD '(IF-NEEDED I (LOCK ?VIA LOCKED) T) 'IMPASSABLE)")
    assert (v.state_word(True), v.state_word(False)) == ("unlocked", "locked")
    assert (vocabulary("").state_word(True), vocabulary("").state_word(False)) == ("passable", "impassable")


def test_the_couriers_picture_counts_and_explains_in_the_couriers_words():
    from interpreter.cli.draw import draw_floor
    words = texts(draw_floor(domain=COURIER, world=str(DOMAINS / "courier" / "worlds" / "dab-locked.lisp")).svg())
    assert words[1].startswith("4 rooms, 4 doorways, 2 things; doorways as in dab-locked.lisp")
    assert "doorway known unlocked" in words and "doorway known locked" in words
    assert "a thing where it starts" in words and "COURIER where it starts" in words
    assert not [w for w in words if "door " in w or "box" in w]


def test_the_thesis_picture_keeps_the_thesis_words():
    from interpreter.cli.draw import draw_floor
    words = texts(draw_floor().svg())
    assert words[1] == "14 rooms, 25 doors, 8 boxes"
    assert "door known open (its leaf swung in)" in words and "a box where it starts" in words


def test_solving_in_a_domain_without_an_agent_is_a_lisp_error_before_it_starts(tmp_path):
    from interpreter.cli.solve import solve
    text = (DOMAINS / "courier.lisp").read_text()
    lines = [ln for ln in text.splitlines() if "'AGENT)" not in ln]
    assert len(lines) == len(text.splitlines()) - 1
    domain = tmp_path / "no-agent.lisp"
    domain.write_text("\n".join(lines) + "\n")
    with pytest.raises(LispRuntimeError, match="the domain declares no agent, and solving"):
        solve(["(AT PKG1 RC)"], [str(domain), COURIER[1]], None, answers=lambda fact: False)
    r = subprocess.run([sys.executable, "-m", "interpreter", "--domain", str(domain), "--domain", COURIER[1],
                        "solve", "(AT PKG1 RC)"], capture_output=True, text=True, input="", cwd=ROOT)
    assert r.returncode == 70
    assert r.stderr.startswith("error: the domain declares no agent") and "Traceback" not in r.stderr
    assert "INITIAL SPECIFICATIONS" not in r.stdout


def test_planning_in_a_domain_without_an_agent_still_plans(tmp_path):
    from interpreter.planner.session import Session
    text = (DOMAINS / "courier.lisp").read_text()
    domain = tmp_path / "no-agent.lisp"
    domain.write_text("\n".join(ln for ln in text.splitlines() if "'AGENT)" not in ln) + "\n")
    s = Session([str(domain), COURIER[1]])
    assert s.plan_goal(read_all("(AT PKG1 RC)")[0])
