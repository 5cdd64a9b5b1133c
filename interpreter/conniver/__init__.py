"""CONNIVER-like primitives (thesis §2.1, §6.9): contexts, items, pattern-invoked methods, frames."""

from .contexts import Context, Layer, item_key
from .database import Database
from .frames import Frame, Frames
from .matcher import UNBOUND, Link, MatchEnv, instantiate, match, match_two_way
from .methods import Method

__all__ = ["Context", "Layer", "Database", "Frame", "Frames", "Method", "MatchEnv", "Link",
           "UNBOUND", "instantiate", "match", "match_two_way", "item_key", "install"]


def install(interp) -> None:
    """Give `interp` its CONNIVER database (`interp.db`) and register the Lisp primitives."""
    from .primitives import install as _install
    _install(interp)
