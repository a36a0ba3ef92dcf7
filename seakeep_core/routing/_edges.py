"""The response-based edge model of the router: sea state → utilisation per speed → largest safe speed.

For a segment (graph edge) departed at time t the ship meets the sea state of the forecast at the segment's
midpoint: the nearest grid cell, linear in time between forecast steps (directions as unit vectors, like
:func:`~seakeep_core.metocean.along_track`). The partitions read are those :func:`~seakeep_core.voyage.simulate`
reads (wind sea + swell when the file has them, else the total sea), each a parametric spectrum of its
:class:`~seakeep_core.voyage.SeaModel`. The relative heading is β = θ − ψ with θ the partition's propagation
direction and ψ the ship heading along the segment (both radians counter-clockwise from East).

The moments come from :class:`~seakeep_core.voyage.UnitHsTable` (per unit Hs, scaled by Hs², partitions
summed), one table per partition over the speed set; each criterion's utilisation is statistic / allowable
(safety margin of the pack included) and the segment's utilisation at a speed is the largest over criteria.
The segment is sailed at the LARGEST speed of the set whose utilisation is ≤ ``limit`` (voluntary speed
reduction); its travel time is length / speed. No speed feasible, or a time outside the forecast → closed
(``inf``) at that time. Optional IMO MSC.1/Circ.1228 zones (:class:`~seakeep_core.decision.ImoGuidance`) close a
speed as hard constraints.

The forecast is pre-extracted once at every segment's cell, so a call is numpy indexing and one
interpolation of the tables, vectorised over (segments × departure times × speeds × criteria).

:class:`EdgeModelBase` holds what every edge model shares (criteria, speed set, limit, IMO zones, the speed choice
of :meth:`~EdgeModelBase.detail`); :class:`EdgeModel` (here) and :class:`~seakeep_core.routing.SpectralEdgeModel`
(2-D spectra, :mod:`._spectral`) supply the moments and the re-check's direct path.
"""

from __future__ import annotations

import warnings

import attrs
import numpy as np

from ..errors import InputError, SeakeepWarning
from ..metocean._track import _nearest
from ..voyage._simulate import _partitions, default_sea_models
from ..voyage._table import DEFAULT_SPREAD_STEP, UnitHsTable, period_ratio, snap_speeds

#: forecast steps longer than this multiple of the median step are gaps the model will not bridge
GAP_FACTOR = 1.5


@attrs.frozen
class Segments:
    """Straight (geodesic) segments the ship may sail: midpoints, headings and lengths.

    ``mid_lat``, ``mid_lon`` [deg], ``heading`` ψ [rad, CCW from East] at the midpoint, ``length`` [m].
    """

    mid_lat: np.ndarray
    mid_lon: np.ndarray
    heading: np.ndarray
    length: np.ndarray

    @classmethod
    def of(cls, obj) -> Segments:
        """The segments of a routing :class:`Graph` (or anything with the same four arrays)."""
        return cls(*(np.asarray(getattr(obj, k), dtype=float) for k in ("mid_lat", "mid_lon", "heading", "length")))

    def __add__(self, other: Segments) -> Segments:
        return Segments(*(np.concatenate([getattr(self, k), getattr(other, k)])
                          for k in ("mid_lat", "mid_lon", "heading", "length")))

    @property
    def size(self) -> int:
        return int(self.length.size)


@attrs.frozen
class EdgeDetail:
    """Everything the model knows of segments at departure times (arrays shaped like ``t``, + speed axis)."""

    utilisation: np.ndarray  # (..., speed) [-], largest over criteria
    governing: np.ndarray  # (..., speed) int, index of the governing criterion
    imo: np.ndarray  # (..., speed) bool, an IMO zone closes the speed
    choice: np.ndarray  # (...) int, index of the chosen speed (largest feasible; 0 when none)
    feasible: np.ndarray  # (...) bool
    travel: np.ndarray  # (...) s, inf when closed
    hs: np.ndarray  # (...) m, total significant wave height √Σ Hs_p²
    tp: np.ndarray  # (...) s, peak period of the most energetic partition
    direction: np.ndarray  # (...) rad, propagation direction (going-to, CCW from East) of that partition


def check_time_grid(grid, what: str = "the forecast") -> np.ndarray:
    """The forecast's times as datetime64[s]: at least two steps, none longer than GAP_FACTOR × the median."""
    grid = np.asarray(grid, dtype="datetime64[s]")
    if grid.size < 2:
        raise InputError(f"{what} needs at least two time steps to interpolate in time")
    steps = np.diff(grid).astype(np.int64)
    if np.any(steps <= 0):
        raise InputError(f"{what}'s times must be increasing and unique")
    gap = steps > GAP_FACTOR * np.median(steps)
    if np.any(gap):
        k = int(np.flatnonzero(gap)[0])
        raise InputError(f"{what} has a gap of {np.timedelta64(int(steps[k]), 's')} between {grid[k]} and "
                         f"{grid[k + 1]} (its usual step is {np.timedelta64(int(np.median(steps)), 's')}); "
                         f"fill it or cut the forecast before it")
    return grid


class EdgeModelBase:
    """What every edge model shares: criteria, speed set, limit, IMO zones, and :meth:`detail` from moments.

    A subclass sets ``forecast``, ``time_grid`` (datetime64[s]) and ``_t`` [s from epoch] and implements
    ``_moments(edge_ids, t)`` → (moments (..., speed, response, order) at ``self.speeds``, ``sea`` {name: (Hs [m],
    Tp [s], θ [rad going-to CCW from East])} of the components the IMO zones check, ``inside``), plus the direct
    path of the re-check: ``direct_utilisation(lat, lon, times, psi, speeds)`` and ``imo_closed(...)``.
    """

    #: what the model reads ("partitions" or "2-D spectra"), reported with the route
    kind = ""

    def __init__(self, segments: Segments, transfers, criteria, *, speeds, epoch, limit: float = 1.0, imo=None):
        from ..criteria._limiting import as_criteria

        self.segments = segments
        self.criteria, _ = as_criteria(criteria)
        if not (np.isfinite(limit) and 0 < limit <= 1):
            raise InputError(f"the utilisation limit must be in (0, 1] (1 − safety margin), got {limit!r}")
        self.limit = float(limit)
        self.imo = imo
        self.epoch = np.datetime64(epoch, "s")
        speeds = np.asarray(speeds, dtype=float)
        if speeds.ndim != 1 or speeds.size == 0 or np.any(~np.isfinite(speeds)) or np.any(speeds <= 0):
            raise InputError(f"speeds must be a non-empty list of speeds > 0 m/s, got {speeds.tolist()}")
        self.speeds = np.sort(np.unique(speeds))[::-1].copy()
        labels = [str(t.attrs.get("label") or t.name) for t in transfers]
        missing = sorted({c.response for c in self.criteria} - set(labels))
        if missing:
            raise InputError(f"the criteria name responses {missing} that are not among the transfers {labels}")
        needed = [lab for lab in labels if any(c.response == lab for c in self.criteria)]
        self.transfers = [transfers[labels.index(lab)] for lab in needed]
        self.responses = needed
        self._response_index = {lab: i for i, lab in enumerate(needed)}
        self.orders = tuple(sorted({int(o) for c in self.criteria for o in c.required_orders}))
        self._table_speeds = self._match_speeds(self.transfers[0])
        if imo is not None and getattr(imo, "wave_period", "tp") != "tp":
            raise InputError(f"routing evaluates the IMO zones with the peak period; set "
                             f"ImoGuidance(wave_period='tp'), got {imo.wave_period!r}")

    def _match_speeds(self, transfer) -> np.ndarray:
        if "speed" not in transfer.dims and (self.speeds.size > 1 or self.speeds[0] > 1e-6):
            raise InputError("the transfers have no speed axis; solve the motions at the routing speeds")
        return snap_speeds(self.speeds, transfer, "routing")

    def _time_weights(self, t):
        """Forecast step before ``t`` [s from epoch], weight of the one after, and inside the forecast (bool)."""
        g = self._t
        inside = np.isfinite(t) & (t >= g[0]) & (t <= g[-1])
        tt = np.where(inside, t, g[0])
        i = np.clip(np.searchsorted(g, tt, side="right") - 1, 0, g.size - 2)
        return i, (tt - g[i]) / (g[i + 1] - g[i]), inside

    def _broadcast(self, edge_ids, t):
        """``edge_ids`` (int) and ``t`` [s] broadcast (``edge_ids[:, None]`` against a 2-D ``t``)."""
        ids = np.asarray(edge_ids, dtype=np.int64)
        t = np.asarray(t, dtype=float)
        if t.ndim == 2 and ids.ndim == 1:
            ids = ids[:, None]
        return np.broadcast_arrays(ids, t)

    def inside(self, t) -> np.ndarray:
        """True where ``t`` [s from epoch] is inside the forecast."""
        return self._time_weights(np.asarray(t, dtype=float))[2]

    def detail(self, edge_ids, t) -> EdgeDetail:
        """Utilisation per speed, chosen speed and travel time of segments ``edge_ids`` departed at ``t`` [s]."""
        ids = np.asarray(edge_ids, dtype=np.int64)
        total, sea, inside = self._moments(ids, t)
        psi = self.segments.heading[ids]
        length = self.segments.length[ids]
        if inside.ndim == 2 and ids.ndim == 1:
            psi, length = psi[:, None], length[:, None]
        n_speed = self.speeds.size
        u = np.empty((len(self.criteria), *inside.shape, n_speed))
        for c, crit in enumerate(self.criteria):
            r = self._response_index[crit.response]
            u[c] = crit.utilisation({o: total[..., r, k] for k, o in enumerate(self.orders)}, check=False)
        governing = np.argmax(u, axis=0)
        umax = np.take_along_axis(u, governing[None], axis=0)[0]
        imo = self._imo(sea, psi) if self.imo is not None else np.zeros(umax.shape, dtype=bool)
        ok = (umax <= self.limit) & ~imo & inside[..., None]
        feasible = ok.any(axis=-1)
        choice = np.where(feasible, np.argmax(ok, axis=-1), 0)
        with np.errstate(divide="ignore"):
            travel = np.where(feasible, length / self.speeds[choice], np.inf)
        hs_parts = np.stack([v[0] for v in sea.values()])
        main = np.argmax(hs_parts, axis=0)
        pick = lambda k: np.take_along_axis(np.stack([v[k] for v in sea.values()]), main[None], 0)[0]  # noqa: E731
        return EdgeDetail(utilisation=umax, governing=governing, imo=imo, choice=choice, feasible=feasible,
                          travel=travel, hs=np.sqrt(np.sum(hs_parts**2, axis=0)), tp=pick(1), direction=pick(2))

    def _imo(self, sea, psi) -> np.ndarray:
        """True where an IMO MSC.1/Circ.1228 zone covers (segment, time, speed)."""
        from ..decision._imo import zone_masks

        closed = None
        for hs, tp, d in sea.values():
            z = zone_masks(self.imo, hs[..., None], tp[..., None], d[..., None], psi[..., None], self.speeds)
            closed = z if closed is None else closed | z
        return closed

    def _imo_points(self, sea, psi) -> np.ndarray:
        """(point, speed) bool from {name: (Hs, Tp, θ)} per point and the ship heading ψ [rad] per point."""
        from ..decision._imo import zone_masks

        psi = np.asarray(psi, dtype=float)[:, None]
        closed = np.zeros((psi.shape[0], self.speeds.size), dtype=bool)
        if self.imo is None:
            return closed
        for hs, tp, d in sea.values():
            closed |= zone_masks(self.imo, np.asarray(hs)[:, None], np.asarray(tp)[:, None], np.asarray(d)[:, None],
                                 psi, self.speeds[None, :])
        return closed

    def with_limit(self, limit: float):
        """The same model (tables and forecast shared) with another utilisation limit in (0, 1]."""
        import copy

        if not (np.isfinite(limit) and 0 < limit <= 1):
            raise InputError(f"the utilisation limit must be in (0, 1] (1 − safety margin), got {limit!r}")
        other = copy.copy(self)
        other.limit = float(limit)
        return other

    def __call__(self, edge_ids, t):
        """The ``edge_time`` of :func:`earliest_arrival`: (travel time [s], inf when closed; speed index)."""
        d = self.detail(edge_ids, t)
        return d.travel, d.choice

    @property
    def max_speed(self) -> float:
        """The largest speed of the set [m/s] (the A* heuristic's)."""
        return float(self.speeds[0])

    def forecast_end(self) -> float:
        """End of the forecast [s from epoch]."""
        return float(self._t[-1])


class EdgeModel(EdgeModelBase):
    """``edge_time(edge_ids, t)`` for :func:`~seakeep_core.routing.earliest_arrival` (module docstring).

    Parameters
    ----------
    segments : Segments
        The segments (graph edges, then any extra segments such as the great-circle route's).
    forecast : xarray.Dataset
        Canonical met-ocean dataset (:func:`~seakeep_core.metocean.open_metocean`) on (time, lat, lon).
    transfers : sequence of xarray.DataArray
        Response transfer functions (per unit wave amplitude) at every speed of ``speeds``.
    criteria : CriteriaPack or sequence of Criterion
        The criteria; utilisation = statistic / allowable (safety margins included).
    speeds : array_like
        The speed set [m/s]; sorted here from the largest (the service speed) down.
    epoch : datetime64
        Time zero of the model's times [s] (the departure).
    limit : float
        Largest utilisation a speed may have to be feasible (1 − the safety margin, see docs/routing.md).
    sea_models : dict, optional
        :class:`~seakeep_core.voyage.SeaModel` per partition (defaults of the voyage simulation).
    imo : ImoGuidance, optional
        IMO MSC.1/Circ.1228 zones as hard constraints.
    heading_step, n_periods : float, int
        Grid of the unit-Hs tables (relative-heading step [rad], number of peak periods).
    """

    kind = "partitions"

    @property
    def recheck_tolerance(self) -> float:
        """Relative tolerance [-] of the re-check: the tables' interpolation, 5° spreading grid (RECHECK_TOLERANCE)."""
        from ._recheck import RECHECK_TOLERANCE

        return RECHECK_TOLERANCE

    def __init__(self, segments: Segments, forecast, transfers, criteria, *, speeds, epoch, limit: float = 1.0,
                 sea_models: dict | None = None, imo=None, heading_step: float = np.deg2rad(2.5),
                 n_periods: int = 48, direction_step: float = DEFAULT_SPREAD_STEP):
        super().__init__(segments, transfers, criteria, speeds=speeds, epoch=epoch, limit=limit, imo=imo)
        self.models = {**default_sea_models(), **(sea_models or {})}
        self.forecast = forecast
        self._extract(forecast)
        self._tables(heading_step, n_periods, direction_step)

    # -- construction ---------------------------------------------------------------------------------------
    def _extract(self, forecast) -> None:
        """Full time series of every variable at the segments' cells, once (forecast gaps refused)."""
        if "lat" not in forecast.dims or "lon" not in forecast.dims or "time" not in forecast.dims:
            raise InputError("the forecast must be gridded on (time, lat, lon); got dims "
                             f"{tuple(forecast.dims)}")
        self.parts = _partitions(forecast)
        grid = check_time_grid(forecast["time"].values)
        self.time_grid = grid
        self._t = (grid - self.epoch).astype(np.int64).astype(float)
        seg = self.segments
        iy = _nearest(forecast["lat"].values.astype(float), seg.mid_lat, "latitude")
        ix = _nearest(forecast["lon"].values.astype(float), seg.mid_lon, "longitude", periodic=True)
        cells, inverse = np.unique(np.column_stack([iy, ix]), axis=0, return_inverse=True)
        self._cell = inverse.ravel()
        import xarray as xr

        names = [v for p in self.parts for v in p[1:]]
        series = forecast[names].isel(lat=xr.DataArray(cells[:, 0], dims="cell"),
                                      lon=xr.DataArray(cells[:, 1], dims="cell")).transpose("time", "cell").load()
        self._series = {n: np.asarray(series[n].values, dtype=float) for n in names}
        for n, v in self._series.items():
            bad = ~np.isfinite(v)
            if np.any(bad):
                t, c = np.unravel_index(int(np.flatnonzero(bad)[0]), v.shape)
                e = int(np.flatnonzero(self._cell == c)[0])
                raise InputError(f"the forecast has no valid {n} (land or missing) at {grid[t]} in the cell of "
                                 f"({seg.mid_lat[e]:.3f}°, {seg.mid_lon[e]:.3f}°), which a route may cross")

    def _tables(self, heading_step: float, n_periods: int, direction_step: float) -> None:
        orders = self.orders
        self.tables, self._ratio = {}, {}
        for part, _, period_name, _ in self.parts:
            model = self.models.get(part)
            if model is None:
                raise InputError(f"no sea model for partition {part!r}; give sea_models[{part!r}]")
            factory = model.factory()
            ratio = period_ratio(factory, period_name.partition("_")[0])
            tp = self._series[period_name] / ratio
            lo, hi = float(tp.min()), float(tp.max())
            periods = (np.geomspace(lo * 0.999, hi * 1.001, n_periods) if hi > lo
                       else np.array([lo * 0.999, lo * 1.001]))
            with warnings.catch_warnings():
                warnings.filterwarnings("ignore", message="the frequency grid", category=SeakeepWarning)
                self.tables[part] = UnitHsTable.build(self.transfers, spectrum=factory, spreading=model.spreading,
                                                      periods=periods, heading_step=heading_step,
                                                      speeds=self._table_speeds, orders=orders,
                                                      spread_step=direction_step)
            self._ratio[part] = ratio

    # -- evaluation -----------------------------------------------------------------------------------------
    def sea(self, edge_ids, t) -> tuple[dict, np.ndarray]:
        """Per partition (Hs [m], Tp [s], θ [rad]) at segments ``edge_ids`` and times ``t`` [s from epoch].

        Also returns a boolean array, True where ``t`` is inside the forecast. Shapes broadcast ``t`` with
        ``edge_ids[:, None]`` when ``t`` is 2-D, else with ``edge_ids``.
        """
        ids, t = self._broadcast(edge_ids, t)
        cell = self._cell[ids]
        i, w, inside = self._time_weights(t)
        out = {}
        for part, hs_name, period_name, dir_name in self.parts:
            s = self._series
            hs = (1 - w) * s[hs_name][i, cell] + w * s[hs_name][i + 1, cell]
            tp = ((1 - w) * s[period_name][i, cell] + w * s[period_name][i + 1, cell]) / self._ratio[part]
            a, b = s[dir_name][i, cell], s[dir_name][i + 1, cell]
            d = np.mod(np.arctan2((1 - w) * np.sin(a) + w * np.sin(b), (1 - w) * np.cos(a) + w * np.cos(b)),
                       2 * np.pi)
            out[part] = (hs, tp, d)
        return out, inside

    def _moments(self, edge_ids, t):
        """Moments (..., speed, response, order) from the unit-Hs tables × Hs², partitions summed."""
        sea, inside = self.sea(edge_ids, t)
        psi = self.segments.heading[edge_ids]
        if inside.ndim == 2 and np.ndim(edge_ids) == 1:
            psi = psi[:, None]
        speed_index = np.arange(self.speeds.size)
        total = None
        for part, (hs, tp, d) in sea.items():
            beta = np.mod(d - psi, 2 * np.pi)
            m = self.tables[part].moments(tp[..., None], beta[..., None], speed_index)
            m = m * (hs**2)[..., None, None, None]
            total = m if total is None else total + m
        return total, sea, inside

    def ratio(self, part: str) -> float:
        """T_file / Tp [-] of a partition's period variable under its sea model."""
        return self._ratio[part]

    def along_track(self, lat, lon, times, names):
        """The forecast's ``names`` at positions [deg] and times (datetime64) by :func:`metocean.along_track`."""
        from ..metocean import along_track

        return along_track(self.forecast, lat, lon, times, variables=names)

    def imo_closed(self, lat, lon, times, psi) -> np.ndarray:
        """(point, speed) bool: an IMO zone closes the speed at the point's sea state (read by along_track)."""
        if self.imo is None:
            return np.zeros((np.size(lat), self.speeds.size), dtype=bool)
        sea = self.along_track(lat, lon, times, [v for p in self.parts for v in p[1:]])
        return self._imo_points({part: (sea[hs].values, sea[period].values / self._ratio[part], sea[direction].values)
                                 for part, hs, period, direction in self.parts}, psi)

    def direct_utilisation(self, lat, lon, times, psi, speeds) -> np.ndarray:
        """Utilisation (point, speed) [-] by the re-check's direct kernel path (:mod:`._recheck`)."""
        from ._recheck import direct_utilisation

        return direct_utilisation(self, lat, lon, times, psi, speeds)
