"""The evaluator: one Lisp world (`Interpreter`) with MACLISP dynamic scoping.

Variables are shallow-bound: `values` maps a name to its current value, and
every binding (a lambda call, PROG, LET, DO, `bindings`) saves the old value on
the Python stack and restores it on exit, exceptions included.  Special forms
dispatch through a dict (see `specials.py`), functions live in their own dict.
This is the bare Lisp: `conniver.Interpreter` is the same world with the CONNIVER
database and primitives installed.
"""

import os
import sys
from contextlib import contextmanager
from typing import Any, Callable, Dict, Iterator, List, Optional, Tuple

from interpreter.lisp import builtins, specials
from interpreter.lisp.data import Cons, Symbol, T
from interpreter.lisp.errors import HairryError, LispRuntimeError, SourceTable
from interpreter.lisp.printer import show
from interpreter.lisp.runtime import (
    LAMBDA,
    UNBOUND,
    Builtin,
    ControlSignal,
    GoSignal,
    Lambda,
    LimitError,
    Special,
    _locate,
    _runtime_error,
    _var_name,
    arity_message,
)

# ============================================================ values and signals

DEFAULT_MAX_DEPTH = 10000
# Evaluation steps (forms evaluated, plus list cells built by primitives) one
# outermost evaluation may take: some seconds of work; the planner's evaluations take
# under a hundred each.
DEFAULT_MAX_STEPS = 10_000_000
# Python frames used per level of Lisp nesting, with room to spare.
_PY_FRAMES_PER_LEVEL = 6
# C stack bytes one level of Lisp nesting may take.  Plain Lisp recursion takes
# almost none (Python 3.11 runs Python-to-Python calls in one C frame), but a builtin
# that calls back into Lisp (FUNCALL, APPLY, MAPCAR, EVAL, a method, a restriction)
# re-enters the C interpreter: the worst such path found takes about 240 bytes a
# level (an 8 MB stack overflows between 30,000 and 45,000 levels), so twice that.
_C_STACK_BYTES_PER_LEVEL = 512
# The C stack assumed when the process has no limit on it (Linux's usual 8 MB).
_DEFAULT_C_STACK = 8 << 20


def deepest_safe_depth() -> int:
    """The deepest Lisp nesting this process's C stack holds on any path (the cap on max_depth)."""
    stack = _DEFAULT_C_STACK
    try:
        import resource

        soft = resource.getrlimit(resource.RLIMIT_STACK)[0]
        if soft != resource.RLIM_INFINITY and soft > 0:
            stack = soft
    except (ImportError, ValueError, OSError):
        pass
    return max(100, stack // _C_STACK_BYTES_PER_LEVEL)


# ============================================================ the interpreter


class Interpreter:
    """One Lisp world: global values, functions, property lists, sources, gensym counter."""

    def __init__(
        self,
        max_depth: int = DEFAULT_MAX_DEPTH,
        out: Any = None,
        max_steps: Optional[int] = DEFAULT_MAX_STEPS,
        max_input: Optional[int] = None,
    ) -> None:
        self.values: Dict[str, Any] = {"T": T, "NIL": None}
        self.functions: Dict[str, Any] = {}
        self.specials: Dict[str, Special] = {}
        self.plists: Dict[str, Dict[str, Any]] = {}
        self.plist_providers: List[Callable[[Any], Optional[dict]]] = []
        self.sources = SourceTable()
        self.gensym_counter = 0
        self.mutations = 0  # in-place changes of list cells and function definitions (conniver/restrictions.py)
        # Moves when compiled code may no longer be what its forms say (compiler.py): a
        # definition, or an in-place change of a cell in `code_cells` (ids of the cells
        # compiled code read; an id reused by a new cell only costs a needless recompile).
        self.code_epoch = 0
        self.code_cells: set = set()
        self.compiling = True  # False: every form is walked by eval each time (what compiled code must equal)
        self.gensym_prefix = "G"
        self.out = out  # None means "sys.stdout at the time of writing", so capture works
        self.depth = 0
        self.prog_tags: List[dict] = []  # tag tables of the PROG / DO forms being run, innermost last
        self.go_tags: List[dict] = []  # tag tables whose statements are running (GO's targets)
        self.steps = 0  # steps taken by the outermost evaluation in progress
        self.form_cache: Dict[int, tuple] = {}  # per-form precomputed data (PROG bodies)
        self.load_dirs: List[str] = []  # directories of the files being loaded, innermost last
        self.loading: List[str] = []  # real paths of the files being evaluated, innermost last
        self._lambda_cache: Dict[int, Tuple[Any, Lambda]] = {}
        self.max_depth = max_depth
        self.max_steps = max_steps
        from interpreter.lisp.reader import DEFAULT_MAX_INPUT

        # Longest text (a file, a REPL entry) the reader accepts, in characters.
        self.max_input: Optional[int] = DEFAULT_MAX_INPUT if max_input is None else max_input
        # Directories Lisp's LOAD may read under, besides the loading file's own, lib/ and
        # domains/ (see sandbox.py); callers add the directories of files they were given.
        self.allowed_roots: List[str] = []
        specials.install(self)
        builtins.install(self)

    # ---------------------------------------------------------- configuration

    @property
    def max_depth(self) -> int:
        """Deepest nesting of Lisp evaluation allowed before an error (what was asked, at most deepest_safe_depth())."""
        return self._max_depth

    @max_depth.setter
    def max_depth(self, n: int) -> None:
        # A deeper limit than the C stack holds would end the process with SIGSEGV
        # instead of the depth error: such a request is capped, and the error says so.
        cap = deepest_safe_depth()
        self.depth_asked = n
        self._max_depth = n = min(n, cap)
        # Our own counter must trip before Python's recursion limit does.
        need = n * _PY_FRAMES_PER_LEVEL + 2000
        if sys.getrecursionlimit() < need:
            sys.setrecursionlimit(need)

    @property
    def max_steps(self) -> Optional[int]:
        """Most evaluation steps one outermost evaluation may take (None: no limit)."""
        return None if self._max_steps == float("inf") else self._max_steps

    @max_steps.setter
    def max_steps(self, n: Optional[int]) -> None:
        self._max_steps = float("inf") if n is None else n

    def charge(self, n: int) -> None:
        """Count `n` steps of work done by a primitive (cells built); error past the limit."""
        self.steps += n
        if self.steps > self._max_steps:
            raise self._step_limit_error()

    def note_write(self, cell: Any) -> None:
        """Note that `cell` is about to be changed in place: compiled code that read it is stale."""
        if id(cell) in self.code_cells:
            self.code_epoch += 1

    def _step_limit_error(self, form: Any = None) -> "LimitError":
        """The error for reaching the step limit."""
        return self._limit_error(LimitError, f"evaluation step limit of {self._max_steps} reached: "
                                 f"an endless loop? (--max-eval-steps N sets the limit)", form)

    def _depth_limit_error(self, form: Any = None, python_stack: bool = False) -> LispRuntimeError:
        """The error for nesting deeper than max_depth (or than Python's own stack); ERRSET catches it."""
        where = "Python stack; " if python_stack else ""
        capped = f", the most the C stack holds; {self.depth_asked} asked" if self.depth_asked > self._max_depth else ""
        return self._limit_error(LispRuntimeError, f"evaluation too deep ({where}limit {self._max_depth}{capped}): "
                                 f"an endless recursion? (--max-depth N sets the limit)", form)

    @staticmethod
    def _limit_error(cls: type, message: str, form: Any) -> LispRuntimeError:
        """A limit's error of class `cls`, positioned at `form` when it carries a position."""
        err = cls(message, getattr(form, "pos", None))
        err.named = False
        return err

    @property
    def output(self) -> Any:
        """The stream PRINT and friends write to."""
        return self.out if self.out is not None else sys.stdout

    # ---------------------------------------------------------- registration

    def defprimitive(self, name: str, fn: Callable, nargs: Tuple[int, Optional[int]] = (0, None)) -> Builtin:
        """Define Lisp function NAME as `fn(interp, *evaluated_args)`."""
        name = name.upper()
        b = Builtin(name, fn, nargs)
        self.functions[name] = b
        self.mutations += 1
        self.code_epoch += 1
        self.specials.pop(name, None)
        return b

    def defspecial(self, name: str, fn: Callable, nargs: Tuple[int, Optional[int]] = (0, None), shape: str = "") -> Special:
        """Define special form NAME as `fn(interp, form)` with the form unevaluated."""
        name = name.upper()
        s = Special(name, fn, nargs, shape)
        self.specials[name] = s
        self.mutations += 1
        self.code_epoch += 1
        return s

    def add_plist_provider(self, provider: Callable[[Any], Optional[dict]]) -> None:
        """Register `provider(obj) -> dict | None`: a dict there is obj's own plist (frames)."""
        self.plist_providers.append(provider)

    # ---------------------------------------------------------- variables

    def lookup(self, name: Any) -> Any:
        """Current value of variable `name` (`?X` / `=?X` read X); error if unbound."""
        v = self.values.get(_var_name(name), UNBOUND)
        if v is UNBOUND:
            raise _runtime_error(f"unbound variable {_var_name(name)}", name if isinstance(name, Symbol) else None)
        return v

    def setq(self, name: Any, value: Any) -> Any:
        """Set the current binding of `name` (the global value if it is not bound)."""
        if name is None or name[:1] in "?=":  # _var_name's cases; a plain name reads itself
            name = _var_name(name)
        if name == "NIL" or name == "T":
            raise _runtime_error(f"cannot set {name}")
        self.values[name] = value
        return value

    def boundp(self, name: Any) -> bool:
        """True if `name` has a value."""
        return self.values.get(_var_name(name), UNBOUND) is not UNBOUND

    @contextmanager
    def bindings(self, mapping: Dict[Any, Any]) -> Iterator[None]:
        """Bind each variable of `mapping` for the extent of the with-block."""
        saved = self.bind(mapping.items())
        try:
            yield
        finally:
            self.unbind(saved)

    def bind(self, pairs: Any) -> list:
        """Bind (name, value) pairs now; return what `unbind` needs to undo it."""
        values = self.values
        saved = []
        for name, value in pairs:
            # _var_name's cases (an index, not a slice: no slice object); a plain name reads itself
            if name is None or not name or name[0] in "?=":
                name = _var_name(name)
            saved.append((name, values.get(name, UNBOUND)))
            values[name] = value
        return saved

    def unbind(self, saved: list) -> None:
        """Restore the bindings that `bind` saved, newest first."""
        values = self.values
        for name, old in reversed(saved):
            if old is UNBOUND:
                values.pop(name, None)
            else:
                values[name] = old

    # ---------------------------------------------------------- property lists

    def _own_plist(self, obj: Any) -> Optional[dict]:
        """The plist a provider gives `obj`, if any."""
        for provider in self.plist_providers:
            d = provider(obj)
            if d is not None:
                return d
        return None

    def get(self, obj: Any, prop: Any) -> Any:
        """(GET obj prop): the property's value or NIL."""
        if self.plist_providers:
            d = self._own_plist(obj)
            if d is not None:
                return d.get(prop)
        key = _plist_key(obj)
        if key is None:
            return None
        d = self.plists.get(key)
        return None if d is None else d.get(prop)

    def putprop(self, obj: Any, value: Any, prop: Any) -> Any:
        """(PUTPROP obj value prop), MACLISP's order; returns value."""
        if self.plist_providers:
            d = self._own_plist(obj)
            if d is not None:
                d[prop] = value
                return value
        key = _plist_key(obj)
        if key is None:
            raise _runtime_error(f"PUTPROP on a non-symbol {show(obj)}")
        self.plists.setdefault(key, {})[prop] = value
        return value

    def remprop(self, obj: Any, prop: Any) -> Any:
        """(REMPROP obj prop): T if the property was there, else NIL."""
        d = self._own_plist(obj) if self.plist_providers else None
        if d is None:
            key = _plist_key(obj)
            d = self.plists.get(key) if key is not None else None
        if d is not None and prop in d:
            del d[prop]
            return T
        return None

    def plist(self, obj: Any) -> dict:
        """The whole property list of `obj` as a dict (empty if none)."""
        d = self._own_plist(obj) if self.plist_providers else None
        if d is None:
            key = _plist_key(obj)
            d = self.plists.get(key, {}) if key is not None else {}
        return d

    # ---------------------------------------------------------- symbols

    def gensym(self, prefix: Optional[str] = None) -> Symbol:
        """A fresh symbol G0001, G0002, ... (counter kept on this interpreter)."""
        if prefix:
            self.gensym_prefix = prefix
        self.gensym_counter += 1
        return Symbol(f"{self.gensym_prefix}{self.gensym_counter:04d}")

    # ---------------------------------------------------------- eval

    def eval(self, x: Any) -> Any:
        """Evaluate `x` in the current dynamic environment."""
        t = type(x)
        if t is Symbol:
            v = self.values.get(x, UNBOUND)
            if v is UNBOUND:
                return self._eval_odd_symbol(x)
            return v
        if t is not Cons:
            return x  # NIL, numbers, strings and foreign objects evaluate to themselves
        # What follows up to the dispatch, and the handlers, compiled code does too
        # (compiler.py's _WRAPPER): a change here is a change there.
        self.depth += 1
        self.steps += 1
        try:
            if self.steps > self._max_steps:
                raise self._step_limit_error(x)
            if self.depth > self._max_depth:
                raise self._depth_limit_error(x)
            head = x.car
            if type(head) is Symbol:
                sp = self.specials.get(head)
                if sp is not None:
                    if sp.check:
                        _check_special(sp, x)
                    return sp.fn(self, x)
                fn = self.functions.get(head)
                if fn is None:
                    fn = self._function_of_value(head, x)
            elif type(head) is Cons and head.car == LAMBDA:
                fn = self.as_lambda(head)
            else:
                raise _runtime_error(f"not a function: {show(head)}", x)
            tf = type(fn)
            if tf is Lambda and fn.kind != "EXPR":
                if fn.kind == "FEXPR":
                    return self.call_lambda(fn, [x.cdr])
                expansion = self.call_lambda(fn, [x])  # MACRO: evaluate the expansion
                if type(expansion) is Cons:
                    from interpreter.lisp.builtins.control import require_acyclic

                    require_acyclic(fn.name, expansion, f"the expansion of the macro {fn.name} is a circular list")
                return self.eval(expansion)
            args = []
            cell = x.cdr
            values = self.values
            while type(cell) is Cons:
                a = cell.car
                ta = type(a)
                # Atoms inline: most arguments are variables or constants, and a call costs.
                if ta is Symbol:
                    v = values.get(a, UNBOUND)
                    args.append(self._eval_odd_symbol(a) if v is UNBOUND else v)
                elif ta is Cons:
                    q = a.cdr
                    if a.car == "QUOTE" and type(a.car) is Symbol and type(q) is Cons and q.cdr is None:
                        # 'X inline, as QUOTE's special form gives it; the step is still counted.
                        self.steps += 1
                        args.append(q.car)
                    else:
                        args.append(self.eval(a))
                else:
                    args.append(a)
                cell = cell.cdr
            if tf is Builtin:
                n = len(args)
                if n < fn.min or (fn.max is not None and n > fn.max):
                    raise _runtime_error(arity_message(fn.name, fn.min, fn.max, n), x)
                return fn.fn(self, *args)
            if tf is Lambda:
                return self.call_lambda(fn, args)
            return self.apply(fn, args)
        except HairryError as e:
            _locate(e, x)
            raise
        except RecursionError:
            raise self._depth_limit_error(x, python_stack=True) from None
        except MemoryError:
            raise self._out_of_memory(x) from None
        except BrokenPipeError:  # the reader of the output has gone: the command ends, no Lisp error
            raise
        except Exception as exc:
            raise self._form_error(x, exc) from exc
        finally:
            self.depth -= 1
            if not self.depth:
                self.steps = 0  # the next outermost evaluation has the whole budget

    @staticmethod
    def _out_of_memory(x: Cons) -> LimitError:
        """The error for running out of memory in list form x, positioned there."""
        e = LimitError("out of memory", getattr(x, "pos", None))
        e.named = False
        _locate(e, x)
        return e

    def _form_error(self, x: Cons, exc: Exception) -> LispRuntimeError:
        """The error for a Python exception out of list form x, positioned there."""
        sp = self.specials.get(x.car) if type(x.car) is Symbol else None
        if sp is not None:
            # A special form's handler reads only the form: what it could not read is the
            # form's own shape (a dotted body, a number for a parameter list, ...).
            e = _runtime_error(_malformed_message(sp), x)
        else:
            e = _runtime_error(_python_error_message(show(x.car), exc), x)
        _locate(e, x)
        return e

    def _eval_odd_symbol(self, x: Symbol) -> Any:
        """A symbol with no value: a pattern variable `?X` / `=?X` reads X, else an error."""
        name = _var_name(x)
        if name is not x:
            v = self.values.get(name, UNBOUND)
            if v is not UNBOUND:
                return v
        raise _runtime_error(f"unbound variable {name}", x if x.pos is not None else None)

    def _function_of_value(self, head: Symbol, form: Any) -> Any:
        """MACLISP falls back to a symbol's value when it has no function definition."""
        v = self.values.get(head, UNBOUND)
        if type(v) in (Builtin, Lambda) or (type(v) is Cons and v.car == LAMBDA):
            return v
        raise _runtime_error(f"undefined function {head}", form)

    def eval_body(self, body: Any) -> Any:
        """Evaluate each form of a Lisp list in turn; return the last value (NIL if none)."""
        result = None
        while type(body) is Cons:
            form = body.car
            if type(form) is not Cons:
                self.charge(1)  # an atom is no counted step: a circular body of atoms must still end
            result = self.eval(form)
            body = body.cdr
        return result

    # ---------------------------------------------------------- apply

    def apply(self, fn: Any, args: list) -> Any:
        """Apply a function designator (symbol, builtin, Lambda, LAMBDA list) to evaluated args."""
        if not self.depth:
            return self._outermost_apply(fn, args)
        # A builtin calling a builtin (FUNCALL of FUNCALL, APPLY, MAPCAR, a restriction's
        # predicate) nests on the C stack without evaluating a list form: count it here.
        self.depth += 1
        try:
            if self.depth > self._max_depth:
                raise self._depth_limit_error()
            return self._apply(fn, args)
        finally:
            self.depth -= 1

    def _apply(self, fn: Any, args: list) -> Any:
        """`apply` once its nesting is counted."""
        t = type(fn)
        if t is Symbol:
            f = self.functions.get(fn)
            if f is None:
                if fn in self.specials:
                    raise _runtime_error(f"cannot apply the special form {fn}")
                v = self.values.get(fn, UNBOUND)
                if v is UNBOUND or type(v) is Symbol:
                    raise _runtime_error(f"undefined function {fn}")
                f = v
            fn, t = f, type(f)
        if t is Builtin:
            n = len(args)
            if n < fn.min or (fn.max is not None and n > fn.max):
                raise _runtime_error(arity_message(fn.name, fn.min, fn.max, n))
            try:
                return fn.fn(self, *args)
            except HairryError:
                raise
            except RecursionError:
                raise self._depth_limit_error(python_stack=True) from None
            except MemoryError:
                err = LimitError("out of memory")
                err.named = False
                raise err from None
            except BrokenPipeError:  # the reader of the output has gone: the command ends, no Lisp error
                raise
            except Exception as exc:
                raise _runtime_error(_python_error_message(fn.name, exc)) from exc
        if t is Cons and fn.car == LAMBDA:
            fn, t = self.as_lambda(fn), Lambda
        if t is Lambda:
            if fn.kind == "FEXPR":
                from interpreter.lisp.data import from_iter

                return self.call_lambda(fn, [from_iter(args)])
            return self.call_lambda(fn, args)
        raise _runtime_error(f"not a function: {show(fn)}")

    def _outermost_apply(self, fn: Any, args: list) -> Any:
        """A host's call of `apply` outside any evaluation: one evaluation, one step budget."""
        self.steps = 0
        self.depth = 1
        try:
            return self.apply(fn, args)
        finally:
            self.depth = 0
            self.steps = 0

    def as_lambda(self, form: Cons) -> Lambda:
        """The Lambda for a (LAMBDA params . body) list, cached per cons."""
        hit = self._lambda_cache.get(id(form))
        if hit is not None and hit[0] is form:
            return hit[1]
        rest = form.cdr
        if type(rest) is not Cons:
            raise _runtime_error(f"bad LAMBDA {show(form)}", form)
        from interpreter.lisp.builtins.control import require_acyclic

        require_acyclic("LAMBDA", form)  # a list built at run time may loop (once per cons: cached)
        fn = Lambda("LAMBDA", rest.car, rest.cdr, source=form)
        # The cache holds the cons too, so its id cannot be reused while cached.
        self._lambda_cache[id(form)] = (form, fn)
        return fn

    def call_lambda(self, fn: Lambda, args: list) -> Any:
        """Bind `fn`'s parameters dynamically to `args`, run its body, restore."""
        n = len(args)
        if n < fn.min or (fn.max is not None and n > fn.max):
            raise _runtime_error(arity_message(fn.name, fn.min, fn.max, n))
        values = self.values
        saved = []
        try:
            for p, a in zip(fn.required, args):
                saved.append((p, values.get(p, UNBOUND)))
                values[p] = a
            if not fn.simple:
                i = len(fn.required)
                for p, default in fn.optional:
                    # Defaults see the parameters bound before them.
                    a = args[i] if i < n else self.eval(default)
                    saved.append((p, values.get(p, UNBOUND)))
                    values[p] = a
                    i += 1
                if fn.rest is not None:
                    from interpreter.lisp.data import from_iter

                    saved.append((fn.rest, values.get(fn.rest, UNBOUND)))
                    values[fn.rest] = from_iter(args[i:])
            code = fn.code if fn.code_epoch == self.code_epoch else self.body_code(fn, fn.body)
            result = None
            for c in code:
                result = c()
            return result
        finally:
            for p, old in reversed(saved):
                if old is UNBOUND:
                    values.pop(p, None)
                else:
                    values[p] = old

    def body_code(self, owner: Any, forms: Any) -> tuple:
        """The compiled `forms` of a function or method body, kept on `owner` (its code and code_epoch)."""
        from interpreter.lisp.compiler import compile_body

        epoch = self.code_epoch
        owner.code = compile_body(self, forms)
        owner.code_epoch = epoch
        return owner.code

    # ---------------------------------------------------------- text and files

    def eval_text(
        self,
        text: str,
        file: str = "<string>",
        on_value: Optional[Callable[[Any], None]] = None,
        first_line: int = 1,
    ) -> Any:
        """Read and evaluate every form of `text`; return the last value.

        Every form is read before any is evaluated, so an open form raises
        IncompleteInput with nothing evaluated; `on_value` sees each form's value.
        A text longer than `max_input` characters is a LispSyntaxError.  With
        `first_line` > 1 the text is a piece of `file` starting on that line (a
        REPL entry): positions count from there, and the caller keeps `sources`.
        """
        from interpreter.lisp.reader import read_all

        if first_line == 1:
            self.sources.add(file, text)
        forms = read_all(text, file, self.max_input, first_line)
        pushed = not file.startswith("<")  # a real file: LOADs inside resolve against its directory
        if pushed:
            self.load_dirs.append(os.path.dirname(os.path.abspath(file)))
            self.loading.append(os.path.realpath(file))
        try:
            result = None
            for form in forms:
                try:
                    result = self.eval(form)
                except ControlSignal as sig:  # a GO or RETURN no PROG took: never a traceback
                    raise _stray_signal(sig, form) from None
                if on_value is not None:
                    on_value(result)
            return result
        finally:
            if pushed:
                self.load_dirs.pop()
                self.loading.pop()

    def resolve_load_path(self, path: str) -> str:
        """Resolve a host's LOAD path: against the loading file's directory, else the cwd, else lib/."""
        path = os.path.expanduser(path)
        if os.path.isabs(path):
            return path
        base = self.load_dirs[-1] if self.load_dirs else os.getcwd()
        candidate = os.path.join(base, path)
        if os.path.exists(candidate):
            return candidate
        from interpreter.lisp.paths import lib_dir_or_none

        lib = lib_dir_or_none()
        if lib is not None and os.path.exists(os.path.join(lib, path)):
            return os.path.join(lib, path)
        return candidate

    def load(self, path: str) -> Any:
        """The host's LOAD of a .lisp file it was given (relative to the file doing the loading).

        No sandbox rules: the path comes from the command line or the program,
        not from Lisp code.  Lisp's own `(LOAD ...)` goes through `lisp_load`.
        """
        path = str(path)
        if not path.endswith(".lisp"):
            raise _runtime_error(f"LOAD only loads .lisp files, not {path!r}")
        return self._load_file(path, self.resolve_load_path(path))

    def lisp_load(self, path: str) -> Any:
        """`(LOAD path)` from Lisp: only .lisp files under the allowed roots (see sandbox.py)."""
        from interpreter.lisp.sandbox import resolve_lisp_load

        return self._load_file(path, resolve_lisp_load(self, str(path)))

    def _load_file(self, path: str, full: str) -> Any:
        """Read and evaluate the file `full` (named `path` in messages); T."""
        real = os.path.realpath(full)
        if real in self.loading:  # it would LOAD itself again and again
            raise _runtime_error(f"LOAD of {path!r} while that file is being loaded (a LOAD loop)")
        limit = self.max_input
        try:
            with open(full, encoding="utf-8") as f:
                text = f.read() if limit is None else f.read(limit + 1)
        except OSError as exc:
            raise _runtime_error(f"LOAD cannot open {path!r}: {exc.strerror or exc}") from None
        except UnicodeDecodeError as exc:
            raise _runtime_error(f"LOAD cannot read {path!r}: not UTF-8 text ({exc.reason})") from None
        except ValueError as exc:  # e.g. an embedded NUL in the name
            raise _runtime_error(f"LOAD cannot open {path!r}: {exc}") from None
        self.eval_text(text, full)
        return T


# ============================================================ helpers


def _python_error_message(name: str, exc: Exception) -> str:
    """The message for a Python exception out of a primitive: arithmetic, or a bug."""
    if isinstance(exc, (OverflowError, ZeroDivisionError)):
        return f"arithmetic error in {name}: {exc}"
    return f"internal error in {name}: {type(exc).__name__}: {exc}"


def _malformed_message(sp: "Special", why: str = "") -> str:
    """The error for a special form whose parts are not of its shape."""
    return f"malformed {sp.name}{why}" + (f"; its shape is {sp.shape}" if sp.shape else "")


def _stray_signal(sig: "ControlSignal", form: Any) -> LispRuntimeError:
    """The error for a GO or RETURN that left the top-level form without finding its PROG."""
    if isinstance(sig, GoSignal):
        message = f"GO to tag {show(sig.tag)} outside the statements of its PROG"
    else:
        message = "RETURN outside PROG"
    err = LispRuntimeError(message, getattr(form, "pos", None))
    err.named = False
    _locate(err, form)
    return err


def _plist_key(obj: Any) -> Optional[str]:
    """The key of a symbol's property list (NIL included); None for a non-symbol."""
    if obj is None:
        return "NIL"
    if isinstance(obj, Symbol):
        return str.__str__(obj)
    return None


def _check_special(sp: Special, form: Cons) -> None:
    """Raise if a special form has the wrong number of arguments for its shape."""
    n = 0
    cell = form.cdr
    while type(cell) is Cons:
        n += 1
        cell = cell.cdr
    if cell is not None:  # (DEFUN F (X) . 1)
        raise _runtime_error(_malformed_message(sp, " (a dotted form)"), form)
    if n < sp.min or (sp.max is not None and n > sp.max):
        msg = arity_message(sp.name, sp.min, sp.max, n)
        if sp.shape:
            msg += f"; its shape is {sp.shape}"
        raise _runtime_error(msg, form)
