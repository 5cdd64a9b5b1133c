"""Symbols and their property lists: GET, PUTPROP, REMPROP, PLIST, GENSYM, SET."""

from interpreter.lisp.data import Symbol, from_iter
from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.builtins.registry import Registry

registry = Registry()
primitive = registry.primitive


# (GET symbol property)
@primitive("GET", nargs=(2, 2))
def get(interp, s, prop):
    """The symbol's property, NIL if it has none."""
    return interp.get(s, prop)


# (PUTPROP symbol value property)
@primitive("PUTPROP", nargs=(3, 3))
def putprop(interp, s, value, prop):
    """Set the symbol's property (MACLISP's argument order); return the value."""
    return interp.putprop(s, value, prop)


# (REMPROP symbol property)
@primitive("REMPROP", nargs=(2, 2))
def remprop(interp, s, prop):
    """Remove the property; T if it was there."""
    return interp.remprop(s, prop)


# (PLIST symbol)
@primitive("PLIST", nargs=(1, 1))
def plist(interp, s):
    """The property list as (prop value prop value ...)."""
    items = []
    for prop, value in interp.plist(s).items():
        items.append(prop if isinstance(prop, Symbol) or not isinstance(prop, str) else Symbol(prop))
        items.append(value)
    return from_iter(items)


# (GENSYM [prefix])
@primitive("GENSYM", nargs=(0, 1))
def gensym(interp, prefix=None):
    """A new symbol G0001, G0002, ... (a symbol or string argument sets the prefix)."""
    if prefix is not None and not isinstance(prefix, str):
        err = LispRuntimeError("GENSYM's prefix must be a symbol or string")
        err.named = False
        raise err
    return interp.gensym(str.__str__(prefix) if prefix is not None else None)


# (SET symbol value)
@primitive("SET", nargs=(2, 2))
def set_(interp, s, value):
    """Set the variable that the (evaluated) symbol names."""
    if not isinstance(s, Symbol):
        from interpreter.lisp.printer import show

        err = LispRuntimeError(f"SET needs a symbol, not {show(s)}")
        err.named = False
        raise err
    return interp.setq(s, value)
