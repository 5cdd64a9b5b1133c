"""Benchmark the large inputs that unit tests check for their results only (tests are never timed).

Run:  .venv/bin/python bench/bench_sizes.py [REPEAT]
Not a test; prints seconds (best of REPEAT runs) for: generating 200-room floor plans
(domains.floorgen, both layouts), drawing a 200-room floor plan as SVG (hairry draw
floor), and the bare Lisp REPL on tests/test_sandbox.py's long input (5,000 entries, then
one form open for 5,000 lines).
"""

import io
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import hy  # noqa: E402,F401  -- the planning system is written in Hy

from interpreter.cli.draw import draw_floor  # noqa: E402
from interpreter.lisp.evaluator import Interpreter  # noqa: E402
from domains.floorgen import generate  # noqa: E402
from interpreter.lisp.repl import Repl  # noqa: E402

# tests/test_sandbox.py::test_repl_keeps_up_with_long_input's input.
REPL_TEXT = "".join(f"(SETQ X{i} {i})\n" for i in range(5000)) + "(LIST\n" + " 1\n" * 5000 + ")\n"


def floorgen(layout):
    """Generate a 200-room, 20-box floor plan and write out its texts."""
    plan = generate(11, rooms=200, boxes=20, layout=layout)
    return plan.floor_text() + plan.world_text()


def drawing(path):
    """Draw the floor plan in path as SVG text."""
    return draw_floor(domain=[path]).svg()


def repl():
    """The bare REPL over REPL_TEXT."""
    interp = Interpreter()
    out = io.StringIO()
    interp.out = out
    Repl(interp, io.StringIO(REPL_TEXT), out, io.StringIO()).run()


def main(repeat=3):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "floor-200.lisp")
        with open(path, "w", encoding="utf-8") as f:
            f.write(generate(11, rooms=200, boxes=20, layout="grid").floor_text())
        cases = [
            ("floorgen, 200 rooms, grid", lambda: floorgen("grid")),
            ("floorgen, 200 rooms, graph", lambda: floorgen("graph")),
            ("draw floor, 200 rooms (load + layout + SVG)", lambda: drawing(path)),
            (f"bare REPL, {REPL_TEXT.count(chr(10))} lines of input", repl),
        ]
        for name, run in cases:
            best = min(_timed(run) for _ in range(repeat))
            print(f"{name}: {best:.3f} s")


def _timed(run):
    """Seconds to call run once."""
    start = time.perf_counter()
    run()
    return time.perf_counter() - start


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:]))
