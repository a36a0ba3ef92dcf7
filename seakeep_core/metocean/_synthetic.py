"""A synthetic wave hindcast: seasonal, persistent, spatially coherent wind sea and swell.

**Synthetic data, not a climate.** It exists so that tests and examples exercise the whole hindcast
code path (the same ERA5 variable names, units and from-direction convention as a real download) with
no network and a known structure. Do not design anything on it.

Model, per grid cell and time step (all parameters of :func:`synthetic_hindcast` are documented there):

- a unit-variance Gaussian field X(t, x) = K^−½ Σ_k [a_k(t) cos(κ_k·x) + b_k(t) sin(κ_k·x)], with K plane
  waves of random directions and wavelengths (weather systems) and a_k, b_k independent AR(1) processes
  of correlation time τ: the field is stationary, persistent in time (ρ(Δt) = e^(−Δt/τ)) and coherent in
  space (ρ(Δx) = K^−1 Σ cos(κ_k·Δx));
- wind-sea Hs log-normal: ln Hs = ln(median · (1 + A cos(2π(d − d_peak)/365.25))) + σ X, with a seasonal
  amplitude A peaking on day ``d_peak`` (mid-January in the northern hemisphere) and a median growing
  with latitude; wind-sea peak period from a steepness Hs/λp with λp = g Tp²/(2π); its direction *from*
  the prevailing wind, perturbed by a second field;
- swell likewise with its own, slower field, a longer period and its own prevailing direction;
- totals: Hs = √(Hs_w² + Hs_s²), peak period and mean direction of the more energetic part.

Mean periods are written as Tm−1,0 = r·Tp with the ratios of the default sea models of the voyage
simulation (JONSWAP γ = 3.3 for wind sea, r = 0.903; JONSWAP γ = 5 for swell, r = 0.919), matching the
ERA5 reading of :mod:`._aliases`, so a simulation recovers the generated peak periods.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import InputError

_EARTH_RADIUS = 6_371_000.0
#: Tm−1,0 / Tp of JONSWAP γ = 3.3 (wind sea) and γ = 5 (swell) spectra, by quadrature; a test checks both
#: against seakeep_core.voyage._table.period_ratio
TM10_OVER_TP_JONSWAP = 0.9033
TM10_OVER_TP_SWELL = 0.9192


def _ar1(rng, n_time: int, n_series: int, rho: float) -> np.ndarray:
    """Unit-variance stationary AR(1) series (n_time, n_series) with lag-one correlation ``rho``."""
    from scipy.signal import lfilter

    noise = rng.standard_normal((n_time, n_series))
    start = rho * rng.standard_normal((1, n_series))  # the state before the first step, already stationary
    return lfilter([np.sqrt(1.0 - rho**2)], [1.0, -rho], noise, axis=0, zi=start)[0]


def _field(rng, t_hours, x, y, *, tau_hours: float, n_waves: int, wavelength_km: tuple[float, float]):
    """The coherent unit-variance field X(t, cell) of the module docstring, shape (n_time, n_cell)."""
    dt = float(np.median(np.diff(t_hours))) if t_hours.size > 1 else 1.0
    rho = float(np.exp(-dt / tau_hours))
    angle = rng.uniform(0, 2 * np.pi, n_waves)
    length = np.exp(rng.uniform(*np.log(np.asarray(wavelength_km) * 1e3), n_waves))
    kx, ky = 2 * np.pi / length * np.cos(angle), 2 * np.pi / length * np.sin(angle)
    phase = np.outer(x, kx) + np.outer(y, ky)  # (n_cell, K)
    a = _ar1(rng, t_hours.size, n_waves, rho)
    b = _ar1(rng, t_hours.size, n_waves, rho)
    field = (a @ np.cos(phase).T + b @ np.sin(phase).T) / np.sqrt(n_waves)
    return field.astype(np.float32)


def synthetic_hindcast(lat, lon, time, *, seed: int = 0, wind_median_hs: float = 1.2,
                       wind_median_per_10deg_lat: float = 0.2, swell_median_hs: float = 1.2,
                       seasonal_amplitude: float = 0.35, peak_day: float = 15.0, sigma_ln_hs: float = 0.4,
                       wind_steepness: float = 1 / 25, swell_tp_mean: float = 11.0,
                       wind_from_deg: float = 260.0, swell_from_deg: float = 285.0,
                       direction_spread_deg: float = 35.0, wind_tau_hours: float = 30.0,
                       swell_tau_hours: float = 72.0, n_waves: int = 12,
                       wavelength_km: tuple[float, float] = (1500.0, 5000.0)) -> xr.Dataset:
    """Generate a synthetic hindcast in ERA5's layout (see the module docstring: synthetic, not a climate).

    Parameters
    ----------
    lat, lon : array_like
        Grid latitudes and longitudes [deg], 1-D, increasing.
    time : array_like of datetime64
        Time steps, increasing and evenly spaced.
    seed : int
        Random seed; the same arguments give the same data.
    wind_median_hs, wind_median_per_10deg_lat : float
        Median wind-sea Hs [m] at the equator and its increase per 10° of |latitude| [m].
    swell_median_hs : float
        Median swell Hs [m].
    seasonal_amplitude, peak_day : float
        Relative seasonal modulation of the medians [-] and the day of year of its maximum (hemisphere
        of positive latitudes; mirrored south of the equator).
    sigma_ln_hs : float
        Standard deviation of ln Hs about the median [-].
    wind_steepness : float
        Wind-sea steepness Hs/λp [-] giving its peak period.
    swell_tp_mean : float
        Mean swell peak period [s] (varies ±25 % with the swell field).
    wind_from_deg, swell_from_deg, direction_spread_deg : float
        Prevailing directions the wind sea and swell come *from* [deg true] and the standard deviation of
        their perturbation [deg].
    wind_tau_hours, swell_tau_hours : float
        Correlation times of the wind-sea and swell fields [h].
    n_waves : int
        Plane waves per field.
    wavelength_km : (float, float)
        Range of the plane waves' wavelengths [km] (the spatial coherence scale).

    Returns
    -------
    xarray.Dataset
        Dims (``time``, ``latitude``, ``longitude``); ERA5 variables ``swh``, ``pp1d``, ``mwd``, ``mwp``,
        ``shww``, ``mdww``, ``mpww``, ``shts``, ``mdts``, ``mpts`` (float32) with ERA5 units; directions
        *from*, clockwise from North. Read it with :func:`~seakeep_core.metocean.open_metocean`.
    """
    lat = np.asarray(lat, dtype=float)
    lon = np.asarray(lon, dtype=float)
    time = np.asarray(time, dtype="datetime64[s]")
    for name, arr in (("lat", lat), ("lon", lon)):
        if arr.ndim != 1 or arr.size < 1 or np.any(np.diff(arr) <= 0):
            raise InputError(f"synthetic_hindcast: {name} must be 1-D and increasing")
    if time.ndim != 1 or time.size < 2 or np.any(np.diff(time) <= np.timedelta64(0, "s")):
        raise InputError("synthetic_hindcast: time must hold at least two increasing steps")
    rng = np.random.default_rng(seed)
    t_hours = (time - time[0]).astype(float) / 3600.0
    glat, glon = np.meshgrid(lat, lon, indexing="ij")
    lat0 = np.deg2rad(lat.mean())
    x = (_EARTH_RADIUS * np.cos(lat0) * np.deg2rad(glon - lon.mean())).ravel()
    y = (_EARTH_RADIUS * np.deg2rad(glat - lat.mean())).ravel()
    fields = {name: _field(rng, t_hours, x, y, tau_hours=tau, n_waves=n_waves, wavelength_km=wavelength_km)
              for name, tau in (("wind", wind_tau_hours), ("swell", swell_tau_hours),
                                ("wind_dir", wind_tau_hours), ("swell_dir", swell_tau_hours))}
    day = (time.astype("datetime64[D]") - time.astype("datetime64[Y]").astype("datetime64[D]")).astype(float)
    hemisphere = np.sign(glat.ravel())[None, :]
    hemisphere[hemisphere == 0] = 1.0
    season = 1.0 + seasonal_amplitude * np.cos(2 * np.pi * (day[:, None] - peak_day) / 365.25) * hemisphere
    wind_median = (wind_median_hs + wind_median_per_10deg_lat * np.abs(glat.ravel()) / 10.0)[None, :] * season
    hs_w = wind_median * np.exp(sigma_ln_hs * fields["wind"])
    hs_s = swell_median_hs * season * np.exp(0.6 * sigma_ln_hs * fields["swell"])
    g = 9.81
    tp_w = np.sqrt(2 * np.pi * hs_w / (g * wind_steepness))
    tp_s = swell_tp_mean * (1.0 + 0.25 * np.tanh(fields["swell"]))
    dir_w = np.mod(wind_from_deg + direction_spread_deg * fields["wind_dir"], 360.0)
    dir_s = np.mod(swell_from_deg + 0.5 * direction_spread_deg * fields["swell_dir"], 360.0)
    hs = np.hypot(hs_w, hs_s)
    wind_dominates = hs_w >= hs_s
    tp = np.where(wind_dominates, tp_w, tp_s)
    vx = hs_w**2 * np.sin(np.deg2rad(dir_w)) + hs_s**2 * np.sin(np.deg2rad(dir_s))
    vy = hs_w**2 * np.cos(np.deg2rad(dir_w)) + hs_s**2 * np.cos(np.deg2rad(dir_s))
    mean_dir = np.mod(np.rad2deg(np.arctan2(vx, vy)), 360.0)
    m0 = hs_w**2 + hs_s**2
    tm10 = (hs_w**2 * TM10_OVER_TP_JONSWAP * tp_w + hs_s**2 * TM10_OVER_TP_SWELL * tp_s) / m0
    shape = (time.size, lat.size, lon.size)
    dims = ("time", "latitude", "longitude")

    def var(values, units, long_name, standard_name=None):
        attrs = {"units": units, "long_name": long_name}
        if standard_name:
            attrs["standard_name"] = standard_name
        return xr.Variable(dims, values.reshape(shape).astype(np.float32), attrs)

    from_dir = "sea_surface_wave_from_direction"
    data = {
        "swh": var(hs, "m", "Significant height of combined wind waves and swell"),
        "pp1d": var(tp, "s", "Peak wave period"),
        "mwd": var(mean_dir, "Degree true", "Mean wave direction", from_dir),
        "mwp": var(tm10, "s", "Mean wave period"),
        "shww": var(hs_w, "m", "Significant height of wind waves"),
        "mdww": var(dir_w, "degrees", "Mean direction of wind waves", from_dir),
        "mpww": var(TM10_OVER_TP_JONSWAP * tp_w, "s", "Mean period of wind waves"),
        "shts": var(hs_s, "m", "Significant height of total swell"),
        "mdts": var(dir_s, "degrees", "Mean direction of total swell", from_dir),
        "mpts": var(TM10_OVER_TP_SWELL * tp_s, "s", "Mean period of total swell"),
    }
    coords = {"time": time.astype("datetime64[ns]"), "latitude": lat, "longitude": lon}
    return xr.Dataset(data, coords=coords, attrs={
        "title": "seakeep synthetic wave hindcast (SYNTHETIC DATA, not a climate)",
        "source": f"seakeep_core.metocean.synthetic_hindcast(seed={seed})",
        "Conventions": "CF-1.8"})
