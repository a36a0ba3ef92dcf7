"""A parametric forecast's partitions as a 2-D spectral record (validation of the spectral router, benchmarks).

Each partition of a canonical met-ocean dataset (the ones :func:`~seakeep_core.voyage.simulate` reads: wind sea +
swell, else the total sea) becomes the spectrum of its :class:`~seakeep_core.voyage.SeaModel` (Tp from the file's
period by :func:`~seakeep_core.voyage._table.period_ratio`), sampled at the record's frequencies and spread over a
uniform direction grid with the exact cell integrals of the spreading divided by the cell width. The result is a
wavespectra-style ``efth`` [m²/Hz/deg] over (time, lat, lon, freq, dir), ``dir`` nautical coming-from, which
:class:`~seakeep_core.routing.SpectralEdgeModel` and :func:`~seakeep_core.voyage.simulate` read as a spectral
record. Long-crested partitions have no 2-D density: give them a spreading in ``sea_models``.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import InputError


def partition_spectra(forecast: xr.Dataset, sea_models: dict | None = None, *, freq=None, n_dir: int = 72
                      ) -> xr.Dataset:
    """The partitions of ``forecast`` as ``efth(time, lat, lon, freq, dir)`` [m²/Hz/deg] (module docstring).

    Parameters
    ----------
    forecast : xarray.Dataset
        Canonical met-ocean dataset on (time, lat, lon).
    sea_models : dict, optional
        :class:`~seakeep_core.voyage.SeaModel` per partition (defaults of the voyage simulation); every partition
        needs a spreading.
    freq : array_like, optional
        Frequencies [Hz], increasing (default 48 log-spaced from 0.03 to 0.6 Hz).
    n_dir : int
        Number of directions, uniform from 0 (propagation, CCW from East).
    """
    from ..voyage._simulate import _partitions, default_sea_models
    from ..voyage._table import period_ratio
    from ..waves import _grid
    from ..waves._wavespectra import theta_to_nautical_from

    models = {**default_sea_models(), **(sea_models or {})}
    freq = np.geomspace(0.03, 0.6, 48) if freq is None else np.asarray(freq, dtype=float)
    if freq.ndim != 1 or freq.size < 2 or np.any(np.diff(freq) <= 0) or freq[0] <= 0:
        raise InputError(f"freq must be increasing frequencies > 0 Hz, got {freq!r}")
    if int(n_dir) < 4:
        raise InputError(f"n_dir must be >= 4, got {n_dir!r}")
    n_dir = int(n_dir)
    omega, theta = 2 * np.pi * freq, np.arange(n_dir) * (2 * np.pi / n_dir)
    shape = (forecast.sizes["time"], forecast.sizes["lat"], forecast.sizes["lon"])
    density = np.zeros((int(np.prod(shape)), freq.size, n_dir))  # m²·s/rad²
    for part, hs_name, period_name, dir_name in _partitions(forecast):
        model = models.get(part)
        if model is None or model.spreading is None:
            raise InputError(f"partition {part or 'total'!r} needs a sea model with a spreading to have a 2-D "
                             f"density; give sea_models[{part!r}] = SeaModel(..., spreading=...)")
        factory = model.factory()
        hs = forecast[hs_name].values.astype(float).ravel()
        tp = forecast[period_name].values.astype(float).ravel() / period_ratio(factory, period_name.partition("_")[0])
        s = factory(hs=hs, tp=tp).density(omega).reshape(hs.size, freq.size)
        d = _grid.spreading_weights(model.spreading, theta, forecast[dir_name].values.astype(float).ravel())
        density += s[:, :, None] * d[:, None, :] / (2 * np.pi / n_dir)
    efth = density.reshape(*shape, freq.size, n_dir) * 2 * np.pi * np.pi / 180.0  # m²·s/rad² → m²/Hz/deg
    return xr.Dataset({"efth": (("time", "lat", "lon", "freq", "dir"), efth,
                                {"units": "m2 Hz-1 deg-1", "long_name": "directional wave spectrum"})},
                      coords={"time": forecast["time"].values, "lat": forecast["lat"].values,
                              "lon": forecast["lon"].values, "freq": ("freq", freq, {"units": "Hz"}),
                              "dir": ("dir", theta_to_nautical_from(theta),
                                      {"units": "deg", "long_name": "direction waves come from (nautical)"})},
                      attrs={"source": "parametric partitions discretised (seakeep_core.routing.partition_spectra)"})
