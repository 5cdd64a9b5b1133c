"""Export a hairry domain, floor plan and world as STRIPS PDDL, generated from the domain's operators.

`hairry export-pddl` writes three files for a classical planner (pyperplan, Fast
Downward): domain.pddl, problem.pddl (the true world: omniscient) and, given a
world, problem-free-space.pddl (every door whose state the robot does not know
initially assumed OPEN).  Nothing here is written for boxes and rooms: each
operator filed under TO becomes one PDDL action, the same operators that
interpreter/world.py's simulator executes, so a PDDL plan replays in `World`.

The encoding (the default, "strips": plain :strips, no :typing, no conditional
effects, so that pyperplan reads it):

* Objects.  Every atom the problem mentions (floor plan, world, goals, the
  operators' constants) is a `(:constants ...)` of the domain: the domain is
  written for one floor plan, and the wildcard deletions below name objects.
  Symbols are lower-cased; other characters, numbers and clashes are renamed
  (`Export.names` maps each PDDL name back to its Lisp atom); two atoms that
  Python's == equates, the symbol A and the string "A", are refused.  Variables
  and predicates are named injectively too.
* Parameters.  The variables the simulator binds when it executes an action:
  those of the ACTION form and of PRECONDITIONS (all ranks), in the order goal
  pattern, local variables, ACTION, PRECONDITIONS.  A lone `?` in a precondition
  matches anything, so it becomes a fresh parameter (an existential).
* Restrictions.  `(!R ?BX BOX?)` in the goal pattern or a precondition, of a
  parameter, becomes the static precondition `(box-p ?bx)` (one of a goal-pattern
  variable nothing binds is dropped); the problems' :init list `(box-p x)` for
  every object x for which the domain's own predicate (BOX? here, a Lisp function
  reading TYPE facts) is true, evaluated by the interpreter that loaded the
  domain -- the same test the simulator makes.
* Effects.  ADDITION facts are add effects, DELETION patterns delete effects.  A
  deletion pattern with wildcards (a lone `?`, or a variable nothing binds), such
  as (NEXTTO =?BX ?), deletes every matching fact in the simulator; STRIPS has no
  such effect, so it is expanded into the finite set of its instances that could
  ever be true: `(not (nextto ?bx o))` for each object o that can stand in that
  argument place.  Those objects are found by a relaxed reachability fixpoint over
  argument places (the values in the initial facts of every problem written, plus
  the values the operators' additions can put there, a variable ranging over the
  places of its preconditions and restrictions), which over-approximates every
  reachable state, so the expansion deletes exactly what the simulator deletes.
  PDDL applies deletes before adds, as the simulator does.
* Problems.  :init is the world's facts (the floor plan, the world file, and the
  closed-world defaults: a door whose STATE is not listed is CLOSED, a NEXTTO not
  listed is false); without a world file, the floor plan with those defaults.  The
  free-space problem differs only in the STATE of the doors that the floor plan
  gives no state: they are OPEN.  :goal is the conjunction of the goals.

The "flags" encoding (`export(..., encoding="flags")`, `hairry export-pddl --encoding
flags`; what bench/run gives Fast Downward).  The expansion above makes every ground action that moves the robot or a
box delete one fact per door and box: a 200-room floor grounds to millions of
effects.  The flags encoding keeps plain STRIPS (plus :action-costs) and is still
derived from the operators alone.  Objects fall into kinds by the restriction
predicates true of them (BOX?, DOOR?, ROOM?, or none).  A class of facts -- a
wildcard deletion's predicate, its wildcard places and a kind per argument, such as
(NEXTTO <other> <door>) keyed by its first argument -- is *functional* when no
operator can make two of its facts with one key true and a flag can stand for its
deletions: every operator adding one adds one and deletes the key's wildcard
pattern, an operator's wildcard patterns of the class name one key, every operator
deleting one by another pattern deletes the key's pattern too, an operator without
the key's fact in its precondition has no precondition that may be that fact, and no
problem's state has two.  The test is conservative: a pattern whose wildcard
variable repeats, such as (PAIR ?Z ?Z), or a key that may be of several kinds, leaves
the class expanded.  The robot's NEXTTO
(of boxes, of doors) and a box's NEXTTO a door are functional; a box's NEXTTO
another box is not (TO-NBB adds (NEXTTO BY BX) and leaves BY's other neighbours).
For a functional class the encoding keeps a flag (none-nextto-box-anydoor ?bx: "this
box stands by no door"), true in the problem's :init for each key with no fact.  An
operator deleting the class by its wildcard either has the key's one fact in its
precondition (TO-IRR's (NEXTTO HAIRRY-REASONER =?DX)): it deletes that fact and sets
the flag; or it requires the flag (TO-NRD), and a release action of cost 0 --
precondition the fact, effects not the fact and the flag -- stands in for the
deletion.  Releases are no hairry action (`Export.action` gives None); with the
costs, a plan's cost is its number of hairry actions, so optimal plans and bounds
are those of the operators.  Every plan of one encoding maps onto the other: a
flags plan less its releases is a strips plan, and a strips plan is a flags plan
once each fact a flag needs gone is released just before its operator.  Non-functional
wildcard deletions are expanded as above, less the facts of functional classes.
Two more size reductions, neither changing what a plan can do: an addition already
in the precondition that no deletion can touch is left out (so Fast Downward's
invariant synthesis finds the INROOM and STATE groups), and an operator whose ground
actions are another's (TO-NBB-2 and TO-NBB-1) is written once.  A 200-room, 6-box
grid grounds (Fast Downward's translator) to 12,800 operators and a task of 110,000
in 13 s instead of millions (bench/README.md).  `costs=False` (`--no-costs`) writes the same
without costs, for a planner without them (pyperplan; release steps then count).

The simulator checks a goal pattern's restrictions only when the ACTION binds
all of the pattern's variables; the PDDL always checks them, so every PDDL plan
is executable in the simulator (the converse holds for the domains in domains/).
A restriction in a deletion, (ON (!R ?Z THING?) =?X), is refused: the simulator
deletes only the facts whose argument passes it, an effect STRIPS cannot say.
A PDDL step replays as its ACTION form: the simulator binds the preconditions'
other variables to the first facts that satisfy them, the step's own values
wherever the ACTION and the state determine them, as in domains/'s operators.
"""

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

from interpreter.conniver.matcher import BANG_R, env_for, instantiate, is_var, restriction, var_name
from interpreter.lisp.data import Cons, Symbol, lisp_list
from interpreter.lisp.errors import HairryError, InputFileError
from interpreter.lisp.printer import to_string

# Names a PDDL reader may take for syntax, never given to objects or predicates.
_RESERVED = {"and", "not", "or", "imply", "forall", "exists", "when", "either", "object", "define",
             "domain", "problem", "increase", "decrease", "assign", "total-cost"}


class PddlError(HairryError):
    """A domain, world or goal that cannot be written as STRIPS PDDL."""


# ---------------------------------------------------------------------------
# Names
# ---------------------------------------------------------------------------


class _Names:
    """An injective map from Lisp atoms (or keys) to PDDL names, with the inverse."""

    def __init__(self, reserved: Iterable[str] = ()) -> None:
        """An empty map that never gives out a name in `reserved`."""
        self.of: Dict[Any, str] = {}
        self.back: Dict[str, Any] = {}
        self.taken = set(reserved)

    def __call__(self, key: Any, base: Optional[str] = None) -> str:
        """The PDDL name of `key`, made from `base` (default: the key's printed form) on first use."""
        if key in self.of:
            return self.of[key]
        name = _sanitize(base if base is not None else _atom_text(key))
        candidate, n = name, 1
        while candidate in self.taken:
            n += 1
            candidate = f"{name}-{n}"
        self.taken.add(candidate)
        self.of[key], self.back[candidate] = candidate, key
        return candidate


# Tags of the keys of the export's own predicates (a fact predicate's key is (Lisp predicate, arity)):
# objects, so that no Lisp predicate, such as |none|, can be taken for one.
_RESTRICTION, _KIND, _FLAG = object(), object(), object()


class _Predicates(_Names):
    """The PDDL predicates' names, with each one's arity and Lisp predicate (None for the export's own)."""

    def __init__(self) -> None:
        """No predicate named yet."""
        super().__init__(_RESERVED)
        self.arity: Dict[str, int] = {}
        self.lisp: Dict[str, Any] = {}

    def declare(self, key: Any, base: str, arity: int, lisp: Any = None) -> str:
        """The name of predicate `key` (made from `base` on first use), recording its arity and Lisp predicate."""
        name = self(key, base)
        self.arity[name], self.lisp[name] = arity, lisp
        return name

    def fact(self, pred: Any, arity: int) -> str:
        """The name of the Lisp predicate `pred` with `arity` arguments."""
        return self.declare((pred, arity), str(pred), arity, pred)


def _atom_text(x: Any) -> str:
    """The text a name is made from: a symbol's name, n5 for the number 5, else the printed form."""
    if type(x) is Symbol:
        return str(x)
    if isinstance(x, (int, float)):
        return f"n{x}"
    return to_string(x)


def _sanitize(text: str) -> str:
    """A PDDL name: lower case, letters, digits, - and _, starting with a letter; FOO? becomes foo-p."""
    text = text.lower()
    if len(text) > 1 and text.endswith("?"):
        text = text[:-1] + "-p"
    text = re.sub(r"[^a-z0-9_-]", "_", text) or "x"
    return text if text[0].isalpha() else "x" + text


# ---------------------------------------------------------------------------
# Lisp data
# ---------------------------------------------------------------------------


def _atom_list(form: Any, what: str, written: bool = True) -> Tuple[Any, ...]:
    """The elements of a flat list (predicate first, a constant if `written` in PDDL), or PddlError."""
    items, x = [], form
    while type(x) is Cons:
        items.append(x.car)
        x = x.cdr
    # A variable predicate, such as (? =?X), would match facts of every predicate in the simulator.
    if (x is not None or not items or type(items[0]) is not Symbol or (written and is_var(items[0]))
            or any(type(i) is Cons and i.car != BANG_R for i in items[1:])):
        raise PddlError(f"cannot write {what} {to_string(form)} in STRIPS: want a flat list "
                        "(predicate argument ...) with a constant predicate", getattr(form, "pos", None))
    return tuple(items)


def _restriction(x: Any) -> Optional[Tuple[Symbol, Any]]:
    """(variable name, predicate) of a (!R ?X PRED) form, else None."""
    if type(x) is Cons and x.car == BANG_R:
        v, pred = restriction(x)
        return var_name(v), pred
    return None


def _variable(x: Any) -> Optional[Symbol]:
    """The variable name of ?X, =?X or (!R ?X P); None for a constant or a lone ?."""
    r = _restriction(x)
    return r[0] if r else var_name(x)


def _is_wild(x: Any) -> bool:
    """True for the lone ? (matches anything, binds nothing)."""
    return type(x) is Symbol and x == "?"


# ---------------------------------------------------------------------------
# Operators as PDDL actions
# ---------------------------------------------------------------------------


@dataclass
class _Action:
    """One operator ready to print: its name, parameters and atoms (argument tuples, variables as Symbols)."""

    op: Any
    name: str
    params: List[Symbol]                        # variable names, and fresh names for lone ?s
    restrictions: List[Tuple[Symbol, Any]]      # (variable, predicate)
    pre: List[Tuple[Any, ...]]
    add: List[Tuple[Any, ...]]
    delete: List[Tuple[Any, ...]]               # may hold wildcards: a lone ? or an unbound variable
    bound: set                                  # the variables the simulator binds (ACTION, PRECONDITIONS)


def _action(op: Any, names: _Names) -> _Action:
    """Read one Operator into an _Action (PddlError for what STRIPS cannot say)."""
    # The goal pattern gives only its restrictions: its predicate is never written.
    pattern = _atom_list(op.pattern, f"the goal pattern of {op.name}", written=False)
    pre = [_atom_list(form, f"a precondition of {op.name}") for _, form in op.preconditions]
    add = [_atom_list(form, f"an addition of {op.name}") for _, form in op.additions]
    delete = [_atom_list(form, f"a deletion of {op.name}") for _, form in op.deletions]
    action_vars = _vars_of(op.action)
    pre_vars = [v for atom in pre for v in map(_variable, atom[1:]) if v]
    # What the simulator binds: the ACTION form's variables, then the preconditions' (World._satisfy).
    bound = set(action_vars) | set(pre_vars)
    order = [v for v in _vars_of(op.pattern) if v in bound]
    order += [Symbol(v) for v in op.vars if v in bound]
    params = list(dict.fromkeys(order + action_vars + pre_vars))
    for atom in add:
        for arg in atom[1:]:
            v = _variable(arg)
            if _is_wild(arg) or (v is not None and v not in bound):
                raise PddlError(f"operator {op.name} adds {to_string(lisp_list(*atom))}, which nothing binds",
                                getattr(op.name, "pos", None))
    for atom in delete:
        # The simulator deletes only the facts whose restricted argument passes the
        # predicate: a conditional effect, which STRIPS cannot say.
        if any(_restriction(arg) is not None for arg in atom[1:]):
            raise PddlError(f"operator {op.name} deletes {to_string(lisp_list(*atom))} with a restriction, "
                            "which STRIPS cannot say", getattr(op.name, "pos", None))
    restrictions = [r for atom in [pattern] + pre for r in map(_restriction, atom[1:])
                    if r is not None and r[0] in bound]
    act = _Action(op, names(op.name), params, list(dict.fromkeys(restrictions)), [], add, delete, bound)
    # Number the lone ?s of the preconditions as fresh parameters.
    k = 0
    for atom in pre:
        args = []
        for arg in atom[1:]:
            if _is_wild(arg):
                k += 1
                name = Symbol(f"ANY{k}")
                while name in bound:
                    name = Symbol(name + "X")
                act.params.append(name)
                args.append(Symbol("?" + name))
            else:
                args.append(arg)
        act.pre.append((atom[0], *args))
    return act


def _vars_of(form: Any) -> List[Symbol]:
    """The variable names in `form`, in order of appearance."""
    out: Dict[Symbol, None] = {}
    stack = [form]
    while stack:
        x = stack.pop()
        if type(x) is Cons:
            r = _restriction(x)
            if r is not None:
                out.setdefault(r[0])
                continue
            stack.extend(reversed(list(x)))
        else:
            v = var_name(x)
            if v is not None:
                out.setdefault(v)
    return list(out)


# ---------------------------------------------------------------------------
# Where objects can stand: the relaxed reachability of argument places
# ---------------------------------------------------------------------------


def _places(actions: List[_Action], facts: Iterable[Tuple[Any, ...]], holds: Dict[Any, set],
            objects: Sequence[Any]) -> Dict[Tuple[Any, int], List[set]]:
    """For each (predicate, arity), the set of objects that can ever stand in each argument place."""
    places: Dict[Tuple[Any, int], List[set]] = {}

    def slot(atom):
        """The places of `atom`'s predicate, empty on first sight."""
        return places.setdefault((atom[0], len(atom) - 1), [set() for _ in atom[1:]])

    for atom in facts:
        for s, a in zip(slot(atom), atom[1:]):
            s.add(a)
    for act in actions:
        for atom in act.pre:
            slot(atom)
    everything = set(objects)
    changed = True
    while changed:
        changed = False
        for act in actions:
            rng = _ranges(act, places, holds, everything)
            for atom in act.add:
                for s, a in zip(slot(atom), atom[1:]):
                    v = _variable(a)
                    new = rng[v] if v is not None else {a}
                    if not new <= s:
                        s |= new
                        changed = True
    return places


def _objects(atoms: Iterable[Tuple[Any, ...]]) -> List[Any]:
    """The constants the atoms' arguments name, in order of first appearance (PddlError for two Python equates)."""
    first: Dict[Any, Any] = {}
    for atom in atoms:
        for a in atom[1:]:
            if _variable(a) is not None or _is_wild(a):
                continue
            b = first.setdefault(a, a)
            # Python's == takes the symbol A for the string "A", and 1 for 1.0; Lisp does not.
            if type(b) is not type(a):
                raise PddlError(f"{to_string(b)} and {to_string(a)} are different atoms, "
                                "which one PDDL name would stand for", getattr(a, "pos", None))
    return list(first)


def _ranges(act: _Action, places, holds: Dict[Any, set], everything: set) -> Dict[Symbol, set]:
    """The objects each variable `act` binds can stand for: those its restrictions and precondition places allow."""
    rng: Dict[Symbol, set] = {v: set(everything) for v in act.bound}
    for v, pred in act.restrictions:
        rng[v] &= holds[pred]
    for atom in act.pre:
        for s, a in zip(places[(atom[0], len(atom) - 1)], atom[1:]):
            v = _variable(a)
            if v in rng:
                rng[v] &= s
    return rng


# ---------------------------------------------------------------------------
# The export
# ---------------------------------------------------------------------------


@dataclass
class Export:
    """The PDDL texts of one export, and the maps back from PDDL names to hairry's Lisp data."""

    domain: str
    problem: str
    free_space: Optional[str]
    names: Dict[str, Any]                 # PDDL object name -> Lisp atom
    predicates: Dict[str, Any]            # PDDL predicate name -> Lisp predicate (None: a restriction, kind, flag)
    actions: Dict[str, Tuple[Any, List[Symbol]]]  # PDDL action name -> (Operator, parameter variables)
    releases: set = field(default_factory=set)    # the "flags" encoding's release actions (no hairry action)
    state: Any = None                     # state(Lisp facts) -> the :init atoms, as (predicate, (args...))
    encoding: str = "strips"

    def action(self, step: str) -> Any:
        """The hairry action of a grounded PDDL step such as "(to-nbb-1 crate1 crate2 rb)"; None for a release."""
        name, *args = step.strip().strip("()").split()
        if name in self.releases:
            return None
        op, params = self.actions[name]
        bindings = {Symbol(v): self.names[a] for v, a in zip(params, args)}
        return instantiate(op.action, bindings)

    def fact(self, atom: str) -> Any:
        """The Lisp fact of a ground PDDL atom such as "(nextto crate1 crate2)"."""
        name, *args = atom.strip().strip("()").split()
        return lisp_list(self.predicates[name], *(self.names[a] for a in args))

    def write(self, outdir) -> List[Path]:
        """Write domain.pddl, problem.pddl and (if any) problem-free-space.pddl into `outdir`."""
        out = Path(outdir)
        files = [("domain.pddl", self.domain), ("problem.pddl", self.problem),
                 ("problem-free-space.pddl", self.free_space)]
        written = []
        try:
            out.mkdir(parents=True, exist_ok=True)
            for name, text in files:
                if text is not None:
                    (out / name).write_text(text, encoding="utf-8")
                    written.append(out / name)
        except OSError as exc:
            raise PddlError(f"cannot write the PDDL files into {outdir}: {exc.strerror or exc}") from None
        return written


def export(operators: Sequence[Any], floor_facts: Sequence[Any], world_facts: Sequence[Any],
           goals: Sequence[Any], interp: Any, free_space: bool = True, name: str = "hairry",
           comment: str = "", encoding: str = "strips", costs: bool = True, vocabulary: Any = None) -> Export:
    """The PDDL of the operators and of the world `world_facts` (floor plan included) with `goals`."""
    # `vocabulary` is the domain's declaration (Domain.vocabulary; None: the default
    # domain's): the free-space problem takes every connection the floor plan gives no
    # state to be passable, in the words the declaration gives.
    # `encoding` is "strips" (every wildcard deletion expanded over the objects that can
    # stand at its wildcards) or "flags" (the wildcard deletions whose instances are
    # functional kept small with none-of-those flags and release actions; see the module's
    # docstring).  With "flags", `costs` gives the release actions cost 0 and every
    # operator cost 1 (:action-costs); without it they are plain STRIPS steps.
    if encoding not in ("strips", "flags"):
        raise PddlError(f"unknown PDDL encoding {encoding!r}: want 'strips' or 'flags'")
    if not goals:
        raise PddlError("export-pddl needs at least one goal")
    objs = _Names(_RESERVED)
    preds = _Predicates()
    acts = _Names()
    true_facts = [_atom_list(f, "the fact") for f in world_facts]
    variants = [("problem", true_facts)]
    if free_space:
        variants.append(("problem-free-space", _free_space(floor_facts, world_facts, vocabulary)))
    goal_atoms = [_atom_list(g, "the goal") for g in goals]
    for g, atom in zip(goals, goal_atoms):
        if _vars_of(g) or any(_is_wild(a) for a in atom):
            raise PddlError(f"a goal must be ground, not {to_string(g)}", getattr(g, "pos", None))
    actions = [_action(op, acts) for op in operators]

    all_facts = [a for _, facts in variants for a in facts]
    objects = _objects(all_facts + goal_atoms + [a for act in actions for a in act.pre + act.add + act.delete])
    for o in objects:
        objs(o)

    # Restrictions: one static predicate each, true of the objects the domain's predicate accepts.
    env = env_for(interp)
    holds: Dict[Any, set] = {}
    for act in actions:
        for _, pred in act.restrictions:
            if pred not in holds:
                holds[pred] = {o for o in objects if env.test(pred, o)}
                preds.declare((_RESTRICTION, pred), str(pred) if type(pred) is Symbol else "restriction", 1)
    places = _places(actions, all_facts, holds, objects)
    flags = _Flags(actions, places, holds, objects, variants, preds) if encoding == "flags" else None

    text = _Text(objs, preds)
    # Every predicate, named in a fixed order: restrictions, facts, operators, goals.
    for atom in all_facts + goal_atoms:
        text.atom(atom)
    body, seen_bodies, releases = [], set(), set()
    cost = " (increase (total-cost) 1)" if flags is not None and costs else ""
    for act in actions:
        if flags is None:
            body.append(_action_text(act, text, places))
            continue
        action_text, canon = flags.action_text(act, text, cost)
        if canon in seen_bodies:      # the same ground actions as an earlier operator's (TO-NBB-2 and -1)
            continue
        seen_bodies.add(canon)
        body.append(action_text)
    if flags is not None:
        for release_text, rname in flags.release_texts(acts):
            body.append(release_text)
            releases.add(rname)
    predicate_lines = ["(" + " ".join([pname] + [f"?x{i}" for i in range(1, arity + 1)]) + ")"
                       for pname, arity in preds.arity.items()]

    header = f";; Generated by hairry export-pddl{(': ' + comment) if comment else ''}.\n"
    if flags is not None:
        header += (";; Encoding \"flags\": wildcard deletions of functional facts kept small with none-of-those\n"
                   ";; flags and release actions (hairry's interpreter/pddl.py explains it).\n")
    requirements = ":strips :action-costs" if cost else ":strips"
    domain = (header + f"(define (domain {_sanitize(name)})\n  (:requirements {requirements})\n"
              + _wrap("(:constants", [objs(o) for o in objects]) + "\n"
              + _wrap("(:predicates", predicate_lines) + "\n"
              + ("  (:functions (total-cost) - number)\n" if cost else "")
              + "\n".join(body) + ")\n")

    def init_atoms(facts: Sequence[Tuple[Any, ...]]) -> List[Tuple[str, Tuple[str, ...]]]:
        """The :init atoms of a state given as atom tuples: statics, the facts, and the flags."""
        out = [(preds.of[(_RESTRICTION, p)], (objs(o),)) for p in holds for o in objects if o in holds[p]]
        if flags is not None:
            out += flags.static_atoms(objs)
        for a in facts:
            out.append((preds.of[(a[0], len(a) - 1)], tuple(objs(x) for x in a[1:])))
        if flags is not None:
            out += flags.flag_atoms(facts, objs)
        return list(dict.fromkeys(out))

    texts = {}
    for pname, facts in variants:
        init = ["(" + " ".join((p,) + args) + ")" for p, args in init_atoms(facts)]
        if cost:
            init.append("(= (total-cost) 0)")
        goal = [text.atom(a) for a in goal_atoms]
        texts[pname] = (header + f"(define (problem {_sanitize(name)}-{pname})\n"
                        f"  (:domain {_sanitize(name)})\n  (:objects)\n"
                        + _wrap("(:init", init) + "\n"
                        + _wrap("(:goal (and", goal) + ")"
                        + ("\n  (:metric minimize (total-cost))" if cost else "") + "\n)\n")
    action_map = {act.name: (act.op, [str(v) for v in act.params]) for act in actions}

    def state(facts: Iterable[Any]) -> List[Tuple[str, Tuple[str, ...]]]:
        """The :init atoms of a state given as Lisp facts."""
        return init_atoms([_atom_list(f, "the fact") for f in facts])

    return Export(domain, texts["problem"], texts.get("problem-free-space"), dict(objs.back), dict(preds.lisp),
                  action_map, releases, state, encoding)


class _Text:
    """How the export prints: injective names for objects, predicates and variables, and the actions' text."""

    def __init__(self, objs: _Names, preds: _Predicates) -> None:
        """Print with these object and predicate names; variables are named here."""
        self.objs, self.preds = objs, preds
        self.vars = _Names()   # ?X? and ?X-P would both sanitize to x-p

    def var(self, v: Symbol) -> str:
        """The PDDL parameter of variable `v`, such as ?bx."""
        return "?" + self.vars(v)

    def arg(self, a: Any) -> str:
        """An argument of an atom: a variable's parameter or an object's name."""
        v = _variable(a)
        return self.var(v) if v is not None else self.objs(a)

    def atom(self, atom: Tuple[Any, ...]) -> str:
        """An atom (predicate argument ...), naming its predicate on first use."""
        head = self.preds.fact(atom[0], len(atom) - 1)
        return "(" + " ".join([head] + [self.arg(a) for a in atom[1:]]) + ")"

    def preconditions(self, act: _Action) -> List[str]:
        """The precondition atoms of `act`: its restrictions' static atoms, then its preconditions."""
        return ([f"({self.preds.of[(_RESTRICTION, p)]} {self.var(v)})" for v, p in act.restrictions]
                + [self.atom(a) for a in act.pre])

    def action(self, act: _Action, pre: List[str], effects: List[str]) -> str:
        """The (:action ...) of `act` with these precondition and effect atoms."""
        return _action_block(f"{act.op.name}: {to_string(act.op.action)}", act.name,
                             [self.var(v) for v in act.params], pre, effects)


def _action_block(comment: str, name: str, params: List[str], pre: List[str], effects: List[str]) -> str:
    """An (:action ...) of the domain, under a comment line; duplicate atoms written once."""
    lines = [f"  ;; {comment}",
             f"  (:action {name}",
             "    :parameters (" + " ".join(params) + ")",
             "    :precondition (and " + " ".join(dict.fromkeys(pre)) + ")",
             "    :effect (and " + " ".join(dict.fromkeys(effects)) + "))"]
    return "\n".join(lines) + "\n"


def _action_text(act: _Action, text: _Text, places) -> str:
    """One (:action ...) of the domain, every wildcard deletion expanded (the "strips" encoding)."""
    pre = text.preconditions(act)
    effects = [text.atom(a) for a in act.add]
    for atom in act.delete:
        for inst in _instances(atom, act.bound, places):
            effects.append(f"(not {text.atom(inst)})")
    return text.action(act, pre, effects)


# ---------------------------------------------------------------------------
# The "flags" encoding: functional wildcard deletions without expansion
# ---------------------------------------------------------------------------

# A class of facts: (predicate, arity, wildcard positions, the kind of each argument).  A
# wildcard deletion such as (NEXTTO HAIRRY-REASONER ?) deletes the facts of its classes
# that have its key (the arguments outside the wildcard positions).
_Class = Tuple[Any, int, Tuple[int, ...], Tuple[frozenset, ...]]


class _Flags:
    """Which wildcard deletions delete at most one true fact per key, and how to write them."""

    # Objects fall into kinds by the restriction predicates that hold of them (BOX?, DOOR?,
    # ROOM?, or none).  A class is functional when the operators can never make two of its
    # facts with one key true at once, and its flag can stand for a deletion: every operator
    # that adds such a fact adds one and deletes the key's wildcard pattern; an operator's
    # wildcard patterns of the class name one key; every operator that may delete one of
    # its facts by another pattern deletes the key's wildcard pattern too; an operator that
    # deletes a key's facts without one in its precondition has no precondition that may be
    # one of them (it will require the flag); each problem's state has at most one per key;
    # and the kinds at every place involved are unambiguous.  A pattern whose wildcard
    # variable repeats, (PAIR ?Z ?Z), deletes only some facts of its key: it is no handler.

    MAX_KEYS = 200_000

    def __init__(self, actions, places, holds, objects, variants, preds) -> None:
        """Find the functional classes of the operators' wildcard deletions, and name their flags."""
        self.places, self.preds = places, preds
        self.kind = {o: frozenset(p for p in holds if o in holds[p]) for o in objects}
        self.by_kind: Dict[frozenset, List[Any]] = {}
        for o in objects:
            self.by_kind.setdefault(self.kind[o], []).append(o)
        everything = set(objects)
        self.ranges = {id(act): _ranges(act, places, holds, everything) for act in actions}
        candidates: Dict[_Class, None] = {}
        for act in actions:
            for d in act.delete:
                mask = self.handler_mask(act, d)
                if mask:
                    for kinds in _product(self.kinds_of(act, d)):
                        candidates[(d[0], len(d) - 1, mask, kinds)] = None
        self.functional = [c for c in candidates if not self._violated(c, actions, variants)]
        for c in self.functional:
            # none-nextto-box-anydoor: "no (NEXTTO box door) true for this box".
            words = [("any" if i in c[2] else "") + self.kind_word(c[3][i]) for i in range(c[1])]
            preds.declare((_FLAG, c), "-".join(["none", str(c[0])] + words), len(self.key_positions(c)))
        # The keys a flag is written for: the values the operators' deleting patterns can give the key.
        self.key_values: Dict[_Class, List[List[Any]]] = {}
        for c in self.functional:
            kp = self.key_positions(c)
            vals: List[set] = [set() for _ in kp]
            for act in actions:
                rng = self.ranges[id(act)]
                for d in self.handlers(act, c):
                    for j, i in enumerate(kp):
                        t = self.term(act, d[1 + i])
                        vals[j] |= rng[t[1]] if t[0] == "v" else {t[1]}
            self.key_values[c] = [[o for o in objects if o in vals[j] and self.kind[o] == c[3][i]]
                                  for j, i in enumerate(kp)]
        self.groups: Dict[Tuple[Any, int, Tuple[frozenset, ...]], List[_Class]] = {}
        for c in self.functional:
            self.groups.setdefault((c[0], c[1], c[3]), []).append(c)
        for _, _, kinds in self.groups:
            for k in kinds:
                self.kind_pred(k)

    # -- terms -----------------------------------------------------------------

    def wild(self, act, a) -> bool:
        """True for a wildcard argument of `act`: a lone ? or a variable `act` does not bind."""
        v = _variable(a)
        return _is_wild(a) or (v is not None and v not in self.ranges[id(act)])

    def mask(self, act, atom) -> Tuple[int, ...]:
        """The wildcard positions of `atom` in `act`."""
        return tuple(i for i, a in enumerate(atom[1:]) if self.wild(act, a))

    def handler_mask(self, act, d) -> Tuple[int, ...]:
        """The wildcard positions of deletion `d`, none if a wildcard variable repeats in it."""
        # (PAIR ?Z ?Z) deletes (PAIR A A) and not (PAIR A B): not every fact of its key.
        wild_vars = [_variable(a) for a in d[1:] if self.wild(act, a) and not _is_wild(a)]
        return () if len(wild_vars) != len(set(wild_vars)) else self.mask(act, d)

    def term(self, act, a):
        """A bound term's identity: ("v", name) or ("c", constant); None for a wildcard."""
        if self.wild(act, a):
            return None
        v = _variable(a)
        return ("v", v) if v is not None else ("c", a)

    def kinds_of(self, act, atom) -> List[set]:
        """The kinds each argument place of `atom` can hold in `act`."""
        s = self.places.get((atom[0], len(atom) - 1)) or [set() for _ in atom[1:]]
        rng = self.ranges[id(act)]
        out = []
        for i, a in enumerate(atom[1:]):
            v = _variable(a)
            if self.wild(act, a):
                out.append({self.kind[o] for o in s[i]})
            elif v is not None:
                out.append({self.kind[o] for o in rng[v]})
            else:
                out.append({self.kind[a]})
        return out

    def of_class(self, fact: Tuple[Any, ...], c: _Class) -> bool:
        """True if the ground `fact` is one of class c's facts (its predicate, arity and kinds)."""
        return (fact[0], len(fact) - 1) == (c[0], c[1]) and all(self.kind.get(a) == k for a, k in zip(fact[1:], c[3]))

    def matches(self, act, atom, c: _Class) -> bool:
        """True if `atom` of `act` may name facts of class c (its kinds are possible at each place)."""
        return (atom[0], len(atom) - 1) == (c[0], c[1]) and all(
            k in ks for k, ks in zip(c[3], self.kinds_of(act, atom)))

    @staticmethod
    def key_positions(c: _Class) -> List[int]:
        """The argument positions of c's key (those not wild)."""
        return [i for i in range(c[1]) if i not in c[2]]

    def key(self, act, atom, c: _Class):
        """The terms of `atom` at c's key positions (see `term`)."""
        return tuple(self.term(act, atom[1 + i]) for i in self.key_positions(c))

    def held(self, act, d, c: _Class) -> List[Tuple[Any, ...]]:
        """The preconditions of `act` that are surely c's fact of deletion `d`'s key (its one fact)."""
        key = self.key(act, d, c)
        return [p for p in act.pre if (p[0], len(p) - 1) == (c[0], c[1]) and self.key(act, p, c) == key
                and all(ks == {k} for ks, k in zip(self.kinds_of(act, p), c[3]))]

    def handlers(self, act, c: _Class) -> List[Tuple[Any, ...]]:
        """The wildcard deletions of `act` that delete the facts of class c for their key."""
        return [d for d in act.delete if (d[0], len(d) - 1) == (c[0], c[1]) and self.handler_mask(act, d) == c[2]
                and self.matches(act, d, c)]

    # -- is a class functional? ------------------------------------------------

    def _violated(self, c: _Class, actions, variants) -> bool:
        """True unless class c is functional (see the class's docstring), or if it has too many keys to flag."""
        kp = self.key_positions(c)
        n_keys = 1
        for i in kp:
            n_keys *= len(self.by_kind.get(c[3][i], ()))
        if n_keys > self.MAX_KEYS:
            return True
        for _, facts in variants:
            seen = set()
            for f in facts:
                if self.of_class(f, c):
                    key = tuple(f[1 + i] for i in kp)
                    if key in seen:
                        return True
                    seen.add(key)
        for act in actions:
            handlers = self.handlers(act, c)
            handled = {self.key(act, d, c) for d in handlers}
            if len(handled) > 1:
                return True         # two keys, which may name one object: their flags could disagree
            for d in handlers:
                if any(len(self.kinds_of(act, d)[i]) > 1 for i in kp):
                    return True     # a key of several kinds: its flag would not be known
                if not self.held(act, d, c) and any(self.matches(act, p, c) and self._may_unify(act, p, d, kp)
                                                    for p in act.pre):
                    return True     # the flag "no fact of the key" would exclude a precondition's fact
            added = [a for a in act.add if self.matches(act, a, c)]
            if len({self._norm(act, a) for a in added}) > 1:
                return True         # two facts of the key added at once
            for a in added:
                if any(len(ks) > 1 for ks in self.kinds_of(act, a)):
                    return True
                if self.key(act, a, c) not in handled:
                    return True     # a second fact with this key could be added
            for x in act.delete:
                if not self.matches(act, x, c) or any(x is d for d in handlers):
                    continue
                if not any(self._covers(act, d, x, c) for d in handlers):
                    return True      # deleted by another pattern: the flag would not follow
        return False

    def _covers(self, act, d, x, c: _Class) -> bool:
        """True if deletion `d` (c's pattern) has the key of every fact of c that `x` can delete."""
        for i in self.key_positions(c):
            td, tx = self.term(act, d[1 + i]), self.term(act, x[1 + i])
            if td == tx and td is not None:
                continue
            if tx is None and td is not None and td[0] == "c":
                place = self.places[(c[0], c[1])][i]
                if {o for o in place if self.kind[o] == c[3][i]} <= {td[1]}:
                    continue
            return False
        return True

    # -- writing ---------------------------------------------------------------

    @staticmethod
    def kind_word(k: frozenset) -> str:
        """Kind `k` in a flag's name: box for BOX?, other for no restriction."""
        return "-".join(sorted(_sanitize(str(p)).removesuffix("-p") for p in k)) or "other"

    def kind_pred(self, k: frozenset) -> str:
        """The static predicate of the objects of kind `k`, named on first use."""
        return self.preds.declare((_KIND, k), "kind-" + ("-".join(sorted(_sanitize(str(p)) for p in k)) or "other"), 1)

    def action_text(self, act, text: _Text, cost: str) -> Tuple[str, Any]:
        """The (:action ...) of `act` with flags for its functional deletions, and a key of its ground actions."""
        pre = text.preconditions(act)
        # An addition already in the precondition that no deletion can touch changes nothing;
        # left out, so that Fast Downward's invariant synthesis sees the operator balanced.
        effects = [text.atom(a) for a in act.add
                   if not (self._norm(act, a) in {self._norm(act, p) for p in act.pre}
                           and not any(self._may_unify(act, a, d) for d in act.delete))]
        dels: List[str] = []
        for atom in act.delete:
            if not self.mask(act, atom):
                dels.append(f"(not {text.atom(atom)})")
                continue
            for inst in _instances(atom, act.bound, self.places):
                if not self._inst_handled(act, inst):
                    dels.append(f"(not {text.atom(inst)})")
        done = set()
        for c in self.functional:
            for d in self.handlers(act, c):
                key = self.key(act, d, c)
                if (c, key) in done:
                    continue
                done.add((c, key))
                flag = self.flag_text(c, [text.arg(d[1 + i]) for i in self.key_positions(c)])
                adds = any(self.matches(act, a, c) and self.key(act, a, c) == key for a in act.add)
                held = self.held(act, d, c)
                if held:                 # the one fact of the key is in the precondition: delete it
                    dels.append(f"(not {text.atom(held[0])})")
                    if not adds:
                        effects.append(flag)
                else:                    # none may hold: release it first (a step of cost 0)
                    pre.append(flag)
                    if adds:
                        dels.append(f"(not {flag})")
        effects = dels + effects
        canon = (frozenset(text.var(v) for v in act.params), frozenset(pre), frozenset(effects))
        return text.action(act, pre, effects + ([cost.strip()] if cost else [])), canon

    def _norm(self, act, atom):
        """`atom` with its arguments as terms, to compare atoms of `act` (wildcards None)."""
        return (atom[0],) + tuple(self.term(act, a) for a in atom[1:])

    def _may_unify(self, act, a, d, positions: Optional[Sequence[int]] = None) -> bool:
        """True unless atoms `a` and `d` of `act` can never agree (at `positions`, default all)."""
        if (a[0], len(a)) != (d[0], len(d)):
            return False
        rng = self.ranges[id(act)]
        for i in range(len(a) - 1) if positions is None else positions:
            x, y = a[1 + i], d[1 + i]
            if self.wild(act, x) or self.wild(act, y):
                continue
            vx, vy = _variable(x), _variable(y)
            sx = rng[vx] if vx is not None else {x}
            sy = rng[vy] if vy is not None else {y}
            if vx is not None and vx == vy:
                continue
            if not (sx & sy):
                return False
        return True

    def _inst_handled(self, act, inst) -> bool:
        """True if every fact an instance of a wildcard deletion may name is of a functional class's kinds."""
        # The wildcards are objects now: kinds_of gives each place's kinds.
        combos = _product(self.kinds_of(act, inst))
        return bool(combos) and all((inst[0], len(inst) - 1, k) in self.groups for k in combos)

    def release_texts(self, names: "_Names") -> List[Tuple[str, str]]:
        """A release action per group of functional classes: delete one fact, set its keys' flags."""
        out = []
        for (pred, arity, kinds), classes in self.groups.items():
            rname = names(("release", pred, kinds), f"release-{_sanitize(str(pred))}")
            params = [f"?x{i + 1}" for i in range(arity)]
            head = self.preds.of[(pred, arity)]
            fact = "(" + " ".join([head] + params) + ")"
            pre = [f"({self.kind_pred(k)} {p})" for k, p in zip(kinds, params)] + [fact]
            effects = [f"(not {fact})"] + [self.flag_text(c, [params[i] for i in self.key_positions(c)])
                                           for c in classes]
            out.append((_action_block(f"release: stop {pred} of these kinds holding, for an operator that "
                                      "deletes it by a wildcard (cost 0, no hairry action)",
                                      rname, params, pre, effects), rname))
        return out

    def flag_text(self, c: _Class, key: List[str]) -> str:
        """The flag atom of class `c` for a key (PDDL arguments): "no fact of c has this key"."""
        return "(" + " ".join([self.preds.of[(_FLAG, c)]] + key) + ")"

    def static_atoms(self, objs) -> List[Tuple[str, Tuple[str, ...]]]:
        """The kind atoms of the objects, for the kinds the release actions test."""
        return [(self.preds.of[(_KIND, k)], (objs(o),)) for k in self.by_kind if (_KIND, k) in self.preds.of
                for o in self.by_kind[k]]

    def flag_atoms(self, facts, objs) -> List[Tuple[str, Tuple[str, ...]]]:
        """The none-of-those flags of a state: one per functional class and key with no fact true."""
        out = []
        for c in self.functional:
            kp = self.key_positions(c)
            have = {tuple(f[1 + i] for i in kp) for f in facts if self.of_class(f, c)}
            for key in _product(self.key_values[c], ordered=True):
                if key not in have:
                    out.append((self.preds.of[(_FLAG, c)], tuple(objs(o) for o in key)))
        return out


def _product(sets, ordered: bool = False) -> List[Tuple[Any, ...]]:
    """The cartesian product of sets, each in a fixed order (sorted by name unless ordered)."""
    out: List[Tuple[Any, ...]] = [()]
    for s in sets:
        items = list(s) if ordered else sorted(s, key=lambda k: sorted(map(str, k)) if isinstance(k, frozenset) else str(k))
        out = [p + (x,) for p in out for x in items]
    return out


def _instances(atom: Tuple[Any, ...], bound: set, places) -> List[Tuple[Any, ...]]:
    """A deletion pattern's instances over the objects that can stand at its wildcards (itself if none)."""
    sets = places.get((atom[0], len(atom) - 1))
    out: List[Tuple[Tuple[Any, ...], Dict[Symbol, Any]]] = [((atom[0],), {})]
    for i, a in enumerate(atom[1:]):
        v = _variable(a)
        if not (_is_wild(a) or (v is not None and v not in bound)):
            out = [(p + (a,), b) for p, b in out]
            continue
        values = sorted(sets[i], key=_order) if sets else []
        grown = []
        for p, b in out:
            if v is not None and v in b:   # an unbound variable met again takes the same value
                if b[v] in values:
                    grown.append((p + (b[v],), b))
                continue
            grown.extend((p + (o,), {**b, v: o} if v is not None else b) for o in values)
        out = grown
    return [p for p, _ in out]


def _order(x: Any) -> Tuple[str, str]:
    """A stable sort key for objects of mixed types."""
    return type(x).__name__, str(x)


def _free_space(floor_facts: Sequence[Any], world_facts: Sequence[Any], vocabulary: Any) -> List[Tuple]:
    """The world's facts as atom tuples, each impassable connection the floor plan gives no state made passable."""
    if vocabulary is None:
        from interpreter.world.simulator import default_vocabulary
        vocabulary = default_vocabulary()
    known = {vocabulary.one_value_key(f) for f in floor_facts} - {None}
    out = []
    for f in world_facts:
        via = vocabulary.impassable(f)
        key = vocabulary.one_value_key(f)
        if via is not None and (key is None or key not in known):
            f = vocabulary.passable_fact(via) or f
        out.append(_atom_list(f, "the fact"))
    return list(dict.fromkeys(out))


def _wrap(opening: str, items: List[str]) -> str:
    """`opening` and the items, eight to a line, closed."""
    lines = [" ".join(items[i:i + 8]) for i in range(0, len(items), 8)] or [""]
    return f"  {opening}\n" + "\n".join("    " + line for line in lines) + ")"


# ---------------------------------------------------------------------------
# From files (the command's work)
# ---------------------------------------------------------------------------


def export_session(session: Any, world_file: Optional[str], goals: Sequence[Any],
                   name: str = "hairry", encoding: str = "strips", costs: bool = True) -> Export:
    """The Export (`encoding` and `costs` as for `export`) of a loaded Session's operators and floor plan, the world file (or none) and goals."""
    from interpreter.world.simulator import World
    for g in goals:
        session.domain.check_goal(g)
    floor = list(session.initial().facts())
    if world_file is None:
        world = World.from_facts([], floor, session.domain.vocabulary)
    else:
        try:
            world = World.from_file(world_file, floor, session.domain.vocabulary)
        except (OSError, UnicodeDecodeError) as exc:
            raise InputFileError(f"cannot read the world file {world_file}: "
                                 f"{getattr(exc, 'strerror', None) or exc}") from None
    comment = f"world {world_file}" if world_file else "the floor plan, with the world defaults its domain declares"
    return export(session.domain.operators, floor, world.facts(), goals, session.interp,
                  free_space=world_file is not None, name=name, comment=comment, encoding=encoding, costs=costs,
                  vocabulary=session.domain.vocabulary)
