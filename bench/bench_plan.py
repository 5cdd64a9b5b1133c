"""Benchmark (not a test): time main-goal planning of the thesis's goals on Appendix I's floor plan.

Run: .venv/bin/python bench/bench_plan.py [REPEATS]
"""

import sys
import time

from interpreter.planner.session import Session
from interpreter.lisp.reader import read_all

# The goals of Example I that plan from the initial model alone, and Figure 6-4's.
GOALS = ["(INROOM BOX3 R5)", "(NEXTTO BOX6 BOX1)", "(NEXTTO BOX4 BOX2)",
         "(NEXTTO BOX5 BOX2)", "(INROOM BOX6 R16)"]


def main() -> None:
    """Print the seconds each goal's planning takes (best of the repeats) and the load time."""
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    t0 = time.perf_counter()
    session = Session()
    print(f"load domain and floor plan: {time.perf_counter() - t0:.3f} s")
    total = 0.0
    for text in GOALS:
        goal = read_all(text)[0]
        best = min(_time(session, goal) for _ in range(repeats))
        total += best
        print(f"plan {text}: {best:.3f} s")
    print(f"all five: {total:.3f} s (the thesis's PDP-10: about 360 s for Example I's planning)")


def _time(session, goal) -> float:
    """Seconds to plan goal once."""
    t = time.perf_counter()
    session.plan_goal(goal)
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
