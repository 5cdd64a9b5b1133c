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

from typing import Any, Dict, Iterable, Iterator, List, NamedTuple, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol, lisp_list
from interpreter.lisp.errors import InputDataError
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
