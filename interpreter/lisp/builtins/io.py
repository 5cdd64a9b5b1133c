"""Output and files: PRINT, PRIN1, PRINC, TERPRI, LOAD.  Output goes to `interp.output`."""

from interpreter.lisp.data import Symbol, T
from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.builtins.registry import Registry

registry = Registry()
primitive = registry.primitive


def _printer():
    """The printer module (imported late: it is another layer)."""
    from interpreter.lisp import printer

    return printer


def _text(interp, name: str, x, readable: bool = True) -> str:
    """The printed form of x, or an error if it is longer than the input limit.

    A list that shares its parts (made by a loop of (LIST X X)) can have a
    printed form far too long to write; printing stops at the limit instead.
    """
    from interpreter.lisp.printer import printed_within

    text = printed_within(x, interp.max_input, readable)
    if text is None:
        err = LispRuntimeError(f"{name}: the printed form is longer than {interp.max_input} characters")
        err.named = False
        raise err
    interp.charge(len(text) // 64)  # writing is work too
    return text


# (PRINT x)
@primitive("PRINT", nargs=(1, 1))
def print_(interp, x):
    """MACLISP PRINT: a newline, x readably, then a space; returns x."""
    interp.output.write("\n" + _text(interp, "PRINT", x) + " ")
    return x


# (PRIN1 x)
@primitive("PRIN1", nargs=(1, 1))
def prin1(interp, x):
    """Write x readably (strings quoted); returns x."""
    interp.output.write(_text(interp, "PRIN1", x))
    return x


# (PRINC x)
@primitive("PRINC", nargs=(1, 1))
def princ(interp, x):
    """Write x for people (strings unquoted); returns x."""
    interp.output.write(_text(interp, "PRINC", x, readable=False))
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
    _text(interp, "PPRINT", x)  # refuses a value too long to print before pretty() lays it out
    interp.output.write("\n" + _printer().pretty(x) + "\n")
    return None


# (LOAD "file.lisp")
@primitive("LOAD", nargs=(1, 1))
def load(interp, path):
    """Evaluate a .lisp file; a relative path is taken from the loading file's directory.

    Only .lisp files under the loading file's directory, lib/, domains/ and the
    directories the command line named (interpreter/sandbox.py).
    """
    if not isinstance(path, str):
        from interpreter.lisp.printer import show

        err = LispRuntimeError(f"LOAD needs a file name, not {show(path)}")
        err.named = False
        raise err
    name = path.lower() if isinstance(path, Symbol) else path
    return interp.lisp_load(str.__str__(name))
