"""The share of generated worlds with unknown box rooms whose goals hairry meets, against an oracle.

    .venv/bin/python bench/bench_unknown_places.py [N] [P] [FIELD...]
        # N worlds (200), each box's room left out with chance P (0.5), each policy FIELD turned off

World s (s = 0, 1, ...) is domains.floorgen.generate(5000 + s, 4-9 rooms, 1-3 boxes,
grid or graph, p_unplaced=P) with plan.goals(1-3); a world whose floor plan gives every
box's room is passed over, so that each of the N holds at least one box the robot must
search for.  domains/oracle.py decides, by a breadth-first search over the true world,
whether the goals can be met with full knowledge.  Each run is stopped after 600
transcript lines or 60 seconds (tests/test_random_runs.py's watchdog).  One line per
world on stderr; then the counts: solvable worlds and how many of them ended with every
goal met (and of those whose goals name a box left out, how many), unsolvable ones and how many ended without (as they must) and without an error,
runs that raised or ran away, and the seconds taken.
"""

import os
import random
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]

import hy  # noqa: E402,F401  -- the planning system is written in Hy
import test_random_runs as T  # noqa: E402
from domains.floorgen import generate  # noqa: E402
from domains.oracle import Oracle  # noqa: E402
from interpreter.cli.solve import solve  # noqa: E402
from interpreter.planner.policy import Policy  # noqa: E402

DOMAIN = os.path.join(ROOT, "domains", "boxes-and-rooms.lisp")


def names_unplaced(plan, goals):
    """True when a goal names a box whose room the floor plan leaves out."""
    return any(b in g.replace("(", " ").replace(")", " ").split() for g in goals for b in plan.unplaced)


def worlds(n, p):
    """(name, plan, goals) of the first n generated worlds with a box whose room is left out."""
    got = 0
    for s in range(5000, 5000 + 100 * n):
        if got >= n:
            return
        rng = random.Random(f"bench-unknown-places:{s}")
        plan = generate(s, rooms=rng.randint(4, 9), boxes=rng.randint(1, 3),
                        layout=rng.choice(("grid", "graph")), p_unplaced=p)
        if not plan.unplaced:
            continue
        got += 1
        yield f"s{s} r{len(plan.rooms)} b{len(plan.boxes)} u{len(plan.unplaced)}", plan, plan.goals(rng.randint(1, 3))


def run(plan, goals, policy):
    """Solve goals on plan against its true world under policy: 'met', 'unmet', or 'error: ...'."""
    with tempfile.TemporaryDirectory() as tmp:
        floor, world = plan.write(tmp)
        dog = T.Watchdog(max_lines=600, max_seconds=60.0)
        try:
            result = solve(goals, domain=[DOMAIN, floor], world_file=world, out=dog, policy=policy)
        except Exception as err:  # noqa: BLE001 -- any exception is a failed run, counted
            return f"error: {type(err).__name__}: {str(err).splitlines()[0][:160]}"
    return "met" if result.satisfied() else "unmet"


def main(argv):
    n = int(argv[1]) if len(argv) > 1 else 200
    p = float(argv[2]) if len(argv) > 2 else 0.5
    off = argv[3:]
    policy = Policy().changed(**{f: False for f in off})
    counts = {}
    start = time.perf_counter()
    for name, plan, goals in worlds(n, p):
        verdict = Oracle(plan, goals).decide()
        outcome = run(plan, goals, policy)
        kind = {True: "solvable", False: "unsolvable", None: "undecided"}[verdict]
        key = (kind, outcome if not outcome.startswith("error") else "error")
        counts[key] = counts.get(key, 0) + 1
        if names_unplaced(plan, goals):
            counts[key + ("named",)] = counts.get(key + ("named",), 0) + 1
        print(f"{name:20} {kind:10} {outcome}  {' '.join(goals)}", file=sys.stderr, flush=True)
    seconds = time.perf_counter() - start
    solvable = sum(v for (k, *rest), v in counts.items() if k == "solvable" and not rest[1:])
    met = counts.get(("solvable", "met"), 0)
    named = sum(v for (k, *rest), v in counts.items() if k == "solvable" and rest[1:])
    unsolvable = sum(v for (k, *rest), v in counts.items() if k == "unsolvable" and not rest[1:])
    print(f"worlds {n} (p_unplaced {p:g}{', off: ' + ' '.join(off) if off else ''}), {seconds:.0f} s")
    print(f"solvable {solvable}: goals met {met} ({100 * met / max(solvable, 1):.1f}%), "
          f"unmet {counts.get(('solvable', 'unmet'), 0)}, error {counts.get(('solvable', 'error'), 0)}; "
          f"of the {named} whose goals name a box left out, met {counts.get(('solvable', 'met', 'named'), 0)}")
    print(f"unsolvable {unsolvable}: ended unmet {counts.get(('unsolvable', 'unmet'), 0)}, "
          f"error {counts.get(('unsolvable', 'error'), 0)}, met {counts.get(('unsolvable', 'met'), 0)}")
    undecided = sum(v for (k, *rest), v in counts.items() if k == "undecided" and not rest[1:])
    if undecided:
        print(f"undecided by the oracle: {undecided}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
