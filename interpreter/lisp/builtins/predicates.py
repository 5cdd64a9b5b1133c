"""Predicates: EQ, EQUAL, NULL, NOT, ATOM, NUMBERP, SYMBOLP, LISTP, STRINGP, ..."""

from typing import Any

from interpreter.lisp.data import EQUAL_CELLS, Cons, Symbol, TooMuchToCompare, equal_shared, equal_within
from interpreter.lisp.builtins.registry import Registry, truth

registry = Registry()
primitive = registry.primitive

_FIXNUM = 2**35  # MACLISP fixnums are 36-bit: EQ compares them by value


def eq(a: Any, b: Any) -> bool:
    """MACLISP EQ: symbols by name, fixnums by value, everything else by identity."""
    if a is b:
        return True
    ta = type(a)
    if ta is Symbol:
        return type(b) is Symbol and str.__eq__(a, b)
    if ta is int:
        return type(b) is int and a == b and -_FIXNUM <= a < _FIXNUM
    return False


# Cells a builtin may walk before the walk is charged to the step limit: the many
# short walks of a planning cost no more than their own call's step.
FREE_CELLS = 64


def equal_checked(a: Any, b: Any, interp: Any = None) -> bool:
    """data.equal for the Lisp's EQUAL, MEMBER, ASSOC, ...: a circular list is an error.

    The same answers as data.equal (same structure, symbols and strings kept
    apart, 1 not EQUAL 1.0), but a loop in the CDRs of `a` is found as soon as
    the walk goes round it (Brent's test), where data.equal finds it only after
    EQUAL_CELLS cells.  With `interp`, a walk past FREE_CELLS cells is charged to its steps.
    """
    try:
        same, used = _equal_checked(a, b)
    except (TooMuchToCompare, RecursionError):  # lists sharing parts: each pair of cells once
        same, used = equal_shared(a, b), EQUAL_CELLS
    if used > FREE_CELLS and interp is not None:
        interp.charge(used)
    return same


def _equal_checked(a: Any, b: Any) -> tuple:
    """equal_checked's walk, within EQUAL_CELLS cells of nested lists: (answer, cells walked)."""
    left = EQUAL_CELLS
    mark = a
    power = 1
    lam = 0
    top = 0
    while True:
        if a is b:
            return True, top + EQUAL_CELLS - left
        ta, tb = type(a), type(b)
        if ta is Cons:
            if tb is not Cons:
                return False, top + EQUAL_CELLS - left
            car = a.car
            if type(car) is Cons:
                left = equal_within(car, b.car, left)
                if left < 0:
                    return False, top + EQUAL_CELLS - ~left
            elif not (car is b.car or (type(car) is type(b.car) and car == b.car)):
                return False, top + EQUAL_CELLS - left
            a, b = a.cdr, b.cdr
            top += 1
            if a is mark and type(a) is Cons:
                from interpreter.lisp.errors import LispRuntimeError

                err = LispRuntimeError("EQUAL of a circular list")
                err.named = False
                raise err
            lam += 1
            if lam == power:
                mark = a
                power <<= 1
                lam = 0
            continue
        if tb is Cons:
            return False, top + EQUAL_CELLS - left
        return ta is tb and a == b, top + EQUAL_CELLS - left


def is_number(x: Any) -> bool:
    """An int or a float (never a bool: those are not Lisp data)."""
    t = type(x)
    return t is int or t is float


# (EQ a b)
@primitive("EQ", nargs=(2, 2))
def eq_(interp, a, b):
    """T if a and b are the same object (symbols by name, fixnums by value)."""
    return truth(eq(a, b))


# (EQUAL a b)
@primitive("EQUAL", nargs=(2, 2))
def equal_(interp, a, b):
    """T if a and b have the same structure."""
    return truth(equal_checked(a, b, interp))


# (NULL x) / (NOT x)
@primitive("NULL", "NOT", nargs=(1, 1))
def null(interp, x):
    """T if x is NIL."""
    return truth(x is None)


# (ATOM x)
@primitive("ATOM", nargs=(1, 1))
def atom(interp, x):
    """T unless x is a cons."""
    return truth(type(x) is not Cons)


# (NUMBERP x)
@primitive("NUMBERP", nargs=(1, 1))
def numberp(interp, x):
    """T for a number."""
    return truth(is_number(x))


# (FIXP x)
@primitive("FIXP", nargs=(1, 1))
def fixp(interp, x):
    """T for an integer."""
    return truth(type(x) is int)


# (FLOATP x)
@primitive("FLOATP", nargs=(1, 1))
def floatp(interp, x):
    """T for a flonum."""
    return truth(type(x) is float)


# (SYMBOLP x)
@primitive("SYMBOLP", nargs=(1, 1))
def symbolp(interp, x):
    """T for a symbol, NIL and T included."""
    return truth(x is None or type(x) is Symbol)


# (LISTP x)
@primitive("LISTP", nargs=(1, 1))
def listp(interp, x):
    """T for NIL or a cons."""
    return truth(x is None or type(x) is Cons)


# (STRINGP x)
@primitive("STRINGP", nargs=(1, 1))
def stringp(interp, x):
    """T for a string."""
    return truth(type(x) is str)


# (BOUNDP symbol)
@primitive("BOUNDP", nargs=(1, 1))
def boundp(interp, x):
    """T if the variable has a value (NIL for anything but a symbol)."""
    if x is not None and type(x) is not Symbol:
        return None
    return truth(interp.boundp(x))


# (FBOUNDP symbol)
@primitive("FBOUNDP", nargs=(1, 1))
def fboundp(interp, x):
    """T if the symbol names a function or special form."""
    return truth(x is not None and isinstance(x, Symbol) and (x in interp.functions or x in interp.specials))
