"""The CONNIVER pattern matcher: one-way, two-way, restrictions, instantiation, errors."""

import pytest

from interpreter.conniver.matcher import (Link, MatchEnv, constant_head, constant_heads, instantiate, match,
                                          match_two_way, other_predicate, pattern_vars)
from interpreter.lisp.data import Symbol
from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.reader import read_all


def R(text):
    """Read one datum."""
    return read_all(text)[0]


def syms(d):
    """Bindings as {str: printed value} for easy comparison."""
    from interpreter.lisp.printer import to_string
    return None if d is None else {str(k): (v if type(v) is Link else to_string(v)) for k, v in d.items()}


ENV = MatchEnv(
    lookup=lambda name: {"CUR": Symbol("D1"), "N": 3}.get(name, __import__(
        "interpreter.conniver.matcher", fromlist=["UNBOUND"]).UNBOUND),
    preds={"BOX?": lambda x: x if str(x).startswith("BOX") else None,
           "ROOM?": lambda x: x if str(x).startswith("R") else None,
           "DOOR?": lambda x: x if str(x).startswith("D") else None})

ONE_WAY = [
    # pattern, datum, initial bindings, expected bindings (None = no match)
    ("(JOHN IS AT ?W)", "(JOHN IS AT HOME)", {}, {"W": "HOME"}),
    ("(JOHN IS AT ?W)", "(JOHN IS AT HOME NOW)", {}, None),
    ("(JOHN IS ? ?)", "(JOHN IS AT HOME)", {}, {}),
    ("(?X ?X)", "(A A)", {}, {"X": "A"}),
    ("(?X ?X)", "(A B)", {}, None),
    ("(?X B)", "(A B)", {"X": Symbol("A")}, {"X": "A"}),
    ("(?X B)", "(A B)", {"X": Symbol("C")}, None),
    ("(STATE =?UDX ?US)", "(STATE D1 OPEN)", {"UDX": Symbol("D1")}, {"UDX": "D1", "US": "OPEN"}),
    ("(STATE =?UDX ?US)", "(STATE D2 OPEN)", {"UDX": Symbol("D1")}, None),
    ("(STATE =?CUR ?S)", "(STATE D1 OPEN)", {}, {"S": "OPEN"}),        # =? reads the env
    ("(STATE =?CUR ?S)", "(STATE D2 OPEN)", {}, None),
    ("(STATE =?NEW ?S)", "(STATE D2 OPEN)", {}, {"NEW": "D2", "S": "OPEN"}),  # unbound =? binds
    ("(RANK =?N)", "(RANK 3)", {}, {}),
    ("(RANK 3)", "(RANK 3.0)", {}, None),                              # data.equal: 3 is not 3.0
    ("(NAME FOO)", '(NAME "FOO")', {}, None),                          # symbol is not string
    ("(INROOM (!R ?BX BOX?) ?R)", "(INROOM BOX1 R1)", {}, {"BX": "BOX1", "R": "R1"}),
    ("(INROOM (!R ?BX BOX?) ?R)", "(INROOM HAIRRY-REASONER R1)", {}, None),
    ("(P (A ?X) ?Y)", "(P (A 1) (2 3))", {}, {"X": "1", "Y": "(2 3)"}),
    ("(P (A ?X))", "(P (B 1))", {}, None),
    ("(P . ?REST)", "(P 1 2)", {}, {"REST": "(1 2)"}),
    ("(P ?X)", "(P)", {}, None),
    ("?", "(ANYTHING AT ALL)", {}, {}),
]


@pytest.mark.parametrize("pattern,datum,initial,expected", ONE_WAY)
def test_one_way(pattern, datum, initial, expected):
    assert syms(match(R(pattern), R(datum), initial, ENV)) == expected


def test_match_does_not_mutate_bindings():
    b = {Symbol("X"): Symbol("A")}
    match(R("(?X ?Y)"), R("(A B)"), b, ENV)
    assert b == {"X": "A"}


@pytest.mark.parametrize("bad", ["(A (!R))", "(A (!R 3 BOX?))", "(A (!R ?X))", "(A (!R ?X BOX? EXTRA))",
                                 "(A (!R FOO BOX?))", "(A (!R ?X 7))"])
def test_malformed_restriction_is_positioned_error(bad):
    pat = read_all(bad, "pat.lisp")[0]
    with pytest.raises(LispRuntimeError) as e:
        match(pat, R("(A BOX1)"), None, ENV)
    assert e.value.pos is not None and e.value.pos.file == "pat.lisp" and e.value.pos.col == 4


INST = [
    ("(CONCLUSIVE (=?URX =?URY))", {"URX": "R1", "URY": "R2"}, "(CONCLUSIVE (R1 R2))"),
    ("(CONCLUSIVE (=?URX =?URY))", {"URX": "R1"}, "(CONCLUSIVE (R1 =?URY))"),
    ("(INROOM ?BX (!R ?RX ROOM?))", {"BX": "BOX1", "RX": "R2"}, "(INROOM BOX1 R2)"),
    ("(STATE =?CUR ?)", {}, "(STATE D1 ?)"),     # from the env; a lone ? stays
]


@pytest.mark.parametrize("pattern,bindings,expected", INST)
def test_instantiate(pattern, bindings, expected):
    from interpreter.lisp.printer import to_string
    b = {Symbol(k): Symbol(v) for k, v in bindings.items()}
    assert to_string(instantiate(R(pattern), b, ENV)) == expected


def test_instantiate_shares_unchanged_structure():
    p = R("(A (B C) ?X)")
    out = instantiate(p, {Symbol("X"): 1})
    assert out.cdr.car is p.cdr.car


def test_pattern_vars():
    assert list(pattern_vars(R("(NEXTTO (!R ?BX BOX?) ((?RX) (INROOM =?BX ?RX) ?))"))) == ["BX", "RX"]


TWO_WAY = [
    # method pattern, goal, goal bindings, expected method side, expected goal side
    ("(INROOM (!R ?BX BOX?) (!R ?RX ROOM?))", "(INROOM BOX3 R5)", {}, {"BX": "BOX3", "RX": "R5"}, {}),
    ("(INROOM (!R ?BX BOX?) (!R ?RX ROOM?))", "(INROOM =?BY ?RX)", {"BY": "BOX3"},
     {"BX": "BOX3", "RX": Link("goal", "RX")}, {"BY": "BOX3", "RX": Link("method", "RX")}),
    ("(INROOM (!R ?BX BOX?) (!R ?RX ROOM?))", "(INROOM ?B R5)", {}, {"RX": "R5", "BX": Link("goal", "B")},
     {"B": Link("method", "BX")}),
    ("(INROOM (!R ?BX BOX?) (!R ?RX ROOM?))", "(INROOM D1 R5)", {}, None, None),   # D1 is no box
    ("(STATE (!R ?DX DOOR?) OPEN)", "(STATE D1 ?S)", {}, {"DX": "D1"}, {"S": "OPEN"}),
    ("(STATE (!R ?DX DOOR?) OPEN)", "(STATE D1 CLOSED)", {}, None, None),
    ("(STATE (!R ?DX DOOR?) OPEN)", "(STATE =?CUR OPEN)", {}, {"DX": "D1"}, {}),  # =? from env
    ("(NEXTTO ?X ?X)", "(NEXTTO A ?Y)", {}, {"X": "A"}, {"Y": "A"}),
    ("(NEXTTO ?X ?X)", "(NEXTTO A B)", {}, None, None),
    ("(NEXTTO ?X A)", "(NEXTTO ?Y ?Y)", {}, {"X": "A"}, {"Y": "A"}),
    ("(AT HAIRRY-REASONER ?X ?Y)", "(AT HAIRRY-REASONER 3 ?)", {}, {"X": "3"}, {}),
]


def _norm(d):
    if d is None:
        return None
    from interpreter.lisp.printer import to_string
    return {str(k): (v if type(v) is Link else to_string(v) if not isinstance(v, str) or type(v) is Symbol
                     else v) for k, v in d.items()}


@pytest.mark.parametrize("mpat,goal,gb,em,eg", TWO_WAY)
def test_two_way(mpat, goal, gb, em, eg):
    gb = {Symbol(k): Symbol(v) for k, v in gb.items()}
    r = match_two_way(R(mpat), R(goal), {}, gb, ENV)
    if em is None:
        assert r is None
        return
    mb, gout = r
    assert _norm(mb) == em
    assert _norm(gout) == eg


def test_two_way_keeps_sides_apart():
    # Both sides use ?RX: the method's RX must not capture the goal's RX.
    mb, gb = match_two_way(R("(INROOM ?BX ?RX)"), R("(INROOM ?RX BOX1)"), {}, {}, ENV)
    assert _norm(mb) == {"RX": "BOX1", "BX": Link("goal", "RX")}
    assert _norm(gb) == {"RX": Link("method", "BX")}


# Variables inside a structure that a variable is tied to are filled in at the end of the
# match, whichever of them was bound first.
FILLED = [
    # method pattern, goal, expected method side, expected goal side
    ("(AT (POS ?X 1) ?X)", "(AT ?P 5)", {"X": "5"}, {"P": "(POS 5 1)"}),
    ("(AT ?X (POS ?X 1))", "(AT 5 ?P)", {"X": "5"}, {"P": "(POS 5 1)"}),        # the other order
    ("(AT ?P 5)", "(AT (POS ?X 1) ?X)", {"P": "(POS 5 1)"}, {"X": "5"}),        # sides swapped
    # chained across the sides: P holds the method's ?X, X holds the goal's ?Y, Y is bound last
    ("(F (G ?X) ?X 7)", "(F ?P (H ?Y) ?Y)", {"X": "(H 7)"}, {"P": "(G (H 7))", "Y": "7"}),
    # three levels, the innermost variable tied to another before either is bound
    ("(F (A ?X) ?X ?Y ?Y)", "(F ?P (B ?Q) ?Q 0)", {"X": "(B 0)", "Y": "0"}, {"P": "(A (B 0))", "Q": "0"}),
    ("(F (A ?X) ?X ?Y ?Y)", "(F ?P (B (C ?Q)) (D ?Q) (D 0))",
     {"X": "(B (C 0))", "Y": "(D 0)"}, {"P": "(A (B (C 0)))", "Q": "0"}),
    # the inner variable tied to a goal variable that a later position binds
    ("(F (POS ?X) ?X)", "(F ?P ?Q)", {"X": Link("goal", "Q")}, {"P": "(POS ?X)", "Q": Link("method", "X")}),
    ("(F (POS ?X) ?X ?X)", "(F ?P ?Q 3)", {"X": "3"}, {"P": "(POS 3)", "Q": "3"}),
    # a variable tied to a structure of the other side is matched as that structure later
    ("(F ?X ?X)", "(F (G ?Y) (G 3))", {"X": "(G 3)"}, {"Y": "3"}),
    ("(F ?X ?X)", "(F (G ?Y) (H 3))", None, None),
]


@pytest.mark.parametrize("mpat,goal,em,eg", FILLED)
def test_two_way_fills_structures_whatever_the_order(mpat, goal, em, eg):
    r = match_two_way(R(mpat), R(goal), {}, {}, ENV)
    if em is None:
        assert r is None
        return
    mb, gout = r
    assert _norm(mb) == em
    assert _norm(gout) == eg


@pytest.mark.parametrize("mpat,goal", [
    ("(P ?X ?X)", "(P ?Y (F ?Y))"),             # X = Y = (F Y): no finite value
    ("(P ?X (G ?X))", "(P (F ?Y) ?Y)"),         # X = (F Y), Y = (G X)
    ("(P ?X ?X ?X)", "(P (F ?X) (F ?Y) ?Y)"),
])
def test_two_way_refuses_a_variable_inside_its_own_value(mpat, goal):
    assert match_two_way(R(mpat), R(goal), {}, {}, ENV) is None


def test_a_predicate_is_a_constant_symbol_first():
    """Only a list starting with a symbol that is neither a variable nor a restriction has a predicate."""
    assert constant_head(R("(INROOM BOX1 R2)")) == "INROOM"
    for x in ("(?P BOX1 R2)", "(=?P BOX1)", "((!R ?X (ATOM ?X)) R2)", "(!R ?X (ATOM ?X))", "INROOM", "((A) B)", "()"):
        assert constant_head(R(x)) is None, x
    assert constant_heads([R("(INROOM A B)"), R("(NEXTTO A B)")]) == {"INROOM", "NEXTTO"}
    assert constant_heads([R("(INROOM A B)"), R("(?P A B)")]) is None


def test_a_pattern_of_another_predicate_cannot_match():
    """other_predicate is sure only when both sides name their predicates."""
    heads = {Symbol("INROOM")}
    assert other_predicate(R("(NEXTTO ?X ?Y)"), heads)
    assert not other_predicate(R("(INROOM ?X ?Y)"), heads)
    assert not other_predicate(R("(?P ?X ?Y)"), heads)
    assert not other_predicate(R("(!R ?X (ATOM ?X))"), heads)
    assert not other_predicate(R("(NEXTTO ?X ?Y)"), None)
