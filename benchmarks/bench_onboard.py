"""Benchmark of the onboard page round trip (run on demand, not in CI; needs the ``onboard`` extra and httpx).

    python benchmarks/bench_onboard.py [--repeat N]

The polar case of ``bench_polar.py`` (72 ship headings × 25 speeds × 20 responses, 20 criteria of five
kinds, IMO zones) served by ``seakeep_onboard`` on a loopback port. Times the page round trip — ``POST
/api/sea-state`` with a wind sea + swell typed as on the form, answered with the new polar JSON and SVG
(validation, sea state, polar, SVG, JSON, HTTP) — goal < 150 ms, and, in the same run, the polar update
alone and the cell-by-cell baseline (``short_term`` + criteria at one cell, sampled on 36 cells and scaled
to the 1 800 cells). Prints the times and the ratios.

Times are the best of ``--repeat`` runs (wall clock, interleaved so that all see the same machine load).
"""

from __future__ import annotations

import argparse
import time

import httpx
import numpy as np
from _timing import best_of
from bench_polar import N_RESPONSES, _problem
from seakeep_onboard import OnboardSession, parse_request, running_server

from seakeep_core import prepare_transfer, short_term
from seakeep_core.decision import ImoGuidance, polar_svg


def onboard_case(repeat: int) -> None:
    transfer, criteria, _, headings, speeds = _problem()
    prepared_transfer = prepare_transfer(transfer)
    form = {"sea_hs_m": 3.0, "sea_tp_s": 8.0, "sea_from_deg": 0.0, "sea_spreading_s": 10,
            "swell_hs_m": 2.0, "swell_tp_s": 13.0, "swell_from_deg": 300.0, "swell_spreading_s": 25,
            "course_deg": 40.0, "speed_kn": 12.0}
    t0 = time.perf_counter()
    session = OnboardSession(prepared_transfer, criteria, speeds=speeds, initial=parse_request(form),
                             title="benchmark", imo=ImoGuidance(ship_length=150.0, roll_period=14.0))
    t_start = time.perf_counter() - t0
    sea = parse_request(form).sea_state
    psi = session.dataset["psi"].values
    index = {r: k for k, r in enumerate(transfer["response"].values)}
    rng = np.random.default_rng(1)
    cells = list(zip(rng.integers(0, headings.size, 36), rng.integers(0, speeds.size, 36), strict=True))

    def cell_by_cell():
        for i, j in cells:
            st = short_term(prepared_transfer, sea, ship_heading=float(psi[i]), speed=float(speeds[j]))
            for c in criteria:
                k = index[c.response]
                c.utilisation({0: st.m0[k].values, 1: st.m1[k].values, 2: st.m2[k].values, 4: st.m4[k].values})

    with running_server(session) as url, httpx.Client(base_url=url, timeout=60) as client:
        hs = iter(np.linspace(1.0, 5.0, 4 * repeat + 4))

        def round_trip():
            r = client.post("/api/sea-state", json={**form, "sea_hs_m": float(next(hs))})
            assert r.status_code == 200 and r.json()["svg"].startswith("<svg"), r.text[:200]
            return r

        round_trip()  # warm-up: first connection
        ds = session.prepared(sea)
        t_trip, t_polar, t_svg, t_cells = best_of(round_trip, lambda: session.prepared(sea),
                                                lambda: polar_svg(ds, size=600), cell_by_cell, repeat=repeat)
        size = len(round_trip().content)
    n_cells = headings.size * speeds.size
    baseline = t_cells / len(cells) * n_cells
    print(f"onboard page round trip: {headings.size} headings × {speeds.size} speeds × {N_RESPONSES} responses, "
          f"{len(criteria)} criteria, IMO zones; sea + swell on {sea.omega.size} ω × {sea.direction.size} directions")
    print(f"  session start (prepare_polar + first polar and SVG): {1e3 * t_start:8.1f} ms")
    print(f"  POST /api/sea-state → polar JSON + SVG ({size / 1e3:.0f} kB): {1e3 * t_trip:8.1f} ms   (goal < 150 ms)")
    print(f"  of which the polar update alone:                 {1e3 * t_polar:8.1f} ms")
    print(f"  of which the SVG alone:                          {1e3 * t_svg:8.1f} ms")
    print(f"  baseline short_term + criteria per cell × {n_cells} cells: {baseline:8.2f} s")
    print(f"  ratio cell-by-cell / round trip: {baseline / t_trip:8.0f}×;  round trip / polar update: "
          f"{t_trip / t_polar:5.1f}×")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    onboard_case(args.repeat)


if __name__ == "__main__":
    main()
