"""The packages of interpreter/ depend one way, lisp <- conniver <- planner <- world <- cli, with no cycle.

Every import counts, at the top of a module or inside a function, in Python and in Hy.
"""

import ast
import functools
from pathlib import Path
from typing import Dict, List, Optional, Set

import hy  # noqa: F401  -- reads the planner's Hy modules
from hy.models import Expression, List as HyList, Symbol

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "interpreter"

# A package may import its own layer and those below it; export and draw sit side by side.
LAYERS = {"lisp": 0, "conniver": 1, "planner": 2, "world": 3, "export": 4, "draw": 4, "cli": 5}
TOP = 6  # interpreter/__init__.py and __main__.py


def module_name(path: Path) -> str:
    """The dotted module name of a file under the repository."""
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def python_imports(path: Path, package: str) -> Set[str]:
    """Every module a Python file of `package` imports, absolute, each imported name a candidate submodule."""
    found: Set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            found.update(f"{source}.{alias.name}" for alias in node.names)
    return found


def _package(path: Path) -> str:
    """The package a Python file's relative imports start from."""
    me = module_name(path)
    return me if path.name == "__init__.py" else me.rpartition(".")[0]


def _hy_name(form) -> Optional[str]:
    """The dotted name a Hy import form names: a symbol, or (. a b c)."""
    if isinstance(form, Symbol):
        return str(form).replace("-", "_")
    if isinstance(form, Expression) and form and str(form[0]) == ".":
        names = [_hy_name(part) for part in form[1:]]
        return ".".join(names) if all(names) else None
    return None


def hy_imports(path: Path) -> Set[str]:
    """Every module a Hy file imports or requires, wherever the form stands."""
    found: Set[str] = set()
    stack = list(hy.read_many(path.read_text(encoding="utf-8")))
    while stack:
        form = stack.pop()
        if not isinstance(form, (Expression, HyList)):
            continue
        if isinstance(form, Expression) and form and str(form[0]) in ("import", "require"):
            for part in form[1:]:
                name = _hy_name(part)
                if name:
                    found.add(name)
        stack.extend(form)
    return found


@functools.lru_cache(maxsize=1)
def import_graph() -> Dict[str, List[str]]:
    """Module -> the project modules it imports (read once: the tests below share it)."""
    files = [p for p in PACKAGE.rglob("*") if p.suffix in (".py", ".hy") and "__pycache__" not in p.parts]
    imports = {module_name(p): (python_imports(p, _package(p)) if p.suffix == ".py" else hy_imports(p))
               for p in files}
    known = set(imports)

    def resolve(name: str) -> str:
        while name and name not in known:
            name = name.rpartition(".")[0]
        return name

    return {m: sorted({resolve(n) for n in names if n.startswith("interpreter")} - {m, ""})
            for m, names in imports.items()}


def layer(module: str) -> int:
    """The layer a module belongs to."""
    parts = module.split(".")
    return LAYERS[parts[1]] if len(parts) > 1 and parts[1] in LAYERS else TOP


def cycles(graph: Dict[str, List[str]]) -> List[List[str]]:
    """The strongly connected components of more than one module (Tarjan, iteratively)."""
    index: Dict[str, int] = {}
    low: Dict[str, int] = {}
    on_stack: Set[str] = set()
    stack: List[str] = []
    found: List[List[str]] = []
    counter = 0
    for start in graph:
        if start in index:
            continue
        work = [(start, iter(graph[start]))]
        index[start] = low[start] = counter
        counter += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, edges = work[-1]
            advanced = False
            for nxt in edges:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter
                    counter += 1
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(graph.get(nxt, []))))
                    advanced = True
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def test_every_module_sits_in_a_layer():
    graph = import_graph()
    stray = [m for m in graph if m.count(".") >= 1 and m.split(".")[1] not in LAYERS
             and m not in ("interpreter.__main__",)]
    assert stray == []


def upward_edges(graph: Dict[str, List[str]]) -> List[str]:
    """Each import of a module in a layer above the importer's, as "a -> b"."""
    return sorted(f"{m} -> {d}" for m, deps in graph.items() for d in deps if layer(d) > layer(m))


def cycle_edges(graph: Dict[str, List[str]]) -> List[str]:
    """Each import that lies on a cycle (both ends in one strongly connected component), as "a -> b"."""
    return sorted(f"{m} -> {d}" for component in cycles(graph) for m in component
                  for d in graph.get(m, []) if d in component)


def test_no_module_imports_a_layer_above_its_own():
    upward = upward_edges(import_graph())
    assert not upward, "imports of a layer above:\n  " + "\n  ".join(upward)


def test_no_import_cycle():
    on_cycles = cycle_edges(import_graph())
    assert not on_cycles, "imports on a cycle:\n  " + "\n  ".join(on_cycles)


def test_no_module_imports_by_a_name_computed_at_run_time():
    """importlib or __import__ would hide an edge from the graph this file checks."""
    hidden = [str(p.relative_to(ROOT)) for p in PACKAGE.rglob("*") if p.suffix in (".py", ".hy")
              and "__pycache__" not in p.parts
              and any(word in p.read_text(encoding="utf-8") for word in ("importlib", "__import__", "import-module"))]
    assert hidden == []


def test_the_graph_reader_sees_function_level_and_hy_imports(tmp_path):
    py = tmp_path / "m.py"
    py.write_text("def f():\n    from .x import y\n    import interpreter.lisp.data\n")
    hyf = tmp_path / "m.hy"
    hyf.write_text("(defn f [] (import interpreter.lisp.printer [to-string]) (require interpreter.planner.lisp [lq]))\n")
    assert python_imports(py, "interpreter.lisp") == {"interpreter.lisp.x.y", "interpreter.lisp.data"}
    assert hy_imports(hyf) == {"interpreter.lisp.printer", "interpreter.planner.lisp"}
    graph = {"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}
    assert cycles(graph) == [["a", "b", "c"]]
    assert cycle_edges(graph) == ["a -> b", "b -> c", "c -> a"]


def test_the_layer_check_names_each_upward_edge():
    graph = {"interpreter.lisp.evaluator": ["interpreter.conniver", "interpreter.lisp.data"],
             "interpreter.cli.main": ["interpreter.lisp.data"], "interpreter.lisp.data": []}
    assert upward_edges(graph) == ["interpreter.lisp.evaluator -> interpreter.conniver"]
