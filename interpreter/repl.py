"""The shared entry point `run_source` and the `hairry lisp` read-eval-print loop."""

import os
import sys
from typing import Any, Callable, Optional, TextIO

from .errors import HairryError, IncompleteInput

PROMPT = "* "
CONTINUATION = "  "
HISTORY_FILE = os.path.join(os.path.expanduser("~"), ".hairry_history")


def run_source(interp, text: str, file: str, on_value: Optional[Callable[[Any], None]] = None) -> Any:
    """The one entry point of `hairry run` and the REPL (jlox's `run`): read, then evaluate."""
    return interp.eval_text(text, file, on_value)


class Repl:
    """`hairry lisp`: prompts `* `, continues open forms, prints values, survives errors."""

    def __init__(self, interp, stdin: TextIO = None, stdout: TextIO = None, stderr: TextIO = None) -> None:
        self.interp = interp
        self.stdin = stdin or sys.stdin
        self.stdout = stdout or sys.stdout
        self.stderr = stderr or sys.stderr
        self.interactive = _isatty(self.stdin) and _isatty(self.stdout)
        self.readline = None
        self.session = ""  # every line read so far, so error lines can be shown
        self.lines_read = 0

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
        """One line of input (without its newline), or None at end of input."""
        if self.interactive:
            try:
                return input(prompt)
            except EOFError:
                self.stdout.write("\n")
                return None
        line = self.stdin.readline()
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
        buffer = ""
        prompt = PROMPT
        while True:
            line = self._read_line(prompt)
            if line is None:
                if buffer.strip():
                    # An open form at end of input: report it like any syntax error.
                    self._evaluate(buffer, start, final=True)
                return False
            self.lines_read += 1
            buffer += line + "\n"
            if not buffer.strip():
                start = self.lines_read
                buffer = ""
                continue
            if self._evaluate(buffer, start):
                return True
            prompt = CONTINUATION

    def _evaluate(self, buffer: str, start: int, final: bool = False) -> bool:
        """Evaluate an entry; False if it is still open (more lines wanted)."""
        # Pad with newlines so positions count lines from the start of the session.
        padded = "\n" * start + buffer
        try:
            run_source(self.interp, padded, "<stdin>", self._print_value)
        except IncompleteInput as e:
            if not final:
                return False
            self._report(e, buffer)
        except HairryError as e:
            self._report(e, buffer)
        self.session += buffer
        self.interp.sources.add("<stdin>", self.session)
        return True

    def _print_value(self, value: Any) -> None:
        """Show a value the way PRIN1 would."""
        from .printer import to_string

        out = self.interp.output
        out.write(to_string(value) + "\n")
        out.flush()

    def _report(self, err: HairryError, buffer: str) -> None:
        """Print an error in the one format, against the whole session's text."""
        self.interp.sources.add("<stdin>", self.session + buffer)
        self.interp.output.flush()
        self.stderr.write(err.format(self.interp.sources) + "\n")
        self.stderr.flush()


def _isatty(stream: Any) -> bool:
    """True if the stream is a terminal."""
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False
