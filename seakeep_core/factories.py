"""Build components by plugin name: ``response("point_acceleration", point=...)`` and friends.

Keyword names are checked against the component's parameters before it is built, so a typo gets the
same did-you-mean as the analysis file (``damping("ikeda", bk_lenght=30.0)`` → "did you mean
'bk_length'?"). Parameters ``x_deg`` [deg] and ``u_kn`` [kn] are converted to ``x`` [rad] and ``u``
[m/s] when the component takes ``x`` / ``u`` (and not the suffixed name itself).
"""

from __future__ import annotations

import attrs
import numpy as np

from ._suggest import did_you_mean
from .conventions import knots_to_ms
from .registry import Registry, default_registry

_EDGE_UNITS = {"_deg": np.deg2rad, "_kn": knots_to_ms}


def parameter_names(cls) -> set[str] | None:
    """The keyword parameters of an attrs component class (``None`` if it is not an attrs class)."""
    if not (isinstance(cls, type) and attrs.has(cls)):
        return None
    return {a.alias for a in attrs.fields(cls) if a.init}


def edge_params(params: dict, fields: set[str] | None) -> dict:
    """Convert ``*_deg`` → rad and ``*_kn`` → m/s where the component takes the unsuffixed name."""
    out = {}
    for key, value in params.items():
        suffix = next((s for s in _EDGE_UNITS if key.endswith(s)), None)
        stem = key[: -len(suffix)] if suffix else key
        if suffix and fields is not None and key not in fields and stem in fields:
            if stem in params:
                from .errors import InputError

                raise InputError(f"give either {stem!r} or {key!r}, not both")
            converted = _EDGE_UNITS[suffix](np.asarray(value, dtype=float))
            out[stem] = converted.tolist() if np.ndim(converted) else float(converted)
        else:
            out[key] = value
    return out


def _make(kind: str, name: str, registry: Registry | None, params: dict):
    from .errors import InputError

    cls = (registry or default_registry()).get(kind, name)
    fields = parameter_names(cls)
    params = edge_params(params, fields)
    if fields is not None:
        for key in params:
            if key not in fields:
                raise InputError(f"{kind} {name!r}: unknown parameter {key!r}{did_you_mean(key, fields)}; its "
                                 f"parameters: {', '.join(sorted(fields)) or 'none'}")
    try:
        return cls(**params)
    except TypeError as exc:
        raise InputError(f"{kind} {name!r}: {exc}") from None


def response(name: str, *, registry: Registry | None = None, **params):
    """A response component (see ``seakeep plugins``), e.g. ``response("point_acceleration", ...)``."""
    return _make("response", name, registry, params)


def spectrum(name: str, *, registry: Registry | None = None, **params):
    """A wave spectrum, e.g. ``spectrum("jonswap", hs=3.0, tp=10.0, gamma=3.3)`` (SI)."""
    return _make("spectrum", name, registry, params)


def spreading(name: str, *, registry: Registry | None = None, **params):
    """A spreading function, e.g. ``spreading("cos2s", s=10)``."""
    return _make("spreading", name, registry, params)


def damping(name: str, *, registry: Registry | None = None, **params):
    """A damping model, e.g. ``damping("linear", fraction={"roll": 0.05})``."""
    return _make("damping", name, registry, params)


def criteria_pack(name: str, *, registry: Registry | None = None, **options):
    """A registered criteria pack, optionally configured (e.g. ``safety_margin=0.75``)."""
    pack = (registry or default_registry()).get("criteria_pack", name)
    return pack.configure(**options) if options else pack
