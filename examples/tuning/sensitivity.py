"""Sensitivity study of the shipped monohull (seed 002's method): which model parameters move the P90 heave
velocity at three locations, in which sea states and headings.

    python examples/tuning/sensitivity.py [OUT_DIR]

Writes ``OUT_DIR`` (default ``sensitivity-results`` beside this script, replaced only if seakeep wrote it):
``sweep.nc`` (the sweep Dataset), ``ranking_<location>.csv`` (seed 002 Table 3) and
``ranking_<location>_by_heading.csv`` (Table 4), ``sensitivity.png`` (θ/V₀ heat map) and ``sweep_<sea>.png``
(curves). Takes a few minutes: 43 models × 2 sea states, each with Ikeda damping linearised in the sea state.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core._outdir import output_directory
from seakeep_core.tuning import TuningModel, plot_sensitivity, plot_sweep, sweep, write_rankings

HERE = Path(__file__).resolve().parent
LOCATIONS = {"tip": (60.0, -8.0, 20.0), "fp": (120.0, 0.0, 10.56), "stern": (0.0, 5.0, 10.0)}
PARAMETERS = {"gmt": np.linspace(0.55, 0.95, 5), "kxx": np.linspace(5.5, 6.7, 5), "zcg": np.linspace(6.33, 6.73, 5),
              "xcg": np.linspace(57.2, 59.2, 5), "damping_roll": np.linspace(0.0, 0.08, 5),
              "bk_breadth": np.linspace(0.15, 0.4, 5)}


def main(out_dir: Path) -> None:
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    model = TuningModel.from_analysis(HERE.parent / "monohull" / "analysis.toml")
    seas = {f"Tz {tz:.0f} s": sk.SeaState.from_components([(sk.spectrum("issc", hs=3.0, tz=tz), 0.0, None)])
            for tz in (6.0, 9.0)}
    result = sweep(model, PARAMETERS, seas, locations=LOCATIONS, ship_headings_deg=[90.0, 120.0, 150.0, 180.0],
                   speed_kn=10.0, progress=lambda step, done, total: print(f"{step}: {done}/{total}", flush=True))
    with output_directory(out_dir, command="python examples/tuning/sensitivity.py") as tmp:
        result.to_netcdf(tmp / "sweep.nc")
        write_rankings(result, tmp)
        plot_sensitivity(result, tmp / "sensitivity.png")
        for i, name in enumerate(seas):
            plot_sweep(result, tmp / f"sweep_{i}.png", sea_state=name, ship_heading_deg=150.0)
    print(f"wrote {out_dir}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "sensitivity-results")
