"""The Lisp primitives written in Python, one module per theme."""

from interpreter.lisp.builtins import arith, control, io, lists, plists, predicates


def install(interp) -> None:
    """Define every primitive of every theme in `interp`."""
    for module in (lists, arith, predicates, plists, io, control):
        module.registry.install(interp)
