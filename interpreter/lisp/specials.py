"""The special forms: a registry from symbol to handler `fn(interp, form)`.

Each handler gets the whole unevaluated form.  The `@special` decorator declares
the form's shape (its printed shape and how many arguments it takes) so that the
evaluator checks the count before calling the handler.
"""

from typing import Any, List, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol, T
from interpreter.lisp.errors import LispRuntimeError
from interpreter.lisp.compiler import _prog_body, _run_statements, run_prog
from interpreter.lisp.printer import show
from interpreter.lisp.runtime import LAMBDA, GoSignal, Lambda, LimitError, ReturnSignal, _runtime_error

# (name, handler, (min, max) arguments, shape) collected at import; installed per Interpreter.
_REGISTRY: List[Tuple[str, Any, Tuple[int, Optional[int]], str]] = []


def special(name: str, shape: str, nargs: Tuple[int, Optional[int]] = (0, None)):
    """Register the decorated function as the handler of special form `name`."""

    def register(fn):
        """Record the handler; return it unchanged."""
        _REGISTRY.append((name, fn, nargs, shape))
        return fn

    return register


def install(interp) -> None:
    """Define every registered special form in `interp`."""
    for name, fn, nargs, shape in _REGISTRY:
        interp.defspecial(name, fn, nargs, shape)


def _require_symbol(x: Any, what: str, form: Any) -> Symbol:
    """Raise unless `x` is a symbol that can name a variable."""
    if not isinstance(x, Symbol) or x == "T":
        raise _runtime_error(f"{what} must be a symbol, not {show(x)}", form)
    return x


# ============================================================ quoting


# (QUOTE datum)
@special("QUOTE", "(QUOTE datum)", (1, 1))
def quote_form(interp, form):
    """The datum, unevaluated."""
    return form.cdr.car


# (FUNCTION fn)
@special("FUNCTION", "(FUNCTION symbol-or-lambda)", (1, 1))
def function_form(interp, form):
    """A function object for a LAMBDA list; a symbol names itself, as in MACLISP."""
    fn = form.cdr.car
    if type(fn) is Cons and fn.car == LAMBDA:
        return interp.as_lambda(fn)
    return fn


# (LAMBDA params body ...)
@special("LAMBDA", "(LAMBDA params body ...)", (1, None))
def lambda_form(interp, form):
    """An anonymous function (dynamic scope: nothing is captured)."""
    return interp.as_lambda(form)


# ============================================================ variables


# (SETQ var value var value ...)
@special("SETQ", "(SETQ var value ...)")
def setq_form(interp, form):
    """Set each variable in turn to its value; return the last value."""
    cell = form.cdr
    result = None
    while type(cell) is Cons:
        var = _require_symbol(cell.car, "SETQ's variable", form)
        if type(cell.cdr) is not Cons:
            raise _runtime_error(f"SETQ has no value for {var}", form)
        result = interp.eval(cell.cdr.car)
        interp.setq(var, result)
        cell = cell.cdr.cdr
    return result


def _let_pairs(interp, specs: Any, form: Any, sequential: bool):
    """Evaluate LET-style (var value) specs; bind all (parallel) or each in turn."""
    pairs = []
    saved: list = []
    cell = specs
    while type(cell) is Cons:
        spec = cell.car
        if type(spec) is Cons:
            var = _require_symbol(spec.car, "a LET variable", form)
            value = interp.eval(spec.cdr.car) if type(spec.cdr) is Cons else None
        else:
            var, value = _require_symbol(spec, "a LET variable", form), None
        if sequential:
            saved.extend(interp.bind([(var, value)]))
        else:
            pairs.append((var, value))
        cell = cell.cdr
    if not sequential:
        saved = interp.bind(pairs)
    return saved


# (LET ((var value) ...) body ...)
@special("LET", "(LET ((var value) ...) body ...)", (1, None))
def let_form(interp, form):
    """Bind the variables (values computed first, in parallel) around the body."""
    specs = form.cdr.car
    saved: list = []
    try:
        saved = _let_pairs(interp, specs, form, sequential=False)
        return interp.eval_body(form.cdr.cdr)
    finally:
        interp.unbind(saved)


# (LET* ((var value) ...) body ...)
@special("LET*", "(LET* ((var value) ...) body ...)", (1, None))
def let_star_form(interp, form):
    """Like LET, but each value sees the variables bound before it."""
    saved: list = []
    try:
        # Bind into `saved` as we go so a failing value still unwinds the earlier ones.
        cell = form.cdr.car
        while type(cell) is Cons:
            saved.extend(_let_pairs(interp, Cons(cell.car), form, sequential=True))
            cell = cell.cdr
        return interp.eval_body(form.cdr.cdr)
    finally:
        interp.unbind(saved)


# ============================================================ conditionals


# (COND (test form ...) ...)
@special("COND", "(COND (test form ...) ...)")
def cond_form(interp, form):
    """The forms of the first clause whose test is true; a bare test returns its value."""
    cell = form.cdr
    while type(cell) is Cons:
        clause = cell.car
        if type(clause) is not Cons:
            raise _runtime_error(f"bad COND clause {show(clause)}", form)
        test = interp.eval(clause.car)
        if test is not None:
            if clause.cdr is None:
                return test
            return interp.eval_body(clause.cdr)
        cell = cell.cdr
    return None


# (AND form ...)
@special("AND", "(AND form ...)")
def and_form(interp, form):
    """NIL at the first false form, else the last value (T if none)."""
    result = T
    cell = form.cdr
    while type(cell) is Cons:
        result = interp.eval(cell.car)
        if result is None:
            return None
        cell = cell.cdr
    return result


# (OR form ...)
@special("OR", "(OR form ...)")
def or_form(interp, form):
    """The first true value, else NIL."""
    cell = form.cdr
    while type(cell) is Cons:
        result = interp.eval(cell.car)
        if result is not None:
            return result
        cell = cell.cdr
    return None


# (IF test then else ...)
@special("IF", "(IF test then else ...)", (2, None))
def if_form(interp, form):
    """THEN when the test is true, else the ELSE forms."""
    rest = form.cdr
    if interp.eval(rest.car) is not None:
        return interp.eval(rest.cdr.car)
    return interp.eval_body(rest.cdr.cdr)


# (WHEN test form ...)
@special("WHEN", "(WHEN test form ...)", (1, None))
def when_form(interp, form):
    """The forms when the test is true, else NIL."""
    if interp.eval(form.cdr.car) is not None:
        return interp.eval_body(form.cdr.cdr)
    return None


# (UNLESS test form ...)
@special("UNLESS", "(UNLESS test form ...)", (1, None))
def unless_form(interp, form):
    """The forms when the test is false, else NIL."""
    if interp.eval(form.cdr.car) is None:
        return interp.eval_body(form.cdr.cdr)
    return None


# ============================================================ sequencing and PROG


# (PROGN form ...)
@special("PROGN", "(PROGN form ...)")
def progn_form(interp, form):
    """Each form in turn; the last value."""
    return interp.eval_body(form.cdr)


# (PROG (var ...) statement-or-tag ...)
@special("PROG", "(PROG (var ...) statement-or-tag ...)", (1, None))
def prog_form(interp, form):
    """Bind the variables to NIL, run the statements (GO to tags); NIL unless RETURN."""
    stmts, tags = _prog_body(interp, form.cdr.cdr, form)
    return run_prog(interp, tags, stmts, lambda: _prog_pairs(interp, form))


def _prog_pairs(interp, form) -> list:
    """The (variable, value) pairs of a PROG's variable list, each value computed in turn."""
    pairs = []
    cell = form.cdr.car
    while type(cell) is Cons:
        v = cell.car
        if type(v) is Cons:  # (var init), a later MACLISP extension
            if v.cdr is not None and type(v.cdr) is not Cons:
                raise _runtime_error(f"bad PROG variable {show(v)}: want var or (var init)", form)
            pairs.append((_require_symbol(v.car, "a PROG variable", form), interp.eval(v.cdr.car) if v.cdr else None))
        else:
            pairs.append((_require_symbol(v, "a PROG variable", form), None))
        cell = cell.cdr
    return pairs


# (GO tag)
@special("GO", "(GO tag)", (1, 1))
def go_form(interp, form):
    """Continue after `tag` in the enclosing PROG (a list argument is evaluated to get the tag)."""
    tag = form.cdr.car
    if type(tag) is Cons:
        tag = interp.eval(tag)
    for tags in reversed(interp.go_tags):
        if tag in tags:
            raise GoSignal(tag)
    for tags in interp.prog_tags:
        if tag in tags:
            raise _runtime_error(f"GO to tag {show(tag)} outside the statements of its PROG", form)
    raise _runtime_error(f"GO to a missing tag {show(tag)}", form)


# ============================================================ DO


# (DO ((var init step) ...) (end-test result ...) body ...)  or  (DO var init step end-test body ...)
@special("DO", "(DO ((var init step) ...) (end-test result ...) body ...)", (2, None))
def do_form(interp, form):
    """Loop with parallel stepping until the end test is true; the body is PROG-like."""
    first = form.cdr.car
    if isinstance(first, Symbol):
        return _old_do(interp, form)
    rest = form.cdr.cdr
    end_clause = rest.car
    stmts, tags = _prog_body(interp, rest.cdr, form)
    vars_: list = []
    inits: list = []
    steps: list = []  # (var, step form) for the variables that step
    cell = first
    while type(cell) is Cons:
        spec = cell.car
        if type(spec) is Cons:
            var = _require_symbol(spec.car, "a DO variable", form)
            tail = spec.cdr
            init = tail.car if type(tail) is Cons else None
            if type(tail) is Cons and type(tail.cdr) is Cons:
                steps.append((var, tail.cdr.car))
        else:
            var, init = _require_symbol(spec, "a DO variable", form), None
        vars_.append(var)
        inits.append(init)
        cell = cell.cdr
    saved: list = []
    interp.prog_tags.append(tags)
    try:
        values = [interp.eval(i) for i in inits]
        saved = interp.bind(zip(vars_, values))
        if end_clause is None:
            # MACLISP: with NIL for the end clause the body runs once.
            r = _run_statements(interp, stmts, tags)
            return None if r is None else r.value
        if type(end_clause) is not Cons:
            raise _runtime_error(f"bad DO end clause {show(end_clause)}", form)
        test, results = end_clause.car, end_clause.cdr
        while interp.eval(test) is None:
            interp.charge(1)  # a round is a step even when nothing in it is a list: (DO () (NIL))
            r = _run_statements(interp, stmts, tags)
            if r is not None:
                return r.value
            new = [interp.eval(step) for _, step in steps]
            for (var, _), value in zip(steps, new):
                interp.values[var] = value
        return interp.eval_body(results)
    except ReturnSignal as r:
        return r.value
    finally:
        interp.prog_tags.pop()
        interp.unbind(saved)


def _old_do(interp, form):
    """(DO var init step end-test body ...): MACLISP's original single-variable DO."""
    parts = list(form.cdr)
    if len(parts) < 4:
        raise _runtime_error("old-style DO needs var, init, step and end-test", form)
    var, init, step, test = parts[0], parts[1], parts[2], parts[3]
    _require_symbol(var, "a DO variable", form)
    body = form.cdr.cdr.cdr.cdr.cdr
    stmts, tags = _prog_body(interp, body, form)
    saved: list = []
    interp.prog_tags.append(tags)
    try:
        saved = interp.bind([(var, interp.eval(init))])
        while interp.eval(test) is None:
            interp.charge(1)
            r = _run_statements(interp, stmts, tags)
            if r is not None:
                return r.value
            interp.values[var] = interp.eval(step)
        return None
    except ReturnSignal as r:
        return r.value
    finally:
        interp.prog_tags.pop()
        interp.unbind(saved)


# ============================================================ definitions


_KINDS = ("EXPR", "FEXPR", "MACRO")


# (DEFUN name [EXPR|FEXPR|MACRO] params body ...)
@special("DEFUN", "(DEFUN name params body ...)", (2, None))
def defun_form(interp, form):
    """Define a function (a FEXPR gets its argument forms unevaluated, as one list)."""
    name = form.cdr.car
    if not isinstance(name, Symbol):
        raise _runtime_error(f"DEFUN needs a symbol for the name, not {show(name)}", form)
    rest = form.cdr.cdr
    kind = "EXPR"
    if isinstance(rest.car, Symbol) and rest.car in _KINDS and type(rest.cdr) is Cons:
        kind = str.__str__(rest.car)
        rest = rest.cdr
    fn = Lambda(str.__str__(name), rest.car, rest.cdr, kind=kind, source=form)
    if kind != "EXPR" and (fn.min != 1 or fn.max != 1):
        raise _runtime_error(f"a {kind} takes exactly one parameter", form)
    interp.functions[name] = fn
    interp.mutations += 1
    interp.code_epoch += 1
    interp.specials.pop(name, None)  # the user's definition wins over a built-in form
    return name


# (DEFPROP symbol value property)
@special("DEFPROP", "(DEFPROP symbol value property)", (3, 3))
def defprop_form(interp, form):
    """PUTPROP with nothing evaluated; returns the symbol."""
    s, value, prop = list(form.cdr)
    interp.putprop(s, value, prop)
    return s


# (COMMENT ...)
@special("COMMENT", "(COMMENT anything ...)")
def comment_form(interp, form):
    """Ignore the arguments (MACLISP's COMMENT)."""
    return Symbol("COMMENT")


# ============================================================ errors


# (ERRSET form [print-flag])
@special("ERRSET", "(ERRSET form [print-flag])", (1, 2))
def errset_form(interp, form):
    """(LIST value) if the form succeeds, NIL after a run-time error (printed unless the flag is NIL).

    The step limit (and running out of memory) is not caught: it ends the
    evaluation.  Too deep an evaluation is an ordinary error, caught.
    """
    try:
        return Cons(interp.eval(form.cdr.car))
    except LimitError:
        raise  # a limit ends the whole evaluation: ERRSET must not turn it into a loop
    except LispRuntimeError as e:
        flag = form.cdr.cdr
        if flag is None or interp.eval(flag.car) is not None:
            interp.output.write(e.format(interp.sources) + "\n")
        return None
