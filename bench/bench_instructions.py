"""One warm-up run of a thesis Example, then N more: run under callgrind, N=1 minus N=0 is one run's instructions.

    export PYTHONHASHSEED=0
    valgrind --tool=callgrind --callgrind-out-file=/dev/null .venv/bin/python bench/bench_instructions.py 0
    valgrind --tool=callgrind --callgrind-out-file=/dev/null .venv/bin/python bench/bench_instructions.py 1

(the "Collected" line of each; optional second argument: the Example, 1 or 2).  In place of N,
`loaded` makes the run after the warm-up one whose Run.solve does nothing (the session
made, the domain loaded): 1 minus `loaded` is Run.solve alone, what TOTAL RUNTIME times.  Run it once
without valgrind first, with bytecode caching on, so that Hy's compiling is not counted.
A fixed hash seed keeps the counts from moving with the order of sets and dicts of strings.
To see where the instructions go, give --callgrind-out-file a real file for each N and
compare `callgrind_annotate FILE` of the two.
"""

import io
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from interpreter.cli import solve as run_command  # noqa: E402


def main() -> None:
    """Warm up with one run, then run the Example N more times (output discarded), or once loaded only."""
    loaded = len(sys.argv) > 1 and sys.argv[1] == "loaded"
    n = 1 if loaded else int(sys.argv[1]) if len(sys.argv) > 1 else 1
    goals, world = run_command.example_spec(sys.argv[2] if len(sys.argv) > 2 else "1")
    for i in range(1 + n):
        if loaded and i == 1:
            from interpreter.planner.controller import Run

            Run.solve = lambda self, goals: True
        run_command.solve(goals, world_file=world, out=io.StringIO())


if __name__ == "__main__":
    main()
