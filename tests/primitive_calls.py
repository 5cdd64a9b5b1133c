"""Calls of every primitive of the dialect with arguments of every wrong type and shape.

The primitives are read from an interpreter's own tables (its builtins, the CONNIVER
primitives, the special forms, and whatever a planning session adds), so a primitive
added later is called without editing this file.  Each call is a form read from text (so
it has a position) whose arguments are replaced by values of the pool below: quoted for a
function, as written for a special form.  `outcome` runs one call and says what was wrong
with it, or None.  Used by tests/test_primitive_arguments.py, and by hand as

    .venv/bin/python tests/primitive_calls.py [NAME ...]     # prints each bad call

which runs every call in a child process first, so that a native crash is reported
rather than taken.
"""

import io
import os
import re
import sys
from typing import Any, Callable, Dict, Iterator, List, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol, T, from_iter
from interpreter.lisp.errors import HairryError
from interpreter.conniver import Interpreter
from interpreter.lisp.printer import printed_within
from interpreter.lisp.runtime import Builtin, Special
from interpreter.lisp.reader import read_all

# Bounds of one call: the interpreter's own limits, not a timer.
MAX_STEPS = 20_000
MAX_DEPTH = 200

PY_NAMES = re.compile(
    r"internal error|Traceback|\b(?:[A-Z][a-zA-Z]*Error|KeyError|StopIteration|Exception)\b|"
    r"object at 0x|<Cons |<Symbol |<Frame |<Context ")


def _lisp(text: str) -> Any:
    return read_all(text)[0]


def _circular() -> Cons:
    x = _lisp("(1 2 3)")
    x.cdr.cdr.cdr = x                  # (RPLACD (CDDR X) X)
    return x


def _self_car() -> Cons:
    x = _lisp("(A B)")
    x.car = x                          # (RPLACA X X)
    return x


def _circular_in_car() -> Cons:
    return Cons(Symbol("P"), Cons(_circular(), None))


def _deep(n: int) -> Any:
    x: Any = Symbol("A")
    for _ in range(n):
        x = Cons(x, None)
    return x


def _frame(interp) -> Any:
    return interp.db.frames.cgen(Symbol("PROBE")).name


def _possibilities(interp) -> Any:
    interp.db.add(_lisp("(P 1)"), interp.db.named("INITIAL"))
    return interp.db.fetch(_lisp("(P ?X)"), interp.db.named("INITIAL"))


# name -> maker(interp): a fresh value for every call (primitives may change their arguments).
POOL: Dict[str, Callable[[Any], Any]] = {
    "NIL": lambda i: None,
    "T": lambda i: T,
    "symbol": lambda i: Symbol("FOO"),
    "?var": lambda i: Symbol("?X"),
    "=?var": lambda i: Symbol("=?X"),
    "lone ?": lambda i: Symbol("?"),
    "long symbol": lambda i: Symbol("A" * 20_000),
    "odd symbol": lambda i: Symbol("a b|\"("),
    "zero": lambda i: 0,
    "negative": lambda i: -7,
    "float": lambda i: 2.5,
    "negative float": lambda i: -1e300,
    "huge int": lambda i: 10 ** 400,
    "huge negative": lambda i: -(2 ** 5000),
    "string": lambda i: "abc",
    "empty string": lambda i: "",
    "list": lambda i: _lisp("(A B C)"),
    "numbers": lambda i: _lisp("(1 2 3)"),
    "dotted pair": lambda i: _lisp("(A . B)"),
    "dotted list": lambda i: _lisp("(1 2 . 3)"),
    "circular list": lambda i: _circular(),
    "self-containing list": lambda i: _self_car(),
    "circular element": lambda i: _circular_in_car(),
    "deep list": lambda i: _deep(150),
    "alist": lambda i: _lisp("((?X . 1) (?Y . 2))"),
    "bad alist": lambda i: _lisp("((1 . 2) 3 . 4)"),
    "lambda": lambda i: _lisp("(LAMBDA (X) X)"),
    "bad lambda": lambda i: _lisp("(LAMBDA . 3)"),
    "method form": lambda i: _lisp("(IF-NEEDED PROBE-M (P ?X) ((?X)))"),
    "bad method form": lambda i: _lisp("(IF-NEEDED PROBE-M . 3)"),
    "restriction": lambda i: _lisp("(P (!R ?X ATOM))"),
    "bad restriction": lambda i: _lisp("(P (!R . 3))"),
    "possibilities": _possibilities,
    "bad possibilities": lambda i: _lisp("(POSSIBILITIES (FACT . X) (METHOD M . 3) . 4)"),
    "dotted possibilities": lambda i: _lisp("(POSSIBILITIES . 3)"),
    "frame name": _frame,
    "frame object": lambda i: i.db.frames.cgen(Symbol("PROBE")),
    "context": lambda i: i.db.named("INITIAL"),
    "PRESENT": lambda i: i.lookup(Symbol("PRESENT")),
    "function object": lambda i: i.functions[Symbol("CAR")],
    # a frame's property names, which PUTPROP / GET / REMPROP treat as views
    "ALIST": lambda i: Symbol("ALIST"),
    "PARTS": lambda i: Symbol("PARTS"),
    "PARENT": lambda i: Symbol("PARENT"),
    "TYPE": lambda i: Symbol("TYPE"),
}

# What the other positions hold while one position takes each pool value: the rotations
# of a few plain values, and the shapes of the frame calls ((PUTPROP frame value 'ALIST),
# (SET-FVAL '?X value frame), ...), so that a bad value reaches a frame's views.
FILLERS = ("symbol", "list", "NIL", "zero", "context")
TEMPLATES = tuple(tuple(FILLERS[(f + k) % len(FILLERS)] for k in range(len(FILLERS))) for f in range(len(FILLERS))) + (
    ("frame name", "ALIST", "ALIST", "ALIST", "ALIST"),
    ("frame name", "PARTS", "PARTS", "PARTS", "PARTS"),
    ("frame name", "PARENT", "PARENT", "PARENT", "PARENT"),
    ("frame name", "TYPE", "TYPE", "TYPE", "TYPE"),
    ("?var", "NIL", "frame name", "NIL", "NIL"),
)
MAX_ARGS = 5  # calls take 0 .. MAX_ARGS arguments (past a primitive's maximum: once each)


# CI's calls: every pool value in every position, with fewer of the other positions'
# fillers (the first rotation, and the frame shapes up to three arguments);
# HAIRRY_PRIMITIVE_CALLS=all takes every template at every arity.
FULL = os.environ.get("HAIRRY_PRIMITIVE_CALLS") == "all"


def _templates(n: int) -> tuple:
    if FULL:
        return TEMPLATES
    return TEMPLATES[:1] + (TEMPLATES[len(FILLERS):] if n <= 3 else ())


def argument_lists(lo: int, hi: Optional[int]) -> Iterator[Tuple[str, ...]]:
    """Pool names for every call of a primitive taking lo..hi arguments (hi None: any number)."""
    for n in range(MAX_ARGS + 1):
        if n < lo or (hi is not None and n > hi):
            yield TEMPLATES[0][:n]          # wrong arity: once
            continue
        if n == 0:
            yield ()
        for pos in range(n):
            for name in POOL:
                for template in _templates(n):
                    yield template[:pos] + (name,) + template[pos + 1:n]


def new_interpreter() -> Interpreter:
    """A fresh Lisp world with the CONNIVER layer, the call bounds and a captured output."""
    return Interpreter(max_depth=MAX_DEPTH, max_steps=MAX_STEPS, out=io.StringIO())


def primitives(interp) -> List[Tuple[str, str]]:
    """(name, kind) of every primitive of `interp`: its Python functions, then its special forms."""
    out = [(str(n), "function") for n, f in interp.functions.items() if type(f) is Builtin]
    out += [(str(n), "special") for n, f in interp.specials.items() if type(f) is Special]
    return sorted(out)


def form_of(interp, name: str, kind: str, args: Tuple[str, ...]) -> Cons:
    """The call as a positioned form: (NAME 'a1 'a2 ...), or (NAME a1 a2 ...) for a special form."""
    form = read_all("(PROBE)", "probe.lisp")[0]
    interp.sources.add("probe.lisp", "(PROBE)")
    form.car = Symbol(name)
    values = [POOL[a](interp) for a in args]
    if kind == "function":
        values = [Cons(Symbol("QUOTE"), Cons(v, None)) for v in values]
    form.cdr = from_iter(values)
    return form


def outcome(interp, name: str, kind: str, args: Tuple[str, ...]) -> Optional[str]:
    """Run one call; None when it gave a value that prints or a positioned Lisp error, else what went wrong."""
    try:
        form = form_of(interp, name, kind, args)
    except HairryError:
        return None        # the pool value cannot be made here (no frame after RESET-FRAMES...)
    try:
        value = interp.eval(form)
    except HairryError as e:
        text = e.format(interp.sources)
        if PY_NAMES.search(text):
            return f"Python in the message: {text.splitlines()[0]}"
        if e.pos is None:
            return f"no position: {text.splitlines()[0]}"
        return None
    except RecursionError:
        return "RecursionError escaped"
    except Exception as e:  # noqa: BLE001 -- the point is to see any of them
        return f"{type(e).__name__} escaped: {e}"
    finally:
        interp.depth = 0
    try:
        text = printed_within(value, 100_000) or ""
    except Exception as e:  # noqa: BLE001
        return f"the value does not print: {type(e).__name__}: {e}"
    if PY_NAMES.search(text):
        return f"Python in the value: {text[:120]}"
    return None


def run_all(make: Callable[[], Any] = new_interpreter, only: Optional[set] = None,
            fresh_per: str = "primitive") -> Tuple[int, int, List[Tuple[str, Tuple[str, ...], str]]]:
    """Every call on worlds from `make` (a new one per primitive): (primitives, calls, failures)."""
    failures = []
    n_calls = 0
    names = [p for p in primitives(make()) if only is None or p[0] in only]
    for name, kind in names:
        interp = make()
        for _, _, args in calls_of(interp, name, kind):
            n_calls += 1
            why = outcome(interp, name, kind, args)
            if why is not None:
                failures.append((name, args, why))
    return len(names), n_calls, failures


def calls_of(interp, name: str, kind: str):
    """The calls of one primitive of `interp`."""
    fn = interp.functions[Symbol(name)] if kind == "function" else interp.specials[Symbol(name)]
    seen = set()
    for args in argument_lists(fn.min, fn.max):
        if args not in seen:
            seen.add(args)
            yield name, kind, args


if __name__ == "__main__":
    import faulthandler
    import subprocess

    faulthandler.enable()
    if len(sys.argv) > 1 and sys.argv[1] == "--child":
        only = set(sys.argv[2:]) or None
        for name, kind in primitives(new_interpreter()):
            if only and name not in only:
                continue
            interp = new_interpreter()
            for _, _, args in calls_of(interp, name, kind):
                print("CALL", name, args, flush=True)
                why = outcome(interp, name, kind, args)
                if why is not None:
                    print("FAIL", name, args, why, flush=True)
        sys.exit(0)
    only = sys.argv[1:]
    p = subprocess.run([sys.executable, __file__, "--child", *only], capture_output=True, text=True,
                       timeout=3600)
    lines = p.stdout.splitlines()
    for line in lines:
        if line.startswith("FAIL"):
            print(line)
    if p.returncode != 0:
        last = [l for l in lines if l.startswith("CALL")][-1:]
        print("child ended with", p.returncode, "at", last, p.stderr[-2000:])
