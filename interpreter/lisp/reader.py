"""The Lisp reader: text to data (symbols, conses, numbers, strings), with positions.

The grammar is `grammar.lark`, parsed by lark's LALR parser with one callback per
rule, so data are built while parsing and no lark Tree or Token leaves this module.
When lark rejects a text, a small scan of its tokens names the first problem
(`unexpected ')'`, `misplaced dot`, ...) and says whether the input merely ended
too early (`IncompleteInput`, for the REPL's continuation prompt).

Reading rules (MACLISP as the thesis writes it):
- symbols are read upper case; `NIL` and `()` read as None;
- `4` and `4.` are the integer 4; `1.5`, `.5`, `-0.5`, `1e3`, `1.5E-2` are floats;
  a token such as `1+`, `1-`, `-`, `D4-7` is a symbol;
- `|...|` reads a symbol verbatim (case kept), with `\\|` and `\\\\` escapes;
- `"..."` is a string, backslash escapes the next character;
- `'x` is (QUOTE x); `;` comments to end of line; `#| ... |#` block comments.
"""

import functools
import re
from contextvars import ContextVar
from pathlib import Path
from typing import Any, List, Optional, Tuple

from lark import Lark
from lark.exceptions import LarkError, UnexpectedCharacters, UnexpectedInput

from interpreter.lisp.data import QUOTE, Cons, Symbol
from interpreter.lisp.errors import IncompleteInput, LispSyntaxError, Pos, source_lines

__all__ = ["read_all", "read_forms_with_pos", "read_one", "atom_value", "symbol_reads_back", "DEFAULT_MAX_INPUT"]

# The longest text one read accepts, in characters (a file, or one REPL entry):
# domain files are a few kilobytes, so 4 MiB is far beyond any real input.
DEFAULT_MAX_INPUT = 4 * 1024 * 1024

# ---------------------------------------------------------------------------
# Atoms: numbers and symbols
# ---------------------------------------------------------------------------

# "4" and "4." are integers (MACLISP's decimal point marks a decimal integer).
_INT_RE = re.compile(r"[+-]?[0-9]+\.?\Z")
_FLOAT_RE = re.compile(
    r"[+-]?(?:[0-9]+\.[0-9]*(?:[eE][+-]?[0-9]+)?"
    r"|\.[0-9]+(?:[eE][+-]?[0-9]+)?"
    r"|[0-9]+[eE][+-]?[0-9]+)\Z"
)
# The characters an unescaped atom may hold (the complement of ATOM's exclusions).
_ATOM_RE = re.compile(r"[^\s()'\";|`,]+\Z")


class _BadAtom(Exception):
    """An atom that looks like a number but cannot be one (internal to this module)."""


def atom_value(text: str, pos: Optional[Pos] = None) -> Any:
    """Return the datum an unescaped atom token denotes: int, float, None or Symbol."""
    if _INT_RE.match(text):
        try:
            return int(text.rstrip("."))
        except ValueError:  # Python's limit on the digits of an int
            raise _BadAtom("integer too long") from None
    if _FLOAT_RE.match(text):
        value = float(text)
        if value in (float("inf"), float("-inf")):
            raise _BadAtom("float out of range")
        return value
    name = text.upper()
    if name == "NIL":
        return None
    return Symbol(name, pos)


# The printer asks this of every symbol it prints: a pure function of the name, its
# answers kept for the names printed most (a run prints the same few hundred again and again).
@functools.lru_cache(maxsize=4096)
def symbol_reads_back(name: str) -> bool:
    """True if `name` written without |...| reads back as the symbol of that name."""
    if name == "." or not _ATOM_RE.match(name) or name.startswith("#|"):
        return False
    try:
        value = atom_value(name)
    except _BadAtom:
        return False
    return type(value) is Symbol and str.__str__(value) == name


def _unescape(body: str) -> str:
    """Drop each escaping backslash of a string or |symbol| body."""
    if "\\" not in body:
        return body
    return re.sub(r"\\(.)", r"\1", body, flags=re.S)


# ---------------------------------------------------------------------------
# Parse callbacks: build data as lark reduces each rule
# ---------------------------------------------------------------------------


# The file name the current read stamps on its positions, and the number of
# lines before the text read (the REPL reads one entry of a session at a time).
_WHERE: ContextVar[Tuple[str, int]] = ContextVar("hairry_reader_where", default=("<string>", 0))


def _pos(tok) -> Pos:
    """The Pos of a lark token in the file being read."""
    file, offset = _WHERE.get()
    return Pos(file, tok.line + offset, tok.column)


class _Builder:
    """The rule callbacks of the one parser; positions name the file being read."""

    # lark binds the callbacks once, when the parser is built, so the name of
    # the file being read reaches them through a context variable set per read
    # (not a global: nested or concurrent reads each see their own name).

    # -- nested data -------------------------------------------------------

    def proper(self, c: list) -> Any:
        """`( datum* )`: a proper list, None when empty; pos on its head cell."""
        result = None
        for x in reversed(c[1:-1]):
            result = Cons(x, result)
        if result is not None:
            result.pos = _pos(c[0])
        return result

    def dotted(self, c: list) -> Any:
        """`( datum+ . datum )`: a list ending in the datum after the dot."""
        result = c[-2]
        for x in reversed(c[1:-3]):
            result = Cons(x, result)
        result.pos = _pos(c[0])
        return result

    def quoted(self, c: list) -> Cons:
        """`'datum`: (QUOTE datum), positioned at the quote mark."""
        pos = _pos(c[0])
        return Cons(Symbol(QUOTE, pos), Cons(c[1]), pos)

    def atom(self, c: list) -> Any:
        """A number, NIL or a symbol."""
        tok = c[0]
        try:
            return atom_value(str(tok), _pos(tok))
        except _BadAtom as exc:
            raise LispSyntaxError(str(exc), _pos(tok)) from None

    def string(self, c: list) -> str:
        """A string literal, escapes removed."""
        return _unescape(str(c[0])[1:-1])

    def bar(self, c: list) -> Symbol:
        """A |symbol|: its name verbatim, escapes removed."""
        return Symbol(_unescape(str(c[0])[1:-1]), _pos(c[0]))

    # -- top-level forms: (datum, pos) pairs -------------------------------

    def top_proper(self, c: list) -> Tuple[Any, Pos]:
        """A top-level list and the position of its open paren."""
        return self.proper(c), _pos(c[0])

    def top_dotted(self, c: list) -> Tuple[Any, Pos]:
        """A top-level dotted list and its position."""
        return self.dotted(c), _pos(c[0])

    def top_quoted(self, c: list) -> Tuple[Any, Pos]:
        """A top-level quoted datum and the position of the quote."""
        return self.quoted(c), _pos(c[0])

    def top_atom(self, c: list) -> Tuple[Any, Pos]:
        """A top-level number, NIL or symbol and its position."""
        return self.atom(c), _pos(c[0])

    def top_string(self, c: list) -> Tuple[Any, Pos]:
        """A top-level string and its position."""
        return self.string(c), _pos(c[0])

    def top_bar(self, c: list) -> Tuple[Any, Pos]:
        """A top-level |symbol| and its position."""
        return self.bar(c), _pos(c[0])

    def start(self, c: list) -> list:
        """The whole text: the list of (datum, pos) pairs."""
        return c


@functools.lru_cache(maxsize=None)
def _grammar_text() -> str:
    """The text of grammar.lark (read once)."""
    return (Path(__file__).with_name("grammar.lark")).read_text(encoding="utf-8")


@functools.lru_cache(maxsize=None)
def _lexer() -> Lark:
    """A plain lark front end, used to re-lex a text when diagnosing an error (built once)."""
    return Lark(_grammar_text(), parser="lalr", lexer="basic")


@functools.lru_cache(maxsize=None)
def _parser() -> Lark:
    """The LALR parser that builds data while it parses (built once, on first use)."""
    # The basic lexer: no terminal depends on the parser state, so lark's
    # contextual lexer would only add work.
    return Lark(_grammar_text(), parser="lalr", lexer="basic", transformer=_Builder())


# ---------------------------------------------------------------------------
# Public API
# ---------------------------------------------------------------------------


def check_input_size(text: str, file: str = "<string>", max_input: Optional[int] = DEFAULT_MAX_INPUT) -> None:
    """Raise LispSyntaxError "input too long" if `text` holds more than `max_input` characters.

    Leading newlines are not counted: the REPL pads each entry with them so that
    positions count lines from the start of the session.
    """
    if max_input is None or len(text) <= max_input:
        return
    body = text.lstrip("\n")
    if len(body) <= max_input:
        return
    line = len(text) - len(body) + 1
    raise LispSyntaxError(
        f"input too long: {len(body)} characters, the limit is {max_input}", Pos(file, line, 1)
    )


def read_forms_with_pos(
    text: str, file: str = "<string>", max_input: Optional[int] = DEFAULT_MAX_INPUT, first_line: int = 1
) -> List[Tuple[Any, Pos]]:
    """Read every datum of `text`, each paired with the Pos where it starts.

    Any failure is a LispSyntaxError (IncompleteInput when the text merely ended
    too early), positioned in `file`; a text longer than `max_input` characters
    is refused before it is read.  Positions count lines from `first_line` (the
    line of `file` where `text` starts).
    """
    offset = first_line - 1
    try:
        return _read(text, file, max_input, offset)
    except LispSyntaxError as exc:
        if offset and exc.pos is not None:
            exc.pos = exc.pos._replace(line=exc.pos.line + offset)
        raise


def _read(text: str, file: str, max_input: Optional[int], offset: int) -> List[Tuple[Any, Pos]]:
    """read_forms_with_pos, data positioned `offset` lines down, errors not yet."""
    if not isinstance(text, str):
        raise LispSyntaxError(f"the reader reads text, not {type(text).__name__}", Pos(file, 1, 1))
    check_input_size(text, file, max_input)
    reset = _WHERE.set((file, offset))
    try:
        return _parser().parse(text)
    except LispSyntaxError as exc:
        raise _with_line(exc, text) from None
    except UnexpectedInput as exc:
        raise _diagnose(text, file, exc) from None
    except LarkError as exc:  # any other lark failure, never shown raw
        error = LispSyntaxError(f"syntax error: {_first_line(exc)}", Pos(file, 1, 1))
        raise _with_line(error, text) from None
    except RecursionError:
        raise LispSyntaxError("input nested too deeply", Pos(file, 1, 1)) from None
    except Exception as exc:  # a reader bug must still surface as a syntax error
        message = f"internal reader error: {type(exc).__name__}: {exc}"
        raise LispSyntaxError(message, Pos(file, 1, 1)) from exc
    finally:
        _WHERE.reset(reset)


def read_all(
    text: str, file: str = "<string>", max_input: Optional[int] = DEFAULT_MAX_INPUT, first_line: int = 1
) -> list:
    """Read every datum of `text` (a file's or the REPL's input)."""
    return [datum for datum, _ in read_forms_with_pos(text, file, max_input, first_line)]


def read_one(text: str, file: str = "<string>", max_input: Optional[int] = DEFAULT_MAX_INPUT) -> Tuple[Any, int]:
    """Read the first datum of `text`; return it and the offset just past it."""
    check_input_size(text, file, max_input)
    end = _end_of_first_datum(text)
    if end is None:
        # No complete first datum: read the whole text for the precise error.
        read_forms_with_pos(text, file, max_input)
        pos = _end_pos(text, file)
        raise _with_line(IncompleteInput("end of input before any datum", pos), text)
    return read_forms_with_pos(text[:end], file)[0][0], end


def _end_of_first_datum(text: str) -> Optional[int]:
    """Offset just past the first datum's last token, or None if none is complete."""
    depth = 0
    try:
        for tok in _lexer().lex(text):
            kind = tok.type
            if kind == "LPAR":
                depth += 1
            elif kind == "RPAR":
                depth -= 1
                if depth < 0:
                    return None
                if depth == 0:
                    return tok.end_pos
            elif kind == "QUOTE" or (kind == "DOT" and depth > 0):
                continue
            elif depth == 0:
                return tok.end_pos
    except LarkError:
        return None
    return None


def _end_pos(text: str, file: str) -> Pos:
    """The Pos just past the last character of `text`."""
    line = text.count("\n") + 1
    return Pos(file, line, len(text) - (text.rfind("\n") + 1) + 1)


# ---------------------------------------------------------------------------
# Error diagnosis
# ---------------------------------------------------------------------------


def _first_line(exc: Exception) -> str:
    """The first line of an exception's message."""
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def _with_line(exc: LispSyntaxError, text: str) -> LispSyntaxError:
    """Attach the source line of the error's position (lines split at \\n as lark counts)."""
    if exc.pos is not None and exc.line_text is None:
        lines = source_lines(text)
        if 1 <= exc.pos.line <= len(lines):
            exc.line_text = lines[exc.pos.line - 1]
    return exc


class _Frame:
    """One open construct during diagnosis: a list (with its dot state) or a quote."""

    __slots__ = ("kind", "tok", "items", "dot", "after_dot")

    def __init__(self, kind: str, tok) -> None:
        self.kind = kind  # "(" or "'"
        self.tok = tok
        self.items = 0
        self.dot = None  # the DOT token once seen
        self.after_dot = 0  # data read after the dot


def _diagnose(text: str, file: str, lark_exc: UnexpectedInput) -> LispSyntaxError:
    """Scan the tokens of a text lark rejected and name its first problem."""
    stack: List[_Frame] = []

    def err(message: str, tok, incomplete: bool = False) -> LispSyntaxError:
        """Build the error at a token (or at a (line, col) pair)."""
        line, col = (tok.line, tok.column) if hasattr(tok, "line") else tok
        cls = IncompleteInput if incomplete else LispSyntaxError
        return _with_line(cls(message, Pos(file, line, col)), text)

    def finish_datum(start_tok) -> Optional[LispSyntaxError]:
        """Account for one complete datum in the innermost open construct."""
        while stack and stack[-1].kind == "'":
            start_tok = stack.pop().tok
        if stack:
            top = stack[-1]
            if top.dot is not None:
                top.after_dot += 1
                if top.after_dot > 1:
                    return err("more than one datum after the dot of a dotted list", start_tok)
            else:
                top.items += 1
        return None

    try:
        for tok in _lexer().lex(text):
            kind = tok.type
            if kind == "LPAR":
                stack.append(_Frame("(", tok))
            elif kind == "QUOTE":
                stack.append(_Frame("'", tok))
            elif kind == "RPAR":
                if not stack:
                    return err("unexpected ')'", tok)
                top = stack[-1]
                if top.kind == "'":
                    return err("unexpected ')' after a quote (nothing to quote)", tok)
                if top.dot is not None and top.after_dot == 0:
                    return err("misplaced dot: no datum after it", top.dot)
                stack.pop()
                problem = finish_datum(top.tok)
                if problem:
                    return problem
            elif kind == "DOT":
                top = stack[-1] if stack else None
                if top is None or top.kind != "(":
                    return err("misplaced dot", tok)
                if top.items == 0:
                    return err("misplaced dot: no datum before it", tok)
                if top.dot is not None:
                    return err("misplaced dot: a list has at most one dot", tok)
                top.dot = tok
            else:
                problem = finish_datum(tok)
                if problem:
                    return problem
    except UnexpectedCharacters as exc:
        return _lex_error(text, exc, err)
    except LarkError:
        pass
    lists = [f for f in stack if f.kind == "("]
    if lists:
        return err("unclosed '(' at end of input", lists[0].tok, incomplete=True)
    if stack:
        return err("quote at end of input (nothing to quote)", stack[0].tok, incomplete=True)
    # The scan found nothing: report lark's own finding (should not happen).
    line = getattr(lark_exc, "line", 1) or 1
    col = getattr(lark_exc, "column", 1) or 1
    return err(f"syntax error: {_first_line(lark_exc)}", (line, col))


def _lex_error(text: str, exc: UnexpectedCharacters, err) -> LispSyntaxError:
    """Name the problem at a character no terminal matches."""
    i = exc.pos_in_stream
    ch = text[i] if 0 <= i < len(text) else ""
    where = (exc.line, exc.column)
    if ch == '"':
        return err("unterminated string", where, incomplete=True)
    if ch == "|":
        if i > 0 and text[i - 1] == "#" and (i < 2 or not _ATOM_RE.match(text[i - 2])):
            return err("unterminated #| block comment", (exc.line, exc.column - 1), incomplete=True)
        return err("unterminated |symbol|", where, incomplete=True)
    if ch in "`,":
        return err(f"backquote syntax is not supported ({ch!r})", where)
    return err(f"unexpected character {ch!r}", where)
