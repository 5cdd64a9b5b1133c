"""What a running Lisp is made of, below the evaluator: function objects, control signals, run-time errors.

The evaluator, the special forms and the primitives all use these; the evaluator
installs the special forms and primitives, so none of them imports the evaluator.
"""

from typing import Any, Callable, List, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol
from interpreter.lisp.errors import HairryError, LispRuntimeError, LispThrow
from interpreter.lisp.printer import show

UNBOUND = object()  # marks "no value" in the evaluator's `values` and its save slots

LAMBDA = Symbol("LAMBDA")
OPTIONAL = Symbol("&OPTIONAL")
REST = Symbol("&REST")


class ControlSignal(BaseException):
    """Non-local exits (GO, RETURN); BaseException so `except Exception` never eats them."""


class LimitError(LispRuntimeError):
    """The step limit was reached (or memory ran out): ERRSET does not catch it, the run stops."""


class GoSignal(ControlSignal):
    """(GO tag) unwinding to the PROG that holds the tag."""

    def __init__(self, tag: Any) -> None:
        self.tag = tag


class ReturnSignal(ControlSignal):
    """(RETURN value) unwinding to the innermost PROG or DO."""

    def __init__(self, value: Any) -> None:
        self.value = value


class Builtin:
    """A primitive written in Python: `fn(interp, *args)` with evaluated arguments."""

    __slots__ = ("name", "fn", "min", "max")
    kind = "SUBR"

    def __init__(self, name: str, fn: Callable, nargs: Tuple[int, Optional[int]]) -> None:
        self.name = name
        self.fn = fn
        self.min, self.max = nargs

    def __repr__(self) -> str:
        return f"#<SUBR {self.name}>"

    def lisp_repr(self) -> tuple:
        """How the printer shows it: #<SUBR CAR>."""
        return ("SUBR", self.name)


class Lambda:
    """A function written in Lisp: an EXPR (evaluated arguments) or a FEXPR (the unevaluated list)."""

    __slots__ = ("name", "required", "optional", "rest", "body", "kind", "min", "max", "simple", "source",
                 "code", "code_epoch")

    def __init__(self, name: str, params: Any, body: Any, kind: str = "EXPR", source: Any = None) -> None:
        self.name = name
        self.kind = kind
        self.body = tuple(body) if body is not None else ()
        self.source = source
        self.required: Tuple = ()
        self.optional: Tuple = ()  # (name, default form) pairs
        self.rest: Optional[str] = None
        _parse_lambda_list(self, params)
        self.min = len(self.required)
        self.max = None if self.rest is not None else self.min + len(self.optional)
        self.simple = not self.optional and self.rest is None
        self.code: tuple = ()  # the body compiled (compiler.py), made at the interpreter's code_epoch
        self.code_epoch = -1

    def __repr__(self) -> str:
        return f"#<{self.kind} {self.name}>"

    def lisp_repr(self) -> tuple:
        """How the printer shows it: #<EXPR FACT>."""
        return (self.kind, self.name)


class Special:
    """A special form: `fn(interp, form)` gets the whole unevaluated form."""

    __slots__ = ("name", "fn", "min", "max", "shape", "check")
    kind = "FSUBR"

    def __init__(self, name: str, fn: Callable, nargs: Tuple[int, Optional[int]] = (0, None), shape: str = "") -> None:
        self.name = name
        self.fn = fn
        self.min, self.max = nargs
        self.shape = shape
        self.check = self.min > 0 or self.max is not None

    def __repr__(self) -> str:
        return f"#<FSUBR {self.name}>"

    def lisp_repr(self) -> tuple:
        """How the printer shows it: #<FSUBR COND>."""
        return ("FSUBR", self.name)


def _parse_lambda_list(fn: Lambda, params: Any) -> None:
    """Fill `fn`'s required / optional / rest from a lambda list (a symbol alone is a rest list)."""
    if params is None:
        return
    if isinstance(params, Symbol):
        fn.rest = params  # MACLISP lexpr-like (LAMBDA ARGS ...): all arguments as a list
        return
    if type(params) is not Cons:
        raise LispRuntimeError(f"bad lambda list {show(params)} in {fn.name}")
    required: List = []
    optional: List = []
    mode = "required"
    cell = params
    while type(cell) is Cons:
        p = cell.car
        cell = cell.cdr
        if p == OPTIONAL:
            mode = "optional"
        elif p == REST:
            mode = "rest"
        elif mode == "required":
            _require_var(p, fn)
            required.append(p)
        elif mode == "optional":
            if type(p) is Cons:
                _require_var(p.car, fn)
                default = p.cdr.car if type(p.cdr) is Cons else None
                optional.append((p.car, default))
            else:
                _require_var(p, fn)
                optional.append((p, None))
        else:
            _require_var(p, fn)
            fn.rest = p
            mode = "done"
    if cell is not None:  # dotted lambda list (A B . C): C takes the rest
        _require_var(cell, fn)
        fn.rest = cell
    fn.required = tuple(required)
    fn.optional = tuple(optional)


def _require_var(p: Any, fn: Lambda) -> None:
    """A parameter must be a symbol other than NIL and T."""
    if not isinstance(p, Symbol) or p == "T":
        raise LispRuntimeError(f"bad parameter {show(p)} in the lambda list of {fn.name}")


def _runtime_error(message: str, form: Any = None) -> LispRuntimeError:
    """A LispRuntimeError positioned at `form` when it carries a position."""
    # The message does not name a form yet: the innermost enclosing (compound)
    # form does so in `_locate` as the error leaves it.
    err = LispRuntimeError(message, getattr(form, "pos", None))
    err.named = False
    return err


def arity_message(name: str, lo: int, hi: Optional[int], given: int) -> str:
    """'CAR takes 1 argument, given 2' and its variants."""
    def plural(n: int) -> str:
        """'1 argument', '2 arguments'."""
        return f"{n} argument" + ("" if n == 1 else "s")

    if hi == lo:
        wants = plural(lo)
    elif hi is None:
        wants = "at least " + plural(lo)
    elif hi == lo + 1:
        wants = f"{lo} or {plural(hi)}"
    else:
        wants = f"{lo} to {plural(hi)}"
    return f"{name} takes {wants}, given {given}"


def _var_name(x: Any) -> Any:
    """The variable a symbol reads: `?X` and `=?X` read X (a lone `?` reads itself)."""
    if x is None:
        return "NIL"
    c = x[:1]
    if c == "?" and len(x) > 1:
        return Symbol(x[1:])
    if c == "=" and x[1:2] == "?" and len(x) > 2:
        return Symbol(x[2:])
    return x


def _locate(e: HairryError, form: Any) -> None:
    """On the way out of `form`: give the error a position and name the form once."""
    pos = getattr(form, "pos", None)
    if e.pos is None and pos is not None:
        e.pos = pos
    if not getattr(e, "named", False) and not isinstance(e, LispThrow) and isinstance(e, LispRuntimeError):
        e.message = f"{e.message} in {show(form)}"
        e.args = (e.message,)
        e.named = True
