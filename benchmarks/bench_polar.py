"""Benchmark of the polar-diagram update ``seakeep_core.decision`` (run on demand, not in CI).

    python benchmarks/bench_polar.py [--repeat N]

Polar case (issue 11): 72 ship headings × 25 speeds × 20 responses (100 ω, 36 RAO headings), one
short-crested sea state (wind sea + swell, cos-2s spreading on 36 directions), 20 criteria of the kinds
the shipped packs use (rms, significant, mpe, probability, event rate), IMO zones on. Times the whole polar
update after ``prepare_polar`` (moments + criteria + status + zones, returned as the xarray Dataset; goal
< 20 ms) and, in the same run, the baseline of the same numbers
computed cell by cell: ``short_term`` at one (heading, speed) for all responses followed by the criteria,
sampled on 36 cells and scaled to the 1 800 cells. Prints both and their ratio.

Times are the best of ``--repeat`` runs (wall clock, interleaved so that both see the same machine load).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import xarray as xr
from _timing import best_of

from seakeep_core import SeaState, prepare_transfer, response_moments, short_term, spectrum, spreading
from seakeep_core.criteria import EventRate, Mpe, Probability, Rms, Significant
from seakeep_core.decision import ImoGuidance, polar_grid, prepare_polar

N_RESPONSES = 20


def _problem():
    rng = np.random.default_rng(0)
    omega = np.linspace(0.1, 2.5, 100)
    rao_heading = np.deg2rad(np.arange(0.0, 360.0, 10.0))
    headings, speeds = polar_grid(24 * 1852 / 3600)  # 72 headings × 25 speeds (0–24 kn, 1 kn steps)
    shape = (N_RESPONSES, omega.size, rao_heading.size, speeds.size)
    smooth = np.exp(-((omega[None, :, None, None] - 0.7) / 0.4) ** 2)
    values = smooth * (rng.normal(size=shape) + 1j * rng.normal(size=shape))
    labels = [f"r{i}" for i in range(N_RESPONSES)]
    transfer = xr.DataArray(values, dims=("response", "omega", "heading", "speed"),
                            coords={"response": labels, "omega": omega, "heading": rao_heading, "speed": speeds},
                            attrs={"g": 9.81, "water_depth": np.inf, "units": "m"})
    kinds = [lambda r: Rms(response=r, allowable=0.5), lambda r: Significant(response=r, allowable=1.0),
             lambda r: Mpe(response=r, allowable=2.0),
             lambda r: EventRate(response=r, allowable=20 / 3600, level=1.5),
             lambda r: Probability(response=r, allowable=0.05, level=1.5)]
    criteria = [kinds[i % len(kinds)](r) for i, r in enumerate(labels)]
    sea = SeaState.from_components([(spectrum("jonswap", hs=3.0, tp=8.0), 0.0, spreading("cos2s", s=10)),
                                    (spectrum("jonswap", hs=2.0, tp=13.0), np.pi / 3, spreading("cos2s", s=25))],
                                   omega=omega, direction=np.deg2rad(np.arange(0.0, 360.0, 10.0)))
    return transfer, criteria, sea, headings, speeds


def polar_case(repeat: int) -> None:
    transfer, criteria, sea, headings, speeds = _problem()
    t0 = time.perf_counter()
    prepared_transfer = prepare_transfer(transfer)
    prepared = prepare_polar(prepared_transfer, criteria, speeds=speeds, ship_headings=headings, reference="waves",
                             imo=ImoGuidance(ship_length=150.0, roll_period=14.0))
    t_prepare = time.perf_counter() - t0
    ds = prepared(sea)
    rng = np.random.default_rng(1)
    cells = [(int(i), int(j)) for i, j in zip(rng.integers(0, headings.size, 36), rng.integers(0, speeds.size, 36),
                                              strict=True)]
    psi = ds["psi"].values
    index = {r: k for k, r in enumerate(transfer["response"].values)}

    def cell_by_cell():
        for i, j in cells:
            st = short_term(prepared_transfer, sea, ship_heading=float(psi[i]), speed=float(speeds[j]))
            for c in criteria:
                k = index[c.response]
                c.utilisation({0: st.m0[k].values, 1: st.m1[k].values, 2: st.m2[k].values, 4: st.m4[k].values})

    orders = sorted({n for c in criteria for n in c.required_orders})  # what the polar asks the kernel for

    def kernel_only():
        response_moments(prepared_transfer, sea, ship_heading=psi, speed=speeds, orders=orders)

    t_polar, t_kernel, t_cells = best_of(lambda: prepared(sea), kernel_only, cell_by_cell, repeat=repeat)
    n_cells = headings.size * speeds.size
    per_cell = t_cells / len(cells)
    print(f"polar case: {headings.size} headings × {speeds.size} speeds × {N_RESPONSES} responses, 1 sea state on "
          f"{sea.direction.size} directions, {len(criteria)} criteria, IMO zones")
    print(f"  prepare_transfer + prepare_polar (once): {1e3 * t_prepare:8.1f} ms")
    print(f"  polar update (moments + criteria + status + zones → Dataset): {1e3 * t_polar:8.2f} ms   (goal < 20 ms)")
    print(f"    of which the moment kernel alone (response_moments, orders {orders}): {1e3 * t_kernel:8.2f} ms")
    print(f"  baseline short_term + criteria per cell: {1e3 * per_cell:8.2f} ms/cell × {n_cells} cells = "
          f"{per_cell * n_cells:8.2f} s")
    print(f"  ratio cell-by-cell / polar update: {per_cell * n_cells / t_polar:8.0f}×")
    np.testing.assert_array_equal(ds["status"].values, prepared(sea)["status"].values)  # deterministic


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=50)
    args = parser.parse_args()
    polar_case(args.repeat)


if __name__ == "__main__":
    main()
