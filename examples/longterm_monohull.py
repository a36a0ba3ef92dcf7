"""Long-term extremes of the monohull in the North Atlantic: full long-term integration and IFORM.

Run from the repository root: ``python examples/longterm_monohull.py [OUTPUT_DIR]`` (default: a new
temporary folder, printed). Writes ``longterm_extremes.csv`` and ``longterm_exceedance.png``.
"""

import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np

import seakeep_core as sk
from seakeep_core.criteria import unit_hs_moments, write_table
from seakeep_core.longterm import plot_long_term

HERE = Path(__file__).resolve().parent
out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="seakeep-longterm-"))
out.mkdir(exist_ok=True)

db = sk.open_hydrodb(HERE / "vessels" / "monohull" / "monohull.nc")
lc = sk.LoadingCondition(mass=7.94e6, cog=(58.18, 0.0, 6.53), radii_of_gyration=(6.1, 30.0, 30.0), gmt=0.71,
                         draft=6.514)
with warnings.catch_warnings():  # zero-speed database: forward speed by STF (see docs/hydrodb.md)
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    rao = sk.solve_motions(db, lc, damping=[sk.damping("ikeda", bk_length=30.0, bk_breadth=0.27, cm=0.966)],
                           speeds=[0.0, 5.0], roll_amplitude=np.deg2rad(10.0))
responses = [sk.response("motion", dof="roll", label="roll"),
             sk.response("point_acceleration", point=(120.0, 0.0, 10.56), axis="z", label="acc_z@fp"),
             sk.response("point_acceleration", point=(100.0, 0.0, 20.0), axis="y", label="acc_y@bridge")]
transfer = [r.transfer(rao) for r in responses]
area = sk.criteria.ScatterDiagram.builtin("iacs-rec34-north-atlantic")
headings = np.deg2rad([0.0, 45.0, 90.0, 135.0, 180.0])
# the IACS table starts at Tz = 1.5 s, whose waves lie beyond the database's 0.1-2 rad/s and do not excite a
# 120 m ship: the kernel takes the response as zero there and warns; silenced here on purpose
with warnings.catch_warnings():
    warnings.simplefilter("ignore", sk.SeakeepWarning)
    moments = unit_hs_moments(transfer, np.linspace(1.0, 20.0, 39), spectrum="issc", period_kind="tz",
                              ship_heading=headings, speed=[0.0, 5.0], omega=np.linspace(0.05, 3.0, 150))
# mission: speeds 0 and 5 m/s half the time each, headings equally likely
mission = sk.long_term(moments, area, heading_weights=np.full(5, 0.2), speed_weights=[0.5, 0.5])
per_heading = sk.long_term(moments.sel(speed=[5.0]), area)
years = [1.0, 20.0, 100.0]
model = sk.fit_joint_hs_period(area)
iform = sk.iform_extreme(moments, model, years=20.0, p=0.9)
table = mission.to_dataset(years)
table["iform_20y_max_over_headings_speeds"] = iform["extreme"].max(("ship_heading", "speed")).drop_vars("units")
write_table(table, out / "longterm_extremes.csv", variables=["units", "extreme", "iform_20y_max_over_headings_speeds"])
plot_long_term(per_heading, out / "longterm_exceedance.png", years=years,
               title="Monohull at 5 m/s, IACS Rec. 34 North Atlantic: long-term exceedance per heading")
print("n-year extremes over the mission profile (SI units: rad, m/s²):")
print(table["extreme"].to_pandas().round(4))
print("20-year IFORM (p = 0.9), largest over headings and speeds:")
print(table["iform_20y_max_over_headings_speeds"].to_pandas().round(4))
print(f"joint model: {model}")
print(f"written to {out}")
