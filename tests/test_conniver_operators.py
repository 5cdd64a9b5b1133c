"""Every operator pattern of Appendix II against sample goals, with and without goal variables."""

import os

import pytest

from interpreter.conniver.matcher import Link
from interpreter.lisp.data import Symbol
from interpreter.conniver import Interpreter
from interpreter.lisp.printer import to_string
from interpreter.lisp.reader import read_all

# The patterns of Appendix II (thesis lines 1860-1927), scan repairs as in the README:
# HAIRRY-REA -> HAIRRY-REASONER (TO-NRB), ('R ...) -> (!R ...) (TO-NBB-2), ?EX -> ?BX (TO-NBD),
# TO -IRR -> TO-IRR.  Bodies are cut to their variable lists: only the patterns matter here.
OPERATORS = {
    "TO-NRB": "(NEXTTO HAIRRY-REASONER (!R ?BX BOX?))",
    "TO-NRD": "(NEXTTO HAIRRY-REASONER (!R ?DX DOOR?))",
    "TO-AR": "(AT HAIRRY-REASONER ?X ?Y)",
    "TO-NBB-1": "(NEXTTO (!R ?BX BOX?) (!R ?BY BOX?))",
    "TO-NBB-2": "(NEXTTO (!R ?BY BOX?) (!R ?BX BOX?))",
    "TO-NBD": "(NEXTTO (!R ?BX BOX?) (!R ?DX DOOR?))",
    "TO-AB": "(AT (!R ?BX BOX?) ?X ?Y)",
    "TO-IRR": "(INROOM HAIRRY-REASONER (!R ?RX ROOM?))",
    "TO-IBR": "(INROOM (!R ?BX BOX?) (!R ?RX ROOM?))",
    "TO-SDO": "(STATE (!R ?DX DOOR?) OPEN)",
    "TO-SDC": "(STATE (!R ?DX DOOR?) CLOSED)",
}

SETUP = """
(DEFUN BOX? (X) (HERE (LIST 'TYPE X 'OBJECT) INITIAL))
(DEFUN DOOR? (X) (HERE (LIST 'TYPE X 'DOOR) INITIAL))
(DEFUN ROOM? (X) (HERE (LIST 'TYPE X 'ROOM) INITIAL))
(ADD '(TYPE BOX2 OBJECT) INITIAL) (ADD '(TYPE BOX3 OBJECT) INITIAL) (ADD '(TYPE BOX4 OBJECT) INITIAL)
(ADD '(TYPE R5 ROOM) INITIAL) (ADD '(TYPE R6 ROOM) INITIAL)
(ADD '(TYPE D5-6 DOOR) INITIAL)
"""


@pytest.fixture(scope="module")
def world():
    interp = Interpreter()
    interp.eval_text(SETUP)
    for name, pat in OPERATORS.items():
        interp.eval_text(f"(ADD '(IF-NEEDED {name} {pat} ((?RX) (ACTION (NOOP)))) 'TO)")
    return interp


def L(side, name):
    return Link(side, Symbol(name))


CASES = [
    # goal, goal bindings, {operator: expected method bindings} for every operator that matches
    ("(NEXTTO HAIRRY-REASONER BOX3)", {}, {"TO-NRB": {"BX": "BOX3"}}),
    ("(NEXTTO HAIRRY-REASONER D5-6)", {}, {"TO-NRD": {"DX": "D5-6"}}),
    ("(NEXTTO HAIRRY-REASONER R5)", {}, {}),
    ("(NEXTTO HAIRRY-REASONER ?W)", {}, {"TO-NRB": {"BX": L("goal", "W")}, "TO-NRD": {"DX": L("goal", "W")}}),
    ("(NEXTTO HAIRRY-REASONER =?BX)", {"BX": "BOX2"}, {"TO-NRB": {"BX": "BOX2"}}),
    ("(AT HAIRRY-REASONER 3 4)", {}, {"TO-AR": {"X": "3", "Y": "4"}}),
    ("(AT HAIRRY-REASONER ? ?)", {}, {"TO-AR": {}}),
    ("(NEXTTO BOX4 BOX2)", {}, {"TO-NBB-1": {"BX": "BOX4", "BY": "BOX2"},
                                "TO-NBB-2": {"BY": "BOX4", "BX": "BOX2"}}),
    ("(NEXTTO BOX3 D5-6)", {}, {"TO-NBD": {"BX": "BOX3", "DX": "D5-6"}}),
    ("(NEXTTO D5-6 BOX3)", {}, {}),
    ("(NEXTTO =?B ?D)", {"B": "BOX3"}, {"TO-NBB-1": {"BX": "BOX3", "BY": L("goal", "D")},
                                        "TO-NBB-2": {"BY": "BOX3", "BX": L("goal", "D")},
                                        "TO-NBD": {"BX": "BOX3", "DX": L("goal", "D")}}),
    ("(AT BOX3 1 2)", {}, {"TO-AB": {"BX": "BOX3", "X": "1", "Y": "2"}}),
    ("(AT HAIRRY-REASONER 1 ?Y)", {}, {"TO-AR": {"X": "1", "Y": L("goal", "Y")}}),
    ("(INROOM HAIRRY-REASONER R5)", {}, {"TO-IRR": {"RX": "R5"}}),
    ("(INROOM BOX3 R5)", {}, {"TO-IBR": {"BX": "BOX3", "RX": "R5"}}),
    ("(INROOM BOX3 D5-6)", {}, {}),
    # The goal of an operator's precondition: (INROOM =?BY ?RX) with BY bound by the caller.
    ("(INROOM =?BY ?RX)", {"BY": "BOX4"}, {"TO-IBR": {"BX": "BOX4", "RX": L("goal", "RX")}}),
    ("(INROOM HAIRRY-REASONER =?RX)", {"RX": "R6"}, {"TO-IRR": {"RX": "R6"}}),
    ("(STATE D5-6 OPEN)", {}, {"TO-SDO": {"DX": "D5-6"}}),
    ("(STATE D5-6 CLOSED)", {}, {"TO-SDC": {"DX": "D5-6"}}),
    ("(STATE =?DX ?S)", {"DX": "D5-6"}, {"TO-SDO": {"DX": "D5-6"}, "TO-SDC": {"DX": "D5-6"}}),
    ("(STATE BOX3 OPEN)", {}, {}),
    ("(TYPE BOX3 OBJECT)", {}, {}),
]


def _show(d):
    return {str(k): (v if type(v) is Link else to_string(v)) for k, v in d.items()}


@pytest.mark.parametrize("goal,gb,expected", CASES)
def test_operator_patterns(world, goal, gb, expected):
    db = world.db
    gb = {Symbol(k): read_all(v)[0] for k, v in gb.items()}
    found = {str(m.name): _show(mb) for m, mb in db.matching_methods(Symbol("TO"), read_all(goal)[0], gb)}
    assert found == expected


def test_goal_side_gets_method_constants(world):
    (m, mb, gb), = [r for r in world.db.matching_methods(Symbol("TO"), read_all("(STATE D5-6 ?S)")[0],
                                                          goal_side=True) if r[0].name == "TO-SDO"]
    assert _show(gb) == {"S": "OPEN"}


DOMAIN = os.path.join(os.path.dirname(__file__), "..", "domains")


def test_domain_operators_load_and_match():
    interp = Interpreter()
    interp.load(os.path.join(DOMAIN, "thesis-floor-plan.lisp"))
    # Only the type predicates and the TO operators: the rest of the file is other layers' work.
    path = os.path.join(DOMAIN, "boxes-and-rooms.lisp")
    with open(path) as f:
        for form in read_all(f.read(), path):
            text = to_string(form)
            if text.startswith("(DEFUN BOX?") or text.startswith("(DEFUN DOOR?") or \
                    text.startswith("(DEFUN ROOM?") or text.startswith("(ADD (QUOTE (IF-NEEDED TO-"):
                interp.eval(form)
    names = {str(n) for n in interp.eval_text("(METHODS 'TO)")}
    assert set(OPERATORS) <= names
    result = interp.eval_text("(TRY-NEXT (FETCH '(STATE D5-6 OPEN) INITIAL 'TO))")
    assert to_string(result).startswith("((?RX ?RY) (ACTION (OPEN D5-6))")
