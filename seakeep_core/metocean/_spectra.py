"""Directional wave spectra a ship meets along a track, from a spectral hindcast or forecast.

A spectral record is a wavespectra-style dataset (:func:`seakeep_core.waves.read_spectra`): ``efth``
[m²/Hz/deg] over ``time``, the points (``site`` with ``latitude``/``longitude`` coordinates, as WAVEWATCH III
point output) or a grid (``latitude``/``longitude`` or ``lat``/``lon`` dims, as ERA5 ``d2fd``), ``freq`` [Hz]
and ``dir`` [deg, nautical coming-from]. As for the bulk parameters (:func:`along_track`), extraction is
two-stage: the spectra of the few points the track uses are converted once to seakeep's frame (variance per
(ω, θ) cell, θ the direction of travel counter-clockwise from East — the conversion of
:meth:`SeaState.from_wavespectra`), then every (departure, sample) is an index pair and a time weight. A
spectrum between two records is the linear blend of the two (so are its response moments, exactly).
"""

from __future__ import annotations

import attrs
import numpy as np
import xarray as xr
from pyproj import Geod

from ..conventions import NAUTICAL_MILE
from ..errors import InputError
from ._track import _nearest, _time_weights, track_arrays

_GEOD = Geod(ellps="WGS84")
_LAT_NAMES, _LON_NAMES = ("latitude", "lat"), ("longitude", "lon")


@attrs.frozen(eq=False)
class SpectraTrack:
    """The spectra of the points a track uses, and where each sample reads them.

    Attributes
    ----------
    omega : ndarray (n_w,)
        Wave frequencies [rad/s].
    direction : ndarray (n_d,)
        Propagation directions θ [rad], counter-clockwise from East, increasing in [0, 2π).
    variance : ndarray (n_time, n_point, n_w, n_d)
        Variance per (ω, θ) cell [m²] of each record time and used point.
    time_index, weight : ndarray (..., n_sample)
        Record index before each sample's time and the linear weight of the one after.
    point : ndarray (n_sample,)
        The used point each sample reads.
    """

    omega: np.ndarray
    direction: np.ndarray
    variance: np.ndarray
    time_index: np.ndarray
    weight: np.ndarray
    point: np.ndarray

    def variance_at(self, column: int) -> np.ndarray:
        """Variance [m²] (n_departure, n_w, n_d) met at sample ``column`` by every departure."""
        i, w = self.time_index[:, column], self.weight[:, column][:, None, None]
        nxt = np.minimum(i + 1, self.variance.shape[0] - 1)
        p = self.point[column]
        return (1.0 - w) * self.variance[i, p] + w * self.variance[nxt, p]

    def blend(self, per_record: np.ndarray) -> np.ndarray:
        """A quantity given per (record time, point), (n_time, n_point), at every (departure, sample)."""
        i, w = self.time_index, self.weight
        nxt = np.minimum(i + 1, per_record.shape[0] - 1)
        return (1.0 - w) * per_record[i, self.point] + w * per_record[nxt, self.point]

    def hs(self) -> np.ndarray:
        """Significant wave height 4√m0 [m] met at each (departure, sample)."""
        return 4.0 * np.sqrt(self.blend(self.variance.sum(axis=(2, 3))))

    def bulk(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Hs = 4√m0 [m], Tz = 2π√(m0/m2) [s] and mean propagation direction [rad] at each (departure, sample).

        The mean direction is that of the variance-weighted unit vectors (θ of Σ E cos θ, Σ E sin θ).
        """
        v = self.variance
        m0 = self.blend(v.sum(axis=(2, 3)))
        m2 = self.blend(np.einsum("tpwd,w->tp", v, self.omega**2))
        c = self.blend(np.einsum("tpwd,d->tp", v, np.cos(self.direction)))
        s = self.blend(np.einsum("tpwd,d->tp", v, np.sin(self.direction)))
        tz = np.divide(2 * np.pi * np.sqrt(m0), np.sqrt(m2), out=np.zeros_like(m0), where=m2 > 0)
        return 4.0 * np.sqrt(m0), tz, np.mod(np.arctan2(s, c), 2 * np.pi)

    def rows(self, selection: slice) -> SpectraTrack:
        """The departures ``selection`` only, with the records they read (a small payload for an executor)."""
        i = self.time_index[selection]
        first, last = int(i.min()), min(int(i.max()) + 1, self.variance.shape[0] - 1)
        return attrs.evolve(self, variance=self.variance[first:last + 1], time_index=i - first,
                            weight=self.weight[selection])


def is_spectral(ds) -> bool:
    """True for a wavespectra-style dataset (an ``efth`` variable over ``freq`` and ``dir``)."""
    return isinstance(ds, xr.Dataset) and "efth" in ds and {"freq", "dir"} <= set(ds["efth"].dims)


def mean_hs(spectra: xr.Dataset) -> xr.DataArray:
    """Hs [m] of the record's mean spectrum at each point (site or grid cell), for maps."""
    efth = spectra["efth"].mean("time").sortby("freq").sortby("dir")
    df = np.gradient(np.asarray(efth["freq"].values, dtype=float))
    ddir = 360.0 / efth.sizes["dir"]
    m0 = (efth * xr.DataArray(df, dims="freq")).sum(("freq", "dir")) * ddir
    return (4.0 * np.sqrt(m0)).assign_attrs(units="m", long_name="Hs of the mean spectrum")


def _coordinate(ds: xr.Dataset, names, what: str) -> str:
    for name in names:
        if name in ds.variables:
            return name
    raise InputError(f"the spectral record has no {what} coordinate (tried {list(names)}; it has "
                     f"{sorted(map(str, ds.variables))})")


#: a site whose great-circle distance on the mean sphere is within this factor of the smallest may be the
#: geodesically nearest (WGS-84 geodesic / spherical distance ratios differ by < 1.2 % between any two pairs)
_SPHERE_MARGIN = 1.02


def _unit_vectors(lat, lon) -> np.ndarray:
    """Unit vectors (3, n) of positions [deg] on the sphere."""
    la, lo = np.radians(lat), np.radians(lon)
    return np.stack([np.cos(la) * np.cos(lo), np.cos(la) * np.sin(lo), np.sin(la)])


def _nearest_sites(lat_s, lon_s, lat, lon, max_distance: float) -> np.ndarray:
    """Index of the nearest site [geodesic] to each track position; farther than ``max_distance`` [m] → error.

    Candidates are screened on the sphere: only sites within ``_SPHERE_MARGIN`` of the smallest spherical angle
    can be geodesically nearest (a k-d tree of unit vectors gives the closest few by chord; a row whose few are
    all within the margin is screened against every site), and only those pairs are solved on WGS-84 — the same
    answer as solving every pair, at a cost that stays small for many positions and sites.
    """
    from scipy.spatial import cKDTree

    lat_s, lon_s = np.asarray(lat_s, dtype=float), np.asarray(lon_s, dtype=float)
    sites = _unit_vectors(lat_s, lon_s).T  # (m, 3)
    points = _unit_vectors(lat, lon).T
    m, k = lat_s.size, min(3, lat_s.size)
    chord, near = cKDTree(sites).query(points, k=k)
    chord, near = chord.reshape(lat.size, k), near.reshape(lat.size, k)
    angle = 2 * np.arcsin(np.clip(chord / 2, 0.0, 1.0))
    candidate = angle <= _SPHERE_MARGIN * angle[:, :1] + 1e-9
    rows, slot = np.nonzero(candidate)
    cols = near[rows, slot]
    crowded = np.flatnonzero(candidate[:, -1]) if k < m else np.empty(0, dtype=np.int64)
    if crowded.size:  # more candidates than the tree returned: screen those rows against every site
        cosine = points[crowded] @ sites.T
        limit = np.cos(np.minimum(_SPHERE_MARGIN * angle[crowded, :1] + 1e-9, np.pi))
        extra_r, extra_c = np.nonzero(cosine >= limit)
        keep = ~np.isin(rows, crowded)
        rows, cols = np.concatenate([rows[keep], crowded[extra_r]]), np.concatenate([cols[keep], extra_c])
    _, _, g = _GEOD.inv(lon[rows], lat[rows], lon_s[cols], lat_s[cols])
    g = np.asarray(g, dtype=float)
    order = np.lexsort((g, rows))  # per row, the smallest geodesic distance first
    first = order[np.r_[True, rows[order][1:] != rows[order][:-1]]]
    index, dist = np.empty(lat.size, dtype=np.int64), np.empty(lat.size)
    index[rows[first]], dist[rows[first]] = cols[first], g[first]
    far = dist > max_distance
    if np.any(far):
        k = int(np.flatnonzero(far)[0])
        raise InputError(f"track sample {k} at ({lat[k]:.3f}°, {lon[k]:.3f}°) is "
                         f"{dist[k] / NAUTICAL_MILE:.0f} nm from the nearest spectral site "
                         f"(max_site_distance {max_distance / NAUTICAL_MILE:.0f} nm)")
    return index


def _site_positions(ds: xr.Dataset, name: str) -> np.ndarray:
    """A site coordinate [deg] per site; WW3 writes it per time too, which must then not change."""
    var = ds[name]
    if var.dims == ("site",):
        return np.asarray(var.values, dtype=float)
    if set(var.dims) == {"time", "site"}:
        values = np.asarray(var.transpose("time", "site").values, dtype=float)
        if not np.allclose(values, values[:1], rtol=0, atol=1e-6):
            raise InputError(f"the spectral sites move: {name!r} changes with time (moving sites are not supported)")
        return values[0]
    raise InputError(f"the spectral record's {name!r} must be given per site, got dims {var.dims}")


def spectra_along_track(spectra: xr.Dataset, lat, lon, times, *, max_site_distance: float = 60 * NAUTICAL_MILE,
                        max_gap: np.timedelta64 | str | None = "auto") -> SpectraTrack:
    """Where each sample of a track reads a spectral record (module doc).

    Parameters
    ----------
    spectra : xarray.Dataset
        wavespectra-style ``efth(time, site | lat, lon, freq, dir)`` [m²/Hz/deg].
    lat, lon : array_like (n,)
        Track positions [deg].
    times : array_like of datetime64 (..., n)
        When the ship is at each position (one row per departure).
    max_site_distance : float
        For point records: the farthest a sample may be from its nearest site [m] (default 60 nm).
    max_gap : timedelta64, "auto" or None
        Largest record step the time interpolation may bridge ("auto": 1.5 × the median step).
    """
    if not is_spectral(spectra):
        raise InputError("a spectral record needs an 'efth' variable over 'freq' and 'dir' (seakeep_core.waves."
                         "read_spectra reads WW3, ERA5, SWAN, Octopus and NDBC files into that layout)")
    efth = spectra["efth"]
    if "time" not in efth.dims:
        raise InputError(f"the spectral record's 'efth' has no 'time' dim (dims {efth.dims})")
    lat, lon, times = track_arrays(lat, lon, times)
    series, point = spectra_points(spectra, lat, lon, max_site_distance=max_site_distance)
    grid_time = np.asarray(spectra["time"].values)
    if grid_time.size > 1 and np.any(np.diff(grid_time) <= np.timedelta64(0, "s")):
        raise InputError("the spectral record's times must be increasing and unique")
    if max_gap == "auto":
        max_gap = (np.median(np.diff(grid_time)) * 1.5) if grid_time.size > 1 else None
    time_index, weight = _time_weights(grid_time, times, max_gap)
    first, last = int(time_index.min()), min(int(time_index.max()) + 1, grid_time.size - 1)
    series = series.isel(time=slice(first, last + 1)).transpose("time", "point", "freq", "dir").sortby("freq")
    values = np.asarray(series.values, dtype=float)
    if not np.all(np.isfinite(values)) or np.any(values < 0):
        t, p = (int(i) for i in np.argwhere(~np.isfinite(values) | (values < 0))[0][:2])
        k = int(np.flatnonzero(point == p)[0])
        raise InputError(f"the spectral record has a missing or negative density at {grid_time[first + t]} for track "
                         f"sample {k} ({lat[k]:.3f}°, {lon[k]:.3f}°)")
    omega, direction, variance = spectra_variance(values, series["freq"].values, series["dir"].values)
    return SpectraTrack(omega=omega, direction=direction, variance=variance, time_index=time_index - first,
                        weight=weight, point=point.ravel())


def spectra_points(spectra: xr.Dataset, lat, lon, *, max_site_distance: float = 60 * NAUTICAL_MILE):
    """The record's ``efth`` at the points positions ``lat``, ``lon`` [deg] read, and which point each reads.

    Point records (``site``): the nearest site by geodesic distance, farther than ``max_site_distance`` [m] → error.
    Gridded records (``lat``/``lon`` dims): the nearest cell. Returns ``efth`` over (time, point, freq, dir) of the
    used points only, and the index of the used point per position (n,).
    """
    efth = spectra["efth"]
    lat, lon = np.atleast_1d(np.asarray(lat, dtype=float)), np.atleast_1d(np.asarray(lon, dtype=float))
    lat_name, lon_name = _coordinate(spectra, _LAT_NAMES, "latitude"), _coordinate(spectra, _LON_NAMES, "longitude")
    point_dims = [d for d in efth.dims if d not in ("time", "freq", "dir")]
    if point_dims == ["site"]:
        index = _nearest_sites(_site_positions(spectra, lat_name), _site_positions(spectra, lon_name), lat, lon,
                               max_site_distance)
        used, point = np.unique(index, return_inverse=True)
        series = efth.isel(site=xr.DataArray(used, dims="point"))
    elif sorted(point_dims) == sorted([lat_name, lon_name]):
        iy = _nearest(np.asarray(spectra[lat_name].values, dtype=float), lat, "latitude")
        ix = _nearest(np.asarray(spectra[lon_name].values, dtype=float), lon, "longitude", periodic=True)
        n_lon = spectra.sizes[lon_name]
        used, point = np.unique(np.asarray(iy, dtype=np.int64).ravel() * n_lon + np.asarray(ix).ravel(),
                                return_inverse=True)  # cells in (lat, lon) order, as unique rows would be
        series = efth.isel({lat_name: xr.DataArray(used // n_lon, dims="point"),
                            lon_name: xr.DataArray(used % n_lon, dims="point")})
    else:
        raise InputError(f"the spectral record's points must be a 'site' dim or {lat_name}/{lon_name} dims; 'efth' "
                         f"has dims {efth.dims}")
    return series, point.ravel()


def spectra_variance(values, freq, dir_deg) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``efth`` values (..., freq, dir) [m²/Hz/deg, nautical coming-from] → seakeep's frame.

    Returns ω [rad/s], θ [rad, direction of travel CCW from East, increasing] and the variance per (ω, θ) cell
    [m²] (..., n_w, n_d) — the conversion of :meth:`SeaState.from_wavespectra` (frequency bins).
    """
    from ..waves import SeaState
    from ..waves._wavespectra import nautical_from_to_theta

    values = np.asarray(values, dtype=float)
    freq = np.asarray(freq, dtype=float)
    lead = values.shape[:-2]
    density = values.reshape(-1, freq.size, values.shape[-1]) * (180.0 / np.pi) / (2.0 * np.pi)  # → m²·s/rad²
    grid = SeaState.from_grid(2 * np.pi * freq, nautical_from_to_theta(dir_deg), density, frequency_quadrature="bins")
    variance = np.asarray(grid.variance).reshape(*lead, freq.size, -1)
    return np.asarray(grid.omega), np.asarray(grid.direction), variance
