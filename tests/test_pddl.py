"""hairry export-pddl: the PDDL is generated from the operators, pyperplan solves it, hairry's simulator replays it."""

import re
from pathlib import Path

import hy  # noqa: F401  -- the planning system is written in Hy
import pytest

from interpreter.cli.main import main
from interpreter.lisp.paths import repo_root
from interpreter.export.pddl import PddlError, export_session
from interpreter.export.pddl import export as export_pddl
from interpreter.planner.session import Session
from interpreter.lisp.reader import read_all
from interpreter.world.simulator import ActionRefused, World

pyperplan = pytest.importorskip("pyperplan")
from pyperplan import grounding, search  # noqa: E402
from pyperplan.heuristics.lm_cut import LmCutHeuristic  # noqa: E402
from pyperplan.pddl.parser import Parser  # noqa: E402

ROOT = Path(repo_root())
SMALL = [str(ROOT / "domains" / "boxes-and-rooms.lisp"), str(ROOT / "domains" / "small-floor-plan.lisp")]
WORLD = "(STATE DB-C OPEN)\n(NEXTTO CRATE2 DC-D)\n"  # every other door closed
GOALS = "(NEXTTO CRATE1 CRATE2) (STATE DB-E CLOSED)"


def small_setup(tmp_path_factory, name):
    """A fresh directory holding WORLD's world file, with the small floor plan's session and goals."""
    tmp = tmp_path_factory.mktemp(name)
    world = tmp / "world.lisp"
    world.write_text(WORLD)
    return tmp, world, Session(SMALL), read_all(GOALS)


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """The small floor plan's session, world file, goals, and its export written to a directory."""
    tmp, world, session, goals = small_setup(tmp_path_factory, "pddl")
    export = export_session(session, str(world), goals)
    export.write(tmp / "out")
    return session, world, goals, export, tmp / "out"


def ground(out: Path, problem: str):
    """The pyperplan task of one exported problem, every effect kept (no relevance pruning)."""
    parser = Parser(str(out / "domain.pddl"), str(out / problem))
    return grounding.ground(parser.parse_problem(parser.parse_domain()), True, False)


def solve(task):
    """An optimal plan (A* with LM-cut), as pyperplan's grounded operators."""
    plan = search.astar_search(task, LmCutHeuristic(task))
    assert plan is not None
    return plan


def replay(plan, task, export, session, world):
    """Execute each step in hairry's World; after each, the PDDL state and the world must agree."""
    state = task.initial_state
    for op in plan:
        world.execute(export.action(op.name), session.domain.operators, session.interp)
        state = op.apply(state)
        differ = [f for f in task.facts if (f in state) != world.holds(export.fact(f))]
        assert not differ, f"after {op.name} the PDDL and the simulator differ on {differ}"
    return state


def init_atoms(text: str):
    """The atoms of a problem's :init."""
    body = text.split("(:init", 1)[1].split("(:goal", 1)[0]
    return set(re.findall(r"\([^()]*\)", body))


def test_domain_has_one_action_per_operator(small):
    session, _, _, export, out = small
    domain = Parser(str(out / "domain.pddl")).parse_domain()
    assert len(domain.actions) == len(session.domain.operators) == 11  # TO-NBB-1 and -2 both push
    assert {op.name for op, _ in export.actions.values()} == {op.name for op in session.domain.operators}
    # Restrictions are static predicates; wildcard deletions are expanded over objects.
    text = export.domain
    assert "(box-p ?bx)" in text and "(not (nextto ?bx crate2))" in text
    assert "(forall" not in text and "(when" not in text


def true_plan_replayed(fixture, replayer):
    """The true problem's plan, replayed in the simulated true world: (plan, export); its goals checked."""
    session, world_file, goals, export, out = fixture
    task = ground(out, "problem.pddl")
    plan = solve(task)
    world = World.from_file(world_file, list(session.initial().facts()))
    state = replayer(plan, task, export, session, world)
    assert task.goal_reached(state)
    assert all(world.holds(g) for g in goals)
    return plan, export


@pytest.mark.slow
def test_true_plan_replays_in_simulator(small):
    plan, _ = true_plan_replayed(small, replay)
    assert len(plan) == 19  # the optimum: three doors to open, one to close


def test_free_space_differs_only_in_door_states(small):
    _, _, _, export, out = small
    true, free = init_atoms(export.problem), init_atoms(export.free_space)
    assert true - free == {"(state da-b closed)", "(state dc-d closed)", "(state db-e closed)"}
    assert free - true == {"(state da-b open)", "(state dc-d open)", "(state db-e open)"}
    assert (out / "problem-free-space.pddl").read_text() == export.free_space


def free_space_plan(fixture):
    """The free-space problem's plan, its task, and the world its assumption describes."""
    session, world_file, goals, export, out = fixture
    task = ground(out, "problem-free-space.pddl")
    floor = list(session.initial().facts())
    opened = read_all("(STATE DA-B OPEN) (STATE DC-D OPEN) (STATE DB-E OPEN) (STATE DB-C OPEN) (NEXTTO CRATE2 DC-D)")
    return solve(task), task, World.from_facts(opened, floor), floor


@pytest.mark.slow
def test_free_space_plan_replays_under_its_assumption(small):
    session, world_file, goals, export, out = small
    plan, task, assumed, floor = free_space_plan(small)
    replay(plan, task, export, session, assumed)
    assert len(plan) == 14
    # In the true world DB-E is closed: the robot's first pass through it is refused.
    world = World.from_file(world_file, floor)
    with pytest.raises(ActionRefused):
        for op in plan:
            world.execute(export.action(op.name), session.domain.operators, session.interp)


def test_wildcards_and_existentials_of_another_domain(tmp_path):
    """A lone ? in a precondition is a parameter; a wildcard deletion removes every matching fact."""
    (tmp_path / "sweep.lisp").write_text(f"""
(LOAD "{ROOT / 'lib' / 'facts.lisp'}")
(ADD-FACTS INITIAL '((PLACE P1) (PLACE P2) (ON A P1) (ON B P1) (ON C P2)))
(ADD '(IF-NEEDED TO-SWEEP (CLEAR ?P)
        (() (ACTION (SWEEP =?P))
            (PRECONDITIONS (1. (PLACE =?P)) (1. (ON ? =?P)))
            (DELETION (1. (ON ? =?P)))
            (ADDITION (1. (CLEAR =?P)))))
     'TO)
(ADD '(IF-NEEDED RANK-ON (ON ? ?) 3) 'RANK)
""")
    session = Session([str(tmp_path / "sweep.lisp")])
    goals = read_all("(CLEAR P1)")
    export = export_session(session, None, goals)
    export.write(tmp_path / "out")
    assert export.free_space is None and not (tmp_path / "out" / "problem-free-space.pddl").exists()
    assert "(not (on a ?p)) (not (on b ?p)) (not (on c ?p))" in export.domain
    task = ground(tmp_path / "out", "problem.pddl")
    plan = solve(task)
    world = World.from_facts([], list(session.initial().facts()))
    replay(plan, task, export, session, world)
    assert len(plan) == 1 and plan[0].name in ("(to-sweep p1 a)", "(to-sweep p1 b)")
    assert world.holds(goals[0]) and not world.holds(read_all("(ON ? P1)")[0]) and world.holds(read_all("(ON C P2)")[0])


def test_cli_writes_the_files(tmp_path, capsys):
    world = tmp_path / "world.lisp"
    world.write_text(WORLD)
    args = ["export-pddl", "--domain", SMALL[0], "--domain", SMALL[1], "--world", str(world)]
    # OUTDIR may come first, or after the goals.
    assert main(args + [str(tmp_path / "a"), "--goals", "(NEXTTO CRATE1 CRATE2)"]) == 0
    assert main(args + ["--goals", "(NEXTTO CRATE1 CRATE2)", str(tmp_path / "b")]) == 0
    for d in "ab":
        names = sorted(p.name for p in (tmp_path / d).iterdir())
        assert names == ["domain.pddl", "problem-free-space.pddl", "problem.pddl"]
    assert (tmp_path / "a" / "domain.pddl").read_text() == (tmp_path / "b" / "domain.pddl").read_text()
    assert "domain.pddl" in capsys.readouterr().out


@pytest.mark.parametrize("extra, message, status", [
    (["--goals", "(FLY CRATE1)"], "unknown predicate FLY", 70),
    (["--goals", "(INROOM CRATE9 RA)"], "unknown object CRATE9", 70),
    (["--goals", "(INROOM CRATE1"], "unclosed", 65),
    (["--world", "no-such-world.lisp", "--goals", "(INROOM CRATE1 RA)"], "cannot read the world file", 66),
    (["--domain", "no-such-domain.lisp", "--goals", "(INROOM CRATE1 RA)"], "cannot read the domain file", 66),
    ([], "needs --goals", 70),
])
def test_cli_errors_are_messages(tmp_path, capsys, extra, message, status):
    args = ["export-pddl", "--domain", SMALL[0], "--domain", SMALL[1], str(tmp_path / "out")] + extra
    assert main(args) == status
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


@pytest.mark.slow
@pytest.mark.parametrize("options, costs", [([], None), (["--encoding", "strips"], None),
                                           (["--encoding", "flags"], True),
                                           (["--encoding", "flags", "--no-costs"], False)])
def test_cli_encoding(tmp_path, capsys, small, options, costs):
    """--encoding flags writes release actions (with :action-costs unless --no-costs); strips, the default, neither."""
    session, world, goals, _, _ = small
    out = tmp_path / "out"
    args = ["export-pddl", "--domain", SMALL[0], "--domain", SMALL[1], "--world", str(world), *options, str(out)]
    assert main(args + ["--goals", *re.findall(r"\([^()]*\)", GOALS)]) == 0, capsys.readouterr().err
    domain = (out / "domain.pddl").read_text()
    assert ("release-nextto" in domain) == (costs is not None)
    assert (":action-costs" in domain) == bool(costs)
    assert ("(:metric minimize (total-cost))" in (out / "problem.pddl").read_text()) == bool(costs)
    # The command writes what export_session does with the same encoding.
    encoding = "strips" if costs is None else "flags"
    expected = export_session(session, str(world), goals, name="small-floor-plan", encoding=encoding,
                              costs=costs is not False)
    assert domain == expected.domain


def test_cli_unknown_encoding_is_a_usage_error(tmp_path, capsys):
    args = ["export-pddl", "--encoding", "adl", str(tmp_path / "out"), "--goals", "(NEXTTO CRATE1 CRATE2)"]
    assert main(args) == 64
    err = capsys.readouterr().err
    assert "argument --encoding: invalid choice: 'adl'" in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


# ---------------------------------------------------------------------------
# The "flags" encoding (what bench/run gives Fast Downward)
# ---------------------------------------------------------------------------


def replay_flags(plan, task, export, session, world):
    """Execute each hairry step in the World (release steps have none).  After each hairry step the
    PDDL state and the world agree, except on facts a release step deleted ahead of the step that
    deletes them in the simulator; the flags say what they must."""
    state, released = task.initial_state, set()
    for op in plan:
        state = op.apply(state)
        action = export.action(op.name)
        if action is None:
            released |= {f for f in task.facts if f not in state and world.holds(export.fact(f))
                         if export.predicates[f.strip("()").split()[0]] is not None}
            continue
        world.execute(action, session.domain.operators, session.interp)
        released = {f for f in released if world.holds(export.fact(f))}
        differ = [f for f in task.facts if export.predicates[f.strip("()").split()[0]] is not None
                  and (f in state) != world.holds(export.fact(f)) and f not in released]
        assert not differ, f"after {op.name} the PDDL and the simulator differ on {differ}"
    assert not released
    return state


@pytest.fixture(scope="module")
def small_flags(tmp_path_factory):
    """The small floor plan's flags export without costs, written to a directory (as `small`)."""
    tmp, world, session, goals = small_setup(tmp_path_factory, "pddl-flags")
    floor = list(session.initial().facts())
    facts = World.from_file(str(world), floor).facts()
    # Without :action-costs (pyperplan reads plain STRIPS): a release step counts as a step.
    export = export_pddl(session.domain.operators, floor, facts, goals, session.interp,
                         encoding="flags", costs=False)
    export.write(tmp / "out")
    return session, world, goals, export, tmp / "out"


@pytest.mark.slow
def test_flags_plan_replays_in_simulator(small_flags):
    export = small_flags[3]
    assert ":action-costs" not in export.domain and "release-nextto" in export.domain
    plan, _ = true_plan_replayed(small_flags, replay_flags)
    steps = [op for op in plan if export.action(op.name) is not None]
    assert len(steps) == 19          # the same optimum as the expanded encoding's
    assert len(plan) - len(steps) <= 3


@pytest.mark.slow
def test_flags_free_space_plan_replays(small_flags):
    session, world_file, goals, export, out = small_flags
    plan, task, assumed, _ = free_space_plan(small_flags)
    replay_flags(plan, task, export, session, assumed)
    assert len([op for op in plan if export.action(op.name) is not None]) == 14


def test_flags_with_costs_and_state_atoms(small):
    session, world_file, goals, _, _ = small
    floor = list(session.initial().facts())
    facts = World.from_file(str(world_file), floor).facts()
    export = export_pddl(session.domain.operators, floor, facts, goals, session.interp, encoding="flags")
    assert ":action-costs" in export.domain and "(:metric minimize (total-cost))" in export.problem
    # Every hairry operator's action costs 1, a release 0; TO-NBB-2's ground actions are TO-NBB-1's.
    assert export.domain.count("(increase (total-cost) 1)") == len(session.domain.operators) - 1
    assert export.releases and all(r in export.domain for r in export.releases)
    # state(): the problem's :init, flags included (the baselines patch Fast Downward's initial state with it).
    atoms = {"(" + " ".join((p,) + args) + ")" for p, args in export.state(facts)}
    assert atoms == init_atoms(export.problem) - {"(total-cost)"}   # the regex reads (= (total-cost) 0) so
    # CRATE2 stands next to DC-D: no flag "next to no door" for it; CRATE1 has one.
    assert "(none-nextto-box-anydoor crate1)" in atoms and "(none-nextto-box-anydoor crate2)" not in atoms


@pytest.mark.slow
def test_flags_encoding_stays_small_on_200_rooms(tmp_path):
    """The expanded encoding deletes (NEXTTO =?BX ?) per door; the flags encoding's actions do not grow with doors."""
    from domains.floorgen import generate
    plan = generate(1, rooms=200, boxes=6, layout="grid")
    floor_file, world_file = plan.write(str(tmp_path))
    session = Session([SMALL[0], floor_file])
    floor = list(session.initial().facts())
    facts = World.from_file(world_file, floor).facts()
    goals = read_all(" ".join(plan.goals(3)))
    sizes = {}
    for enc in ("strips", "flags"):
        e = export_pddl(session.domain.operators, floor, facts, goals, session.interp, encoding=enc)
        bodies = e.domain.split("(:action ")[1:]
        sizes[enc] = max(b.split(":effect", 1)[1].count("(not ") for b in bodies)
    doors = sum(1 for f in floor if str(f.car) == "TYPE" and str(f.cdr.cdr.car) == "DOOR")
    assert doors > 200
    assert sizes["strips"] > doors              # one delete per door a box or the robot could stand by
    assert sizes["flags"] <= 2 * 6 + 4          # the box-box NEXTTOs both ways, and a few flags


# ---------------------------------------------------------------------------
# Hand-written domains: the two encodings must have the same plans and optimum
# ---------------------------------------------------------------------------


def tiny_session(tmp_path, facts: str, methods: str, ranks: str) -> Session:
    """A Session of a hand-written domain: its INITIAL facts, its TO methods, and a RANK per predicate."""
    rank_forms = "\n".join(f"(ADD '(IF-NEEDED RANK-{i} {pattern} 3) 'RANK)" for i, pattern in enumerate(ranks.split(";")))
    (tmp_path / "tiny.lisp").write_text(f"""
(LOAD "{ROOT / 'lib' / 'facts.lisp'}")
(ADD-FACTS INITIAL '({facts}))
{methods}
{rank_forms}
""")
    return Session([str(tmp_path / "tiny.lisp")])


def optimum(session, goals, encoding, tmp_path):
    """The number of hairry actions in a shortest plan of the encoding (None if it has none); the plan replays."""
    export = export_session(session, None, goals, encoding=encoding, costs=False)
    out = tmp_path / encoding
    export.write(out)
    task = ground(out, "problem.pddl")
    plan = search.breadth_first_search(task)
    if plan is None:
        return None
    world = World.from_facts([], list(session.initial().facts()))
    (replay if encoding == "strips" else replay_flags)(plan, task, export, session, world)
    assert all(world.holds(g) for g in goals)
    return len([op for op in plan if export.action(op.name) is not None])


def optima(session, goals, tmp_path):
    """The optimum of the strips encoding and of the flags one, which must be the same."""
    return optimum(session, goals, "strips", tmp_path), optimum(session, goals, "flags", tmp_path)


def method(name, pattern, action, pre="", delete="", add=""):
    """An operator's (ADD '(IF-NEEDED name pattern (() clause ...)) 'TO) form, every condition at rank 1."""
    clauses = [f"(ACTION {action})"] + [
        f"({word} " + " ".join(f"(1. {c})" for c in re.findall(r"\([^()]*\)", conds)) + ")"
        for word, conds in (("PRECONDITIONS", pre), ("DELETION", delete), ("ADDITION", add)) if conds]
    return f"(ADD '(IF-NEEDED {name} {pattern} (() {' '.join(clauses)})) 'TO)\n"


GRAB_AND_DROP = (method("TO-GRAB", "(GRABBED ?X ?Y)", "(GRAB =?X =?Y)", pre="(THING =?X) (THING =?Y)",
                        delete="(HOLDS HAND ?) (EMPTY HAND)", add="(HOLDS HAND =?X) (HOLDS HAND =?Y)")
                 + method("TO-DROP", "(EMPTY HAND)", "(DROP)", delete="(HOLDS HAND ?)", add="(EMPTY HAND)"))


def test_flags_an_operator_adding_two_facts_of_one_key_is_not_functional(tmp_path):
    """GRAB adds (HOLDS HAND A) and (HOLDS HAND B) at once: HOLDS is not functional in HAND, DROP deletes both."""
    session = tiny_session(tmp_path, "(THING A) (THING B) (HAND HAND)", GRAB_AND_DROP,
                           "(THING ?);(HAND ?);(HOLDS ? ?);(EMPTY ?);(GRABBED ? ?)")
    goals = read_all("(EMPTY HAND) (HOLDS HAND B)")   # unreachable: only DROP adds EMPTY, and it empties the hand
    assert optima(session, goals, tmp_path) == (None, None)
    assert "(:action release" not in export_session(session, None, goals, encoding="flags").domain


LINK = method("TO-LINK", "(PAIR ?X ?Y)", "(LINK =?X =?Y)", pre="(THING =?X) (THING =?Y)",
              delete="(PAIR ?Z ?Z)", add="(PAIR =?X =?Y)")


def test_flags_a_wildcard_variable_met_twice_deletes_only_its_diagonal(tmp_path):
    """(PAIR ?Z ?Z) deletes (PAIR A A), not (PAIR A B): no flag "no PAIR at all" may stand in for it."""
    session = tiny_session(tmp_path, "(THING A) (THING B)", LINK, "(THING ?);(PAIR ? ?)")
    goals = read_all("(PAIR A B) (PAIR B A)")
    assert optima(session, goals, tmp_path) == (2, 2)


PAIR_UP = (method("TO-PAIR-UP", "(PAIRED ?X? ?X-P)", "(PAIR-UP =?X? =?X-P)", pre="(THING =?X?) (THING =?X-P)",
                  add="(PAIRED =?X? =?X-P)")
           + method("TO-RING", "(RUNG BELL)", "(RING)", add="(RUNG BELL)"))


@pytest.mark.parametrize("encoding", ["strips", "flags"])
def test_variables_whose_sanitized_names_clash_stay_apart(tmp_path, encoding):
    """?X? and ?X-P would both print as ?x-p; an operator with no deletion, or no precondition, is written too."""
    session = tiny_session(tmp_path, "(THING A) (THING B) (BELL BELL)", PAIR_UP,
                           "(THING ?);(BELL ?);(PAIRED ? ?);(RUNG ?)")
    goals = read_all("(PAIRED A B) (RUNG BELL)")
    export = export_session(session, None, goals, encoding=encoding)
    params = re.search(r"\(:action to-pair-up\s+:parameters \(([^)]*)\)", export.domain).group(1).split()
    assert len(params) == len(set(params)) == 2
    assert optimum(session, goals, encoding, tmp_path) == 2


@pytest.mark.parametrize("encoding", ["strips", "flags"])
def test_predicates_named_like_the_exports_own(tmp_path, encoding):
    """A domain's own predicates |kind| and |none| are facts of their arity, not the export's kind or flag predicates."""
    methods = method("TO-MARK", "(|none| ?X ?Y)", "(MARK =?X =?Y)", pre="(|kind| =?X =?Y)", delete="(|kind| =?X ?)",
                     add="(|none| =?X =?Y)")
    session = tiny_session(tmp_path, "(|kind| A B)", methods, "(|kind| ? ?);(|none| ? ?)")
    goals = read_all("(|none| A B)")
    export = export_session(session, None, goals, encoding=encoding)
    assert "(kind ?x1 ?x2)" in export.domain and "(none ?x1 ?x2)" in export.domain
    assert export.fact("(none a b)") == goals[0]
    assert optimum(session, goals, encoding, tmp_path) == 1


CLEAR_TWO = method("TO-CLEAR-TWO", "(CLEARED ?X ?Y)", "(CLEAR-TWO =?X =?Y)", pre="(AT =?X ?P) (THING =?Y)",
                   delete="(AT =?X ?) (AT =?Y ?)", add="(CLEARED =?X =?Y)")


def test_flags_two_keys_of_one_class_in_one_operator_may_be_one_object(tmp_path):
    """(AT =?X ?) and (AT =?Y ?) with ?X = ?Y = A: "A is at P1" and "A is nowhere" must not both be required."""
    session = tiny_session(tmp_path, "(THING A) (AT A P1)", CLEAR_TWO, "(THING ?);(AT ? ?);(CLEARED ? ?)")
    goals = read_all("(CLEARED A A)")
    assert optima(session, goals, tmp_path) == (1, 1)


FETCH = method("TO-FETCH", "(FETCHED ?X ?Y)", "(FETCH =?X =?Y)", pre="(AT =?Y ?P) (THING =?X)",
               delete="(AT =?X ?)", add="(FETCHED =?X =?Y)")


def test_flags_a_precondition_that_may_be_the_deleted_fact(tmp_path):
    """FETCH A A needs (AT A P1) and deletes (AT A ?): it cannot require the flag "A is nowhere" instead."""
    session = tiny_session(tmp_path, "(THING A) (THING B) (AT A P1)", FETCH, "(THING ?);(AT ? ?);(FETCHED ? ?)")
    goals = read_all("(FETCHED A A)")
    assert optima(session, goals, tmp_path) == (1, 1)


FORGET = method("TO-FORGET", "(FORGOTTEN ?X)", "(FORGET =?X)", pre="(THING =?X)", delete="(? =?X)",
                add="(FORGOTTEN =?X)")


def test_a_variable_predicate_is_refused(tmp_path):
    """(? =?X) deletes every fact (anything X): STRIPS has no variable predicate, so the export says so."""
    session = tiny_session(tmp_path, "(THING A)", FORGET, "(THING ?);(FORGOTTEN ?)")
    with pytest.raises(PddlError, match=r"a deletion of TO-FORGET \(\? =\?X\)"):
        export_session(session, None, read_all("(FORGOTTEN A)"))


# Written out: method() takes flat conditions only.
TAKE_THINGS = ("(ADD '(IF-NEEDED TO-TAKE (HELD ?X) (() (ACTION (TAKE =?X)) (PRECONDITIONS (1. (ON ?Y =?X)))"
               " (DELETION (1. (ON (!R ?Z THING?) =?X))) (ADDITION (1. (HELD =?X))))) 'TO)\n")


def test_a_restricted_deletion_is_refused(tmp_path):
    """(ON (!R ?Z THING?) =?X) deletes only the THINGs' facts, as the simulator does: a conditional effect STRIPS lacks."""
    session = tiny_session(tmp_path, "(ON A T1) (THING A)", "(DEFUN THING? (X) (MEMQ X '(A)))" + TAKE_THINGS,
                           "(ON ? ?);(THING ?);(HELD ?)")
    for encoding in ("strips", "flags"):
        with pytest.raises(PddlError, match=r"TO-TAKE deletes \(ON \(!R \?Z THING\?\) =\?X\) with a restriction"):
            export_session(session, None, read_all("(HELD T1)"), encoding=encoding)


def test_atoms_python_takes_for_one_are_refused(tmp_path):
    """The symbol A and the string "A" (or 1 and 1.0) are two Lisp atoms that one PDDL name cannot stand for."""
    session = tiny_session(tmp_path, '(THING A) (LABEL "A")', PAIR_UP, "(THING ?);(LABEL ?);(PAIRED ? ?);(RUNG ?)")
    with pytest.raises(PddlError, match='A and "A" are different atoms'):
        export_session(session, None, read_all("(PAIRED A A)"))
