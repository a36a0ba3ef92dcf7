"""Why sweeps solve on the refined frequency grid (issue 14 §5): P90 roll of the shipped monohull in beam seas
against GMT on the database's grid, on the refined grid and on a 2901-point grid (brute force).

    python examples/tuning/refinement.py [FIGURE.png]

Raising GMT moves the roll resonance out of the database's dense band (0.36–0.45 rad/s) into steps of
0.032 rad/s, wider than the peak; on that grid the curve wiggles, on the refined grid it does not.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.plotting import _pyplot, save_figure
from seakeep_core.tuning import TuningModel, sweep

HERE = Path(__file__).resolve().parent
GMTS = np.linspace(0.9, 2.0, 23)


def main(path: Path) -> None:
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    model = TuningModel.from_analysis(HERE.parent / "monohull" / "analysis.toml")
    model = model.evolve(damping=(sk.damping("linear", fraction={"roll": 0.03, "heave": 0.02, "pitch": 0.02}),),
                         speeds=[0.0], headings=np.deg2rad([0.0, 90.0, 180.0, 270.0]))
    sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=3.0, tp=9.0, gamma=3.3), 0.0, None)])
    curves = {}
    for label, options in (("database grid (95 ω)", {"refine": False}), ("refined grid", {"refine": True}),
                           ("2901-point grid", {"refine": False, "omegas": np.linspace(0.1, 3.0, 2901)})):
        tuned = model.evolve(solve_options={**model.solve_options, **options})
        result = sweep(tuned, {"gmt": GMTS}, sea, responses=["roll"], ship_headings_deg=[90.0])
        curves[label] = np.rad2deg(result.statistic.squeeze().values)
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.2), layout="constrained")
    for (label, y), style in zip(curves.items(), ("o-", "s-", "k--"), strict=True):
        ax.plot(GMTS, y, style, ms=4, lw=1.2, label=label)
    ax.set_xlabel("GMT [m]")
    ax.set_ylabel("P90 of the 3-h maximum roll [deg]")
    ax.set_title("Monohull, beam seas, JONSWAP Hs 3 m Tp 9 s, 3 % roll damping:\n"
                 "P90 roll against GMT on three frequency grids", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    save_figure(fig, path)
    plt.close(fig)
    fine = curves["2901-point grid"]
    for label, y in curves.items():
        print(f"{label}: reversals {int(np.sum(np.diff(y) < 0))}, largest error vs 2901 points "
              f"{100 * np.max(np.abs(y / fine - 1)):.2f} %")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "refinement.png")
