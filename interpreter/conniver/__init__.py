"""CONNIVER-like primitives (thesis §2.1, §6.9): contexts, items, pattern-invoked methods, frames.

Choices the thesis leaves open (see each module for details):
- A possibilities list is an ordinary Lisp list, (POSSIBILITIES entry ...), each entry
  (FACT item ((?X . v) ...)) or (METHOD name method-alist goal-alist); TRY-NEXT pops it.
- Every ?var of a method is bound to NIL for an invocation, then its match bindings.
- =?X with X unbound everywhere matches like ?X.  In two-way matching an unbound variable
  tied to the other side's unbound variable holds a `Link`; (!R ?X P) is tested only when
  X ends with a value.
- A layer keeps an absent marker for every REMOVE, even of an item not visible, so layers
  inserted behind it later stay hidden.  ADD of a visible item changes nothing.
- HERE / GETALL / FETCH / REMOVE take an optional context: the value of PRESENT.
"""

from interpreter.conniver.contexts import Context, Layer, item_key
from interpreter.conniver.database import Database
from interpreter.conniver.frames import Frame, Frames
from interpreter.conniver.matcher import UNBOUND, Link, MatchEnv, instantiate, match, match_two_way
from interpreter.conniver.methods import Method
from interpreter.lisp.evaluator import Interpreter as LispInterpreter

__all__ = ["Context", "Layer", "Database", "Frame", "Frames", "Method", "MatchEnv", "Link",
           "UNBOUND", "instantiate", "match", "match_two_way", "item_key", "install", "Interpreter"]


def install(interp) -> None:
    """Give `interp` its CONNIVER database (`interp.db`) and register the Lisp primitives."""
    from interpreter.conniver.primitives import install as _install
    _install(interp)


class Interpreter(LispInterpreter):
    """A Lisp world with the CONNIVER layer installed: the database `db` and its primitives."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        install(self)
