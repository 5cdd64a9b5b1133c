"""The trace: tagged, indented lines on stderr, by level."""

import io
import subprocess
import sys

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.planner.trace import TAGS, Trace


def test_lines_are_tagged_indented_and_kept_to_their_level():
    out = io.StringIO()
    t = Trace(2, out)
    t.say(1, "CONTROLLER", "class 1")
    with t.nested():
        t.say(2, "PLANNER", "step 1")
        t.say(3, "PLANNER", "a lookup")  # deeper than the trace goes
    t.say(1, "LINKER", "LINK357")
    width = max(map(len, TAGS))
    assert out.getvalue().splitlines() == [
        "CONTROLLER".ljust(width) + " class 1",
        "PLANNER".ljust(width) + "   step 1",
        "LINKER".ljust(width) + " LINK357",
    ]
    assert t.depth == 0


def test_level_zero_says_nothing_and_on_tells_the_level():
    out = io.StringIO()
    t = Trace(0, out)
    t.say(1, "EXECUTOR", "x")
    assert out.getvalue() == ""
    on = getattr(t, hy.mangle("on?"))
    assert not on(1) and on(0)
    assert getattr(Trace(3, out), hy.mangle("on?"))(3)


def test_a_bad_tag_or_level_is_refused():
    with pytest.raises(ValueError):
        Trace(4)
    with pytest.raises(ValueError):
        Trace(1, io.StringIO()).say(1, "NOBODY", "x")


def test_nesting_is_undone_after_an_error():
    t = Trace(1, io.StringIO())
    with pytest.raises(RuntimeError):
        with t.nested():
            raise RuntimeError
    assert t.depth == 0


@pytest.mark.parametrize("value", ["4", "-1", "x"])
def test_the_trace_option_takes_0_to_3(value):
    r = subprocess.run([sys.executable, "-m", "interpreter", "plan", "--trace", value, "(INROOM BOX3 R5)"],
                       capture_output=True, text=True)
    assert r.returncode == 64, r.stderr
    assert "--trace" in r.stderr and "Traceback" not in r.stderr
