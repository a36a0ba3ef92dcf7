"""Timing helper shared by the benchmarks."""

from __future__ import annotations

import time

import numpy as np


def best_of(*funcs, repeat: int) -> list[float]:
    """Best wall-clock time [s] of each function over ``repeat`` rounds.

    The functions run interleaved within each round, so that all see the same machine load: on a shared machine
    the ratio between them is what the benchmarks report.
    """
    best = [np.inf] * len(funcs)
    for _ in range(repeat):
        for i, func in enumerate(funcs):
            start = time.perf_counter()
            func()
            best[i] = min(best[i], time.perf_counter() - start)
    return best
