"""Benchmark the reader: a few thousand lines of plan outlines (Figure 7-1 thirty times).

Run:  .venv/bin/python bench/bench_read.py [REPEAT]
Not a test; prints lines read per second (best of REPEAT runs).
"""

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from interpreter.lisp.paths import repo_root  # noqa: E402
from interpreter.lisp.reader import read_all  # noqa: E402


def main(repeat=5):
    path = os.path.join(repo_root(), "..", "shared", "thesis", "figures", "figure-7-1.lisp")
    text = open(path, encoding="utf-8").read() * 30
    lines = text.count("\n")
    read_all("(warm up)")
    best = min(_timed(text) for _ in range(repeat))
    print(f"read {lines} lines in {best:.3f} s: {lines / best:,.0f} lines/s")


def _timed(text):
    """Seconds to read text once."""
    start = time.perf_counter()
    read_all(text)
    return time.perf_counter() - start


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:]))
