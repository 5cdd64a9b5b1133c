"""Planning-environment frames (thesis §6.6): MG, PC, LINK, SC, EXECUTE, PCS, A ...

Every frame is named by CGEN from one shared counter (MG1, EX4, PCS5, ...).  A trial
(`with frames.fork() as trial:`) takes its names from a copy of the counter; its frames
are dropped at its end, and the names after it are those the counter would have given
without it, unless it was kept (`trial.keep()`).  In Lisp a
frame is its name symbol; GET / PUTPROP / FVAL on that symbol reach the frame.  A few
properties are views of the frame's own fields: ALIST (the binding alist as
((?X . value) ...)), TYPE, PARENT (a name) and PARTS (a list of names).
"""

from collections.abc import MutableMapping
from contextlib import contextmanager
from typing import Any, Dict, Iterator, List, Optional

from interpreter.lisp.builtins.lists import _elements
from interpreter.lisp.data import Cons, Symbol, from_iter
from interpreter.lisp.printer import show as to_str
from interpreter.lisp.errors import LispRuntimeError

ALIST, TYPE, PARENT, PARTS = Symbol("ALIST"), Symbol("TYPE"), Symbol("PARENT"), Symbol("PARTS")


def bare(var: Any) -> Symbol:
    """X for ?X, =?X or X."""
    s = str(var)
    if s.startswith("=?"):
        s = s[2:]
    elif s.startswith("?"):
        s = s[1:]
    return Symbol(s)


def alist_to_dict(alist: Any) -> dict:
    """((?X . v) ...) -> {X: v}; entries that are not pairs are an error."""
    out: dict = {}
    for pair in _elements("ALIST", alist):
        if type(pair) is not Cons or type(pair.car) is not Symbol:
            raise LispRuntimeError(f"bad alist entry {to_str(pair)}: want (?VAR . value)",
                                   getattr(alist, "pos", None))
        out.setdefault(bare(pair.car), pair.cdr)
    return out


def dict_to_alist(d: dict) -> Any:
    """{X: v} -> ((?X . v) ...), the Lisp view of a binding dict."""
    return from_iter(Cons(Symbol("?" + str(k)), v) for k, v in d.items())


class Frame:
    """A named frame: type, properties, binding alist, parent and parts."""

    __slots__ = ("name", "type", "props", "alist", "parent", "parts")

    lisp_kind = "FRAME"

    def __init__(self, name: Symbol, ftype: Symbol) -> None:
        self.name = name
        self.type = ftype
        self.props: Dict[Symbol, Any] = {}
        self.alist: Dict[Symbol, Any] = {}     # bare variable name -> value
        self.parent: Optional["Frame"] = None
        self.parts: List["Frame"] = []

    def lisp_alist(self) -> Any:
        """The binding alist as a Lisp list ((?X . value) ...)."""
        return dict_to_alist(self.alist)

    def fval(self, var: Any) -> Any:
        """Value of ?X (or X) in this frame's alist, NIL if unbound."""
        return self.alist.get(bare(var))

    def set_parent(self, parent: Optional["Frame"]) -> None:
        """Link this frame under `parent` (unlinking it from any old parent)."""
        if self.parent is not None and self in self.parent.parts:
            self.parent.parts.remove(self)
        self.parent = parent
        if parent is not None:
            parent.parts.append(self)

    def lisp_repr(self) -> tuple:
        """How the printer shows a Frame object (Lisp code normally holds its name symbol)."""
        return ("FRAME", str.__str__(self.name))

    def __str__(self) -> str:
        return str.__str__(self.name)

    __repr__ = __str__


class Trial:
    """A fork of the CGEN counter: the names a trial takes, and the frames it made."""

    __slots__ = ("counter", "made", "kept")

    def __init__(self, counter: int) -> None:
        self.counter = counter            # the copy the trial's names come from
        self.made: List[Frame] = []
        self.kept = False

    def keep(self) -> None:
        """Keep the trial's frames, and its names taken, when it ends."""
        self.kept = True


class Frames:
    """The frames of one interpreter, with the one shared CGEN counter."""

    def __init__(self) -> None:
        self.counter = 0
        self.table: Dict[str, Frame] = {}
        self.trial: Optional[Trial] = None   # the innermost open fork, if any
        self.types: Dict[str, Symbol] = {}   # CGEN's prefix -> the frames' TYPE symbol, made once

    def cgen(self, prefix: Any, parent: Optional[Frame] = None, **props: Any) -> Frame:
        """Make a frame named prefix+N from the shared counter (MG1, EX2, PCS3, ...), or from a trial's copy."""
        if type(prefix) is not Symbol and not isinstance(prefix, str):
            raise LispRuntimeError(f"CGEN wants a symbol prefix, got {to_str(prefix)}")
        trial = self.trial
        if trial is None:
            self.counter += 1
            n = self.counter
        else:
            trial.counter += 1
            n = trial.counter
        ftype = self.types.get(prefix)
        if ftype is None:
            ftype = self.types[prefix] = Symbol(str(prefix).upper())
        name = Symbol(f"{ftype}{n}")
        frame = Frame(name, ftype)
        for k, v in props.items():
            frame.props[Symbol(k.upper())] = v
        if parent is not None:
            frame.set_parent(parent)
        # A trial's frame is in the table while the trial runs: its own code looks it up.
        self.table[name] = frame
        if trial is not None:
            trial.made.append(frame)
        return frame

    @contextmanager
    def fork(self) -> Iterator[Trial]:
        """A trial: within, CGEN names from a copy of the counter; after, its frames dropped unless kept."""
        outer = self.trial
        trial = self.trial = Trial(self.counter if outer is None else outer.counter)
        try:
            yield trial
        finally:
            self.trial = outer
            if trial.kept:
                if outer is None:
                    self.counter = trial.counter
                else:
                    outer.counter = trial.counter
                    outer.made.extend(trial.made)
            else:
                self._drop(trial.made)

    def _drop(self, made: List[Frame]) -> None:
        """Take a trial's frames out of the name table and out of the frames they are parts of."""
        for frame in made:
            if self.table.get(frame.name) is frame:
                del self.table[frame.name]
            frame.set_parent(None)
            for part in list(frame.parts):
                part.set_parent(None)

    def __getitem__(self, name: Any) -> Frame:
        return self.table[name if isinstance(name, str) else name.name]

    def get(self, name: Any) -> Optional[Frame]:
        """The frame named `name` (a symbol or Frame), or None."""
        if isinstance(name, Frame):
            return name
        return self.table.get(name) if isinstance(name, str) else None

    def __contains__(self, name: Any) -> bool:
        return isinstance(name, str) and name in self.table

    def __iter__(self) -> Iterator[Frame]:
        return iter(self.table.values())

    def __len__(self) -> int:
        return len(self.table)

    def reset(self) -> None:
        """Forget every frame and restart the counter at 1."""
        self.counter = 0
        self.table.clear()

    # -- the Lisp property view of a frame (plist provider)

    def getprop(self, frame: Frame, prop: Any) -> Any:
        """GET on a frame's name: ALIST / TYPE / PARENT / PARTS are views, others are props."""
        if prop == ALIST:
            return frame.lisp_alist()
        if prop == TYPE:
            return frame.type
        if prop == PARENT:
            return frame.parent.name if frame.parent is not None else None
        if prop == PARTS:
            return from_iter(p.name for p in frame.parts)
        return frame.props.get(prop)

    def putprop(self, frame: Frame, value: Any, prop: Any) -> Any:
        """PUTPROP on a frame's name; returns `value`."""
        if prop == ALIST:
            frame.alist = alist_to_dict(value)
        elif prop == TYPE:
            frame.type = value
        elif prop == PARENT:
            parent = self.get(value) if value is not None else None
            if value is not None and parent is None:
                raise LispRuntimeError(f"PARENT of {frame.name} must be a frame, got {to_str(value)}")
            if parent is not None:
                _refuse_loop(parent, frame)
            frame.set_parent(parent)
        elif prop == PARTS:
            names = _elements("PARTS", value)
            for name in names:
                if self.get(name) is None:
                    raise LispRuntimeError(f"PARTS of {frame.name}: {to_str(name)} is not a frame")
                _refuse_loop(frame, self.get(name))
            for p in list(frame.parts):
                p.set_parent(None)
            for name in names:
                self.get(name).set_parent(frame)
        else:
            # The host passes Python strings; Lisp's own property names are kept as they are.
            frame.props[Symbol(prop) if type(prop) is str else prop] = value
        return value

    def remprop(self, frame: Frame, prop: Any) -> Any:
        """REMPROP on a frame's name; returns the old value."""
        old = self.getprop(frame, prop)
        if prop == ALIST:
            frame.alist = {}
        elif prop == PARENT:
            frame.set_parent(None)
        else:
            frame.props.pop(prop, None)
        return old


def _refuse_loop(parent: Frame, part: Frame) -> None:
    """An error if making `part` a part of `parent` would make a frame its own ancestor."""
    up: Optional[Frame] = parent
    while up is not None:
        if up is part:
            raise LispRuntimeError(f"{part.name} cannot be a part of {parent.name}: "
                                   f"it would be its own ancestor")
        up = up.parent


class FramePlist(MutableMapping):
    """A frame's property list as the evaluator's plist-provider hook wants it (a mapping)."""

    VIEWS = (ALIST, TYPE, PARENT, PARTS)

    def __init__(self, frames: Frames, frame: Frame) -> None:
        self.frames = frames
        self.frame = frame

    def __getitem__(self, prop: Any) -> Any:
        if prop not in self.VIEWS and prop not in self.frame.props:
            raise KeyError(prop)
        return self.frames.getprop(self.frame, prop)

    def get(self, prop: Any, default: Any = None) -> Any:
        return self.frames.getprop(self.frame, prop) if prop in self or default is None else default

    def __setitem__(self, prop: Any, value: Any) -> None:
        self.frames.putprop(self.frame, value, prop)

    def __delitem__(self, prop: Any) -> None:
        self.frames.remprop(self.frame, prop)

    def __contains__(self, prop: Any) -> bool:
        return prop in self.VIEWS or prop in self.frame.props

    def __iter__(self) -> Iterator[Any]:
        yield from self.VIEWS
        yield from self.frame.props

    def __len__(self) -> int:
        return len(self.VIEWS) + len(self.frame.props)
