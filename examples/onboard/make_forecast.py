"""Write ``forecast.nc``: a synthetic 5-day wave forecast (2-D spectra every 3 h) for examples/onboard.

The forecast is made up, not downloaded: a storm's wind sea grows from 1 m to 4.5 m Hs on day 2 while its
direction veers from south-west (225°) to north-west (315°), and a swell from the west (270°) arrives on
day 3 and decays. Each step is a JONSWAP wind sea (γ = 3.3, Tp = 4 + 2.7 √Hs s, cos-2s s = 8) plus a
JONSWAP swell (γ = 5, Tp 13 s falling to 11.5 s, cos-2s s = 25), written as a wavespectra-style netCDF
file: ``efth(time, freq, dir)`` in m²/Hz/deg, ``freq`` in Hz, ``dir`` in degrees *coming from* (nautical),
as wave models and wavespectra write it, so ``seakeep_core.decision.read_forecast`` reads it like a model forecast.

    python examples/onboard/make_forecast.py            # rewrites examples/onboard/forecast.nc
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from seakeep_core import SeaState, spectrum, spreading
from seakeep_core.conventions import direction_from_wave_from_deg
from seakeep_core.waves._grid import frequency_weights
from seakeep_core.waves._wavespectra import make_dataset

START = np.datetime64("2026-01-05T00:00:00")
STEP_H = 3
DAYS = 5
FREQ_HZ = 0.035 * 1.07 ** np.arange(40)  # 0.035–0.49 Hz, log-spaced like a wave model's grid
DIR_DEG = np.arange(0.0, 360.0, 15.0)  # coming-from directions


def conditions(hours: np.ndarray) -> dict[str, np.ndarray]:
    """The storm's wind sea and the swell at each forecast hour (Hs [m], Tp [s], coming-from [deg])."""
    sea_hs = 1.0 + 3.5 * np.exp(-(((hours - 48.0) / 16.0) ** 2))
    sea_from = 225.0 + 90.0 / (1.0 + np.exp(-(hours - 48.0) / 10.0))
    swell_hs = 0.4 + 2.0 * np.exp(-(((hours - 80.0) / 20.0) ** 2))
    return {"sea_hs": sea_hs, "sea_tp": 4.0 + 2.7 * np.sqrt(sea_hs), "sea_from": sea_from, "swell_hs": swell_hs,
            "swell_tp": 13.0 - 1.5 * (hours / hours[-1]), "swell_from": np.full_like(hours, 270.0)}


def main(path: Path | None = None) -> Path:
    path = path or Path(__file__).with_name("forecast.nc")
    hours = np.arange(0, 24 * DAYS + 1, STEP_H, dtype=float)
    c = conditions(hours)
    omega = 2 * np.pi * FREQ_HZ
    theta = direction_from_wave_from_deg(DIR_DEG)
    order = np.argsort(theta)
    sea = SeaState.from_components([
        (spectrum("jonswap", hs=c["sea_hs"], tp=c["sea_tp"], gamma=3.3), direction_from_wave_from_deg(c["sea_from"]),
         spreading("cos2s", s=8)),
        (spectrum("jonswap", hs=c["swell_hs"], tp=c["swell_tp"], gamma=5.0),
         direction_from_wave_from_deg(c["swell_from"]), spreading("cos2s", s=25))],
        omega=omega, direction=theta[order])
    # variance per cell → density per Hz and degree on the same bins wavespectra integrates with
    variance = np.empty_like(sea.variance)
    variance[:, :, order] = sea.variance
    cell = frequency_weights(FREQ_HZ, "bins")[:, None] * 15.0
    efth = variance / cell[None]
    times = START + (hours * 3600).astype("timedelta64[s]")
    ds = make_dataset(efth, FREQ_HZ, DIR_DEG, ("time",), {"time": (("time",), times)},
                      {"title": "synthetic 5-day forecast for examples/onboard (examples/onboard/make_forecast.py)",
                       "source": "made up: storm wind sea veering SW to NW, swell from the west; not a real forecast"})
    for key in ("sea_hs", "swell_hs"):
        ds[key] = (("time",), c[key], {"units": "m", "long_name": f"{key.split('_')[0]} significant wave height"})
    ds.to_netcdf(path, encoding={"efth": {"dtype": "float32"}})
    return path


if __name__ == "__main__":
    print(f"wrote {main()}")
