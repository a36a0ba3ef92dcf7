"""Response moments per unit significant wave height over a period grid (the input of limiting_hs).

SKP's g(T; V, μ) table (seed 001 eq. 3.9) holds only m0; the criteria also need m2 (MPE, slamming,
event rates) and m4 (Rice quantiles), so this builds one batch of unit-Hs sea states — one per
period of the grid — and calls the statistics kernel
:func:`seakeep_core.statistics.response_moments` once for all of them.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from .._arguments import angle_argument, speed_argument
from ..errors import InputError
from ..statistics import response_moments
from ..statistics._skp import unit_hs_sea_states


def _units_coordinate(transfer, labels) -> list[str] | None:
    if isinstance(transfer, Sequence) and not isinstance(transfer, xr.DataArray):
        return [str(t.attrs.get("units", "")) for t in transfer]
    units = transfer.attrs.get("units")
    return [str(units)] * len(labels) if units else None


def unit_hs_moments(transfer, periods, *, spectrum="issc", period_kind: str = "tp", ship_heading=None,
                    speed=None, wave_direction=None, spreading=None, omega=None, direction=None,
                    orders=(0, 1, 2, 4), energy_tolerance: float = 1e-2, ship_heading_deg=None, speed_kn=None,
                    wave_direction_deg=None) -> xr.DataArray:
    """Moments of responses in unit-Hs sea states over a period grid, ready for :func:`limiting_hs`.

    Parameters
    ----------
    transfer : xarray.DataArray or list of xarray.DataArray
        Transfer functions per unit wave amplitude (``Response.transfer(motions)``), as for
        :func:`~seakeep_core.statistics.response_moments`.
    periods : array_like
        Spectral periods [s] (e.g. :data:`SKP_PERIODS`), increasing.
    spectrum : str or callable
        Registered spectrum name built as ``spectrum(name, hs=1.0, <period_kind>=T)`` or a callable
        with that signature.
    period_kind : {"tp", "tz", "t1"}
        The spectrum parameter the periods are.
    ship_heading : float or array_like
        Ship heading(s) ψ [rad] relative to the mean wave direction's frame (default π); the relative
        wave heading is β = ``wave_direction`` − ψ (π: head seas for waves along 0). Or
        ``ship_heading_deg`` [deg], not both.
    speed : float or array_like
        Ship speed(s) [m/s], among the transfer's (default 0); or ``speed_kn`` [kn], not both.
    wave_direction : float
        Mean propagation direction θ̄ of the waves [rad] (default 0); or ``wave_direction_deg`` [deg].
    spreading : Spreading, optional
        Directional spreading; ``None`` for long-crested seas.
    omega, direction : array_like, optional
        Frequency grid [rad/s] (default the transfer's) and direction grid relative to the mean
        [rad] for spreading (default 10° steps round the circle).
    orders : sequence of int
        Moment orders.
    energy_tolerance : float
        Warn when the frequency grid holds less than 1 − this fraction of a spectrum's variance.

    Returns
    -------
    xarray.DataArray
        Moments with dims (``response``, ``period``, ``ship_heading``, ``speed``, ``order``), a
        ``units`` coordinate on ``response`` and ``period.attrs["period_kind"]``.
    """
    ship_heading = angle_argument("ship_heading", ship_heading, ship_heading_deg, default=np.pi)
    speed = speed_argument("speed", speed, speed_kn, default=0.0)
    wave_direction = float(angle_argument("wave_direction", wave_direction, wave_direction_deg, default=0.0))
    periods = np.atleast_1d(np.asarray(periods, dtype=float))
    if periods.ndim != 1 or not np.all(np.isfinite(periods) & (periods > 0)) or np.any(np.diff(periods) <= 0):
        raise InputError(f"periods must be finite, > 0 s and increasing, got {periods}")
    if omega is None:
        first = transfer[0] if isinstance(transfer, Sequence) and not isinstance(transfer, xr.DataArray) else transfer
        omega = np.asarray(first["omega"].values, dtype=float)
    sea, periods = unit_hs_sea_states(periods, spectrum=spectrum, period_kind=period_kind, omega=omega,
                                      spreading=spreading, direction=direction, wave_direction=wave_direction,
                                      energy_tolerance=energy_tolerance)
    m = response_moments(transfer, sea, ship_heading=ship_heading, speed=speed, orders=orders)
    if "response" not in m.dims:
        m = m.expand_dims(response=[str(m.attrs.get("label") or "response")])
    m = m.drop_vars(["sea_state", "period"], errors="ignore").rename(sea_state="period")
    m = m.assign_coords(period=("period", periods, {"units": "s", "period_kind": period_kind}))
    units = _units_coordinate(transfer, m["response"].values)
    if units is not None:
        m = m.assign_coords(units=("response", units))
    return m.transpose("response", "period", "ship_heading", "speed", "order").assign_attrs(
        period_kind=period_kind, spectrum=str(getattr(spectrum, "__name__", spectrum)), hs=1.0)
