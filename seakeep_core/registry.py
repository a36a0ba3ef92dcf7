"""The plugin registry: built on first use, never at import time.

:class:`Registry` owns a pluggy plugin manager. It loads the modules named in the entry-point
group ``seakeep`` (built-in plugins are registered through the same entry points as a third
party's), collects the component classes each hook returns and keys them by ``(kind, name)``.

Environment switches:

``SEAKEEP_DISABLE_PLUGIN_AUTOLOAD=1``
    load no entry points: a clean registry holding only explicitly registered plugins.
``SEAKEEP_DISABLED_PLUGINS=a,b``
    block the entry points named ``a`` and ``b``.
"""

from __future__ import annotations

import importlib.metadata as md
import os
import types
import warnings
from collections.abc import Iterable
from typing import Any

import attrs
import pluggy

from . import hookspecs
from .components import NAME_PATTERN, Component, DataComponent
from .errors import PluginError, PluginWarning

ENTRY_POINT_GROUP = "seakeep"

#: Hook name → component kind it supplies.
HOOK_KINDS: dict[str, str] = {
    "seakeep_hydrodb_engines": "hydrodb_engine",
    "seakeep_damping_models": "damping",
    "seakeep_responses": "response",
    "seakeep_spectra": "spectrum",
    "seakeep_spreading_functions": "spreading",
    "seakeep_criteria_packs": "criteria_pack",
    "seakeep_criterion_kinds": "criterion_kind",
    "seakeep_commands": "command",
}
KINDS: tuple[str, ...] = tuple(HOOK_KINDS.values())
#: Kinds whose hooks return instances (:class:`DataComponent`) → what a plugin must return.
DATA_KINDS: dict[str, str] = {
    "criteria_pack": "a seakeep_core.CriteriaPack; build pack files with seakeep_core.load_pack(path, kinds=...)",
}


@attrs.frozen
class Entry:
    """One registered component and where it came from."""

    kind: str
    name: str
    obj: Any
    plugin: str
    distribution: str
    version: str
    description: str

    @property
    def source(self) -> str:
        """Human-readable origin: plugin, distribution and defining module."""
        module = getattr(self.obj, "__module__", None) or type(self.obj).__module__
        return f"plugin {self.plugin!r} ({self.distribution} {self.version}, module {module})"


class Registry:
    """Plugin manager and component table.

    Parameters
    ----------
    autoload : bool, optional
        Load entry points of group ``seakeep``. Defaults to ``True`` unless the environment
        sets ``SEAKEEP_DISABLE_PLUGIN_AUTOLOAD=1``.
    plugins : iterable of module or object, optional
        Plugin modules (or objects with ``@hookimpl`` methods) to register explicitly.
    blocked : iterable of str, optional
        Entry-point names not to load (added to ``SEAKEEP_DISABLED_PLUGINS``).
    entry_points : iterable of importlib.metadata.EntryPoint, optional
        Use these instead of the installed ones (for tests).
    """

    def __init__(self, *, autoload: bool | None = None, plugins: Iterable[Any] = (),
                 blocked: Iterable[str] = (), entry_points: Iterable[md.EntryPoint] | None = None):
        if autoload is None:
            autoload = os.environ.get("SEAKEEP_DISABLE_PLUGIN_AUTOLOAD", "") not in ("1", "true", "yes")
        env_blocked = [b.strip() for b in os.environ.get("SEAKEEP_DISABLED_PLUGINS", "").split(",")]
        self.blocked = {b for b in (*env_blocked, *blocked) if b}
        self._pm = pluggy.PluginManager(hookspecs.PROJECT_NAME)
        self._pm.add_hookspecs(hookspecs)
        self._dists: dict[str, tuple[str, str]] = {}
        self._entries: dict[tuple[str, str], Entry] | None = None
        if autoload:
            eps = entry_points if entry_points is not None else md.entry_points(group=ENTRY_POINT_GROUP)
            for ep in sorted(eps, key=lambda e: e.name):
                self._load_entry_point(ep)
        for plugin in plugins:
            self.register(plugin)

    # -- loading -------------------------------------------------------------------------------
    def _load_entry_point(self, ep: md.EntryPoint) -> None:
        if ep.name in self.blocked or self._pm.get_plugin(ep.name) is not None:
            return
        try:
            module = ep.load()
            self._pm.register(module, name=ep.name)
            self._pm.check_pending()
        except Exception as exc:  # a broken plugin must not break the others
            if self._pm.get_plugin(ep.name) is not None:
                self._pm.unregister(name=ep.name)
            warnings.warn(f"seakeep plugin entry point {ep.name!r} ({ep.value}) failed to load and is "
                          f"ignored: {type(exc).__name__}: {exc}", PluginWarning, stacklevel=3)
            return
        dist = getattr(ep, "dist", None)
        self._dists[ep.name] = (dist.name, dist.version) if dist is not None else ("<unknown>", "")
        self._entries = None

    def register(self, plugin: Any, name: str | None = None) -> None:
        """Register a plugin module or object explicitly (programmatic assembly).

        Raises
        ------
        PluginError
            If the plugin implements a hook that does not exist, or the name is taken.
        """
        name = name or getattr(plugin, "__name__", None) or f"{type(plugin).__name__}-{id(plugin):x}"
        if self._pm.get_plugin(name) is not None:
            raise PluginError(f"a seakeep plugin named {name!r} is already registered")
        try:
            self._pm.register(plugin, name=name)
            self._pm.check_pending()
        except pluggy.PluginValidationError as exc:
            if self._pm.get_plugin(name) is not None:
                self._pm.unregister(name=name)
            raise PluginError(f"plugin {name!r} breaks the seakeep hook contract: {exc}") from None
        dist_name = getattr(plugin, "__package__", None) or name
        self._dists.setdefault(name, (f"<registered: {dist_name}>", ""))
        self._entries = None

    # -- the component table -----------------------------------------------------------------
    def _build(self) -> dict[tuple[str, str], Entry]:
        entries: dict[tuple[str, str], Entry] = {}
        for hook_name, kind in HOOK_KINDS.items():
            hook = getattr(self._pm.hook, hook_name)
            for impl in hook.get_hookimpls():
                plugin_name = self._pm.get_name(impl.plugin) or "<anonymous>"
                dist, version = self._dists.get(plugin_name, ("<unknown>", ""))
                for obj in impl.function() or ():
                    entry = self._make_entry(kind, obj, plugin_name, dist, version)
                    key = (kind, entry.name)
                    if key in entries:
                        raise PluginError(f"two {kind} components are named {entry.name!r}: one from "
                                          f"{entries[key].source}, one from {entry.source}")
                    entries[key] = entry
        return entries

    @staticmethod
    def _make_entry(kind: str, obj: Any, plugin: str, dist: str, version: str) -> Entry:
        if kind in DATA_KINDS:
            if not (isinstance(obj, DataComponent) and obj.kind == kind):
                raise PluginError(f"plugin {plugin!r} returned {obj!r} from its {kind} hook; expected "
                                  f"{DATA_KINDS[kind]}")
        elif not (isinstance(obj, type) and issubclass(obj, Component)):
            raise PluginError(f"plugin {plugin!r} returned {obj!r} from its {kind} hook; expected a "
                              f"seakeep_core component class")
        name = getattr(obj, "name", "")
        if not isinstance(name, str) or not NAME_PATTERN.match(name):
            raise PluginError(f"plugin {plugin!r}: {kind} {obj!r} has name {name!r}; expected lower-case "
                              f"letters, digits, '_' or '-' matching {NAME_PATTERN.pattern}")
        description = (getattr(obj, "description", "") or "").strip().splitlines()
        return Entry(kind, name, obj, plugin, dist, version, description[0] if description else "")

    @property
    def entries(self) -> dict[tuple[str, str], Entry]:
        """All components, keyed by ``(kind, name)``."""
        if self._entries is None:
            self._entries = self._build()
        return self._entries

    def list(self, kind: str | None = None) -> list[Entry]:
        """Registered components of one kind (or all), sorted by kind then name."""
        if kind is not None and kind not in KINDS:
            raise PluginError(f"unknown component kind {kind!r}; expected one of {', '.join(KINDS)}")
        return sorted((e for e in self.entries.values() if kind in (None, e.kind)),
                      key=lambda e: (e.kind, e.name))

    def get(self, kind: str, name: str) -> Any:
        """The component class (or pack) registered as ``name`` for ``kind``.

        Raises
        ------
        PluginError
            Naming the available components (and the closest match) when ``name`` is unknown.
        """
        entry = self.entries.get((kind, name))
        if entry is None:
            available = sorted(n for k, n in self.entries if k == kind)
            from ._suggest import did_you_mean

            raise PluginError(f"no {kind} named {name!r}{did_you_mean(name, available)}; available: "
                              f"{', '.join(available) or 'none (are the plugins installed?)'}")
        return entry.obj

    def plugin_modules(self) -> list[types.ModuleType | Any]:
        """The registered plugin objects."""
        return list(self._pm.get_plugins())


_default: Registry | None = None


def default_registry() -> Registry:
    """The process-wide registry, built on first use."""
    global _default
    if _default is None:
        _default = Registry()
    return _default


def set_default_registry(registry: Registry | None) -> Registry | None:
    """Replace the process-wide registry (``None`` rebuilds it on next use); returns the old one."""
    global _default
    old, _default = _default, registry
    return old


def resolve(kind: str, component: Any, registry: Registry | None = None) -> Any:
    """Turn a name, class or instance into a component class or instance of ``kind``."""
    if isinstance(component, str):
        return (registry or default_registry()).get(kind, component)
    return component
