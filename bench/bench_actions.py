"""Actions hairry executes on sets of generated worlds, summed, beside the shortest plan where known.

    .venv/bin/python bench/bench_actions.py mid [N]      # the first N (24) solvable worlds of 12-20 rooms, 3 boxes, 2 goals
    .venv/bin/python bench/bench_actions.py small [N]    # tests/test_random_runs.py's seeds 0..N-1 (40)

A "mid" world is domains.floorgen.generate(1000 + s, rooms 12/16/20, boxes=3) with plan.goals(2),
kept when the random-runs test's oracle says its goals can be met.  "bfs" is the length of the
test's plain breadth-first search's plan in the true world (within 150,000 states; else "-"):
an upper bound on the omniscient optimum, not the optimum -- its moves are macros (a GOTOB
before every push, even straight after the last), so hairry can do better than it.  One line
per world on stderr, then the sums: actions, goals left unmet, and over the worlds with a bfs
plan whose goals were met, hairry's actions against it.
"""

import io
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests")]

import hy  # noqa: E402,F401  -- the planning system is written in Hy
import test_random_runs as T  # noqa: E402
from domains.floorgen import generate  # noqa: E402
from interpreter.cli.solve import solve  # noqa: E402

DOMAIN = os.path.join(ROOT, "domains", "boxes-and-rooms.lisp")


def cases(which, n):
    """(name, plan, goals, bfs plan length or None) of the set."""
    if which == "small":
        for s in range(n):
            c = T.case(s)
            plan, goals = c.plan()
            ok, acts = T.plain_search(plan, goals, limit=300_000)
            yield c.name, plan, goals, len(acts) if ok else None
        return
    got = 0
    for s in range(1000):
        if got >= n:
            return
        rooms, layout = [12, 16, 20][s % 3], "grid" if s % 2 else "graph"
        plan = generate(1000 + s, rooms=rooms, boxes=3, layout=layout)
        goals = plan.goals(2)
        if T.Oracle(plan, goals, limit=100_000).decide() is not True:
            continue
        ok, acts = T.plain_search(plan, goals, limit=150_000)
        got += 1
        yield f"{layout} r{rooms} s{1000 + s}", plan, goals, len(acts) if ok else None


def main(argv):
    which = argv[1] if len(argv) > 1 else "mid"
    n = int(argv[2]) if len(argv) > 2 else (24 if which == "mid" else 40)
    total = unmet = mine = best = 0
    for name, plan, goals, shortest in cases(which, n):
        with tempfile.TemporaryDirectory() as tmp:
            floor, world = plan.write(tmp)
            c = time.process_time()
            r = solve(goals, domain=[DOMAIN, floor], world_file=world, out=io.StringIO())
            cpu = time.process_time() - c
        acts, met = len(r.run.review), r.satisfied()
        total += acts
        unmet += not met
        if met and shortest is not None:
            mine += acts
            best += shortest
        print(f"{name}: {acts} actions, met {met}, bfs {shortest if shortest is not None else '-'}, "
              f"{cpu:.2f} CPU s", file=sys.stderr)
    print(f"{which}: {total} actions, {unmet} with goals unmet; {mine} against bfs {best}"
          f" ({mine / best:.2f}x)" if best else f"{which}: {total} actions, {unmet} unmet")


if __name__ == "__main__":
    main(sys.argv)
