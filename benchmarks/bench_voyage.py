"""Benchmark of the voyage simulation ``seakeep_core.voyage.simulate`` (run on demand, not in CI).

    python benchmarks/bench_voyage.py [--years 15] [--direct-sample 400]

Case (issue 12): 15 years of 3-hourly synthetic hindcast (wind sea + swell) on a 4° North-Atlantic grid, a
20-day voyage at 8 kn on the shipped barge, daily departures (5 475 voyages), 10 responses with one RMS
criterion each. Prints the time and peak memory (tracemalloc, numpy allocations included) of ``simulate``
(tables + interpolation + criteria), and the ratio to evaluating each sea state separately with the same
kernel (``SeaState.from_components`` + ``response_moments`` per sea state), timed on ``--direct-sample``
sea states in the same run and scaled to the case's 876 000. Goal: < 10 s and < 2 GB.
"""

from __future__ import annotations

import argparse
import time
import tracemalloc
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.criteria import Rms
from seakeep_core.metocean import canonicalise, synthetic_hindcast
from seakeep_core.voyage import Route, simulate
from seakeep_core.voyage._table import period_ratio

ROOT = Path(__file__).resolve().parents[1]
SPEED = 8.0 * sk.conventions.KNOT


def _transfers():
    db = sk.open_hydrodb(ROOT / "examples/vessels/barge/barge.nc")
    lc = sk.LoadingCondition(mass=36.9e6, cog=(75.0, 0.0, 11.51), radii_of_gyration=(25.97, 42.12, 38.40),
                             gmt=13.71, gml=303.99, draft=6.0)
    rao = sk.solve_motions(db, lc, damping=[sk.damping("linear", fraction={"roll": 0.10})], speeds=[SPEED])
    motions = [sk.response("motion", dof=d, label=d) for d in ("heave", "roll", "pitch")]
    points = [sk.response("point_acceleration", point=(x, 0.0, 16.0), axis=axis, label=f"acc_{axis}@{x:.0f}")
              for x in (10.0, 75.0, 140.0) for axis in ("y", "z")]
    side = sk.response("point_acceleration", point=(75.0, 20.0, 16.0), axis="x", label="acc_x@side")
    return [r.transfer(rao) for r in (*motions, *points, side)]


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--years", type=int, default=15)
    p.add_argument("--direct-sample", type=int, default=400)
    args = p.parse_args()
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    transfers = _transfers()
    pack = [Rms(response=str(t.attrs["label"]), allowable=1.0, id=f"rms:{t.attrs['label']}") for t in transfers]
    start = np.datetime64("2000-01-01", "s")
    time_axis = np.arange(start, start + np.timedelta64(round(args.years * 365.25), "D"), np.timedelta64(3, "h"))
    t0 = time.perf_counter()
    hindcast = canonicalise(synthetic_hindcast(np.arange(18.0, 58.1, 4.0), np.arange(-96.0, 8.1, 4.0), time_axis,
                                               seed=1))
    t_hindcast = time.perf_counter() - t0
    route = Route([(51.9, 3.0), (49.0, -6.0), (36.0, -30.0), (21.0, -65.0)], speed_kn=8.0)
    last = time_axis[-1] - np.timedelta64(round(route.duration) + 86400, "s")
    departures = np.arange(start, last, np.timedelta64(1, "D"))
    tracemalloc.start()
    t0 = time.perf_counter()
    result = simulate(route, hindcast, transfers, pack, departures=departures)
    t_sim = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    n_states = departures.size * route.track(3 * 3600.0)["elapsed"].size

    # the same sea states one at a time through the same kernel, on a sample
    rng = np.random.default_rng(0)
    wind = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=3.3)  # noqa: E731
    swell = lambda hs, tp: sk.spectrum("jonswap", hs=hs, tp=tp, gamma=5.0)  # noqa: E731
    rw, rs = period_ratio(wind, "tm10"), period_ratio(swell, "tm10")
    cells = hindcast.isel(lat=5, lon=10).load()
    omega = transfers[0]["omega"].values
    t0 = time.perf_counter()
    for k in rng.integers(0, cells.sizes["time"], args.direct_sample):
        c = cells.isel(time=int(k))
        sea = sk.SeaState.from_components(
            [(wind(float(c.hs_wind), float(c.tm10_wind) / rw), float(c.dir_wind), sk.spreading("cos2s", s=10.0)),
             (swell(float(c.hs_swell), float(c.tm10_swell) / rs), float(c.dir_swell), None)], omega=omega)
        sk.response_moments(transfers, sea, ship_heading=0.3, speed=SPEED, energy_tolerance=1.0)
    t_direct = (time.perf_counter() - t0) / args.direct_sample * n_states
    print(f"hindcast: {args.years} years × {hindcast.sizes['lat']}×{hindcast.sizes['lon']} cells generated in "
          f"{t_hindcast:.1f} s (not part of the goal)")
    print(f"voyages: {departures.size} departures × {n_states // departures.size} samples = {n_states} sea states, "
          f"{len(transfers)} responses, sea + swell; success rate {float(result.success_rate):.3f}")
    print(f"simulate: {t_sim:.2f} s, peak traced memory {peak / 2**20:.0f} MiB  (goal < 10 s, < 2 GB)")
    print(f"each sea state separately with the same kernel: {t_direct:.0f} s (from {args.direct_sample} sampled)"
          f" → ratio {t_direct / t_sim:.0f}× slower than the tabulated path")


if __name__ == "__main__":
    main()
