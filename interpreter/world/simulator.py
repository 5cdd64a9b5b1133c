"""The simulated real world: ground facts the robot observes and changes by acting.

In the thesis the real world is the person at the terminal: the robot asks
"IS fact ?" and executes actions (sections 5 and 8).  A `World` stands in for
that person.  It holds the floor plan's ground facts plus a world file's
(domains/worlds/*.lisp: what the person would answer "yes" to), answers questions
from them, and carries out an action by the operator whose ACTION form it
instantiates: the preconditions must hold in the world, then DELETION and ADDITION
are applied (STRIPS-style, as Appendix II gives them).

The execution machinery knows nothing of boxes and rooms; the operators come from
the domain file.  Only the check that a world file agrees with its floor plan, and
the closed-world defaults, name the domain's predicates (TYPE, CONNECTS, STATE,
INROOM, NEXTTO), because that is what "contradicts the floor plan" means.
"""

from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Dict, Iterable, Iterator, List, NamedTuple, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol, lisp_list
from interpreter.lisp.errors import HairryError, InputDataError

# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------


class WorldError(InputDataError):
    """A world file or operator that cannot be used: malformed, or contradicting the floor plan (exit 65)."""


class ActionRefused(HairryError):
    """An action the world cannot carry out (no operator, or a precondition false); nothing changed."""


# ---------------------------------------------------------------------------
# Operators (Appendix II's IF-NEEDED methods filed under TO)
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Operator:
    """One operator: method name, goal pattern, local variables, ACTION form and ranked clauses."""

    # `vars` are bare names ("RX" for ?RX); preconditions, deletions and additions
    # are tuples of (rank, form) in the order the method prints them.
    name: Symbol
    pattern: Any
    vars: Tuple[str, ...]
    action: Any
    preconditions: Tuple[Tuple[int, Any], ...]
    deletions: Tuple[Tuple[int, Any], ...]
    additions: Tuple[Tuple[int, Any], ...]


# The clause of a method body that fills each Operator field (read-only).
_CLAUSES = MappingProxyType({"PRECONDITIONS": "preconditions", "DELETION": "deletions", "ADDITION": "additions"})


def operators_from_forms(forms: Iterable[Any], cls: str = "TO") -> List[Operator]:
    """The operators of every (ADD '(IF-NEEDED name pattern body) 'cls) form; other forms are skipped."""
    return [operator_from_method(item) for item in (_filed_method(f, cls) for f in forms) if item is not None]


def _filed_method(form: Any, cls: str) -> Optional[Cons]:
    """The (IF-NEEDED ...) item that `form` files under `cls`, else None."""
    items = _elements(form)
    if items is None or len(items) != 3 or not _is_sym(items[0], "ADD"):
        return None
    item, where = _unquote(items[1]), _unquote(items[2])
    head = _elements(item)
    if not _is_sym(where, cls) or not head or not _is_sym(head[0], "IF-NEEDED"):
        return None
    return item


def operator_from_method(item: Cons) -> Operator:
    """Parse (IF-NEEDED name pattern ((vars) (ACTION a) (PRECONDITIONS ...) ...)) into an Operator."""
    parts = _elements(item)
    if len(parts) != 4 or type(parts[1]) is not Symbol or _elements(parts[3]) is None:
        raise WorldError("malformed operator: want (IF-NEEDED name pattern ((vars) clause ...))", item.pos)
    name, pattern, body = parts[1], parts[2], _elements(parts[3])
    if not body or _elements(body[0]) is None:
        raise WorldError(f"operator {name}: its body must start with the list of its variables", item.pos)
    fields: Dict[str, Any] = {"action": None, "preconditions": (), "deletions": (), "additions": ()}
    for clause in body[1:]:
        elems = _elements(clause)
        if not elems or type(elems[0]) is not Symbol:
            raise WorldError(f"operator {name}: malformed clause", getattr(clause, "pos", item.pos))
        if elems[0] == "ACTION" and len(elems) == 2:
            fields["action"] = elems[1]
        elif elems[0] in _CLAUSES:
            fields[_CLAUSES[elems[0]]] = tuple(_ranked(name, e) for e in elems[1:])
        else:
            raise WorldError(f"operator {name}: unknown clause {elems[0]}", clause.pos)
    if fields["action"] is None:
        raise WorldError(f"operator {name} has no (ACTION ...) clause", item.pos)
    vars_ = tuple(str(v).lstrip("?") for v in _elements(body[0]))
    return Operator(name, pattern, vars_, **fields)


def _ranked(name: Symbol, entry: Any) -> Tuple[int, Any]:
    """(rank. form) as the pair (rank, form)."""
    elems = _elements(entry)
    if not elems or len(elems) != 2 or type(elems[0]) is not int:
        raise WorldError(f"operator {name}: want (rank. condition)", getattr(entry, "pos", None))
    return elems[0], elems[1]


def initial_facts_from_forms(forms: Iterable[Any], context: str = "INITIAL") -> List[Any]:
    """The facts that (ADD-FACTS context '(fact ...)) and (ADD 'fact context) forms file in `context`."""
    facts: List[Any] = []
    for form in forms:
        items = _elements(form)
        if not items or len(items) != 3:
            continue
        if _is_sym(items[0], "ADD-FACTS") and _is_sym(items[1], context):
            facts.extend(_elements(_unquote(items[2])) or [])
        elif _is_sym(items[0], "ADD") and _is_sym(items[2], context):
            facts.append(_unquote(items[1]))
    return facts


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
        self.observations: List[Tuple[Any, bool]] = []
        self.executed: List[Any] = []
        for fact in facts:
            self._insert(fact)

    # -- building ------------------------------------------------------------

    @classmethod
    def from_file(cls, path, floor_facts: Iterable[Any]) -> "World":
        """Read the world file at `path` (one ground fact a form) on top of the floor plan's facts."""
        from interpreter.lisp.paths import read_input
        return cls.from_text(read_input(str(path), "world file"), floor_facts, str(path))

    @classmethod
    def from_text(cls, text: str, floor_facts: Iterable[Any], file: str = "<string>") -> "World":
        """Read a world from its text; see `from_file`."""
        from interpreter.lisp.reader import read_all
        return cls.from_facts(read_all(text, file), floor_facts)

    @classmethod
    def from_facts(cls, world_facts: Iterable[Any], floor_facts: Iterable[Any]) -> "World":
        """The world of the floor plan plus `world_facts`; refuse one that contradicts the floor plan."""
        floor, listed = list(floor_facts), list(world_facts)
        plan = _FloorPlan(floor)
        plan.check(listed)
        return cls(floor + listed + plan.defaults(listed))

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
                del self._facts[_head(fact)][fact]
        for fact in additions:
            self._insert(fact)

    # -- the fact store --------------------------------------------------------

    def _insert(self, fact: Any) -> None:
        """Make `fact` true."""
        self._facts.setdefault(_head(fact), {})[fact] = None

    def _candidates(self, pattern: Any, bindings: dict) -> List[Any]:
        """The facts that could match `pattern`: those of its predicate (all, if that is a variable)."""
        head = _head(_instantiate(pattern, bindings))
        if _is_variable(head):
            return self.facts()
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

# Facts of rank 5 (Figure 6-1): a world may repeat them but not add to them.
_FIXED = ("TYPE", "CONNECTS", "OPEN-INTO", "PUSHABLE")
_STATES = ("OPEN", "CLOSED")


class _FloorPlan:
    """What a floor plan says about its objects, to check a world file against."""

    def __init__(self, floor: List[Any]) -> None:
        self.facts = set(floor)
        self.type: Dict[Any, Any] = {}
        self.room: Dict[Any, Any] = {}
        self.door_rooms: Dict[Any, set] = {}
        self.state: Dict[Any, Any] = {}   # door -> OPEN or CLOSED, where the floor plan itself says
        for fact in floor:
            items = _elements(fact) or []
            if len(items) == 3 and _is_sym(items[0], "TYPE"):
                self.type[items[1]] = items[2]
            elif len(items) == 3 and _is_sym(items[0], "STATE"):
                self.state[items[1]] = items[2]
            elif len(items) == 3 and _is_sym(items[0], "INROOM"):
                self.room[items[1]] = items[2]
            elif len(items) == 4 and _is_sym(items[0], "CONNECTS"):
                self.door_rooms.setdefault(items[1], set()).update(items[2:])

    def known(self, x: Any) -> bool:
        """True if the floor plan names `x` as an object (it has a TYPE or is in a room)."""
        return x in self.type or x in self.room

    def check(self, listed: List[Any]) -> None:
        """Raise WorldError at the first listed fact that contradicts the floor plan or another fact."""
        state: Dict[Any, Any] = {}
        room = dict(self.room)
        floor_state = self.state
        # NEXTTO facts last, so that they are checked against every INROOM listed.
        for fact in sorted(listed, key=lambda f: _is_sym(_head(f), "NEXTTO")):
            items = _elements(fact)
            if not items or type(items[0]) is not Symbol or not _is_ground(fact):
                raise WorldError(f"a world lists ground facts, not {_show(fact)}", getattr(fact, "pos", None))
            head, args = items[0], items[1:]
            pos = fact.pos

            def refuse(why: str) -> None:
                """Raise the WorldError for this fact."""
                raise WorldError(f"{_show(fact)} contradicts the floor plan: {why}", pos)

            if head in _FIXED:
                if fact not in self.facts:
                    refuse(f"the floor plan has no such fact, and {head} is fixed (rank 5)")
            elif head == "STATE":
                if len(args) != 2:
                    refuse("STATE wants a door and a state")
                door, value = args
                if self.type.get(door) != "DOOR":
                    refuse(f"{_show(door)} is not a door")
                if value not in _STATES:
                    refuse(f"a door's state is OPEN or CLOSED, not {_show(value)}")
                if floor_state.get(door, value) != value:
                    refuse(f"the floor plan says {door} is {floor_state[door]}")
                if state.setdefault(door, value) != value:
                    refuse(f"the world also says {door} is {state[door]}")
            elif head == "INROOM":
                if len(args) != 2:
                    refuse("INROOM wants an object and a room")
                obj, where = args
                if not self.known(obj):
                    refuse(f"{_show(obj)} is not an object of the floor plan")
                if self.type.get(where) != "ROOM":
                    refuse(f"{_show(where)} is not a room")
                if room.setdefault(obj, where) != where:
                    refuse(f"{obj} is in {room[obj]}")
            elif head == "NEXTTO":
                if len(args) != 2:
                    refuse("NEXTTO wants two objects")
                for x in args:
                    if not self.known(x):
                        refuse(f"{_show(x)} is not an object of the floor plan")
                a, b = args
                if a == b:
                    refuse("nothing is next to itself")
                for x, y in ((a, b), (b, a)):
                    if x in self.door_rooms and y in room and room[y] not in self.door_rooms[x]:
                        refuse(f"{y} is in {room[y]}, which {x} does not connect")
                if a in room and b in room and room[a] != room[b]:
                    refuse(f"{a} is in {room[a]} and {b} in {room[b]}")

    def defaults(self, listed: List[Any]) -> List[Any]:
        """The closed-world facts: (STATE door CLOSED) for every door neither the world nor the floor plan gives a state."""
        given = {items[1] for items in map(_elements, listed) if _is_sym(items[0], "STATE")} | set(self.state)
        return [lisp_list(Symbol("STATE"), door, Symbol("CLOSED"))
                for door, kind in self.type.items() if kind == "DOOR" and door not in given]


# ---------------------------------------------------------------------------
# Helpers on Lisp data
# ---------------------------------------------------------------------------


def _match(pattern: Any, datum: Any, bindings: dict, env: Any = None) -> Optional[dict]:
    """The CONNIVER matcher (?X binds, or must equal X's value if bound; =?X; ?; !R)."""
    from interpreter.conniver.matcher import match
    return match(pattern, datum, bindings, env)


def _instantiate(form: Any, bindings: dict) -> Any:
    """`form` with its bound ?X / =?X replaced by their values."""
    from interpreter.conniver.matcher import instantiate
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


def _elements(x: Any) -> Optional[list]:
    """The elements of a proper list (NIL gives []), or None for anything else."""
    if x is None:
        return []
    if type(x) is not Cons:
        return None
    items = []
    while type(x) is Cons:
        items.append(x.car)
        x = x.cdr
    return items if x is None else None


def _unquote(x: Any) -> Any:
    """X from (QUOTE X); anything else as it is."""
    items = _elements(x)
    if items and len(items) == 2 and _is_sym(items[0], "QUOTE"):
        return items[1]
    return x


def _is_sym(x: Any, name: str) -> bool:
    """True if `x` is the symbol `name` (a Lisp string of that text is not)."""
    return type(x) is Symbol and x == name


def _is_variable(x: Any) -> bool:
    """True for a pattern variable ?X or =?X, or the lone ?."""
    from interpreter.conniver.matcher import is_var
    return is_var(x)


def _is_ground(x: Any) -> bool:
    """True if `x` holds no pattern variable and no (!R ...) restriction."""
    from interpreter.conniver.matcher import is_ground
    return is_ground(x)


def _head(fact: Any) -> Any:
    """The predicate of a fact (its first element)."""
    return fact.car if type(fact) is Cons else fact


def _show(x: Any) -> str:
    """The printed form of `x`, as PRIN1 prints it."""
    from interpreter.lisp.printer import to_string
    return to_string(x)
