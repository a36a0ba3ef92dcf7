"""``seakeep voyage``: motions at the route's speeds, voyage simulation, design values, tables and figures."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._columns import report_units
from .._outdir import output_directory, relative_path
from ..analysis._output import write_csv
from ..conventions import ms_to_knots
from ._design import design_hs, design_responses, route_scatter
from ._plots import plot_route_map, plot_voyage_utilisation
from ._simulate import design_values, simulate


def run_voyage(vf, out_dir, *, progress=None, overwrite: bool = False) -> list[str]:
    """Run a checked voyage file (:func:`load_voyage`) and write its results into ``out_dir``.

    Returns the names of the files written. The folder follows the rules of ``seakeep run``: written atomically,
    replacing only a folder seakeep wrote unless ``overwrite`` (docs/analysis-file.md).
    """
    from ..motions import solve_motions

    report = progress or (lambda *a: None)
    a = vf.analysis
    speeds = np.unique(vf.route.speed)
    report("motions", 0, 1)
    sea = a.sea_states.get(a.linearise_in) if a.linearise_in else None
    motions = solve_motions(a.hydrodb, a.loading, damping=a.damping, speeds=speeds, headings=a.headings,
                            omegas=a.omegas, sea_state=sea, roll_amplitude=a.roll_amplitude,
                            speed_method=a.speed_method, checks=a.checks, refine=a.refine, **a.restraints)
    transfers = [r.transfer(motions) for r in a.responses]
    report("motions", 1, 1)
    result = simulate(vf.route, vf.hindcast, transfers, a.criteria, departures=vf.departures, step=vf.step,
                      progress=report)
    design = design_values(result, vf.success_rate)
    scatter = route_scatter(vf.route, vf.hindcast, vf.departures, step=vf.step, hs_bins=vf.design["hs_bin_m"])
    dhs = design_hs(scatter, return_period_years=vf.design["return_period_years"], exposure=vf.design["exposure"])
    responses = design_responses(transfers, float(dhs["design_hs"]), speed=float(speeds[0]),
                                 factor=vf.design["factor"])
    out_dir = Path(out_dir)
    command = f"seakeep voyage {relative_path(vf.file, out_dir.resolve().parent)}"
    with output_directory(out_dir, overwrite=overwrite, command=command) as tmp:
        _tables(tmp, result, design, scatter, dhs, responses)
        result.to_netcdf(tmp / "voyages.nc", engine="h5netcdf")
        plot_voyage_utilisation(result, tmp / "voyage_utilisation.png", success_rate=vf.success_rate)
        plot_route_map(vf.route, vf.hindcast, tmp / "route_map.png")
        _summary(tmp, vf, result, design, dhs, responses, speeds)
        files = sorted(p.name for p in tmp.iterdir())
    return files


def _source(hindcast) -> str:
    """What the hindcast is, without absolute paths (summaries are reproducible)."""
    if "source" in hindcast.attrs:
        return str(hindcast.attrs["source"])
    return f"{hindcast.attrs.get('source_format', 'spectral')} 2-D spectra"


def _edge(values, units):
    scale, shown = report_units(units)
    if units == "N·m":
        scale, shown = 1e-6, "MN·m"
    return np.asarray(values, dtype=float) * scale, shown


def _tables(out: Path, result, design, scatter, dhs, responses) -> None:
    rows = [(str(np.datetime_as_string(d, unit="m")), float(u), str(g), bool(s), float(h))
            for d, u, g, s, h in zip(result.departure.values, result.max_utilisation.values, result.governing.values,
                                     result.success.values, result.worst_hs.values, strict=True)]
    write_csv(out / "voyages.csv", ["departure_utc", "max_utilisation", "governing_criterion", "success",
                                    "hs_at_maximum_m"], rows)
    rows = []
    for c, crit in enumerate(design.criterion.values):
        units = str(design.statistic_units.values[c])
        value, shown = _edge(design.design_value.values[c], units)
        allow, _ = _edge(design.allowable.values[c], units)
        rows.append((str(crit), str(design.response.values[c]), shown, float(value), float(allow),
                     float(design.design_utilisation.values[c])))
    write_csv(out / "design_values.csv", ["criterion", "response", "units", "design_value", "allowable",
                                          "design_utilisation"], rows)
    rows = []
    for r, name in enumerate(responses.response.values):
        value, shown = _edge(responses.design_value.values[r], str(responses.units.values[r]))
        rows.append((str(name), shown, float(value), float(responses.design_tp.values[r]),
                     float(responses.design_heading_deg.values[r])))
    write_csv(out / "design_responses.csv", ["response", "units", "design_mpe", "design_tp_s",
                                             "design_wave_heading_deg"], rows)
    hours = scatter.hours.sum("sector")
    rows = [(float(h), float(t), float(hours.values[i, j])) for i, h in enumerate(scatter.hs.values)
            for j, t in enumerate(scatter.tz.values) if hours.values[i, j] > 0]
    write_csv(out / "route_scatter.csv", ["hs_m", "tz_s", "hours_per_voyage"], rows)


def _summary(out, vf, result, design, dhs, responses, speeds) -> None:
    route = vf.route
    lines = [f"# {vf.title}", "", f"route: {route.name}, {route.distance / 1852:.0f} nm in {route.n_legs} legs at "
             f"{', '.join(f'{v:.1f}' for v in ms_to_knots(speeds))} kn, {route.duration / 86400:.1f} days",
             f"hindcast: {_source(vf.hindcast)}; partitions used: {result.attrs['partitions']}",
             f"voyages: {result.sizes['departure']} departures from "
             f"{np.datetime_as_string(result.departure.values[0], unit='D')} to "
             f"{np.datetime_as_string(result.departure.values[-1], unit='D')}",
             f"success rate: {100 * float(result.success_rate):.1f} % of voyages keep every criterion "
             f"(maximum normalised response ≤ 1)", "",
             f"design values at a {100 * vf.success_rate:.0f} % success rate (exceeded on "
             f"{100 * (1 - vf.success_rate):.0f} % of voyages):"]
    for c, crit in enumerate(design.criterion.values):
        units = str(design.statistic_units.values[c])
        value, shown = _edge(design.design_value.values[c], units)
        allow, _ = _edge(design.allowable.values[c], units)
        lines.append(f"  {crit}: {float(value):.3g} {shown} (allowable {float(allow):.3g} {shown}, utilisation "
                     f"{float(design.design_utilisation.values[c]):.2f})")
    lines += ["", f"design sea state ({dhs.attrs['rule']}): Hs = {float(dhs.design_hs):.2f} m, "
              f"Tp {responses.attrs['tp_range_s'][0]:.1f}–{responses.attrs['tp_range_s'][1]:.1f} s (0030/ND range)",
              "design responses (3-h most probable maxima, worst Tp and heading):"]
    for r, name in enumerate(responses.response.values):
        value, shown = _edge(responses.design_value.values[r], str(responses.units.values[r]))
        lines.append(f"  {name}: {float(value):.3g} {shown} at Tp {float(responses.design_tp.values[r]):.1f} s, "
                     f"wave heading {float(responses.design_heading_deg.values[r]):.0f}°")
    lines += ["", "files: " + ", ".join([*sorted(p.name for p in out.iterdir()), "summary.md"])]
    (out / "summary.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
