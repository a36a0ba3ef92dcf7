"""The ``[polar]`` table of an analysis file: polar diagrams written by ``seakeep run``.

The table's schema lives in ``seakeep_core/analysis/_schema.py`` (``POLAR``); this module checks it
against the rest of the analysis and runs the step. For each named sea state the run writes
``polar_diagram_<sea state>.png`` (the report figure) and ``polar_diagram_<sea state>.nc`` (the Dataset
of :func:`polar`) when ``[output]`` asks for plots / netCDF. The polar's speeds are the motion speeds
(``[motions] speeds_kn``), its headings every ``heading_step_deg``.
"""

from __future__ import annotations

import numpy as np

from .._suggest import did_you_mean
from ..conventions import knots_to_ms
from ..errors import AnalysisFileError


def check_polar_table(file, table: dict | None, sea_states: dict, criteria) -> dict | None:
    """Check ``[polar]`` against the sea states and criteria of the analysis; fill the sea-state default."""
    if table is None:
        return None
    if criteria is None:
        raise AnalysisFileError(f"{file}: [polar] needs a [criteria] table (the polar shows their utilisation)")
    names = table["sea_states"] if table["sea_states"] is not None else list(sea_states)
    if not names:
        raise AnalysisFileError(f"{file}: [polar] needs at least one [[sea_state]]")
    for name in names:
        if name not in sea_states:
            raise AnalysisFileError(f"{file}: key 'polar.sea_states': got {name!r}; expected the name of a "
                                    f"[[sea_state]]{did_you_mean(name, sea_states)} ({', '.join(sea_states)})")
    step = table["heading_step_deg"]
    if abs(360.0 / step - round(360.0 / step)) > 1e-6:
        raise AnalysisFileError(f"{file}: key 'polar.heading_step_deg': got {step!r}; expected a step dividing 360°")
    if not 0 < table["amber_from"] <= 1:
        raise AnalysisFileError(f"{file}: key 'polar.amber_from': got {table['amber_from']!r}; expected a "
                                "fraction in (0, 1]")
    return {**table, "sea_states": list(names)}


def polar_step(analysis, result, out) -> None:
    """Run step: one polar per named sea state from the run's transfers; PNG and netCDF as [output] asks."""
    from ..statistics import prepare_transfer
    from ._imo import ImoGuidance
    from ._plot import plot_polar
    from ._polar import prepare_polar

    table = analysis.polar
    imo = None
    if table["ship_length"] is not None:
        roll = table["roll_period_s"] or result.motions.natural_periods.get("roll")
        imo = ImoGuidance(ship_length=table["ship_length"], roll_period=roll)
    labels = sorted({c.response for c in analysis.criteria.criteria})
    transfer = prepare_transfer([result.transfers[label].assign_attrs(label=label) for label in labels])
    headings = np.deg2rad(np.arange(0.0, 360.0 - 1e-9, table["heading_step_deg"]))
    prepared = prepare_polar(transfer, analysis.criteria, speeds=analysis.speeds, ship_headings=headings,
                             reference=table["reference"], amber_from=table["amber_from"], imo=imo)
    course = None if table["course_deg"] is None else float(np.deg2rad(table["course_deg"]))
    speed = None if table["speed_kn"] is None else float(knots_to_ms(table["speed_kn"]))
    lines = ["", "polar diagrams (largest and smallest maximum normalised response over headings and speeds):"]
    for name in table["sea_states"]:
        ds = prepared(analysis.sea_states[name], course=course, present_speed=speed)
        slug = "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in name).strip("_") or "sea_state"
        if analysis.output["plots"]:
            title = f"{analysis.vessel_name} in '{name}' (Hs {ds.attrs['hs']:.2f} m): {analysis.criteria.name}"
            plot_polar(ds, out / f"polar_diagram_{slug}.png", title=title)
        if analysis.output["netcdf"]:
            ds.to_netcdf(out / f"polar_diagram_{slug}.nc")
        green = 100.0 * float((ds["status"] == 0).mean())
        low, high = float(ds["utilisation"].min()), float(ds["utilisation"].max())
        lines.append(f"  {name}: utilisation {low:.3g}–{high:.3g}, {green:.0f} % of the cells green")
    result.criteria.setdefault("summary", []).extend(lines)
