"""Benchmark of the routing edge model ``seakeep_core.routing.EdgeModel`` (run on demand, not in CI).

    python benchmarks/bench_routing_edges.py [--repeat 20] [--direct-sample 20]

Case: the shipped barge at 5 speeds (8 → 3.2 kn), 10 responses with one RMS criterion each, a 10-day 3-hourly
synthetic storm forecast (wind sea + swell) on a 0.5° grid, the out-edges of one expanded node of a 32-direction
graph (32 edges) at 9 wait offsets (0 … 24 h) — the call the search makes per expanded node. Prints the time of
building the model (tables + forecast extraction for 20 000 edges), the time per call, and the ratio to the
direct path (``SeaState.from_components`` + ``response_moments`` + criteria per edge and time, the re-check's path)
timed on ``--direct-sample`` (edge, time) pairs in the same run and scaled to the call's 288.
"""

from __future__ import annotations

import argparse
import time
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.criteria import Rms
from seakeep_core.metocean import canonicalise
from seakeep_core.routing import EdgeModel, Segments, speed_set, storm_forecast
from seakeep_core.routing._recheck import direct_utilisation

ROOT = Path(__file__).resolve().parents[1]


def _transfers(speeds):
    db = sk.open_hydrodb(ROOT / "examples/vessels/barge/barge.nc")
    lc = sk.LoadingCondition(mass=36.9e6, cog=(75.0, 0.0, 11.51), radii_of_gyration=(25.97, 42.12, 38.40),
                             gmt=13.71, gml=303.99, draft=6.0)
    rao = sk.solve_motions(db, lc, damping=[sk.damping("linear", fraction={"roll": 0.10})], speeds=np.sort(speeds))
    motions = [sk.response("motion", dof=d, label=d) for d in ("heave", "roll", "pitch", "sway")]
    points = [sk.response("point_acceleration", point=(x, 0.0, 16.0), axis=axis, label=f"acc_{axis}@{x:.0f}")
              for x in (10.0, 75.0, 140.0) for axis in ("y", "z")]
    return [r.transfer(rao) for r in motions + points]


def _pack(transfers):
    """One RMS criterion per response, allowable 0.3 × √(peak |H|) [response units] (some seas close edges)."""
    return [Rms(response=str(t.attrs["label"]), allowable=float(np.sqrt(np.abs(t).max())) * 0.3,
                id=f"{t.attrs['label']}_rms") for t in transfers]


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=20)
    p.add_argument("--direct-sample", type=int, default=20)
    args = p.parse_args()
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    speeds = speed_set(8.0)
    transfers = _transfers(speeds)
    pack = _pack(transfers)
    time_axis = np.arange("2001-01-01", "2001-01-11", np.timedelta64(3, "h"), dtype="datetime64[s]")
    fc = canonicalise(storm_forecast(np.arange(40.0, 60.01, 0.5), np.arange(-30.0, 0.01, 0.5), time_axis,
                                     track=[("2001-01-02", 45.0, -25.0), ("2001-01-08", 55.0, -5.0)]),
                      source="synthetic storm")
    rng = np.random.default_rng(0)
    n = 20_000
    seg = Segments(rng.uniform(41, 59, n), rng.uniform(-29, -1, n), rng.uniform(0, 2 * np.pi, n),
                   rng.uniform(10e3, 30e3, n))
    t0 = time.perf_counter()
    model = EdgeModel(seg, fc, transfers, pack, speeds=speeds, epoch=time_axis[0])
    build = time.perf_counter() - t0
    edges = np.arange(32) * 97
    waits = np.arange(9) * 3 * 3600.0
    t_dep = 86400.0 + waits[None, :] + np.zeros((edges.size, 1))
    best = np.inf
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        model(edges, t_dep)
        best = min(best, time.perf_counter() - t0)
    k = args.direct_sample
    pick = rng.integers(0, edges.size, k), rng.integers(0, waits.size, k)
    e = edges[pick[0]]
    when = time_axis[0] + np.round(t_dep[pick]).astype("timedelta64[s]")
    t0 = time.perf_counter()
    direct_utilisation(model, seg.mid_lat[e], seg.mid_lon[e], when, seg.heading[e], model.speeds)
    direct = (time.perf_counter() - t0) / k * edges.size * waits.size
    print(f"model build (tables for {len(transfers)} responses × {speeds.size} speeds, forecast at {n} edges): "
          f"{build:.2f} s")
    print(f"one call: {edges.size} edges × {waits.size} waits × {speeds.size} speeds × {len(pack)} criteria: "
          f"{1e3 * best:.2f} ms (best of {args.repeat})")
    print(f"direct path for the same call (scaled from {k} pairs): {direct:.2f} s → ratio {direct / best:.0f}×")


if __name__ == "__main__":
    main()
