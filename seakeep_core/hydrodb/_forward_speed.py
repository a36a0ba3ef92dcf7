"""Forward speed from a zero-speed database: Salvesen–Tuck–Faltinsen (1970) corrections.

An approximation for slender ships at moderate Froude numbers (``docs/hydrodb.md`` §5). The
radiation coefficients are stored on the frequency of oscillation ω (the encounter frequency
once the ship moves), so the corrections are applied at each ω of that axis. In the seakeep axes
(x forward, y to port, z up; pitch positive bow down, yaw positive bow to port — the same
right-handed system as STF with the origin moved to the reference point, which the
corrections do not depend on) and the e^{+iωt} convention shared with STF, the strip-theory
mode potentials are φ5 = −x φ3 + (U/iω) φ3 and φ6 = x φ2 − (U/iω) φ2. With the complex
coefficient T = ω²A − iωB this gives, for a zero-speed T⁰,

    T(U) = (I + iU/ω · E) T⁰ (I − iU/ω · Eᵀ),   E[pitch, heave] = 1, E[yaw, sway] = −1,

that is A = A⁰ + U/ω² (E B⁰ − B⁰ Eᵀ) + U²/ω² E A⁰ Eᵀ and B = B⁰ − U (E A⁰ − A⁰ Eᵀ) + U²/ω² E B⁰ Eᵀ:
A35 = A35⁰ − U/ω² B33⁰, B35 = B35⁰ + U A33⁰, A53 = A53⁰ + U/ω² B33⁰, B53 = B53⁰ − U A33⁰,
A55 = A55⁰ + U²/ω² A33⁰, B55 = B55⁰ + U²/ω² B33⁰, and for sway/roll/yaw A26 = A26⁰ + U/ω² B22⁰,
B26 = B26⁰ − U A22⁰, A62 = A62⁰ − U/ω² B22⁰, B62 = B62⁰ + U A22⁰, A46 = A46⁰ + U/ω² B24⁰,
B46 = B46⁰ − U A24⁰, A64 = A64⁰ − U/ω² B24⁰, B64 = B64⁰ + U A24⁰, A66 = A66⁰ + U²/ω² A22⁰,
B66 = B66⁰ + U²/ω² B22⁰ (STF's relations without the transom end terms, which need sectional
coefficients that a 3-D database does not hold). The same mode rule gives the surge couplings
A15 = A15⁰ − U/ω² B13⁰ … (small for ships).

The diffraction force gets STF's speed term F_j^D(U) = F_j^D(0) − (U/iωe) Σ_m E_jm F_m^D(0) at the
encounter frequency ωe = ω − kU cos β (F5^D gains −(U/iωe) F3^D, F6^D gains +(U/iωe) F2^D); the
Froude–Krylov part is unchanged at the absolute ω. This needs the ``diffraction`` variable;
without it the zero-speed excitation is kept (with a warning).
"""

from __future__ import annotations

import warnings

import numpy as np
import xarray as xr

from ..conventions import DOFS, encounter_frequency
from ..errors import ForwardSpeedWarning, HydroDBError, InputError
from ._hydrodb import HydroDB

METHODS = ("stf", "encounter")
#: The mode-coupling matrix of the strip-theory pitch and yaw potentials.
E = np.zeros((6, 6))
E[DOFS.index("pitch"), DOFS.index("heave")] = 1.0
E[DOFS.index("yaw"), DOFS.index("sway")] = -1.0


def stf_radiation(added_mass, damping, omega, speed):
    """STF speed corrections of added mass and damping.

    Parameters
    ----------
    added_mass, damping : ndarray, shape (..., n_omega, 6, 6)
        Zero-speed A⁰ [kg, kg·m, kg·m²] and B⁰ [N·s/m, N·s, N·m·s/rad].
    omega : ndarray, shape (n_omega,)
        Frequency of oscillation [rad/s], > 0.
    speed : float or ndarray broadcastable to the leading axes
        Forward speed U [m/s] along +x.

    Returns
    -------
    (ndarray, ndarray)
        A(U), B(U) with the broadcast shape.
    """
    a0, b0 = np.asarray(added_mass, dtype=float), np.asarray(damping, dtype=float)
    u = np.asarray(speed, dtype=float)[..., None, None, None]
    w2 = (np.asarray(omega, dtype=float) ** 2)[:, None, None]
    added = a0 + u / w2 * (E @ b0 - b0 @ E.T) + u**2 / w2 * (E @ a0 @ E.T)
    damp = b0 - u * (E @ a0 - a0 @ E.T) + u**2 / w2 * (E @ b0 @ E.T)
    return added, damp


def stf_diffraction(diffraction, omega_e, speed):
    """STF speed term of the diffraction force.

    Parameters
    ----------
    diffraction : ndarray, shape (..., 6), complex
        Zero-speed diffraction force F^D(0) per unit wave amplitude [N/m, N·m/m], e^{+iωt}.
    omega_e : ndarray, broadcastable to ``diffraction.shape[:-1]``
        Signed encounter frequency [rad/s], non-zero.
    speed : float or ndarray, broadcastable likewise
        Forward speed U [m/s].

    Returns
    -------
    ndarray
        F^D(U) = F^D(0) − (U/iωe) E F^D(0).
    """
    factor = (np.asarray(speed, dtype=float) / (1j * np.asarray(omega_e, dtype=float)))[..., None]
    return diffraction - factor * (diffraction @ E.T)


def add_forward_speed(db: HydroDB, speeds, method: str = "stf", *,
                      min_encounter_omega: float | None = None) -> HydroDB:
    """Add forward speeds to a zero-speed database.

    Parameters
    ----------
    db : HydroDB
        A database with the single speed 0 m/s.
    speeds : float or array_like
        Forward speeds U [m/s] along +x, strictly increasing (negative: going astern).
    method : {"stf", "encounter"}
        ``"stf"``: Salvesen–Tuck–Faltinsen corrections of A, B (at each stored frequency of
        oscillation) and of the diffraction force (at the encounter frequency); ``"encounter"``:
        the zero-speed coefficients unchanged at every speed, so only the use of the encounter
        frequency by the motion solver accounts for speed.
    min_encounter_omega : float, optional
        Regularisation of the diffraction speed term U/(iωe), singular at ωe = 0 (following
        seas, where STF is not valid anyway): |ωe| [rad/s] is raised to at least this value
        there, with a warning. Default: half the lowest database frequency.

    Returns
    -------
    HydroDB
        With a ``speed`` axis equal to ``speeds`` and the attribute ``forward_speed_method``.
        ``added_mass_zero`` is dropped by ``"stf"`` (the corrections diverge as ω → 0);
        ``added_mass_inf`` is kept (the corrections of A vanish as ω → ∞).

    Raises
    ------
    HydroDBError
        If the database already has forward speed, or (``"stf"``) holds ω = 0 on its axis.
    InputError
        For an unknown method or invalid speeds.
    """
    if method not in METHODS:
        raise InputError(f"forward-speed method must be one of {', '.join(METHODS)}, got {method!r}")
    u = np.atleast_1d(np.asarray(speeds, dtype=float))
    if u.ndim != 1 or u.size == 0 or not np.all(np.isfinite(u)) or np.any(np.diff(u) <= 0):
        raise InputError(f"speeds must be finite and strictly increasing [m/s], got {speeds!r}")
    ds = db.dataset
    where = ds.attrs.get("source_file", "<in-memory hydro database>")
    if not np.array_equal(ds["speed"].values, [0.0]):
        raise HydroDBError(f"{where}: forward-speed corrections start from zero-speed data, but the database "
                           f"has speeds {ds['speed'].values.tolist()} m/s; use interp(speed=...) instead")
    omega = ds["omega"].values
    corrected = method == "stf" and np.any(u != 0)
    if corrected and np.any(omega <= 0):
        raise HydroDBError(f"{where}: the STF corrections are singular at omega = 0; drop that frequency "
                           f"first (e.g. db.interp(omega=db.omega[db.omega > 0]))")
    zero = ds.isel(speed=0, drop=True)
    speed_da = xr.DataArray(u, dims="speed")
    data_vars = {}
    for name, var in zero.data_vars.items():
        if "speed" not in ds[name].dims:
            data_vars[name] = var
        elif name == "added_mass_zero" and corrected:
            continue
        else:
            data_vars[name] = var.expand_dims(speed=u.size).transpose(*ds[name].dims).copy()
    if corrected:
        w_min = 0.5 * float(omega.min()) if min_encounter_omega is None else float(min_encounter_omega)
        if not w_min > 0:
            raise InputError(f"min_encounter_omega must be > 0 rad/s, got {min_encounter_omega!r}")
        _correct(data_vars, zero, omega, u, db, where, w_min)
    out = xr.Dataset(data_vars, coords={c: ds.coords[c] for c in ds.coords if c != "speed"},
                     attrs=dict(ds.attrs))
    out = out.assign_coords(speed=speed_da.assign_attrs(ds["speed"].attrs))
    out.attrs["forward_speed_method"] = (
        "stf: Salvesen, Tuck & Faltinsen (1970) corrections without end terms" if method == "stf"
        else "encounter: zero-speed coefficients at the encounter frequency")
    return HydroDB(out)


def _correct(data_vars: dict, zero: xr.Dataset, omega, u, db: HydroDB, where: str, w_min: float) -> None:
    """Replace A, B, excitation and diffraction in ``data_vars`` by their STF-corrected values."""
    dims = ("speed", "omega", "influenced_dof", "radiating_dof")
    lead = [d for d in zero["added_mass"].dims if d not in dims]
    a0 = zero["added_mass"].transpose(*lead, "omega", "influenced_dof", "radiating_dof").values
    b0 = zero["radiation_damping"].transpose(*lead, "omega", "influenced_dof", "radiating_dof").values
    u_b = u.reshape((1,) * len(lead) + (-1,)) if lead else u
    added, damp = stf_radiation(a0[..., None, :, :, :], b0[..., None, :, :, :], omega, u_b)
    out_dims = (*lead, *dims)
    for name, value in (("added_mass", added), ("radiation_damping", damp)):
        data_vars[name] = xr.DataArray(value, dims=out_dims, attrs=zero[name].attrs).transpose(
            *data_vars[name].dims)
    if "diffraction" not in zero:
        warnings.warn(f"{where}: the database has no separate diffraction force, so the STF speed term of "
                      f"the excitation is omitted (zero-speed excitation kept)", ForwardSpeedWarning, stacklevel=4)
        return
    heading = zero["heading"].values
    omega_e = encounter_frequency(omega[None, :, None], heading[None, None, :], u[:, None, None],
                                  db.water_depth, db.g)
    small = (np.abs(omega_e) < w_min) & (u[:, None, None] != 0)
    if np.any(small):
        warnings.warn(f"{where}: |encounter frequency| below min_encounter_omega = {w_min:.4g} rad/s in "
                      f"{int(small.sum())} (speed, omega, heading) cells; the STF diffraction speed term is "
                      f"evaluated there at |ωe| = {w_min:.4g} rad/s (STF is not valid near ωe = 0)",
                      ForwardSpeedWarning, stacklevel=4)
    omega_e = np.where(small, np.where(omega_e < 0, -w_min, w_min), omega_e)
    d_dims = ("omega", "heading", "influenced_dof")
    lead = [d for d in zero["diffraction"].dims if d not in d_dims]
    d0 = zero["diffraction"].transpose(*lead, *d_dims).values[..., None, :, :, :]
    d_u = stf_diffraction(d0, omega_e, u[:, None, None])
    delta = xr.DataArray(d_u - d0, dims=(*lead, "speed", *d_dims))
    for name in ("diffraction", "excitation"):
        data_vars[name] = (zero[name] + delta).assign_attrs(zero[name].attrs).transpose(*data_vars[name].dims)
