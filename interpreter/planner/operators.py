"""The operators of a domain, read from its Lisp forms (Appendix II's IF-NEEDED methods filed under TO).

The planner reads its operators from the domain's methods (domain.hy); the simulated
world (interpreter.world.simulator) carries out an action by the same operators and
refuses one it cannot carry out with ActionRefused, which the EXECUTOR reports.
"""

from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Dict, Iterable, List, Optional, Tuple

from interpreter.lisp.data import Cons, Symbol
from interpreter.lisp.errors import HairryError, LispRuntimeError
from interpreter.lisp.printer import show


# Ranks run from 1 (the least critical) to MAX_RANK (a condition no operator may change, 6.1).
MAX_RANK = 5


class OperatorError(LispRuntimeError):
    """An operator that cannot be used: a malformed IF-NEEDED method filed under TO (exit 70, a mistake in the domain's program)."""


class ActionRefused(HairryError):
    """An action the world cannot carry out (no operator, or a precondition false); nothing changed."""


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
    items = elements(form)
    if items is None or len(items) != 3 or not is_sym(items[0], "ADD"):
        return None
    item, where = unquote(items[1]), unquote(items[2])
    head = elements(item)
    if not is_sym(where, cls) or not head or not is_sym(head[0], "IF-NEEDED"):
        return None
    return item


def operator_from_method(item: Cons) -> Operator:
    """Parse (IF-NEEDED name pattern ((vars) (ACTION a) (PRECONDITIONS ...) ...)) into an Operator."""
    parts = elements(item)
    if len(parts) != 4 or type(parts[1]) is not Symbol or elements(parts[3]) is None:
        raise OperatorError("malformed operator: want (IF-NEEDED name pattern ((vars) clause ...))", item.pos)
    name, pattern, body = parts[1], parts[2], elements(parts[3])
    if not body or elements(body[0]) is None:
        raise OperatorError(f"operator {name}: its body must start with the list of its variables", item.pos)
    fields: Dict[str, Any] = {"action": None, "preconditions": (), "deletions": (), "additions": ()}
    for clause in body[1:]:
        elems = elements(clause)
        if not elems or type(elems[0]) is not Symbol:
            raise OperatorError(f"operator {name}: malformed clause", getattr(clause, "pos", item.pos))
        if elems[0] == "ACTION" and len(elems) == 2:
            fields["action"] = elems[1]
        elif elems[0] in _CLAUSES:
            fields[_CLAUSES[elems[0]]] = tuple(_ranked(name, e) for e in elems[1:])
        else:
            raise OperatorError(f"operator {name}: unknown clause {elems[0]}", clause.pos)
    if fields["action"] is None:
        raise OperatorError(f"operator {name} has no (ACTION ...) clause", item.pos)
    vars_ = tuple(str(v).lstrip("?") for v in elements(body[0]))
    return Operator(name, pattern, vars_, **fields)


def _ranked(name: Symbol, entry: Any) -> Tuple[int, Any]:
    """(rank. form) as the pair (rank, form)."""
    elems = elements(entry)
    if not elems or len(elems) != 2 or type(elems[0]) is not int:
        raise OperatorError(f"operator {name}: want (rank. condition)", getattr(entry, "pos", None))
    if not 1 <= elems[0] <= MAX_RANK:
        raise OperatorError(f"operator {name}: rank {elems[0]} of {show(elems[1])} must be from 1 to {MAX_RANK}",
                            getattr(entry, "pos", None))
    return elems[0], elems[1]


def initial_facts_from_forms(forms: Iterable[Any], context: str = "INITIAL") -> List[Any]:
    """The facts that (ADD-FACTS context '(fact ...)) and (ADD 'fact context) forms file in `context`."""
    facts: List[Any] = []
    for form in forms:
        items = elements(form)
        if not items or len(items) != 3:
            continue
        if is_sym(items[0], "ADD-FACTS") and is_sym(items[1], context):
            facts.extend(elements(unquote(items[2])) or [])
        elif is_sym(items[0], "ADD") and is_sym(items[2], context):
            facts.append(unquote(items[1]))
    return facts


# ---------------------------------------------------------------------------
# Helpers on Lisp data
# ---------------------------------------------------------------------------


def elements(x: Any) -> Optional[list]:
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


def unquote(x: Any) -> Any:
    """X from (QUOTE X); anything else as it is."""
    items = elements(x)
    if items and len(items) == 2 and is_sym(items[0], "QUOTE"):
        return items[1]
    return x


def is_sym(x: Any, name: str) -> bool:
    """True if `x` is the symbol `name` (a Lisp string of that text is not)."""
    return type(x) is Symbol and x == name
