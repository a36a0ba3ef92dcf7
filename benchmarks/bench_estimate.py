"""Benchmark of the joint estimate ``seakeep_core.tuning.estimate`` (run on demand, not in CI).

    python benchmarks/bench_estimate.py [--threads 2]

Case: the shipped monohull (examples/monohull/analysis.toml) at 10 kn with linear damping (roll 5 %, heave and
pitch 2 % of critical), on the example's refined study grid (282 frequencies), three parameters (GMT, additional
roll damping, XCG) from 8 P90 measurements (crane-tip heave velocity and roll, two sea states, two headings) made
at GMT 0.80 m, ζ 0.08. Prints the time of ``estimate`` serial and with a thread pool evaluating the 2p perturbed
models of each Jacobian, the number of model evaluations, and the ratio of the two (same estimate required). The
estimator's own arithmetic (the normal equations of a 3 × 3 problem) is negligible: the time is the solves of
``predict``.
"""

from __future__ import annotations

import argparse
import importlib.util
import time
import warnings
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

import seakeep_core as sk

ROOT = Path(__file__).resolve().parents[1]


def _example():
    spec = importlib.util.spec_from_file_location("digital_twin", ROOT / "examples/digital_twin/digital_twin.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    dt = _example()
    from seakeep_core.tuning import Prior, estimate

    model = dt.base_model(quick=True)
    truth = model.with_values({"gmt": dt.TRUE_GMT, "damping_roll": dt.TRUE_DAMPING})
    items = [(f"{r} {i}", r, s, h) for i, s in enumerate((dt.SS1, dt.SS2)) for h in (240.0, 270.0)
             for r in ("vel_z@tip", "roll")]
    measured = dt.measure(truth, items, rng=np.random.default_rng(1))
    priors = [Prior("gmt", dt.BASE_GMT, 0.2), Prior("damping_roll", 0.02, 1.0), Prior("xcg", model.value("xcg"), 1.0)]

    start = time.perf_counter()
    serial = estimate(model, measured, priors)
    t_serial = time.perf_counter() - start
    start = time.perf_counter()
    with ThreadPoolExecutor(args.threads) as pool:
        threaded = estimate(model, measured, priors, executor=pool)
    t_threads = time.perf_counter() - start
    assert np.array_equal(serial.value, threaded.value)
    n_eval = serial.iterations * (1 + 2 * len(priors)) + 2 * len(priors) + 1
    print(f"estimate, 3 parameters, {len(measured)} measurements, {serial.iterations} iterations "
          f"(about {n_eval} model evaluations): serial {t_serial:.2f} s ({t_serial / n_eval * 1e3:.0f} ms each), "
          f"{args.threads} threads {t_threads:.2f} s, ratio serial/threads {t_serial / t_threads:.2f}")
    print("estimate:", ", ".join(f"{n} {v:.4g}" for n, v in zip(serial.names, serial.value, strict=True)))


if __name__ == "__main__":
    main()
