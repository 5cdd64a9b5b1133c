"""The Lisp printer: PRIN1 (`to_string`), PRINC (`to_display`) and `pretty`.

`to_string` prints so that the reader reads the text back EQUAL, in upper case as the
thesis prints: `(STATE D4-11 OPEN)`.  Printing is iterative, so lists nested
thousands deep print, and a list that contains itself prints `#<CIRCULAR>` at the
point where it would loop.

`pretty` lays plans out as the thesis figures do (see tests/golden/figures):
a list that fits on the rest of the line prints flat; otherwise its head (both of
its first two elements when they are atoms, as in `(MG1 PROG`) stays on the first
line and every other element goes on a line of its own, indented one column past
the open paren; the closing parens follow the last element.
"""

from typing import Any, List, Optional

from interpreter.lisp.data import CircularList, Cons, Symbol, fold_cells
from interpreter.lisp.reader import symbol_reads_back

__all__ = ["to_string", "to_display", "pretty", "show", "printed_within", "printed_prefix"]

CIRCULAR = "#<CIRCULAR>"

# ---------------------------------------------------------------------------
# Atoms
# ---------------------------------------------------------------------------


def _escape(text: str, quote: str) -> str:
    """Backslash-escape backslashes and the delimiter `quote` in `text`."""
    return text.replace("\\", "\\\\").replace(quote, "\\" + quote)


def _symbol(x: Symbol, readable: bool) -> str:
    """A symbol's printed name, in |...| when plain text would read differently."""
    name = str.__str__(x)
    if not readable or symbol_reads_back(name):
        return name
    return "|" + _escape(name, "|") + "|"


def _float(x: float) -> str:
    """A float in a form the reader reads back as a float (never as an integer)."""
    if x != x or x in (float("inf"), float("-inf")):
        return f"#<FLOAT {x!r}>"  # no readable syntax for these
    return repr(x)  # the shortest round-trip form: 1.5, 2.0, 1e+16, 1e-05


def _pyobj(x: Any) -> str:
    """A non-Lisp object: its own lisp_repr(), else #<PYOBJ typename>."""
    method = getattr(type(x), "lisp_repr", None)
    if method is not None:
        try:
            text = method(x)
        except Exception:  # a broken lisp_repr must not break printing
            text = None
        if isinstance(text, tuple) and len(text) == 2:
            return f"#<{text[0]} {text[1]}>"
        if isinstance(text, str):
            return text if text.startswith("#<") else f"#<{text}>"
    return f"#<PYOBJ {type(x).__name__}>"


def _atom(x: Any, readable: bool) -> str:
    """The printed form of anything but a cons."""
    if x is None:
        return "NIL"
    if type(x) is Symbol:
        return _symbol(x, readable)
    if type(x) is str:
        return '"' + _escape(x, '"') + '"' if readable else x
    if type(x) is int:
        try:
            return str(x)
        except ValueError:  # past Python's cap on the digits int->str will make
            return "#<BIGNUM>"
    if type(x) is float:
        return _float(x)
    if isinstance(x, Symbol):  # a subclass of Symbol, should one appear
        return _symbol(x, readable)
    return _pyobj(x)


# ---------------------------------------------------------------------------
# Lists, iteratively
# ---------------------------------------------------------------------------


class _TooLong(Exception):
    """Raised inside _write when the output passes its limit (for `pretty`'s fit test)."""


# A text that passes this many characters on its way to a larger limit may be a list
# sharing its parts (2^n leaves from 2n cells): `_write` then counts, once per cell, the
# characters it will take at the least, and stops at once if that passes the limit.
_CHECK_AT = 1 << 16


def _least_length(x: Cons, cap: int) -> int:
    """Characters that printing `x` takes at the least (one a cell), up to `cap`; 0 if `x` loops."""
    try:
        return fold_cells(x, lambda atom: 0, lambda car, cdr: min(cap, 1 + car + cdr))
    except CircularList:
        return 0  # circular: printed with #<CIRCULAR>, so no bound from here


def _write(x: Any, readable: bool, limit: Optional[int] = None) -> str:
    """Print `x` without recursion; raise _TooLong once the text passes `limit` chars."""
    if type(x) is not Cons:
        return _atom(x, readable)
    if limit is None:
        flat = _flat_list(x, readable)
        if flat is not None:
            return flat
    out: List[str] = []
    size = 0
    # `check` is the limit, or first the point at which to count what is left (see _CHECK_AT).
    check = limit if limit is None or limit <= _CHECK_AT else _CHECK_AT
    # Each open list is a frame [current cell, ids of its cells so far]; the ids
    # of all open lists' cells are kept in `open_cells` to catch circularity.
    frames: List[list] = []
    open_cells = set()
    todo: Any = x
    while True:
        # -- print the datum `todo` ----------------------------------------
        if type(todo) is Cons:
            if id(todo) in open_cells:
                piece = CIRCULAR
            else:
                out.append("(")
                size += 1
                if check is not None and size > check:
                    check = _past_check(x, check, limit)
                open_cells.add(id(todo))
                frames.append([todo, [id(todo)]])
                todo = todo.car
                continue
        else:
            piece = _atom(todo, readable)
        out.append(piece)
        size += len(piece)
        # -- move on to the next element of the innermost open list ---------
        while frames:
            if check is not None and size > check:
                check = _past_check(x, check, limit)
            frame = frames[-1]
            nxt = frame[0].cdr
            if type(nxt) is Cons and id(nxt) not in open_cells:
                out.append(" ")
                size += 1
                open_cells.add(id(nxt))
                frame[1].append(id(nxt))
                frame[0] = nxt
                todo = nxt.car
                break
            if nxt is None:
                piece = ")"
            elif type(nxt) is Cons:  # the cdr chain loops back
                piece = " . " + CIRCULAR + ")"
            else:
                piece = " . " + _atom(nxt, readable) + ")"
            out.append(piece)
            size += len(piece)
            open_cells.difference_update(frames.pop()[1])
        else:
            return "".join(out)


# Most printed lists are short lists of atoms (a fact, a goal): _flat_list prints those
# without _write's frames; it gives up past this many cells, so a loop cannot hold it.
_FLAT_CELLS = 32


def _flat_list(x: Cons, readable: bool) -> Optional[str]:
    """The printed form of a proper list of at most _FLAT_CELLS atoms, else None."""
    atoms = []
    cell = x
    while type(cell) is Cons:
        a = cell.car
        if type(a) is Cons or len(atoms) == _FLAT_CELLS:
            return None
        atoms.append(_atom(a, readable))
        cell = cell.cdr
    if cell is not None:
        return None
    return "(" + " ".join(atoms) + ")"


def _past_check(x: Cons, check: int, limit: int) -> int:
    """The text passed `check`: _TooLong at the limit, or if `x` cannot fit in it; else the limit."""
    if check >= limit or _least_length(x, limit + 1) > limit:
        raise _TooLong()
    return limit


def to_string(x: Any) -> str:
    """PRIN1: the readable printed form of `x` (strings quoted, odd symbols in |...|)."""
    return _write(x, True)


def to_display(x: Any) -> str:
    """PRINC: like to_string, but strings without quotes and symbols without escapes."""
    return _write(x, False)


# ---------------------------------------------------------------------------
# Pretty printing
# ---------------------------------------------------------------------------


def _flat_if_fits(x: Any, room: int) -> Optional[str]:
    """The flat printed form of `x` if it is at most `room` characters, else None."""
    if room <= 0:
        return None
    try:
        text = _write(x, True, limit=room)
    except _TooLong:
        return None
    return text if len(text) <= room else None


def pretty(x: Any, width: int = 80, indent: int = 1) -> str:
    """Pretty-print `x` in lines of about `width` columns, the thesis figures' layout."""
    lines: List[List[str]] = [[]]
    # The work stack (no recursion): ("node", datum, column, trailing, newline)
    # prints a datum starting at `column` (on a new line if `newline`) with
    # `trailing` characters (closing parens) still to follow it on its line;
    # ("text", s) appends s to the current line.
    stack: List[tuple] = [("node", x, 0, 0, False)]
    open_cells = set()
    while stack:
        task = stack.pop()
        if task[0] == "text":
            lines[-1].append(task[1])
            continue
        if task[0] == "close":
            open_cells.discard(task[1])
            continue
        _, datum, col, trailing, newline = task
        if newline:
            lines.append([" " * col])
        flat = _flat_if_fits(datum, width - col - trailing)
        if flat is not None or type(datum) is not Cons or id(datum) in open_cells:
            lines[-1].append(flat if flat is not None else _circular_or_flat(datum, open_cells))
            continue
        open_cells.add(id(datum))
        elems, closing = _elements(datum)
        head: List[str] = []
        rest = elems
        if type(rest[0]) is not Cons:
            head.append(to_string(rest[0]))
            rest = rest[1:]
            if rest and type(rest[0]) is not Cons:
                head.append(to_string(rest[0]))
                rest = rest[1:]
        lines[-1].append("(" + " ".join(head))
        # Pushed in reverse: the tasks pop in reading order.
        stack.append(("close", id(datum)))
        stack.append(("text", closing))
        for i in range(len(rest) - 1, -1, -1):
            last = i == len(rest) - 1
            follow = trailing + len(closing) if last else 0
            if not head and i == 0:  # a list as first element starts on the paren's line
                stack.append(("node", rest[0], col + 1, follow, False))
            else:
                stack.append(("node", rest[i], col + indent, follow, True))
    return "\n".join("".join(parts) for parts in lines)


def _elements(x: Cons):
    """The elements of a list as a Python list, and the text that closes it."""
    elems = []
    seen = set()
    while type(x) is Cons and id(x) not in seen:
        seen.add(id(x))
        elems.append(x.car)
        x = x.cdr
    if x is None:
        return elems, ")"
    tail = CIRCULAR if type(x) is Cons else to_string(x)
    return elems, " . " + tail + ")"


def _circular_or_flat(x: Any, open_cells: set) -> str:
    """A datum that cannot be broken: an atom, or a list already being printed."""
    if type(x) is Cons and id(x) in open_cells:
        return CIRCULAR
    return to_string(x)


# ---------------------------------------------------------------------------
# Bounded printing: error messages and values too long to show
# ---------------------------------------------------------------------------


def printed_within(x: Any, limit: Optional[int], readable: bool = True) -> Optional[str]:
    """PRIN1's (or PRINC's) text of `x` if it has at most `limit` characters, else None.

    The printer stops as soon as the text passes the limit, so a list sharing
    structure exponentially (a DAG printed as a tree) costs no more than `limit`.
    """
    if limit is None:
        return _write(x, readable)
    try:
        text = _write(x, readable, limit)
    except _TooLong:
        return None
    return text if len(text) <= limit else None


def printed_prefix(x: Any, limit: int) -> str:
    """The start of to_string(x), at most `limit` characters, printing no further (a loop, a DAG)."""
    out: List[str] = []
    size = 0
    todo: List[tuple] = [("datum", x)]
    while todo and size <= limit:
        kind, v = todo.pop()
        if kind == "datum" and type(v) is Cons:
            piece = "("
            todo.append(("tail", v.cdr))
            todo.append(("datum", v.car))
        elif kind == "datum":
            piece = _atom(v, True)
        elif v is None:
            piece = ")"
        elif type(v) is Cons:
            piece = " "
            todo.append(("tail", v.cdr))
            todo.append(("datum", v.car))
        else:
            piece = " . " + _atom(v, True) + ")"
        out.append(piece)
        size += len(piece)
    return "".join(out)[:limit]


def show(x: Any, limit: int = 70, readable: bool = True) -> str:
    """The printed form of `x` for an error message: at most `limit` characters, `...` where cut.

    Every error message prints its data with this: a list that loops shows
    #<CIRCULAR>, and one that is long or shares its parts costs no more than `limit`.
    `readable` False prints as PRINC does (strings without quotes).
    """
    try:
        text = printed_within(x, limit, readable)
        if text is None:
            text = printed_prefix(x, limit + 1)
    except Exception:  # the message must not fail because the printer did
        text = f"#<{type(x).__name__}>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


# A cons's repr (pytest's failure messages, a debugger) prints at most this many characters.
REPR_CHARS = 80


def _cons_repr(x: Cons) -> str:
    """The Lisp form as PRIN1 prints it, cut to REPR_CHARS characters (a loop prints #<CIRCULAR>)."""
    return show(x, REPR_CHARS)


# Cons is defined below the printer (data.py), so its repr is given to it here.
Cons.__repr__ = _cons_repr
