"""The Lisp-callable CONNIVER primitives, registered on an Interpreter by `install`."""

from typing import Any

from interpreter.lisp.data import Cons, Symbol, T, from_iter
from interpreter.lisp.printer import show as to_str
from interpreter.lisp.errors import LispRuntimeError
from interpreter.conniver.contexts import Context, Layer
from interpreter.conniver.database import Database
from interpreter.conniver.frames import Frame, FramePlist, bare
from interpreter.conniver.matcher import instantiate


def install(interp: Any) -> None:
    """Create `interp.db`, bind INITIAL and PRESENT, register primitives and the frame plists."""
    db = Database(interp)
    interp.db = db
    interp.setq(Symbol("INITIAL"), db.named("INITIAL"))
    interp.setq(Symbol("PRESENT"), db.named("PRESENT"))
    for name, fn, nargs in PRIMITIVES:
        interp.defprimitive(name, fn, nargs)
    interp.defspecial("CGEN", _cgen, (1, 1), "(CGEN prefix)")
    interp.add_plist_provider(lambda obj: _frame_plist(db, obj))


def _frame_plist(db: Database, obj: Any):
    """The plist provider: a frame's name symbol has the frame's own property view."""
    if type(obj) is Symbol:
        frame = db.frames.table.get(obj)
        if frame is not None:
            return FramePlist(db.frames, frame)
    elif type(obj) is Frame:
        return FramePlist(db.frames, obj)
    return None


def _ctx(interp: Any, args: tuple, i: int) -> Any:
    """Argument i as a context; omitted means the current value of PRESENT."""
    if len(args) > i:
        return interp.db.context(args[i])
    return interp.db.context(interp.lookup(Symbol("PRESENT")))


def _setq_all(interp: Any, bindings: dict) -> None:
    for k, v in bindings.items():
        interp.setq(k if type(k) is Symbol else Symbol(str(k)), v)


# ---------------------------------------------------------------- contexts

def _push_context(interp, ctx):
    """(PUSH-CONTEXT ctx) -> a new context: a fresh layer in front of ctx's layers."""
    return interp.db.push_context(ctx)


def _pop_context(interp, ctx):
    """(POP-CONTEXT ctx) -> a new context of ctx's layers without the front one."""
    return interp.db.context(ctx).pop()


def _insert_layer(interp, ctx, index=0):
    """(INSERT-LAYER ctx [index]) -> ctx, with a fresh empty layer inserted at index (0 = front)."""
    c = interp.db.context(ctx)
    if type(index) is not int or not 0 <= index <= len(c.layers):
        raise LispRuntimeError(f"INSERT-LAYER: index {to_str(index)} is not 0..{len(c.layers)}")
    c.insert_layer(index)
    return c


def _context(interp, name):
    """(CONTEXT name) -> the context registered under name."""
    return interp.db.named(name)


def _name_context(interp, name, ctx):
    """(NAME-CONTEXT name ctx) -> ctx, registered under name."""
    if type(name) is not Symbol:
        raise LispRuntimeError(f"NAME-CONTEXT: {to_str(name)} is not a symbol")
    return interp.db.name_context(name, ctx)


def _contextp(interp, x):
    """(CONTEXTP x) -> T for a context."""
    return T if type(x) is Context else None


def _facts(interp, *args):
    """(FACTS [ctx]) -> every item visible in ctx, newest layer first."""
    return from_iter(_ctx(interp, args, 0).facts())


def _layers(interp, ctx):
    """(CONTEXT-LAYERS ctx) -> the number of layers of ctx."""
    return len(interp.db.context(ctx).layers)


# ---------------------------------------------------------------- items

def _add(interp, item, *where):
    """(ADD item ctx) adds an item; (ADD '(IF-NEEDED name pattern body) 'CLASS) files a method."""
    return interp.db.add(item, where[0] if where else _default_where(interp, item))


def _default_where(interp, item):
    from interpreter.conniver.methods import is_method_form
    return None if is_method_form(item) else interp.lookup(Symbol("PRESENT"))


def _remove(interp, item, *args):
    """(REMOVE item [ctx]) -> item if it was visible, else NIL; the item becomes absent in ctx."""
    return interp.db.remove(item, _ctx(interp, args, 0))


def _here(interp, pattern, *args):
    """(HERE pattern [ctx]) -> the first matching item, its variables set; NIL if none."""
    r = interp.db.here_item(pattern, _ctx(interp, args, 0))
    if r is None:
        return None
    if r[1] and interp.db.reads is not None:
        interp.db.reads.impure()  # it sets variables: a kept answer would not
    _setq_all(interp, r[1])
    return r[0]


def _getall(interp, pattern, *args):
    """(GETALL pattern [ctx]) -> (POSSIBILITIES (FACT item ((?X . v) ...)) ...)."""
    return interp.db.getall_lisp(pattern, _ctx(interp, args, 0))


def _fetch(interp, pattern, *args):
    """(FETCH pattern [ctx] [class]) -> facts then (METHOD name alist goal-alist) entries."""
    cls = args[1] if len(args) > 1 else None
    if cls is not None and type(cls) is not Symbol:
        raise LispRuntimeError(f"FETCH: class {to_str(cls)} is not a symbol")
    return interp.db.fetch(pattern, _ctx(interp, args, 0), cls)


def _try_next(interp, poss):
    """(TRY-NEXT poss) -> the next possibility's item or method result; NIL when exhausted."""
    return interp.db.try_next(poss)


def _inst(interp, pattern):
    """(!= pattern) -> pattern with ?X / =?X replaced by the current values of X."""
    return instantiate(pattern, None, interp.db.env)


# ---------------------------------------------------------------- methods

def _methods(interp, cls=None):
    """(METHODS 'CLASS) -> the names of the methods filed under CLASS."""
    return from_iter(m.name for m in interp.db.methods(cls))


def _method(interp, name):
    """(METHOD 'NAME) -> the method form filed under NAME, or NIL."""
    m = interp.db.method(name)
    return m.form if m is not None else None


def _method_class(interp, name):
    """(METHOD-CLASS 'NAME) -> the class NAME is filed under, or NIL."""
    m = interp.db.method(name)
    return m.cls if m is not None else None


# ---------------------------------------------------------------- frames

def _cgen(interp, form):
    """(CGEN prefix) -> a new frame's name; an unquoted symbol prefix is taken as written."""
    arg = form.cdr.car
    prefix = arg if type(arg) is Symbol else interp.eval(arg)
    if type(prefix) is not Symbol:
        raise LispRuntimeError(f"CGEN: prefix {to_str(prefix)} is not a symbol", form.pos)
    return interp.db.frames.cgen(prefix).name


def _frame_of(interp, x):
    f = interp.db.frames.get(x)
    if f is None:
        raise LispRuntimeError(f"{to_str(x) if not isinstance(x, Frame) else x} is not a frame",
                               getattr(x, "pos", None))
    return f


def _fval(interp, var, frame):
    """(FVAL '?X frame) -> X's value in the frame's binding alist, NIL if none."""
    if type(var) is not Symbol:
        raise LispRuntimeError(f"FVAL: {to_str(var)} is not a variable")
    return _frame_of(interp, frame).alist.get(bare(var))


def _set_fval(interp, var, value, frame):
    """(SET-FVAL '?X value frame) -> value, bound in the frame's alist."""
    if type(var) is not Symbol:
        raise LispRuntimeError(f"SET-FVAL: {to_str(var)} is not a variable")
    _frame_of(interp, frame).alist[bare(var)] = value
    return value


def _framep(interp, x):
    """(FRAMEP x) -> T when x names a frame."""
    return T if interp.db.frames.get(x) is not None else None


def _reset_frames(interp):
    """(RESET-FRAMES) -> NIL; forget all frames, restart the CGEN counter."""
    interp.db.frames.reset()
    return None


PRIMITIVES = [
    ("PUSH-CONTEXT", _push_context, (1, 1)),
    ("POP-CONTEXT", _pop_context, (1, 1)),
    ("INSERT-LAYER", _insert_layer, (1, 2)),
    ("CONTEXT", _context, (1, 1)),
    ("NAME-CONTEXT", _name_context, (2, 2)),
    ("CONTEXTP", _contextp, (1, 1)),
    ("CONTEXT-LAYERS", _layers, (1, 1)),
    ("FACTS", _facts, (0, 1)),
    ("ADD", _add, (1, 2)),
    ("REMOVE", _remove, (1, 2)),
    ("HERE", _here, (1, 2)),
    ("PRESENT", _here, (1, 2)),
    ("GETALL", _getall, (1, 2)),
    ("FETCH", _fetch, (1, 3)),
    ("TRY-NEXT", _try_next, (1, 1)),
    ("!=", _inst, (1, 1)),
    ("METHODS", _methods, (0, 1)),
    ("METHOD", _method, (1, 1)),
    ("METHOD-CLASS", _method_class, (1, 1)),
    ("FVAL", _fval, (2, 2)),
    ("SET-FVAL", _set_fval, (3, 3)),
    ("FRAMEP", _framep, (1, 1)),
    ("RESET-FRAMES", _reset_frames, (0, 0)),
]

__all__ = ["install", "PRIMITIVES", "Layer"]
