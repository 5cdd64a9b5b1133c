"""Source positions, and one error hierarchy with one format: `file:line:col: message`, the line, a caret."""

from typing import Dict, List, NamedTuple, Optional


class Pos(NamedTuple):
    """Where a datum was read: file name (or "<stdin>"), 1-based line and column."""

    file: str
    line: int
    col: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"


# The characters besides \n that str.splitlines() breaks lines at.  The reader (lark)
# counts lines at \n only, so these stay inside a line; shown under a message they
# would move the terminal's cursor, so each is shown as one space (the caret's column holds).
_OTHER_LINE_BREAKS = str.maketrans(dict.fromkeys("\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029", " "))


def source_lines(text: str) -> List[str]:
    """The lines of `text` numbered as the reader numbers them: split at \\n only, a final \\r dropped."""
    return [line.rstrip("\r") for line in text.split("\n")]


class SourceTable:
    """The text of every file or input the interpreter has read, for error lines."""

    def __init__(self) -> None:
        self._texts: Dict[str, str] = {}
        self._lines: Dict[str, List[str]] = {}  # split on first use: most texts never show an error

    def add(self, name: str, text: str) -> None:
        """Remember the text read under `name` (a later text replaces it)."""
        self._texts[name] = text
        self._lines.pop(name, None)

    def line(self, name: str, lineno: int) -> Optional[str]:
        """Return line `lineno` (1-based) of `name`, or None if unknown."""
        lines = self._lines.get(name)
        if lines is None:
            text = self._texts.get(name)
            if text is None:
                return None
            lines = self._lines[name] = source_lines(text)
        if not 1 <= lineno <= len(lines):
            return None
        return lines[lineno - 1]


# A source line longer than this is shown as the part around the error's column (a
# 40,000-character REPL entry or goal would otherwise be printed whole under its message).
SHOWN_LINE = 200
SHOWN_EACH_SIDE = 80


def _around(text: str, col: int):
    """`text` and the caret's column `col`, cut to the SHOWN_EACH_SIDE characters either side of it when too long."""
    if len(text) <= SHOWN_LINE:
        return text, col
    start = max(0, col - 1 - SHOWN_EACH_SIDE)
    end = min(len(text), col + SHOWN_EACH_SIDE)
    head = "..." if start else ""
    return head + text[start:end] + ("..." if end < len(text) else ""), col - start + len(head)


# Data in messages are printed with printer.show, which cuts them; a name is not (a
# 180,000-character symbol made "unbound variable AAA..." as long).  Past this length a
# message keeps its start and its end (the form it names), "..." between.
SHOWN_MESSAGE = 4000


def _cut_message(message: str) -> str:
    """`message`, or its first 3,000 and last 1,000 characters when it is longer than SHOWN_MESSAGE."""
    if len(message) <= SHOWN_MESSAGE:
        return message
    return message[:3000] + "..." + message[-1000:]


class HairryError(Exception):
    """Base of every error a user can cause; never shown as a traceback."""

    def __init__(self, message: str, pos: Optional[Pos] = None, line_text: Optional[str] = None):
        super().__init__(message)
        self.message = message
        self.pos = pos
        self.line_text = line_text

    def format(self, sources: Optional[SourceTable] = None) -> str:
        """The one message format: position, message, source line and caret."""
        message = _cut_message(self.message)
        if self.pos is None:
            return f"error: {message}"
        head = f"{self.pos}: {message}"
        text = self.line_text
        if text is None and sources is not None:
            text = sources.line(self.pos.file, self.pos.line)
        if text is None:
            return head
        text, col = _around(text, self.pos.col)
        caret = " " * (col - 1) + "^"
        return f"{head}\n  {text.translate(_OTHER_LINE_BREAKS)}\n  {caret}"

    def __str__(self) -> str:
        return self.format()


class LispSyntaxError(HairryError):
    """The reader could not read the text (exit status 65 in `hairry run`)."""


class IncompleteInput(LispSyntaxError):
    """The text ended inside an open form; the REPL asks for more instead."""


class LispRuntimeError(HairryError):
    """An error while evaluating (exit status 70 in `hairry run`)."""


class LispThrow(LispRuntimeError):
    """Raised by (ERROR ...) from Lisp code."""


class PlanningError(HairryError):
    """A goal or run the planner cannot accept or finish (bad goal, search limit)."""


class InputFileError(HairryError):
    """A file named on the command line that cannot be read."""


class InputDataError(HairryError):
    """A file named on the command line whose contents a command cannot use (a malformed world)."""
