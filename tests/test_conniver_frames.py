"""Frames of the planning environment (thesis §6.6): CGEN's shared counter, props, alist, links."""

import pytest

from interpreter.conniver import Database, Frames
from interpreter.conniver.frames import FramePlist, alist_to_dict, dict_to_alist
from interpreter.lisp.data import Cons, Symbol, lisp_list
from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.printer import to_string


def test_one_shared_counter_like_the_thesis():
    frames = Frames()
    names = [frames.cgen(p).name for p in ["MG", "PC", "LINK", "EX", "PCS", "A", "G", "SC", "EXECUTE"]]
    assert names == ["MG1", "PC2", "LINK3", "EX4", "PCS5", "A6", "G7", "SC8", "EXECUTE9"]
    assert frames["EX4"].type == "EX" and frames[Symbol("PCS5")].name == "PCS5"
    frames.reset()
    assert len(frames) == 0 and frames.cgen("MG").name == "MG1"


def test_props_alist_parent_parts():
    db = Database()
    mg = db.frames.cgen("MG", goal=lisp_list(Symbol("INROOM"), Symbol("BOX3"), Symbol("R5")))
    ex = db.frames.cgen("EX", parent=mg)
    pcs = db.frames.cgen("PCS", parent=ex)
    assert to_string(mg.props["GOAL"]) == "(INROOM BOX3 R5)"
    assert ex.parent is mg and mg.parts == [ex] and pcs.parent is ex
    pcs.alist[Symbol("RX")] = Symbol("R5")
    assert to_string(pcs.lisp_alist()) == "((?RX . R5))"
    assert pcs.fval("?RX") == "R5" and pcs.fval("=?RX") == "R5" and pcs.fval("RY") is None
    assert str(pcs) == "PCS3" and repr(pcs) == "PCS3"
    pcs.set_parent(mg)
    assert ex.parts == [] and mg.parts == [ex, pcs]


def test_plist_view():
    frames = Frames()
    a, p = frames.cgen("A"), frames.cgen("PCS")
    view = FramePlist(frames, a)
    view[Symbol("ALIST")] = lisp_list(Cons(Symbol("?D"), Symbol("D1")))
    assert a.alist == {"D": "D1"}
    view[Symbol("PARENT")] = p.name
    assert a.parent is p and to_string(FramePlist(frames, p)[Symbol("PARTS")]) == "(A1)"
    view[Symbol("LOGIC")] = Symbol("T")
    assert view.get(Symbol("LOGIC")) == "T" and Symbol("LOGIC") in view
    del view[Symbol("LOGIC")]
    assert view.get(Symbol("LOGIC")) is None
    assert view[Symbol("TYPE")] == "A"
    with pytest.raises(LispRuntimeError):
        view[Symbol("PARENT")] = Symbol("NOT-A-FRAME")


ALISTS = [
    ({}, "NIL"),
    ({Symbol("X"): 1}, "((?X . 1))"),
    ({Symbol("X"): lisp_list(1, 2), Symbol("Y"): None}, "((?X 1 2) (?Y))"),
]


@pytest.mark.parametrize("d,text", ALISTS)
def test_alist_round_trip(d, text):
    assert to_string(dict_to_alist(d)) == text
    assert alist_to_dict(dict_to_alist(d)) == d


def test_bad_alist_and_prefix():
    with pytest.raises(LispRuntimeError):
        alist_to_dict(lisp_list(Symbol("NOT-A-PAIR")))
    with pytest.raises(LispRuntimeError):
        Frames().cgen(3)
