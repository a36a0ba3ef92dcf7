"""Look up registered components: ``seakeep_core.plugins.list(kind)`` and ``get(kind, name)``.

Kinds: ``hydrodb_engine``, ``damping``, ``response``, ``spectrum``, ``spreading``,
``criteria_pack``, ``criterion_kind``, ``command``.
"""

from __future__ import annotations

import builtins

from .registry import KINDS, Entry, default_registry

__all__ = ["KINDS", "get", "list"]


def list(kind: str | None = None) -> builtins.list[Entry]:
    """Registered components of ``kind`` (all kinds when ``None``), each with its distribution."""
    return default_registry().list(kind)


def get(kind: str, name: str):
    """The component class (or criteria pack) registered under ``name``."""
    return default_registry().get(kind, name)
