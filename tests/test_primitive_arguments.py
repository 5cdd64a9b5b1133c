"""Every primitive of the dialect, called with arguments of every wrong type and shape.

The calls are generated (tests/primitive_calls.py) from the interpreter's own tables: the
builtins, the CONNIVER primitives, the special forms, and the primitives a planning
session adds (LINKAID, DOMINATED?, ...), so a primitive added later is called too.  Each
call must give a value that prints or a positioned Lisp error whose text names no Python
exception and is no `internal error`.  The interpreter's own step and depth limits bound
every call (no timer): a call that loops ends with the step limit's positioned error.
"""

import pytest

import primitive_calls as pc
from interpreter.conniver import Interpreter

# Subprocesses, whole plannings and thousands of generated calls: out of the quick loop.
pytestmark = pytest.mark.slow

_BARE = pc.primitives(pc.new_interpreter())


def _failures(interp, name, kind):
    out = []
    for _, _, args in pc.calls_of(interp, name, kind):
        why = pc.outcome(interp, name, kind, args)
        if why is not None:
            out.append(f"({name} {' '.join(args)}): {why}")
    return out


@pytest.mark.parametrize("name,kind", _BARE, ids=[n for n, _ in _BARE])
def test_primitive_with_wrong_arguments(name, kind):
    failures = _failures(pc.new_interpreter(), name, kind)
    assert not failures, "\n".join(failures[:20])


def test_the_calls_reach_every_primitive_of_the_tables():
    interp = Interpreter()
    names = {n for n, _ in pc.primitives(interp)}
    assert names == set(interp.specials) | {n for n, f in interp.functions.items() if type(f).__name__ == "Builtin"}
    for probe in ("CAR", "PUTPROP", "TRY-NEXT", "CONTEXT", "METHOD", "COND", "CGEN"):
        assert probe in names
    # Every pool value reaches every argument position of a three-argument primitive.
    calls = list(pc.calls_of(interp, "PUTPROP", "function"))
    for pos in range(3):
        assert {args[pos] for _, _, args in calls if len(args) == 3} == set(pc.POOL)


def _session():
    from interpreter.planner.session import Session

    return Session(interp=pc.new_interpreter())


@pytest.fixture(scope="module")
def planner_primitives():
    """The primitives a planning session adds to the Lisp, and those that act on frames."""
    bare = {n for n, _ in _BARE}
    added = [p for p in pc.primitives(_session().interp) if p[0] not in bare]
    frames = [p for p in _BARE if p[0] in ("CGEN", "FVAL", "SET-FVAL", "FRAMEP", "GET", "PUTPROP", "REMPROP", "PLIST")]
    return added, frames


def test_a_session_adds_the_planner_primitives(planner_primitives):
    added, _ = planner_primitives
    assert {"LINKAID", "DOMINATED?", "FIRST-ACTION?", "KNOWN-FALSE?", "WHERE-IS", "PLANNING-PHASE",
            "PASSABLE-CONNECTION?", "PROTECTIONS", "PROTECTED?"} <= {n for n, _ in added}


def test_planner_primitives_outside_a_planning(planner_primitives):
    # At the hairry> REPL, in a session whose domain is loaded: no planning is running.
    added, frames = planner_primitives
    failures = []
    for name, kind in added + frames:
        failures += _failures(_session().interp, name, kind)
    assert not failures, "\n".join(failures[:20])


@pytest.mark.parametrize("src,fragment", [
    ("(FIRST-ACTION? 1)", "1 is not a frame"),
    ("(FIRST-ACTION? NIL)", "only while a plan is being made"),
    ("(LINKAID 1 2 3 4 5 6)", "LINKAID needs a list, not 1"),
    ("(LINKAID '(INROOM) '(STATE D1 OPEN) NIL 'LOGIC NIL 'A1)", "only while a plan is being made"),
    ("(DOMINATED? 1 2)", "2 is not a frame"),
    ("(DOMINATED? '(INROOM BOX1 R1) NIL)", "only while a plan is being made"),
    ("(WHERE-IS 'BOX1 '(NOT A FRAME))", "is not a frame"),
    ("(PASSABLE-CONNECTION? 'R1 'D1-2 '(NOT A FRAME))", "is not a frame"),
])
def test_planner_primitive_errors_are_positioned(src, fragment):
    from interpreter.lisp.errors import LispRuntimeError

    interp = _session().interp
    with pytest.raises(LispRuntimeError) as e:
        interp.eval_text("\n  " + src, "user.lisp")
    assert fragment in e.value.message
    assert (e.value.pos.file, e.value.pos.line, e.value.pos.col) == ("user.lisp", 2, 3)
