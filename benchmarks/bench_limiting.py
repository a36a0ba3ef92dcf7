"""Benchmark: self-consistent limiting wave heights on the shipped monohull.

15 periods (SKP's) × 13 ship headings (0–180°) × 3 speeds with the example's criteria, responses and
Ikeda roll damping, timed against the linear shortcut of the same run: one stochastic linearisation in
the design sea, the response transfers, the unit-Hs moments and :func:`limiting_hs`. Goal: < 5 s.
"""

from __future__ import annotations

import time
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.analysis import load_analysis
from seakeep_core.criteria import SKP_PERIODS, unit_hs_moments


def _best(fn, repeat=3):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main():
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    a = load_analysis(Path(__file__).resolve().parents[1] / "examples" / "monohull" / "analysis.toml")
    psi = np.deg2rad(np.arange(0.0, 181.0, 15.0))
    tp_ratio = 1 / 0.710  # ISSC spectrum on the Tz grid of the example

    def shortcut():
        rao = sk.solve_motions(a.hydrodb, a.loading, damping=a.damping, speeds=a.speeds,
                               sea_state=a.sea_states[a.linearise_in])
        m = unit_hs_moments([r.transfer(rao) for r in a.responses], SKP_PERIODS, spectrum="issc", period_kind="tz",
                            ship_heading=psi, speed=a.speeds)
        return sk.limiting_hs(a.criteria, m, period_kind="tz", steepness_tp_ratio=tp_ratio)

    def consistent():
        return sk.limiting_hs_consistent(a.criteria, a.responses, a.hydrodb, a.loading, damping=a.damping,
                                         periods=SKP_PERIODS, spectrum="issc", period_kind="tz", ship_headings=psi,
                                         speeds=a.speeds, steepness_tp_ratio=tp_ratio)

    t_lin, lin = _best(shortcut)
    t_con, con = _best(consistent)
    ratio = con["limiting_hs"].values / lin["limiting_hs"].values
    ok = np.isfinite(ratio)
    print(f"cells: {SKP_PERIODS.__len__()} periods x {psi.size} headings x {a.speeds.size} speeds")
    print(f"linear shortcut (one linearisation):  {1e3 * t_lin:8.1f} ms")
    print(f"self-consistent limiting Hs:          {1e3 * t_con:8.1f} ms   ratio {t_con / t_lin:5.1f}x"
          f"   goal < 5 s: {'met' if t_con < 5.0 else 'NOT met'}")
    print(f"self-consistent / shortcut limiting Hs: {ratio[ok].min():.3f} to {ratio[ok].max():.3f} "
          f"(median {np.median(ratio[ok]):.3f}); governing criterion differs in "
          f"{int((con['governing'].values != lin['governing'].values).sum())} of {ratio.size} cells")


if __name__ == "__main__":
    main()
