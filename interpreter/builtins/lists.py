"""List primitives: CAR, CDR and the C[AD]{2,4}R family, CONS, LIST, APPEND, MEMQ, ASSQ, ..."""

from itertools import product
from typing import Any

from ..data import Cons, equal, from_iter
from ..errors import LispRuntimeError
from .predicates import eq
from .registry import Registry, truth

registry = Registry()
primitive = registry.primitive


def _show(x: Any) -> str:
    """Printed form for messages."""
    from ..evaluator import show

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
    """The elements of a proper list, or an error naming the function."""
    out = []
    cell = lst
    while type(cell) is Cons:
        out.append(cell.car)
        cell = cell.cdr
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
        result = from_iter(_elements("APPEND", lst), result)
    return result


# (NCONC list ...)
@primitive("NCONC", nargs=(0, None))
def nconc(interp, *lists):
    """Join the lists destructively, each last cell pointing to the next list."""
    result = None
    last = None
    for lst in lists:
        if lst is None:
            continue
        if type(lst) is not Cons:
            if last is None:
                return lst if lst is lists[-1] else None
            last.cdr = lst
            continue
        if last is None:
            result = lst
        else:
            last.cdr = lst
        last = lst
        while type(last.cdr) is Cons:
            last = last.cdr
    return result


# (REVERSE list)
@primitive("REVERSE", nargs=(1, 1))
def reverse(interp, lst):
    """A new list of the elements in reverse order."""
    result = None
    for x in _elements("REVERSE", lst):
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
    return len(_elements("LENGTH", lst))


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
    for _ in range(n):
        if type(lst) is Cons:
            lst = lst.cdr
        elif lst is None:
            return None
        else:
            raise _not_list("CDR", lst)
    return lst


# (LAST list)
@primitive("LAST", nargs=(1, 1))
def last(interp, lst):
    """The last cons of the list (NIL for NIL)."""
    require_list("LAST", lst)
    while type(lst) is Cons and type(lst.cdr) is Cons:
        lst = lst.cdr
    return lst


def _member(x: Any, lst: Any, same) -> Any:
    """The tail of lst starting with an element `same` as x, else NIL."""
    while type(lst) is Cons:
        if same(x, lst.car):
            return lst
        lst = lst.cdr
    return None


# (MEMQ x list)
@primitive("MEMQ", nargs=(2, 2))
def memq(interp, x, lst):
    """The tail of the list whose CAR is EQ to x."""
    return _member(x, require_list("MEMQ", lst), eq)


# (MEMBER x list)
@primitive("MEMBER", nargs=(2, 2))
def member(interp, x, lst):
    """The tail of the list whose CAR is EQUAL to x."""
    return _member(x, require_list("MEMBER", lst), equal)


def _assoc(x: Any, alist: Any, same) -> Any:
    """The first pair of alist whose CAR is `same` as x (non-pairs are skipped)."""
    while type(alist) is Cons:
        pair = alist.car
        if type(pair) is Cons and same(x, pair.car):
            return pair
        alist = alist.cdr
    return None


# (ASSQ key alist)
@primitive("ASSQ", nargs=(2, 2))
def assq(interp, x, alist):
    """The pair of the alist whose key is EQ to x."""
    return _assoc(x, require_list("ASSQ", alist), eq)


# (ASSOC key alist)
@primitive("ASSOC", nargs=(2, 2))
def assoc(interp, x, alist):
    """The pair of the alist whose key is EQUAL to x."""
    return _assoc(x, require_list("ASSOC", alist), equal)


def _delete(name: str, x: Any, lst: Any, count: Any, same) -> Any:
    """Destructively remove elements `same` as x (at most `count` of them)."""
    require_list(name, lst)
    if count is not None:
        require_int(name, count)
    left = -1 if count is None else count
    head = Cons(None, lst)
    prev = head
    while type(prev.cdr) is Cons and left != 0:
        if same(x, prev.cdr.car):
            prev.cdr = prev.cdr.cdr
            left -= 1
        else:
            prev = prev.cdr
    return head.cdr


# (DELQ x list [count])
@primitive("DELQ", nargs=(2, 3))
def delq(interp, x, lst, count=None):
    """The list without the elements EQ to x (destructive)."""
    return _delete("DELQ", x, lst, count, eq)


# (DELETE x list [count])
@primitive("DELETE", nargs=(2, 3))
def delete(interp, x, lst, count=None):
    """The list without the elements EQUAL to x (destructive)."""
    return _delete("DELETE", x, lst, count, equal)


# (SUBST new old tree)
@primitive("SUBST", nargs=(3, 3))
def subst(interp, new, old, tree):
    """A copy of tree with every subtree EQUAL to old replaced by new ((SUBST NIL NIL x) copies x)."""

    def walk(x):
        """x with the replacements made."""
        if equal(x, old):
            return new
        if type(x) is Cons:
            return Cons(walk(x.car), walk(x.cdr))
        return x

    return walk(tree)


# (RPLACA cons value)
@primitive("RPLACA", nargs=(2, 2))
def rplaca(interp, c, value):
    """Replace the CAR of a cons; return the cons."""
    if type(c) is not Cons:
        raise _fail(f"RPLACA of a non-cons {_show(c)}")
    c.car = value
    return c


# (RPLACD cons value)
@primitive("RPLACD", nargs=(2, 2))
def rplacd(interp, c, value):
    """Replace the CDR of a cons; return the cons."""
    if type(c) is not Cons:
        raise _fail(f"RPLACD of a non-cons {_show(c)}")
    c.cdr = value
    return c


# (COPY tree)
@primitive("COPY", nargs=(1, 1))
def copy(interp, x):
    """A copy of the list structure (atoms are shared)."""
    if type(x) is not Cons:
        return x
    head = Cons(copy(interp, x.car))
    tail = head
    x = x.cdr
    while type(x) is Cons:
        tail.cdr = Cons(copy(interp, x.car))
        tail = tail.cdr
        x = x.cdr
    tail.cdr = x
    return head
