"""hope_on_routes_to_look: the robot goes to look by a route that hopes unknown facts true.

The world is the benchmark's grid r200 s1 g3 (domains.floorgen, seed 1, 200 rooms, 6 boxes,
and bench/worlds.py's three goals).  Its main goal (INROOM BOX4 R144) rests, in the hypothetical
plan, on a door next to the box that no route through doors known to be open reaches.
"""

import io

import pytest

import hy  # noqa: F401  -- the planning system is written in Hy
from domains.floorgen import generate
from interpreter.cli.solve import solve
from interpreter.planner.policy import Policy
from tests.test_random_runs import DOMAIN

GOALS = ["(INROOM BOX4 R144)", "(NEXTTO BOX6 BOX5)", "(STATE D178-192 CLOSED)"]


def run(tmp_path, **changes):
    """grid r200 s1 g3 under the default policy with changes."""
    plan = generate(1, rooms=200, boxes=6, layout="grid")
    floor, world = plan.write(str(tmp_path))
    return solve(GOALS, [DOMAIN, floor], world, out=io.StringIO(), policy=Policy().changed(**changes))


def gave_up(r, goal):
    return any(l.startswith("NO PLAN FOUND FOR ") and l.endswith(goal) for l in r.run.transcript.lines)


@pytest.mark.slow
def test_a_hoped_route_to_look_from_spares_the_walk_across_the_floor(tmp_path):
    """By default the robot sets out for the door by a hoped route, the main goal is planned
    and every goal is met in under 250 actions; without the extension (and with the search
    limits of 14 rooms, limit_places None) it goes out ring by ring to look at doors the failed
    routes met, all over the floor plan, the main goal's planning gives up once, and it takes
    over 350 (381)."""
    on = run(tmp_path)
    assert on.satisfied() and len(on.run.review) < 250
    assert not gave_up(on, "(INROOM BOX4 R144)")
    off = run(tmp_path, hope_on_routes_to_look=False, limit_places=None)
    assert off.satisfied() and len(off.run.review) > 350
    assert gave_up(off, "(INROOM BOX4 R144)")
    assert len(on.run.observer.questions) < len(off.run.observer.questions)
