"""Explanations from the recorded reasons (issue 7, item 3): why, rests-on, unknowns.

On Figure 6-6's goal (INROOM BOX6 R16): the plan pushes BOX6 from R11 through D11-12,
D12-13 and D13-16, with the shortcut through D12-16 if that door is seen open from R12.
Frame numbers are read from the plan itself, never written down.
"""

import io
import json
import os
import re

import pytest

from interpreter.cli.main import main
from interpreter.conniver.matcher import instantiate
from interpreter.cli.repl import PlanningRepl
from interpreter.lisp.printer import to_string
from tests.test_reasons import q

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORLD1 = os.path.join(REPO, "domains", "worlds", "example-1.lisp")
GOAL = "(INROOM BOX6 R16)"
FIRST_PUSH = "PUSHTHRUDR BOX6 D11-12 R12"
SECOND_PUSH = "PUSHTHRUDR BOX6 D12-13 R13"


@pytest.fixture(scope="module")
def planned():
    """The planner and the one subplan of (INROOM BOX6 R16) (Figure 6-6)."""
    from interpreter.planner.session import Session
    s = Session()
    alts = s.plan_goal(q(GOAL))
    assert len(alts) == 1
    return s.planner, alts


@pytest.fixture(scope="module")
def frames(planned):
    """The frame names the assertions need, looked up in the plan's tree."""
    from interpreter.planner.shortcut_generator import find_node
    _, (alt,) = planned
    root = alt.root
    pc13 = find_node(root, q("(INROOM BOX6 R13)"))
    pc12 = find_node(root, q("(INROOM BOX6 R12)"))
    sc = [e for e in pc13.ex.pcs.entries if e.kind == "SHORTCUT"]
    assert len(sc) == 1
    return {"MG": root.name, "EX": root.ex.name, "PC13": pc13.name, "EX13": pc13.ex.name,
            "EXECUTE13": pc13.ex.exec_name, "PCS13": pc13.ex.pcs.name, "PC12": pc12.name, "EX12": pc12.ex.name,
            "PCS12": pc12.ex.pcs.name, "SC": sc[0].name}


# ============================================================ why


@pytest.mark.slow
def test_why_the_d12_13_push_names_its_pc_and_the_main_goal(planned, frames):
    from interpreter.planner.explain import explain_why
    _, alts = planned
    (line,) = explain_why(alts, SECOND_PUSH)
    f = frames
    assert line == (f"{f['EXECUTE13']} (PUSHTHRUDR BOX6 D12-13 R13) achieves (INROOM BOX6 R13) [{f['PC13']}], "
                    f"a precondition of {f['EX']} (PUSHTHRUDR BOX6 D13-16 R16), "
                    f"which achieves the main goal (INROOM BOX6 R16) [{f['MG']}]")


@pytest.mark.slow
def test_why_by_frame_name_and_by_action_agree(planned, frames):
    from interpreter.planner.explain import explain_why
    _, alts = planned
    by_action = explain_why(alts, SECOND_PUSH)
    assert explain_why(alts, frames["EXECUTE13"]) == by_action
    assert explain_why(alts, "(pushthrudr box6 d12-13 r13)") == by_action
    assert explain_why(alts, frames["EXECUTE13"].lower()) == by_action
    # The EX frame says the same of its action.
    (ex,) = explain_why(alts, frames["EX13"])
    assert ex == by_action[0].replace(frames["EXECUTE13"], frames["EX13"], 1)


def test_why_the_first_push_goes_up_three_levels(planned, frames):
    from interpreter.planner.explain import explain_why
    _, alts = planned
    (line,) = explain_why(alts, FIRST_PUSH)
    f = frames
    assert f"achieves (INROOM BOX6 R12) [{f['PC12']}], a precondition of {f['EX13']} (PUSHTHRUDR BOX6 D12-13 R13)" in line
    assert f"which achieves (INROOM BOX6 R13) [{f['PC13']}], a precondition of {f['EX']}" in line
    assert line.endswith(f"which achieves the main goal (INROOM BOX6 R16) [{f['MG']}]")


def test_every_frame_leads_to_the_main_goal(planned, frames):
    """why of every named frame of the plan ends at MG (or is MG)."""
    from interpreter.planner.explain import explain_why, plan_index
    _, alts = planned
    names = list(plan_index(alts[0].root))
    assert len(names) > 30
    for name in names:
        (line,) = explain_why(alts, name)
        assert line.startswith(name), line
        if name == frames["MG"]:
            assert line == f"{name} is the main goal (INROOM BOX6 R16): it serves no other goal"
        else:
            assert f"the main goal (INROOM BOX6 R16) [{frames['MG']}]" in line, line


def test_why_of_facts_assumptions_and_the_shortcut(planned, frames):
    from interpreter.planner.explain import explain_why
    from interpreter.planner.plan import walk_entries
    _, (alt,) = planned
    entries = {to_string(instantiate(e.cond, pcs.bindings)): e for pcs, _, e in walk_entries(alt.root)
               if e.kind in ("FACT", "ASSUMPTION")}
    # The robot in R12 (a fact of the plan's PRESENT model): two assumptions rest on it.
    g = entries["(INROOM HAIRRY-REASONER R12)"]
    (line,) = explain_why([alt], g.name)
    assert line.startswith(f"{g.name} (INROOM HAIRRY-REASONER R12) (a fact of PRESENT) is a precondition of "
                           f"{frames['EX13']} (PUSHTHRUDR BOX6 D12-13 R13)")
    assert line.endswith("; the LOGIC assumption (STATE D12-13 OPEN) rests on it"
                         "; the DOMINANCE assumption (NEXTTO BOX6 D12-13) rests on it")
    # The LINKAGE assumption carries the LINKAID: the link must come through D11-12.
    a = entries["(INROOM HAIRRY-REASONER R11)"]
    (line,) = explain_why([alt], a.name)
    assert "(a LINKAGE assumption) is a precondition of " in line
    assert line.endswith("LINKAID: the link must come through (D11-12) for (STATE D11-12 OPEN)")
    # The shortcut stands in for the main goal's plan.
    (line,) = explain_why([alt], frames["SC"])
    assert line.startswith(f"{frames['SC']}, taken if (STATE D12-16 OPEN) is seen, achieves (INROOM BOX6 R16) by ")
    assert "(PUSHTHRUDR BOX6 D12-16 R16) instead of the plan of the main goal (INROOM BOX6 R16)" in line


@pytest.mark.slow
def test_unknown_step_lists_valid_names(planned, frames):
    from interpreter.planner.explain import UnknownStep, explain_rests_on, explain_why
    _, alts = planned
    for do in (explain_why, explain_rests_on):
        with pytest.raises(UnknownStep) as err:
            do(alts, "PUSHTHRUDR BOX6 D1-2 R1")
        msg = err.value.message
        assert msg.startswith("no step PUSHTHRUDR BOX6 D1-2 R1 in the plan of (INROOM BOX6 R16)")
        assert frames["MG"] in msg and frames["SC"] in msg
        assert 'or an action such as "PUSHTHRUDR BOX6 D13-16 R16"' in msg
    with pytest.raises(UnknownStep):
        explain_why(alts, "(unbalanced")


# ============================================================ rests-on


def test_rests_on_the_first_push(planned, frames):
    """The LINKAGE assumption (robot in R11) with its LINKAID D11-12, the LOGIC door, the DOMINANCE box."""
    from interpreter.planner.explain import explain_rests_on
    _, alts = planned
    lines = explain_rests_on(alts, FIRST_PUSH)
    assert re.fullmatch(r"EXECUTE\d+ \(PUSHTHRUDR BOX6 D11-12 R12\) rests on 4 assumptions:", lines[0])
    body = lines[1:]
    assert len(body) == 4
    linkage, logic, dominance, criticality = body
    assert re.match(r"  A\d+ LINKAGE \(INROOM HAIRRY-REASONER R11\) in " + frames["PCS12"], linkage)
    assert "LINKAID: the link must come through (D11-12) for A" in linkage
    assert linkage.endswith(" (STATE D11-12 OPEN)")
    linkage_name = linkage.split()[0]
    assert re.match(r"  A\d+ LOGIC \(STATE D11-12 OPEN\) in ", logic)
    assert logic.endswith(f"rests on {linkage_name} (INROOM HAIRRY-REASONER R11) (a LINKAGE assumption) "
                          "with LINKAID (D11-12)")
    assert re.match(r"  A\d+ DOMINANCE \(NEXTTO BOX6 D11-12\) in ", dominance)
    assert dominance.endswith(f"rests on {linkage_name} (INROOM HAIRRY-REASONER R11) (a LINKAGE assumption)")
    assert criticality.startswith("  1. CRITICALITY (NEXTTO HAIRRY-REASONER BOX6)")


def test_rests_on_an_action_counts_its_sub_plan_not_its_shortcut(planned, frames):
    from interpreter.planner.explain import explain_rests_on
    _, alts = planned
    lines = explain_rests_on(alts, SECOND_PUSH)
    text = "\n".join(lines)
    assert lines[0].endswith("rests on 7 assumptions:")
    for part in ("LINKAGE (INROOM HAIRRY-REASONER R11)", "LOGIC (STATE D11-12 OPEN)",
                 "LOGIC (STATE D12-13 OPEN)", "DOMINANCE (NEXTTO BOX6 D12-13)"):
        assert part in text
    assert "OBSERVATION" not in text and "D13-16" not in text
    assert lines[-1] == (f"  (not counted: the plan of shortcut {frames['SC']}, taken if (STATE D12-16 OPEN) "
                         f"is seen; ask rests-on {frames['SC']})")
    # The shortcut's own plan rests on the door being seen open.
    sc = explain_rests_on(alts, frames["SC"])
    assert sc[0] == f"{frames['SC']} rests on 3 assumptions:"
    assert re.match(r"  A\d+ OBSERVATION \(STATE D12-16 OPEN\) in ", sc[1])
    # The main goal rests on everything but the shortcut's plan.
    mg = explain_rests_on(alts, frames["MG"])
    assert mg[0] == f"{frames['MG']} rests on 10 assumptions:"


def test_rests_on_a_fact_and_an_assumption(planned):
    from interpreter.planner.explain import explain_rests_on
    from interpreter.planner.plan import walk_entries
    _, (alt,) = planned
    by_cond = {to_string(instantiate(e.cond, pcs.bindings)): e for pcs, _, e in walk_entries(alt.root)
               if e.kind in ("FACT", "ASSUMPTION")}
    g = by_cond["(CONNECTS D13-16 R16 R13)"]
    assert explain_rests_on([alt], g.name) == [
        f"{g.name} (CONNECTS D13-16 R16 R13) is a fact of INITIAL: it rests on no assumption"]
    a = by_cond["(STATE D12-13 OPEN)"]
    head, line = explain_rests_on([alt], a.name)
    assert head == f"{a.name} rests on itself:"
    assert line.startswith(f"  {a.name} LOGIC (STATE D12-13 OPEN) in ")
    # It rests on the box being in R12 (the sub-plan) and the robot being there to see the door.
    assert re.search(r"rests on PC\d+ \(INROOM BOX6 R12\) \(planned\), "
                     r"G\d+ \(INROOM HAIRRY-REASONER R12\) \(a fact of PRESENT\)$", line)


# ============================================================ unknowns


def verdicts(lines):
    """The verdict line of each unknown condition (its first one)."""
    out = {}
    for line in lines[1:]:
        cond = line.strip().split(", unknown for", 1)[0]
        out.setdefault(cond, line)
    return out


def test_unknowns_of_figure_6_6(planned, frames):
    from interpreter.planner.explain import explain_unknowns
    planner, alts = planned
    lines = explain_unknowns(planner, alts)
    # Seven: the doors from a room the box is to be pushed into above are eliminated
    # before they are tried (the domain's POSSIBILITIES method, 6.8.3).
    assert lines[0] == f"7 unknown-failures met planning (INROOM BOX6 R16) [{frames['MG']}]; 1 became shortcut:"
    v = verdicts(lines)
    assert len(lines) == 8
    # Made a shortcut where the robot is in R12 (the thesis's G72), in the PCS of the D12-13 push.
    assert re.fullmatch(
        r"  \(STATE D12-16 OPEN\), unknown for \(PUSHTHRUDR BOX6 D12-16 R16\) toward \(INROOM BOX6 R16\): "
        + f"became {frames['SC']}: IF \\(STATE D12-16 OPEN\\) REPLACE {frames['MG']}, in {frames['PCS13']}, "
        + r"after G\d+ \(INROOM HAIRRY-REASONER R12\); it saves 1 action", v["(STATE D12-16 OPEN)"])
    d15 = v["(STATE D15-16 OPEN)"]
    assert "unknown for (PUSHTHRUDR BOX6 D15-16 R16) toward (INROOM BOX6 R16)" in d15
    assert "no shortcut: not observable before the goal is reached" in d15
    assert "none of R16 R15" in d15 and "(condition 2, observability)" in d15
    # A failed operator whose goal the plan never has: condition 1.
    assert v["(STATE D1-14 OPEN)"].endswith(
        "no shortcut: no node with the failed operator's goal (INROOM BOX6 R14) (condition 1, relevance)")
    # No route pushes the box back out of R16 to push it in again.
    assert "(STATE D16-17 OPEN)" not in v
    made = [line for line in lines[1:] if "became SC" in line]
    assert len(made) == 1


def test_unknowns_without_the_shortcut_fall_to_condition_3(planned):
    """The verdict logic: with the SC entry taken out, D12-16 passes 1 and 2, so 3 must have failed."""
    from interpreter.planner.explain import explain_unknowns
    from interpreter.planner.plan import walk_entries
    from interpreter.planner.hierarchical_planner import Alternative
    planner, (alt,) = planned
    root = alt.root.clone()
    for pcs in {id(p): p for (p, _, _) in walk_entries(root)}.values():
        pcs.entries = [e for e in pcs.entries if e.kind != "SHORTCUT"]
    lines = explain_unknowns(planner, [Alternative(root, alt.threshold)])
    d12 = verdicts(lines)["(STATE D12-16 OPEN)"]
    assert "no shortcut: no shorter plan: seen after G" in d12
    assert "has 2 actions left" in d12 and "(condition 3, improvement)" in d12
    assert lines[0].endswith("0 became shortcuts:")


def test_no_unknown_failure():
    from interpreter.planner.explain import explain_unknowns
    from interpreter.planner.session import Session
    s = Session()
    alts = s.plan_goal(q("(NEXTTO HAIRRY-REASONER D3-4)"))  # the robot is in R4: no door to pass
    assert explain_unknowns(s.planner, alts) == [
        f"planning (NEXTTO HAIRRY-REASONER D3-4) [{alts[0].root.name}] met no unknown-failure: "
        "no shortcut could be made"]


# ============================================================ hairry plan --why / --rests-on / --unknowns


def test_cli_why_rests_on_unknowns(capsys):
    status = main(["plan", GOAL, "--why", SECOND_PUSH, "--rests-on", FIRST_PUSH, "--unknowns"])
    out, err = capsys.readouterr()
    assert status == 0, err
    lines = out.splitlines()
    assert lines[0].startswith("(MG")  # the outline first
    i = lines.index(f";; why {SECOND_PUSH}")
    assert re.fullmatch(r"EXECUTE\d+ \(PUSHTHRUDR BOX6 D12-13 R13\) achieves \(INROOM BOX6 R13\) \[PC\d+\], "
                        r"a precondition of EX\d+ \(PUSHTHRUDR BOX6 D13-16 R16\), "
                        r"which achieves the main goal \(INROOM BOX6 R16\) \[MG\d+\]", lines[i + 1])
    j = lines.index(f";; rests-on {FIRST_PUSH}")
    assert lines[j + 1].endswith("rests on 4 assumptions:")
    assert "LINKAGE (INROOM HAIRRY-REASONER R11)" in lines[j + 2] and "(D11-12)" in lines[j + 2]
    assert "LOGIC (STATE D11-12 OPEN)" in lines[j + 3]
    k = lines.index(";; unknowns")
    assert lines[k + 1].startswith("7 unknown-failures met planning (INROOM BOX6 R16)")
    assert any("(STATE D12-16 OPEN)" in line and "became SC" in line for line in lines[k:])
    assert any("(STATE D15-16 OPEN)" in line and "not observable before the goal is reached" in line
               for line in lines[k:])


def test_cli_unknown_step_is_an_error(capsys):
    status = main(["plan", GOAL, "--why", "NOSUCH12"])
    out, err = capsys.readouterr()
    assert status != 0
    assert "--why NOSUCH12: no such step in the plan of (INROOM BOX6 R16)" in err
    assert "give a frame name such as MG" in err and "Traceback" not in err


def test_cli_several_goals_step_in_one(capsys):
    status = main(["plan", "(INROOM BOX3 R5)", GOAL, "--why", SECOND_PUSH])
    out, err = capsys.readouterr()
    assert status == 0, err
    assert f";; why {SECOND_PUSH}: no such step in the plan of (INROOM BOX3 R5)" in out
    assert out.count(f";; why {SECOND_PUSH}\n") == 1


def test_cli_json(capsys):
    status = main(["plan", GOAL, "--json", "--why", SECOND_PUSH, "--rests-on", FIRST_PUSH, "--unknowns"])
    out, err = capsys.readouterr()
    assert status == 0, err
    (plan,) = json.loads(out)["plans"]
    (why,) = plan["why"][SECOND_PUSH]
    assert "achieves the main goal (INROOM BOX6 R16)" in why
    assert plan["rests_on"][FIRST_PUSH][0].endswith("rests on 4 assumptions:")
    assert plan["unknowns"][0].startswith("7 unknown-failures")


# ============================================================ the planning REPL


def repl(lines, **kw):
    """Run the planning REPL on the typed lines; return (status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    status = PlanningRepl(stdin=io.StringIO("".join(line + "\n" for line in lines)), stdout=out, stderr=err,
                          **kw).run()
    return status, out.getvalue(), err.getvalue()


def after(out, command):
    """The lines printed after the prompt line of command, up to the next prompt."""
    text = out.split(f"hairry> {command}\n", 1)[1]
    return text.split("hairry> ", 1)[0].splitlines()


@pytest.fixture(scope="module")
def box6_session():
    """A REPL run of (inroom box6 r16) in Example I's world, then the explanation commands."""
    return repl(["(inroom box6 r16)", "go", f"why {SECOND_PUSH}", f"rests-on {FIRST_PUSH.lower()}",
                 "unknowns", "tree", "why NOSUCH12", "why", "unknowns MG999", "help"], world_file=WORLD1)


@pytest.mark.slow
def test_repl_why_rests_on(box6_session):
    status, out, err = box6_session
    assert status == 0
    (line,) = after(out, f"why {SECOND_PUSH}")
    assert re.fullmatch(r"EXECUTE\d+ \(PUSHTHRUDR BOX6 D12-13 R13\) achieves \(INROOM BOX6 R13\) \[PC\d+\], "
                        r"a precondition of EX\d+ \(PUSHTHRUDR BOX6 D13-16 R16\), "
                        r"which achieves the main goal \(INROOM BOX6 R16\) \[MG\d+\]", line)
    rest = after(out, f"rests-on {FIRST_PUSH.lower()}")
    assert rest[0].endswith("rests on 4 assumptions:")
    assert "LINKAGE (INROOM HAIRRY-REASONER R11)" in rest[1] and "LINKAID" in rest[1] and "(D11-12)" in rest[1]
    assert "LOGIC (STATE D11-12 OPEN)" in rest[2]


def test_repl_unknowns_and_tree(box6_session):
    status, out, err = box6_session
    lines = after(out, "unknowns")
    assert lines[0].startswith("7 unknown-failures met planning (INROOM BOX6 R16)")
    v = verdicts(lines)
    assert "became SC" in v["(STATE D12-16 OPEN)"]
    assert "not observable before the goal is reached" in v["(STATE D15-16 OPEN)"]
    tree = after(out, "tree")
    assert re.fullmatch(r"MG\d+ \(INROOM BOX6 R16\)", tree[0])
    assert any(re.fullmatch(r" +SC\d+ IF \(STATE D12-16 OPEN\) REPLACE MG\d+", t) for t in tree)
    assert any(re.fullmatch(r" +A\d+ LINKAGE \(INROOM HAIRRY-REASONER R11\)", t) for t in tree)


def test_repl_messages(box6_session):
    status, out, err = box6_session
    assert "no step NOSUCH12 in the last run's main-goal plans; give a frame name such as MG" in err
    assert "usage: why STEP" in err
    assert "no such main goal in the last run; its main goals are MG" in err
    assert "Traceback" not in err


def test_repl_help_lists_the_new_commands(box6_session):
    status, out, err = box6_session
    words = {line.split()[0] for line in after(out, "help") if line.startswith("  ") and line.split()}
    assert {"tree", "why", "rests-on", "unknowns", "plans", "review", "questions"} <= words
    repl_ = PlanningRepl(stdin=io.StringIO(""), stdout=io.StringIO(), stderr=io.StringIO())
    assert set(repl_.commands) - {"exit"} <= words


def test_repl_before_any_run():
    status, out, err = repl(["go", "why EX2", "rests-on EX2", "unknowns", "tree"])
    assert status == 0
    for command in ("why EX2", "rests-on EX2", "unknowns", "tree"):
        assert after(out, command) == ["no run yet: type goals to give the robot goals"]


@pytest.mark.slow
def test_repl_example_1_shortcut_through_d3_12():
    """Example I: BOX5's plan (MG233 in the thesis) has the shortcut through D3-12, seen from R12."""
    from interpreter.cli.solve import example_spec
    goals, world = example_spec("1")
    status, out, err = repl(goals + ["go", "unknowns", "why PUSHTHRUDR BOX5 D3-12 R3"], world_file=world)
    assert status == 0, err
    lines = after(out, "unknowns")
    heads = [i for i, line in enumerate(lines) if not line.startswith("  ")]
    box5 = next(i for i in heads if "(NEXTTO BOX5 BOX2)" in lines[i])
    assert lines[box5].endswith("1 became shortcut:")
    end = next((i for i in heads if i > box5), len(lines))
    made = [line for line in lines[box5 + 1:end] if "became SC" in line]
    assert len(made) == 1
    assert made[0].startswith("  (STATE D3-12 OPEN), unknown for (PUSHTHRUDR BOX5 D3-12 R3) toward (INROOM BOX5 R3)")
    assert "(INROOM HAIRRY-REASONER R12)" in made[0]
    # Every main goal gets a heading: its failures' count, none, or (replanned) not kept.
    for i in heads:
        assert re.search(r"unknown-failures? met planning|met no unknown-failure|were not kept", lines[i]), lines[i]
    (why,) = after(out, "why PUSHTHRUDR BOX5 D3-12 R3")
    assert "[SC" in why and "by the shortcut taken if (STATE D3-12 OPEN) is seen" in why
    assert re.search(r"instead of the plan of \(INROOM BOX5 R3\) \[PC\d+\], a precondition of EX\d+ "
                     r"\(PUSHB BOX5 BOX2\), which achieves the main goal \(NEXTTO BOX5 BOX2\) \[MG\d+\]$", why)
