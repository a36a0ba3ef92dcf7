"""Cross-engine comparison: how each solver's sample is opened, a cache, and a comparison helper.

``RUNS`` maps (body, solver) → (path under ``shared/data``, engine, options). A new engine joins
the comparisons by adding a row here and a tolerance row in the test module (as the AQWA engine
does); rows whose engine is not registered are skipped.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from seakeep_core import HydroDB, PluginError, default_registry, open_hydrodb

BOX = "hydro/generated/box_barge"
WECSIM = "hydro/real/wecsim"
# The box barge's damping is Capytaine's coarse-mesh result: B(sway, roll) and B(roll, sway) differ by up to
# 18.6 % of √(peak B22 · peak B44) at ω = 2.1 rad/s, beyond HydroDB.validate()'s 5 %, so it is opened without
# validate(); test_engine_physics checks what is symmetric.
BOX_SI = {"rho": 1025.0, "g": 9.81, "water_depth": np.inf, "validate": False}
RUNS: dict[tuple[str, str], tuple[str, str, dict]] = {
    ("box_barge", "capytaine"): (f"{BOX}/box_barge.nc", "capytaine", {"validate": False}),
    ("box_barge", "wamit"): (f"{BOX}/box_barge.1", "wamit", {**BOX_SI, "ulen": 1.0, "transposed_radiation": True}),
    ("box_barge", "nemoh"): (f"{BOX}/nemoh_like", "nemoh", {**BOX_SI, "reference_point": (0.0, 0.0, 0.0)}),
    # WEC-Sim sphere (README: ρ = 1000 kg/m³, g = 9.81, depth 50 m, rotation point z = −2 m)
    ("sphere", "wamit"): (f"{WECSIM}/wamit/sphere/sphere.1", "wamit", {"rho": 1000.0}),
    ("sphere", "nemoh"): (f"{WECSIM}/nemoh_v3.0.2/sphere", "nemoh", {}),
    ("sphere", "capytaine"): (f"{WECSIM}/capytaine/sphere/sphere_hydrodynamics.nc", "capytaine",
                              {"drop_nan_frequencies": True, "reference_point": (0.0, 0.0, -2.0)}),
    ("sphere", "aqwa"): (f"{WECSIM}/aqwa/sphere/sphere.AH1", "aqwa", {}),  # ρ = 1025, g = 9.807, 50 ω
    # cylinder: WAMIT and NEMOH at 3 m depth, Capytaine at 50 m (README). Their damping is not symmetric
    # within validate()'s 1 % near ω = 20 rad/s (solver noise), so they are opened without validate().
    ("cylinder", "wamit"): (f"{WECSIM}/wamit/cylinder/cyl.1", "wamit", {"rho": 1000.0, "validate": False}),
    ("cylinder", "nemoh"): (f"{WECSIM}/nemoh_v3.0.2/cylinder", "nemoh", {"validate": False}),
    ("cylinder", "capytaine"): (f"{WECSIM}/capytaine/cylinder/cylinder_hydrodynamics.nc", "capytaine",
                                {"drop_nan_frequencies": True, "validate": False}),
}

_cache: dict[tuple[str, str], HydroDB] = {}


@pytest.fixture(scope="session")
def load(data_dir):
    """``load(body, solver) -> HydroDB``, each file parsed once per session; skips unregistered engines."""

    def _load(body: str, solver: str) -> HydroDB:
        key = (body, solver)
        if key not in _cache:
            path, engine, options = RUNS[key]
            try:
                default_registry().get("hydrodb_engine", engine)
            except PluginError:
                pytest.skip(f"hydro DB engine {engine!r} is not installed")
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                _cache[key] = open_hydrodb(data_dir / path, engine=engine, **options)
        return _cache[key]

    return _load


def entry(db: HydroDB, name: str, dofs: tuple[str, ...], omega: np.ndarray, heading: float = 0.0) -> np.ndarray:
    """One coefficient on ``omega`` [rad/s] (linear, real and imaginary parts), ρ-normalised.

    A/ρ [m³…], B/ρ, X/(ρg) [m²…] so that runs made with different densities compare. ``heading`` [rad]
    must be one of the database's headings.
    """
    ds = db.dataset.sel(speed=0.0)
    if name == "excitation":
        h = int(np.argmin(np.abs(np.angle(np.exp(1j * (ds.heading.values - heading))))))
        if abs(np.angle(np.exp(1j * (ds.heading.values[h] - heading)))) > 1e-6:
            raise AssertionError(f"heading {heading} rad not in {ds.heading.values}")
        values = ds[name].isel(heading=h).sel(influenced_dof=dofs[0]).values / (db.rho * db.g)
    else:
        values = ds[name].sel(influenced_dof=dofs[0], radiating_dof=dofs[1]).values / db.rho
    w = ds.omega.values
    if omega.min() < w.min() * (1 - 1e-9) or omega.max() > w.max() * (1 + 1e-9):
        raise AssertionError(f"omega {omega.min()}–{omega.max()} outside the database's {w.min()}–{w.max()}")
    out = np.interp(omega, w, values.real)
    return out + 1j * np.interp(omega, w, values.imag) if np.iscomplexobj(values) else out


def relative_difference(a: HydroDB, b: HydroDB, entries, omega: np.ndarray) -> dict[str, float]:
    """max_ω |a − b| / max_ω max(|a|, |b|) for each (variable, dofs) in ``entries``."""
    out = {}
    for name, dofs in entries:
        va, vb = entry(a, name, dofs, omega), entry(b, name, dofs, omega)
        scale = max(np.abs(va).max(), np.abs(vb).max())
        out[f"{name}[{','.join(dofs)}]"] = float(np.abs(va - vb).max() / scale)
    return out


@pytest.fixture(scope="session")
def compare():
    """:func:`relative_difference` for test modules."""
    return relative_difference
