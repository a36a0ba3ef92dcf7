"""Execute a validated analysis: motions → responses → statistics → criteria, writing results."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from pathlib import Path

import attrs
import numpy as np

from ..conventions import STANDARD_GRAVITY, ms_to_knots
from ..errors import ForwardSpeedWarning
from ._output import atomic_directory, write_csv, write_motions_netcdf, write_rao_table

Progress = Callable[[str, int, int], None]


@attrs.define
class AnalysisResult:
    """What a run produced (also written to the output folder)."""

    motions: object = None
    transfers: dict = attrs.field(factory=dict)
    statistics: dict = attrs.field(factory=dict)
    criteria: dict = attrs.field(factory=dict)
    files: list = attrs.field(factory=list)
    #: notes on the method for summary.md (forward-speed approximations the analysis file chose)
    notes: list = attrs.field(factory=list)


def _noop(step: str, done: int, total: int) -> None:
    return None


def run_analysis(analysis, out_dir, *, progress: Progress | None = None) -> AnalysisResult:
    """Run ``analysis`` and write its results into ``out_dir`` (atomically).

    Parameters
    ----------
    analysis : Analysis
        From :func:`load_analysis`.
    out_dir : path-like
        Output folder; replaced only when the run succeeds.
    progress : callable, optional
        ``progress(step, done, total)`` called as work advances.
    """
    progress = progress or _noop
    result = AnalysisResult()
    with atomic_directory(Path(out_dir)) as tmp:
        steps = _steps(analysis)
        for n, (label, step) in enumerate(steps):
            progress(label, n, len(steps))
            step(analysis, result, tmp)
        progress("done", len(steps), len(steps))
        result.files = sorted(p.name for p in tmp.iterdir())
    return result


def _steps(analysis):
    steps = [("motions", _motions), ("motion tables and plots", _motion_outputs)]
    if analysis.responses:
        steps.append(("responses", _responses))
    if analysis.responses and analysis.sea_states:
        steps.append(("short-term statistics", _statistics))
    if analysis.criteria is not None:
        from ._criteria import criteria_steps

        steps.extend(criteria_steps(analysis))
    steps.append(("summary", _summary))
    return steps


def _motions(analysis, result, out):
    from ..motions import solve_motions

    sea = analysis.sea_states.get(analysis.linearise_in) if analysis.linearise_in else None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result.motions = solve_motions(analysis.hydrodb, analysis.loading, damping=analysis.damping,
                                       speeds=analysis.speeds, headings=analysis.headings, omegas=analysis.omegas,
                                       sea_state=sea, roll_amplitude=analysis.roll_amplitude,
                                       speed_method=analysis.speed_method)
    for w in caught:  # the chosen forward-speed method is reported in summary.md; anything else is warned
        if issubclass(w.category, ForwardSpeedWarning):
            result.notes.append(str(w.message))
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)


def _motion_outputs(analysis, result, out):
    write_rao_table(out / "raos.csv", result.motions)
    if analysis.output["netcdf"]:
        write_motions_netcdf(out / "motions.nc", result.motions)
    if analysis.output["plots"]:
        from ..plotting import plot_rao

        for s, u in enumerate(result.motions.speed):
            plot_rao(result.motions, out / f"rao_{ms_to_knots(u):.0f}kn.png", dofs=("heave", "roll", "pitch"),
                     speed_index=s, title=f"{analysis.vessel_name}: motion RAOs at {ms_to_knots(u):.1f} kn")


def _responses(analysis, result, out):
    for r in analysis.responses:
        result.transfers[r.key] = r.transfer(result.motions)


def _statistics(analysis, result, out):
    from ..statistics import short_term

    rows = []
    for sea_name, sea in analysis.sea_states.items():
        for key, transfer in result.transfers.items():
            response = next(r for r in analysis.responses if r.key == key)
            stats = short_term(transfer, sea, ship_heading=analysis.ship_headings, speed=analysis.speeds,
                               duration=analysis.duration)
            result.statistics[(sea_name, key)] = stats
            rms = np.asarray(stats.rms, float).reshape(analysis.ship_headings.size, analysis.speeds.size)
            mpe = np.asarray(stats.mpe, float).reshape(rms.shape)
            tz = np.asarray(stats.tz, float).reshape(rms.shape)
            for j, psi in enumerate(analysis.ship_headings):
                for s, u in enumerate(analysis.speeds):
                    rows.append((sea_name, key, response.units, float(np.rad2deg(psi)), float(ms_to_knots(u)),
                                 float(rms[j, s]), float(2 * rms[j, s]), float(tz[j, s]), float(mpe[j, s])))
    write_csv(out / "statistics.csv", ["sea_state", "response", "units", "ship_heading_deg", "speed_kn", "rms",
                                       "significant", "tz_s", "mpe"], rows)
    if analysis.output["plots"]:
        from ._plots import plot_statistics_polar

        for sea_name in analysis.sea_states:
            plot_statistics_polar(analysis, result, sea_name, out / f"polar_{_slug(sea_name)}.png")


def _report_units(units: str) -> tuple[float, str]:
    """Scale and name for reports: rad → deg, m/s² → g; other SI units unchanged."""
    if units == "rad":
        return 180.0 / np.pi, "deg"
    if units in ("m/s²", "m/s**2", "m/s2"):
        return 1.0 / STANDARD_GRAVITY, "g"
    return 1.0, units


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in text).strip("_") or "sea_state"


def _summary(analysis, result, out):
    m = result.motions
    gmt, gml = m.info["gmt_gml"]
    lines = [f"# {analysis.title}", "", f"vessel: {analysis.vessel_name}",
             f"hydro database: {analysis.hydrodb.attr('source_file')} "
             f"(engine {analysis.hydrodb.attr('source_engine')})",
             f"loading condition: {analysis.loading.name}",
             f"  mass = {analysis.loading.ship_mass(analysis.hydrodb.rho):.6g} kg, GMT = {gmt:.4g} m, "
             f"GML = {gml:.4g} m",
             "  natural periods: " + ", ".join(f"{k} {v:.3g} s" for k, v in m.natural_periods.items()),
             f"damping models: {', '.join(m.info.get('damping_models', [])) or 'radiation only'}"]
    if "roll_std" in m.info:
        lines.append(f"  roll damping linearised in sea state {m.info['sea_state']} "
                     f"({m.info['iterations']} iterations)")
    lines += ["", f"speeds [kn]: {', '.join(f'{v:.1f}' for v in ms_to_knots(analysis.speeds))}",
              f"responses: {', '.join(result.transfers) or 'none'}",
              f"sea states: {', '.join(analysis.sea_states) or 'none'}", ""]
    if result.statistics:
        lines.append("significant amplitudes (2√m0), smallest and largest over ship headings and speeds:")
    for (sea_name, key), stats in result.statistics.items():
        units = next(r.units for r in analysis.responses if r.key == key)
        scale, shown = _report_units(units)
        sig = np.asarray(stats.significant, float) * scale
        lines.append(f"  {sea_name} / {key}: {np.nanmin(sig):.3g} to {np.nanmax(sig):.3g} {shown}")
    for line in result.criteria.get("summary", []):
        lines.append(line)
    if result.notes:
        lines += ["", f"notes on the method ([motions] speed_method = {analysis.speed_method!r}):"]
        lines += [f"  - {note}" for note in dict.fromkeys(result.notes)]
    lines += ["", "files: " + ", ".join([*sorted(p.name for p in out.iterdir()), "summary.md"])]
    (out / "summary.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
