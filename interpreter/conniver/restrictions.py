"""Restriction tests kept while nothing they read has changed.

A pattern's (!R ?X PRED) calls the Lisp predicate PRED on each datum it meets, and the
planner meets the same few objects thousands of times a run: (BOX? BOX3) is
(HERE (LIST 'TYPE X 'OBJECT) INITIAL) every time.  A RestrictionMemo gives PRED's answer
for a datum again without running it when

* the datum is a symbol, NIL or a fixnum: EQ compares these by value, so every datum with
  the same key gets the same answer (two equal lists may differ to EQ: they are not kept);
* PRED is a plain function: its body only reads: constants, its parameters, variables,
  the built-ins of PURE_FUNCTIONS (HERE among them), the special forms of PURE_SPECIALS,
  and other such functions; and
* the run set no variable (a HERE whose pattern binds some), named no context by a
  symbol, and searched with no pattern holding a restriction of its own.

The answer is kept while

* the interpreter's `mutations` count is as it was: every in-place change of a list cell
  (RPLACA, RPLACD, NCONC, MAPCAN, DELQ, DELETE, TRY-NEXT) and every definition of a
  function (DEFUN, a built-in) advances it, so the functions, their bodies and every
  list the run read are as they were;
* every variable it read has the same value (the same object): its body's free
  variables, and the =?X of each pattern its HERE searched with (PRED's own parameters
  excepted: the run gave them their values); and
* every database bucket its HERE searched has had no mark since, in the same layers of
  the same context (Layer.bucket_marks).

Those are all the run reads (a property list, a frame or a function held as a variable's
value is read only by a function that is not plain), so calling PRED again would give the
kept answer.  Any other predicate or datum runs every time.
"""

from typing import Any, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol
from interpreter.conniver.matcher import UNBOUND, var_name

PURE_FUNCTIONS = ("HERE", "LIST", "CONS", "CAR", "CDR", "CAAR", "CADR", "CDAR", "CDDR",
                  "CADDR", "EQ", "EQUAL", "NULL", "NOT", "ATOM", "MEMQ", "MEMBER", "ASSQ",
                  "NUMBERP", "SYMBOLP", "LISTP")
PURE_SPECIALS = ("QUOTE", "AND", "OR", "COND", "IF", "WHEN", "UNLESS", "PROGN")
PRESENT = Symbol("PRESENT")
FIXNUM = 2**35          # as builtins.predicates: EQ compares integers below it by value
PATTERN_CELLS = 1000    # a searched pattern larger than this (or circular) is not walked: not kept


class Reads:
    """What one kept test has read: the buckets it searched, the =?X values its patterns read, and whether it did anything else."""

    __slots__ = ("seen", "variables", "values", "own", "pure")

    def __init__(self, values: dict, own: frozenset) -> None:
        self.seen: list = []        # (context, its layers, index, bucket, each layer's marks)
        self.variables: list = []   # (name, value) of each =?X of a searched pattern
        self.values = values
        self.own = own              # the predicate's parameters: bound by the run all through it
        self.pure = True

    def note(self, ctx: Any, index: int, bucket: Any, pattern: Any) -> None:
        """Database.search is reading bucket `bucket` of index `index` in each layer of ctx, matching `pattern`."""
        layers = tuple(ctx.layers)
        self.seen.append((ctx, layers, index, bucket, tuple(l.bucket_marks(index, bucket) for l in layers)))
        # The match reads the value of each =?X (the datum may be one) -- but the predicate's
        # own parameters hold what the run gave them; a restriction in the pattern runs a
        # test whose reads are not watched here.
        values = self.values
        stack = [pattern]
        left = PATTERN_CELLS
        while stack:
            y = stack.pop()
            if type(y) is Cons:
                left -= 1
                if left < 0:
                    self.pure = False
                    return
                stack.append(y.cdr)
                stack.append(y.car)
            elif type(y) is Symbol:
                if y[:2] == "=?":
                    name = Symbol(y[2:])
                    if name not in self.own:
                        self.variables.append((name, values.get(name, UNBOUND)))
                elif y == "!R":
                    self.pure = False
                    return

    def impure(self) -> None:
        """The test did something a kept answer would not do again: it must not be kept."""
        self.pure = False


def _unchanged(seen: list) -> bool:
    """True when each bucket read has had no mark since, in the same layers."""
    for ctx, layers, index, bucket, marks in seen:
        now = ctx.layers
        if len(now) != len(layers):
            return False
        for layer, was, m in zip(now, layers, marks):
            if layer is not was or layer.bucket_marks(index, bucket) != m:
                return False
    return True


class RestrictionMemo:
    """The kept answers of one interpreter's restriction predicates."""

    def __init__(self, interp: Any) -> None:
        self.interp = interp
        self.kept: dict = {}    # (pred, datum) -> (mutations, variables, buckets read, answer)
        self.plans: dict = {}   # pred -> (mutations, _Analysis.function's answer)
        self.pure: Optional[dict] = None  # name -> the Builtin installed under it, when first needed

    def test(self, pred: Symbol, datum: Any) -> bool:
        """(PRED datum) is true: the kept answer when it still holds, else PRED's run (kept if it may be)."""
        interp = self.interp
        t = type(datum)
        if not (t is Symbol or datum is None or (t is int and -FIXNUM <= datum < FIXNUM)):
            return interp.apply(pred, [datum]) is not None
        key = (pred, datum)
        mutations = interp.mutations
        hit = self.kept.get(key)
        if hit is not None and hit[0] == mutations and self._holds(hit):
            return hit[3]
        deps = self._deps(pred)
        if deps is None:
            return interp.apply(pred, [datum]) is not None
        values = interp.values
        variables = [(s, values.get(s, UNBOUND)) for s in deps[0]]
        db = interp.db
        outer = db.reads
        reads = db.reads = Reads(values, deps[1])
        try:
            answer = interp.apply(pred, [datum]) is not None
        finally:
            db.reads = outer
        if reads.pure and interp.mutations == mutations:
            self.kept[key] = (mutations, tuple(variables + reads.variables), reads.seen, answer)
        else:
            self.kept.pop(key, None)
        return answer

    def _holds(self, hit: tuple) -> bool:
        """True when every variable a kept answer read has its value, and every bucket its marks."""
        values = self.interp.values
        for s, v in hit[1]:
            if values.get(s, UNBOUND) is not v:
                return False
        return _unchanged(hit[2])

    def _deps(self, pred: Symbol) -> Optional[Tuple[frozenset, frozenset]]:
        """(the variables PRED's body reads, its parameters) when it is a plain function, else None (not kept)."""
        mutations = self.interp.mutations
        hit = self.plans.get(pred)
        if hit is not None and hit[0] == mutations:
            return hit[1]
        deps = _Analysis(self).function(self.interp.functions.get(pred))
        self.plans[pred] = (mutations, deps)
        return deps

    def pure_builtins(self) -> dict:
        """The Builtins of PURE_FUNCTIONS as this interpreter installed them."""
        if self.pure is None:
            from interpreter.lisp.runtime import Builtin

            self.pure = {n: f for n in PURE_FUNCTIONS
                         if type(f := self.interp.functions.get(Symbol(n))) is Builtin}
        return self.pure


class _NotPlain(Exception):
    """The function does something other than read."""


class _Analysis:
    """Reads a function's body: the variables it reads, if it only reads."""

    def __init__(self, memo: RestrictionMemo) -> None:
        self.memo = memo
        self.interp = memo.interp
        self.reads: set = set()
        self.left = PATTERN_CELLS   # a body larger than this (or circular) is not plain

    def function(self, fn: Any) -> Optional[Tuple[frozenset, frozenset]]:
        """(the variables fn's body and its callees' read, fn's parameters), or None when it does more than read."""
        try:
            self._function(fn, set())
        except _NotPlain:
            return None
        return frozenset(self.reads), frozenset(fn.required)

    def _function(self, fn: Any, visiting: set) -> None:
        from interpreter.lisp.runtime import Lambda

        if type(fn) is not Lambda or fn.kind != "EXPR" or not fn.simple or id(fn) in visiting:
            raise _NotPlain()
        visiting = visiting | {id(fn)}
        params = set(fn.required)
        for form in fn.body:
            self._form(form, params, visiting)

    def _form(self, x: Any, params: set, visiting: set) -> None:
        if type(x) is Symbol:
            name = var_name(x) or x   # ?X and =?X read X
            if name not in params:
                self.reads.add(name)
            return
        if type(x) is not Cons:
            return
        head = x.car
        if type(head) is not Symbol:
            raise _NotPlain()
        args = self._elements(x.cdr)
        if head in PURE_SPECIALS and head in self.interp.specials:
            if head == "QUOTE":
                return   # the =?X a quoted pattern reads are watched as HERE searches with it
            for a in args:
                if head == "COND":
                    if type(a) is not Cons:
                        raise _NotPlain()
                    for f in self._elements(a):
                        self._form(f, params, visiting)
                else:
                    self._form(a, params, visiting)
            return
        if head in self.interp.specials:
            raise _NotPlain()
        fn = self.interp.functions.get(head)
        if fn is not None and self.memo.pure_builtins().get(head) is fn:
            if head == "HERE" and len(args) < 2:
                self.reads.add(PRESENT)   # HERE's context defaults to PRESENT's value
        else:
            self._function(fn, visiting)
        for a in args:
            self._form(a, params, visiting)

    def _elements(self, x: Any) -> list:
        """The elements of list x, counted against the budget (a circular list runs it out)."""
        out = []
        while type(x) is Cons:
            self.left -= 1
            if self.left < 0:
                raise _NotPlain()
            out.append(x.car)
            x = x.cdr
        return out
