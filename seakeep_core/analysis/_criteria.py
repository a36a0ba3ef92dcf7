"""Criteria steps of a run: criteria in the design sea states, limiting Hs and operability."""

from __future__ import annotations

import numpy as np

from .._columns import column, report_units
from .._outdir import relative_path
from ..conventions import STANDARD_GRAVITY, ms_to_knots
from ._output import write_csv


def criteria_steps(analysis):
    """The (label, step) pairs a run adds when the analysis has ``[criteria]``."""
    steps = []
    if analysis.sea_states:
        steps.append(("criteria in sea states", _criteria_in_sea_states))
    steps.append(("limiting wave heights", _limiting_hs))
    if analysis.operability and (analysis.operability["scatter"] or analysis.operability["scatter_file"]):
        steps.append(("operability", _operability))
    return steps


def _transfer_for(result, criterion):
    return result.transfers[criterion.response]


def _criteria_in_sea_states(analysis, result, out):
    from ..statistics import response_moments

    pack = analysis.criteria
    rows = []
    worst = {}
    for sea_name, sea in analysis.sea_states.items():
        for crit in pack.criteria:
            m = response_moments(_transfer_for(result, crit), sea, ship_heading=analysis.ship_headings,
                                 speed=analysis.speeds, orders=crit.required_orders,
                                 energy_tolerance=1.0 - analysis.response_coverage)
            moments = {int(n): m.sel(order=n).transpose("ship_heading", "speed").values for n in crit.required_orders}
            stat = np.asarray(crit.statistic(moments), float)
            util = np.asarray(crit.utilisation(moments), float)
            worst[(sea_name, crit.key)] = float(np.max(util))
            scale, units = _criterion_units(crit)
            for j, psi in enumerate(analysis.ship_headings):
                for s, u in enumerate(analysis.speeds):
                    rows.append((sea_name, crit.key, crit.response, float(np.rad2deg(psi)), float(ms_to_knots(u)),
                                 float(stat[j, s]) * scale, crit.allowable * crit.safety_margin * scale, units,
                                 float(util[j, s]), "yes" if util[j, s] <= 1.0 else "no"))
    write_csv(out / "criteria.csv", ["sea_state", "criterion", "response", "ship_heading_deg", "speed_kn",
                                     "statistic", "allowable", "units", "utilisation", "satisfied"], rows)
    summary = result.criteria.setdefault("summary", [])
    summary.append("")
    summary.append("criteria in the sea states (largest utilisation over ship headings and speeds, <= 1 is met):")
    summary.extend(f"  {sea} / {key}: {u:.3g}" for (sea, key), u in worst.items())


def _criterion_units(crit) -> tuple[float, str]:
    """Scale from SI and the unit of a criterion's statistic in tables: the unit its allowable is written in."""
    from ..criteria._units import parse_units

    if crit.units:
        return 1.0 / parse_units(crit.units, where=f"criterion {crit.key!r}")[1], str(crit.units)
    return 1.0, "SI"


def _limiting_hs(analysis, result, out):
    from ..criteria import (
        SKP_PERIODS,
        limiting_hs,
        plot_limiting_hs,
        plot_limiting_hs_headings,
        unit_hs_moments,
        write_table,
    )

    pack = analysis.criteria
    op = analysis.operability or {}
    period_kind = op.get("period_kind") or "tz"
    periods = np.asarray(op.get("periods_s") or SKP_PERIODS, float)
    labels = sorted({c.response for c in pack.criteria})
    transfers = [result.transfers[label] for label in labels]
    coverage = op.get("spectrum_coverage") or 0.99
    moments = unit_hs_moments(transfers, periods, spectrum=op.get("spectrum") or "issc", period_kind=period_kind,
                              ship_heading=analysis.ship_headings, speed=analysis.speeds, wave_direction=0.0,
                              energy_tolerance=1.0 - coverage)
    _write_rms_per_unit_hs(out / "rms_per_unit_hs.csv", moments, period_kind)
    tp_ratio = _tp_ratio(op.get("spectrum") or "issc", period_kind)
    limiting = limiting_hs(pack, moments, period_kind=period_kind, steepness_tp_ratio=tp_ratio)
    sea = result.motions.info.get("sea_state")
    limiting.attrs["limiting_hs_method"] = ("linear shortcut (RAOs linearised once" +
                                            (f", in sea state {sea})" if sea else ")"))
    skp = {r.key for r in analysis.skpfits} & set(labels)
    if any(m.amplitude_dependent for m in analysis.damping) and skp:
        why = f"SKP-fitted responses ({', '.join(sorted(skp))}): measured amplitudes, no RAO to re-linearise"
        limiting.attrs["limiting_hs_method"] += f"; the self-consistent limit does not take {why}"
    elif any(m.amplitude_dependent for m in analysis.damping):  # the RAO depends on Hs: solve for it
        from ..criteria import limiting_hs_consistent

        write_table(limiting, out / "limiting_hs_linear_shortcut.csv")
        result.criteria["limiting_hs_linear_shortcut"] = limiting
        limiting = limiting_hs_consistent(pack, analysis.responses, analysis.hydrodb, analysis.loading,
                                          damping=analysis.damping, periods=periods,
                                          spectrum=op.get("spectrum") or "issc", period_kind=period_kind,
                                          ship_headings=analysis.ship_headings, speeds=analysis.speeds,
                                          omegas=analysis.omegas, speed_method=analysis.speed_method,
                                          steepness_tp_ratio=tp_ratio, refine=analysis.refine,
                                          energy_tolerance=1.0 - coverage, **analysis.restraints)
    result.criteria["limiting_hs"] = limiting
    write_table(limiting, out / "limiting_hs.csv")
    if analysis.output["netcdf"]:
        write_table(limiting, out / "limiting_hs.nc")
    scatter = _scatter(analysis)
    if analysis.output["plots"]:
        ratio = _period_ratio(scatter, period_kind, op.get("spectrum") or "issc")
        plot_limiting_hs_headings(limiting, out / "limiting_hs_headings.png", scatter=scatter, period_ratio=ratio,
                                  title=f"{analysis.vessel_name}: limiting Hs ({pack.name}, governing criterion), "
                                        "long-crested ISSC seas")
        plot_limiting_hs(limiting, out / "limiting_hs_head_seas.png", scatter=scatter, period_ratio=ratio,
                         labels=_labels(pack), by="speed", ship_heading=np.pi,
                         title=f"{analysis.vessel_name}: limiting Hs per criterion, head seas")
    governing = limiting["governing"].values.ravel()
    names, counts = np.unique(governing.astype(str), return_counts=True)
    summary = result.criteria.setdefault("summary", [])
    summary.append("")
    summary.append(f"limiting Hs ({pack.name}, {period_kind.upper()} {periods.min():g}-{periods.max():g} s, "
                   f"{limiting.attrs['limiting_hs_method']}): "
                   f"min {float(np.min(limiting['limiting_hs'])):.3g} m; governing criterion share: "
                   + ", ".join(f"{n} {c / governing.size:.0%}" for n, c in zip(names, counts, strict=True)))


def _labels(pack) -> dict[str, str]:
    """Readable criterion names for figures: the criterion id in words and its limit in report units."""
    from ..criteria import criterion_label

    labels = {}
    for c in pack.criteria:
        scale = {"g": 1 / STANDARD_GRAVITY, "deg": 180 / np.pi}.get(c.units or "", 1.0)
        unit = "" if c.units in (None, "-") else f" {c.units}"
        statistic = {"Rms": "RMS ", "Mpe": "MPE ", "Significant": "sig. "}.get(type(c).__name__, "" if unit else "P ")
        labels[c.key] = f"{criterion_label(c.key)} ({statistic}≤ {c.allowable * c.safety_margin * scale:.3g}{unit})"
    return labels


def _period_ratio(scatter, period_kind: str, spectrum_name: str) -> float | None:
    """Scatter period / limiting-Hs period when their kinds differ (from the spectrum family)."""
    if scatter is None or scatter.period_kind == period_kind:
        return None
    return _tp_ratio(spectrum_name, period_kind) / _tp_ratio(spectrum_name, scatter.period_kind)


def _write_rms_per_unit_hs(path, moments, period_kind: str) -> None:
    """SKP's table g(T; V, μ): RMS response per unit Hs against the spectral period.

    One row per (period, ship heading, speed), a column ``<label>_rms_per_unit_hs_<u>_per_m`` per response
    (u the report unit of the response: deg for rad, g for m/s², …).
    """
    rms = np.sqrt(moments.sel(order=0)).transpose("period", "ship_heading", "speed", "response")
    units = dict(zip(moments["response"].values.tolist(), moments["units"].values.tolist(), strict=True)) \
        if "units" in moments.coords else {}
    grid = np.meshgrid(rms["period"].values, np.rad2deg(rms["ship_heading"].values),
                       ms_to_knots(rms["speed"].values), indexing="ij")
    header = [f"{period_kind}_s", "ship_heading_deg", "speed_kn"]
    columns = [g.ravel() for g in grid]
    values = rms.values.reshape(-1, rms.sizes["response"])
    for r, label in enumerate(rms["response"].values.tolist()):
        scale, unit = report_units(units.get(label))
        header.append(column(f"{label}_rms_per_unit_hs", f"{unit}/m" if unit else "1/m"))
        columns.append(scale * values[:, r])
    write_csv(path, header, zip(*(np.asarray(c, float).tolist() for c in columns), strict=True))


def _tp_ratio(spectrum_name: str, period_kind: str) -> float:
    """Tp / T of the spectrum family used for limiting Hs (for the steepness limit on a Tz or T1 grid)."""
    from ..factories import spectrum

    if period_kind == "tp":
        return 1.0
    s = spectrum(spectrum_name, hs=1.0, **{period_kind: 10.0})
    return float(s.tp) / 10.0


def _scatter(analysis):
    from ..criteria import ScatterDiagram

    op = analysis.operability or {}
    if op.get("scatter"):
        return ScatterDiagram.builtin(op["scatter"])
    if op.get("scatter_file"):  # named by its path relative to the analysis file (no absolute path in outputs)
        return ScatterDiagram.from_csv(op["scatter_file"], name=relative_path(op["scatter_file"], analysis.file.parent))
    return None


def _operability(analysis, result, out):
    from ..criteria import (
        operability,
        plot_operability_per_criterion,
        plot_operability_polar,
        plot_operability_vs_heading,
        write_table,
    )

    scatter = _scatter(analysis)
    op = operability(result.criteria["limiting_hs"], scatter, method=analysis.operability["method"])
    result.criteria["operability"] = op
    write_table(op, out / "operability.csv")
    if analysis.output["netcdf"]:
        write_table(op, out / "operability.nc")
    if analysis.output["plots"]:
        plot_operability_vs_heading(op, out / "operability_vs_heading.png",
                                    title=f"{analysis.vessel_name}: operability, all criteria ({scatter.name})")
        plot_operability_polar(op, out / "operability_polar.png",
                               title=f"{analysis.vessel_name}: operability [%], all criteria, {scatter.name}\n"
                                     "ship heading [deg] (180 = head seas) × speed")
        plot_operability_per_criterion(op, out / "operability_per_criterion.png", ship_heading=np.pi,
                                       speed=float(analysis.speeds[0]), labels=_labels(analysis.criteria),
                                       title=f"{analysis.vessel_name}: operability per criterion, head seas, "
                                             f"{ms_to_knots(analysis.speeds[0]):.0f} kn")
    all_ = op["operability"].sel(criterion="all")
    summary = result.criteria.setdefault("summary", [])
    summary.append("")
    summary.append(f"operability in {scatter.name} (all criteria, {analysis.operability['method']}):")
    for s, u in enumerate(analysis.speeds):
        values = np.asarray(all_.isel(speed=s).values, float).ravel()
        summary.append(f"  {ms_to_knots(u):.1f} kn: {values.min():.1f} % (worst heading) to {values.max():.1f} % "
                       "(best heading)")
