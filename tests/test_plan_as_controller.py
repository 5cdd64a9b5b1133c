"""`hairry plan G1 G2 ...` plans several goals as the CONTROLLER does: classes, order, intermediate models."""

import json
import os
import re

import pytest

from interpreter.cli.main import main
from interpreter.lisp.data import Cons, Symbol
from interpreter.lisp.paths import repo_root
from interpreter.lisp.reader import read_all
from tests.test_planner_figures import figure, shape

HEADING = re.compile(r";; (MG\d+) (\(.*\)), class (\d+)(?:, after (.*))?$")


def plan(capsys, *argv):
    """Run `hairry plan ARGV` in this process: (status, stdout, stderr)."""
    status = main(["plan", *argv])
    out, err = capsys.readouterr()
    return status, out, err


def sections(out):
    """The printed plans: [(MG name, goal, class, after, outline text)], in the order printed."""
    found, lines = [], out.splitlines()
    for i, line in enumerate(lines):
        m = HEADING.match(line)
        if m:
            end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith(";; ")), len(lines))
            found.append((m.group(1), m.group(2), int(m.group(3)), m.group(4), "\n".join(lines[i + 1:end])))
    return found


def subplans(outline):
    """Each subplan of an outline as an outline of its own: (MG PROG (OR a b)) gives (MG PROG a), (MG PROG b)."""
    name, prog, body = outline.car, outline.cdr.car, outline.cdr.cdr.car
    alts = list(body)[1:] if type(body) is Cons and body.car == Symbol("OR") else [body]
    return [Cons(name, Cons(prog, Cons(a, None))) for a in alts]


@pytest.fixture(scope="module")
def example_1():
    """`hairry plan` with Example I's five goals, as typed: its standard output."""
    import contextlib
    import io
    from interpreter.cli.solve import example_spec
    goals, _ = example_spec("1")
    buf = io.StringIO()  # capsys is per test; the plans are made once for the module
    with contextlib.redirect_stdout(buf):
        assert main(["plan", *goals]) == 0
    return buf.getvalue()


@pytest.mark.slow
def test_example_1_goals_are_planned_in_the_controllers_order(example_1):
    """The first class's goals, frame names and order are those of the run (its INITIATING PLANNING
    lines), MG1 (INROOM BOX3 R5) first; the door's state, class 2, last."""
    transcript = open(os.path.join(repo_root(), "transcripts", "example-1.transcript"), encoding="utf-8").read()
    run = re.findall(r"^INITIATING PLANNING (MG\d+) (\(.*\))$", transcript, re.M)
    ours = [(name, goal) for name, goal, klass, _, _ in sections(example_1)]
    assert ours[0] == ("MG1", "(INROOM BOX3 R5)")
    assert [k for _, _, k, _, _ in sections(example_1)] == [1, 1, 1, 1, 2]
    assert ours[:4] == run[:4]
    assert ours[4][1] == "(STATE D6-7 CLOSED)"


@pytest.mark.slow
def test_example_1_gives_figure_9_3_for_nextto_box5_box2(example_1):
    """(NEXTTO BOX5 BOX2) is planned in the model (NEXTTO BOX4 BOX2)'s plan leaves: Figure 9-3."""
    by_goal = {goal: (name, after, text) for name, goal, _, after, text in sections(example_1)}
    box4, _, box4_text = by_goal["(NEXTTO BOX4 BOX2)"]
    _, after, text = by_goal["(NEXTTO BOX5 BOX2)"]
    assert after == box4
    (outline,) = read_all(text)
    assert shape(figure("figure-9-3.lisp")) in [shape(s) for s in subplans(outline)]
    (box4_outline,) = read_all(box4_text)
    assert len(subplans(box4_outline)) == 1  # its other subplan is pruned (9.1, 6:38:42)


def test_a_later_goal_is_planned_where_the_earlier_plan_leaves_its_box(capsys):
    """The second goal about BOX6 is planned from where the first one's plan leaves BOX6: its
    fact (INROOM BOX6 R16) is labelled with that plan (MG PCS), not INITIAL."""
    status, out, err = plan(capsys, "(inroom box6 r15)", "(inroom box6 r16)")
    assert status == 0, err
    (first, _, _, _, _), (second, goal, _, after, text) = sections(out)
    # Last typed first (one class, one rank): R16's goal is planned first, R15's in its model.
    assert sections(out)[0][1] == "(INROOM BOX6 R16)" and goal == "(INROOM BOX6 R15)"
    assert after == first
    assert f"(INROOM BOX6 R16) ({first} PCS" in " ".join(text.split())


def test_one_line_and_a_goal_that_holds(capsys):
    """--one-line prints each outline on one line after its heading; a goal that holds is said, not planned."""
    status, out, err = plan(capsys, "--one-line", "(inroom box3 r6)", "(state d6-7 closed)", "(inroom box6 r16)")
    assert status == 0, err
    lines = out.splitlines()
    assert lines[0].startswith(";; MG") and "(INROOM BOX6 R16), class 1" in lines[0]
    assert lines[1].startswith("(MG") and lines[1].count("(") == lines[1].count(")")
    assert lines[2] == ";; (INROOM BOX3 R6), class 1: holds in the initial model, nothing to plan"
    assert re.fullmatch(r";; MG\d+ \(STATE D6-7 CLOSED\), class 2", lines[3])
    assert len(lines) == 5


def test_json_of_several_goals(capsys):
    """--json gives one object a goal, in planning order, with its class and the plans it follows."""
    status, out, err = plan(capsys, "--json", "(inroom box6 r15)", "(inroom box6 r16)")
    assert status == 0, err
    first, second = json.loads(out)["plans"]
    assert (first["goal"], first["class"], first["after"]) == ("(INROOM BOX6 R16)", 1, [])
    assert (second["goal"], second["after"]) == ("(INROOM BOX6 R15)", [first["frame"]])
    assert second["actions"][-1].startswith("PUSHTHRUDR BOX6")


def test_a_goal_without_a_plan_among_several_is_a_positioned_error(capsys):
    status, out, err = plan(capsys, "(inroom box6 r16)", "(inroom d6-7 r5)")
    assert status == 70
    assert "<goal 2>:1:1: no plan found for (INROOM D6-7 R5): no operator can achieve (INROOM D6-7 R5)" in err
    assert "Traceback" not in err and "internal error" not in err


def test_help_says_what_several_goals_do(capsys):
    assert main(["plan", "--help"]) == 0
    out = " ".join(capsys.readouterr().out.split())
    assert "as `hairry solve` plans them: in goal classes" in out and "intermediate model" in out


def test_unknowns_of_each_goal_are_its_own_plannings(capsys):
    """--unknowns after each outline names the unknown-failures of that goal's own planning."""
    status, out, err = plan(capsys, "--unknowns", "(inroom box3 r5)", "(inroom box6 r16)")
    assert status == 0, err
    said = re.findall(r"^\d+ unknown-failures? met planning (\(.*?\)) \[(MG\d+)\]", out, re.M)
    assert said == [(goal, name) for name, goal, _, _, _ in sections(out)]
    assert [goal for goal, _ in said] == ["(INROOM BOX6 R16)", "(INROOM BOX3 R5)"]
