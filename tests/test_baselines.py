"""bench/baselines.py's replanner logic that needs no Fast Downward: the beliefs it tries, the closings it cuts.

tests/test_bench.py runs the baselines with Fast Downward (skipped without it).
"""

import sys
from pathlib import Path
from types import SimpleNamespace

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

BENCH = Path(__file__).resolve().parent.parent / "bench"
sys.path.insert(0, str(BENCH))
import baselines  # noqa: E402
import worlds  # noqa: E402

from interpreter.planner.session import Session  # noqa: E402
from interpreter.lisp.reader import read_all  # noqa: E402
from interpreter.world.simulator import World  # noqa: E402


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """The 5-room floor of generate(4, rooms=5, boxes=2): R1-D1-2-R2-D2-4-R4-D3-4-R3-D3-5-R5, the robot in R5."""
    spec = worlds.Spec(5, 2, 4, "grid", boxes=2, chosen=("(INROOM BOX2 R3)", "(STATE D1-2 CLOSED)"))
    domain, _, _ = spec.build(str(tmp_path_factory.mktemp("small")))
    session = Session(domain)
    floor = list(session.initial().facts())
    assert baselines.robot_room(World(floor)) == read_all("R5")[0]
    return session, floor


def states(belief):
    """{door name: state name} of a belief."""
    return {str(f.cdr.car): str(f.cdr.cdr.car) for f in belief if str(f.car) == "STATE"}


def test_beliefs_vary_only_unseen_doors_and_end_with_goal_doors_closed(small):
    _, floor = small
    goals = read_all("(STATE D1-2 CLOSED) (STATE D2-4 OPEN)")
    belief = baselines.free_space_belief(floor, goals)
    assert states(belief)["D2-4"] == "CLOSED"          # a door a goal wants OPEN: assumed closed to go and see
    belief = baselines.with_doors(belief, read_all("D3-5"), read_all("CLOSED")[0])   # seen closed
    unseen = set(read_all("D1-2 D2-4 D3-4"))
    tried = baselines.beliefs(belief, unseen, goals)
    assert [why for why, _ in tried] == ["as believed", "every unknown door open", "goal doors to close assumed closed"]
    assert states(tried[0][1]) == states(belief)
    assert states(tried[1][1]) == {"D1-2": "OPEN", "D2-4": "OPEN", "D3-4": "OPEN", "D3-5": "CLOSED"}
    assert states(tried[2][1]) == {"D1-2": "CLOSED", "D2-4": "OPEN", "D3-4": "OPEN", "D3-5": "CLOSED"}
    # What it has seen never varies, and a belief met twice is tried once.
    assert len(baselines.beliefs(tried[1][1], unseen, read_all("(INROOM BOX2 R3)"))) == 1


def replayer(session):
    """An object with Task.replays, for prune_closes, without grounding anything."""
    stub = SimpleNamespace(operators=session.domain.operators, interp=session.interp, goals=[])
    stub.replays = lambda facts, plan, goals=None: baselines.Task.replays(stub, facts, plan, goals)
    return stub


def test_prune_closes_cuts_a_needless_closing_and_keeps_a_needed_one(small):
    session, floor = small
    belief = baselines.free_space_belief(floor)
    plan = read_all("(GOTOD D3-5) (CLOSE D3-5)")       # from R5, the room D3-5 opens into: it stays shut
    stub = replayer(session)
    assert stub.replays(belief, plan, [])
    assert baselines.prune_closes(stub, belief, list(plan), keep=[], goals=[]) == plan[:1]
    # A door the goals want closed is kept, and so is a closing the goals need though the door is not kept.
    assert baselines.prune_closes(stub, belief, list(plan), keep=[plan[1].cdr.car],
                                  goals=[]) == plan
    need = read_all("(STATE D3-5 CLOSED)")
    assert baselines.prune_closes(stub, belief, list(plan), keep=[], goals=need) == plan


def test_door_goals_by_door():
    goals = read_all("(STATE D1-2 CLOSED) (STATE D2-4 OPEN) (INROOM BOX2 R3)")
    assert baselines.door_goals(goals, read_all("CLOSED")[0]) == {goals[0].cdr.car: goals[0]}
    assert baselines.door_goals(goals, read_all("OPEN")[0]) == {goals[1].cdr.car: goals[1]}
