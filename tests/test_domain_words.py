"""The general code names no domain's words: they come from the domain's declaration.

Every .py and .hy file under the packages of COVERED is read as code -- its comments and
docstrings left out -- and must name none of WORDS: the boxes domain's agent and
predicates, its door states, and its door, room and box names (docs/domains.md, "The
declaration", says how a domain declares them instead).

A string of the command line's help that says it gives "the default domain"'s example
(`a main goal, e.g. '(INROOM BOX3 R5)' in the default domain`) may name that domain's words.
"""

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# The packages whose code must name no domain word.
COVERED = ("interpreter/world", "interpreter/export", "interpreter/draw", "interpreter/lisp",
           "interpreter/conniver", "interpreter/planner", "interpreter/cli")

# A string that says its words are the default domain's example.
DEFAULT_EXAMPLE = "the default domain"

WORDS = re.compile(r"HAIRRY-REASONER|\bINROOM\b|\bNEXTTO\b|\bSTATE\b|\bOPEN\b|\bCLOSED\b|\bCONNECTS\b"
                   r"|\bOPEN-INTO\b|\bD\d+-\d+\b|\bR\d+\b|\bBOX\d+\b")

# Files of COVERED that still name a domain word in code, with the words.  The test fails on
# any other word, and on an entry that is no longer needed, so the list only shrinks.
NOT_YET: dict = {}


def python_code_words(text: str, path: str) -> list:
    """(line, word) of each domain word in a Python file's names and strings, docstrings and the default domain's examples left out."""
    tree = ast.parse(text, path)
    docs = set()
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(body, list):
            # Docstrings, and string statements standing alone (comments in all but name).
            docs.update(id(s.value) for s in body
                        if isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant)
                        and isinstance(s.value.value, str))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docs:
            texts = [] if DEFAULT_EXAMPLE in node.value else [node.value]
        elif isinstance(node, ast.Name):
            texts = [node.id]
        elif isinstance(node, ast.Attribute):
            texts = [node.attr]
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef)):
            texts = [node.name]
        else:
            continue
        out += [(node.lineno, node.col_offset, m.start(), m.group()) for t in texts for m in WORDS.finditer(t)]
    return [(line, w) for line, _, _, w in sorted(out)]


def hy_code_words(text: str, path: str) -> list:
    """(line, word) of each domain word in a Hy file's symbols and strings, comments and docstrings left out."""
    import hy
    import hy.models as m

    out = []

    def docstring_index(form) -> int:
        """The index of a defn's or defclass's docstring in form, or -1."""
        if not isinstance(form, m.Expression) or not form or not isinstance(form[0], m.Symbol):
            return -1
        head = str(form[0])
        if head == "defclass":
            return 3
        if head in ("defn", "defmacro"):
            return 4 if len(form) > 1 and isinstance(form[1], m.List) else 3
        return -1

    def walk(x) -> None:
        """Collect the words of x and of everything in it."""
        if isinstance(x, (m.String, m.Symbol, m.Keyword)):
            out.extend((getattr(x, "start_line", 0), w.group()) for w in WORDS.finditer(str(x)))
            return
        if isinstance(x, m.Sequence):
            skip = docstring_index(x)
            for i, y in enumerate(x):
                if i == skip and isinstance(y, m.String):
                    continue
                walk(y)

    for form in hy.read_many(text, filename=path):
        walk(form)
    return out


def code_words(path: Path) -> list:
    """(line, word) of each domain word in the code of path (a .py or .hy file)."""
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".hy":
        return hy_code_words(text, str(path))
    return python_code_words(text, str(path))


def covered_files() -> list:
    """Every .py and .hy file of the packages in COVERED, as paths relative to the repository."""
    return sorted(str(p.relative_to(ROOT)) for d in COVERED for p in (ROOT / d).rglob("*")
                  if p.suffix in (".py", ".hy"))


@pytest.mark.parametrize("name", covered_files())
def test_the_code_names_no_domain_word(name):
    words = code_words(ROOT / name)
    allowed = NOT_YET.get(name, set())
    assert [(line, w) for line, w in words if w not in allowed] == []
    assert allowed <= {w for _, w in words}, "an entry of NOT_YET is no longer needed: remove it"


def test_the_reader_finds_words_in_code_but_not_in_comments_or_docstrings():
    py = ('"""INROOM in a docstring."""\n'
          '# STATE in a comment\n'
          'def f():\n'
          '    """OPEN in a docstring."""\n'
          '    return f"{x} IN ROOM" + "(STATE D4-7 OPEN)"\n'
          'ROBOT = "HAIRRY-REASONER"\n'
          'HELP = "a goal, e.g. (INROOM BOX3 R5) in the default domain"\n'
          'OTHER = "a goal, e.g. (INROOM BOX3 R5) in the thesis domain"\n')
    assert python_code_words(py, "x.py") == [(5, "STATE"), (5, "D4-7"), (5, "OPEN"), (6, "HAIRRY-REASONER"),
                                             (8, "INROOM"), (8, "BOX3"), (8, "R5")]
    hy_text = (';; INROOM in a comment\n'
               '(defn f [x]\n'
               '  "NEXTTO in a docstring."\n'
               '  (S "CONNECTS"))\n'
               '(defclass C []\n'
               '  "CLOSED in a docstring."\n'
               '  (defn [classmethod] g [cls] "R5 in a docstring." (S "R5")))\n')
    assert hy_code_words(hy_text, "x.hy") == [(4, "CONNECTS"), (7, "R5")]
