"""A synthetic forecast with one moving storm, in ERA5's layout (tests and the routing example).

**Synthetic data, not a forecast.** A circular storm moves along a track (positions at given times, linear in
between): the wind-sea Hs is ``background + (peak − background)·exp(−(r/R)²)`` at distance r from the centre,
its waves run round the centre counter-clockwise (a northern-hemisphere low: the direction of travel is the
local tangent turned 20° towards the centre) with a peak period from a steepness Hs/λp = 1/20; a uniform swell
comes from ``swell_from_deg``. Outside the track's times the storm stays at its first/last position. Variables,
units and the from-direction convention are ERA5's (as :func:`~seakeep_core.metocean.synthetic_hindcast`), so
:func:`~seakeep_core.metocean.canonicalise` reads it like a download.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import InputError
from ..metocean._synthetic import TM10_OVER_TP_JONSWAP, TM10_OVER_TP_SWELL

_EARTH_RADIUS = 6_371_000.0
_STEEPNESS = 1.0 / 20.0


def storm_forecast(lat, lon, time, *, track, peak_hs: float = 9.0, radius_km: float = 220.0,
                   background_hs: float = 1.2, swell_hs: float = 1.5, swell_tp: float = 11.0,
                   swell_from_deg: float = 285.0) -> xr.Dataset:
    """The storm forecast of the module docstring on a (time, latitude, longitude) grid.

    Parameters
    ----------
    lat, lon : array_like
        Grid latitudes and longitudes [deg], increasing.
    time : array_like of datetime64
        Forecast steps, increasing.
    track : sequence of (time, lat_deg, lon_deg)
        The storm centre at given times (at least one), increasing in time.
    peak_hs, background_hs : float
        Wind-sea Hs at the centre and far from it [m].
    radius_km : float
        e-folding radius R of the storm's Hs excess [km].
    swell_hs, swell_tp, swell_from_deg : float
        The uniform swell: Hs [m], peak period [s], direction it comes from [deg true].
    """
    lat, lon = np.asarray(lat, dtype=float), np.asarray(lon, dtype=float)
    time = np.asarray(time, dtype="datetime64[s]")
    try:
        t_track = np.asarray([np.datetime64(p[0], "s") for p in track])
        c_lat = np.asarray([float(p[1]) for p in track])
        c_lon = np.asarray([float(p[2]) for p in track])
    except (TypeError, ValueError, IndexError):
        raise InputError(f"storm track must be a list of (time, lat_deg, lon_deg), got {track!r}") from None
    if t_track.size == 0 or np.any(np.diff(t_track) <= np.timedelta64(0, "s")):
        raise InputError("storm track must hold at least one point, increasing in time")
    if not (peak_hs > background_hs > 0 and radius_km > 0 and swell_hs > 0 and swell_tp > 0):
        raise InputError("storm: need peak_hs > background_hs > 0, radius_km > 0, swell_hs > 0 and swell_tp > 0")
    ts = (time - time[0]).astype(float)
    tt = (t_track - time[0]).astype(float)
    clat, clon = np.interp(ts, tt, c_lat), np.interp(ts, tt, c_lon)
    glat, glon = np.meshgrid(lat, lon, indexing="ij")
    dy = _EARTH_RADIUS * np.deg2rad(glat[None] - clat[:, None, None])
    dx = _EARTH_RADIUS * np.cos(np.deg2rad(glat[None])) * np.deg2rad(glon[None] - clon[:, None, None])
    r = np.hypot(dx, dy)
    hs_w = background_hs + (peak_hs - background_hs) * np.exp(-((r / (radius_km * 1e3)) ** 2))
    theta = np.arctan2(dx, -dy) + np.deg2rad(20.0)  # CCW tangent (east of centre: travel north), turned inwards
    going_to_deg = np.mod(90.0 - np.rad2deg(theta), 360.0)  # compass direction of travel
    dir_w = np.mod(going_to_deg + 180.0, 360.0)
    tp_w = np.sqrt(2 * np.pi * hs_w / (9.81 * _STEEPNESS))
    hs_s = np.full_like(hs_w, swell_hs)
    tp_s = np.full_like(hs_w, swell_tp)
    dir_s = np.full_like(hs_w, swell_from_deg)
    hs = np.hypot(hs_w, hs_s)
    tp = np.where(hs_w >= hs_s, tp_w, tp_s)
    vx = hs_w**2 * np.sin(np.deg2rad(dir_w)) + hs_s**2 * np.sin(np.deg2rad(dir_s))
    vy = hs_w**2 * np.cos(np.deg2rad(dir_w)) + hs_s**2 * np.cos(np.deg2rad(dir_s))
    mean_dir = np.mod(np.rad2deg(np.arctan2(vx, vy)), 360.0)
    tm10 = (hs_w**2 * TM10_OVER_TP_JONSWAP * tp_w + hs_s**2 * TM10_OVER_TP_SWELL * tp_s) / (hs_w**2 + hs_s**2)
    dims = ("time", "latitude", "longitude")
    from_dir = "sea_surface_wave_from_direction"

    def var(values, units, long_name, standard_name=None):
        attrs = {"units": units, "long_name": long_name, **({"standard_name": standard_name} if standard_name else {})}
        return xr.Variable(dims, values.astype(np.float32), attrs)

    data = {"swh": var(hs, "m", "Significant height of combined wind waves and swell"),
            "pp1d": var(tp, "s", "Peak wave period"), "mwd": var(mean_dir, "Degree true", "Mean wave direction",
                                                                  from_dir),
            "mwp": var(tm10, "s", "Mean wave period"), "shww": var(hs_w, "m", "Significant height of wind waves"),
            "mdww": var(dir_w, "degrees", "Mean direction of wind waves", from_dir),
            "mpww": var(TM10_OVER_TP_JONSWAP * tp_w, "s", "Mean period of wind waves"),
            "shts": var(hs_s, "m", "Significant height of total swell"),
            "mdts": var(dir_s, "degrees", "Mean direction of total swell", from_dir),
            "mpts": var(TM10_OVER_TP_SWELL * tp_s, "s", "Mean period of total swell")}
    return xr.Dataset(data, coords={"time": time.astype("datetime64[ns]"), "latitude": lat, "longitude": lon},
                      attrs={"title": "seakeep synthetic storm forecast (SYNTHETIC DATA, not a forecast)",
                             "source": "seakeep_core.routing.storm_forecast", "Conventions": "CF-1.8"})
