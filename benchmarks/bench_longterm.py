"""Benchmark of the long-term extreme over the IACS Rec. 34 North Atlantic table (run on demand, not in CI).

    python benchmarks/bench_longterm.py [--repeat N]

10 responses (random complex transfers, 100 ω × 36 RAO headings × 3 speeds) at 13 ship headings × 3 speeds:
unit-Hs moments over the table's Tz class centres (one kernel call, ISSC spectra), the full long-term
integration and the 1-, 20- and 100-year values per heading and speed (goal < 1 s in total). The baseline
measured in the same run is the moments kernel alone for the same batch of sea states; the ratio says what
the long-term step adds on top of the statistics every analysis computes anyway.
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np
import xarray as xr

from seakeep_core import SeakeepWarning, long_term
from seakeep_core.criteria import ScatterDiagram, unit_hs_moments


def _transfers(rng) -> list[xr.DataArray]:
    omega = np.linspace(0.1, 3.0, 100)
    heading = np.deg2rad(np.arange(0.0, 360.0, 10.0))
    speed = np.array([0.0, 3.0, 6.0])
    shape = (omega.size, heading.size, speed.size)
    return [xr.DataArray(rng.normal(size=shape) + 1j * rng.normal(size=shape), dims=("omega", "heading", "speed"),
                         coords={"omega": omega, "heading": heading, "speed": speed},
                         attrs={"label": f"r{i}", "units": "m/m", "g": 9.81, "water_depth": np.inf})
            for i in range(10)]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    transfer = _transfers(rng)
    area = ScatterDiagram.builtin("iacs-rec34-north-atlantic")
    periods = np.unique(area.period_centres)
    headings = np.deg2rad(np.arange(0.0, 181.0, 15.0))
    speeds = [0.0, 3.0, 6.0]
    best_moments, best_total = np.inf, np.inf
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SeakeepWarning)  # short Tz classes hold energy above 3 rad/s
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            moments = unit_hs_moments(transfer, periods, period_kind="tz", ship_heading=headings, speed=speeds)
            t1 = time.perf_counter()
            dist = long_term(moments, area)
            extreme = dist.extreme([1.0, 20.0, 100.0])
            t2 = time.perf_counter()
            best_moments, best_total = min(best_moments, t1 - t0), min(best_total, t2 - t0)
    print(f"IACS Rec. 34: {int(np.count_nonzero(area.probability))} sea-state cells, {len(transfer)} responses, "
          f"{headings.size} headings x {len(speeds)} speeds, 3 return periods -> {extreme.size} extremes")
    print(f"unit-Hs moments (baseline, kernel only): {1e3 * best_moments:8.1f} ms")
    print(f"moments + long-term + extremes:           {1e3 * best_total:8.1f} ms  (goal < 1000 ms)")
    print(f"ratio to the baseline:                    {best_total / best_moments:8.2f}")


if __name__ == "__main__":
    main()
