"""The elements of the Lisp data the drawings read, whether Cons chains or Python lists."""

from typing import Any, List, Optional


def items(x: Any) -> Optional[List[Any]]:
    """The elements of a Lisp list (a Cons chain; NIL is []), of a Python list or tuple, or None."""
    if isinstance(x, (list, tuple)):
        return list(x)
    if x is None:
        return []
    if not hasattr(x, "car"):
        return None
    out = []
    while x is not None and hasattr(x, "car"):
        out.append(x.car)
        x = x.cdr
    return out
