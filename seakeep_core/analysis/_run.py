"""Execute a validated analysis: motions → responses → statistics → criteria, writing results."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from pathlib import Path

import attrs
import numpy as np

from .._columns import report_units
from .._outdir import default_output_dir, output_directory, relative_path
from ..conventions import ms_to_knots
from ..errors import ForwardSpeedWarning
from ._output import write_motions_netcdf, write_rao_table, write_statistics_table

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


def run_analysis(analysis, out_dir=None, *, progress: Progress | None = None,
                 overwrite: bool = False) -> AnalysisResult:
    """Run ``analysis`` and write its results into ``out_dir`` (atomically).

    Parameters
    ----------
    analysis : Analysis
        From :func:`load_analysis`.
    out_dir : path-like, optional
        Output folder; default :func:`default_output_dir` of the analysis file (``<name>-results``
        beside it). Replaced only when the run succeeds, and only if seakeep wrote it (it holds the
        marker file ``.seakeep-output``) or ``overwrite`` is true.
    progress : callable, optional
        ``progress(step, done, total)`` called as work advances.
    overwrite : bool, optional
        Replace ``out_dir`` even if it holds files seakeep did not write.

    Raises
    ------
    InputError
        ``out_dir`` is a file or a folder seakeep did not write (before anything is computed).
    """
    progress = progress or _noop
    result = AnalysisResult()
    out_dir = Path(out_dir) if out_dir is not None else default_output_dir(analysis.file)
    command = f"seakeep run {relative_path(analysis.file, out_dir.resolve().parent)}"
    with output_directory(out_dir, overwrite=overwrite, command=command) as tmp:
        steps = _steps(analysis)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            for n, (label, step) in enumerate(steps[:-1]):
                progress(label, n, len(steps))
                step(analysis, result, tmp)
        _sort_warnings(caught, result, analysis.file.parent)
        progress(steps[-1][0], len(steps) - 1, len(steps))
        steps[-1][1](analysis, result, tmp)  # the summary, with the notes
        progress("done", len(steps), len(steps))
        result.files = sorted(p.name for p in tmp.iterdir())
    return result


def _sort_warnings(caught, result, folder: Path) -> None:
    """The chosen forward-speed approximation goes into summary.md as a note (file paths relative to the
    analysis file, so that runs stay byte-identical); every other warning is warned again."""
    for w in caught:
        if issubclass(w.category, ForwardSpeedWarning):
            text = str(w.message)
            for token in text.split():
                path = token.rstrip(":,;")
                if Path(path).is_absolute() and Path(path).exists():
                    text = text.replace(path, relative_path(path, folder))
            result.notes.append(text)
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)


def _steps(analysis):
    steps = [("motions", _motions), ("motion tables and plots", _motion_outputs)]
    if analysis.responses:
        steps.append(("responses", _responses))
    if analysis.responses and analysis.sea_states:
        steps.append(("short-term statistics", _statistics))
    if analysis.criteria is not None:
        from ._criteria import criteria_steps

        steps.extend(criteria_steps(analysis))
    if analysis.longterm is not None:
        from ._longterm import longterm_step

        steps.append(("long-term extremes", longterm_step))
    if analysis.polar is not None:
        from ..decision._analysis import polar_step

        steps.append(("polar diagrams", polar_step))
    steps.append(("summary", _summary))
    return steps


def _motions(analysis, result, out):
    from ..motions import solve_motions

    sea = analysis.sea_states.get(analysis.linearise_in) if analysis.linearise_in else None
    result.motions = solve_motions(analysis.hydrodb, analysis.loading, damping=analysis.damping,
                                   speeds=analysis.speeds, headings=analysis.headings, omegas=analysis.omegas,
                                   sea_state=sea, roll_amplitude=analysis.roll_amplitude,
                                   speed_method=analysis.speed_method, checks=analysis.checks,
                                   refine=analysis.refine, **analysis.restraints)


def _motion_outputs(analysis, result, out):
    write_rao_table(out / "raos.csv", result.motions)
    if analysis.output["netcdf"]:
        write_motions_netcdf(out / "motions.nc", result.motions)
    if analysis.output["plots"]:
        from ..plotting import plot_rao_speeds

        speeds = ms_to_knots(result.motions.speed)
        plot_rao_speeds(result.motions, {s: out / f"rao_{u:.0f}kn.png" for s, u in enumerate(speeds)},
                        dofs=("heave", "roll", "pitch"),
                        titles={s: f"{analysis.vessel_name}: motion RAOs at {u:.1f} kn" for s, u in enumerate(speeds)})


def _responses(analysis, result, out):
    for r in analysis.responses:
        result.transfers[r.key] = r.transfer(result.motions)


def _statistics(analysis, result, out):
    from ..statistics import short_term

    for sea_name, sea in analysis.sea_states.items():
        for key, transfer in result.transfers.items():
            result.statistics[(sea_name, key)] = short_term(transfer, sea, ship_heading=analysis.ship_headings,
                                                            speed=analysis.speeds, duration=analysis.duration,
                                                            energy_tolerance=1.0 - analysis.response_coverage)
    write_statistics_table(out / "statistics.csv", result.statistics, {r.key: r.units for r in analysis.responses},
                           analysis.ship_headings, analysis.speeds)
    if analysis.output["plots"]:
        from ._plots import plot_statistics_polar

        for sea_name in analysis.sea_states:
            plot_statistics_polar(analysis, result, sea_name, out / f"polar_{_slug(sea_name)}.png")


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in text).strip("_") or "sea_state"


def _summary(analysis, result, out):
    m = result.motions
    gmt, gml = m.info["gmt_gml"]
    source = analysis.hydrodb.attr("source_file")
    if source:
        source = relative_path(source, analysis.file.parent)
    lines = [f"# {analysis.title}", "", f"vessel: {analysis.vessel_name}",
             f"hydro database: {source} "
             f"(engine {analysis.hydrodb.attr('source_engine')})",
             f"loading condition: {analysis.loading.name}",
             f"  mass = {analysis.loading.ship_mass(analysis.hydrodb.rho):.6g} kg, GMT = {gmt:.4g} m, "
             f"GML = {gml:.4g} m",
             "  natural periods: " + ", ".join(f"{k} {v:.3g} s" for k, v in m.natural_periods.items()),
             f"damping models: {', '.join(m.info.get('damping_models', [])) or 'radiation only'}"]
    if analysis.restraints.get("restrained"):
        lines.append(f"  restrained (held) degrees of freedom: {', '.join(analysis.restraints['restrained'])}")
    for key in ("external_stiffness", "external_damping"):
        if key in analysis.restraints:
            lines.append(f"  {key.replace('_', ' ')} (6×6, SI) about "
                         f"{analysis.restraints.get('external_point', 'the database reference point')}")
    if analysis.skpfits:
        lines.append("  SKP curve fits (amplitudes only): " + ", ".join(
            f"{f.label} ({f.form}, {len(f.fits)} fits, worst goodness of fit "
            f"{max(x.goodness_of_fit for x in f.fits):.3g})" for f in analysis.skpfits))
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
        scale, shown = report_units(units)
        sig = np.asarray(stats.significant, float) * scale
        lines.append(f"  {sea_name} / {key}: {np.nanmin(sig):.3g} to {np.nanmax(sig):.3g} {shown}")
    for line in result.criteria.get("summary", []):
        lines.append(line)
    if result.notes:
        lines += ["", f"notes on the method ([motions] speed_method = {analysis.speed_method!r}):"]
        lines += [f"  - {note}" for note in dict.fromkeys(result.notes)]
    lines += ["", "files: " + ", ".join([*sorted(p.name for p in out.iterdir()), "summary.md"])]
    (out / "summary.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
