"""Every module of the project imports, silently, and no test skips over one that does not.

A skip is for an optional extra (Pillow, Fast Downward, pyperplan, pexpect); a project
module that fails to import fails the suite here, whatever the other tests skip.
"""

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "interpreter"
TESTS = ROOT / "tests"

# The names a test may not skip on: the project's own code.
PROJECT = ("interpreter", "tests", "baselines", "worlds", "thesis_paths")

# Run in a fresh interpreter, so that each module is imported here for the first time
# (not already by another test) and what it prints at import can be seen.
IMPORT_ALL = """
import importlib, json, sys, traceback
import hy  # the planner's .hy modules import only once hy has installed its importer
failed = {}
for name in json.loads(sys.argv[1]):
    try:
        importlib.import_module(name)
    except BaseException as exc:
        failed[name] = "".join(traceback.format_exception_only(type(exc), exc)).strip()
sys.stdout.write("\\n" + json.dumps(failed))
"""


def project_modules() -> list:
    """The dotted names of every .py and .hy module under interpreter/."""
    names = []
    for path in sorted(PACKAGE.rglob("*")):
        if path.suffix not in (".py", ".hy") or "__pycache__" in path.parts:
            continue
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        names.append(".".join(parts))
    return names


def test_the_module_list_holds_both_kinds():
    """The walk finds Python modules and the planner's Hy modules."""
    names = project_modules()
    assert "interpreter.lisp.evaluator" in names and "interpreter.cli.main" in names
    assert any((PACKAGE / Path(*n.split(".")[1:])).with_suffix(".hy").exists() for n in names)


@pytest.mark.slow
def test_every_project_module_imports_and_prints_nothing():
    """Each module under interpreter/, .py and .hy, imports in a fresh Python without a word on stdout."""
    names = project_modules()
    p = subprocess.run([sys.executable, "-c", IMPORT_ALL, json.dumps(names)], capture_output=True,
                       text=True, cwd=ROOT, timeout=300)
    assert p.returncode == 0, p.stderr[-3000:]
    printed, _, report = p.stdout.rpartition("\n")
    assert json.loads(report) == {}
    assert printed == "", f"printed at import: {printed[:500]!r}"


def _skips_on_import(tree: ast.AST):
    """(line, what) for each importorskip of a project module and each except ImportError in a test file."""
    # An optional extra is skipped with importorskip(its name); catching ImportError could hide a broken module.
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "attr", getattr(node.func, "id", None)) == "importorskip":
            arg = node.args[0] if node.args else None
            name = arg.value if isinstance(arg, ast.Constant) and isinstance(arg.value, str) else None
            if name is None or name.split(".")[0] in PROJECT:
                found.append((node.lineno, f"importorskip({name!r})"))
        elif isinstance(node, ast.ExceptHandler) and node.type is not None:
            caught = node.type.elts if isinstance(node.type, ast.Tuple) else [node.type]
            for t in caught:
                if getattr(t, "id", None) in ("ImportError", "ModuleNotFoundError"):
                    found.append((node.lineno, f"except {t.id}"))
    return found


def test_the_checker_sees_a_hidden_import_failure():
    """The scan below flags both ways a test could skip over a broken project module."""
    text = ("import pytest\nm = pytest.importorskip('interpreter.lisp.evaluator')\n"
            "pytest.importorskip('PIL')\ntry:\n    import x\nexcept (OSError, ModuleNotFoundError):\n    pass\n")
    assert _skips_on_import(ast.parse(text)) == [(2, "importorskip('interpreter.lisp.evaluator')"),
                                                 (6, "except ModuleNotFoundError")]


def test_no_test_skips_over_a_project_import():
    """No test file skips on an ImportError of the project's own modules (only optional extras may be skipped)."""
    found = {path.name: hits for path in sorted(TESTS.glob("*.py"))
             if (hits := _skips_on_import(ast.parse(path.read_text(encoding="utf-8"))))}
    assert found == {}
