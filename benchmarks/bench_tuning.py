"""Benchmark of the parameter sweep ``seakeep_core.tuning.sweep`` (run on demand, not in CI).

    python benchmarks/bench_tuning.py [--threads 2]

Case (issue 14 §2): the shipped monohull (examples/monohull/analysis.toml, refined ω grid) at 10 kn with
linear damping (roll 3 %, heave and pitch 2 % of critical), 5 parameters × 7 values (gmt, kxx, zcg, xcg,
damping_roll), one JONSWAP sea state (Hs 3 m, Tp 10 s, long-crested), 4 ship headings (90°–180°) and the heave
velocity at 3 locations, statistic P90 of the 3-hour maximum (Rice). Prints the time of ``sweep`` (35 values
plus the base and 10 finite-difference points = 46 solves, each for every heading and response at once), of the
same sweep on a thread pool, and of the unbatched loop it replaces (one ``solve_motions`` on the raw database
per value and ship heading, ``short_term`` per response), timed in the same run, and their ratio.

Stacked solves (issue 14 §2): the same sweep with ``stacked=False`` (every model solved alone on the same
common grid) and its ratio to the stacked sweep, whose kxx, xcg and damping_roll values (9 models each with their
finite-difference points) are one stacked solve each; then the M/B-only parameters alone (kxx, xcg,
damping_roll) with the shipped Ikeda roll damping linearised stochastically in the analysis' design sea state,
stacked against value by value. And the price of the common grid: the base and the 35 values solved each on its
own refined grid (what a sweep did before one grid per sweep), against the sweep's 46 solves on the common grid.
"""

from __future__ import annotations

import argparse
import time
import warnings
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.tuning import TuningModel, sweep

ROOT = Path(__file__).resolve().parents[1]
SPEED = 10.0 * sk.conventions.KNOT
PARAMETERS = {"gmt": np.linspace(0.55, 0.95, 7), "kxx": np.linspace(5.5, 6.7, 7), "zcg": np.linspace(6.33, 6.73, 7),
              "xcg": np.linspace(57.2, 59.2, 7), "damping_roll": np.linspace(0.01, 0.07, 7)}
LOCATIONS = {"tip": (60.0, -8.0, 20.0), "fp": (120.0, 0.0, 10.56), "stern": (0.0, 5.0, 10.0)}
HEADINGS_DEG = [90.0, 120.0, 150.0, 180.0]


def _model() -> TuningModel:
    model = TuningModel.from_analysis(ROOT / "examples/monohull/analysis.toml")
    return model.evolve(damping=(sk.damping("linear", fraction={"roll": 0.03, "heave": 0.02, "pitch": 0.02}),),
                        speeds=[SPEED])


def _unbatched(model, sea) -> np.ndarray:
    """The loop a sweep replaces: a solve per value and ship heading, a short_term per response."""
    responses = [sk.response("point_velocity", point=p, axis="z", label=k) for k, p in LOCATIONS.items()]
    out = []
    for name, values in PARAMETERS.items():
        for v in values:
            m = model.with_values({name: v})
            for psi in np.deg2rad(HEADINGS_DEG):
                rao = sk.solve_motions(m.hydrodb, m.loading, damping=m.damping, speeds=[SPEED],
                                       **m.solve_options)
                for r in responses:
                    stats = sk.short_term(r.transfer(rao), sea, ship_heading=psi, speed=SPEED)
                    out.append(float(stats.maximum_quantile(0.9, 10800.0, method="rice")))
    return np.array(out)


def _own_grids(model, sea, kwargs) -> None:
    """The base and every value solved on its own refined grid, one by one (the sweep before a common grid)."""
    from seakeep_core.tuning._predict import grid_statistics

    models = [model] + [model.with_values({n: v}) for n, values in PARAMETERS.items() for v in values]
    for m in models:
        grid_statistics(m, list(LOCATIONS), [sea], np.deg2rad(HEADINGS_DEG), SPEED, "p90_max", 10800.0)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    model = _model()
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=10.0), 0.0, None)])
    kwargs = {"locations": LOCATIONS, "ship_headings_deg": HEADINGS_DEG, "speed": SPEED}
    t0 = time.perf_counter()
    result = sweep(model, PARAMETERS, sea, **kwargs)
    t_sweep = time.perf_counter() - t0
    t0 = time.perf_counter()
    with ThreadPoolExecutor(args.threads) as pool:
        threaded = sweep(_model(), PARAMETERS, sea, executor=pool, **kwargs)
    t_threads = time.perf_counter() - t0
    t0 = time.perf_counter()
    alone = sweep(_model(), PARAMETERS, sea, stacked=False, **kwargs)
    t_alone = time.perf_counter() - t0
    own_model = _model()
    own_model = own_model.evolve(responses=[sk.response("point_velocity", point=p, axis="z", label=k)
                                            for k, p in LOCATIONS.items()])
    t0 = time.perf_counter()
    _own_grids(own_model, sea, kwargs)
    t_own = time.perf_counter() - t0
    t0 = time.perf_counter()
    loop = _unbatched(_model(), sea)
    t_loop = time.perf_counter() - t0
    stackable = {k: PARAMETERS[k] for k in ("kxx", "xcg", "damping_roll")}
    ikeda = TuningModel.from_analysis(ROOT / "examples/monohull/analysis.toml").evolve(speeds=[SPEED])
    t0 = time.perf_counter()
    ik_stacked = sweep(ikeda, stackable, sea, **kwargs)
    t_ik_stacked = time.perf_counter() - t0
    t0 = time.perf_counter()
    ik_alone = sweep(ikeda, stackable, sea, stacked=False, **kwargs)
    t_ik_alone = time.perf_counter() - t0
    batched = result.statistic.transpose("parameter", "step", "sea_state", "ship_heading", "response").values.ravel()
    print(f"sweep 5 parameters x 7 values (46 solves, {len(HEADINGS_DEG)} headings x {len(LOCATIONS)} locations): "
          f"{t_sweep:.2f} s")
    print(f"  on {args.threads} threads: {t_threads:.2f} s (identical: {threaded.identical(result)})")
    print(f"  value by value (stacked=False): {t_alone:.2f} s; ratio value-by-value / stacked {t_alone / t_sweep:.2f}x "
          f"(largest relative difference {np.max(np.abs(alone.statistic.values / result.statistic.values - 1)):.1e}); "
          f"common grid {result.attrs['n_omega']} frequencies")
    print(f"base + 35 values each on its own refined grid, one by one (36 solves): {t_own:.2f} s "
          f"({t_own / 36:.2f} s per solve, against {t_sweep / 46:.2f} s per model in the stacked sweep)")
    print(f"unbatched loop (solve per value and heading, 140 solves, each value on its own refined grid): "
          f"{t_loop:.2f} s")
    print(f"ratio unbatched / sweep: {t_loop / t_sweep:.1f}x; largest relative difference (common grid against each "
          f"value's own grid) {np.max(np.abs(batched / loop - 1)):.2e}")
    print(f"Ikeda, stochastic linearisation, kxx + xcg + damping_roll (28 models): stacked {t_ik_stacked:.2f} s, "
          f"value by value {t_ik_alone:.2f} s, ratio {t_ik_alone / t_ik_stacked:.2f}x (largest relative difference "
          f"{np.max(np.abs(ik_alone.statistic.values / ik_stacked.statistic.values - 1)):.1e}); common grid "
          f"{ik_stacked.attrs['n_omega']} frequencies")


if __name__ == "__main__":
    main()
