"""Output and files: PRINT, PRIN1, PRINC, TERPRI, LOAD.  Output goes to `interp.output`."""

from ..data import Symbol, T
from ..errors import LispRuntimeError
from .registry import Registry

registry = Registry()
primitive = registry.primitive


def _printer():
    """The printer module (imported late: it is another layer)."""
    from .. import printer

    return printer


# (PRINT x)
@primitive("PRINT", nargs=(1, 1))
def print_(interp, x):
    """MACLISP PRINT: a newline, x readably, then a space; returns x."""
    interp.output.write("\n" + _printer().to_string(x) + " ")
    return x


# (PRIN1 x)
@primitive("PRIN1", nargs=(1, 1))
def prin1(interp, x):
    """Write x readably (strings quoted); returns x."""
    interp.output.write(_printer().to_string(x))
    return x


# (PRINC x)
@primitive("PRINC", nargs=(1, 1))
def princ(interp, x):
    """Write x for people (strings unquoted); returns x."""
    interp.output.write(_printer().to_display(x))
    return x


# (TERPRI)
@primitive("TERPRI", nargs=(0, 0))
def terpri(interp):
    """Write a newline; returns NIL."""
    interp.output.write("\n")
    return None


# (PPRINT x)
@primitive("PPRINT", nargs=(1, 1))
def pprint(interp, x):
    """Write x pretty-printed on fresh lines; returns NIL."""
    interp.output.write("\n" + _printer().pretty(x) + "\n")
    return None


# (LOAD "file.lisp")
@primitive("LOAD", nargs=(1, 1))
def load(interp, path):
    """Evaluate a .lisp file; a relative path is taken from the loading file's directory."""
    if not isinstance(path, str):
        from ..evaluator import show

        err = LispRuntimeError(f"LOAD needs a file name, not {show(path)}")
        err.named = False
        raise err
    name = path.lower() if isinstance(path, Symbol) else path
    interp.load(str.__str__(name))
    return T
