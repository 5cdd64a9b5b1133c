"""`hairry plan` from the command line: outlines, JSON, and messages for bad goals."""

import json
import subprocess
import sys

import pytest


def hairry(*args):
    """Run `python -m interpreter ARGS`; return (status, stdout, stderr)."""
    p = subprocess.run([sys.executable, "-m", "interpreter", *args],
                       capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


@pytest.mark.slow
def test_one_line_outline_in_thesis_format():
    status, out, err = hairry("plan", "--one-line", "(inroom box3 r5)")
    assert status == 0, err
    assert out.startswith("(MG1 PROG (EX")
    assert "(1. (NEXTTO HAIRRY-REASONER BOX3))" in out
    assert out.rstrip().endswith("ACTION (PUSHTHRUDR BOX3 D5-6 R5)))))")


@pytest.mark.slow
def test_json_shape():
    status, out, err = hairry("plan", "--json", "(INROOM BOX6 R16)")
    assert status == 0, err
    (plan,) = json.loads(out)["plans"]
    assert plan["goal"] == "(INROOM BOX6 R16)"
    assert plan["actions"] == ["PUSHTHRUDR BOX6 D11-12 R12", "PUSHTHRUDR BOX6 D12-13 R13",
                               "PUSHTHRUDR BOX6 D13-16 R16"]
    assert plan["linkconditions"] == ["(INROOM HAIRRY-REASONER R11)"]
    assert {a["type"] for a in plan["assumptions"]} == {"LINKAGE", "LOGIC", "DOMINANCE"}


@pytest.mark.slow
@pytest.mark.parametrize("goal, message", [
    ("(INROOM BOX6", "<goal 1>:1:1: unclosed '('"),
    ("(INROOM BOX9 R16)", "unknown object BOX9"),
    ("(GLOW BOX6)", "unknown predicate GLOW"),
])
def test_bad_goal_gets_a_message_not_a_traceback(goal, message):
    status, out, err = hairry("plan", goal)
    assert status in (65, 70)
    assert message in err
    assert "Traceback" not in err


@pytest.mark.slow
@pytest.mark.parametrize("goal, message", [
    ("((GLOW) BOX6)", "<goal 1>:1:1: unknown predicate (GLOW) in goal"),
    ('"f.lisp"', 'a goal must be a list such as (PREDICATE OBJECT ...), not "f.lisp"'),
])
def test_a_goal_of_odd_data_is_named_as_lisp_prints_it(capsys, goal, message):
    """A list where the predicate goes, or a string for a goal, is shown as Lisp data, never a Python repr."""
    from interpreter.cli.main import main
    assert main(["plan", goal]) == 70
    err = capsys.readouterr().err
    assert message in err and "<Cons" not in err, err
