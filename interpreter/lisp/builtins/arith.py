"""Arithmetic and comparison in MACLISP's names (PLUS, GREATERP, ...) and signs (+, <, 1+, ...)."""

import math
import operator
from typing import Any

from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.builtins.predicates import is_number
from interpreter.lisp.data import T
from interpreter.lisp.builtins.registry import Registry, truth

registry = Registry()
primitive = registry.primitive

# The largest integer arithmetic makes, in bits (about 315,000 decimal digits):
# MACLISP's bignums have no bound, but squaring a number forty times in a loop
# would take all memory long before any step limit stopped it.
MAX_INT_BITS = 1 << 20


def _big(name: str, bits: int) -> LispRuntimeError:
    """The error for a result past MAX_INT_BITS."""
    return _fail(f"{name} result too large (about {bits} bits; the limit is {MAX_INT_BITS})")


def _fail(message: str) -> LispRuntimeError:
    """A run-time error whose form the evaluator names."""
    err = LispRuntimeError(message)
    err.named = False
    return err


def num(name: str, x: Any) -> Any:
    """x if it is a number, else an error naming the function."""
    if type(x) is int or type(x) is float:
        return x
    from interpreter.lisp.printer import show

    raise _fail(f"{name} of a non-number {show(x)}")


def _nums(name: str, xs: tuple) -> tuple:
    """Check every argument is a number."""
    for x in xs:
        if type(x) is not int and type(x) is not float:
            num(name, x)
    return xs


# (PLUS n ...) / (+ n ...)
@primitive("PLUS", "+", nargs=(0, None))
def plus(interp, *xs):
    """The sum (0 for none)."""
    if len(xs) == 2:
        a, b = xs
        if (type(a) is int or type(a) is float) and (type(b) is int or type(b) is float):
            return a + b
    return sum(_nums("PLUS", xs))


# (DIFFERENCE n ...) / (- n ...)
@primitive("DIFFERENCE", "-", nargs=(1, None))
def difference(interp, *xs):
    """The first minus the rest; the negation of a single argument."""
    _nums("DIFFERENCE", xs)
    if len(xs) == 1:
        return -xs[0]
    result = xs[0]
    for x in xs[1:]:
        result -= x
    return result


# (TIMES n ...) / (* n ...)
@primitive("TIMES", "*", nargs=(0, None))
def times(interp, *xs):
    """The product (1 for none)."""
    result = 1
    for x in _nums("TIMES", xs):
        if type(result) is int and type(x) is int and result.bit_length() + x.bit_length() > MAX_INT_BITS + 1:
            raise _big("TIMES", result.bit_length() + x.bit_length())
        result *= x
    return result


def _divide(a: Any, b: Any) -> Any:
    """a / b: integers truncate toward zero (MACLISP fixnum division)."""
    if b == 0:
        raise _fail("division by zero")
    if type(a) is int and type(b) is int:
        q = abs(a) // abs(b)
        return q if (a >= 0) == (b >= 0) else -q
    return a / b


# (QUOTIENT n ...) / (/ n ...)
@primitive("QUOTIENT", "/", nargs=(1, None))
def quotient(interp, *xs):
    """The first divided by the rest (truncating for integers); 1/n for one argument."""
    _nums("QUOTIENT", xs)
    if len(xs) == 1:
        return _divide(1, xs[0])
    result = xs[0]
    for x in xs[1:]:
        result = _divide(result, x)
    return result


# (REMAINDER a b) / (\\ a b)
@primitive("REMAINDER", "\\", nargs=(2, 2))
def remainder(interp, a, b):
    """The remainder of truncating integer division (sign of a)."""
    num("REMAINDER", a), num("REMAINDER", b)
    if b == 0:
        raise _fail("division by zero")
    return math.fmod(a, b) if float in (type(a), type(b)) else a - b * _divide(a, b)


# (ADD1 n) / (1+ n)
@primitive("ADD1", "1+", nargs=(1, 1))
def add1(interp, x):
    """n + 1."""
    return num("ADD1", x) + 1


# (SUB1 n) / (1- n)
@primitive("SUB1", "1-", nargs=(1, 1))
def sub1(interp, x):
    """n - 1."""
    return num("SUB1", x) - 1


def _chain(name: str, xs: tuple, holds) -> Any:
    """T if `holds` is true of every adjacent pair of the numbers."""
    _nums(name, xs)
    if len(xs) == 2:  # the common case, without the generator
        return T if holds(xs[0], xs[1]) else None
    return truth(all(holds(a, b) for a, b in zip(xs, xs[1:])))


# (GREATERP a b ...) / (> a b ...)
@primitive("GREATERP", ">", nargs=(1, None))
def greaterp(interp, *xs):
    """T if the numbers strictly decrease."""
    return _chain("GREATERP", xs, operator.gt)


# (LESSP a b ...) / (< a b ...)
@primitive("LESSP", "<", nargs=(1, None))
def lessp(interp, *xs):
    """T if the numbers strictly increase."""
    return _chain("LESSP", xs, operator.lt)


# (= a b ...)
@primitive("=", nargs=(1, None))
def num_equal(interp, *xs):
    """T if the numbers are all equal."""
    return _chain("=", xs, operator.eq)


# (>= a b ...) / (<= a b ...)
@primitive(">=", nargs=(1, None))
def num_ge(interp, *xs):
    """T if the numbers never increase."""
    return _chain(">=", xs, operator.ge)


@primitive("<=", nargs=(1, None))
def num_le(interp, *xs):
    """T if the numbers never decrease."""
    return _chain("<=", xs, operator.le)


# (ZEROP n)
@primitive("ZEROP", nargs=(1, 1))
def zerop(interp, x):
    """T if n is zero."""
    return truth(num("ZEROP", x) == 0)


# (MINUSP n)
@primitive("MINUSP", nargs=(1, 1))
def minusp(interp, x):
    """T if n is negative."""
    return truth(num("MINUSP", x) < 0)


# (PLUSP n)
@primitive("PLUSP", nargs=(1, 1))
def plusp(interp, x):
    """T if n is positive."""
    return truth(num("PLUSP", x) > 0)


# (ODDP n) / (EVENP n)
@primitive("ODDP", nargs=(1, 1))
def oddp(interp, x):
    """T if the integer is odd."""
    return truth(num("ODDP", x) % 2 == 1)


@primitive("EVENP", nargs=(1, 1))
def evenp(interp, x):
    """T if the integer is even."""
    return truth(num("EVENP", x) % 2 == 0)


# (MAX n ...)
@primitive("MAX", nargs=(1, None))
def max_(interp, *xs):
    """The largest number."""
    return max(_nums("MAX", xs))


# (MIN n ...)
@primitive("MIN", nargs=(1, None))
def min_(interp, *xs):
    """The smallest number."""
    return min(_nums("MIN", xs))


# (ABS n)
@primitive("ABS", nargs=(1, 1))
def abs_(interp, x):
    """The absolute value."""
    return abs(num("ABS", x))


# (MINUS n)
@primitive("MINUS", nargs=(1, 1))
def minus(interp, x):
    """The negation."""
    return -num("MINUS", x)


# (FLOAT n)
@primitive("FLOAT", nargs=(1, 1))
def float_(interp, x):
    """The number as a flonum."""
    try:
        return float(num("FLOAT", x))
    except OverflowError:
        raise _fail("FLOAT of an integer too large for a flonum") from None


# (FIX n)
@primitive("FIX", nargs=(1, 1))
def fix(interp, x):
    """The largest integer not above n."""
    x = num("FIX", x)
    if type(x) is float and not math.isfinite(x):
        raise _fail(f"FIX of {x!r}, which has no integer part")
    return math.floor(x)


# (EXPT base power)
@primitive("EXPT", nargs=(2, 2))
def expt(interp, a, b):
    """base raised to power."""
    num("EXPT", a), num("EXPT", b)
    if a == 0 and b < 0:
        raise _fail("division by zero")
    if type(a) is int and type(b) is int and abs(a) > 1 and b > 0:
        bits = (a.bit_length() - 1) * b
        if bits > MAX_INT_BITS:
            raise _big("EXPT", bits)
    try:
        result = a ** b
    except OverflowError:
        raise _fail("EXPT result too large for a flonum") from None
    except ZeroDivisionError:
        raise _fail("division by zero") from None
    if type(result) is complex:  # a negative flonum to a fractional power
        raise _fail("EXPT of a negative number to a fractional power has no real value")
    return result
