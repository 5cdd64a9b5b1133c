"""The plan's REASONS (6.7.1, Figure 6-5), their queries (6.7.2, (6-25)) and `hairry plan --reasons`."""

import json

import pytest

from interpreter.conniver.matcher import instantiate
from interpreter.lisp.data import Symbol, from_iter
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from tests.test_plan_command import hairry
from tests.test_planner_figures import shape


# Figure 6-5 (thesis lines 760-764), as printed but for three scan slips: COAL read
# GOAL, "in" read IN, and the door restored in two EXECUTE actions that the figure
# prints without it -- (PUSHTHRUDR BOX6 R16) for EX4 and (PUSHTHRUDR BOX6 R12) for
# EX37 -- while it prints EX27's, and every ACTION, in full.  The figure calls EX4's
# PCS both PCS5 and PCS7; frame numbers are compared by prefix only.
FIGURE_6_5 = """
(GOAL MG1 SATISFY MAINGOAL (INROOM BOX6 R16))
(EXECUTE EX4 (PUSHTHRUDR BOX6 D13-16 R16) TO (INROOM BOX6 R16) MG1)
(GOAL PCS5 SATISFY PRECONDITIONS EX4 TO (INROOM BOX6 R16))
(PURPOSE G9 SATISFY PRECONDITION (CONNECTS D13-16 R16 R13) EX4 IN PCS7)
(PURPOSE G18 SATISFY PRECONDITION (TYPE D13-16 DOOR) EX4 IN PCS7)
(GOAL PC26 SATISFY PRECONDITION (INROOM BOX6 R13) EX4 IN PCS7)
(GOAL PC26 SATISFY LOGIC (INROOM BOX6 R13) (STATE D13-16 OPEN))
(EXECUTE EX27 (PUSHTHRUDR BOX6 D12-13 R13) TO (INROOM BOX6 R13) PC26)
(GOAL PCS28 SATISFY PRECONDITIONS EX27 TO (INROOM BOX6 R13))
(PURPOSE G30 SATISFY PRECONDITION (CONNECTS D12-13 R13 R12) EX27 IN PCS28)
(PURPOSE G31 SATISFY PRECONDITION (TYPE D12-13 DOOR) EX27 IN PCS28)
(GOAL PC36 SATISFY PRECONDITION (INROOM BOX6 R12) EX27 IN PCS28)
(GOAL PC36 SATISFY LOGIC (INROOM BOX6 R12) (STATE D12-13 OPEN))
(EXECUTE EX37 (PUSHTHRUDR BOX6 D11-12 R12) TO (INROOM BOX6 R12) PC36)
(GOAL PCS43 SATISFY PRECONDITIONS EX37 TO (INROOM BOX6 R12))
(PURPOSE G45 SATISFY PRECONDITION (CONNECTS D11-12 R12 R11) EX37 IN PCS43)
(PURPOSE G46 SATISFY PRECONDITION (TYPE D11-12 DOOR) EX37 IN PCS43)
(LINKCONDITION A70 (INROOM HAIRRY-REASONER R11) EX37 PCS43)
(PURPOSE A70 SATISFY LOGIC (INROOM HAIRRY-REASONER R11) (STATE D11-12 OPEN))
(PURPOSE A70 SATISFY DOMINANCE (INROOM HAIRRY-REASONER R11) (NEXTTO BOX6 D11-12))
(PURPOSE A52 SATISFY PRECONDITION (STATE D11-12 OPEN) EX37 IN PCS43)
(PURPOSE G55 SATISFY PRECONDITION (INROOM BOX6 R11) EX37 IN PCS43)
(PURPOSE A58 SATISFY PRECONDITION (NEXTTO BOX6 D11-12) EX37 IN PCS43)
(ACTION EXECUTE75 (PUSHTHRUDR BOX6 D11-12 R12) TO (INROOM BOX6 R12) PCS43 EX37)
(PURPOSE G72 SATISFY PRECONDITION (INROOM HAIRRY-REASONER R12) EX27 IN PCS28)
(PURPOSE G72 SATISFY LOGIC (INROOM HAIRRY-REASONER R12) (STATE D12-13 OPEN))
(PURPOSE G72 SATISFY DOMINANCE (INROOM HAIRRY-REASONER R12) (NEXTTO BOX6 D12-13))
(PURPOSE A32 SATISFY PRECONDITION (STATE D12-13 OPEN) EX27 IN PCS28)
(PURPOSE A62 SATISFY PRECONDITION (NEXTTO BOX6 D12-13) EX27 IN PCS28)
(ACTION EXECUTE76 (PUSHTHRUDR BOX6 D12-13 R13) TO (INROOM BOX6 R13) PCS28 EX27)
(PURPOSE G73 SATISFY PRECONDITION (INROOM HAIRRY-REASONER R13) EX4 IN PCS7)
(PURPOSE G73 SATISFY LOGIC (INROOM HAIRRY-REASONER R13) (STATE D13-16 OPEN))
(PURPOSE G73 SATISFY DOMINANCE (INROOM HAIRRY-REASONER R13) (NEXTTO BOX6 D13-16))
(PURPOSE A22 SATISFY PRECONDITION (STATE D13-16 OPEN) EX4 IN PCS7)
(PURPOSE A66 SATISFY PRECONDITION (NEXTTO BOX6 D13-16) EX4 IN PCS7)
(ACTION EXECUTE77 (PUSHTHRUDR BOX6 D13-16 R16) TO (INROOM BOX6 R16) PCS7 EX4)
"""


def q(text):
    """One Lisp datum read from text."""
    (datum,) = read_all(text)
    return datum


@pytest.fixture(scope="module")
def planned():
    """The session and the one subplan of (INROOM BOX6 R16) (Figure 6-6)."""
    from interpreter.planner.session import Session
    s = Session()
    (alt,) = s.plan_goal(q("(INROOM BOX6 R16)"))
    return s, alt


@pytest.fixture(scope="module")
def reasons(planned):
    from interpreter.planner.reasons import plan_reasons
    s, alt = planned
    return plan_reasons(alt.root, instantiate)


def without_shortcuts(root):
    """A copy of the plan with its SHORTCUT entries taken out: Figure 6-4's plan."""
    from interpreter.planner.plan import walk_entries
    root = root.clone()
    for pcs in {id(p): p for (p, _, _) in walk_entries(root)}.values():
        pcs.entries = [e for e in pcs.entries if e.kind != "SHORTCUT"]
    return root


def test_every_purpose_and_action_of_figure_6_5(reasons):
    have = {shape(r) for r in reasons}
    wanted = [f for f in read_all(FIGURE_6_5) if str(f.car) in ("PURPOSE", "ACTION")]
    assert len(wanted) == 24
    missing = [to_string(f) for f in wanted if shape(f) not in have]
    assert not missing


def test_figure_6_5_form_for_form_in_order(planned):
    """Figure 6-4's plan gives Figure 6-5 exactly, in order, besides the LINKAID reason."""
    from interpreter.planner.reasons import plan_reasons
    s, alt = planned
    got = [shape(r) for r in plan_reasons(without_shortcuts(alt.root), instantiate)
           if "LINKAID" not in to_string(r)]
    assert [to_string(r) for r in got] == [to_string(shape(f)) for f in read_all(FIGURE_6_5)]


def test_6_25_finds_the_main_goal(planned, reasons):
    """(6-25): the reason matched by (GOAL ?WHAT SATISFY ? (INROOM BOX6 R16)) names MG1."""
    from interpreter.planner.reasons import fetch_reasons
    s, alt = planned
    hits = fetch_reasons(reasons, q("(GOAL ?WHAT SATISFY ? (INROOM BOX6 R16))"), s.interp)
    assert [b[Symbol("WHAT")] for (_, b) in hits] == [Symbol(alt.root.name)]
    assert alt.root.name.startswith("MG")


def test_observability_query(planned, reasons):
    """6.7.2: where the robot is in R12 or R16 before the goal -- G72 in R12, as the thesis finds."""
    from interpreter.planner.reasons import fetch_reasons
    s, _ = planned
    s.interp.eval_text("(DEFUN R12-OR-R16? (X) (MEMQ X '(R12 R16)))")
    pattern = q("(PURPOSE ?WHAT2 SATISFY PRECONDITION"
                " (INROOM HAIRRY-REASONER (!R ?WHERE R12-OR-R16?)) . ?)")
    hits = fetch_reasons(reasons, pattern, s.interp)
    assert hits
    first = hits[0][1]
    assert shape(first[Symbol("WHAT2")]) == Symbol("G")
    assert first[Symbol("WHERE")] == Symbol("R12")


def test_linkcondition_names_its_linkaid(planned, reasons):
    from interpreter.planner.reasons import fetch_reasons
    from interpreter.planner.plan import plan_assumptions
    s, alt = planned
    (link,) = [n for (n, _, t, _) in plan_assumptions(alt.root, instantiate) if t == "LINKAGE"]
    hits = fetch_reasons(reasons, q("(LINKCONDITION ?A (INROOM HAIRRY-REASONER R11) LINKAID ?DOORS ?WHY)"))
    assert len(hits) == 1
    (_, b), = hits
    assert b[Symbol("A")] == Symbol(link)
    assert to_string(b[Symbol("DOORS")]) == "(D11-12)"
    assert to_string(b[Symbol("WHY")]) == "(STATE D11-12 OPEN)"
    # and the figure's own form: the LINKCONDITION of the innermost EXECUTE's PCS
    assert fetch_reasons(reasons, q("(LINKCONDITION ?A (INROOM HAIRRY-REASONER R11) ?EX ?PCS)"))


def test_shortcut_reasons(reasons):
    from interpreter.planner.reasons import fetch_reasons
    (hit,) = fetch_reasons(reasons, q("(SHORTCUT ?SC IF (STATE D12-16 OPEN) REPLACE ?WHAT)"))
    sc, what = hit[1][Symbol("SC")], hit[1][Symbol("WHAT")]
    assert shape(sc) == Symbol("SC") and shape(what) == Symbol("MG")
    # The shortcut's segment has its own reasons, serving the SC frame.
    pattern = from_iter([Symbol("EXECUTE"), Symbol("?EX"), q("(PUSHTHRUDR BOX6 D12-16 R16)"),
                         Symbol("TO"), q("(INROOM BOX6 R16)"), sc])
    assert len(fetch_reasons(reasons, pattern)) == 1


def test_without_the_session_the_dominance_tags_are_the_same(planned, reasons):
    """LINKAID notes its tag on every matching pending entry, moved or not ((6-19): M2 beside
    M1), so the reasons need no session to find what a DOMINANCE assumption rests on."""
    from interpreter.planner.reasons import plan_reasons
    s, alt = planned
    bare = [to_string(r) for r in plan_reasons(alt.root, instantiate)]
    full = [to_string(r) for r in reasons]
    assert bare == full
    assert sum(" SATISFY DOMINANCE (INROOM HAIRRY-REASONER " in r for r in bare) >= 3
    assert any(" SATISFY DOMINANCE (INROOM HAIRRY-REASONER R12) (NEXTTO BOX6 D12-16)" in r for r in bare)


@pytest.mark.slow
def test_plan_reasons_command():
    status, out, err = hairry("plan", "--reasons", "(INROOM BOX6 R16)")
    assert status == 0, err
    assert "not recorded" not in out
    lines = out.splitlines()
    start = lines.index("(GOAL MG1 SATISFY MAINGOAL (INROOM BOX6 R16))")
    printed = {shape(q(line)) for line in lines[start:]}
    for f in read_all(FIGURE_6_5):
        assert shape(f) in printed, to_string(f)
    assert any(line.startswith("(SHORTCUT SC") and "IF (STATE D12-16 OPEN) REPLACE MG1" in line
               for line in lines[start:])


@pytest.mark.slow
def test_plan_json_reasons_and_shortcuts():
    status, out, err = hairry("plan", "--json", "--reasons", "(INROOM BOX6 R16)")
    assert status == 0, err
    (plan,) = json.loads(out)["plans"]
    (sc,) = plan["shortcuts"]
    assert sc["if"] == "(STATE D12-16 OPEN)"
    assert sc["replaces"] == "MG1"
    assert sc["actions"] == ["PUSHTHRUDR BOX6 D12-16 R16"]
    assert sc["frame"].startswith("SC")
    assert plan["reasons"][0] == "(GOAL MG1 SATISFY MAINGOAL (INROOM BOX6 R16))"
    shaped = {to_string(shape(q(r))) for r in plan["reasons"]}
    assert "(PURPOSE A SATISFY LOGIC (INROOM HAIRRY-REASONER R11) (STATE D11-12 OPEN))" in shaped


@pytest.mark.slow
def test_plan_json_without_reasons_has_shortcuts_only():
    status, out, err = hairry("plan", "--json", "(INROOM BOX6 R16)")
    assert status == 0, err
    (plan,) = json.loads(out)["plans"]
    assert "reasons" not in plan
    assert [s["if"] for s in plan["shortcuts"]] == ["(STATE D12-16 OPEN)"]
