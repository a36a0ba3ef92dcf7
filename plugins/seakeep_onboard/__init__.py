"""The onboard page: a local web server showing the live polar diagram (``seakeep onboard``).

A Starlette application run by uvicorn (the optional extra ``seakeep[onboard]``) serves one
self-contained page — the polar as server-rendered SVG with hoverable cells, a form for the present
sea and swell or a measured spectrum from a configured folder, the present heading/speed marker,
IMO MSC.1/Circ.1228 overlays that toggle, the forecast's weather windows — and a JSON API
(``GET /api/polar``, ``POST /api/sea-state``, ``GET /api/windows``). Nothing is fetched from the
internet. See ``docs/onboard.md``.

The analysis is computed once (:class:`OnboardSession`); each sea-state update reruns only the
polar. Names load lazily, so importing the package needs neither Starlette nor uvicorn.
"""

import importlib
import importlib.util

#: what the ``onboard`` extra installs (import names)
REQUIRED = ("starlette", "uvicorn")
INSTALL_HINT = 'pip install "seakeep[onboard]"'

_EXPORTS = {
    "OnboardSession": "._session", "polar_speeds": "._session",
    "FieldError": "._input", "parse_request": "._input",
    "create_app": "._app",
    "serve": "._server", "running_server": "._server",
}
__all__ = sorted([*_EXPORTS, "INSTALL_HINT", "REQUIRED", "missing_requirements"])


def missing_requirements() -> list[str]:
    """The import names of the ``onboard`` extra that are not installed."""
    return [name for name in REQUIRED if importlib.util.find_spec(name) is None]


def __getattr__(name):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
