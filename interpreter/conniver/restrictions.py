"""Restriction tests kept while what they read stays as it was.

A pattern's (!R ?X PRED) calls the Lisp predicate PRED on each datum it meets, and the
planner meets the same few objects thousands of times a run: (BOX? BOX3) is
(HERE (LIST 'TYPE X 'OBJECT) INITIAL) every time.  A RestrictionMemo gives PRED's answer
for a datum again without running it when PRED is a plain function whose body only reads:
constants, its parameters, variables, the built-ins of PURE_FUNCTIONS (HERE among them),
the special forms of PURE_SPECIALS, and other such functions.  The answer is kept while

* PRED and every function its body calls are the same objects as when it ran,
* every variable the body reads (besides its parameters) has the same value, and
* every database bucket its HERE searched has had no mark since (Layer.bucket_marks).

A run that sets variables (a HERE whose pattern binds some) or names a context by a
symbol is not kept; a predicate that is not plain in this sense runs every time.
"""

from typing import Any, Optional, Tuple

from ..data import Cons, Symbol
from .contexts import item_key
from .matcher import UNBOUND, env_var_names, var_name

PURE_FUNCTIONS = ("HERE", "LIST", "CONS", "CAR", "CDR", "CAAR", "CADR", "CDAR", "CDDR",
                  "CADDR", "EQ", "EQUAL", "NULL", "NOT", "ATOM", "MEMQ", "MEMBER", "ASSQ",
                  "NUMBERP", "SYMBOLP", "LISTP")
PURE_SPECIALS = ("QUOTE", "AND", "OR", "COND", "IF", "WHEN", "UNLESS", "PROGN")
PRESENT = Symbol("PRESENT")


class Reads:
    """What one kept test has read: the buckets it searched, and whether it did anything else."""

    __slots__ = ("seen", "pure")

    def __init__(self) -> None:
        self.seen: list = []   # (context, its layers, index, bucket, each layer's marks)
        self.pure = True

    def note(self, ctx: Any, index: int, bucket: Any) -> None:
        """Database.search is reading bucket `bucket` of index `index` in each layer of ctx."""
        layers = tuple(ctx.layers)
        self.seen.append((ctx, layers, index, bucket, tuple(l.bucket_marks(index, bucket) for l in layers)))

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
        self.kept: dict = {}    # (pred, datum's item_key) -> (fn, callees, variables, reads, answer)
        self.plans: dict = {}   # id(Lambda) -> (Lambda, (callee names, variable names) or None)
        self.pure: Optional[dict] = None  # name -> the Builtin installed under it, when first needed

    def test(self, pred: Symbol, datum: Any) -> bool:
        """(PRED datum) is true: the kept answer when it still holds, else PRED's run (kept if it may be)."""
        interp = self.interp
        fn = interp.functions.get(pred)
        deps = self._deps(fn)
        if deps is None:
            return interp.apply(pred, [datum]) is not None
        key = (pred, item_key(datum))
        db = interp.db
        outer = db.reads
        hit = self.kept.get(key)
        if hit is not None and self._holds(hit, fn):
            if outer is not None:
                outer.seen.extend(hit[3])
            return hit[4]
        values = interp.values
        variables = tuple((s, values.get(s, UNBOUND)) for s in deps[1])
        reads = db.reads = Reads()
        try:
            answer = interp.apply(pred, [datum]) is not None
        finally:
            db.reads = outer
        if outer is not None:
            outer.seen.extend(reads.seen)
            if not reads.pure:
                outer.impure()
        if reads.pure:
            callees = tuple((n, interp.functions.get(n)) for n in deps[0])
            self.kept[key] = (fn, callees, variables, reads.seen, answer)
        else:
            self.kept.pop(key, None)
        return answer

    def _holds(self, hit: tuple, fn: Any) -> bool:
        """True when nothing a kept answer rests on has changed."""
        if hit[0] is not fn:
            return False
        functions, values = self.interp.functions, self.interp.values
        for n, f in hit[1]:
            if functions.get(n) is not f:
                return False
        for s, v in hit[2]:
            if values.get(s, UNBOUND) is not v:
                return False
        return _unchanged(hit[3])

    def _deps(self, fn: Any) -> Optional[Tuple[frozenset, frozenset]]:
        """(callee names, variable names) of a plain function, or None when it may not be kept."""
        hit = self.plans.get(id(fn))
        if hit is not None and hit[0] is fn:
            return hit[1]
        deps = _Analysis(self).function(fn, set())
        self.plans[id(fn)] = (fn, deps)
        return deps

    def pure_builtins(self) -> dict:
        """The Builtins of PURE_FUNCTIONS as this interpreter installed them."""
        if self.pure is None:
            from ..evaluator import Builtin

            self.pure = {n: f for n in PURE_FUNCTIONS
                         if type(f := self.interp.functions.get(Symbol(n))) is Builtin}
        return self.pure


class _NotPlain(Exception):
    """The function does something other than read."""


class _Analysis:
    """Reads a function's body: the functions it calls and the variables it reads, if it only reads."""

    def __init__(self, memo: RestrictionMemo) -> None:
        self.memo = memo
        self.interp = memo.interp
        self.calls: set = set()
        self.reads: set = set()

    def function(self, fn: Any, visiting: set) -> Optional[Tuple[frozenset, frozenset]]:
        """The (calls, reads) of fn, or None."""
        try:
            self._function(fn, visiting)
        except _NotPlain:
            return None
        return frozenset(self.calls), frozenset(self.reads)

    def _function(self, fn: Any, visiting: set) -> None:
        from ..evaluator import Lambda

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
        args = list(x.cdr) if type(x.cdr) is Cons else []
        if head in PURE_SPECIALS and head in self.interp.specials:
            if head == "QUOTE":
                self._quoted(x.cdr.car if type(x.cdr) is Cons else None, params)
                return
            for a in args:
                if head == "COND":
                    if type(a) is not Cons:
                        raise _NotPlain()
                    for f in a:
                        self._form(f, params, visiting)
                else:
                    self._form(a, params, visiting)
            return
        if head in self.interp.specials:
            raise _NotPlain()
        fn = self.interp.functions.get(head)
        pure = self.memo.pure_builtins()
        if fn is not None and pure.get(head) is fn:
            self.calls.add(head)
            if head == "HERE" and len(args) < 2:
                self.reads.add(PRESENT)   # HERE's context defaults to PRESENT's value
        else:
            self._function(fn, visiting)
            self.calls.add(head)
        for a in args:
            self._form(a, params, visiting)

    def _quoted(self, datum: Any, params: set) -> None:
        """A quoted pattern reads the value of each =?X in it."""
        self.reads.update(env_var_names(datum) - params)
