"""Radiation coefficients and excitation on the solver's (ω, β, U) grid, at the encounter frequency."""

from __future__ import annotations

import warnings

import numpy as np

from ..errors import ForwardSpeedWarning, HydroDBError


def interp_along_omega(omega_db: np.ndarray, values: np.ndarray, omega_e: np.ndarray, low=None) -> np.ndarray:
    """Linear interpolation of ``values[speed, omega, ...]`` at ``omega_e[w, h, s]`` (vectorised).

    Below the database range the value tends linearly to ``low[speed, ...]`` (the ω → 0 limit)
    when given, else it is held constant; above the range it is held constant. Returns shape
    ``(*omega_e.shape, *values.shape[2:])``. Rows are gathered from a (speed·ω, K) table, which
    keeps the memory access contiguous.
    """
    n_s, n_w = values.shape[:2]
    tail = values.shape[2:]
    if omega_e.shape[-1] != n_s:
        raise ValueError("speed axes do not match")
    table = values.reshape(n_s * n_w, -1)
    w = np.clip(omega_e, omega_db[0], omega_db[-1])
    base = np.arange(n_s) * n_w
    if n_w == 1:
        out = table[np.broadcast_to(base, w.shape)]
    else:
        idx = np.clip(np.searchsorted(omega_db, w, side="right") - 1, 0, n_w - 2)
        frac = ((w - omega_db[idx]) / (omega_db[idx + 1] - omega_db[idx]))[..., None]
        rows = idx + base
        lower = table[rows]
        out = lower + (table[rows + 1] - lower) * frac
    if low is not None and omega_db[0] > 0:
        below = omega_e < omega_db[0]
        if np.any(below):
            low_rows = np.asarray(low).reshape(n_s, -1)[np.broadcast_to(np.arange(n_s), w.shape)]
            t = (omega_e / omega_db[0])[..., None]
            out = np.where(below[..., None], low_rows + (out - low_rows) * t, out)
    return out.reshape(*omega_e.shape, *tail)


def radiation_at_encounter(db, omega_e_abs: np.ndarray) -> tuple[np.ndarray, np.ndarray, dict]:
    """A(|ωe|) and B(|ωe|), shape (n_w, n_h, n_s, 6, 6), with a report of frequencies outside the DB.

    Below the lowest database frequency A is held at A(0) when known (else constant) and B tends
    linearly to 0; above the highest, both are held constant (A(∞) is not mixed in).
    """
    ds = db.dataset
    omega_db = ds["omega"].values
    a = ds["added_mass"].values
    b = ds["radiation_damping"].values
    a0 = ds["added_mass_zero"].values if "added_mass_zero" in ds else None
    # one gather for both: A tends to A(0) (or is held) below the database, B tends to 0
    low = np.stack([a0 if a0 is not None else a[:, 0], np.zeros_like(b[:, 0])], axis=1)
    both = interp_along_omega(omega_db, np.stack([a, b], axis=2), omega_e_abs, low=low)
    added, damping = both[..., 0, :, :], both[..., 1, :, :]
    outside = (omega_e_abs < omega_db[0]) | (omega_e_abs > omega_db[-1])
    report = {"fraction_outside_database": float(outside.mean())}
    return added, damping, report


def excitation_on_grid(db, omega: np.ndarray, heading: np.ndarray, speed: np.ndarray) -> np.ndarray:
    """Excitation F(ω, β, U) per unit wave amplitude, shape (n_w, n_h, n_s, 6), e^{+iωt}."""
    ds = db.dataset
    need_expand = np.any(heading > ds["heading"].values.max() + 1e-9) or \
        np.any(heading < ds["heading"].values.min() - 1e-9)
    grid = db
    if need_expand and ds["heading"].values.max() <= np.pi + 1e-9:
        grid = db.expand_headings()
    have = grid.dataset["heading"].values
    off = np.abs(np.mod(heading - have[0] + np.pi, 2 * np.pi) - np.pi) > 1e-9
    if have.size == 1 and np.any(off):  # 0° or 180° alone: its own mirror, nothing to interpolate from
        raise HydroDBError(f"the hydro database has the single wave heading {np.rad2deg(have[0]):.4g}°; it cannot "
                           f"give the excitation at {np.rad2deg(heading[off][0]):.4g}° (solve at "
                           f"{np.rad2deg(have[0]):.4g}° or compute more headings)")
    excitation_only = type(db)(grid.dataset[["excitation"]])  # interpolate only what is needed here
    try:
        grid = excitation_only.interp(omega=omega, heading=heading, speed=speed)
    except HydroDBError as exc:
        raise HydroDBError(f"cannot evaluate the wave excitation on the requested grid: {exc}") from None
    f = grid.dataset["excitation"].transpose("omega", "heading", "speed", "influenced_dof").values
    return np.asarray(f, dtype=complex)


def database_at_speeds(db, speeds: np.ndarray, method: str):
    """The database with the requested speeds on its speed axis (forward-speed corrections if needed)."""
    have = db.dataset["speed"].values
    if all(np.any(np.isclose(u, have, atol=1e-9)) for u in speeds):
        return db.interp(speed=speeds) if not np.array_equal(have, speeds) else db
    if have.size == 1 and have[0] == 0.0:
        if np.any(speeds > 0):
            warnings.warn(f"hydro database has zero-speed data only: forward speed approximated with "
                          f"method={method!r} (see docs/hydrodb.md)", ForwardSpeedWarning, stacklevel=5)
        return db.with_forward_speed(speeds, method=method)
    return db.interp(speed=speeds)
