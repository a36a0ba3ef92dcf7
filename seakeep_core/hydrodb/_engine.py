"""Hydro-database engines (xarray-backend style) and :func:`open_hydrodb` dispatch."""

from __future__ import annotations

import inspect
import os
import warnings
from pathlib import Path
from typing import Any, ClassVar

from ..components import Component
from ..errors import HydroDBError, PluginError, SeakeepWarning
from ..registry import Registry, default_registry
from ._hydrodb import HydroDB


class HydroDBEngine(Component):
    """Contract for a hydrodynamic-database reader.

    Subclasses set ``name``, ``description``, ``suffixes`` (lower-case, e.g. ``(".1", ".3")``)
    and implement:

    ``guess_can_open(path) -> bool``
        cheap (suffix and a few bytes), never raises;
    ``open(path, *, <explicit keyword options>) -> HydroDB``
        parse and convert to the seakeep schema (SI, e^{+iωt}, headings relative to the ship).
        Options must be explicit keyword parameters: ``**kwargs`` is rejected.
    """

    kind: ClassVar[str] = "hydrodb_engine"
    suffixes: ClassVar[tuple[str, ...]] = ()
    url: ClassVar[str] = ""

    def guess_can_open(self, path: Path) -> bool:
        """Whether this engine recognises ``path`` (default: by suffix)."""
        return Path(path).suffix.lower() in self.suffixes

    def open(self, path: Path, **options) -> HydroDB:  # pragma: no cover - contract
        raise NotImplementedError

    @classmethod
    def open_parameters(cls) -> tuple[str, ...]:
        """Names of the keyword options ``open`` accepts."""
        sig = inspect.signature(cls.open)
        params = list(sig.parameters.values())[2:]
        if any(p.kind in (p.VAR_KEYWORD, p.VAR_POSITIONAL) for p in params):
            raise PluginError(f"hydro DB engine {cls.name!r} ({cls.__module__}) declares *args/**kwargs in "
                              f"open(); options must be explicit keyword parameters")
        return tuple(p.name for p in params)


def _engine_instance(engine: Any, registry: Registry) -> HydroDBEngine:
    if isinstance(engine, str):
        engine = registry.get("hydrodb_engine", engine)
    if isinstance(engine, type):
        engine = engine()
    if not isinstance(engine, HydroDBEngine):
        raise PluginError(f"engine must be a name, a HydroDBEngine subclass or instance, got {engine!r}")
    return engine


def guess_engines(path: Path, registry: Registry) -> list[HydroDBEngine]:
    """All registered engines that claim ``path``."""
    claimants = []
    for entry in registry.list("hydrodb_engine"):
        eng = entry.obj()
        try:
            ok = eng.guess_can_open(path)
        except Exception as exc:  # the contract says never raise; do not let one engine break dispatch
            warnings.warn(f"hydro DB engine {entry.name!r} raised in guess_can_open({path}): {exc}",
                          SeakeepWarning, stacklevel=3)
            ok = False
        if ok:
            claimants.append(eng)
    return claimants


def open_hydrodb(path: str | os.PathLike, engine: Any = None, *, registry: Registry | None = None,
                 validate: bool = True, **options) -> HydroDB:
    """Open a hydrodynamic database with the right engine.

    Parameters
    ----------
    path : str or path-like
        The solver output (a file or, for multi-file formats, the main file or its folder).
    engine : str, HydroDBEngine subclass or instance, optional
        Which reader to use; guessed from the file when omitted. Two engines claiming one file
        raise and ask for ``engine=``.
    validate : bool
        Run :meth:`HydroDB.validate` on the result (default).
    **options
        Engine options (e.g. ``ulen`` for WAMIT); unknown options raise naming the accepted ones.

    Returns
    -------
    HydroDB
        With ``source_engine``, ``source_version`` and ``source_file`` attributes stamped.
    """
    registry = registry or default_registry()
    path = Path(path)
    if not path.exists():
        raise HydroDBError(f"hydro database file {str(path)!r} does not exist")
    if engine is None:
        claimants = guess_engines(path, registry)
        if not claimants:
            names = ", ".join(e.name for e in registry.list("hydrodb_engine")) or "none installed"
            raise HydroDBError(f"{path}: no hydro DB engine recognises this file; pass engine= "
                               f"(available: {names})")
        if len(claimants) > 1:
            raise HydroDBError(f"{path}: several hydro DB engines claim this file "
                               f"({', '.join(e.name for e in claimants)}); choose one with engine=")
        eng = claimants[0]
    else:
        eng = _engine_instance(engine, registry)
    accepted = eng.open_parameters()
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        raise HydroDBError(f"hydro DB engine {eng.name!r} has no option(s) {', '.join(unknown)}; accepted: "
                           f"{', '.join(accepted) or 'none'}")
    try:
        db = eng.open(path, **options)
    except (HydroDBError, PluginError):
        raise
    except (OSError, ValueError, KeyError, IndexError, TypeError, ArithmeticError, MemoryError) as exc:
        # an engine bug or a corruption it does not check: name the file, keep the message short
        detail = (str(exc).strip().splitlines() or [""])[0]
        detail = detail if len(detail) <= 120 else detail[:120] + "…"
        raise HydroDBError(f"{path}: engine {eng.name!r} could not read the file (corrupt or unsupported "
                           f"content; {type(exc).__name__}: {detail})") from exc
    if not isinstance(db, HydroDB):
        raise PluginError(f"hydro DB engine {eng.name!r} returned {type(db).__name__}, expected HydroDB")
    entry = next((e for e in registry.list("hydrodb_engine") if e.obj is type(eng)), None)
    db.dataset.attrs.update(source_engine=eng.name, source_file=str(path),
                            source_version=entry.version if entry else "")
    return db.validate(strict_symmetry=False) if validate else db
