"""The planning REPL on random mixes of input (issue 8): goals, garbage, half-open forms,
answers that are not yes or no, commands, Lisp, Ctrl-C and end of input. It must never
raise, never print a traceback, prompt again after each line, and end with status 0.

`HAIRRY_FUZZ_EXAMPLES=N` runs N examples instead of the default few."""

import io
import os

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from interpreter.cli.repl import PlanningRepl
from tests.test_planning_repl import WORLD1, Input

# Fuzzing: left out of the quick loop (pytest -m "not slow"), run in full by .ci/run.
pytestmark = pytest.mark.slow

EXAMPLES = int(os.environ.get("HAIRRY_FUZZ_EXAMPLES", "12"))

PIECES = [
    # goals, good and bad
    "(inroom box3 r5)", "(state d6-7 closed)", "(inroom box3 r6)", "(nextto box99 box1)",
    "(flies box3)", "inroom", "(inroom ?x r5)", "42", "()",
    # half-open forms, stray parentheses, strings
    "(inroom box3", "r5)", ")", "((", '"unterminated', "'quote", "#weird", "(a . b . c)",
    # the robot's answers, and answers that are none
    "yes", "no", "y", "n", "maybe", "YES", "", "   ",
    # the end of the goal list, commands and Lisp
    "go", "help", "plans", "review", "questions", "world", "world d6-7", "history", "tree",
    "unknowns", "why EX2", "rests-on A1", "reset", "goals", "frobnicate", "(PLUS 1 2)",
    "(CAR 'A)", "(SETQ X (LIST 1 2))", "(DEFUN F (N) (F N))", "(F 1)",
    # Ctrl-C, as the piped test input signals it
    "^C",
]


@settings(max_examples=EXAMPLES, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(PIECES), min_size=1, max_size=25), st.booleans())
def test_planning_repl_survives_any_input(lines, with_world):
    out, err = io.StringIO(), io.StringIO()
    world = WORLD1 if with_world else None
    repl = PlanningRepl(stdin=Input("".join(l + "\n" for l in lines)), stdout=out, stderr=err,
                        world_file=world)
    status = repl.run()
    text = out.getvalue() + err.getvalue()
    assert status == 0, text[-2000:]
    assert "Traceback" not in text and "internal error" not in text, text[-2000:]
    # Whatever happened, the REPL was still prompting when the input ended.
    assert out.getvalue().rstrip(" \n").endswith((">>>", "hairry>", "...")), out.getvalue()[-500:]


class _SecondCtrlC(io.StringIO):
    """Output where the first bare newline written -- the one after a Ctrl-C -- meets another Ctrl-C."""

    armed = True

    def write(self, text):
        if text == "\n" and self.armed:
            self.armed = False
            raise KeyboardInterrupt
        return super().write(text)


def test_a_second_ctrl_c_while_the_first_is_reported_is_survived():
    out, err = _SecondCtrlC(), io.StringIO()
    repl = PlanningRepl(stdin=Input("go\n^C\nhelp\n"), stdout=out, stderr=err)
    try:
        status = repl.run()
    except KeyboardInterrupt:  # the failure, without ending the whole pytest session
        raise AssertionError("the second Ctrl-C ended the REPL") from None
    assert status == 0
    assert not out.armed  # the second Ctrl-C did come
    assert "Commands at hairry>" in out.getvalue()
    assert out.getvalue().rstrip(" \n").endswith("hairry>")
