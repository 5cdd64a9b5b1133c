"""CONNIVER pattern matching: one-way (pattern against datum) and two-way (method against goal).

Pattern syntax (thesis §6.3, Appendix II):
  ?X          binds X; if X is already bound in this match it must equal that value
  =?X         the current value of X: from the bindings, else the caller's dynamic
              environment (env.lookup); if unbound everywhere it binds like ?X
  ?           matches anything, binds nothing
  (!R ?X P)   binds X like ?X and requires (P X) to be true
Bindings are dicts keyed by the bare variable name as a Symbol ("X" for ?X).
"""

from typing import Any, Callable, Dict, Optional

from interpreter.lisp.data import CircularList, Cons, Symbol, equal, fold_cells
from interpreter.lisp.printer import show as to_str
from interpreter.lisp.errors import LispRuntimeError

BANG_R = "!R"


class _Unbound:
    """The value of a variable that has no value (distinct from NIL)."""

    __slots__ = ()

    def __repr__(self) -> str:
        return "#<UNBOUND>"


UNBOUND = _Unbound()


DESCENTS = 1024  # sublist descents of the matcher paid to the step limit at once


class MatchEnv:
    """What a match needs from the outside world: dynamic values and predicate calls."""

    def __init__(self, lookup: Optional[Callable[[Symbol], Any]] = None,
                 preds: Optional[Dict[str, Callable[[Any], Any]]] = None,
                 apply: Optional[Callable[[Any, list], Any]] = None, memo: Any = None,
                 charge: Optional[Callable[[int], None]] = None) -> None:
        self._lookup = lookup
        self.preds = preds if preds is not None else {}
        self._apply = apply
        self.memo = memo                     # a RestrictionMemo: Lisp predicates' kept answers
        # Descents into sublists, paid to the interpreter's step limit DESCENTS at a time: a
        # pattern that shares its parts is walked as a tree, and would otherwise be unbounded.
        self.charge = charge
        self.descents = 0
        # lookup(name): the dynamic value of `name`, or UNBOUND (the caller's function itself:
        # one call less on the matcher's path).
        self.lookup: Callable[[Symbol], Any] = lookup if lookup is not None else _no_value

    def test(self, pred: Any, value: Any) -> bool:
        """True when predicate `pred` (a name or callable) holds of `value` (non-NIL result)."""
        if callable(pred) and not isinstance(pred, str):
            r = pred(value)
            return r is not None and r is not False
        fn = self.preds.get(pred)
        if fn is not None:
            r = fn(value)
            return r is not None and r is not False
        if self._apply is None:
            raise LispRuntimeError(f"predicate {pred} is not defined", getattr(pred, "pos", None))
        if self.memo is not None and type(pred) is Symbol:
            return self.memo.test(pred, value)
        return self._apply(pred, [value]) is not None


def _no_value(name: Symbol) -> Any:
    """The dynamic value of a name where there are none: UNBOUND."""
    return UNBOUND


NO_ENV = MatchEnv()   # no dynamic values, no predicates of its own


def var_name(x: Any) -> Optional[Symbol]:
    """The bare variable name of ?X or =?X, else None (a lone ? is not a variable)."""
    if type(x) is Symbol and (x[:1] == "?" or x[:1] == "="):
        return bare_name(x) or None
    return None


def is_var(x: Any) -> bool:
    """True for ?X, =?X and a lone ?."""
    return type(x) is Symbol and (x[:1] == "?" or x[:2] == "=?")


def is_ground(x: Any) -> bool:
    """True if `x` holds no pattern variable (?X, =?X, a lone ?) and no (!R ...) restriction."""
    # is_var inline, along each list's cdr: the planner asks this of every goal it matches.
    # Past PATTERN_CELLS sublists, each shared cell is walked once (a shared pattern's tree
    # can be exponentially larger than its cells).
    stack = [x]
    pushed = 0
    while stack:
        y = stack.pop()
        while type(y) is Cons:
            a = y.car
            ta = type(a)
            if ta is Symbol:
                c = a[0] if a else ""
                if c == "?" or (c == "=" and a[1:2] == "?") or (c == "!" and a == "!R"):
                    return False
            elif ta is Cons:
                stack.append(a)
                pushed += 1
                if pushed == PATTERN_CELLS:
                    return not _any_atom(x, _unground_atom)
            y = y.cdr
        if type(y) is Symbol and (y[:1] == "?" or y[:2] == "=?"):
            return False
    return True


def _unground_atom(a: Any) -> bool:
    """True for an atom that makes a pattern not ground: a variable or !R."""
    return type(a) is Symbol and (a[:1] == "?" or a[:2] == "=?" or a == "!R")


def _any_atom(x: Any, test: Callable[[Any], bool]) -> bool:
    """True when `test` holds of some atom of `x`, each shared cell walked once (a DAG, not a tree)."""
    seen = set()
    stack = [x]
    while stack:
        y = stack.pop()
        if type(y) is Cons:
            if id(y) not in seen:
                seen.add(id(y))
                stack.append(y.cdr)
                stack.append(y.car)
        elif y is not None and test(y):
            return True
    return False


def restriction(p: Cons):
    """Check a (!R ?X PRED) form and return (var_symbol, pred); raise if malformed."""
    rest = p.cdr
    if (type(rest) is not Cons or type(rest.cdr) is not Cons or rest.cdr.cdr is not None):
        raise LispRuntimeError("malformed restriction: (!R ?var predicate) wants 2 arguments", p.pos)
    v = rest.car
    if not (type(v) is Symbol and v[:1] == "?" and len(v) > 1):
        raise LispRuntimeError(f"malformed restriction: {_show(v)} is not a ?variable", p.pos)
    pred = rest.cdr.car
    if pred is None or (type(pred) is Cons and pred.car != "LAMBDA") or type(pred) in (int, float):
        raise LispRuntimeError(f"malformed restriction: {_show(pred)} is not a predicate", p.pos)
    return v, pred


def _show(x: Any) -> str:
    return to_str(x)


def _atom_eq(p: Any, d: Any) -> bool:
    # data.equal on atoms: same type and same value (1 is not 1.0, FOO is not "FOO").
    return p is d or (type(p) is type(d) and p == d)


def match(pattern: Any, datum: Any, bindings: Optional[dict] = None, env: Any = None) -> Optional[dict]:
    """Match `pattern` against ground `datum`; return the extended bindings (a new dict) or None."""
    b = dict(bindings) if bindings else {}
    if env is None:
        env = MatchEnv()
    elif not isinstance(env, MatchEnv):
        env = env_for(env)
    return b if _m(pattern, datum, b, env) else None


def env_for(interp: Any) -> MatchEnv:
    """The MatchEnv of an interpreter: its CONNIVER database's (which keeps restriction answers), else a plain one."""
    db = getattr(interp, "db", None)
    env = getattr(db, "env", None)
    return env if env is not None else interp_env(interp)


def interp_env(interp: Any, memo: Any = None) -> MatchEnv:
    """A MatchEnv reading dynamic variables of, and calling predicates through, `interp` (kept answers in `memo`)."""
    from interpreter.lisp.errors import HairryError

    if type(getattr(interp, "values", None)) is dict:
        # The evaluator's shallow-binding table: one dict probe, no exception on unbound.
        def lookup(name: Symbol) -> Any:
            return interp.values.get(name, UNBOUND)
    else:
        def lookup(name: Symbol) -> Any:
            try:
                return interp.lookup(name)
            except HairryError:
                return UNBOUND
    return MatchEnv(lookup=lookup, apply=interp.apply, memo=memo, charge=getattr(interp, "charge", None))


def _m(p: Any, d: Any, b: dict, env: MatchEnv) -> bool:
    """Match loop; mutates `b`; walks lists along the cdr, recursing only into sublists."""
    while True:
        tp = type(p)
        if tp is Cons:
            car = p.car
            tc = type(car)
            if tc is Symbol:
                c = car[0] if car else ""   # an index, not a slice: no slice object made
                if c == "!" and car == BANG_R:
                    v, pred = restriction(p)
                    return _var(v, d, b, env) and env.test(pred, d)
                if type(d) is not Cons:
                    return False
                dc = d.car
                if c == "?" or (c == "=" and car[1:2] == "?"):
                    if not _var(car, dc, b, env):
                        return False
                elif not (car is dc or (type(dc) is Symbol and car == dc)):
                    return False
            else:
                if type(d) is not Cons:
                    return False
                dc = d.car
                if tc is Cons:
                    if env.charge is not None:
                        env.descents += 1
                        if env.descents == DESCENTS:
                            env.descents = 0
                            env.charge(DESCENTS)
                    if not _m(car, dc, b, env):
                        return False
                elif not (car is dc or (type(dc) is tc and car == dc)):
                    return False
            p, d = p.cdr, d.cdr
            continue
        if tp is Symbol:
            c = p[0] if p else ""
            if c == "?" or (c == "=" and p[1:2] == "?"):
                return _var(p, d, b, env)
            return p is d or (type(d) is Symbol and p == d)
        return p is d or (type(p) is type(d) and p == d)


# ?X -> (X, False), =?X -> (X, True), a lone ? -> False: a memo of a pure function, so
# that matching makes no new Symbols and slices no names.
_VARS: Dict[str, Any] = {}


def _var_key(v: Symbol) -> Any:
    """What _var needs of variable symbol v: (its bare name, whether it reads the environment), False for ?."""
    key = _VARS.get(v)
    if key is None:
        if v == "?":
            key = False
        elif v[:1] == "?":
            key = (Symbol(v[1:]), False)
        else:
            key = (Symbol(v[2:]), True)
        _VARS[v] = key
    return key


def _var(v: Symbol, d: Any, b: dict, env: MatchEnv) -> bool:
    """Match variable symbol v (?X, =?X or a lone ?) against datum d."""
    key = _VARS.get(v) or _var_key(v)   # the memo's probe inline: most names are in it
    if key is False:
        return True
    name = key[0]
    old = b.get(name, UNBOUND)
    if old is UNBOUND:
        if key[1]:
            old = env.lookup(name)
            if old is UNBOUND or type(old) is Link:
                b[name] = d
                return True
            return old is d or equal(old, d)
        b[name] = d
        return True
    if type(old) is Link:                     # a Link (from two-way matching) is unbound
        b[name] = d
        return True
    return old is d or equal(old, d)


def instantiate(pattern: Any, bindings: Optional[dict] = None, env: Any = None) -> Any:
    """Replace ?X, =?X and (!R ?X P) by X's value where bound (bindings, then env); share unchanged parts."""
    if env is not None and not isinstance(env, MatchEnv):
        env = env_for(env)
    if not bindings and (env is None or env._lookup is None):
        return pattern  # nothing to replace a variable by: _inst would give `pattern` back
    return _inst(pattern, bindings or {}, env or NO_ENV)


def var_value(name: Symbol, b: dict, env: MatchEnv) -> Any:
    """X's value (name is X): from the bindings, else env's; UNBOUND if none (or a Link)."""
    v = b.get(name, UNBOUND)
    if v is UNBOUND:
        if env._lookup is None:
            return UNBOUND
        v = env._lookup(name)
    return UNBOUND if isinstance(v, Link) else v


# ?X and =?X -> X (False for other symbols starting with ? or =): a memo of a pure
# function, so that instantiating makes no new strings and hashes none.
_INST_NAMES: Dict[str, Any] = {}


def bare_name(p: Symbol) -> Any:
    """X for the symbol ?X or =?X, False for any other symbol."""
    name = _INST_NAMES.get(p)
    if name is None:
        if p[:1] == "?" and len(p) > 1:
            name = Symbol(p[1:])
        elif p[:2] == "=?" and len(p) > 2:
            name = Symbol(p[2:])
        else:
            name = False
        _INST_NAMES[p] = name
    return name


def _inst_var(p: Symbol, b: dict, env: MatchEnv) -> Any:
    """The value of variable symbol p (?X or =?X) where bound, else p; p itself for other symbols."""
    name = _INST_NAMES.get(p) or bare_name(p)  # the memo's probe inline: most names are in it
    if name is False:
        return p
    # var_value inline: instantiate is the planner's hot path (a call here costs ~1% of a run).
    v = b.get(name, UNBOUND)
    if v is UNBOUND:
        if env._lookup is None:
            return p
        v = env._lookup(name)
    return p if v is UNBOUND or type(v) is Link else v


def _inst(p: Any, b: dict, env: MatchEnv) -> Any:
    tp = type(p)
    if tp is Symbol:
        c = p[0] if p else ""
        return _inst_var(p, b, env) if c == "?" or c == "=" else p
    if tp is not Cons:
        return p
    car = p.car
    tc = type(car)
    # Atoms in the car are handled here, not by a call each: most elements are.
    if tc is Symbol:
        # The first character before the whole name: a Symbol's == is not str's fast path.
        c = car[0] if car else ""
        if c == "!" and car == BANG_R:
            v, _ = restriction(p)
            val = var_value(bare_name(v), b, env)
            return p if val is UNBOUND else val
        new_car = _inst_var(car, b, env) if c == "?" or c == "=" else car
    elif tc is Cons:
        if env.charge is not None:   # paid to the step limit, as in _m
            env.descents += 1
            if env.descents == DESCENTS:
                env.descents = 0
                env.charge(DESCENTS)
        new_car = _inst(car, b, env)
    else:
        new_car = car
    cdr = p.cdr
    new_cdr = cdr if cdr is None else _inst(cdr, b, env)
    if new_car is car and new_cdr is cdr:
        return p
    return Cons(new_car, new_cdr, p.pos)


def pattern_vars(x: Any, out: Optional[dict] = None) -> dict:
    """Every bare variable name occurring in `x` (as ?X, =?X or inside !R), in order of appearance."""
    if out is None:
        out = {}
    stack = [x]
    while stack:
        y = stack.pop()
        if type(y) is Symbol:
            n = var_name(y)
            if n is not None and n not in out:
                out[n] = None
        elif type(y) is Cons:
            items = []
            while type(y) is Cons:
                items.append(y.car)
                y = y.cdr
            if y is not None:
                items.append(y)
            stack.extend(reversed(items))
    return out


def env_var_names(x: Any) -> set:
    """The names X of the =?X symbols anywhere in x: the values a match of x reads."""
    out = set()
    stack = [x]
    while stack:
        y = stack.pop()
        if type(y) is Cons:
            stack.append(y.car)
            stack.append(y.cdr)
        elif type(y) is Symbol and y[:2] == "=?" and len(y) > 2:
            out.add(Symbol(y[2:]))
    return out


def _names_var(x: Any) -> bool:
    """True for ?X or =?X (what var_name gives a name of), without making the name."""
    return type(x) is Symbol and (x[:1] == "?" and len(x) > 1 or x[:2] == "=?" and len(x) > 2)


def has_vars(x: Any) -> bool:
    """True when pattern_vars(x) would name a variable: some ?X or =?X occurs (a lone ? does not count)."""
    # pattern_vars without the dict and the Symbols, _names_var inline: the planner asks
    # this of every condition.  Past PATTERN_CELLS sublists, as in is_ground.
    stack = [x]
    pushed = 0
    while stack:
        y = stack.pop()
        while type(y) is Cons:
            a = y.car
            ta = type(a)
            if ta is Symbol:
                c = a[0] if a else ""
                if (c == "?" and len(a) > 1) or (c == "=" and a[1:2] == "?" and len(a) > 2):
                    return True
            elif ta is Cons:
                stack.append(a)
                pushed += 1
                if pushed == PATTERN_CELLS:
                    return _any_atom(x, _names_var)
            y = y.cdr
        if _names_var(y):
            return True
    return False


def constant_head(x: Any) -> Optional[Symbol]:
    """The constant symbol a list starts with (its predicate: no variable, no restriction), else None."""
    if type(x) is not Cons:
        return None
    p = x.car
    return p if type(p) is Symbol and not is_var(p) and p != BANG_R else None


def constant_heads(xs: Any) -> Optional[set]:
    """The constant predicates of xs; None when one of them has none (it may match anything)."""
    heads = set()
    for x in xs:
        h = constant_head(x)
        if h is None:
            return None
        heads.add(h)
    return heads


def other_predicate(pattern: Any, heads: Any) -> bool:
    """True when pattern starts with a constant symbol none of heads (a set, or None for any): it cannot match them."""
    h = constant_head(pattern)
    return h is not None and heads is not None and h not in heads


PATTERN_CELLS = 10_000  # check_pattern looks for a loop only in patterns larger than this


def check_pattern(x: Any) -> None:
    """Raise LispRuntimeError (with pos) for a malformed !R anywhere inside `x`, or a circular `x`."""
    if type(x) is not Cons:
        return
    stack = [x]   # lists only: an atom needs no check
    cells = 0
    while stack:
        y = stack.pop()
        if type(y.car) is Symbol and y.car == BANG_R:
            restriction(y)
            continue
        while type(y) is Cons:
            if type(y.car) is Cons:
                stack.append(y.car)
            y = y.cdr
            cells += 1
            # Counting, not a set of cells seen: this runs after every failed search.
            if cells == PATTERN_CELLS:
                return _check_large_pattern(x)


def _check_large_pattern(x: Any) -> None:
    """check_pattern for a large `x`: an error if it loops, else each shared cell checked once."""
    try:
        fold_cells(x, lambda a: None, lambda a, d: None)
    except CircularList:
        raise LispRuntimeError("a circular list cannot be a pattern", getattr(x, "pos", None)) from None
    seen = set()
    stack = [x]
    while stack:
        y = stack.pop()
        if type(y) is Cons and id(y) not in seen:
            seen.add(id(y))
            if type(y.car) is Symbol and y.car == BANG_R:
                restriction(y)
                continue
            stack.append(y.car)
            stack.append(y.cdr)


# ---------------------------------------------------------------- two-way matching

class Link:
    """Result of two-way matching: this variable is tied to the other side's still-unbound variable."""

    __slots__ = ("side", "name")

    def __init__(self, side: str, name: Symbol) -> None:
        self.side = side   # "method" or "goal": the side the named variable belongs to
        self.name = name

    def __eq__(self, other: Any) -> bool:
        return type(other) is Link and other.side == self.side and other.name == self.name

    def __hash__(self) -> int:
        return hash((self.side, str(self.name)))

    def lisp_repr(self) -> tuple:
        """How the printer shows it: #<LINK goal ?X>."""
        return ("LINK", f"{self.side} ?{self.name}")

    def __repr__(self) -> str:
        return f"#<LINK {self.side} ?{self.name}>"


METHOD, GOAL = "method", "goal"


class _Term:
    """A variable's value that is a structure of one side: its variables are filled in at the end."""

    __slots__ = ("term", "side")

    def __init__(self, term: Cons, side: str) -> None:
        self.term = term
        self.side = side


class _TwoWay:
    """Unification state for one two-way match; variables are (side, name) keys.

    A variable tied to a structure holding variables keeps the structure with its side (a
    _Term) and is filled in by `result`, once every variable is tied, so the order in which
    the variables inside it are bound does not matter.  Binding a variable to a structure
    that (through other bindings) holds that variable fails: it has no finite value.
    """

    def __init__(self, mb: dict, gb: dict, env: MatchEnv) -> None:
        self.store: dict = {}
        for k, v in mb.items():
            self.store[(METHOD, str(k))] = (GOAL, str(v.name)) if type(v) is Link and v.side == GOAL else v
        for k, v in gb.items():
            self.store[(GOAL, str(k))] = (METHOD, str(v.name)) if type(v) is Link and v.side == METHOD else v
        self.env = env
        self.checks: list = []
        self.seen: dict = {}
        self.filled: dict = {}   # id(_Term) -> its filled-in value, each made once

    def deref(self, key: tuple):
        """Follow links; return (key, UNBOUND) for an unbound root or (None, value)."""
        hops = 0
        while True:
            v = self.store.get(key, UNBOUND)
            if type(v) is tuple:
                key = v
                hops += 1
                if hops > 1000:
                    return key, UNBOUND
                continue
            if v is UNBOUND or type(v) is Link:
                return key, UNBOUND
            return None, v

    def term(self, t: Any, side: str):
        """Classify: ('any',), ('var', key), ('const', value)."""
        if type(t) is Symbol:
            if t[:1] == "?":
                if len(t) == 1:
                    return ("any", None)
                return ("var", (side, t[1:]))
            if t[:2] == "=?" and len(t) > 2:
                key = (side, t[2:])
                if side == GOAL and key not in self.store:
                    v = self.env.lookup(Symbol(t[2:]))
                    if v is not UNBOUND:
                        return ("const", v)
                return ("var", key)
        elif type(t) is Cons and type(t.car) is Symbol and t.car == BANG_R:
            v, pred = restriction(t)
            key = (side, v[1:])
            self.checks.append((key, pred, t))
            return ("var", key)
        return ("const", t)

    def unify(self, a: Any, sa: Optional[str], b: Any, sb: Optional[str]) -> bool:
        """Unify term a of side sa with term b of side sb (side None means ground data)."""
        while True:
            ka, va = self.term(a, sa) if sa else ("const", a)
            kb, vb = self.term(b, sb) if sb else ("const", b)
            if ka == "any" or kb == "any":
                return True
            if ka == "const" and va is not a:
                a, sa = va, None      # a =?X read from the environment: ground data
            if kb == "const" and vb is not b:
                b, sb = vb, None
            if ka == "var":
                self.seen[va] = None
                ra, xa = self.deref(va)
            else:
                ra, xa = None, va
            if kb == "var":
                self.seen[vb] = None
                rb, xb = self.deref(vb)
            else:
                rb, xb = None, vb
            if ka == "var" and kb == "var":
                if ra is not None and rb is not None:
                    if ra != rb:
                        self.store[ra] = rb
                    return True
                if ra is not None:
                    return self.bind(ra, xb)
                if rb is not None:
                    return self.bind(rb, xa)
                a, sa = _unpack(xa)   # both bound: unify their values
                b, sb = _unpack(xb)
                continue
            if ka == "var":
                if ra is not None:
                    return self.bind(ra, self.value(b, sb))
                a, sa = _unpack(xa)   # bound: unify its value with b
                continue
            if kb == "var":
                if rb is not None:
                    return self.bind(rb, self.value(a, sa))
                b, sb = _unpack(xb)
                continue
            # Both constants (possibly structured, possibly with variables inside).
            if type(a) is Cons:
                if type(b) is not Cons:
                    return False
                if not self.unify(a.car, sa, b.car, sb):
                    return False
                a, b = a.cdr, b.cdr
                continue
            if type(b) is Cons:
                return False
            return _atom_eq(a, b)

    def value(self, t: Any, side: Optional[str]) -> Any:
        """The value a variable takes when tied to t: t itself, or a _Term if t holds variables."""
        if side is None or type(t) is not Cons or not has_vars(t):
            return t
        return _Term(t, side)

    def bind(self, root: tuple, v: Any) -> bool:
        """Give the unbound variable `root` the value v; False if v holds root (no finite value)."""
        if type(v) is _Term and self.occurs(root, v):
            return False
        self.store[root] = v
        return True

    def occurs(self, root: tuple, v: "_Term") -> bool:
        """True when `root` is among the variables of v, following the values of bound ones."""
        stack = [v]
        walked = {id(v)}
        while stack:
            t = stack.pop()
            cells = [t.term]
            while cells:
                y = cells.pop()
                if type(y) is Cons:
                    cells.append(y.car)
                    cells.append(y.cdr)
                    continue
                key = self.var_key(y, t.side)
                if key is None:
                    continue
                r, val = self.deref(key)
                if r == root:
                    return True
                if type(val) is _Term and id(val) not in walked:
                    walked.add(id(val))
                    stack.append(val)
        return False

    def var_key(self, t: Any, side: str) -> Optional[tuple]:
        """The key of variable symbol t of `side`, None for a non-variable or a =?X the environment gives."""
        if type(t) is not Symbol:
            return None
        if t[:1] == "?":
            return (side, t[1:]) if len(t) > 1 else None
        if t[:2] == "=?" and len(t) > 2:
            key = (side, t[2:])
            if side == GOAL and key not in self.store and self.env.lookup(Symbol(t[2:])) is not UNBOUND:
                return None
            return key
        return None

    def resolve(self, v: Any) -> Any:
        """A bound value with the variables of its structure filled in (unbound ones stay as written)."""
        if type(v) is not _Term:
            return v
        done = self.filled.get(id(v))
        if done is None:
            done = self.filled[id(v)] = (self.fill(v.term, v.side),)
        return done[0]

    def fill(self, t: Any, side: str) -> Any:
        """Term t of `side` with each bound variable replaced by its resolved value; shares unchanged parts."""
        if type(t) is Symbol:
            if t[:2] == "=?" and len(t) > 2 and side == GOAL and (side, t[2:]) not in self.store:
                env_value = self.env.lookup(Symbol(t[2:]))
                if env_value is not UNBOUND:
                    return env_value
            key = self.var_key(t, side)
            if key is None:
                return t
            root, val = self.deref(key)
            return t if root is not None else self.resolve(val)
        if type(t) is not Cons:
            return t
        if type(t.car) is Symbol and t.car == BANG_R:
            v, _ = restriction(t)
            root, val = self.deref((side, v[1:]))
            return t if root is not None else self.resolve(val)
        cells = []               # along the cdr without recursion; only cars recurse
        y = t
        while type(y) is Cons and not (type(y.car) is Symbol and y.car == BANG_R and y is not t):
            cells.append(y)
            y = y.cdr
        out = self.fill(y, side) if y is not None else None
        changed = out is not y
        for c in reversed(cells):
            car = self.fill(c.car, side)
            if changed or car is not c.car:
                out = Cons(car, out, c.pos)
                changed = True
            else:
                out = c
        return out

    def result(self, mb: dict, gb: dict):
        """Check deferred restrictions, then build the two sides' binding dicts."""
        for key, pred, form in self.checks:
            root, val = self.deref(key)
            if root is None and not self.env.test(pred, self.resolve(val)):
                return None
        out_m, out_g = dict(mb), dict(gb)
        keys = list(self.store) + [k for k in self.seen if k not in self.store]
        for key in keys:
            side, name = key
            root, val = self.deref(key)
            target = out_m if side == METHOD else out_g
            if root is None:
                target[Symbol(name)] = self.resolve(val)
            elif root != key:
                target[Symbol(name)] = Link(root[0], Symbol(root[1]))
                # Show the tie on both sides: the root names one variable that shares it.
                back = out_m if root[0] == METHOD else out_g
                if root[0] != side and root[1] not in back:
                    back[Symbol(root[1])] = Link(side, Symbol(name))
        return out_m, out_g


def _unpack(v: Any):
    """A bound value as a term to unify: (structure, its side) for a _Term, (v, None) for data."""
    return (v.term, v.side) if type(v) is _Term else (v, None)


def match_two_way(method_pattern: Any, goal: Any, method_bindings: Optional[dict] = None,
                  goal_bindings: Optional[dict] = None, env: Any = None):
    """Unify a method's pattern with a goal that may carry variables of its own.

    Returns (method_bindings, goal_bindings) as new dicts, or None.  A variable left unbound
    on one side but tied to an unbound variable of the other holds a `Link`.  Restrictions
    (!R ?X P) are tested when X ends up with a value and skipped when it stays unbound.
    """
    if env is None:
        env = NO_ENV
    elif not isinstance(env, MatchEnv):
        env = env_for(env)
    mb = method_bindings or {}
    gb = goal_bindings or {}
    st = _TwoWay(mb, gb, env)
    if not st.unify(method_pattern, METHOD, goal, GOAL):
        return None
    return st.result(mb, gb)
