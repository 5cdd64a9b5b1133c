"""Contexts as lists of context layers (thesis §6.9).

A Layer records items present and items absent.  A Context is a list of layers searched
in order: the first layer that mentions an item decides, so an absent marker in a newer
layer hides the item in an older one.  Layers are indexed by predicate (the car) and by
(predicate, first, second or third argument) when that argument is an atom, so lookups
never scan the database.  Pushing a context shares the older layer objects.
"""

from typing import Any, Iterator, List, Optional

from interpreter.lisp.data import CircularList, Cons, Symbol, equal, fold_cells
from interpreter.lisp.errors import LispRuntimeError
from interpreter.conniver.matcher import NO_ENV, UNBOUND, bare_name, has_vars, instantiate, var_value

# Tags that keep keys apart which Python would confuse: "FOO" vs FOO, 1 vs 1.0.
_STR, _FLOAT, _DOT = object(), object(), object()
ABSENT = object()      # the value of an absent marker in a layer's buckets
NOKEY = object()       # "no usable index key" (a variable, or a list)


# A key is a tuple as large as the item printed as a tree, which for an item that
# shares its parts (n rounds of (SETQ A (LIST A A))) is exponential, and for a circular
# one endless.  Past this many cells, or this deep, item_key checks the item for loops
# and keys it by a _SharedKey instead.  Both are properties of the item as a tree, so
# EQUAL items get the same kind of key.
KEY_CELLS = 100_000
KEY_DEPTH = 1_000


class _TooLarge(Exception):
    """The item passed KEY_CELLS or KEY_DEPTH."""


def item_key(x: Any) -> Any:
    """A hashable key with data.equal semantics for a Lisp datum."""
    t = type(x)
    if t is Cons:
        try:
            return _list_key(x, KEY_CELLS, KEY_DEPTH)[0]
        except _TooLarge:
            return _SharedKey(x)
    if t is Symbol or t is int or x is None:
        return x
    if t is str:
        return (_STR, x)
    if t is float:
        return (_FLOAT, x)
    return x


def _list_key(x: Cons, left: int, depth: int):
    """(item_key of the list x, what is left of `left` cells); _TooLarge once cells or depth run out."""
    if depth < 0:
        raise _TooLarge()
    out = []
    while type(x) is Cons:
        left -= 1
        if left < 0:
            raise _TooLarge()
        y = x.car
        ty = type(y)
        if ty is Symbol or ty is int or y is None:
            out.append(y)
        elif ty is Cons:
            k, left = _list_key(y, left, depth - 1)
            out.append(k)
        else:
            out.append(item_key(y))
        x = x.cdr
    if x is not None:
        out.append((_DOT, item_key(x)))
    return tuple(out), left


class _Other(Exception):
    """ground_key met what it leaves to instantiate and item_key."""


GROUND_KEY_CELLS = 1_000   # larger conditions take the plain way


def ground_key(pattern: Any, bindings: dict) -> Any:
    """item_key(instantiate(pattern, bindings)) when that names no ?X or =?X (has_vars), else None."""
    # One walk, no list built: the observer asks this of every condition of every open
    # plan at each room the robot enters, most of them met before.
    state = [GROUND_KEY_CELLS, False]   # cells left; a variable without a value met
    try:
        k = _ground_key(pattern, bindings, state)
    except _Other:
        c = instantiate(pattern, bindings)
        return None if has_vars(c) else item_key(c)
    return None if state[1] else k


def _ground_value_key(x: Symbol, b: dict, state: list) -> Any:
    """The key of what instantiate puts for the symbol x (?X, =?X or another starting so)."""
    name = bare_name(x)
    if name is False:
        return x
    v = var_value(name, b, NO_ENV)   # instantiate's lookup: it is called here without an env
    if v is UNBOUND or has_vars(v):
        state[1] = True   # the walk goes on: a (!R ...) further on is instantiate's to judge
        return None
    k = item_key(v)
    if type(k) is _SharedKey:
        raise _Other()
    return k


def _ground_key(x: Any, b: dict, state: list) -> Any:
    """ground_key's walk of x; _Other for what it leaves to the plain way."""
    t = type(x)
    if t is Symbol:
        c = x[0] if x else ""   # an index, not a slice: no slice object made
        if c == "?" or c == "=":
            return _ground_value_key(x, b, state)
        if c == "!" and x == "!R":
            raise _Other()
        return x
    if t is not Cons:
        return item_key(x)
    out = []
    while type(x) is Cons:
        state[0] -= 1
        if state[0] < 0:
            raise _Other()
        a = x.car
        ta = type(a)
        # Atoms here, not by a call each: most elements are.
        if ta is Symbol:
            c = a[0] if a else ""
            if c == "?" or c == "=":
                out.append(_ground_value_key(a, b, state))
            elif c == "!" and a == "!R":
                raise _Other()
            else:
                out.append(a)
        elif ta is Cons:
            out.append(_ground_key(a, b, state))
        else:
            out.append(item_key(a))
        x = x.cdr
    if x is not None:
        raise _Other()  # a dotted tail: a list value there would be spliced in
    return tuple(out)


class _SharedKey:
    """The key of a very large or deep item: a hash computed once per cell, data.equal to compare."""

    __slots__ = ("item", "hash")

    def __init__(self, item: Cons) -> None:
        self.item = item
        self.hash = _tree_hash(item)

    def __hash__(self) -> int:
        return self.hash

    def __eq__(self, other: Any) -> bool:
        return type(other) is _SharedKey and other.hash == self.hash and equal(self.item, other.item)


def _tree_hash(x: Cons) -> int:
    """A hash of `x` as a tree, computed once per cell; a LispRuntimeError if `x` loops."""
    try:
        return fold_cells(x, item_key, lambda car, cdr: hash((car, cdr)))
    except CircularList:
        err = LispRuntimeError("a circular list cannot be a database item")
        err.named = False  # the evaluator names the form and its position
        raise err from None


def atom_key(x: Any) -> Any:
    """Index key of an atom in predicate / first-argument position, or NOKEY for a list."""
    return NOKEY if type(x) is Cons else item_key(x)


def index_keys(item: Any):
    """(predicate, first-, second- and third-argument keys) of an item, NOKEY where not indexable."""
    if type(item) is not Cons:
        return NOKEY, NOKEY, NOKEY, NOKEY
    keys = [atom_key(item.car), NOKEY, NOKEY, NOKEY]
    cell = item.cdr
    for i in (1, 2, 3):
        if type(cell) is not Cons:
            break
        keys[i] = atom_key(cell.car)
        cell = cell.cdr
    return keys


def _put(index: dict, versions: dict, bucket: Any, key: Any, value: Any) -> None:
    """Mark `key` as `value` in the bucket `bucket` of `index` (made if new), and count the change."""
    b = index.get(bucket)
    if b is None:
        b = index[bucket] = {}
    b[key] = value
    versions[bucket] = versions.get(bucket, 0) + 1


class Layer:
    """One context layer: items marked present or absent, indexed for lookup."""

    __slots__ = ("entries", "by_pred", "by_arg", "by_arg2", "by_arg3", "name", "version", "changes")

    def __init__(self, present=(), absent=(), name: Optional[str] = None) -> None:
        self.version = 0           # counts the marks: what was computed from the layer is stale when it moves
        self.entries: dict = {}    # key -> item, or ABSENT
        self.by_pred: dict = {}    # pred key -> {key: item or ABSENT}
        self.by_arg: dict = {}     # (pred key, arg key) -> {key: item or ABSENT}
        # (pred key, second arg key) -> {key: item or ABSENT}: for patterns whose first
        # argument is a variable, as (CONNECTS ?D R4 ?R) is in the thesis's programs.
        self.by_arg2: dict = {}
        # (pred key, third arg key) -> {key: item or ABSENT}: for patterns whose first two
        # arguments are variables, as the robot's (CONNECTS ?DX ?RY =?RX) into a room.
        self.by_arg3: dict = {}
        # the marks made in each bucket, per index (by_pred, by_arg, by_arg2, by_arg3): what
        # was read from a bucket still holds while its count stays (restrictions.py keeps tests by it)
        self.changes = ({}, {}, {}, {})
        self.name = name
        for item in present:
            self.add(item)
        for item in absent:
            self.remove(item)

    def _mark(self, item: Any, value: Any, key: Any = NOKEY) -> None:
        if key is NOKEY:
            key = item_key(item)
        self.version += 1
        self.entries[key] = value
        pred, a1, a2, a3 = index_keys(item)
        if pred is not NOKEY:
            changes = self.changes
            _put(self.by_pred, changes[0], pred, key, value)
            if a1 is not NOKEY:
                _put(self.by_arg, changes[1], (pred, a1), key, value)
            if a2 is not NOKEY:
                _put(self.by_arg2, changes[2], (pred, a2), key, value)
            if a3 is not NOKEY:
                _put(self.by_arg3, changes[3], (pred, a3), key, value)

    def add(self, item: Any) -> None:
        """Mark `item` present in this layer."""
        self._mark(item, item)

    def remove(self, item: Any) -> None:
        """Mark `item` absent in this layer (hides it in older layers)."""
        # The absent marker remembers the item itself so REMOVE's IF-REMOVED has data.
        self._mark(item, ABSENT)

    def copy(self) -> "Layer":
        """A layer with the same marks as this one, indexed and ordered alike, that changes apart from it."""
        new = Layer.__new__(Layer)
        new.version, new.name = self.version, self.name
        new.entries = dict(self.entries)
        new.by_pred, new.by_arg, new.by_arg2, new.by_arg3 = (
            {k: dict(b) for k, b in index.items()}
            for index in (self.by_pred, self.by_arg, self.by_arg2, self.by_arg3))
        new.changes = tuple(dict(c) for c in self.changes)
        return new

    def bucket_marks(self, index: int, bucket: Any) -> int:
        """How many marks bucket `bucket` of index `index` (0 predicate, 1-3 first to third argument; 4 all) has had."""
        return self.version if index == 4 else self.changes[index].get(bucket, 0)

    def mentions(self, item: Any) -> bool:
        """True if this layer says anything (present or absent) about `item`."""
        return item_key(item) in self.entries

    def present(self):
        """The items marked present here."""
        return [v for v in self.entries.values() if v is not ABSENT]

    def absent_keys(self):
        """Keys of the items marked absent here."""
        return [k for k, v in self.entries.items() if v is ABSENT]

    def __len__(self) -> int:
        return len(self.entries)

    def lisp_repr(self) -> tuple:
        """How the printer shows it: #<LAYER +present -absent>."""
        n = sum(1 for v in self.entries.values() if v is not ABSENT)
        return ("LAYER", f"{self.name + ' ' if self.name else ''}+{n} -{len(self.entries) - n}")

    def __repr__(self) -> str:
        return "#<%s %s>" % self.lisp_repr()


class Context:
    """A list of layers, newest first.  Optionally named (INITIAL, PRESENT, ...)."""

    __slots__ = ("layers", "name")

    lisp_kind = "CONTEXT"

    def __init__(self, layers: Optional[List[Layer]] = None, name: Optional[str] = None) -> None:
        self.layers: List[Layer] = list(layers) if layers is not None else [Layer()]
        self.name = name

    def push(self, layer: Optional[Layer] = None) -> "Context":
        """A new context: one new layer in front of this context's (shared) layers."""
        return Context([layer if layer is not None else Layer()] + self.layers)

    def pop(self) -> "Context":
        """A new context without the front layer (sharing the rest)."""
        return Context(self.layers[1:])

    def insert_layer(self, i: int, layer: Optional[Layer] = None) -> Layer:
        """Insert a layer at position `i` (0 = front) of this context; return it."""
        if layer is None:
            layer = Layer()
        self.layers.insert(i, layer)
        return layer

    def top(self) -> Layer:
        """The front layer (made if the context has none)."""
        if not self.layers:
            self.layers.append(Layer())
        return self.layers[0]

    def add(self, item: Any) -> None:
        """Mark `item` present in the front layer (no IF-ADDED methods; see Database.add)."""
        self.top().add(item)

    def remove(self, item: Any) -> None:
        """Mark `item` absent in the front layer (no IF-REMOVED methods)."""
        self.top().remove(item)

    def contains(self, item: Any) -> bool:
        """True when `item` is visible (present) in this context."""
        return self.contains_key(item_key(item))

    def contains_key(self, key: Any) -> bool:
        """True when the item with item_key `key` is visible in this context."""
        for layer in self.layers:
            v = layer.entries.get(key, NOKEY)
            if v is not NOKEY:
                return v is not ABSENT
        return False

    __contains__ = contains

    def stamp(self) -> tuple:
        """What the context's contents are now: equal stamps, unchanged contents (its layers and their versions)."""
        return tuple([(layer, layer.version) for layer in self.layers])

    def candidates(self, pred: Any = NOKEY, a1: Any = NOKEY) -> Iterator[Any]:
        """Visible items with predicate key `pred` and first-argument key `a1` (NOKEY = any)."""
        layers = self.layers
        if len(layers) == 1:
            bucket = _bucket(layers[0], pred, a1)
            if bucket:
                for v in bucket.values():
                    if v is not ABSENT:
                        yield v
            return
        seen = set()
        for layer in layers:
            bucket = _bucket(layer, pred, a1)
            if not bucket:
                continue
            for k, v in bucket.items():
                if k in seen:
                    continue
                seen.add(k)
                if v is not ABSENT:
                    yield v

    def facts(self) -> Iterator[Any]:
        """Every visible item, newest layer first."""
        return self.candidates()

    def lisp_repr(self) -> tuple:
        """How the printer shows it: #<CONTEXT INITIAL>, or #<CONTEXT n-LAYERS> unnamed."""
        return ("CONTEXT", self.name if self.name else f"{len(self.layers)}-LAYERS")

    def __repr__(self) -> str:
        return "#<%s %s>" % self.lisp_repr()


def _bucket(layer: Layer, pred: Any, a1: Any) -> Optional[dict]:
    if pred is NOKEY:
        return layer.entries
    if a1 is NOKEY:
        return layer.by_pred.get(pred)
    return layer.by_arg.get((pred, a1))
