"""The trace lines of the CONTROLLER, the MAINGOAL planner and the LINKER (--trace N, stderr):
what they say about Example I and small worlds, their nesting, and that the transcript on
stdout is the same with and without them."""

import io

import pytest

from interpreter.cli.main import main
from interpreter.cli.solve import solve
import hy  # noqa: F401  -- the trace is written in Hy
from interpreter.planner.trace import TAG_WIDTH, Trace
from tests.test_run_behaviour import corridor, cut_off_world

def lines_of(err, tag):
    """The text of tag's lines in err (the tag and the indentation stripped), with their depth."""
    out = []
    for line in err.splitlines():
        rest = line[TAG_WIDTH + 1:]
        if line[:TAG_WIDTH].rstrip() == tag:
            out.append(((len(rest) - len(rest.lstrip(" "))) // 2, rest.lstrip(" ")))
    return out


def texts(err, tag):
    return [t for _, t in lines_of(err, tag)]


def without_runtime(out):
    return [l for l in out.splitlines() if not l.startswith("TOTAL RUNTIME")]


@pytest.mark.slow
def test_example_1_at_trace_1(capsys):
    """Example I: the goal order (MG1 (INROOM BOX3 R5) first), each main goal's subplans,
    the links chosen (those the transcript announces), the replan of 7.3; stdout unchanged."""
    assert main(["example", "1"]) == 0
    plain = capsys.readouterr()
    assert plain.err == ""
    assert main(["example", "1", "--trace", "1"]) == 0
    traced = capsys.readouterr()
    assert without_runtime(traced.out) == without_runtime(plain.out)
    err, transcript = traced.err, plain.out.splitlines()

    control = texts(err, "CONTROLLER")
    assert control[:3] == ["2 goal class(es), planned in this order:",
                           "class 1: (INROOM BOX3 R5) (NEXTTO BOX6 BOX1) (NEXTTO BOX4 BOX2) (NEXTTO BOX5 BOX2)",
                           "class 2: (STATE D6-7 CLOSED)"]
    assert "class 1 begun" in control and "class 2 begun" in control

    planned = texts(err, "MAINGOAL")
    assert planned[0] == "MG1 (INROOM BOX3 R5): 1 subplan(s) PCS3"
    started = [l.split(" ", 3)[2:] for l in transcript if l.startswith("INITIATING PLANNING")]
    assert [t.split(":")[0].split(" ", 1) for t in planned] == started

    chosen = [t for t in texts(err, "LINKER") if t.startswith("link chosen: ")]
    announced = [l[len("LINKS SUCCESSFULLY PLANNED ("):-1] for l in transcript
                 if l.startswith("LINKS SUCCESSFULLY PLANNED")]
    assert [t.split()[2] for t in chosen] == announced
    assert chosen[0].startswith(f"link chosen: {announced[0]} into MG1 PCS3")
    replanned = [t for t in control if "replanned for its link (7.3)" in t]
    assert [t.split()[0] for t in replanned] == [l.split()[2] for l in transcript
                                                if l.startswith("INITIATING REPLAN")]
    # Level 1 only: no linking rounds, no candidates.
    assert not any(t.startswith("linking round") for t in control)
    assert not any(t.startswith("candidate ") for t in texts(err, "LINKER"))


def test_nothing_is_written_at_level_0(tmp_path, capsys):
    goals, domain, w = cut_off_world(tmp_path)
    out = io.StringIO()
    solve(goals, domain, w, trace=Trace(0, out))
    assert out.getvalue() == "" and capsys.readouterr().err == ""


def test_stranding_verdicts_and_nesting_at_trace_2(tmp_path):
    """Every plan strands the robot: closing D1-2 (already linked) for good, opening D2-3 only
    blindly; the trace says so, says why D2-3's link goes first after a look, and the LINKER's
    lines sit one step inside the CONTROLLER's round that called it."""
    goals, domain, w = cut_off_world(tmp_path)
    out = io.StringIO()
    solve(goals, domain, w, trace=Trace(2, out))
    err = out.getvalue()
    linker = texts(err, "LINKER")
    assert ("MG21 PCS23 is already linked: its LINKCONDITION holds here; "
            "it strands the robot for good (a link plannable now is cut off)") in linker
    i = linker.index("LINK32 into MG11 PCS13 strands the robot blindly (links not plannable now either)")
    assert linker[i + 1:i + 3] == ["no other plan strands the robot less",
                                   "link chosen: LINK32 into MG11 PCS13, after a look for the facts the other links lacked"]
    assert any(t.startswith("candidate LINK32 into MG11 PCS13: 1 action") for t in linker)
    assert texts(err, "CONTROLLER")[3].startswith("linking round 1: may run now MG1 MG11 MG21")
    assert any(t.startswith("to look before linking, for ") for t in texts(err, "CONTROLLER"))
    round_depth = next(d for d, t in lines_of(err, "CONTROLLER") if t.startswith("linking round 1"))
    assert {d for d, _ in lines_of(err, "LINKER")} == {round_depth + 1}
    assert {d for d, _ in lines_of(err, "MAINGOAL")} == {round_depth}


def test_a_plan_that_waits_for_the_other_is_traced(tmp_path):
    """Closing D1-2 from R1 would shut the robot in: the trace gives the verdict and the link
    chosen instead."""
    domain, w = corridor(tmp_path, 3, "aa", ["D1-2", "D2-3"], ["(STATE D1-2 OPEN)", "(STATE D2-3 OPEN)"])
    out = io.StringIO()
    solve(["(state d2-3 closed)", "(state d1-2 closed)"], domain, w, trace=Trace(1, out))
    linker = texts(out.getvalue(), "LINKER")
    assert linker[0] == ("MG1 PCS3 is already linked: its LINKCONDITION holds here; "
                         "it strands the robot for good (a link plannable now is cut off)")
    assert "link chosen: LINK21 into MG11 PCS13" in linker


@pytest.mark.slow
def test_example_1_replan_at_trace_2():
    """7.3 in Example I: the part of MG18's plan resting on (STATE D2-12 OPEN) is planned again
    from the backpoints' alternatives for it, one step inside the replan's line; the linking
    rounds of level 2 are there too."""
    from interpreter.cli.solve import example_spec
    goals, w = example_spec("1")
    out = io.StringIO()
    solve(goals, None, w, trace=Trace(2, out))
    control = lines_of(out.getvalue(), "CONTROLLER")
    i = next(k for k, (_, t) in enumerate(control) if t.startswith("MG18 replanned for its link (7.3)"))
    depth = control[i][0]
    assert control[i + 1] == (depth + 1, "replanning PC60 (INROOM BOX1 R12) without (STATE D2-12 OPEN)")
    assert control[i + 2] == (depth + 1, "3 alternative(s) for PC60 taken up from the backpoints")
    assert control[i + 3] == (depth + 1, "1 new way(s) for PC60")
    assert control[i + 4] == (depth, "MG18's new subplan PCS20 accepts the link")
    rounds = [t for _, t in control if t.startswith("linking round")]
    assert rounds[0] == "linking round 1: may run now MG1 MG18 MG155; waiting MG273"
