"""Forms turned once into Python closures that evaluate them as `Interpreter.eval` does.

A function's body, a method's body and a PROG's statements are evaluated many times;
walking each form again to find what it is (a special form, a call, its arguments'
kinds) costs more than the work the form asks for.  A compiled form does that walk
once.  What it does when called is what `eval` does with the form: the same steps
counted in the same order, the same depth and step limits, the same errors, positioned
and named alike, the same dynamic bindings and GO / RETURN signals.

What a closure knows is taken from the form when it is made, so it is kept only while
that still holds: every closure compares the interpreter's `code_epoch` with the one
it was made at, and evaluates its form with `eval` when they differ.  The epoch moves
whenever a function or special form is defined and whenever a list cell that some
compiled code read is changed in place (`Interpreter.note_write`).  The functions a
call names are looked up at each call, as `eval` does.  Forms of unusual shape (a
macro, a malformed special form, a dotted call) are left to `eval` whole.
"""

from functools import partial
from itertools import product
from typing import Any, Callable, Dict, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol, T
from interpreter.lisp.errors import HairryError
from interpreter.lisp.runtime import (
    UNBOUND,
    Builtin,
    GoSignal,
    Lambda,
    ReturnSignal,
    _locate,
    _runtime_error,
    _var_name,
    arity_message,
)

# Deepest nesting of subforms compiled; deeper ones are left to `eval` (a CAR may point
# back up its form: such a form must still compile in bounded time).
MAX_NESTING = 64
# Longest list walked as one form's parts; a longer one is left to `eval`.
MAX_PARTS = 1000
# Most arguments of a call compiled; calls with more are left to `eval`.
MAX_ARGS = 8
# Calls of up to this many arguments have code of their own for each kind of argument;
# longer ones read their arguments by a loop.
SHAPED_ARGS = 2

_VAR, _QUOTED, _CONST, _FORM = "v", "q", "k", "c"


class Returned:
    """What a RETURN in tail position of a PROG's statement gives the PROG instead of raising ReturnSignal."""

    __slots__ = ("value",)

    def __init__(self, value: Any) -> None:
        self.value = value


def compile_form(interp: Any, x: Any, nesting: int = 0, tail: bool = False) -> Callable[[], Any]:
    """A closure evaluating `x` as interp.eval(x) would.

    With `tail`, x is a statement of a PROG or DO, or the last form of one that gives its
    value: a RETURN there may give a Returned for the PROG to take (see _run_statements).
    """
    if not interp.compiling:
        return partial(interp.eval, x)
    t = type(x)
    if t is Symbol:
        return _variable(interp, x)
    if t is not Cons:
        return partial(_constant, x)
    if nesting < MAX_NESTING:
        head = x.car
        if type(head) is Symbol:
            parts = _parts(interp, x)
            if parts is not None:
                maker = _SPECIALS.get(head) if head in interp.specials else None
                if maker is not None:
                    made = maker(interp, x, parts, nesting + 1, tail)
                    if made is not None:
                        return made
                elif head not in interp.specials:
                    made = _call(interp, x, head, parts, nesting + 1, tail)
                    if made is not None:
                        return made
    return partial(interp.eval, x)


def compile_body(interp: Any, forms: Any, nesting: int = 0, charged: bool = False, tail: bool = False) -> tuple:
    """Closures for a sequence of forms; with `charged`, an atom costs a step as in eval_body; `tail`: the last is in tail position."""
    code = []
    forms = list(forms)
    for i, form in enumerate(forms):
        c = compile_form(interp, form, nesting, tail and i == len(forms) - 1)
        if charged and type(form) is not Cons:
            c = partial(_charged, interp, c)
        code.append(c)
    return tuple(code)


def run_body(code: tuple) -> Any:
    """Call each closure in turn; the last value (NIL if none)."""
    result = None
    for c in code:
        result = c()
    return result


def _constant(x: Any) -> Any:
    """A self-evaluating atom."""
    return x


def _charged(interp: Any, c: Callable[[], Any]) -> Any:
    """An atom in a body: one step (a circular body of atoms must still end), then its value."""
    interp.charge(1)
    return c()


def _variable(interp: Any, name: Symbol) -> Callable[[], Any]:
    """A closure reading variable `name` as eval does."""
    values = interp.values
    odd = interp._eval_odd_symbol
    unbound = UNBOUND

    def variable() -> Any:
        v = values.get(name, unbound)
        if v is unbound:
            return odd(name)
        return v

    return variable


def _parts(interp: Any, x: Cons):
    """The elements of form x after its head, its cells noted as read by compiled code; None if dotted or too long."""
    cells = interp.code_cells
    out = []
    cell = x
    while True:
        cells.add(id(cell))
        nxt = cell.cdr
        if nxt is None:
            return out
        if type(nxt) is not Cons or len(out) == MAX_PARTS:
            return None
        out.append(nxt.car)
        cell = nxt


def _quoted(interp: Any, a: Any):
    """(QUOTE datum) -> (datum,) when `a` is such a form eval would read inline, else None."""
    if type(a) is Cons and type(a.car) is Symbol and a.car == "QUOTE":
        q = a.cdr
        if type(q) is Cons and q.cdr is None:
            interp.code_cells.add(id(a))
            interp.code_cells.add(id(q))
            return (q.car,)
    return None


# ---------------------------------------------------------------- the wrapper

# Every compiled compound form runs inside what `eval` wraps around a list form: the
# epoch test, the step and depth counts and limits, and the same handlers.  The node's
# own work (BODY) is put in by `_make`.
_WRAPPER = '''
def make(interp, x, stamp, ev, {params}):
{setup}
    def node():
        if interp.code_epoch != stamp:
            return ev(x)
{prelude}
        interp.depth += 1
        interp.steps += 1
        try:
            if interp.steps > interp._max_steps:
                raise interp._step_limit_error(x)
            if interp.depth > interp._max_depth:
                raise interp._depth_limit_error(x)
{body}
        except HairryError as e:
            _locate(e, x)
            raise
        except RecursionError:
            raise interp._depth_limit_error(x, python_stack=True) from None
        except MemoryError:
            raise interp._out_of_memory(x) from None
        except BrokenPipeError:
            raise
        except Exception as exc:
            raise interp._form_error(x, exc) from exc
        finally:
            interp.depth -= 1
            if not interp.depth:
                interp.steps = 0
    return node
'''


def _indent(text: str, n: int) -> str:
    """Text with each line indented by n spaces."""
    return "\n".join(" " * n + line if line else line for line in text.strip("\n").split("\n"))


def _generate(shapes: Dict[Tuple, Tuple]) -> Dict[Tuple, Callable]:
    """The `make(interp, x, stamp, ev, *params)` of each node shape: key -> (params, body, setup, prelude)."""
    sources = []
    for i, (params, body, setup, prelude) in enumerate(shapes.values()):
        src = _WRAPPER.format(params=", ".join(params), setup=_indent(setup or "pass", 4),
                              prelude=_indent(prelude, 8) if prelude else "", body=_indent(body, 12))
        sources.append(src.replace("def make(", f"def make_{i}(", 1))
    scope = {"HairryError": HairryError, "_locate": _locate, "Builtin": Builtin, "Lambda": Lambda,
             "UNBOUND": UNBOUND, "T": T, "_runtime_error": _runtime_error, "arity_message": arity_message,
             "ReturnSignal": ReturnSignal, "GoSignal": GoSignal, "Returned": Returned}
    # One compile for all: compiling is most of the cost, and it is paid at import, not
    # in the first evaluation that needs a shape.
    exec(compile("".join(sources), "<compiled forms>", "exec"), scope)
    return {key: scope[f"make_{i}"] for i, key in enumerate(shapes)}


# ---------------------------------------------------------------- calls

def _call(interp: Any, x: Cons, head: Symbol, parts: list, nesting: int, tail: bool = False):
    """A call of the function `head` (looked up at each call), or None if it is not of a compiled shape."""
    if len(parts) > MAX_ARGS:
        return None
    kinds = []
    values = []
    for a in parts:
        if type(a) is Symbol:
            kinds.append(_VAR)
            values.append(a)
            continue
        q = _quoted(interp, a)
        if q is not None:
            kinds.append(_QUOTED)
            values.append(q[0])
        elif type(a) is Cons:
            kinds.append(_FORM)
            values.append(compile_form(interp, a, nesting))
        else:
            kinds.append(_CONST)
            values.append(a)
    # RETURN in tail position, while it is the builtin RETURN inside a PROG, hands its value up
    # as a Returned: what raising ReturnSignal would do, without the exception.
    ret = interp.functions.get(head) if tail and head == "RETURN" and len(parts) <= 1 else None
    if type(ret) is not Builtin:
        ret = None
    make = _MAKERS.get(("call",) + tuple(kinds) + (("return",) if ret is not None else ()))
    if make is not None:
        return make(interp, x, interp.code_epoch, interp.eval, head, ret, *values)
    # A longer call: its arguments read by a loop over their kinds.
    return _MAKERS[("call", "any")](interp, x, interp.code_epoch, interp.eval, head, ret,
                                    tuple(zip(kinds, values)))


def _call_code(kinds: Optional[list], returns: bool = False) -> Tuple[str, str, str]:
    """The body, setup and prelude of a call node whose arguments are of these kinds (a tail RETURN's with `returns`).

    kinds None: the node that reads its arguments' (kind, value) pairs, `spec`, by a loop.
    """
    setup = "functions = interp.functions\nvalues = interp.values\nodd = interp._eval_odd_symbol\n" \
            "call_lambda = interp.call_lambda"
    # A macro, a FEXPR, a function given by a value or no function at all: eval's own path.
    prelude = "fn = functions.get(head)\ntf = type(fn)\n" \
              "if tf is not Builtin and (tf is not Lambda or fn.kind != \"EXPR\"):\n    return ev(x)"
    if kinds is None:
        return f"""
args = []
for k, a in spec:
    if k == "{_VAR}":
        v = values.get(a, UNBOUND)
        args.append(odd(a) if v is UNBOUND else v)
    elif k == "{_FORM}":
        args.append(a())
    elif k == "{_QUOTED}":
        interp.steps += 1
        args.append(a)
    else:
        args.append(a)
n = len(args)
if tf is Builtin:
    if n < fn.min or (fn.max is not None and n > fn.max):
        raise _runtime_error(arity_message(fn.name, fn.min, fn.max, n), x)
    return fn.fn(interp, *args)
return call_lambda(fn, args)""", setup, prelude
    lines = []
    n = len(kinds)
    for i, k in enumerate(kinds):
        if k == _VAR:
            # Atoms inline, as eval reads them: a variable's value, or eval's unbound error.
            lines.append(f"v{i} = values.get(a{i}, UNBOUND)\nif v{i} is UNBOUND:\n    v{i} = odd(a{i})")
        elif k == _QUOTED:
            lines.append(f"interp.steps += 1\nv{i} = a{i}")   # 'X inline: still a step
        elif k == _FORM:
            lines.append(f"v{i} = a{i}()")
        else:
            lines.append(f"v{i} = a{i}")
    args = ", ".join(f"v{i}" for i in range(n))
    if returns:
        lines.append(f"if fn is ret and interp.prog_tags:\n    return Returned({'v0' if n else 'None'})")
    body = "\n".join(lines) + f"""
if tf is Builtin:
    if {n} < fn.min or (fn.max is not None and {n} > fn.max):
        raise _runtime_error(arity_message(fn.name, fn.min, fn.max, {n}), x)
    return fn.fn(interp, {args})
return call_lambda(fn, [{args}])"""
    return body, setup, prelude


# ---------------------------------------------------------------- special forms

def _special(kind: str, interp: Any, x: Cons, **values: Any):
    """A node of special form `kind` (its body in _SPECIAL_BODIES), with `values` bound in its closure."""
    return _MAKERS[(kind,)](interp, x, interp.code_epoch, interp.eval, *(values[n] for n in sorted(values)))


def _quote(interp, x, parts, nesting, tail):
    """(QUOTE datum): the datum."""
    if len(parts) != 1:
        return None
    return _special("QUOTE", interp, x, datum=parts[0])


def _progn(interp, x, parts, nesting, tail):
    """(PROGN form ...): the forms as a body."""
    return _special("PROGN", interp, x, run_body=run_body,
                    code=compile_body(interp, parts, nesting, charged=True, tail=tail))


def _setq(interp, x, parts, nesting, tail):
    """(SETQ var value ...) with every variable a settable symbol."""
    if len(parts) % 2:
        return None
    pairs = []
    for i in range(0, len(parts), 2):
        var = parts[i]
        if type(var) is not Symbol or var == "T":
            return None
        name = _var_name(var)
        if name == "NIL" or name == "T":
            return None
        pairs.append((name, compile_form(interp, parts[i + 1], nesting)))
    return _special("SETQ", interp, x, pairs=tuple(pairs), values=interp.values)


def _cond(interp, x, parts, nesting, tail):
    """(COND (test form ...) ...) with every clause a list."""
    clauses = []
    for clause in parts:
        if type(clause) is not Cons:
            return None
        body = _body_parts(interp, clause)
        clauses.append((compile_form(interp, clause.car, nesting), clause.cdr is None,
                        compile_body(interp, body, nesting, charged=True, tail=tail)))
    return _special("COND", interp, x, clauses=tuple(clauses), run_body=run_body)


def _body_parts(interp: Any, clause: Cons) -> list:
    """The forms after a clause's first element, as eval_body walks them (a dotted end ignored)."""
    cells = interp.code_cells
    cells.add(id(clause))
    out = []
    cell = clause.cdr
    while type(cell) is Cons and len(out) < MAX_PARTS:
        cells.add(id(cell))
        out.append(cell.car)
        cell = cell.cdr
    return out


def _and(interp, x, parts, nesting, tail):
    """(AND form ...)."""
    return _special("AND", interp, x, code=compile_body(interp, parts, nesting, tail=tail))


def _or(interp, x, parts, nesting, tail):
    """(OR form ...)."""
    return _special("OR", interp, x, code=compile_body(interp, parts, nesting, tail=tail))


def _if(interp, x, parts, nesting, tail):
    """(IF test then else ...)."""
    if len(parts) < 2:
        return None
    return _special("IF", interp, x, test=compile_form(interp, parts[0], nesting),
                    then=compile_form(interp, parts[1], nesting, tail), run_body=run_body,
                    code=compile_body(interp, parts[2:], nesting, charged=True, tail=tail))


def _when(interp, x, parts, nesting, tail, unless=False):
    """(WHEN test form ...), and UNLESS with `unless`."""
    if not parts:
        return None
    return _special("UNLESS" if unless else "WHEN", interp, x,
                    test=compile_form(interp, parts[0], nesting), run_body=run_body,
                    code=compile_body(interp, parts[1:], nesting, charged=True, tail=tail))


def _unless(interp, x, parts, nesting, tail):
    """(UNLESS test form ...)."""
    return _when(interp, x, parts, nesting, tail, unless=True)


def _prog(interp, x, parts, nesting, tail):
    """(PROG (var ...) statement-or-tag ...) with every variable a symbol or (symbol init)."""
    if not parts:
        return None
    specs = []
    cell = parts[0]
    cells = interp.code_cells
    while type(cell) is Cons:
        cells.add(id(cell))
        v = cell.car
        if type(v) is Cons:
            rest = _body_parts(interp, v)
            if len(rest) != 1 or v.cdr.cdr is not None or not _settable(v.car):
                return None
            specs.append((v.car, compile_form(interp, rest[0], nesting)))
        elif _settable(v):
            specs.append((v, None))
        else:
            return None
        cell = cell.cdr
    if cell is not None:
        return None
    stmts, tags = _prog_body(interp, x.cdr.cdr, x, nesting)
    return _special("PROG", interp, x, specs=tuple(specs), stmts=stmts, tags=tags, run_prog=run_prog)


def _prog_body(interp, body: Any, form: Any, nesting: int = 0):
    """The statements of a PROG-like body, compiled, and its tag -> index table (kept per form).

    They are made again when the interpreter's code epoch has moved (compiler.py).
    """
    key = id(form)
    hit = interp.form_cache.get(key)
    if hit is not None and hit[0] is form and hit[1] == interp.code_epoch:
        return hit[2], hit[3]
    epoch = interp.code_epoch
    cells = interp.code_cells
    stmts: list = []
    tags: Dict[Any, int] = {}
    cell = body
    while type(cell) is Cons:
        cells.add(id(cell))
        s = cell.car
        if type(s) is Cons:
            stmts.append(s)
        elif isinstance(s, Symbol) or type(s) is int:
            tags[s] = len(stmts)  # a tag: GO continues with the statement after it
        cell = cell.cdr
    code = tuple(compile_form(interp, s, nesting, True) for s in stmts)
    interp.form_cache[key] = (form, epoch, code, tags)
    return code, tags


def _run_statements(interp, stmts: tuple, tags: dict) -> Optional[Returned]:
    """Run the (compiled) statements once from the top, following GOs to this body's tags.

    A statement's value is dropped, but a Returned (a RETURN in tail position) ends the
    run and is given back: the caller leaves its PROG or DO with its value.

    The tags are GO's targets only while the statements run (`interp.go_tags`):
    a GO from a PROG's variable values or a DO's step forms is an error, not a
    jump out of the loop that would leave the signal uncaught.
    """
    i = 0
    n = len(stmts)
    active = interp.go_tags
    active.append(tags)
    try:
        while True:
            try:
                while i < n:
                    s = stmts[i]
                    i += 1
                    r = s()
                    if type(r) is Returned:
                        return r
                return None
            except GoSignal as go:
                j = tags.get(go.tag)
                if j is None:
                    raise
                i = j
    finally:
        active.pop()


def run_prog(interp: Any, tags: dict, stmts: tuple, pairs: Callable[[], list]) -> Any:
    """A PROG's run: its tags open to GO, its variables bound to pairs(), the statements run; its value."""
    interp.prog_tags.append(tags)
    saved: list = []
    try:
        saved = interp.bind(pairs())
        r = _run_statements(interp, stmts, tags)
        return None if r is None else r.value
    except ReturnSignal as r:
        return r.value
    finally:
        interp.prog_tags.pop()
        interp.unbind(saved)


def _settable(v: Any) -> bool:
    """True for what PROG accepts as a variable: a symbol other than T."""
    return isinstance(v, Symbol) and v != "T"


_SPECIALS = {
    "QUOTE": _quote,
    "PROGN": _progn,
    "SETQ": _setq,
    "COND": _cond,
    "AND": _and,
    "OR": _or,
    "IF": _if,
    "WHEN": _when,
    "UNLESS": _unless,
    "PROG": _prog,
}


# What each compiled special form does inside the wrapper, and the names it is given
# (sorted, as _special passes them).
_SPECIAL_BODIES = {
    "QUOTE": (("datum",), "return datum"),
    "PROGN": (("code", "run_body"), "return run_body(code)"),
    "SETQ": (("pairs", "values"), """
result = None
for name, c in pairs:
    result = c()
    values[name] = result
return result"""),
    "COND": (("clauses", "run_body"), """
for test, bare, code in clauses:
    v = test()
    if v is not None:
        if bare:
            return v
        return run_body(code)
return None"""),
    "AND": (("code",), """
result = T
for c in code:
    result = c()
    if result is None:
        return None
return result"""),
    "OR": (("code",), """
for c in code:
    result = c()
    if result is not None:
        return result
return None"""),
    "IF": (("code", "run_body", "test", "then"), """
if test() is not None:
    return then()
return run_body(code)"""),
    "WHEN": (("code", "run_body", "test"), """
if test() is not None:
    return run_body(code)
return None"""),
    "UNLESS": (("code", "run_body", "test"), """
if test() is None:
    return run_body(code)
return None"""),
    "PROG": (("run_prog", "specs", "stmts", "tags"), """
return run_prog(interp, tags, stmts, lambda: [(v, None if c is None else c()) for v, c in specs])"""),
}


def _shapes() -> Dict[Tuple, Tuple]:
    """Every node shape made at import: the special forms, calls of up to SHAPED_ARGS arguments of each kind, the loop."""
    shapes: Dict[Tuple, Tuple] = {(kind,): (names, body, "", "") for kind, (names, body) in _SPECIAL_BODIES.items()}
    for n in range(SHAPED_ARGS + 1):
        for kinds in product((_VAR, _QUOTED, _CONST, _FORM), repeat=n):
            params = ["head", "ret"] + [f"a{i}" for i in range(n)]
            shapes[("call",) + kinds] = (params, *_call_code(list(kinds)))
            if n <= 1:
                shapes[("call",) + kinds + ("return",)] = (params, *_call_code(list(kinds), True))
    shapes[("call", "any")] = (["head", "ret", "spec"], *_call_code(None))
    return shapes


# The makers of every node shape: generated once, the same for every interpreter.
_MAKERS: Dict[Tuple, Callable] = _generate(_shapes())
