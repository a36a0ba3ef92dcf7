"""The SKP table g(T; V, μ): RMS response per unit significant wave height against wave period.

SKP (VTT; seed 001, eq. 3.9) writes the mean-square response in a two-parameter spectrum
S(ω) = Hs² f(ω; T) as m0 = Hs² g(T; V, μ)², so g is the RMS for Hs = 1 m, tabulated for modal
periods 3–30 s in ISSC and JONSWAP seaways; limiting wave heights follow as criterion / g.
"""

from __future__ import annotations

import warnings

import numpy as np
import xarray as xr

from .._arguments import angle_argument, speed_argument
from ..errors import InputError, SeakeepWarning
from ._inputs import GridSeaState, angles, transfer_arrays
from ._kernel import response_moments

#: fine frequency grid [rad/s] on which the spectrum's own variance is integrated for the warning
_REFERENCE_OMEGA = np.geomspace(0.01, 60.0, 6000)


def _trapezoid_weights(x: np.ndarray) -> np.ndarray:
    if x.size == 1:
        return np.ones(1)
    dx = np.diff(x)
    return np.concatenate([[dx[0]], dx[:-1] + dx[1:], [dx[-1]]]) / 2.0


def _periodic_weights(theta: np.ndarray) -> np.ndarray:
    """Trapezoidal weights [rad] on a direction grid that spans the full circle."""
    order = np.argsort(np.mod(theta, 2 * np.pi))
    ordered = np.mod(theta, 2 * np.pi)[order]
    gaps = np.diff(np.append(ordered, ordered[0] + 2 * np.pi))
    weights = np.empty_like(gaps)
    weights[order] = (gaps + np.roll(gaps, 1)) / 2.0
    return weights


def _densities(spectrum, period_kind, periods, omega, registry) -> tuple[np.ndarray, np.ndarray]:
    from ..factories import spectrum as spectrum_factory

    grid, reference = [], []
    for period in periods:
        params = {"hs": 1.0, period_kind: float(period)}
        if isinstance(spectrum, str):
            spec = spectrum_factory(spectrum, registry=registry, **params)
        elif callable(spectrum):
            spec = spectrum(**params)
        else:
            raise InputError(f"spectrum must be a registered name or a callable(hs=, {period_kind}=), "
                             f"got {spectrum!r}")
        if not hasattr(spec, "density"):
            raise InputError(f"spectrum {spectrum!r} built {type(spec).__name__}, which has no density(omega)")
        grid.append(spec.density(omega))
        reference.append(spec.density(_REFERENCE_OMEGA))
    return np.asarray(grid, dtype=float), np.asarray(reference, dtype=float)


def unit_hs_sea_states(periods, *, spectrum="issc", period_kind="tp", omega, spreading=None, direction=None,
                       wave_direction: float = 0.0, energy_tolerance: float = 1e-2, registry=None):
    """A batch of unit-Hs sea states, one per period, on one (ω, θ) grid: the input of SKP-type tables.

    Parameters are as for :func:`rms_per_unit_hs`; ``wave_direction`` [rad] is the mean propagation
    direction. Returns ``(sea_state, periods)``: a batched sea state whose ``parameters["period"]`` are
    the periods [s], and the periods as an array. Warns when the ω grid captures less than
    1 − ``energy_tolerance`` of a spectrum's variance (against a fine reference grid 0.01–60 rad/s).
    """
    periods = np.atleast_1d(np.asarray(periods, dtype=float))
    if periods.ndim != 1 or not np.all(np.isfinite(periods) & (periods > 0)):
        raise InputError(f"periods must be finite and > 0 s, got {periods}")
    omega = np.asarray(omega, dtype=float)
    omega = omega[omega > 0]
    density, reference = _densities(spectrum, period_kind, periods, omega, registry)
    variance = density * _trapezoid_weights(omega)[None, :]
    captured = variance.sum(axis=1) / np.trapezoid(reference, _REFERENCE_OMEGA, axis=1)
    if np.any(captured < 1.0 - energy_tolerance):
        worst = int(np.argmin(captured))
        warnings.warn(f"the frequency grid [{omega[0]:.4g}, {omega[-1]:.4g}] rad/s captures only "
                      f"{100 * captured[worst]:.3g} % of the spectrum's variance at {period_kind} = "
                      f"{periods[worst]:.4g} s; pass a wider omega=", SeakeepWarning, stacklevel=3)
    if spreading is None:
        theta, spread = np.zeros(1), np.ones(1)
    else:
        theta = (np.deg2rad(np.arange(-180.0, 180.0, 10.0)) if direction is None
                 else angles(angle_argument("direction", direction), "direction"))
        spread = np.asarray(spreading.density(theta), dtype=float) * _periodic_weights(theta)
        if not spread.sum() > 0:
            raise InputError("spreading has no weight on the direction grid")
        spread = spread / spread.sum()
    sea = GridSeaState(omega, np.mod(wave_direction + theta, 2 * np.pi),
                       variance[:, :, None] * spread[None, None, :], parameters={"period": periods})
    return sea, periods


def rms_per_unit_hs(transfer, periods, *, spectrum="issc", period_kind="tp", heading=None, speed=None,
                    spreading=None, omega=None, direction=None, energy_tolerance=1e-2, registry=None,
                    heading_deg=None, speed_kn=None, **options) -> xr.DataArray:
    """RMS response for unit significant wave height, g(T; V, β), from the moment kernel.

    Parameters
    ----------
    transfer : xarray.DataArray or list of xarray.DataArray
        Transfer functions per unit wave amplitude (see :func:`response_moments`).
    periods : array_like
        Wave periods T [s] (SKP: modal periods 3–30 s), all > 0.
    spectrum : str or callable
        Registered spectrum name (``"issc"``, ``"jonswap_ittc"``, …) built as
        ``seakeep_core.spectrum(name, hs=1.0, <period_kind>=T)``, or any callable with that signature
        returning an object with ``density(omega)`` [m²·s/rad].
    period_kind : str
        Keyword that the spectrum takes for the period (``"tp"`` modal, ``"tz"``, ``"t1"``).
    heading : float or array_like
        Mean wave heading(s) β relative to the ship [rad] (default π head seas, 0 following; SKP's μ);
        or ``heading_deg`` [deg], not both.
    speed : float or array_like
        Ship speed(s) [m/s], among the transfer's (default 0); or ``speed_kn`` [kn], not both.
    spreading : Spreading, optional
        Directional spreading (object with ``density(relative_direction)`` [1/rad]); ``None`` for
        long-crested seas. Its weights on ``direction`` are normalised to sum to 1.
    omega : array_like, optional
        Frequency grid [rad/s] (trapezoidal quadrature); default the transfer's.
    direction : array_like, optional
        Direction grid [rad] relative to the mean for ``spreading``, spanning the full circle
        (periodic trapezoidal weights); default 10° steps.
    energy_tolerance : float
        Warn when the frequency grid captures less than 1 − this fraction [-] of a spectrum's
        variance (integrated on a fine reference grid 0.01–60 rad/s).
    registry : seakeep_core.Registry, optional
        Where to look up a spectrum given by name (default: the default registry).
    **options
        Passed to :func:`response_moments`.

    Returns
    -------
    xarray.DataArray
        g [response units per metre of Hs], dims (``period``, ``heading``, ``speed``[, ``response``]).
    """
    beta = angles(angle_argument("heading", heading, heading_deg, default=np.pi), "heading")
    speed = speed_argument("speed", speed, speed_kn, default=0.0)
    omega = transfer_arrays(transfer).omega if omega is None else omega
    sea, periods = unit_hs_sea_states(periods, spectrum=spectrum, period_kind=period_kind, omega=omega,
                                      spreading=spreading, direction=direction, energy_tolerance=energy_tolerance,
                                      registry=registry)
    m0 = response_moments(transfer, sea, ship_heading=np.mod(-beta, 2 * np.pi), speed=speed, orders=(0,),
                          **options).sel(order=0, drop=True)
    out = np.sqrt(m0).drop_vars(["sea_state", "period"]).rename(sea_state="period", ship_heading="heading")
    out = out.assign_coords(heading=("heading", beta, {"units": "rad", "long_name": "wave heading"}),
                            period=("period", periods, {"units": "s", "long_name": f"wave period {period_kind}"}))
    units = m0.attrs.get("response_units", "")
    dims = [d for d in ("period", "heading", "speed", "response") if d in out.dims]
    return out.transpose(*dims).assign_attrs(
        long_name="RMS response per unit significant wave height g(T; V, β)",
        units=f"{units}/m" if units else "1/m", spectrum=str(getattr(spectrum, "__name__", spectrum)),
        period_kind=period_kind, label=m0.attrs.get("label", ""))
