"""The shared entry point `run_source` and the `hairry lisp` read-eval-print loop."""

import os
import re
import sys
from typing import Any, Callable, List, Optional, TextIO, Tuple

from interpreter.lisp.errors import HairryError, IncompleteInput
from interpreter.lisp.interrupts import pass_on

PROMPT = "* "
CONTINUATION = "  "
HISTORY_FILE = os.path.join(os.path.expanduser("~"), ".hairry_history")


def run_source(
    interp, text: str, file: str, on_value: Optional[Callable[[Any], None]] = None, first_line: int = 1
) -> Any:
    """The one entry point of `hairry run` and the REPL (jlox's `run`): read, then evaluate."""
    return interp.eval_text(text, file, on_value, first_line=first_line)


STDIN = "<stdin>"

# Where an open entry might end: in plain text, in a "string", in a |symbol|.
_PLAIN_SPECIAL = re.compile(r'[();"|]')
_IN_STRING = {'"': re.compile(r'[\\"]'), "|": re.compile(r"[\\|]")}


class _FormScanner:
    """Follows the lines of one REPL entry cheaply, to tell when it may be complete.

    The reader reads an entry again only when it may be complete: every paren
    closed and no string or |symbol| open, or when the scanner cannot tell (a
    `#|` block comment).  Reading the whole entry again at every line of a long
    open form would take time quadratic in its length.  The reader decides;
    the scanner only saves it work, so it errs on the side of "may be complete".
    """

    def __init__(self) -> None:
        self.depth = 0
        self.open = None  # the closing character of an open string or |symbol|
        self.unsure = False

    def feed(self, line: str) -> None:
        """Take one more line of the entry."""
        if self.unsure:
            return
        i, n = 0, len(line)
        while i < n:
            if self.open is not None:
                m = _IN_STRING[self.open].search(line, i)
                if m is None:
                    return
                i = m.end()
                if m.group() == "\\":
                    i += 1  # the escaped character (past the end: the newline)
                else:
                    self.open = None
                continue
            m = _PLAIN_SPECIAL.search(line, i)
            if m is None:
                return
            c = m.group()
            i = m.end()
            if c == ";":
                return
            if c == "(":
                self.depth += 1
            elif c == ")":
                self.depth -= 1
            elif c == "|" and m.start() > 0 and line[m.start() - 1] == "#":
                self.unsure = True  # a block comment, or an atom ending in # then a |symbol|
                return
            else:
                self.open = c

    def may_be_complete(self) -> bool:
        """False only when the entry is surely still open."""
        return self.unsure or (self.open is None and self.depth <= 0)


class _SessionSources:
    """An interpreter's SourceTable, with "<stdin>" served from a REPL's lines.

    The REPL keeps the session's lines in a list; handing the whole session to
    the SourceTable after every entry would take time quadratic in its length.
    """

    def __init__(self, base: Any, repl: "Repl") -> None:
        self.base = base
        self.repl = repl

    def add(self, name: str, text: str) -> None:
        """Remember a file's text; the session's own lines are kept by the REPL."""
        if name != STDIN:
            self.base.add(name, text)

    def line(self, name: str, lineno: int) -> Optional[str]:
        """Line `lineno` of `name` (of the session for "<stdin>")."""
        if name == STDIN:
            return self.repl.session_line(lineno)
        return self.base.line(name, lineno)


class Repl:
    """`hairry lisp`: prompts `* `, continues open forms, prints values, survives errors."""

    def __init__(self, interp, stdin: TextIO = None, stdout: TextIO = None, stderr: TextIO = None) -> None:
        self.interp = interp
        self.stdin = stdin or sys.stdin
        self.stdout = stdout or sys.stdout
        self.stderr = stderr or sys.stderr
        self.interactive = _isatty(self.stdin) and _isatty(self.stdout)
        self.readline = None
        self.lines: List[str] = []  # the session's lines before the entry being read
        self.pending: Tuple[int, List[str]] = (0, [])  # the entry being evaluated: (start, lines)
        self.lines_read = 0

    # ---------------------------------------------------------- the session's text

    @property
    def session(self) -> str:
        """Every line of the session before the entry being read, as text."""
        return "".join(line + "\n" for line in self.lines)

    @session.setter
    def session(self, text: str) -> None:
        lines = text.split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        self.lines[:] = lines

    def session_line(self, lineno: int) -> Optional[str]:
        """Line `lineno` (from 1) of the session, the entry being evaluated included."""
        if 1 <= lineno <= len(self.lines):
            return self.lines[lineno - 1]
        start, entry = self.pending
        i = lineno - 1 - start
        return entry[i] if 0 <= i < len(entry) else None

    def _sources(self, buffer: Optional[str], start: Optional[int] = None) -> Any:
        """The interpreter's source table, showing the session and `buffer` as "<stdin>"."""
        if buffer is not None:
            if start is None:
                start = len(self.lines)
            self.pending = (start, buffer.split("\n"))
        sources = self.interp.sources
        if not (isinstance(sources, _SessionSources) and sources.repl is self):
            sources = self.interp.sources = _SessionSources(sources, self)
        return sources

    # ---------------------------------------------------------- input

    def _setup_readline(self) -> None:
        """Line editing and history when on a terminal; any failure just goes without."""
        try:
            import readline
        except ImportError:
            return
        self.readline = readline
        try:
            readline.read_history_file(HISTORY_FILE)
        except (OSError, Exception):
            pass

    def _save_history(self) -> None:
        """Write the history file, ignoring failures."""
        if self.readline is None:
            return
        try:
            self.readline.set_history_length(1000)
            self.readline.write_history_file(HISTORY_FILE)
        except (OSError, Exception):
            pass

    def _read_line(self, prompt: str) -> Optional[str]:
        """One line of input (without its newline), or None at end of input.

        A line longer than the interpreter's `max_input` is cut there (the rest
        of it is read and dropped), and the entry is then refused as too long.
        """
        limit = getattr(self.interp, "max_input", None)
        if self.interactive:
            try:
                return input(prompt)
            except EOFError:
                self.stdout.write("\n")
                return None
        if limit is None:
            line = self.stdin.readline()
        else:
            line = self.stdin.readline(limit + 1)
            if len(line) > limit and not line.endswith("\n"):
                rest = line
                while rest and not rest.endswith("\n"):  # drop the rest of the line
                    rest = self.stdin.readline(1 << 16)
                return line
        if line == "":
            return None
        return line[:-1] if line.endswith("\n") else line

    # ---------------------------------------------------------- loop

    def run(self) -> int:
        """Loop until end of input; return the exit status (0)."""
        if self.interactive:
            self._setup_readline()
        try:
            while True:
                try:
                    if not self._one_entry():
                        return 0
                except KeyboardInterrupt:
                    self.stderr.write("\ninterrupted\n")
                    self.stderr.flush()
        finally:
            self._save_history()

    def _one_entry(self) -> bool:
        """Read one complete entry (maybe several lines) and evaluate it; False at EOF."""
        start = self.lines_read
        buffer: List[str] = []
        size = 0
        scanner = _FormScanner()
        limit = getattr(self.interp, "max_input", None)
        prompt = PROMPT
        try:
            while True:
                line = self._read_line(prompt)
                if line is None:
                    if any(piece.strip() for piece in buffer):
                        # An open form at end of input: report it like any syntax error.
                        self._evaluate("".join(piece + "\n" for piece in buffer), start, final=True)
                    return False
                self.lines_read += 1
                if not buffer and not line.strip():
                    self.lines.append(line)
                    start = self.lines_read
                    continue
                buffer.append(line)
                size += len(line) + 1
                scanner.feed(line)
                # Read the entry when it may be complete, or to refuse it once it is too long.
                if scanner.may_be_complete() or (limit is not None and size > limit):
                    if self._evaluate("".join(piece + "\n" for piece in buffer), start):
                        return True
                prompt = CONTINUATION
        finally:
            self.lines.extend(buffer)
            self.pending = (0, [])

    def _evaluate(self, buffer: str, start: int, final: bool = False) -> bool:
        """Evaluate an entry (its text starts on line start + 1); False if it is still open."""
        self._sources(buffer, start)
        try:
            run_source(self.interp, buffer, STDIN, self._print_value, first_line=start + 1)
        except IncompleteInput as e:
            # Open only if the entry itself is: an open form in a LOADed file is that file's error.
            if not final and (e.pos is None or e.pos.file == STDIN):
                return False
            self._report(e, buffer)
        except HairryError as e:
            self._report(e, buffer)
        except RecursionError:  # e.g. a value nested too deeply to print
            self._report(HairryError("value nested too deeply to print"), buffer)
        except Exception as exc:  # a bug must not end the session with a traceback
            pass_on(exc)
            self._report(HairryError(f"internal error: {type(exc).__name__}: {exc}"), buffer)
        return True

    def _print_value(self, value: Any) -> None:
        """Show a value the way PRIN1 would (its start only, if it is longer than the input limit)."""
        from interpreter.lisp.printer import printed_prefix, printed_within

        limit = getattr(self.interp, "max_input", None)
        text = printed_within(value, limit)
        if text is None:
            text = printed_prefix(value, limit) + f" ... [the printed value is longer than {limit} characters]"
        out = self.interp.output
        out.write(text + "\n")
        out.flush()

    def _report(self, err: HairryError, buffer: Optional[str] = None) -> None:
        """Print an error in the one format, against the whole session's text and `buffer`."""
        sources = self._sources(buffer)
        self.interp.output.flush()
        self.stderr.write(err.format(sources) + "\n")
        self.stderr.flush()


def _isatty(stream: Any) -> bool:
    """True if the stream is a terminal."""
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False
