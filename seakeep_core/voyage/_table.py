"""Response moments per unit Hs, tabulated once over peak period, relative heading and speed.

A linear response's spectral moments in a parametric sea state scale with Hs²: m_n = Hs² · m̂_n(Tp, β, U)
(SKP's g-table, seed 001 eq. 3.9, extended to every moment order). A voyage meets millions of sea
states, so :class:`UnitHsTable` computes m̂ once on a grid — one call of the statistics kernel — and
interpolates it: linearly in ln Tp and periodically-linearly in the relative heading β = θ − ψ. Sea and
swell add their moments. The interpolation error of the default grid (48 periods over the range met, 2.5° headings)
is tested against the direct kernel path in tests/core/voyage/test_table.py.
"""

from __future__ import annotations

import attrs
import numpy as np

from ..conventions import ms_to_knots
from ..criteria._moments import unit_hs_moments
from ..errors import InputError

#: default peak-period grid [s] of the tables
DEFAULT_PERIODS = np.geomspace(2.5, 30.0, 60)
#: default relative-heading step [rad]
DEFAULT_HEADING_STEP = np.deg2rad(2.5)
#: default direction step [rad] of a spread sea about its mean: on the monohull at 0 and 10 kn (cos-2s, s = 10,
#: Tp 5–16 s) the tables' m0 is within 0.5 % of a 1° grid at 5° steps, but off by up to 7.7 % (pitch) at 10°
DEFAULT_SPREAD_STEP = np.deg2rad(5.0)
_REFERENCE_OMEGA = np.geomspace(0.02, 40.0, 8000)


def spread_directions(step: float = DEFAULT_SPREAD_STEP) -> np.ndarray:
    """Directions [rad] relative to a spread sea's mean, every ``step`` round the circle, one on the mean."""
    n = max(4, round(2 * np.pi / step))
    return (np.arange(n) - n // 2) * (2 * np.pi / n)


def snap_speeds(speeds, transfer, what: str) -> np.ndarray:
    """``speeds`` [m/s] replaced by the transfer's own speed values, each of which must be there (rtol 1e-4).

    A transfer without a ``speed`` axis holds at every speed: ``speeds`` are returned as they are. ``what`` names
    the speeds in the error ("route", "routing").
    """
    speeds = np.asarray(speeds, dtype=float)
    if "speed" not in transfer.dims:
        return speeds
    available = np.asarray(transfer["speed"].values, dtype=float)
    far = [float(s) for s in speeds if not np.any(np.isclose(available, s, rtol=1e-4, atol=1e-6))]
    if far:
        raise InputError(f"{what} speeds {np.round(ms_to_knots(np.asarray(far)), 3).tolist()} kn are not among the "
                         f"transfers' speeds {np.round(ms_to_knots(available), 3).tolist()} kn; solve the motions "
                         f"at every {what} speed")
    return available[[int(np.argmin(np.abs(available - s))) for s in speeds]]


def period_ratio(spectrum, kind: str) -> float:
    """T_kind / Tp [-] of a spectrum shape (``spectrum(hs=1, tp=1)`` callable), by quadrature.

    ``kind`` is ``"tp"``, ``"t01"`` (2π m0/m1), ``"t02"`` (2π √(m0/m2)) or ``"tm10"`` (2π m−1/m0).
    """
    if kind == "tp":
        return 1.0
    tp = 10.0  # peak at 0.63 rad/s: the grid reaches 60 peak frequencies, so the tails are resolved
    w = _REFERENCE_OMEGA
    s = np.asarray(spectrum(hs=1.0, tp=tp).density(w), dtype=float)
    m = {n: np.trapezoid(s * w**n, w) for n in (-1, 0, 1, 2)}
    periods = {"t01": 2 * np.pi * m[0] / m[1], "t02": 2 * np.pi * np.sqrt(m[0] / m[2]),
               "tm10": 2 * np.pi * m[-1] / m[0]}
    if kind not in periods:
        raise InputError(f"period kind must be one of tp, t01, t02, tm10, got {kind!r}")
    ratios = {k: v / tp for k, v in periods.items()}
    return float(ratios[kind])


@attrs.frozen
class UnitHsTable:
    """m̂_n(response, Tp, β, U): moments per unit Hs of one sea-state model (spectrum shape + spreading).

    Build it with :meth:`build`; read it with :meth:`moments`.
    """

    values: np.ndarray  # (period, heading, speed, response, order), the layout the interpolation gathers
    responses: tuple[str, ...]
    periods: np.ndarray  # Tp [s], increasing
    headings: np.ndarray  # β [rad], 0 … 2π − step, uniform
    speeds: np.ndarray  # [m/s]
    orders: tuple[int, ...]
    units: tuple[str, ...]

    @classmethod
    def build(cls, transfers, *, spectrum, spreading=None, periods=DEFAULT_PERIODS,
              heading_step: float = DEFAULT_HEADING_STEP, speeds=(0.0,), orders=(0, 1, 2, 4),
              omega=None, direction=None, spread_step: float = DEFAULT_SPREAD_STEP) -> UnitHsTable:
        """Tabulate with one kernel call.

        Parameters
        ----------
        transfers : list of xarray.DataArray
            Response transfer functions per unit wave amplitude.
        spectrum : callable
            ``spectrum(hs=1.0, tp=T)`` → an object with ``density(omega)`` [m²·s/rad].
        spreading : Spreading, optional
            Directional spreading about the mean direction (None: long-crested).
        periods : array_like
            Peak periods [s], increasing.
        heading_step : float
            Relative-heading step [rad]; must divide 2π.
        speeds : array_like
            Ship speeds [m/s], among the transfers'.
        omega, direction : array_like, optional
            Frequency grid [rad/s] (default the transfers') and the spreading's direction grid relative to the
            mean [rad] (default :func:`spread_directions` of ``spread_step``).
        spread_step : float
            Direction step [rad] of the default spreading grid (5°; a sharp roll resonance in oblique seas may
            need finer).
        """
        n = round(2 * np.pi / heading_step)
        if n < 4 or not np.isclose(n * heading_step, 2 * np.pi):
            raise InputError(f"heading_step must divide 360° into at least 4 steps, got {np.rad2deg(heading_step)}°")
        beta = np.arange(n) * (2 * np.pi / n)
        if direction is None and spreading is not None:
            direction = spread_directions(spread_step)
        m = unit_hs_moments(list(transfers), periods, spectrum=spectrum, period_kind="tp",
                            ship_heading=np.mod(-beta, 2 * np.pi), speed=np.asarray(speeds, dtype=float),
                            wave_direction=0.0, spreading=spreading, omega=omega, direction=direction,
                            orders=orders)
        units = tuple(str(u) for u in m["units"].values) if "units" in m.coords else ("",) * m.sizes["response"]
        return cls(values=np.ascontiguousarray(m.values.transpose(1, 2, 3, 0, 4)),
                   responses=tuple(str(r) for r in m["response"].values),
                   periods=np.asarray(m["period"].values, dtype=float), headings=beta,
                   speeds=np.atleast_1d(np.asarray(speeds, dtype=float)), orders=tuple(int(o) for o in orders),
                   units=units)

    def moments(self, tp, beta, speed_index) -> np.ndarray:
        """Interpolated m̂ (*shape, response, order) at peak periods ``tp`` [s] and headings ``beta`` [rad].

        ``tp``, ``beta`` and ``speed_index`` (indices into :attr:`speeds`) broadcast to one shape.
        Periods outside the table's range raise :class:`InputError`.
        """
        tp, beta, speed_index = np.broadcast_arrays(np.asarray(tp, dtype=float), np.asarray(beta, dtype=float),
                                                    np.asarray(speed_index))
        p = self.periods
        bad = ~np.isfinite(tp) | (tp < p[0] * (1 - 1e-12)) | (tp > p[-1] * (1 + 1e-12))
        if np.any(bad):
            raise InputError(f"peak period {tp[bad].ravel()[0]:.4g} s is outside the table's {p[0]:.4g}–{p[-1]:.4g} s")
        x = np.interp(np.log(tp), np.log(p), np.arange(p.size))
        i = np.minimum(x.astype(int), p.size - 2)
        u = (x - i)[..., None, None]
        nh = self.headings.size
        y = np.mod(beta, 2 * np.pi) / (2 * np.pi / nh)
        j = np.floor(y).astype(int) % nh
        v = (y - np.floor(y))[..., None, None]
        j1 = (j + 1) % nh
        n_p, _, n_s, n_r, n_o = self.values.shape
        rows = self.values.reshape(n_p * nh * n_s, n_r, n_o)  # one contiguous (response, order) block per corner
        s = np.asarray(speed_index)
        a, b = (i * nh + j) * n_s + s, (i * nh + j1) * n_s + s
        step = nh * n_s  # the next period
        return ((1 - u) * ((1 - v) * rows.take(a, axis=0) + v * rows.take(b, axis=0))
                + u * ((1 - v) * rows.take(a + step, axis=0) + v * rows.take(b + step, axis=0)))
