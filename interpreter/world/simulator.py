"""The simulated real world: ground facts the robot observes and changes by acting.

In the thesis the real world is the person at the terminal: the robot asks
"IS fact ?" and executes actions (sections 5 and 8).  A `World` stands in for
that person.  It holds the floor plan's ground facts plus a world file's
(domains/worlds/*.lisp: what the person would answer "yes" to), answers questions
from them, and carries out an action by the operator whose ACTION form it
instantiates: the preconditions must hold in the world, then DELETION and ADDITION
are applied (STRIPS-style, as Appendix II gives them).

The machinery knows nothing of boxes and rooms: the operators come from the domain
file, and the check that a world file agrees with its floor plan, and the facts a
world file leaves unsaid, come from the domain's declaration (docs/domains.md).
"""

from typing import Any, Dict, Iterable, Iterator, List, NamedTuple, Optional, Tuple

from interpreter.conniver.matcher import MatchEnv, instantiate, is_ground, is_var, match
from interpreter.lisp.data import Cons, Symbol, lisp_list
from interpreter.lisp.errors import InputDataError
from interpreter.lisp.printer import to_string
# The operators and the refusal of an action are the planner's: the world carries
# out the actions of the operators the planner reads from the domain.
from interpreter.planner.operators import ActionRefused, Operator, elements as _elements, is_sym as _is_sym

# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------


class WorldError(InputDataError):
    """A world file that cannot be used: malformed, or contradicting the floor plan (exit 65)."""


# ---------------------------------------------------------------------------
# The world
# ---------------------------------------------------------------------------


class Applied(NamedTuple):
    """What `World.execute` did: the operator applied and the bindings of its variables."""

    operator: Operator
    bindings: dict


class World:
    """The facts of the real world of one run, changed only by executed actions."""

    def __init__(self, facts: Iterable[Any] = ()) -> None:
        # predicate -> facts with it, as an insertion-ordered set (a dict), so that
        # the search over facts is in a fixed order.
        self._facts: Dict[Any, Dict[Any, None]] = {}
        # (predicate, first argument) -> the facts with both, in the same order: a pattern
        # whose first argument is a symbol looks at those alone (CONNECTS on a large floor plan).
        self._by_first: Dict[Tuple[Any, Any], Dict[Any, None]] = {}
        self.observations: List[Tuple[Any, bool]] = []
        self.executed: List[Any] = []
        for fact in facts:
            self._insert(fact)

    # -- building ------------------------------------------------------------

    @classmethod
    def from_file(cls, path, floor_facts: Iterable[Any], vocabulary: Any = None) -> "World":
        """Read the world file at `path` (one ground fact a form) on top of the floor plan's facts."""
        from interpreter.lisp.paths import read_input
        return cls.from_text(read_input(str(path), "world file"), floor_facts, str(path), vocabulary)

    @classmethod
    def from_text(cls, text: str, floor_facts: Iterable[Any], file: str = "<string>",
                  vocabulary: Any = None) -> "World":
        """Read a world from its text; see `from_file`."""
        from interpreter.lisp.reader import read_all
        return cls.from_facts(read_all(text, file), floor_facts, vocabulary)

    @classmethod
    def from_facts(cls, world_facts: Iterable[Any], floor_facts: Iterable[Any], vocabulary: Any = None) -> "World":
        """The world of the floor plan plus `world_facts` and the declared defaults; refuse one that contradicts them."""
        # vocabulary: the domain's declaration (Domain.vocabulary); None reads the default domain's.
        floor, listed = list(floor_facts), list(world_facts)
        plan = _FloorPlan(floor, vocabulary if vocabulary is not None else default_vocabulary())
        plan.check(listed)
        return cls(floor + listed + plan.defaults_for(listed))

    # -- looking -------------------------------------------------------------

    def facts(self) -> List[Any]:
        """Every fact now true, grouped by predicate."""
        return [f for group in self._facts.values() for f in group]

    def holds(self, fact: Any) -> bool:
        """True if `fact` is true now; a pattern (with ?, ?X) holds if some fact matches it."""
        if _is_ground(fact):
            return fact in self._facts.get(_head(fact), ())
        return next(self._matches(fact, {}), None) is not None

    def observe(self, fact: Any) -> bool:
        """Answer the robot's question "IS fact ?" (section 5: observing is asking), and log it."""
        answer = self.holds(fact)
        self.observations.append((fact, answer))
        return answer

    # -- acting --------------------------------------------------------------

    def execute(self, action: Any, operators: Iterable[Operator], interp: Any = None) -> Applied:
        """Carry out `action` by the first operator it instantiates whose preconditions hold, else refuse it."""
        # E.g. (GOTHRUDR D4-7 R7) by TO-IRR.  With `interp` (an Interpreter holding the
        # domain) the goal pattern's restrictions, such as (!R ?BX BOX?), are checked too,
        # and those in preconditions and deletions can be; without it only the
        # preconditions guard an action, and a restriction in them is an error.
        pos = getattr(action, "pos", None)
        candidates = [(op, b) for op in operators
                      if (b := _bind_action(op, action, interp)) is not None]
        if not candidates:
            raise ActionRefused(f"no operator has the action {_show(action)}", pos)
        failures = []
        for op, bindings in candidates:
            found, failed = self._satisfy(op.preconditions, bindings, interp)
            if found is not None:
                self._apply(op, found, interp)
                self.executed.append(action)
                return Applied(op, found)
            failures.append((op, failed))
        op, (rank, cond) = failures[0]
        raise ActionRefused(
            f"cannot execute {_show(action)}: precondition ({rank}. {_show(cond)}) of {op.name} "
            "does not hold", pos)

    def _satisfy(self, conds, bindings, interp: Any = None) -> Tuple[Optional[dict], Optional[Tuple[int, Any]]]:
        """Bindings satisfying every condition in order (backtracking), or None and the deepest failure."""
        deepest: List[Any] = [-1, None]

        def solve(i: int, b: dict) -> Optional[dict]:
            """Bindings satisfying conds[i:] as well, trying each matching fact in turn."""
            if i == len(conds):
                return b
            rank, cond = conds[i]
            for extended in self._matches(cond, b, interp):
                result = solve(i + 1, extended)
                if result is not None:
                    return result
            if i > deepest[0]:
                deepest[0], deepest[1] = i, (rank, _instantiate(cond, b))
            return None

        return solve(0, dict(bindings)), deepest[1]

    def _apply(self, op: Operator, bindings: dict, interp: Any = None) -> None:
        """Remove every fact matching a DELETION pattern, then add each ADDITION fact."""
        additions = [_instantiate(form, bindings) for _, form in op.additions]
        for fact in additions:
            if not _is_ground(fact):
                raise ActionRefused(f"operator {op.name} would add {_show(fact)}, which has unbound variables",
                                    getattr(fact, "pos", None))
        for _, pattern in op.deletions:
            for fact in [f for f in self._candidates(pattern, bindings)
                         if _match(pattern, f, bindings, interp) is not None]:
                self._delete(fact)
        for fact in additions:
            self._insert(fact)

    # -- the fact store --------------------------------------------------------

    def _insert(self, fact: Any) -> None:
        """Make `fact` true."""
        self._facts.setdefault(_head(fact), {})[fact] = None
        key = _first_key(fact)
        if key is not None:
            self._by_first.setdefault(key, {})[fact] = None

    def _delete(self, fact: Any) -> None:
        """Make `fact`, now true, false."""
        del self._facts[_head(fact)][fact]
        key = _first_key(fact)
        if key is not None:
            del self._by_first[key][fact]

    def _candidates(self, pattern: Any, bindings: dict) -> List[Any]:
        """The facts that could match `pattern`: those of its predicate (all, if that is a variable)."""
        pattern = _instantiate(pattern, bindings)
        head = _head(pattern)
        if _is_variable(head):
            return self.facts()
        key = _first_key(pattern)
        if key is not None:
            return list(self._by_first.get(key, ()))
        return list(self._facts.get(head, ()))

    def _matches(self, pattern: Any, bindings: dict, interp: Any = None) -> Iterator[dict]:
        """Each extension of `bindings` under which `pattern` matches a fact now true (restrictions tested in `interp`)."""
        for fact in self._candidates(pattern, bindings):
            extended = _match(pattern, fact, bindings, interp)
            if extended is not None:
                yield extended


# ---------------------------------------------------------------------------
# The floor plan's constraints on a world file
# ---------------------------------------------------------------------------


def default_vocabulary() -> Any:
    """The declaration of the planner's default domain, read from its files without running them."""
    import os
    import hy  # noqa: F401  -- the planner is written in Hy
    from interpreter.lisp.paths import repo_root
    from interpreter.lisp.reader import read_all
    from interpreter.planner.domain import Vocabulary
    from interpreter.planner.operators import operators_from_forms
    from interpreter.planner.session import DEFAULT_DOMAIN
    forms = []
    for f in DEFAULT_DOMAIN:
        path = os.path.join(repo_root(), f)
        with open(path, encoding="utf-8") as fh:
            forms += read_all(fh.read(), path)
    return Vocabulary.from_forms(forms, operators_from_forms(forms))


def _symbols(x: Any, out: set) -> set:
    """Every constant symbol of `x` (variables left out), added to out."""
    import hy  # noqa: F401  -- the planner is written in Hy
    from interpreter.planner.domain import constant_symbols
    return constant_symbols(x, out)


class _FloorPlan:
    """What a floor plan and its domain's declaration say, to check a world file against."""

    def __init__(self, floor: List[Any], vocabulary: Any) -> None:
        v = self.vocabulary = vocabulary
        self.floor = floor
        self.facts = set(floor)
        ops = v.operators
        changed = {_head(f) for op in ops for _, f in op.additions + op.deletions}
        self.predicates = ({_head(f) for f in floor} | changed
                           | {_head(f) for op in ops for _, f in op.preconditions + ((0, op.pattern),)}
                           | {_head(d.pattern) for d in v.declared})
        # Facts no operator adds or deletes (rank 5, Figure 6-1): a world may repeat them but not add to them.
        self.fixed = {_head(f) for f in floor} - changed
        self.objects = set()
        for f in floor:
            _symbols(f.cdr if type(f) is Cons else None, self.objects)
        self.objects |= v.constants()
        self.defaults = v.world_defaults(floor, floor)
        for f in self.defaults:
            _symbols(f.cdr, self.objects)
        self.places = {p for p in map(v.place_of, floor) if p is not None}
        self.joins: Dict[Any, set] = {}   # connection -> the places it joins
        for f in floor:
            c = v.connection(f)
            if c is not None:
                self.joins.setdefault(c[0], set()).update(c[1:])
        # One-value facts the floor plan and its defaults give: key -> fact; the values each predicate takes.
        self.given: Dict[Any, Any] = {}
        self.values: Dict[Any, set] = {}
        self.keys: Dict[Any, set] = {}   # predicate -> the keys the floor plan or a default gives
        for f in floor + self.defaults + [f for op in ops for _, f in op.additions + op.preconditions]:
            k = v.one_value_key(f)
            if k is None:
                continue
            value = v.value_of(f)
            if not _is_variable(value) and type(value) is Symbol:
                self.values.setdefault(k[0], set()).add(value)
            if _is_ground(f):
                self.keys.setdefault(k[0], set()).add(k)
                if f in self.facts:
                    self.given[k] = f
        # A value the domain's operators ask for or give is one of its constants, though no
        # operator adds it: (LOCK d LOCKED), which only a precondition names.
        for vs in self.values.values():
            self.objects |= vs

    def check(self, listed: List[Any]) -> None:
        """Raise WorldError at the first listed fact that contradicts the floor plan, its domain or another fact."""
        v = self.vocabulary
        given = dict(self.given)
        place = {thing: where for thing, where in filter(None, map(v.placed, self.floor))}
        adjacent = {_head(d.pattern) for d in v.of("ADJACENT")}
        for fact in sorted(listed, key=lambda f: _head(f) in adjacent):   # after every place listed
            items = _elements(fact)
            if not items or type(items[0]) is not Symbol or not _is_ground(fact):
                raise WorldError(f"a world lists ground facts, not {_show(fact)}", getattr(fact, "pos", None))
            head, args = items[0], items[1:]
            pos = fact.pos

            def refuse(why: str) -> None:
                """Raise the WorldError for this fact."""
                raise WorldError(f"{_show(fact)} contradicts the floor plan: {why}", pos)

            if head not in self.predicates:
                refuse(f"{head} is a predicate of neither the floor plan nor the domain")
            for x in args:
                if type(x) is Symbol and x not in self.objects:
                    refuse(f"{_show(x)} is not an object of the floor plan")
            if head in self.fixed:
                if fact not in self.facts:
                    refuse(f"the floor plan has no such fact, and {head} is fixed (no operator changes it)")
                continue
            i = v.one_value(head)
            if i is not None:
                if len(items) <= i:
                    refuse(f"{head} holds one value, at argument {i}")
                key, value = v.one_value_key(fact), items[i]
                if (v.passable(fact) is not None or v.impassable(fact) is not None) and \
                        not any(x in self.joins for x in args):
                    refuse(f"{_show(args[0])} is not a connection")
                if v.placed(fact) is not None and head == v.place_predicate:
                    if value not in self.places:
                        refuse(f"{_show(value)} is not a place")
                elif value not in self.values.get(head, ()):
                    takes = " or ".join(sorted(str(x) for x in self.values.get(head, ())))
                    refuse(f"the domain never gives {head} the value {_show(value)}"
                           + (f" (it takes {takes})" if takes else ""))
                elif v.world_default(head) and key not in self.keys.get(head, ()):
                    refuse(f"the floor plan gives no {head} of {' '.join(map(str, key[1:]))}")
                old = given.setdefault(key, fact)
                if old != fact:
                    said = "the floor plan says" if old in self.facts else "the world also says"
                    refuse(f"{said} {_show(old)}")
                p = v.placed(fact)
                if p is not None:
                    place[p[0]] = p[1]
            elif head in adjacent:
                a, b = args[0], args[-1]
                if a == b:
                    refuse("nothing is next to itself")
                for x, y in ((a, b), (b, a)):
                    if x in self.joins and y in place and place[y] not in self.joins[x]:
                        refuse(f"{y} is in {place[y]}, which {x} does not connect")
                if a in place and b in place and place[a] != place[b]:
                    refuse(f"{a} is in {place[a]} and {b} in {place[b]}")

    def defaults_for(self, listed: List[Any]) -> List[Any]:
        """The facts the domain declares for what the floor plan and the world file leave unsaid."""
        return self.vocabulary.world_defaults(self.floor, self.floor + listed)


# ---------------------------------------------------------------------------
# Helpers on Lisp data
# ---------------------------------------------------------------------------


def _match(pattern: Any, datum: Any, bindings: dict, env: Any = None) -> Optional[dict]:
    """The CONNIVER matcher (?X binds, or must equal X's value if bound; =?X; ?; !R), restrictions tested in `env`."""
    if env is not None and not isinstance(env, MatchEnv):
        # The real world reads no Lisp variable: a =?X the action leaves unbound binds,
        # whatever value a domain program's HERE may have left in the interpreter's X.
        env = MatchEnv(apply=env.apply)
    return match(pattern, datum, bindings, env)


def _instantiate(form: Any, bindings: dict) -> Any:
    """`form` with its bound ?X / =?X replaced by their values."""
    return instantiate(form, bindings)


def _bind_action(op: Operator, action: Any, interp: Any) -> Optional[dict]:
    """The bindings that make op's ACTION form `action` (checking restrictions with `interp`), or None."""
    # An unbound =?X binds like ?X in the matcher: the action supplies the values
    # that the planner would have bound from the goal.
    bindings = _match(op.action, action, {})
    if bindings is None or interp is None:
        return bindings
    goal = _instantiate(op.pattern, bindings)
    if not _is_ground(goal) or _match(op.pattern, goal, {}, interp) is not None:
        return bindings
    return None


def _is_variable(x: Any) -> bool:
    """True for a pattern variable ?X or =?X, or the lone ?."""
    return is_var(x)


def _is_ground(x: Any) -> bool:
    """True if `x` holds no pattern variable and no (!R ...) restriction."""
    return is_ground(x)


def _first_key(x: Any) -> Optional[Tuple[Any, Any]]:
    """(predicate, first argument) of a fact or pattern whose first argument is a symbol, not a variable; else None."""
    if type(x) is Cons and type(x.cdr) is Cons and type(x.cdr.car) is Symbol and not is_var(x.cdr.car):
        return x.car, x.cdr.car
    return None


def _head(fact: Any) -> Any:
    """The predicate of a fact (its first element)."""
    return fact.car if type(fact) is Cons else fact


def _show(x: Any) -> str:
    """The printed form of `x`, as PRIN1 prints it."""
    return to_string(x)
