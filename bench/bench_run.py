"""Benchmark (not a test): time the whole runs of Examples I and II, end to end.

Run: .venv/bin/python bench/bench_run.py [REPEATS]

Each repeat builds a fresh session (loading the domain and floor plan), plans, links,
executes and observes against the example's real world, as `hairry example N` does.
The thesis's MACLISP run took 775.814 s (Example I) and 726.2 s (Example II).
"""

import sys
import time

from interpreter.cli.solve import example_spec, solve

THESIS_SECONDS = {"1": 775.814, "2": 726.2}


def main() -> None:
    """Print the best wall and CPU seconds of the repeats for each example, and the speed-up."""
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    for n in ("1", "2"):
        goals, world = example_spec(n)
        best_wall, best_cpu, result = None, None, None
        for _ in range(repeats):
            w, c = time.perf_counter(), time.process_time()
            result = solve(goals, None, world)
            w, c = time.perf_counter() - w, time.process_time() - c
            best_wall = w if best_wall is None else min(best_wall, w)
            best_cpu = c if best_cpu is None else min(best_cpu, c)
        run = result.run
        print(f"Example {n}: {len(run.review)} actions, {len(run.observer.questions)} questions, "
              f"satisfied={result.satisfied()}; best of {repeats}: {best_wall:.3f} s wall, "
              f"{best_cpu:.3f} s CPU, planning {run.session.planning_seconds:.3f} s CPU; "
              f"{THESIS_SECONDS[n] / best_wall:,.0f} times the thesis's {THESIS_SECONDS[n]} s")


if __name__ == "__main__":
    main()
