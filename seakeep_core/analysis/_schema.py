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
    "output": F("table", schema=OUTPUT),
}
