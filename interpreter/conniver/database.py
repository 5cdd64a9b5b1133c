"""The CONNIVER database of one interpreter: named contexts, items, methods and frames.

Possibilities lists are ordinary Lisp lists, so Lisp can inspect and edit them:
  (POSSIBILITIES (FACT item alist) ... (METHOD name alist goal-alist) ...)
alist is ((?X . value) ...) keyed by ?-symbols; for a METHOD entry it holds the method's
bindings and goal-alist the bindings the goal's own variables got from the method pattern.
"""

from typing import Any, List, Optional, Tuple

from interpreter.lisp.builtins.lists import _elements
from interpreter.lisp.data import Cons, Symbol, from_iter, lisp_list
from interpreter.lisp.printer import show as to_str
from interpreter.lisp.errors import LispRuntimeError
from interpreter.conniver.contexts import ABSENT, NOKEY, Context, Layer, atom_key, item_key
from interpreter.conniver.frames import Frames, alist_to_dict, dict_to_alist
from interpreter.conniver.matcher import UNBOUND, Link, MatchEnv, _m, bare_name, check_pattern, instantiate, is_ground, \
    interp_env, match, match_two_way
from interpreter.conniver.methods import Method, MethodTable, is_method_form
from interpreter.conniver.restrictions import RestrictionMemo

POSSIBILITIES, FACT, METHOD = Symbol("POSSIBILITIES"), Symbol("FACT"), Symbol("METHOD")


# Database.search's modes (0 all items, 1 predicate, 2-4 first to third argument) as
# Layer.bucket_marks's index numbers.
_INDEX_OF_MODE = (4, 0, 1, 2, 3)


def _pos(x: Any):
    return getattr(x, "pos", None)


def _show(x: Any) -> str:
    return repr(x) if isinstance(x, (Context, Layer)) else to_str(x)


class Database:
    """Contexts (INITIAL and PRESENT made at start), methods and frames of one Lisp world."""

    def __init__(self, interp: Any = None, preds: Optional[dict] = None) -> None:
        self.interp = interp
        # While a restriction test runs to be kept (restrictions.py): what it reads.
        self.reads = None
        # Called as on_lookup(pattern, ctx, answers) after every search, when set: the
        # planner's trace of database lookups (None: no cost but the test).
        self.on_lookup = None
        self.env = interp_env(interp, RestrictionMemo(interp)) if interp is not None else MatchEnv(preds=preds)
        if preds and interp is not None:
            self.env.preds.update(preds)
        self.contexts: dict = {}
        self.table = MethodTable()
        self.frames = Frames()
        self.name_context("INITIAL", Context(name="INITIAL"))
        self.name_context("PRESENT", Context(name="PRESENT"))

    # ------------------------------------------------------------ contexts

    def named(self, name: str) -> Context:
        """The context registered under `name` (INITIAL, PRESENT, ...)."""
        ctx = self.contexts.get(name)
        if ctx is None:
            raise LispRuntimeError(f"no context named {_show(name)}", _pos(name))
        return ctx

    def name_context(self, name: str, ctx: Context) -> Context:
        """Register `ctx` under `name` (naming it too, if it has no name yet)."""
        ctx = self.context(ctx)
        if ctx.name is None:
            ctx.name = str(name)
        self.contexts[str(name)] = ctx
        return ctx

    def context(self, x: Any, form: Any = None) -> Context:
        """`x` as a context (a Context, or the name of a registered one); else a positioned error."""
        if type(x) is Context:
            return x
        if self.reads is not None:
            self.reads.impure()  # the registry of names is not watched
        if type(x) is Symbol and str(x) in self.contexts:
            return self.contexts[str(x)]
        raise LispRuntimeError(f"{_show(x)} is not a context", _pos(x) or _pos(form))

    def push_context(self, ctx: Any) -> Context:
        """A new context: a fresh layer in front of `ctx`'s layers (shared, not copied)."""
        return self.context(ctx).push()

    # ------------------------------------------------------------ items

    def add(self, item: Any, where: Any = None) -> Any:
        """ADD: file a method under a class, or add an item to a context (running IF-ADDED)."""
        if is_method_form(item):
            if where is None or type(where) is not Symbol:
                raise LispRuntimeError(
                    f"method {to_str(item.cdr.car if type(item.cdr) is Cons else None)} filed under "
                    f"no class: ADD of an {item.car} form wants a class symbol (TO, UNKNOWN), "
                    f"got {_show(where) if where is not None else 'none'}", item.pos)
            self.file_method(item, where)
            return item
        if type(item) is not Cons:
            # Facts are lists (thesis 6.9); an atom would be kept but no pattern could find it.
            raise LispRuntimeError(f"ADD: a database item must be a list, not {_show(item)}")  # at the ADD form
        ctx = self.context(where, item)
        key = item_key(item)
        if ctx.contains_key(key):
            return item
        ctx.top()._mark(item, item, key)
        if self.table.has_kind("IF-ADDED"):
            self._run_demons("IF-ADDED", item)
        return item

    def remove(self, item: Any, where: Any = None) -> Any:
        """REMOVE: mark `item` absent in `where`'s front layer; run IF-REMOVED if it was visible."""
        ctx = self.context(where, item)
        key = item_key(item)
        was = ctx.contains_key(key)
        ctx.top()._mark(item, ABSENT, key)
        if not was:
            return None
        if self.table.has_kind("IF-REMOVED"):
            self._run_demons("IF-REMOVED", item)
        return item

    def _run_demons(self, kind: str, item: Any) -> None:
        pk = atom_key(item.car) if type(item) is Cons else NOKEY
        for m in self.table.candidates(kind, None, pk):
            b = match(m.pattern, item, None, self.env)
            if b is not None:
                self.run_method(m, b)

    def _index(self, pattern: Any, bindings: Optional[dict]):
        """(mode, key) of the index bucket to search for `pattern`: Database.search's modes.

        Mode 0: every item (the predicate is variable); 1: by predicate, key pk; 2-4: by
        (pk, k), k the key of the first constant argument among the first three."""
        if type(pattern) is not Cons:
            return 0, None
        pk = self._const_key(pattern.car, bindings)
        if pk is NOKEY:
            return 0, None
        cell = pattern.cdr
        for mode in (2, 3, 4):
            if type(cell) is not Cons:
                break
            k = self._const_key(cell.car, bindings)
            if k is not NOKEY:
                return mode, (pk, k)
            cell = cell.cdr
        return 1, pk

    def _const_key(self, x: Any, bindings: Optional[dict]) -> Any:
        """The index key of pattern element `x`: its own, or a bound =?X's value's; NOKEY where it varies."""
        t = type(x)
        if t is Symbol:
            c = x[0] if x else ""   # an index, not a slice: no slice object made
            if c == "?":
                return NOKEY
            if c == "=" and x[1:2] == "?":
                name = bare_name(x)
                v = bindings.get(name, UNBOUND) if bindings else UNBOUND
                if v is UNBOUND:
                    v = self.env.lookup(name)
                return NOKEY if v is UNBOUND or type(v) is Link else atom_key(v)
            return x
        if t is Cons:
            return NOKEY
        return atom_key(x)

    def search(self, pattern: Any, ctx: Any, bindings: Optional[dict] = None,
               first: bool = False) -> List[Tuple[Any, dict]]:
        """(item, bindings) for every visible item matching `pattern` (only the first if `first`)."""
        if type(ctx) is not Context:
            ctx = self.context(ctx, pattern)
        mode, key = self._index(pattern, bindings)
        env = self.env
        b0 = bindings or {}
        out = []
        layers = ctx.layers
        # Inline of Context.candidates: this loop is the planner's hot path.
        seen = set() if len(layers) > 1 else None
        if self.reads is not None:
            self.reads.note(ctx, _INDEX_OF_MODE[mode], key, pattern)
        for layer in layers:
            bucket = (layer.by_arg.get(key) if mode == 2 else layer.by_pred.get(key) if mode == 1
                      else layer.by_arg2.get(key) if mode == 3 else layer.by_arg3.get(key) if mode == 4
                      else layer.entries)
            if not bucket:
                continue
            for k, item in bucket.items():
                if seen is not None:
                    if k in seen:
                        continue
                    seen.add(k)
                if item is ABSENT:
                    continue
                b = dict(b0) if b0 else {}
                if _m(pattern, item, b, env):
                    out.append((item, b))
                    if first:
                        if self.on_lookup is not None:
                            self.on_lookup(pattern, ctx, out)
                        return out
        if not out:
            # A successful match has visited every !R; a failed search checks the pattern here.
            check_pattern(pattern)
        if self.on_lookup is not None:
            self.on_lookup(pattern, ctx, out)
        return out

    def here(self, pattern: Any, ctx: Any, bindings: Optional[dict] = None) -> Optional[dict]:
        """First match of `pattern` in `ctx`: its bindings (bare names), or None."""
        r = self.search(pattern, ctx, bindings, first=True)
        return r[0][1] if r else None

    def here_item(self, pattern: Any, ctx: Any, bindings: Optional[dict] = None):
        """First match of `pattern` in `ctx` as (item, bindings), or None."""
        r = self.search(pattern, ctx, bindings, first=True)
        return r[0] if r else None

    def getall(self, pattern: Any, ctx: Any, bindings: Optional[dict] = None) -> List[Tuple[Any, dict]]:
        """Every match of `pattern` in `ctx` as (item, bindings)."""
        return self.search(pattern, ctx, bindings)

    def getall_lisp(self, pattern: Any, ctx: Any, bindings: Optional[dict] = None) -> Any:
        """GETALL's Lisp shape: (POSSIBILITIES (FACT item alist) ...)."""
        return Cons(POSSIBILITIES, from_iter(fact_entry(i, b) for i, b in self.getall(pattern, ctx, bindings)))

    # ------------------------------------------------------------ methods

    def file_method(self, form: Any, cls: Any) -> Method:
        """File a method form (IF-NEEDED / IF-ADDED / IF-REMOVED) under class `cls`."""
        if not is_method_form(form):
            raise LispRuntimeError(f"{to_str(form)} is not an IF-NEEDED, IF-ADDED or IF-REMOVED form",
                                   _pos(form))
        return self.table.file(form, cls)

    def methods(self, cls: Any, kind: Optional[str] = None) -> List[Method]:
        """Methods filed under `cls` (optionally of one kind)."""
        return self.table.of_class(cls, kind)

    def method(self, name: Any) -> Optional[Method]:
        """The method named `name`, or None."""
        return self.table.by_name.get(name)

    def matching_methods(self, cls: Any, goal: Any, bindings: Optional[dict] = None,
                         kind: str = "IF-NEEDED", goal_side: bool = False) -> list:
        """Methods of `cls` (None = every class) whose pattern two-way matches `goal`.

        Returns [(Method, method_bindings)], or with goal_side=True
        [(Method, method_bindings, goal_bindings)].
        """
        pk = self._const_key(goal.car, bindings) if type(goal) is Cons else NOKEY
        out = []
        ground = not bindings and is_ground(goal)
        env = self.env
        for m in self.table.candidates(kind, cls, pk):
            if ground and m.one_way:
                # The hot case (an unknown theorem on a ground fact): a one-way match.
                b = {}
                if _m(m.pattern, goal, b, env):
                    out.append((m, b, {}) if goal_side else (m, b))
                continue
            r = match_two_way(m.pattern, goal, None, bindings, env)
            if r is not None:
                out.append((m, r[0], r[1]) if goal_side else (m, r[0]))
        return out

    def run_method(self, method: Method, bindings: Optional[dict] = None, around: Optional[dict] = None) -> Any:
        """Evaluate a method's body with `around` bound, every ?var bound fresh to NIL, then `bindings`."""
        interp = self.interp
        if interp is None:
            raise LispRuntimeError(f"method {method.name}: no interpreter to run its body", _pos(method.form))
        frame = dict(around) if around else {}
        frame.update(method.fresh)
        for k, v in (bindings or {}).items():
            frame[k if type(k) is Symbol else Symbol(str(k))] = None if type(v) is Link else v
        result = None
        saved = interp.bind(frame.items())  # bind/unbind directly: no context-manager generator
        try:
            code = method.code if method.code_epoch == interp.code_epoch else interp.body_code(method, method.body_forms)
            for c in code:
                result = c()
        finally:
            interp.unbind(saved)
        return result

    def invoke(self, method: Method, bindings: Optional[dict] = None) -> Any:
        """Run a code body, or return a data body instantiated with `bindings`."""
        if method.is_code(self.interp):
            return self.run_method(method, bindings)
        return instantiate(method.body, {k: v for k, v in (bindings or {}).items() if type(v) is not Link})

    # ------------------------------------------------------------ possibilities

    def fetch(self, pattern: Any, ctx: Any, cls: Any = None, bindings: Optional[dict] = None) -> Any:
        """FETCH: (POSSIBILITIES (FACT ...) ... (METHOD name alist goal-alist) ...), facts first."""
        entries = [fact_entry(i, b) for i, b in self.getall(pattern, ctx, bindings)]
        for m, mb, gb in self.matching_methods(cls, pattern, bindings, goal_side=True):
            entries.append(lisp_list(METHOD, m.name, dict_to_alist(_values(mb)),
                                     dict_to_alist(_values(gb, bindings))))
        return Cons(POSSIBILITIES, from_iter(entries))

    def try_next(self, poss: Any, setq=None) -> Any:
        """TRY-NEXT: pop the first possibility; a fact binds its alist and returns the item,
        a method runs (code) or returns its instantiated data body.  NIL when none is left."""
        if poss is None:
            return None
        if type(poss) is not Cons or poss.car != POSSIBILITIES or not (poss.cdr is None or type(poss.cdr) is Cons):
            raise LispRuntimeError(f"{_show(poss)} is not a possibilities list", _pos(poss))
        entry = poss.cdr
        if entry is None:
            return None
        if self.interp is not None:
            self.interp.note_write(poss)
            self.interp.mutations += 1
        poss.cdr = entry.cdr
        entry = entry.car
        if setq is None:
            setq = self.interp.setq if self.interp is not None else (lambda s, v: None)
        parts = _elements("TRY-NEXT", entry) if type(entry) is Cons else ()
        if len(parts) < 2 or entry.car not in (FACT, METHOD):
            raise LispRuntimeError(f"bad possibility {_show(entry)}: want (FACT item alist) "
                                   f"or (METHOD name alist)", _pos(entry))
        alist = alist_to_dict(parts[2]) if len(parts) > 2 else {}
        if entry.car == FACT:
            for k, v in alist.items():
                setq(k, v)
            return parts[1]
        m = self.method(parts[1])
        if m is None:
            raise LispRuntimeError(f"no method named {_show(parts[1])}", _pos(entry))
        for k, v in (alist_to_dict(parts[3]) if len(parts) > 3 else {}).items():
            setq(k, v)
        return self.invoke(m, alist)


def _values(d: dict, exclude: Optional[dict] = None) -> dict:
    """Bindings without Links (and without those already given in `exclude`)."""
    return {k: v for k, v in d.items() if type(v) is not Link and not (exclude and k in exclude)}


def fact_entry(item: Any, bindings: dict) -> Any:
    """(FACT item ((?X . value) ...))."""
    return lisp_list(FACT, item, dict_to_alist(bindings))


def entries(poss: Any) -> list:
    """The entries of a possibilities list as a Python list."""
    return [] if poss is None or poss.cdr is None else list(poss.cdr)
