"""Benchmark of the spectral-moment kernel ``seakeep_core.response_moments`` (run on demand, not in CI).

    python benchmarks/bench_statistics.py [--repeat N]

1. Batch case: 12 responses × 100 ω × 36 directions × 36 ship headings × 6 speeds × 1 000 sea states
   (orders 0, 1, 2, 4). Prints the kernel time and its ratio to one numpy matmul of the equivalent
   shape, (responses·speeds·orders·headings, ω·directions) @ (ω·directions, sea states), timed in the
   same run (goal ≤ 2×).
2. Polar-diagram case: 1 sea state, 72 ship headings × 25 speeds × 20 responses (100 ω, 36 RAO
   headings), short-crested (cos² spreading on 36 directions) and long-crested (goal < 20 ms).

Times are the best of ``--repeat`` runs (wall clock, the machine's BLAS threads; kernel and matmul interleaved).
"""

from __future__ import annotations

import argparse

import numpy as np
import xarray as xr
from _timing import best_of

from seakeep_core import prepare_transfer, response_moments


class _SeaState:
    """Duck-typed batched sea state (omega, direction, variance)."""

    def __init__(self, omega, direction, variance):
        self.omega, self.direction, self.variance = omega, direction, variance


def _transfer(rng, n_r, omega, heading, speed) -> xr.DataArray:
    shape = (n_r, omega.size, heading.size, speed.size)
    values = rng.normal(size=shape) + 1j * rng.normal(size=shape)
    return xr.DataArray(values, dims=("response", "omega", "heading", "speed"),
                        coords={"response": [f"r{i}" for i in range(n_r)], "omega": omega, "heading": heading,
                                "speed": speed}, attrs={"g": 9.81, "water_depth": np.inf})


def batch_case(repeat: int, offset_deg: float) -> None:
    rng = np.random.default_rng(0)
    omega = np.linspace(0.1, 2.5, 100)
    grid = np.deg2rad(np.arange(0.0, 360.0, 10.0))
    speed = np.linspace(0.0, 10.0, 6)
    transfer = _transfer(rng, 12, omega, grid, speed)
    sea = _SeaState(omega, grid.copy(), rng.random((1000, omega.size, grid.size)))
    psi = grid + np.deg2rad(offset_deg)
    rows = 12 * speed.size * 4 * psi.size
    a, b = rng.random((rows, omega.size * grid.size)), rng.random((omega.size * grid.size, 1000))
    kernel, matmul = best_of(lambda: response_moments(transfer, sea, ship_heading=psi, speed=speed), lambda: a @ b,
                           repeat=repeat)
    print(f"batch (ship headings {'on' if offset_deg == 0 else 'off'} the RAO grid): kernel {kernel:.3f} s, "
          f"matmul ({rows}×{a.shape[1]})@({b.shape[0]}×{b.shape[1]}) {matmul:.3f} s, ratio {kernel / matmul:.2f}")


def polar_case(repeat: int) -> None:
    rng = np.random.default_rng(1)
    omega = np.linspace(0.1, 2.5, 100)
    grid = np.deg2rad(np.arange(0.0, 360.0, 10.0))
    speed = np.linspace(0.0, 12.0, 25)
    transfer = _transfer(rng, 20, omega, grid, speed)
    psi = np.deg2rad(np.arange(0.0, 360.0, 5.0))
    spectrum = omega**-5 * np.exp(-1.25 * (omega / 0.6) ** -4) * (omega[1] - omega[0])
    relative = np.mod(grid - np.pi + np.pi, 2 * np.pi) - np.pi  # mean direction 0
    spread = np.where(np.abs(relative) < np.pi / 2, np.cos(relative) ** 2, 0.0)
    short = _SeaState(omega, grid, spectrum[:, None] * spread[None, :] / spread.sum())
    long_ = _SeaState(omega, np.zeros(1), spectrum[:, None])
    prepared = prepare_transfer(transfer)  # onboard: RAOs fixed, a new sea state every update
    for name, sea in (("short-crested, 36 directions", short), ("long-crested", long_)):
        fresh, cached = best_of(lambda sea=sea: response_moments(transfer, sea, ship_heading=psi, speed=speed),
                              lambda sea=sea: response_moments(prepared, sea, ship_heading=psi, speed=speed),
                              repeat=repeat)
        print(f"polar ({name}): {1e3 * fresh:.1f} ms from the DataArray, {1e3 * cached:.1f} ms with "
              f"prepare_transfer, for 20 responses × 72 headings × 25 speeds (goal < 20 ms)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    batch_case(args.repeat, 0.0)
    batch_case(args.repeat, 5.0)
    polar_case(max(args.repeat, 10))


if __name__ == "__main__":
    main()
