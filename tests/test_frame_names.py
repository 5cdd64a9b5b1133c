"""Trial frame names: a fork of the CGEN counter, whose frames are dropped at its end unless kept."""

import re
from io import StringIO

import hy  # noqa: F401  (the planner is written in Hy)
import pytest

from interpreter.conniver import Frames


def names(frames, *prefixes):
    """The names of new frames with these prefixes."""
    return [str(frames.cgen(p).name) for p in prefixes]


def test_a_trials_frames_are_gone_and_the_names_after_it_are_the_shared_counters():
    f, g = Frames(), Frames()
    names(f, "MG", "EX")
    names(g, "MG", "EX")
    before = len(f)
    with f.fork():
        made = names(f, "PCS", "A")
        assert made == ["PCS3", "A4"] and all(n in f for n in made)
    assert not any(n in f for n in made) and len(f) == before
    # The names after the trial are those of a counter the trial never touched.
    assert names(f, "PC", "G") == names(g, "PC", "G") == ["PC3", "G4"]


def test_a_kept_trial_keeps_its_frames_and_its_names():
    f = Frames()
    names(f, "MG")
    with f.fork() as trial:
        names(f, "EX", "PCS")
        trial.keep()
    assert "EX2" in f and "PCS3" in f
    assert names(f, "A") == ["A4"]


def test_a_trial_that_raises_is_dropped():
    f = Frames()
    with pytest.raises(ValueError):
        with f.fork():
            names(f, "EX")
            raise ValueError("x")
    assert "EX1" not in f and names(f, "MG") == ["MG1"] and f.trial is None


def test_nested_trials_an_inner_kept_goes_with_the_outer():
    f = Frames()
    with f.fork():
        names(f, "EX")                       # EX1
        with f.fork() as inner:
            names(f, "PCS")                  # PCS2
            inner.keep()
        with f.fork():
            names(f, "A")                    # A3, dropped
        assert "PCS2" in f and "A3" not in f
        assert names(f, "G") == ["G3"]       # the outer trial's copy went on from the kept inner
    assert len(f) == 0 and names(f, "MG") == ["MG1"]


def test_a_dropped_frame_leaves_its_parent_and_its_parts():
    f = Frames()
    (mg,) = [f.cgen("MG")]
    with f.fork():
        ex = f.cgen("EX", parent=mg)
        pcs = f.cgen("PCS")
    assert ex not in mg.parts and ex.parent is None
    del pcs
    assert len(f) == 1


@pytest.mark.slow
def test_a_runs_trials_leave_no_frame_behind():
    """Example I's LINKER trial links and backpoint shortenings leave none of their frames in the name table."""
    from interpreter.cli import solve as run_command
    from interpreter.conniver import Interpreter

    goals, world = run_command.example_spec("1")
    interp = Interpreter()
    run_command.solve(goals, world_file=world, out=StringIO(), interp=interp)
    frames = interp.db.frames
    assert frames.trial is None
    numbers = [int(re.search(r"\d+$", str(fr.name)).group()) for fr in frames]
    # One frame for each number given out: no trial's frame is left beside a kept one of its number.
    assert len(numbers) > 100 and max(numbers) <= frames.counter
    assert len(set(numbers)) == len(numbers)
