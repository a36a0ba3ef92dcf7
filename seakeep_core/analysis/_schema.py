"""The analysis-file schema (documented in docs/analysis-file.md)."""

from __future__ import annotations

from ._fields import Field as F

POSITIVE = {"exclusive_minimum": 0.0}

VESSEL = {
    "name": F("string", default="vessel", help="label used in reports"),
    "hydrodb": F("path", required=True, help="hydrodynamic database file, relative to the analysis file"),
    "engine": F("string", help="hydro DB engine name (guessed from the file when omitted)"),
    "engine_options": F("params", default={}, help="options passed to the engine"),
}
LOADING = {
    "name": F("string", default="loading condition"),
    "mass": F("number", **POSITIVE, help="ship mass in kg"),
    "displacement": F("number", **POSITIVE, help="displaced volume in m³"),
    "cog": F("numbers", required=True, length=3, help="centre of gravity [x, y, z] in m"),
    "radii_of_gyration": F("numbers", length=3, help="[kxx, kyy, kzz] in m"),
    "inertia": F("any", help="3×3 inertia tensor about the COG in kg·m²"),
    "gmt": F("number", help="transverse metacentric height in m (solid)"),
    "gml": F("number", help="longitudinal metacentric height in m (solid)"),
    "free_surface_gmt": F("number", default=0.0, minimum=0.0, help="free-surface correction in m"),
    "free_surface_gml": F("number", default=0.0, minimum=0.0, help="free-surface correction in m"),
    "draft": F("number", **POSITIVE, help="mean draft in m"),
    "trim": F("number", help="trim in m, positive by the stern"),
}
FREQUENCIES = {
    "min": F("number", required=True, **POSITIVE, help="rad/s"),
    "max": F("number", required=True, **POSITIVE, help="rad/s"),
    "n": F("integer", required=True, minimum=2),
}
MOTIONS = {
    "speeds_kn": F("numbers", help="forward speeds in knots"),
    "speeds": F("numbers", help="forward speeds in m/s"),
    "headings_deg": F("numbers", help="wave headings in degrees (0 following, 180 head)"),
    "omega": F("table", schema=FREQUENCIES, help="wave frequency grid in rad/s"),
    "speed_method": F("string", default="stf", choices=("stf", "encounter")),
    "linearise_in": F("string", help="name of the [[sea_state]] for stochastic linearisation of roll damping"),
    "roll_amplitude_deg": F("number", **POSITIVE, help="roll amplitude for damping linearisation, deg"),
    "refine": F("bool", default=True, help="refine the database's frequency grid around resonances"),
    "restrained": F("strings", help="degrees of freedom held (their RAO is zero), e.g. [\"surge\"]"),
    "external_stiffness": F("any", help="6×6 matrix or per-DOF table, SI: N/m (surge, sway, heave), N·m/rad "
                                        "(roll, pitch, yaw), about external_point"),
    "external_damping": F("any", help="6×6 matrix or per-DOF table, SI: N·s/m, N·m·s/rad, about external_point"),
    "external_point": F("numbers", length=3, help="point [x, y, z] in m the external matrices refer to "
                                                  "(default the database reference point)"),
}
COMPONENT = {
    "name": F("string", required=True, help="spectrum name, e.g. 'jonswap'"),
    "direction_deg": F("number", default=0.0, help="mean propagation direction, earth frame, deg"),
    "spreading": F("params", help="{ name = 'cos2s', s = 10 } or omit for long-crested"),
    "parameters": F("params", default={}, help="spectrum parameters, e.g. { hs = 3.0, tp = 10.0 }"),
}
SEA_STATE = {
    "name": F("string", required=True, help="label of the sea state"),
    "component": F("tables", required=True, schema=COMPONENT, help="[[sea_state.component]] tables"),
}
STATISTICS = {
    "ship_heading_deg": F("numbers", help="ship headings in degrees, earth frame"),
    "duration_s": F("number", default=10800.0, **POSITIVE, help="duration of a sea state in s"),
    "response_coverage": F("number", default=0.999, exclusive_minimum=0.0, maximum=1.0,
                           help="fraction of each response's variance in a sea state the RAO frequencies must hold "
                                "(bound in docs/statistics.md); below it the run warns"),
}
CRITERIA = {
    "pack": F("string", help="name of a registered criteria pack"),
    "options": F("params", default={}, help="pack options, e.g. { length = 120.0 }"),
    "file": F("path", help="a user criteria pack TOML file"),
}
OPERABILITY = {
    "scatter": F("string", help="built-in sea area name"),
    "scatter_file": F("path", help="scatter diagram CSV file"),
    "period_kind": F("string", default="tz", choices=("tz", "tp", "t1")),
    "spectrum": F("string", default="issc", help="spectrum used for limiting Hs"),
    "periods_s": F("numbers", help="period grid for limiting Hs in s"),
    "spectrum_coverage": F("number", default=0.99, exclusive_minimum=0.0, maximum=1.0,
                           help="fraction of each limiting-Hs spectrum's variance the RAO frequencies must hold"),
    "method": F("string", default="count", choices=("count", "weibull")),
}
CHECKS = {
    "displacement_tolerance": F("number", default=0.05, exclusive_minimum=0.0,
                                help="largest relative difference of ∇ = m/ρ from the database's displaced volume"),
    "allow_displacement_mismatch": F("bool", default=False, help="run although ∇ differs beyond the tolerance"),
    "roll_period_s": F("numbers", length=2, default=[3.0, 40.0], help="plausible roll natural period [low, high] s"),
    "heave_period_s": F("numbers", length=2, default=[2.0, 20.0], help="plausible heave natural period, s"),
    "pitch_period_s": F("numbers", length=2, default=[2.0, 20.0], help="plausible pitch natural period, s"),
    "allow_implausible_periods": F("bool", default=False, help="run although a natural period is outside its band"),
    "block_coefficient": F("numbers", length=2, default=[0.3, 1.0], help="plausible Cb = ∇/(Lpp B T) [low, high]"),
    "allow_implausible_block_coefficient": F("bool", default=False, help="run although Cb is outside its band"),
    "froude_number_max": F("number", default=1.0, exclusive_minimum=0.0,
                           help="largest plausible Froude number U/√(g Lpp) of [motions] speeds"),
    "allow_high_speed": F("bool", default=False, help="run although a speed is above froude_number_max"),
}
POLAR = {
    "sea_states": F("strings", help="names of the [[sea_state]] tables to draw (default: all)"),
    "reference": F("string", default="waves", choices=("waves", "north"), help="angle frame of the polar"),
    "heading_step_deg": F("number", default=5.0, **POSITIVE, help="polar heading step in degrees"),
    "amber_from": F("number", default=0.75, **POSITIVE, help="utilisation from which a cell is amber"),
    "course_deg": F("number", help="present true course in degrees (marked)"),
    "speed_kn": F("number", minimum=0.0, help="present speed in knots (marked)"),
    "ship_length": F("number", **POSITIVE, help="ship length in m for the IMO MSC.1/Circ.1228 zones"),
    "roll_period_s": F("number", **POSITIVE, help="natural roll period in s (default: from the motions)"),
}
LONGTERM = {
    "responses": F("strings", help="labels of [[response]] or [[skpfit]] tables (default: all amplitude responses)"),
    "years": F("numbers", default=[1.0, 20.0, 100.0], help="exposures (return periods) in years, each > 0"),
    "scatter": F("string", help="built-in sea area name (default: the [operability] one)"),
    "scatter_file": F("path", help="scatter diagram CSV file"),
    "spectrum": F("string", default="issc", help="spectrum of each scatter cell"),
    "method": F("string", default="rayleigh", choices=("rayleigh", "rice"), help="short-term distribution of maxima"),
    "heading_weights": F("numbers", minimum=0.0,
                         help="time fraction of each [statistics] ship heading (summed out; default: per heading)"),
    "speed_weights": F("numbers", minimum=0.0, help="time fraction of each speed (summed out; default: per speed)"),
    "spectrum_coverage": F("number", default=0.99, exclusive_minimum=0.0, maximum=1.0,
                           help="fraction of the scatter's wave variance (Hs²-weighted) the RAO frequencies must hold"),
}
SKPFIT = {
    "label": F("string", required=True, help="response label for statistics and criteria"),
    "file": F("path", required=True, help="CSV of measured points: heading_deg, speed_kn, omega_e_rad_per_s or "
                                          "omega_rad_per_s, amplitude_<unit> (docs/analysis-file.md)"),
    "form": F("string", required=True, choices=("heave", "pitch", "roll", "relative_motion", "acceleration"),
              help="SKP Table 6.1 form the fit is made in"),
    "length": F("number", required=True, **POSITIVE, help="ship length L in m of x = ωe √(L/g)"),
    "branch": F("string", choices=("low", "middle", "high"),
                help="following-seas wave-frequency root of encounter-frequency points (pitch and roll forms)"),
    "end_x": F("numbers", length=2, minimum=0.0, help="x = ωe √(L/g) of the end values added below and above the "
                                                     "points (default: the first and last points are the end values)"),
    "end_values": F("numbers", length=2, help="end values at end_x (default: SKP Table 6.1)"),
}
OUTPUT = {
    "plots": F("bool", default=True, help="write PNG figures"),
    "netcdf": F("bool", default=True, help="write netCDF tables"),
}
ANALYSIS = {
    "schema_version": F("integer", default=1, minimum=1, maximum=1),
    "title": F("string", default="seakeep analysis"),
    "vessel": F("table", required=True, schema=VESSEL),
    "loading": F("table", required=True, schema=LOADING),
    "damping": F("any", help="[[damping]] tables: model = name, then the model's parameters"),
    "motions": F("table", schema=MOTIONS),
    "response": F("any", help="[[response]] tables: kind = name, label, then the response's parameters"),
    "sea_state": F("tables", schema=SEA_STATE),
    "statistics": F("table", schema=STATISTICS),
    "criteria": F("table", schema=CRITERIA),
    "operability": F("table", schema=OPERABILITY),
    "polar": F("table", schema=POLAR, help="polar diagrams (docs/decision.md)"),
    "longterm": F("table", schema=LONGTERM, help="long-term extremes over a scatter diagram (docs/longterm.md)"),
    "skpfit": F("tables", schema=SKPFIT, help="[[skpfit]] tables: SKP curve fits of measured points as responses"),
    "output": F("table", schema=OUTPUT),
    "checks": F("table", schema=CHECKS, help="physical consistency checks of [loading] against the database"),
}
