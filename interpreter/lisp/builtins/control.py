"""Functions on functions and control: APPLY, FUNCALL, EVAL, MAPCAR / MAPC / MAPCAN, RETURN, ERROR."""

from interpreter.lisp.data import Cons, Symbol, from_iter
from interpreter.lisp.errors import LispRuntimeError, LispThrow
from interpreter.lisp.runtime import ReturnSignal
from interpreter.lisp.builtins.registry import Registry

registry = Registry()
primitive = registry.primitive


def _fail(message: str) -> LispRuntimeError:
    """A run-time error whose form the evaluator names."""
    err = LispRuntimeError(message)
    err.named = False
    return err


def _show(x):
    """Printed form for messages."""
    from interpreter.lisp.printer import show

    return show(x)


# (APPLY fn args)
@primitive("APPLY", nargs=(2, 2))
def apply_(interp, fn, args):
    """Call fn with the elements of the list args."""
    if args is not None and type(args) is not Cons:
        raise _fail(f"APPLY needs a list of arguments, not {_show(args)}")
    from interpreter.lisp.builtins.lists import _elements, charge_walk

    args = _elements("APPLY", args)
    charge_walk(interp, len(args))
    return interp.apply(fn, args)


# (FUNCALL fn arg ...)
@primitive("FUNCALL", nargs=(1, None))
def funcall(interp, fn, *args):
    """Call fn with the arguments."""
    return interp.apply(fn, list(args))


# (EVAL form)
@primitive("EVAL", nargs=(1, 1))
def eval_(interp, form):
    """Evaluate the form (in the current dynamic environment).

    A form built at run time may hold a list whose CDRs loop; the evaluator's
    own walks of a form would then never end, so such a form is refused.
    """
    require_acyclic("EVAL", form)
    return interp.eval(form)


def require_acyclic(name: str, form, message: str = "") -> None:
    """Raise unless no CDR chain of `form` (at any depth) loops back on itself.

    A CAR that points back up the form is allowed here: evaluating it recurses,
    and the depth limit stops that.
    """
    if type(form) is not Cons:
        return
    done = set()
    todo = [form]
    while todo:
        x = todo.pop()
        if type(x) is not Cons or id(x) in done:
            continue
        chain = set()
        cell = x
        while type(cell) is Cons and id(cell) not in done:
            if id(cell) in chain:
                raise _fail(message or f"{name} of a circular list")
            chain.add(id(cell))
            if type(cell.car) is Cons:
                todo.append(cell.car)
            cell = cell.cdr
        done |= chain


def _length(lst):
    """The number of cells of `lst`'s CDR chain, or None if it loops."""
    from interpreter.lisp.builtins.lists import cells

    n = 0
    try:
        for n, _ in enumerate(cells("", lst), 1):
            pass
    except LispRuntimeError:
        return None
    return n


def _check_lists(interp, name: str, lists: tuple) -> None:
    """Raise unless every argument is a list and at least one of them ends; charge the walk."""
    from interpreter.lisp.builtins.lists import charge_walk

    for lst in lists:
        if lst is not None and type(lst) is not Cons:
            raise _fail(f"{name} needs lists, not {_show(lst)}")
    # Mapping stops at the shortest list: one list that ends is enough.
    lengths = [n for n in map(_length, lists) if n is not None]
    if not lengths:
        raise _fail(f"{name} of a circular list")
    # A call of a builtin is no evaluation step: (MAPC 'CAR long-list) is work to count.
    charge_walk(interp, min(lengths) * len(lists))


def _columns(interp, name: str, lists: tuple):
    """The argument tuples for mapping over several lists (stops at the shortest)."""
    _check_lists(interp, name, lists)
    cells = list(lists)
    while all(type(c) is Cons for c in cells):
        yield [c.car for c in cells]
        cells = [c.cdr for c in cells]


def _tails(lists: tuple):
    """The argument tuples of successive tails, for MAPLIST (after _columns' checks)."""
    cells = list(lists)
    while all(type(c) is Cons for c in cells):
        yield list(cells)
        cells = [c.cdr for c in cells]


# (MAPCAR fn list ...)
@primitive("MAPCAR", nargs=(2, None))
def mapcar(interp, fn, *lists):
    """The list of fn applied to successive elements."""
    results = [interp.apply(fn, args) for args in _columns(interp, "MAPCAR", lists)]
    interp.charge(len(results))
    return from_iter(results)


# (MAPC fn list ...)
@primitive("MAPC", nargs=(2, None))
def mapc(interp, fn, *lists):
    """Apply fn to successive elements for effect; returns the first list."""
    for args in _columns(interp, "MAPC", lists):
        interp.apply(fn, args)
    return lists[0]


# (MAPCAN fn list ...)
@primitive("MAPCAN", nargs=(2, None))
def mapcan(interp, fn, *lists):
    """NCONC of the results of fn on successive elements."""
    from interpreter.lisp.builtins.lists import nconc

    return nconc(interp, *[interp.apply(fn, args) for args in _columns(interp, "MAPCAN", lists)])


# (MAPLIST fn list ...)
@primitive("MAPLIST", nargs=(2, None))
def maplist(interp, fn, *lists):
    """The list of fn applied to successive tails."""
    _check_lists(interp, "MAPLIST", lists)
    return from_iter([interp.apply(fn, args) for args in _tails(lists)])


# (RETURN [value])
@primitive("RETURN", nargs=(0, 1))
def return_(interp, value=None):
    """Leave the innermost PROG or DO with value."""
    if not interp.prog_tags:
        raise _fail("RETURN outside PROG")
    raise ReturnSignal(value)


# Most characters of ERROR's message, and of its irritant, that the error shows.
ERROR_TEXT_LIMIT = 1000


# (ERROR message [irritant])
@primitive("ERROR", nargs=(0, None))
def error(interp, message="error", *irritants):
    """Signal a Lisp error: the message, then the printed irritant(s)."""
    from interpreter.lisp.printer import show

    # Bounded like every error message: the irritant may loop or share its parts.
    text = show(message, ERROR_TEXT_LIMIT, readable=False)
    if irritants:
        text += " " + show(irritants[0], ERROR_TEXT_LIMIT)
    err = LispThrow(text)
    err.lisp_message = message
    err.irritant = irritants[0] if irritants else None
    raise err


# (PROG1 form ...)
@primitive("PROG1", nargs=(1, None))
def prog1(interp, first, *rest):
    """The first argument's value."""
    return first


# (PROG2 form form ...)
@primitive("PROG2", nargs=(2, None))
def prog2(interp, first, second, *rest):
    """The second argument's value."""
    return second


# (IDENTITY x)
@primitive("IDENTITY", nargs=(1, 1))
def identity(interp, x):
    """x itself."""
    return x
