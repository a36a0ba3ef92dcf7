"""Independent re-check of a route's legs with the direct path (issue 13 §5).

Each edge model gives its direct path (``model.direct_utilisation``); for the parametric
:class:`~seakeep_core.routing.EdgeModel` it is :func:`direct_utilisation` here: every leg is re-evaluated
WITHOUT the unit-Hs tables: the sea state at the leg's midpoint and departure time is read with
:func:`~seakeep_core.metocean.along_track` (nearest cell, linear in time), built with ``SeaState.from_components``
from the same parametric partitions and spreading, handed to ``response_moments`` at the leg's ship heading and
each speed, and every criterion evaluated on those moments. (:class:`~seakeep_core.routing.SpectralEdgeModel`
re-reads the 2-D spectrum at the leg's time instead.) A leg passes when its utilisation at the chosen speed is
≤ the limit within ``tolerance`` (the model's ``recheck_tolerance``: the tables' interpolation error,
docs/routing.md) and the next faster speed of the set is infeasible (utilisation above the limit within the
tolerance, or closed by an IMO zone) unless the chosen speed is already the fastest.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..errors import SeakeepWarning

#: relative tolerance [-] on the utilisation for the tables' interpolation and 5° spreading grid (measured ≤ 1.2 %
#: on the shipped example against a 1° direct path, docs/routing.md)
RECHECK_TOLERANCE = 0.02
#: direction step [deg] of the direct path's spread sea states (absolute grid from 0°)
RECHECK_DIRECTION_STEP_DEG = 2.5


def direct_utilisation(model, lat, lon, times, psi, speeds, *, direction_step_deg: float = RECHECK_DIRECTION_STEP_DEG
                       ) -> np.ndarray:
    """Utilisation (leg, speed) [-], largest over criteria, by the direct kernel path.

    ``model`` is the :class:`~seakeep_core.routing.EdgeModel` whose forecast, transfers, criteria and sea models
    are used (not its tables); ``lat``, ``lon`` [deg], ``times`` (datetime64), ``psi`` ship heading [rad, CCW from
    East] per leg; ``speeds`` [m/s] among the transfers'. Spread partitions are discretised on an absolute
    direction grid of ``direction_step_deg`` [deg] (finer than the tables' 5° grid about the mean).
    """
    from ..waves import SeaState

    lat, lon = np.atleast_1d(np.asarray(lat, dtype=float)), np.atleast_1d(np.asarray(lon, dtype=float))
    names = [v for p in model.parts for v in p[1:]]
    sea = model.along_track(lat, lon, np.asarray(times, dtype="datetime64[s]"), names)
    omega = model.transfers[0]["omega"].values
    direction = np.deg2rad(np.arange(0.0, 360.0, direction_step_deg))
    out = np.empty((lat.size, len(speeds)))
    for k in range(lat.size):
        components = []
        for part, hs, period, dir_name in model.parts:
            sea_model = model.models[part]
            spectrum = sea_model.factory()(hs=float(sea[hs][k]), tp=float(sea[period][k]) / model.ratio(part))
            components.append((spectrum, float(sea[dir_name][k]), sea_model.spreading))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SeakeepWarning)
            state = SeaState.from_components(components, omega=omega, direction=direction)
        out[k] = utilisation_in(model, state, psi[k], speeds)
    return out


def utilisation_in(model, sea, psi: float, speeds) -> np.ndarray:
    """Utilisation per speed [-], largest over ``model``'s criteria, in one sea state ``sea`` at ship heading
    ``psi`` [rad, CCW from East] and ``speeds`` [m/s], straight from ``response_moments`` (no tables)."""
    from ..statistics import response_moments

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SeakeepWarning)  # the energy outside the transfers is reported once
        m = response_moments(model.transfers, sea, ship_heading=float(np.mod(psi, 2 * np.pi)),
                             speed=np.asarray(speeds, dtype=float), energy_tolerance=1.0)
    m = m.squeeze([d for d in ("sea_state", "ship_heading") if d in m.dims and m.sizes[d] == 1])
    u = np.zeros(len(speeds))
    for crit in model.criteria:
        mom = {int(o): np.atleast_1d(m.sel(response=crit.response, order=o).values) for o in m["order"].values}
        u = np.maximum(u, np.asarray(crit.utilisation(mom), dtype=float).reshape(-1))
    return u


def recheck_legs(model, lat, lon, times, psi, choice, *, tolerance: float | None = None) -> dict:
    """Re-check legs (module docstring): direct utilisation at the chosen and the next faster speed.

    ``choice`` is the index of each leg's speed in ``model.speeds`` (0 = fastest); ``tolerance`` [-] defaults to
    the model's ``recheck_tolerance``. Returns
    ``recheck_utilisation`` (leg) [-], ``recheck_faster_utilisation`` (leg) [-] (NaN at the fastest speed) and
    ``recheck_ok`` (leg) bool.
    """
    tolerance = model.recheck_tolerance if tolerance is None else float(tolerance)
    choice = np.asarray(choice, dtype=int)
    u = model.direct_utilisation(lat, lon, times, psi, model.speeds)
    legs = np.arange(choice.size)
    chosen = u[legs, choice]
    faster = np.where(choice > 0, u[legs, np.maximum(choice - 1, 0)], np.nan)
    imo_closed = np.zeros(choice.size, dtype=bool)
    if model.imo is not None:
        imo_closed = model.imo_closed(lat, lon, times, psi)[legs, np.maximum(choice - 1, 0)]
    limit = model.limit
    ok_here = chosen <= limit * (1 + tolerance)
    ok_faster = (choice == 0) | (faster > limit * (1 - tolerance)) | imo_closed
    return {"recheck_utilisation": chosen, "recheck_faster_utilisation": faster, "recheck_ok": ok_here & ok_faster}
