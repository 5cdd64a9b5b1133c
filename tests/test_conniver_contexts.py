"""Contexts as lists of layers (thesis §6.9) and the Python database API."""

import pytest

from interpreter.conniver import Context, Database, Layer
from interpreter.conniver.contexts import item_key
from interpreter.lisp.data import Symbol
from interpreter.lisp.printer import to_string
from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.reader import read_all


def R(text):
    return read_all(text)[0]


def test_thesis_6_29_to_6_32_from_python():
    db = Database()
    then = db.push_context(db.named("INITIAL"))
    db.add(R("(JOHN IS AT HOME)"), then)                     # (6-29)
    now = db.push_context(then)                               # (6-30)
    db.remove(R("(JOHN IS AT HOME)"), now)                    # (6-31)
    db.add(R("(JOHN IS AT WORK)"), now)                       # (6-32)
    assert db.here(R("(JOHN IS AT ?W)"), now) == {"W": "WORK"}
    assert db.here(R("(JOHN IS AT ?W)"), then) == {"W": "HOME"}
    assert now.layers[1:] == then.layers and now.layers[1] is then.layers[0]   # shared, not copied


def test_first_layer_that_mentions_decides():
    old, mid, new = Layer([R("(A 1)"), R("(A 2)")]), Layer(absent=[R("(A 1)")]), Layer([R("(A 1)")])
    assert [to_string(x) for x in Context([mid, old]).facts()] == ["(A 2)"]
    assert sorted(to_string(x) for x in Context([new, mid, old]).facts()) == ["(A 1)", "(A 2)"]
    assert R("(A 1)") not in Context([mid, old])
    assert R("(A 1)") in Context([new, mid, old])


def test_insert_layer_anywhere():
    base = Context([Layer([R("(P X)")])])
    ctx = base.push()
    ctx.insert_layer(1, Layer(absent=[R("(P X)")]))          # behind the front layer
    assert R("(P X)") not in ctx
    assert R("(P X)") in base                                 # base's list was not touched
    assert len(ctx.layers) == 3


def test_pop_shares_layers():
    ctx = Context([Layer([R("(Q 1)")])]).push()
    ctx.add(R("(Q 2)"))
    popped = ctx.pop()
    assert popped.layers[0] is ctx.layers[1]
    assert [to_string(x) for x in popped.facts()] == ["(Q 1)"]


def test_add_then_remove_in_same_layer_and_readd():
    db = Database()
    ctx = db.named("INITIAL")
    db.add(R("(X 1)"), ctx)
    assert db.remove(R("(X 1)"), ctx) == R("(X 1)")
    assert db.here(R("(X ?V)"), ctx) is None
    assert db.remove(R("(X 1)"), ctx) is None                 # not visible: NIL
    db.add(R("(X 1)"), ctx)
    assert db.here(R("(X ?V)"), ctx) == {"V": 1}


def test_layer_copy_finds_alike_in_the_same_order_and_changes_apart():
    """A copied layer answers every lookup as the original does, in its order, absent marks too;
    a mark on either leaves the other as it was."""
    old = Layer([R("(CONNECTS D1 R1 R2)"), R("(INROOM BOX1 R1)")])
    layer = Layer([R("(INROOM BOX2 R2)"), R("(CONNECTS D2 R2 R3)"), R("(INROOM BOX3 R2)")])
    layer.remove(R("(INROOM BOX1 R1)"))
    layer.remove(R("(INROOM BOX2 R2)"))
    layer.add(R("(INROOM BOX2 R2)"))
    copy = layer.copy()
    db = Database()
    for pattern in ("(INROOM ?B ?R)", "(INROOM ?B R2)", "(CONNECTS ?D R2 ?R)", "(?P ?X ?Y)"):
        got = [db.getall(R(pattern), Context([x, old])) for x in (layer, copy)]
        assert got[0] == got[1] and got[0], pattern
    assert copy.version == layer.version
    copy.remove(R("(INROOM BOX3 R2)"))
    layer.add(R("(INROOM BOX4 R2)"))
    assert [to_string(f) for f, _ in db.getall(R("(INROOM ?B R2)"), Context([layer]))] == \
        ["(INROOM BOX2 R2)", "(INROOM BOX3 R2)", "(INROOM BOX4 R2)"]
    assert [to_string(f) for f, _ in db.getall(R("(INROOM ?B R2)"), Context([copy]))] == ["(INROOM BOX2 R2)"]


KEYS = [("(A 1)", "(A 1.0)"), ('(A "B")', "(A B)"), ("(A (B))", "(A B)"), ("(A . B)", "(A B)"),
        ("(A NIL)", "(A)")]


@pytest.mark.parametrize("x,y", KEYS)
def test_item_keys_keep_unequal_items_apart(x, y):
    assert item_key(R(x)) != item_key(R(y))
    assert item_key(R(x)) == item_key(R(x))


def test_index_by_predicate_and_first_argument():
    layer = Layer([R("(INROOM BOX1 R1)"), R("(INROOM BOX2 R1)"), R("(TYPE BOX1 OBJECT)"), R("((ODD) ITEM)")])
    assert len(layer.by_pred[Symbol("INROOM")]) == 2
    assert len(layer.by_arg[(Symbol("INROOM"), Symbol("BOX1"))]) == 1
    ctx = Context([layer])
    assert [to_string(x) for x in ctx.candidates(Symbol("INROOM"), Symbol("BOX2"))] == ["(INROOM BOX2 R1)"]
    db = Database()
    assert db.getall(R("((ODD) ?X)"), ctx) == [(R("((ODD) ITEM)"), {"X": "ITEM"})]   # unindexed: scanned


def test_index_by_second_argument_finds_what_a_scan_finds_in_its_order():
    """(CONNECTS ?D R2 ?R): the second argument's bucket gives the scan's matches, in its order,
    and an item removed in a newer layer stays hidden."""
    old = Layer([R("(CONNECTS D1 R1 R2)"), R("(CONNECTS D2 R2 R3)"), R("(CONNECTS D3 R2 R4)"),
                 R("(CONNECTS D4 R3 R2)"), R("(CONNECTS D5 (R2) R5)"), R("(CONNECTS D6)")])
    assert len(old.by_arg2[(Symbol("CONNECTS"), Symbol("R2"))]) == 2
    new = Layer([R("(CONNECTS D7 R2 R7)")])
    new.remove(R("(CONNECTS D2 R2 R3)"))
    ctx = Context([new, old])
    db = Database()
    found = [to_string(i) for i, _ in db.getall(R("(CONNECTS ?D R2 ?R)"), ctx)]
    assert found == ["(CONNECTS D7 R2 R7)", "(CONNECTS D3 R2 R4)"]
    scanned = [to_string(i) for i in ctx.candidates(Symbol("CONNECTS"))
               if db.getall(R("(CONNECTS ?D R2 ?R)"), Context([Layer([i])]))]
    assert found == scanned
    # A bound =?X in second place uses the bucket too.
    assert [to_string(i) for i, _ in db.getall(R("(CONNECTS ?D =?X ?R)"), ctx, {"X": Symbol("R3")})] == \
        ["(CONNECTS D4 R3 R2)"]


def test_index_by_third_argument_finds_what_a_scan_finds_in_its_order():
    """(CONNECTS ?D ?R R2): the third argument's bucket gives the scan's matches, in its order,
    and an item removed in a newer layer stays hidden."""
    old = Layer([R("(CONNECTS D1 R1 R2)"), R("(CONNECTS D2 R3 R2)"), R("(CONNECTS D3 R2 R4)"),
                 R("(CONNECTS D4 R4 R2)"), R("(CONNECTS D5 R5 (R2))"), R("(CONNECTS D6 R6)"),
                 R("(CONNECTS D8 R8 . R2)")])
    assert len(old.by_arg3[(Symbol("CONNECTS"), Symbol("R2"))]) == 3
    new = Layer([R("(CONNECTS D7 R7 R2)")])
    new.remove(R("(CONNECTS D2 R3 R2)"))
    ctx = Context([new, old])
    db = Database()
    found = [to_string(i) for i, _ in db.getall(R("(CONNECTS ?D ?R R2)"), ctx)]
    assert found == ["(CONNECTS D7 R7 R2)", "(CONNECTS D1 R1 R2)", "(CONNECTS D4 R4 R2)"]
    scanned = [to_string(i) for i in ctx.candidates(Symbol("CONNECTS"))
               if db.getall(R("(CONNECTS ?D ?R R2)"), Context([Layer([i])]))]
    assert found == scanned
    assert [to_string(i) for i, _ in db.getall(R("(CONNECTS ?D ? =?X)"), ctx, {"X": Symbol("R4")})] == \
        ["(CONNECTS D3 R2 R4)"]


LOOKUPS = [
    # pattern, bindings, expected items found
    ("(INROOM BOX1 ?R)", {}, ["(INROOM BOX1 R1)"]),
    ("(INROOM ?B R1)", {}, ["(INROOM BOX1 R1)", "(INROOM BOX2 R1)"]),
    ("(INROOM =?B ?R)", {"B": Symbol("BOX2")}, ["(INROOM BOX2 R1)"]),
    ("(? BOX1 ?)", {}, ["(INROOM BOX1 R1)", "(TYPE BOX1 OBJECT)"]),
    ("(INROOM BOX9 ?R)", {}, []),
    ("?", {}, ["(INROOM BOX1 R1)", "(INROOM BOX2 R1)", "(TYPE BOX1 OBJECT)"]),
]


@pytest.mark.parametrize("pattern,bindings,expected", LOOKUPS)
def test_getall(pattern, bindings, expected):
    from interpreter.lisp.printer import to_string
    db = Database()
    ctx = db.push_context(db.named("INITIAL"))
    for f in ["(INROOM BOX1 R1)", "(INROOM BOX2 R1)", "(TYPE BOX1 OBJECT)"]:
        db.add(R(f), db.named("INITIAL"))
    assert sorted(to_string(i) for i, _ in db.getall(R(pattern), ctx, bindings)) == sorted(expected)


def test_named_contexts_and_errors():
    db = Database()
    assert db.named("INITIAL").name == "INITIAL" and db.named("PRESENT").name == "PRESENT"
    assert db.context(Symbol("INITIAL")) is db.named("INITIAL")
    for bad in [3, None, Symbol("NOWHERE"), R("(A B)")]:
        with pytest.raises(LispRuntimeError):
            db.here(R("(A ?X)"), bad)
    with pytest.raises(LispRuntimeError):
        db.named("NOWHERE")


def test_file_method_needs_a_class():
    db = Database()
    form = read_all("(IF-NEEDED M (P ?X) ((?X)))", "m.lisp")[0]
    for where in [None, db.named("INITIAL"), 3]:
        with pytest.raises(LispRuntimeError) as e:
            db.add(form, where)
        assert e.value.pos is not None and e.value.pos.file == "m.lisp"
    db.add(form, Symbol("TO"))
    assert [m.name for m in db.methods(Symbol("TO"))] == ["M"]
    assert db.method(Symbol("M")).form is form


def test_methods_indexed_by_predicate_and_is_code():
    db = Database()
    db.add(R("(IF-NEEDED A1 (P ?X) ((?Y) (ACTION (GO =?X))))"), Symbol("TO"))
    db.add(R("(IF-NEEDED A2 (Q ?X) (PROG () (RETURN ?X)))"), Symbol("TO"))
    db.add(R("(IF-NEEDED A3 (?ANY ?X) (COND (T 1)))"), Symbol("UNKNOWN"))
    assert [m.name for m, _ in db.matching_methods(Symbol("TO"), R("(P 1)"))] == ["A1"]
    assert [m.name for m, _ in db.matching_methods(None, R("(P 1)"))] == ["A1", "A3"]
    assert not db.method(Symbol("A1")).is_code() and db.method(Symbol("A2")).is_code()
    assert db.invoke(db.method(Symbol("A1")), {Symbol("X"): Symbol("HOME")}) == R("((?Y) (ACTION (GO HOME)))")
    # Refiling under the same name replaces the method.
    db.add(R("(IF-NEEDED A1 (R ?X) ((?Y)))"), Symbol("TO"))
    assert db.matching_methods(Symbol("TO"), R("(P 1)")) == []
    assert len(db.methods(Symbol("TO"))) == 2


def test_fetch_and_try_next_from_python():
    db = Database()
    ctx = db.named("INITIAL")
    db.add(R("(STATE D1 CLOSED)"), ctx)
    db.add(R("(IF-NEEDED TO-SDO (STATE ?DX OPEN) ((?RX) (ACTION (OPEN =?DX))))"), Symbol("TO"))
    poss = db.fetch(R("(STATE D1 ?S)"), ctx, Symbol("TO"))
    from interpreter.lisp.printer import to_string
    assert to_string(poss) == ("(POSSIBILITIES (FACT (STATE D1 CLOSED) ((?S . CLOSED))) "
                               "(METHOD TO-SDO ((?DX . D1)) ((?S . OPEN))))")
    set_ = {}
    assert db.try_next(poss, lambda k, v: set_.__setitem__(str(k), v)) == R("(STATE D1 CLOSED)")
    assert set_ == {"S": "CLOSED"}
    assert db.try_next(poss, lambda k, v: set_.__setitem__(str(k), v)) == R("((?RX) (ACTION (OPEN D1)))")
    assert set_ == {"S": "OPEN"}
    assert db.try_next(poss) is None and to_string(poss) == "(POSSIBILITIES)"
