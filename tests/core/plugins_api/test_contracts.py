"""Documentation and import rules for the plugin contract."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import seakeep_core
from seakeep_core import hookspecs

PLUGINS = Path(__file__).resolve().parents[3] / "plugins"


def test_every_hookspec_has_a_full_docstring():
    """Each hook documents its return contract (a 'Returns' section) and units."""
    specs = [f for name, f in inspect.getmembers(hookspecs, inspect.isfunction) if name.startswith("seakeep_")]
    assert len(specs) >= 7
    for spec in specs:
        doc = inspect.getdoc(spec) or ""
        assert "Returns" in doc and len(doc) > 150, f"hookspec {spec.__name__} lacks a full docstring"
        assert "versionadded" in doc, spec.__name__


def test_every_hookspec_is_documented_in_docs():
    text = (PLUGINS.parent / "docs" / "plugins.md").read_text(encoding="utf-8")
    for name, _ in inspect.getmembers(hookspecs, inspect.isfunction):
        if name.startswith("seakeep_"):
            assert f"`{name}`" in text, f"{name} missing from docs/plugins.md"


def _core_names_used(tree: ast.AST) -> list[tuple[int, str]]:
    used = []
    aliases = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "seakeep_core":
            if node.module != "seakeep_core":
                used.append((node.lineno, node.module))
            else:
                used.extend((node.lineno, a.name) for a in node.names)
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "seakeep_core":
                    if a.name != "seakeep_core":
                        used.append((node.lineno, a.name))
                    aliases.add(a.asname or a.name)
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases:
            used.append((node.lineno, node.attr))
    return used


def test_builtin_plugins_import_only_the_public_api():
    """Built-in plugins use only names in seakeep_core.__all__ (DESIGN.md §3): no private core modules.

    ``from seakeep_core.parsing import number`` counts as the public name ``parsing``: a public submodule.
    """
    public = set(seakeep_core.__all__) | {f"seakeep_core.{name}" for name in seakeep_core._SUBMODULES}
    offenders = []
    files = sorted(PLUGINS.rglob("*.py"))
    assert files
    for path in files:
        for line, name in _core_names_used(ast.parse(path.read_text(encoding="utf-8"))):
            if name not in public:
                offenders.append(f"{path.relative_to(PLUGINS)}:{line} uses seakeep_core {name!r}")
    assert not offenders, "\n".join(offenders)
