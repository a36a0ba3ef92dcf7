"""Routes: great-circle legs between waypoints on the WGS-84 ellipsoid, sailed at a speed per leg.

Geodesics come from :class:`pyproj.Geod` (Karney's algorithm, accurate to nanometres), so a "leg" is
the shortest path on the ellipsoid between two waypoints — what a great-circle sailing approximates.
Positions are (latitude, longitude) in degrees at the edge; courses are true courses in degrees,
clockwise from North, as a ship's officer reads them. Inside, times are seconds after departure.
"""

from __future__ import annotations

import attrs
import numpy as np
from pyproj import Geod

from ..conventions import KNOT
from ..errors import InputError

#: the WGS-84 ellipsoid used for every geodesic
GEOD = Geod(ellps="WGS84")


def _waypoints(value) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise InputError(f"waypoints must be a sequence of (lat, lon) pairs in degrees, got shape {arr.shape}")
    if arr.shape[0] < 2:
        raise InputError(f"a route needs at least two waypoints, got {arr.shape[0]}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"waypoints must be finite, got {arr.tolist()}")
    bad = np.flatnonzero(np.abs(arr[:, 0]) > 90.0)
    if bad.size:
        raise InputError(f"waypoint {int(bad[0])}: latitude {arr[bad[0], 0]} deg is outside [-90, 90]")
    bad = np.flatnonzero(np.abs(arr[:, 1]) > 360.0)
    if bad.size:
        raise InputError(f"waypoint {int(bad[0])}: longitude {arr[bad[0], 1]} deg is outside [-360, 360]")
    arr = arr.copy()
    arr[:, 1] = (arr[:, 1] + 180.0) % 360.0 - 180.0
    arr.setflags(write=False)
    return arr


def _departure(value):
    if value is None:
        return None
    try:
        return np.datetime64(value, "s")
    except (TypeError, ValueError) as exc:
        raise InputError(f"departure must be a date-time (e.g. '2024-01-05T06:00'), got {value!r}") from exc


@attrs.frozen
class Route:
    """A voyage plan: waypoints joined by geodesic legs, a speed per leg and an optional departure.

    Parameters
    ----------
    waypoints : sequence of (lat, lon)
        Waypoints [deg], at least two; longitudes are wrapped into [−180, 180).
    speed_kn : float or sequence of float
        Speed through the water [kn], one value or one per leg (> 0).
    departure : datetime-like, optional
        Departure time (UTC); needed only to place the route in a hindcast's time line.
    name : str
        A label for reports.
    """

    waypoints: np.ndarray = attrs.field(converter=_waypoints)
    speed_kn: np.ndarray = attrs.field(converter=lambda v: np.atleast_1d(np.asarray(v, dtype=float)))
    departure: np.datetime64 | None = attrs.field(default=None, converter=_departure)
    name: str = attrs.field(default="route", kw_only=True)

    def __attrs_post_init__(self):
        n_legs = self.waypoints.shape[0] - 1
        speed = self.speed_kn
        if speed.ndim != 1 or speed.size not in (1, n_legs):
            raise InputError(f"speed_kn must be one value or one per leg ({n_legs}), got {speed.size} values")
        if not np.all(np.isfinite(speed)) or np.any(speed <= 0):
            leg = int(np.flatnonzero(~(np.isfinite(speed) & (speed > 0)))[0])
            raise InputError(f"speed_kn must be > 0 kn on every leg; leg {leg} has {speed[leg]!r}")
        if speed.size == 1 and n_legs > 1:
            object.__setattr__(self, "speed_kn", np.full(n_legs, speed[0]))
        if np.any(self.leg_distance == 0.0):
            leg = int(np.flatnonzero(self.leg_distance == 0.0)[0])
            raise InputError(f"leg {leg} has zero length: waypoints {leg} and {leg + 1} coincide")

    # -- legs ------------------------------------------------------------------------------------
    @property
    def n_legs(self) -> int:
        """Number of legs."""
        return self.waypoints.shape[0] - 1

    @property
    def _leg_geodesics(self):
        a, b = self.waypoints[:-1], self.waypoints[1:]
        az12, _az21, dist = GEOD.inv(a[:, 1], a[:, 0], b[:, 1], b[:, 0])
        return np.atleast_1d(az12), np.atleast_1d(dist)

    @property
    def leg_distance(self) -> np.ndarray:
        """Length of each leg along its geodesic [m]."""
        return self._leg_geodesics[1]

    @property
    def leg_initial_course_deg(self) -> np.ndarray:
        """True course at the start of each leg [deg, clockwise from North, in [0, 360)]."""
        return np.mod(self._leg_geodesics[0], 360.0)

    @property
    def speed(self) -> np.ndarray:
        """Speed on each leg [m/s]."""
        return self.speed_kn * KNOT

    @property
    def leg_duration(self) -> np.ndarray:
        """Time spent on each leg [s]."""
        return self.leg_distance / self.speed

    @property
    def leg_start(self) -> np.ndarray:
        """Time of arrival at each waypoint [s after departure], n_legs + 1 values."""
        return np.concatenate([[0.0], np.cumsum(self.leg_duration)])

    @property
    def distance(self) -> float:
        """Total length [m]."""
        return float(self.leg_distance.sum())

    @property
    def duration(self) -> float:
        """Total time under way [s]."""
        return float(self.leg_duration.sum())

    # -- positions -------------------------------------------------------------------------------
    def position(self, elapsed) -> dict[str, np.ndarray]:
        """Where the ship is after ``elapsed`` seconds, and where it heads.

        Parameters
        ----------
        elapsed : array_like
            Times after departure [s], within [0, duration].

        Returns
        -------
        dict
            ``lat_deg``, ``lon_deg`` [deg], ``course_deg`` (true course along the geodesic at that point
            [deg, clockwise from North]), ``leg`` (index) and ``distance`` (sailed [m]), arrays shaped
            like ``elapsed``.
        """
        t = np.asarray(elapsed, dtype=float)
        if not np.all(np.isfinite(t)) or np.any(t < -1e-9) or np.any(t > self.duration * (1 + 1e-12) + 1e-9):
            raise InputError(f"elapsed times must lie in [0, {self.duration:.6g}] s (the route's duration)")
        flat = np.clip(t.ravel(), 0.0, self.duration)
        starts = self.leg_start
        leg = np.clip(np.searchsorted(starts, flat, side="right") - 1, 0, self.n_legs - 1)
        along = (flat - starts[leg]) * self.speed[leg]
        az12, _ = self._leg_geodesics
        lon, lat, back = GEOD.fwd(self.waypoints[leg, 1], self.waypoints[leg, 0], az12[leg], along)
        course = np.mod(np.asarray(back) + 180.0, 360.0)
        sailed = np.concatenate([[0.0], np.cumsum(self.leg_distance)])[leg] + along
        shape = t.shape
        return {"lat_deg": np.asarray(lat).reshape(shape), "lon_deg": np.asarray(lon).reshape(shape),
                "course_deg": course.reshape(shape), "leg": leg.reshape(shape), "distance": sailed.reshape(shape)}

    def track(self, step: float) -> dict[str, np.ndarray]:
        """Positions sampled every ``step`` seconds from departure (the last sample at or before arrival).

        Each sample stands for the ``step`` seconds centred on it; ``weight`` [s] is the time it stands
        for (half a step at the ends), so ``weight.sum()`` equals :attr:`duration`.
        """
        if not step > 0:
            raise InputError(f"track step must be > 0 s, got {step!r}")
        n = int(np.floor(self.duration / step + 1e-9)) + 1
        elapsed = np.arange(n) * float(step)
        weight = np.full(n, float(step))
        weight[0] = step / 2
        weight[-1] = self.duration - elapsed[-1] + step / 2 if n > 1 else self.duration
        out = self.position(elapsed)
        out["elapsed"] = elapsed
        out["weight"] = weight
        return out

    def time_in_areas(self, areas: dict, *, step: float = 600.0) -> dict[str, float]:
        """Time [s] the route spends inside each named area.

        Parameters
        ----------
        areas : dict of str to sequence of (lat, lon)
            Polygons [deg] (closed or not; longitudes in the route's [−180, 180) frame).
        step : float
            Sampling step along the track [s]; the error is at most one step per boundary crossing.
        """
        from matplotlib.path import Path

        samples = self.track(step)
        points = np.column_stack([samples["lon_deg"], samples["lat_deg"]])
        result = {}
        for name, polygon in areas.items():
            poly = np.asarray(polygon, dtype=float)
            if poly.ndim != 2 or poly.shape[1] != 2 or poly.shape[0] < 3:
                raise InputError(f"area {name!r} must be a polygon of at least 3 (lat, lon) vertices")
            inside = Path(poly[:, ::-1]).contains_points(points)
            result[str(name)] = float(samples["weight"][inside].sum())
        return result
