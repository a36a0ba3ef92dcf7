"""Benchmark of the shipped example ``seakeep run examples/monohull/analysis.toml`` (on demand, not in CI).

    python benchmarks/bench_example.py [--analysis FILE] [--profile N] [--repeat N]

Runs the analysis twice into temporary folders — with figures and without (``[output] plots = false``)
— and prints the wall time of every step of both runs (from the ``progress`` callback), so the cost
of the figures is the difference. The goal is the whole example (with figures, loading included)
under 8 s. As a yardstick of the machine's speed at that moment, the same run times a fixed numpy
workload (a 1500 × 1500 matmul, 10 times) and prints the example's total as a multiple of it; the CPU time
of each run (``time.process_time``, all threads) is printed too, a steadier figure on a shared machine.
``--repeat N`` runs both N times and reports the fastest of each (by wall time).
``--profile N`` prints cProfile's N most expensive functions (cumulative) of the run with figures (whose
times then include the profiler's overhead). Imports and the first load are warmed up before timing.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import itertools
import pstats
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "monohull" / "analysis.toml"
GOAL_S = 8.0


def _yardstick() -> float:
    rng = np.random.default_rng(0)
    a, b = rng.random((1500, 1500)), rng.random((1500, 1500))
    start = time.perf_counter()
    for _ in range(10):
        a @ b
    return time.perf_counter() - start


def _timed_run(path: Path, plots: bool, profile: cProfile.Profile | None = None) -> tuple[float, dict, float]:
    from seakeep_core.analysis import load_analysis, run_analysis

    marks: list[tuple[str, float]] = []
    cpu = time.process_time()
    start = time.perf_counter()
    if profile is not None:
        profile.enable()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        analysis = load_analysis(path)
        analysis.output["plots"] = plots
        marks.append(("load analysis and database", time.perf_counter()))
        with tempfile.TemporaryDirectory() as tmp:
            run_analysis(analysis, Path(tmp) / "out",
                         progress=lambda step, done, total: marks.append((step, time.perf_counter())))
    if profile is not None:
        profile.disable()
    end = time.perf_counter()
    cpu = time.process_time() - cpu
    steps = {"load analysis and database": marks[0][1] - start}
    for (label, t0), (_, t1) in itertools.pairwise(marks[1:]):
        steps[label] = t1 - t0
    steps["(write folder)"] = end - marks[-1][1]
    if caught:
        print(f"  {len({str(w.message) for w in caught})} distinct warning(s) in the run with plots={plots}")
    return end - start, steps, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--analysis", type=Path, default=EXAMPLE)
    parser.add_argument("--profile", type=int, default=0, metavar="N")
    parser.add_argument("--repeat", type=int, default=1, metavar="N")
    args = parser.parse_args()

    import seakeep_core.analysis
    import seakeep_core.plotting

    seakeep_core.plotting._pyplot()
    with warnings.catch_warnings():  # warm-up: first-use imports (plugins, matplotlib fonts) are not timed
        warnings.simplefilter("ignore")
        seakeep_core.analysis.load_analysis(args.analysis)
    yard = _yardstick()
    profile = cProfile.Profile() if args.profile else None
    runs = [(_timed_run(args.analysis, True, profile if n == 0 else None), _timed_run(args.analysis, False))
            for n in range(max(1, args.repeat))]
    (total, steps, cpu), _ = min(runs, key=lambda r: r[0][0])
    _, (bare_total, bare, bare_cpu) = min(runs, key=lambda r: r[1][0])
    print(f"seakeep run {args.analysis.name}: step times [s] with figures / without")
    for label, t in steps.items():
        print(f"  {label:<28} {t:7.2f}  {bare.get(label, float('nan')):7.2f}")
    print(f"  {'total':<28} {total:7.2f}  {bare_total:7.2f}   figures: {total - bare_total:.2f} s")
    print(f"  {'CPU time':<28} {cpu:7.2f}  {bare_cpu:7.2f}   figures: {cpu - bare_cpu:.2f} s")
    print(f"goal: total < {GOAL_S:g} s -> {'met' if total < GOAL_S else 'NOT met'} ({total / GOAL_S:.2f} of it)")
    print(f"yardstick (10 numpy matmuls 1500x1500): {yard:.2f} s; example = {total / yard:.1f} x yardstick")
    if profile is not None:
        out = io.StringIO()
        pstats.Stats(profile, stream=out).sort_stats("cumulative").print_stats(args.profile)
        print(out.getvalue())


if __name__ == "__main__":
    main()
