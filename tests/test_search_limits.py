"""The default search limits grow with the floor plan, a given limit is kept, and a run whose
plannings reach their limit says so (docs/fidelity.md, "Search limits that grow with the
floor plan")."""

import json
import os

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from domains.floorgen import generate
from interpreter.cli.main import main
from interpreter.cli.solve import solve
from interpreter.planner.controller import Run
from interpreter.planner.hierarchical_planner import Planner
from interpreter.planner.policy import Policy
from interpreter.planner.session import Session
from interpreter.planner.transcript import Transcript

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOMAIN = os.path.join(ROOT, "domains", "boxes-and-rooms.lisp")
EXAMPLE_I = os.path.join(ROOT, "domains", "worlds", "example-1.lisp")


def _floor(tmp_path, rooms):
    """A generated floor plan of that many rooms: (floor file, world file, two goals)."""
    plan = generate(3, rooms=rooms, boxes=2, layout="grid")
    floor, world = plan.write(str(tmp_path))
    return floor, world, plan.goals(2)


def test_the_thesis_floor_plan_keeps_the_limits_of_14_rooms():
    s = Session()
    assert s.places() == 14
    assert (s.default_steps(), s.default_seconds()) == (20000, 60.0)
    assert Run(s, None, Transcript(None)).max_steps == 20000


def test_a_floor_plan_of_42_rooms_has_three_times_the_limits(tmp_path):
    floor, _, _ = _floor(tmp_path, 42)
    s = Session([DOMAIN, floor])
    assert s.places() == 42
    assert (s.default_steps(), s.default_seconds()) == (60000, 180.0)
    assert Run(s, None, Transcript(None)).max_steps == 60000
    assert Planner(s).options.max_steps == 60000
    # A bound, kept under --thesis; set to None, the limits are not scaled.
    assert Session([DOMAIN, floor], policy=Policy.thesis()).default_steps() == 60000
    assert Session([DOMAIN, floor], policy=Policy(limit_places=None)).default_steps() == 20000


def test_solve_takes_the_scaled_limits_unless_given(tmp_path, capsys):
    floor, world, goals = _floor(tmp_path, 42)
    args = ["--domain", DOMAIN, "--domain", floor, "--world", world, "solve", "--json", *goals]
    main(args)
    stats = json.loads(capsys.readouterr().out)["stats"]
    assert (stats["max_steps"], stats["max_seconds"]) == (60000, 180.0)
    main([*args[:-2], "--max-steps", "7000", "--max-seconds", "9", *goals])
    stats = json.loads(capsys.readouterr().out)["stats"]
    assert (stats["max_steps"], stats["max_seconds"]) == (7000, 9.0)


def test_a_run_whose_plannings_reach_their_limit_says_so():
    """Example I's goals with 30 steps a planning: the main goals cannot be planned."""
    r = solve(["(INROOM BOX1 R7)", "(INROOM BOX2 R7)"], world_file=EXAMPLE_I, max_steps=30)
    out = r.as_json()
    assert not r.satisfied()
    assert out["stats"]["search_limits_reached"] > 0
    assert any("search limit of 30 steps reached" in u["why"] for u in out["unsatisfied"])


def test_the_transcript_names_the_limit_reached(capsys):
    assert main(["solve", "--max-steps", "30", "--world", EXAMPLE_I,
                 "(INROOM BOX1 R7)"]) == 1
    out = capsys.readouterr().out
    line = next(l for l in out.splitlines() if l.startswith("SEARCH LIMIT REACHED"))
    assert line.startswith("SEARCH LIMIT REACHED IN ") and "30 STEPS" in line


def test_a_run_within_its_limits_says_nothing_of_them():
    r = solve(["(INROOM BOX1 R7)"], world_file=EXAMPLE_I)
    assert r.satisfied() and r.as_json()["stats"]["search_limits_reached"] == 0

