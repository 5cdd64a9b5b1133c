"""What Lisp code may reach outside the Lisp world: `LOAD` of `.lisp` files, and nothing else.

The Lisp has no primitive that runs a command, opens a socket or a file for
writing, or touches a Python object's attributes (tests/test_sandbox.py tries
each).  Its one way to the file system is `(LOAD "file.lisp")`, which reads a
file only if

- its name ends in `.lisp`, both as written and once symlinks are resolved
  (os.path.realpath), and it is a regular file;
- its real path lies under an allowed root (`load_roots`):
  * the directory of every file being loaded (the innermost one is also where a
    relative name is looked up first), or the current directory when LOAD is
    typed at top level (the REPL, or text given to `eval_text` as a string);
  * the repository's `lib/` and `domains/` (where a relative name is looked up
    second, in `lib/`);
  * every directory in `Interpreter.allowed_roots`, which a host extends with
    the directories of files it was given;
  * while `hairry` runs a command, the directories of its `--domain` files
    (`command_line_roots`, set by interpreter/cli.py for every Lisp world the
    command makes, the planner's included).

`..`, absolute paths and symlinks pointing elsewhere are refused with a
positioned LispRuntimeError.  A host (the planner, the CLI) loading a file it
was given calls `Interpreter.load`, which does not apply these rules: the file
was named by the user, and its own directory then becomes a root for the
LOADs inside it.
"""

import os
from contextlib import contextmanager
from typing import Any, Iterable, Iterator, List

from interpreter.lisp.errors import LispRuntimeError

LISP_SUFFIX = ".lisp"


# The directories of the files named on the command line of the `hairry` command running now.
_command_line_roots: List[str] = []


@contextmanager
def command_line_roots(dirs: Iterable[str]) -> Iterator[None]:
    """Let Lisp LOAD under `dirs` (those of files named on the command line) for the with-block."""
    saved = _command_line_roots[:]
    _command_line_roots[:] = list(dirs)
    try:
        yield
    finally:
        _command_line_roots[:] = saved


def _refuse(message: str) -> LispRuntimeError:
    """A LOAD refusal; the evaluator adds the position and names the form."""
    err = LispRuntimeError(message)
    err.named = False
    return err


def _real(path: str) -> str:
    """The canonical absolute path, symlinks resolved."""
    return os.path.realpath(os.path.abspath(path))


def load_roots(interp: Any) -> List[str]:
    """The real paths of the directories a Lisp LOAD may read under, in order of trust."""
    from interpreter.lisp.paths import repo_root

    roots: List[str] = []
    if interp.load_dirs:
        roots.extend(dict.fromkeys(interp.load_dirs))  # nested LOADs repeat directories
    else:
        roots.append(os.getcwd())
    roots.append(os.path.join(repo_root(), "lib"))
    roots.append(os.path.join(repo_root(), "domains"))
    roots.extend(_command_line_roots)
    roots.extend(str(r) for r in interp.allowed_roots)
    seen: List[str] = []
    for r in roots:
        real = _real(r)
        if real not in seen:
            seen.append(real)
    return seen


def is_under(path: str, root: str) -> bool:
    """True if the real path `path` is `root` or lies below it."""
    try:
        return os.path.commonpath([path, root]) == root
    except ValueError:  # different drives, or a mix of absolute and relative
        return False


def resolve_lisp_load(interp: Any, path: str) -> str:
    """The real path a Lisp `(LOAD path)` reads, or a LispRuntimeError saying why not."""
    if "\0" in path:
        raise _refuse("LOAD refuses a file name holding a NUL character")
    if not path.endswith(LISP_SUFFIX):
        raise _refuse(f"LOAD only loads .lisp files, not {path!r}")
    if os.path.isabs(path):
        candidates = [path]
    else:
        base = interp.load_dirs[-1] if interp.load_dirs else os.getcwd()
        from interpreter.lisp.paths import lib_dir_or_none

        candidates = [os.path.join(base, path)]
        lib = lib_dir_or_none()
        if lib is not None:
            candidates.append(os.path.join(lib, path))
    roots = load_roots(interp)
    reals = [_real(c) for c in candidates]
    inside = [r for r in reals if any(is_under(r, root) for root in roots)]
    existing = [r for r in inside if os.path.exists(r)]
    if existing:
        chosen = existing[0]
    elif inside and inside[0] == reals[0]:
        chosen = inside[0]  # allowed but missing: opening it says so
    else:
        raise _refuse(
            f"LOAD refuses {path!r}: it is outside the directories Lisp may load from "
            f"(the loading file's directory, lib/, domains/ and those named on the command line)"
        )
    if not chosen.endswith(LISP_SUFFIX):
        raise _refuse(f"LOAD refuses {path!r}: it is a link to {os.path.basename(chosen)!r}, not a .lisp file")
    if os.path.exists(chosen) and not os.path.isfile(chosen):
        raise _refuse(f"LOAD cannot open {path!r}: not a regular file")
    return chosen
