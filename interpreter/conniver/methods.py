"""Pattern-invoked methods: (IF-NEEDED name pattern body...), IF-ADDED, IF-REMOVED.

Methods are filed under a class symbol (the thesis files operators under TO and unknown
theorems under UNKNOWN) and indexed by kind, class and the predicate of their pattern.
"""

from typing import Any, Dict, List, Optional

from interpreter.lisp.data import Cons, Symbol
from interpreter.lisp.printer import show as to_str
from interpreter.lisp.errors import LispRuntimeError
from interpreter.conniver.contexts import NOKEY, atom_key
from interpreter.conniver.matcher import check_pattern, env_var_names, is_var, pattern_vars

KINDS = ("IF-NEEDED", "IF-ADDED", "IF-REMOVED")

# Heads that make a body code even without an interpreter to ask.
_CODE_HEADS = {"PROG", "PROGN", "COND", "LET", "SETQ", "RETURN", "AND", "OR", "IF",
               "DO", "LAMBDA", "FUNCALL", "APPLY", "LIST", "CONS", "QUOTE", "!="}


def is_method_form(x: Any) -> bool:
    """True for a list headed by IF-NEEDED, IF-ADDED or IF-REMOVED."""
    return type(x) is Cons and type(x.car) is Symbol and x.car in KINDS


class Method:
    """One filed method: kind, name, pattern, body forms, class, and every ?var it mentions."""

    __slots__ = ("kind", "name", "pattern", "body_forms", "cls", "form", "vars", "fresh", "pred_key", "one_way",
                 "code", "code_epoch")

    lisp_kind = "METHOD"

    def __init__(self, form: Cons, cls: Symbol) -> None:
        parts = list(form)
        if len(parts) < 3:
            raise LispRuntimeError(f"malformed method {to_str(form)}: want ({parts[0]} name pattern body...)",
                                   form.pos)
        self.kind, self.name, self.pattern = parts[0], parts[1], parts[2]
        if type(self.name) is not Symbol:
            raise LispRuntimeError(f"method name {to_str(self.name)} is not a symbol", form.pos)
        if type(self.pattern) is not Cons:
            raise LispRuntimeError(f"method {self.name}: pattern {to_str(self.pattern)} is not a list",
                                   form.pos)
        check_pattern(self.pattern)
        self.body_forms = parts[3:]
        self.cls = cls
        self.form = form
        # Every variable anywhere in the method is bound fresh (to NIL) for an invocation.
        self.vars = list(pattern_vars(form.cdr.cdr))
        self.fresh = [(Symbol(v), None) for v in self.vars]  # run_method's NIL bindings, made once
        car = self.pattern.car
        self.pred_key = NOKEY if is_var(car) else atom_key(car)
        # Without =?X (read from the environment on the goal side only), matching the
        # pattern one way against a ground goal gives what two-way matching gives.
        self.one_way = not env_var_names(self.pattern)
        self.code: tuple = ()  # the body compiled (lisp/compiler.py), made at the interpreter's code_epoch
        self.code_epoch = -1

    @property
    def body(self) -> Any:
        """The first (usually only) body form, or NIL."""
        return self.body_forms[0] if self.body_forms else None

    def is_code(self, interp: Any = None) -> bool:
        """True when the body is a program (its car names a function or special form).

        A data body (an operator's ((?RX) (ACTION ...) ...)) has a variable list as its car.
        """
        b = self.body
        if type(b) is not Cons or type(b.car) is not Symbol:
            return False
        head = b.car
        if head in _CODE_HEADS:
            return True
        if interp is not None:
            probe = getattr(interp, "fboundp", None)
            if probe is not None:
                return bool(probe(head))
            fns, sps = getattr(interp, "functions", None), getattr(interp, "specials", None)
            if fns is not None and sps is not None:
                return head in fns or head in sps
        return True

    def lisp_repr(self) -> tuple:
        """How the printer shows it: #<METHOD TO-NRB>."""
        return ("METHOD", str.__str__(self.name))

    def __repr__(self) -> str:
        return f"#<METHOD {self.name}>"


class MethodTable:
    """All filed methods: by name, and by (kind, class) then predicate for matching."""

    def __init__(self) -> None:
        self.by_name: Dict[str, Method] = {}
        # kind -> class -> pred key (or NOKEY for a variable predicate) -> [Method]
        self.index: Dict[str, Dict[Any, Dict[Any, List[Method]]]] = {k: {} for k in KINDS}
        self.found: Dict[tuple, tuple] = {}  # candidates' answers, until a method is filed or unfiled

    def file(self, form: Cons, cls: Any) -> Method:
        """File the method `form` under class `cls`; a method of the same name is replaced."""
        if cls is None or type(cls) is not Symbol:
            raise LispRuntimeError(f"method {to_str(form.cdr.car if type(form.cdr) is Cons else None)} "
                                   f"filed under no class (want a class symbol such as TO or UNKNOWN, "
                                   f"got {to_str(cls) if not hasattr(cls, 'lisp_kind') else repr(cls)})",
                                   form.pos)
        m = Method(form, cls)
        old = self.by_name.get(m.name)
        if old is not None:
            self.unfile(old)
        self.by_name[m.name] = m
        self.found.clear()
        self.index[m.kind].setdefault(cls, {}).setdefault(m.pred_key, []).append(m)
        return m

    def has_kind(self, kind: str) -> bool:
        """True when any method of `kind` is filed (ADD skips IF-ADDED matching otherwise)."""
        return any(any(t.values()) for t in self.index[kind].values())

    def unfile(self, m: Method) -> None:
        """Remove method `m`."""
        self.by_name.pop(m.name, None)
        self.found.clear()
        bucket = self.index[m.kind].get(m.cls, {}).get(m.pred_key, [])
        if m in bucket:
            bucket.remove(m)

    def of_class(self, cls: Any, kind: Optional[str] = None) -> List[Method]:
        """Methods filed under `cls` (of `kind`, or all kinds), in filing order per predicate."""
        if cls is None:
            return [m for m in self.by_name.values() if kind is None or m.kind == kind]
        out: List[Method] = []
        for k in ([kind] if kind else KINDS):
            for bucket in self.index[k].get(cls, {}).values():
                out.extend(bucket)
        return out

    def candidates(self, kind: str, cls: Any, pred_key: Any) -> tuple:
        """Methods of `kind` (in class `cls`, or every class if None) that could match `pred_key`."""
        key = (kind, cls, pred_key)
        hit = self.found.get(key)
        if hit is None:
            hit = self.found[key] = tuple(self._candidates(kind, cls, pred_key))
        return hit

    def _candidates(self, kind: str, cls: Any, pred_key: Any) -> List[Method]:
        """candidates, found in the index."""
        classes = self.index[kind].values() if cls is None else [self.index[kind].get(cls, {})]
        out: List[Method] = []
        for table in classes:
            if pred_key is NOKEY:
                for bucket in table.values():
                    out.extend(bucket)
            else:
                out.extend(table.get(pred_key, ()))
                out.extend(table.get(NOKEY, ()))
        return out
