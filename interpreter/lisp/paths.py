"""Where the repository's Lisp files live: lib/ and domains/ beside the package (editable install)."""

import os
from typing import Optional

from interpreter.lisp.errors import HairryError, InputFileError


def repo_root() -> str:
    """The directory holding the `interpreter` package (the repository, for `pip install -e .`)."""
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _dir(name: str) -> str:
    """The repository's `name` directory, or a clear error if it is missing."""
    path = os.path.join(repo_root(), name)
    if not os.path.isdir(path):
        raise HairryError(
            f"cannot find the {name}/ directory at {path}; hairry expects to run from its "
            f"repository (install it with `pip install -e .`)"
        )
    return path


def lib_dir() -> str:
    """The repository's lib/ (Lisp files the system loads)."""
    return _dir("lib")


def domains_dir() -> str:
    """The repository's domains/ (domain descriptions)."""
    return _dir("domains")


def lib_dir_or_none() -> Optional[str]:
    """lib/ if it exists, else None (LOAD's last place to look)."""
    path = os.path.join(repo_root(), "lib")
    return path if os.path.isdir(path) else None


def read_input(path: str, what: str = "file") -> str:
    """The text of a file named on the command line; InputFileError if it is unreadable or not UTF-8."""
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as exc:
        raise InputFileError(f"cannot read the {what} {path}: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise InputFileError(f"cannot read the {what} {path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
