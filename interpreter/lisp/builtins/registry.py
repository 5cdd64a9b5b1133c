"""The `@primitive` decorator: each builtins module lists its functions with it."""

from typing import Any, Callable, List, Optional, Tuple

from interpreter.lisp.data import T

Entry = Tuple[Tuple[str, ...], Callable, Tuple[int, Optional[int]]]


class Registry:
    """Primitives collected by one module, installed into each Interpreter."""

    def __init__(self) -> None:
        self.entries: List[Entry] = []

    def primitive(self, *names: str, nargs: Tuple[int, Optional[int]] = (0, None)):
        """Register the decorated `fn(interp, *args)` under each of `names`."""

        def register(fn: Callable) -> Callable:
            self.entries.append((names, fn, nargs))
            return fn

        return register

    def install(self, interp) -> None:
        """Define every collected primitive in `interp`."""
        for names, fn, nargs in self.entries:
            for name in names:
                interp.defprimitive(name, fn, nargs)


def truth(flag: Any) -> Any:
    """A Python truth value as Lisp T / NIL."""
    return T if flag else None
