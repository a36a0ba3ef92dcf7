"""The import graph of seakeep_core's subpackages and top-level modules has no cycle.

Every ``import`` statement counts, also those inside functions (a lazy import is still a dependency);
the graph is read from the source with ``ast``, so nothing is imported. Units are the top-level names
under ``seakeep_core/`` (``registry``, ``criteria``, ``analysis``, …); the root ``__init__`` (lazy
exports by name) is not a unit.
"""

from __future__ import annotations

import ast
import itertools
from pathlib import Path

import seakeep_core

ROOT = Path(seakeep_core.__file__).resolve().parent


def _unit_of(module: str) -> str | None:
    """``seakeep_core.criteria._loader`` → ``criteria``; ``None`` for the root package or an attribute of it."""
    parts = module.split(".")
    if parts[0] != "seakeep_core" or len(parts) < 2:
        return None
    name = parts[1]
    return name if (ROOT / f"{name}.py").is_file() or (ROOT / name / "__init__.py").is_file() else None


def _module_name(path: Path) -> tuple[str, list[str]]:
    """Dotted module name of ``path`` and the package it is in (as a list of parts)."""
    parts = ["seakeep_core", *path.relative_to(ROOT).with_suffix("").parts]
    if parts[-1] == "__init__":
        parts = parts[:-1]
        return ".".join(parts), parts
    return ".".join(parts), parts[:-1]


def _imports(path: Path) -> list[tuple[str, int]]:
    """(imported module, line) for every import of a seakeep_core module in ``path``."""
    _, package = _module_name(path)
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            if node.module is None:  # from . import x, y: x and y may be modules
                found += [(f"{module}.{a.name}", node.lineno) for a in node.names]
            else:
                found.append((module, node.lineno))
    return found


def import_graph() -> dict[str, dict[str, str]]:
    """unit → {imported unit: 'file:line' of the first such import}."""
    graph: dict[str, dict[str, str]] = {}
    for path in sorted(ROOT.rglob("*.py")):
        source = _unit_of(_module_name(path)[0])
        if source is None:
            continue
        for module, line in _imports(path):
            target = _unit_of(module)
            if target is not None and target != source:
                graph.setdefault(source, {}).setdefault(target, f"{path.relative_to(ROOT.parent)}:{line}")
    return graph


def _find_cycle(graph: dict[str, dict[str, str]]) -> list[str] | None:
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, {})):
            if state.get(nxt) == 1:
                return [*stack[stack.index(nxt):], nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (cycle := visit(node)):
            return cycle
    return None


def test_the_graph_is_read():
    """Sanity of the reader itself: known edges are found (analysis uses motions; criteria uses the registry)."""
    graph = import_graph()
    assert "motions" in graph["analysis"] and "registry" in graph["criteria"]
    assert _find_cycle({"a": {"b": ""}, "b": {"c": ""}, "c": {"a": ""}}) == ["a", "b", "c", "a"]
    assert _find_cycle({"a": {"b": ""}, "b": {}}) is None


def test_no_import_cycle_between_core_subpackages():
    graph = import_graph()
    cycle = _find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(
        f"{a} ({graph[a][b]})" for a, b in itertools.pairwise(cycle)) + f" -> {cycle[-1]}"


def test_the_registry_does_not_import_the_packages_of_its_components():
    """The registry depends only on the contracts (components, hookspecs), never on criteria, hydrodb, …."""
    allowed = {"components", "errors", "hookspecs", "_suggest"}
    assert set(import_graph().get("registry", {})) <= allowed


def test_core_never_imports_a_plugin():
    """The core depends on no plugin package (plugins depend on the core; DESIGN.md §3).

    Plugins reach the CLI through the ``seakeep_commands`` hook, not through an import in ``cli.py``.
    """
    repository_plugins = Path(__file__).resolve().parents[2] / "plugins"
    plugins = {p.name for p in repository_plugins.iterdir() if p.is_dir() and p.name.startswith("seakeep_")}
    assert "seakeep_onboard" in plugins
    offending = [f"{path.relative_to(ROOT)}:{line} imports {module}"
                 for path in sorted(ROOT.rglob("*.py")) for module, line in _all_imports(path)
                 if module.split(".")[0] in plugins]
    assert not offending, offending


def _all_imports(path: Path) -> list[tuple[str, int]]:
    """(absolute module name, line) of every absolute import in ``path``."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            found.append((node.module, node.lineno))
    return found
