"""List primitives: CAR, CDR and the C[AD]{2,4}R family, CONS, LIST, APPEND, MEMQ, ASSQ, ..."""

from itertools import product
from typing import Any, Iterator

from interpreter.lisp.data import Cons, from_iter
from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.builtins.predicates import FREE_CELLS, eq, equal_checked
from interpreter.lisp.builtins.registry import Registry, truth

registry = Registry()
primitive = registry.primitive


def _show(x: Any) -> str:
    """Printed form for messages."""
    from interpreter.lisp.printer import show

    return show(x)


def _not_list(name: str, x: Any) -> LispRuntimeError:
    """The error for taking CAR / CDR of something that is not a list."""
    err = LispRuntimeError(f"{name} of a non-list {_show(x)}")
    err.named = False
    return err


def _fail(message: str) -> LispRuntimeError:
    """A run-time error whose form the evaluator names."""
    err = LispRuntimeError(message)
    err.named = False
    return err


def require_list(name: str, x: Any) -> Any:
    """Raise unless x is NIL or a cons."""
    if x is not None and type(x) is not Cons:
        raise _fail(f"{name} needs a list, not {_show(x)}")
    return x


def circular(name: str) -> LispRuntimeError:
    """The error for a list whose CDRs loop back on themselves."""
    return _fail(f"{name} of a circular list")


def cells(name: str, lst: Any) -> Iterator[Cons]:
    """The cons cells of a list's CDR chain, in order; a circular list is an error.

    Brent's cycle test: a mark is left at cells 1, 2, 4, 8, ... and the walk
    fails when it comes back to the mark, so a loop is found within about twice
    its length and a proper list costs one comparison a cell.
    """
    cell = lst
    mark = lst
    power = 1
    lam = 0
    while type(cell) is Cons:
        yield cell
        cell = cell.cdr
        if cell is mark:
            raise circular(name)
        lam += 1
        if lam == power:
            mark = cell
            power <<= 1
            lam = 0


def charge_walk(interp: Any, n: int) -> None:
    """Count a walk of `n` cells toward the step limit (a short one rides on its call's step)."""
    if n > FREE_CELLS:
        interp.charge(n)


def require_int(name: str, x: Any) -> int:
    """Raise unless x is an integer."""
    if type(x) is not int:
        raise _fail(f"{name} needs an integer, not {_show(x)}")
    return x


# (CAR list)
@primitive("CAR", nargs=(1, 1))
def car(interp, x):
    """The first element of a list (CAR of NIL is NIL)."""
    if type(x) is Cons:
        return x.car
    if x is None:
        return None
    raise _not_list("CAR", x)


# (CDR list)
@primitive("CDR", nargs=(1, 1))
def cdr(interp, x):
    """The rest of a list (CDR of NIL is NIL)."""
    if type(x) is Cons:
        return x.cdr
    if x is None:
        return None
    raise _not_list("CDR", x)


def _make_cxr(path: str):
    """The function for C{path}R: apply the letters right to left."""
    name = f"C{path}R"
    ops = tuple(reversed(path))

    def cxr(interp, x):
        for op in ops:
            if type(x) is Cons:
                x = x.car if op == "A" else x.cdr
            elif x is not None:
                raise _not_list(f"{name} (C{op}R)", x)
        return x

    cxr.__doc__ = f"({name} x): the C{'R of C'.join(path)}R of x."
    return name, cxr


# (CAAR x) ... (CDDDDR x)
for _n in (2, 3, 4):
    for _letters in product("AD", repeat=_n):
        _name, _fn = _make_cxr("".join(_letters))
        primitive(_name, nargs=(1, 1))(_fn)


# (CONS a b)
@primitive("CONS", nargs=(2, 2))
def cons(interp, a, b):
    """A new cons cell."""
    return Cons(a, b)


# (LIST x ...)
@primitive("LIST", nargs=(0, None))
def list_(interp, *xs):
    """A new list of the arguments."""
    return from_iter(xs)


# (LIST* x ... tail)
@primitive("LIST*", nargs=(1, None))
def list_star(interp, *xs):
    """A list of all but the last argument, ending in the last."""
    return from_iter(xs[:-1], xs[-1])


def _elements(name: str, lst: Any) -> list:
    """The elements of a proper list, or an error naming the function (a circular list too)."""
    out = []
    cell = lst
    mark = lst
    power = 1
    lam = 0
    while type(cell) is Cons:
        out.append(cell.car)
        cell = cell.cdr
        if cell is mark:
            raise circular(name)
        lam += 1
        if lam == power:
            mark = cell
            power <<= 1
            lam = 0
    if cell is not None:
        raise _fail(f"{name} needs a list, not {_show(lst)}")
    return out


# (APPEND list ...)
@primitive("APPEND", nargs=(0, None))
def append(interp, *lists):
    """A list of the elements of all the lists (the last is shared, not copied)."""
    if not lists:
        return None
    result = lists[-1]
    for lst in reversed(lists[:-1]):
        elements = _elements("APPEND", lst)
        interp.charge(len(elements))  # copying is work: doubling a list 40 times must stop
        result = from_iter(elements, result)
    return result


# (NCONC list ...)
@primitive("NCONC", nargs=(0, None))
def nconc(interp, *lists):
    """Join the lists destructively, each last cell pointing to the next list.

    Each list but the last is walked to its end before anything changes, and
    the last is not walked at all, so (NCONC X X) makes X circular, as in MACLISP.
    """
    interp.mutations += 1
    result = None
    last = None
    final = len(lists) - 1
    for i, lst in enumerate(lists):
        if lst is None:
            continue
        if type(lst) is not Cons:
            if last is None:
                return lst if i == final else None
            interp.note_write(last)
            last.cdr = lst
            continue
        end = None
        if i < final:
            n = 0
            for n, end in enumerate(cells("NCONC", lst), 1):
                pass
            charge_walk(interp, n)
        if last is None:
            result = lst
        else:
            interp.note_write(last)
            last.cdr = lst
        last = end
    return result


# (REVERSE list)
@primitive("REVERSE", nargs=(1, 1))
def reverse(interp, lst):
    """A new list of the elements in reverse order."""
    result = None
    elements = _elements("REVERSE", lst)
    interp.charge(len(elements))
    for x in elements:
        result = Cons(x, result)
    return result


# (NREVERSE list)
@primitive("NREVERSE", nargs=(1, 1))
def nreverse(interp, lst):
    """REVERSE (not destructive here; the result is the same)."""
    return reverse(interp, lst)


# (LENGTH list)
@primitive("LENGTH", nargs=(1, 1))
def length(interp, lst):
    """The number of elements."""
    n = len(_elements("LENGTH", lst))
    charge_walk(interp, n)
    return n


# (NTH n list)
@primitive("NTH", nargs=(2, 2))
def nth(interp, n, lst):
    """Element n (from 0) of the list, NIL past the end."""
    cell = nthcdr(interp, n, lst)
    return cell.car if type(cell) is Cons else None


# (NTHCDR n list)
@primitive("NTHCDR", nargs=(2, 2))
def nthcdr(interp, n, lst):
    """The list after n CDRs."""
    require_int("NTHCDR", n)
    if n < 0:
        raise _fail(f"NTHCDR needs a non-negative count, not {n}")
    for i in range(n):
        if type(lst) is Cons:
            lst = lst.cdr
        elif lst is None:
            break
        else:
            raise _not_list("CDR", lst)
        if not i & 0xFFFF and i:  # a count of 10**18 on a circular list must stop too
            interp.charge(0x10000)
    else:
        i = n
    charge_walk(interp, i & 0xFFFF)
    return lst


# (LAST list)
@primitive("LAST", nargs=(1, 1))
def last(interp, lst):
    """The last cons of the list (NIL for NIL)."""
    require_list("LAST", lst)
    n = 0
    for n, lst in enumerate(cells("LAST", lst), 1):
        pass
    charge_walk(interp, n)
    return lst


def _member(interp: Any, x: Any, lst: Any, same, name: str = "MEMBER") -> Any:
    """The tail of lst starting with an element `same` as x, else NIL."""
    n = 0
    for n, cell in enumerate(cells(name, lst), 1):
        if same(x, cell.car):
            charge_walk(interp, n)
            return cell
    charge_walk(interp, n)
    return None


# (MEMQ x list)
@primitive("MEMQ", nargs=(2, 2))
def memq(interp, x, lst):
    """The tail of the list whose CAR is EQ to x."""
    return _member(interp, x, require_list("MEMQ", lst), eq, "MEMQ")


# (MEMBER x list)
@primitive("MEMBER", nargs=(2, 2))
def member(interp, x, lst):
    """The tail of the list whose CAR is EQUAL to x."""
    return _member(interp, x, require_list("MEMBER", lst), lambda a, b: equal_checked(a, b, interp), "MEMBER")


def _assoc(interp: Any, x: Any, alist: Any, same, name: str = "ASSOC") -> Any:
    """The first pair of alist whose CAR is `same` as x (non-pairs are skipped)."""
    n = 0
    for n, cell in enumerate(cells(name, alist), 1):
        pair = cell.car
        if type(pair) is Cons and same(x, pair.car):
            charge_walk(interp, n)
            return pair
    charge_walk(interp, n)
    return None


# (ASSQ key alist)
@primitive("ASSQ", nargs=(2, 2))
def assq(interp, x, alist):
    """The pair of the alist whose key is EQ to x."""
    return _assoc(interp, x, require_list("ASSQ", alist), eq, "ASSQ")


# (ASSOC key alist)
@primitive("ASSOC", nargs=(2, 2))
def assoc(interp, x, alist):
    """The pair of the alist whose key is EQUAL to x."""
    return _assoc(interp, x, require_list("ASSOC", alist), lambda a, b: equal_checked(a, b, interp), "ASSOC")


def _delete(interp: Any, name: str, x: Any, lst: Any, count: Any, same) -> Any:
    """Destructively remove elements `same` as x (at most `count` of them)."""
    require_list(name, lst)
    if count is not None:
        require_int(name, count)
    left = -1 if count is None else count
    kept = []
    rest = None
    cell = None
    for cell in cells(name, lst):  # find the cells to keep first: a loop is found before any change
        if left == 0:
            rest = cell
            break
        if same(x, cell.car):
            left -= 1
        else:
            kept.append(cell)
    else:
        charge_walk(interp, len(kept))
        rest = cell.cdr if cell is not None else lst  # the list's own end: NIL or a dotted tail
    # Relink the kept cells (the same cells, as a destructive delete keeps them).
    result = rest
    for cell in reversed(kept):
        interp.note_write(cell)
        cell.cdr = result
        result = cell
    return result


# (DELQ x list [count])
@primitive("DELQ", nargs=(2, 3))
def delq(interp, x, lst, count=None):
    """The list without the elements EQ to x (destructive)."""
    interp.mutations += 1
    return _delete(interp, "DELQ", x, lst, count, eq)


# (DELETE x list [count])
@primitive("DELETE", nargs=(2, 3))
def delete(interp, x, lst, count=None):
    """The list without the elements EQUAL to x (destructive)."""
    interp.mutations += 1
    return _delete(interp, "DELETE", x, lst, count, lambda a, b: equal_checked(a, b, interp))


# (SUBST new old tree)
@primitive("SUBST", nargs=(3, 3))
def subst(interp, new, old, tree):
    """A copy of tree with every subtree EQUAL to old replaced by new ((SUBST NIL NIL x) copies x)."""

    def walk(x):
        """x with the replacements made (recursive on CARs, a loop along CDRs)."""
        if equal_checked(x, old, interp):
            return new
        if type(x) is not Cons:
            return x
        head = tail = None
        for cell in cells("SUBST", x):
            if head is not None and equal_checked(cell, old, interp):
                tail.cdr = new
                return head
            piece = Cons(walk(cell.car))
            if head is None:
                head = piece
            else:
                tail.cdr = piece
            tail = piece
            interp.charge(1)
        tail.cdr = walk(cell.cdr)  # the end: NIL or a dotted tail, replaced too if EQUAL to old
        return head

    return walk(tree)


# (RPLACA cons value)
@primitive("RPLACA", nargs=(2, 2))
def rplaca(interp, c, value):
    """Replace the CAR of a cons; return the cons."""
    if type(c) is not Cons:
        raise _fail(f"RPLACA of a non-cons {_show(c)}")
    interp.note_write(c)
    c.car = value
    interp.mutations += 1
    return c


# (RPLACD cons value)
@primitive("RPLACD", nargs=(2, 2))
def rplacd(interp, c, value):
    """Replace the CDR of a cons; return the cons."""
    if type(c) is not Cons:
        raise _fail(f"RPLACD of a non-cons {_show(c)}")
    interp.note_write(c)
    c.cdr = value
    interp.mutations += 1
    return c


# (COPY tree)
@primitive("COPY", nargs=(1, 1))
def copy(interp, x):
    """A copy of the list structure (atoms are shared)."""
    if type(x) is not Cons:
        return x
    head = tail = None
    for cell in cells("COPY", x):
        piece = Cons(copy(interp, cell.car))
        if head is None:
            head = piece
        else:
            tail.cdr = piece
        tail = piece
        interp.charge(1)
    tail.cdr = cell.cdr
    return head
