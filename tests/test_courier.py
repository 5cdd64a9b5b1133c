"""The courier domain (domains/courier.lisp): a second domain with its own agent, place predicate and operators."""

from pathlib import Path

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.conniver.matcher import instantiate
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all
from interpreter.planner.plan import plan_actions, plan_assumptions

DOMAINS = Path(__file__).parent.parent / "domains"
COURIER = [str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / "ring.lisp")]
WORLDS = DOMAINS / "courier" / "worlds"


def session(*lisp):
    """A session of the courier on its ring floor plan, each Lisp text of lisp evaluated after loading."""
    from interpreter.planner.session import Session
    s = Session(COURIER)
    for text in lisp:
        s.interp.eval_text(text)
    return s


def actions(alt):
    return [to_string(a) for a in plan_actions(alt.root, instantiate)]


def test_the_declaration_names_the_couriers_own_words():
    d = session().domain
    assert (str(d.agent()), str(d.place_predicate())) == ("COURIER", "AT")
    assert d.one_value(read_all("LOCK")[0]) == 2


def test_plan_carries_the_package_either_way_round_the_ring():
    (goal,) = read_all("(AT PKG1 RC)")
    alts = session().plan_goal(goal)
    assert sorted(tuple(actions(a)) for a in alts) == [
        ("(PICKUP PKG1)", "(MOVE DAB RB)", "(MOVE DBC RC)", "(PUTDOWN PKG1)"),
        ("(PICKUP PKG1)", "(MOVE DAD RD)", "(MOVE DCD RC)", "(PUTDOWN PKG1)")]
    for a in alts:   # every lock on the way is assumed open (LOGIC), none is known
        types = sorted(t for (_, _, t, _) in plan_assumptions(a.root, instantiate))
        assert types == ["LOGIC", "LOGIC"]


def test_an_assumed_place_replaces_the_agents_initial_place():
    """The package is fetched from RB: the LINKAGE assumption puts the courier in RB, so it
    must walk back to RA to put the package down (the initial (AT COURIER RA) no longer holds)."""
    s = session("(REMOVE '(AT PKG1 RA) INITIAL) (ADD '(AT PKG1 RB) INITIAL)")
    (alt,) = s.plan_goal(read_all("(AT PKG1 RA)")[0])
    assert actions(alt) == ["(PICKUP PKG1)", "(MOVE DAB RA)", "(PUTDOWN PKG1)"]
    links = [to_string(c) for (_, c, t, _) in plan_assumptions(alt.root, instantiate) if t == "LINKAGE"]
    assert links == ["(AT COURIER RB)"]


# ---------------------------------------------------------------------------
# World files, pictures and PDDL in the courier's words
# ---------------------------------------------------------------------------


def world(text):
    from interpreter.world.simulator import World
    s = session()
    return World.from_text(text, list(s.initial().facts()), "world.lisp", s.domain.vocabulary)


def test_world_file_locks_a_doorway_and_leaves_the_others_unlocked():
    """LOCKED is a value only a precondition names (no operator locks): a world may still give it."""
    w = world((WORLDS / "dab-locked.lisp").read_text())
    facts = {to_string(f) for f in w.facts() if to_string(f).startswith("(LOCK")}
    assert facts == {"(LOCK DAB LOCKED)", "(LOCK DBC UNLOCKED)", "(LOCK DCD UNLOCKED)", "(LOCK DAD UNLOCKED)"}


@pytest.mark.parametrize("text, why", [
    ("(LOCK DAB AJAR)", "AJAR is not an object"),
    ("(LOCK DAB LOCKED)\n(LOCK DAB UNLOCKED)", r"the world also says \(LOCK DAB LOCKED\)"),
    ("(LOCK RA LOCKED)", "RA is not a connection"),
    ("(AT KEY1 DAB)", "DAB is not a place"),
])
def test_world_file_refuses_what_the_courier_domain_never_says(text, why):
    from interpreter.world.simulator import WorldError
    with pytest.raises(WorldError, match=why):
        world(text)


def test_draw_floor_draws_the_couriers_rooms_doorways_and_things():
    import xml.etree.ElementTree as ET
    from interpreter.cli.draw import draw_floor
    root = ET.fromstring(draw_floor(domain=COURIER, world=str(WORLDS / "dab-locked.lisp")).svg().encode())
    g = [x for x in root.iter("{http://www.w3.org/2000/svg}g") if x.get("class")]
    assert [x.get("data-room") for x in g if x.get("class") == "room"] == ["RA", "RB", "RC", "RD"]
    doors = {x.get("data-door"): x.get("data-state") for x in g if x.get("class") == "door"}
    assert doors == {"DAB": "closed", "DBC": "open", "DCD": "open", "DAD": "open"}   # IMPASSABLE, PASSABLE
    assert sorted(x.get("data-box") for x in g if x.get("class") == "box") == ["KEY1", "PKG1"]
    assert [x.get("data-robot") for x in g if x.get("class") == "robot"] == ["COURIER"]


def test_export_pddl_writes_the_courier_and_pyperplan_solves_it(tmp_path):
    pytest.importorskip("pyperplan")
    from pyperplan import grounding, search
    from pyperplan.heuristics.lm_cut import LmCutHeuristic
    from pyperplan.pddl.parser import Parser
    from interpreter.export.pddl import export_session
    s = session()
    export = export_session(s, str(WORLDS / "dab-locked.lisp"), read_all("(AT PKG1 RC)"), name="courier")
    export.write(tmp_path)
    assert "(:action to-unlock" in export.domain and "(:action to-move" in export.domain
    assert "(lock dab locked)" in export.problem and "(lock dab unlocked)" in export.free_space
    plans = {}
    for problem in ("problem.pddl", "problem-free-space.pddl"):
        parser = Parser(str(tmp_path / "domain.pddl"), str(tmp_path / problem))
        task = grounding.ground(parser.parse_problem(parser.parse_domain()), True, False)
        plans[problem] = [op.name for op in search.astar_search(task, LmCutHeuristic(task))]
    # DAB is locked and KEY1 fits only DBC: the true plan goes round by RD.
    assert plans["problem.pddl"] == ["(to-pickup pkg1 ra)", "(to-move rd dad ra)", "(to-move rc dcd rd)",
                                     "(to-putdown pkg1 rc)"]
    assert len(plans["problem-free-space.pddl"]) == 4


# ---------------------------------------------------------------------------
# Shortcuts: the corridor's secure doorway
# ---------------------------------------------------------------------------


CORRIDOR = [str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / "corridor.lisp")]


def test_local_world_after_the_last_entry_of_a_frame_is_the_world_before_its_action():
    """A shortcut's observation point may be the last entry of its frame, as (AT COURIER RA) is
    in MOVE's: the world just after it holds what the plan did before, not the whole plan."""
    from interpreter.planner.session import Session
    from interpreter.planner.plan import walk_entries, SHORTCUT
    s = Session(CORRIDOR)
    (alt,) = s.plan_goal(read_all("(AT PKG1 RD)")[0])
    for (p, _, _) in walk_entries(alt.root):   # as the frame was when its shortcut was planned
        p.entries = [e for e in p.entries if e.kind != SHORTCUT]
    (pcs,) = {p for (p, _, _) in walk_entries(alt.root) if p.op.name == "TO-MOVE"
              and to_string(instantiate(p.entries[-1].cond, p.bindings)) == "(AT COURIER RA)"}
    ctx, added = s.planner.local_world(alt, pcs, len(pcs.entries))
    places = sorted(to_string(f) for f in ctx.facts() if to_string(f).startswith("(AT COURIER"))
    assert places == ["(AT COURIER RA)"]      # not RD, where the whole plan leaves it
    assert "(HOLDING PKG1)" in {to_string(f) for f in added}


# ---------------------------------------------------------------------------
# A false assumption: made true, or its frame's goal planned again (FALSE-ASSUMPTION)
# ---------------------------------------------------------------------------


def test_false_assumption_methods_say_what_the_executor_does():
    s = session("(ADD '(IF-NEEDED ON-DAB (LOCK DAB LOCKED) REPLAN) 'FALSE-ASSUMPTION)")
    d = s.domain
    assert d.on_false(read_all("(LOCK DAB LOCKED)")[0]) == "REPLAN"
    assert d.on_false(read_all("(LOCK DBC UNLOCKED)")[0]) == "CHEAPER"     # the courier's own method
    assert d.on_false(read_all("(AT COURIER RB)")[0]) == "MAKE-TRUE"      # no method: the thesis's


def test_a_false_assumption_method_of_another_answer_is_a_positioned_error():
    from interpreter.lisp.errors import LispRuntimeError
    s = session("\n(ADD '(IF-NEEDED ON-ANY (LOCK ? LOCKED) MAYBE) 'FALSE-ASSUMPTION)")
    with pytest.raises(LispRuntimeError, match="FALSE-ASSUMPTION method ON-ANY gives MAYBE: it must be "
                                               "MAKE-TRUE, REPLAN or CHEAPER") as err:
        s.domain.on_false(read_all("(LOCK DAB LOCKED)")[0])
    assert err.value.pos is not None


# ---------------------------------------------------------------------------
# The key whose room is unknown
# ---------------------------------------------------------------------------


def test_plan_searches_for_the_key_whose_room_is_unknown():
    from interpreter.planner.session import Session
    s = Session([str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / "lost-key.lisp")])
    alts = s.plan_goal(read_all("(AT PKG1 RC)")[0])
    assert any("(PICKUP KEY1)" in actions(a) and "(UNLOCK DBC KEY1)" in actions(a) for a in alts)
    # The plan kept is the cheapest: the key taken to be (a SEARCH assumption) where the courier stands.
    searched = {to_string(c) for alt in alts for (_, c, atype, _) in plan_assumptions(alt.root, instantiate)
                if atype == "SEARCH"}
    assert searched == {"(AT KEY1 RB)"}


def test_without_the_search_no_plan_rests_on_where_the_key_may_be():
    from interpreter.planner.policy import Policy
    from interpreter.planner.session import Session
    s = Session([str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / "lost-key.lisp")],
                policy=Policy().changed(search_unknown_places=False))
    try:
        alts = s.plan_goal(read_all("(AT PKG1 RC)")[0])
    except Exception:
        alts = []
    assert not any("(PICKUP KEY1)" in actions(a) for a in alts)


# ---------------------------------------------------------------------------
# Whole runs (hairry solve)
# ---------------------------------------------------------------------------


def run(floor, world, goal, **changes):
    """A solve of goal on a courier floor plan against a world: (RunResult, transcript)."""
    import io
    from interpreter.cli.solve import solve
    from interpreter.planner.policy import Policy
    out = io.StringIO()
    r = solve([goal], [str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / floor)],
              str(WORLDS / world), out=out, policy=Policy().changed(**changes))
    return r, out.getvalue()


def review(r):
    return [to_string(a) for a in r.run.review]


@pytest.mark.slow
def test_solve_asks_in_the_couriers_words_and_goes_round_a_locked_doorway():
    r, text = run("ring.lisp", "dab-locked.lisp", "(AT PKG1 RC)")
    assert "COURIER IS IN RA\nIS (LOCK DAB UNLOCKED) ?\n>>> no\n(LOCK DAB LOCKED)\n" in text
    assert review(r) == ["(PICKUP PKG1)", "(MOVE DAD RD)", "(MOVE DCD RC)", "(PUTDOWN PKG1)"]
    assert "HAIRRY" not in text and "INROOM" not in text


@pytest.mark.slow
def test_a_doorway_found_locked_is_gone_round_when_that_is_cheaper_than_unlocking_it():
    """DBC, seen locked from RB: its key lies in RD, so the courier goes round by RA and RD
    (6 actions) instead of fetching the key and unlocking DBC (the thesis's way, 8)."""
    r, _ = run("ring.lisp", "dbc-locked.lisp", "(AT PKG1 RC)")
    assert review(r) == ["(PICKUP PKG1)", "(MOVE DAB RB)", "(MOVE DAB RA)", "(MOVE DAD RD)", "(MOVE DCD RC)",
                         "(PUTDOWN PKG1)"]
    thesis, _ = run("ring.lisp", "dbc-locked.lisp", "(AT PKG1 RC)", weigh_false_assumptions=False)
    assert "(UNLOCK DBC KEY1)" in review(thesis) and len(review(thesis)) == 8


@pytest.mark.slow
def test_solve_takes_the_shortcut_through_the_secure_doorway_seen_unlocked():
    from interpreter.planner.plan import walk_entries, SHORTCUT
    from interpreter.planner.session import Session
    s = Session(CORRIDOR)
    (alt,) = s.plan_goal(read_all("(AT PKG1 RD)")[0])
    (sc,) = [e for (_, _, e) in walk_entries(alt.root) if e.kind == SHORTCUT]
    assert to_string(sc.cond) == "(LOCK DAD UNLOCKED)" and sc.saving == 2   # 1 move for 3
    r, text = run("corridor.lisp", "all-unlocked.lisp", "(AT PKG1 RD)")
    assert review(r) == ["(PICKUP PKG1)", "(MOVE DAD RD)", "(PUTDOWN PKG1)"]
    assert "SHORTCUTS TAKEN: 1" in text


@pytest.mark.slow
def test_solve_looks_for_the_key_room_by_room_and_keeps_each_no():
    """KEY1 lies in RA: not seen in RB, the courier goes to RA, finds it, and unlocks DBC."""
    r, text = run("lost-key.lisp", "key-in-ra.lisp", "(AT PKG1 RC)")
    assert "COURIER IS IN RB\nIS (AT KEY1 RB) ?\n>>> no\n" in text
    assert "COURIER IS IN RA\nIS (AT KEY1 RA) ?\n>>> yes\n" in text
    assert text.count("IS (AT KEY1 RB) ?") == 1
    assert review(r) == ["(PICKUP PKG1)", "(MOVE DAB RA)", "(PICKUP KEY1)", "(MOVE DAB RB)", "(UNLOCK DBC KEY1)",
                         "(MOVE DBC RC)", "(PUTDOWN PKG1)"]
    thesis, _ = run("lost-key.lisp", "key-in-ra.lisp", "(AT PKG1 RC)", search_unknown_places=False)
    assert not thesis.satisfied() and "(PICKUP KEY1)" not in review(thesis)


@pytest.mark.slow
def test_draw_floor_numbers_the_couriers_moves_of_a_run(tmp_path):
    import xml.etree.ElementTree as ET
    from interpreter.cli.draw import draw_floor
    _, text = run("ring.lisp", "dbc-locked.lisp", "(AT PKG1 RC)")
    path = tmp_path / "run.transcript"
    path.write_text(text)
    root = ET.fromstring(draw_floor(domain=COURIER, world=str(WORLDS / "dbc-locked.lisp"), run=str(path)).svg().encode())
    steps = [(g.get("data-action"), g.get("data-door"), g.get("data-to"))
             for g in root.iter("{http://www.w3.org/2000/svg}g") if g.get("class") == "step"]
    assert steps == [("2", "DAB", "RB"), ("3", "DAB", "RA"), ("4", "DAD", "RD"), ("5", "DCD", "RC")]


def test_u_key_sends_the_courier_to_look_where_the_key_may_be():
    """Asked where the key is, U-KEY names the rooms not yet seen without it (not NIL); a room seen is known."""
    from interpreter.planner.session import Session
    s = Session([str(DOMAINS / "courier.lisp"), str(DOMAINS / "courier" / "lost-key.lisp")])
    s.interp.eval_text("(ADD '(NOT (AT KEY1 RB)) INITIAL)")
    t = s.unknown_test(read_all("(AT KEY1 ?RX)")[0])
    assert t.missing and to_string(t.result) == "(CONCLUSIVE (RA RC))"
    t = s.unknown_test(read_all("(AT KEY1 RA)")[0])
    assert t.missing and to_string(t.result) == "(CONCLUSIVE (RA) INCONCLUSIVE (RC))"
    assert not s.unknown_test(read_all("(AT KEY1 RB)")[0]).missing
