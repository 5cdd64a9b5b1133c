"""The Lisp data model: symbols, cons cells, NIL and T (each read datum keeps its errors.Pos).

NIL is Python's None (the empty list and false); every other object is true,
0 included.  Symbols are upper-case `str` subclasses compared by name, lists are
chains of `Cons` cells ending in None, numbers are `int` / `float`, strings are
plain `str`.
"""

from typing import Any, Callable, Iterable, Iterator, Optional

from interpreter.lisp.errors import LispRuntimeError, Pos


class Symbol(str):
    """A Lisp symbol; its name is its (upper-case) string.  `pos` is where it was read."""

    # str subclasses cannot take non-empty __slots__, so each occurrence the
    # reader makes carries its position in the instance dict.
    pos: Optional[Pos] = None   # a class default: a symbol made without a position has no dict

    def __new__(cls, name: str, pos: Optional[Pos] = None):
        self = str.__new__(cls, name)
        if pos is not None:
            self.pos = pos
        return self

    def __repr__(self) -> str:
        return f"Symbol({str.__repr__(self)})"

    def __reduce__(self):
        return (Symbol, (str(self),))


def sym(name: str) -> Symbol:
    """Return the symbol with this name, upper-cased."""
    return Symbol(name.upper())


NIL = None
T = Symbol("T")
QUOTE = Symbol("QUOTE")


class Cons:
    """A cons cell.  `pos` is the position of the list's open paren when read.

    Its repr is the Lisp form, given by the printer (interpreter/lisp/printer.py), which
    this module is below."""

    __slots__ = ("car", "cdr", "pos")

    def __init__(self, car: Any, cdr: Any = None, pos: Optional[Pos] = None):
        self.car = car
        self.cdr = cdr
        self.pos = pos

    def __iter__(self) -> Iterator[Any]:
        """Iterate the elements of a proper list (stops at a non-Cons tail)."""
        cell = self
        while type(cell) is Cons:
            yield cell.car
            cell = cell.cdr

    def __eq__(self, other: Any) -> bool:
        return equal(self, other)

    def __hash__(self) -> int:
        # A list of atoms (most hashed lists: facts, conditions) directly; _cons_hash's value.
        items = []
        cell = self
        while type(cell) is Cons:
            x = cell.car
            if type(x) is Cons or len(items) == HASH_CELLS:
                return _cons_hash(self, [HASH_CELLS], 0)
            items.append(x)
            cell = cell.cdr
        return hash(tuple(items))


# A cons's hash reads at most this many cells, this many levels deep: a circular or huge
# list hashes in bounded time (EQUAL lists read the same cells, so they hash alike).
HASH_CELLS = 1_000
HASH_DEPTH = 50


def _cons_hash(cell: Any, budget: list, depth: int) -> int:
    """The hash of a list: of the tuple of its elements' hashes, sublists' by this same function."""
    items = []
    while type(cell) is Cons:
        budget[0] -= 1
        if budget[0] < 0:
            break
        x = cell.car
        items.append((_cons_hash(x, budget, depth + 1) if depth < HASH_DEPTH else 0) if type(x) is Cons else x)
        cell = cell.cdr
    return hash(tuple(items))


def lisp_list(*items: Any) -> Any:
    """Build a proper Lisp list of the arguments."""
    return from_iter(items)


def from_iter(items: Iterable[Any], tail: Any = None) -> Any:
    """Build a Lisp list from a Python iterable, ending in `tail`."""
    result = tail
    for x in reversed(items if type(items) in (list, tuple) else list(items)):
        result = Cons(x, result)
    return result


def to_pylist(lst: Any) -> list:
    """Return the elements of a proper Lisp list as a Python list."""
    return [] if lst is None else list(lst)


def is_list(x: Any) -> bool:
    """True for NIL or a cons (LISTP)."""
    return x is None or type(x) is Cons


def length(lst: Any) -> int:
    """Number of cons cells in a list."""
    n = 0
    while type(lst) is Cons:
        n += 1
        lst = lst.cdr
    return n


# EQUAL compares nested lists by recursion, which takes exponential time on lists that
# share their parts (n rounds of (SETQ A (LIST A A)) make 2^n leaves of 2n cells) and
# never ends on circular ones.  Past this many cells, or past Python's recursion limit,
# one comparison starts again with `equal_shared`, which compares each pair of cells once.
EQUAL_CELLS = 100_000


class TooMuchToCompare(Exception):
    """equal_within used up its cells: start again with equal_shared."""


def equal(a: Any, b: Any) -> bool:
    """Lisp EQUAL: same structure, symbols and strings kept apart."""
    if a is b:
        return True
    ta = type(a)
    if ta is not Cons or type(b) is not Cons:  # at least one atom: no walk
        return ta is type(b) and a == b
    try:
        return equal_within(a, b, EQUAL_CELLS) >= 0
    except (TooMuchToCompare, RecursionError):
        return equal_shared(a, b)


def equal_within(a: Any, b: Any, left: int) -> int:
    """What is left of `left` cells once a and b prove EQUAL, else ~cells left (negative); TooMuchToCompare past 0."""
    # A difference still tells how far the walk went (~left), for the step count of EQUAL.
    while True:
        if a is b:
            return left
        ta = type(a)
        if ta is Cons:
            if type(b) is not Cons:
                return ~left
            left -= 1
            if left < 0:
                raise TooMuchToCompare()
            x, y = a.car, b.car
            if type(x) is Cons:
                left = equal_within(x, y, left)
                if left < 0:
                    return left
            # Same type required: symbol FOO is not string "FOO", 1 is not 1.0.
            elif not (x is y or (type(x) is type(y) and x == y)):
                return ~left
            a, b = a.cdr, b.cdr
            continue
        if type(b) is Cons:
            return ~left
        return left if ta is type(b) and a == b else ~left


class CircularList(Exception):
    """fold_cells met a cell inside its own tree."""


def fold_cells(x: "Cons", leaf: Callable[[Any], Any], combine: Callable[[Any, Any], Any]) -> Any:
    """combine(car, cdr) folded bottom up over the cons tree x, each shared cell once (atoms through leaf).

    Raises CircularList if x loops.  For the walks that must stay linear on lists that
    share their parts: the database's keys of large items, the printer's length bound.
    """
    values: dict = {}  # id(cell) -> its fold, once both its parts are folded
    path = set()  # ids of the cells whose parts are being folded: meeting one again is a loop
    todo = [x]
    while todo:
        cell = todo[-1]
        if id(cell) in values:
            todo.pop()
            continue
        parts = [p for p in (cell.car, cell.cdr) if type(p) is Cons and id(p) not in values]
        if not parts:
            todo.pop()
            path.discard(id(cell))
            car, cdr = ((values[id(p)] if type(p) is Cons else leaf(p)) for p in (cell.car, cell.cdr))
            values[id(cell)] = combine(car, cdr)
            continue
        if id(cell) in path or any(id(p) in path for p in parts):
            raise CircularList()
        path.add(id(cell))
        todo.extend(parts)
    return values[id(x)]


def equal_shared(a: Any, b: Any) -> bool:
    """EQUAL that compares each pair of cells once; a loop in `a` is a LispRuntimeError."""
    done = set()  # (id, id) of pairs of cells proved EQUAL
    path = set()  # ids of the cells of `a` being compared (a cell met again there is a loop)
    todo = [(a, b, False)]
    while todo:
        x, y, leaving = todo.pop()
        if leaving:
            path.discard(id(x))
            done.add((id(x), id(y)))
            continue
        if x is y:
            continue
        tx = type(x)
        if tx is not Cons:
            if type(y) is Cons or tx is not type(y) or not x == y:
                return False
            continue
        if id(x) in path:
            err = LispRuntimeError("EQUAL of a circular list")
            err.named = False  # the evaluator names the form and its position
            raise err
        if type(y) is not Cons:
            return False
        if (id(x), id(y)) in done:
            continue
        path.add(id(x))
        todo.append((x, y, True))
        todo.append((x.cdr, y.cdr, False))
        todo.append((x.car, y.car, False))
    return True
