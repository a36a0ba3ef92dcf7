"""Onboard decision support for the shipped monohull: polars in sea + swell and in a measured spectrum, and the
weather windows of a 5-day forecast (the figures of docs/decision.md).

    python examples/onboard/onboard_example.py [OUT_DIR]     # default docs/figures

Computes the motions at every knot from 0 to 15 kn (a few minutes), then:

* the polar diagram of the SKP merchant-ship criteria in the analysis file's sea + swell, with North up and
  relative to the waves, the IMO MSC.1/Circ.1228 zones and the present course/speed (PNG and SVG);
* the polar in the record nearest Hs 3 m of a measured directional buoy spectrum (NDBC 41010, February 2019,
  ``spectra/``; MIT-licensed sample files of wavespectra, data from NOAA NDBC);
* the weather windows of ``forecast.nc`` (made by ``make_forecast.py``) for a 24 h transit at 10–15 kn
  between 200° and 340° true, and the windows table.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core import decision
from seakeep_core.analysis import load_analysis
from seakeep_core.conventions import knots_to_ms

HERE = Path(__file__).resolve().parent


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    analysis = load_analysis(HERE / "analysis.toml")
    print(f"motions at {analysis.speeds.size} speeds (0–15 kn) …", flush=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # the STF near-zero-encounter note, shown by seakeep run
        motions = sk.solve_motions(analysis.hydrodb, analysis.loading, damping=analysis.damping,
                                   speeds=analysis.speeds, sea_state=analysis.sea_states["sea and swell"])
    transfers = sk.prepare_transfer([r.transfer(motions) for r in analysis.responses])
    imo = decision.ImoGuidance.from_motions(motions, ship_length=120.0)
    print(f"natural roll period {imo.roll_period:.1f} s")
    course, speed = np.deg2rad(250.0), knots_to_ms(12.0)
    for reference in ("north", "waves"):
        prepared = decision.prepare_polar(transfers, analysis.criteria, speeds=analysis.speeds, reference=reference,
                                          imo=imo)
        ds = prepared(analysis.sea_states["sea and swell"], course=course, present_speed=speed)
        title = (f"S-175-like monohull, SKP criteria, sea Hs 3 m Tp 8 s + swell Hs 2 m Tp 13 s — "
                 f"{'true course, North up' if reference == 'north' else 'relative to the wind sea, head seas up'}")
        decision.plot_polar(ds, out / f"decision_polar_sea_swell_{reference}.png", title=title)
        if reference == "north":
            (out / "decision_polar_sea_swell.svg").write_text(decision.polar_svg(ds), encoding="utf-8")
            cell = ds.sel(ship_heading=np.deg2rad(250.0), method="nearest").sel(speed=speed, method="nearest")
            print(f"sea + swell, 250° at 12 kn: utilisation {float(cell['utilisation']):.2f} "
                  f"({cell['governing'].item()}), status {int(cell['status'])}")
    measured = sk.SeaState.from_wavespectra(sk.read_spectra(HERE / "spectra" / "41010w2019part.txt.gz"))
    record = measured.select(int(np.argmin(np.abs(measured.hs - 3.0))))
    north = decision.prepare_polar(transfers, analysis.criteria, speeds=analysis.speeds, reference="north", imo=imo)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        ds = north(record, course=course, present_speed=speed)
    decision.plot_polar(ds, out / "decision_polar_measured.png",
               title=f"S-175-like monohull, SKP criteria, measured spectrum NDBC 41010 {record.labels[0]} "
                     f"(Hs {record.hs:.2f} m)")
    print(f"measured spectrum {record.labels[0]}: Hs {record.hs:.2f} m, "
          f"{100 * float((ds['status'] == 0).mean()):.0f} % of the cells green")
    forecast = decision.read_forecast(HERE / "forecast.nc")
    windows = decision.weather_windows(transfers, analysis.criteria, forecast, duration=24 * 3600.0,
                                       speeds=analysis.speeds, heading_range=np.deg2rad([200.0, 340.0]),
                                       speed_range=knots_to_ms(np.array([10.0, 15.0])))
    decision.plot_windows(windows, out / "decision_windows.png",
                 title="S-175-like monohull, SKP criteria: 24 h transit at 10–15 kn, courses 200°–340°")
    for row in decision.windows_table(windows):
        print(f"window {row['start']} – {row['end']} ({row['length_h']:g} h), start by {row['latest_start']}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE.parents[1] / "docs" / "figures")
