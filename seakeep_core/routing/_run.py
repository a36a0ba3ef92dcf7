"""``seakeep route``: motions at the speed set, the optimised route, its re-check, tables, figures and summary."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._outdir import output_directory, relative_path
from ..analysis._output import write_csv
from ..conventions import NAUTICAL_MILE
from ._optimise import IMO_GOVERNING


def solve_route(rf, *, progress=None):
    """Solve the motions at the route file's speeds and optimise the route; returns (result, land mask)."""
    from ..decision import ImoGuidance
    from ..motions import solve_motions
    from . import LandMask
    from ._optimise import optimise

    report = progress or (lambda *a: None)
    a = rf.analysis
    report("motions", 0, 1)
    sea = a.sea_states.get(a.linearise_in) if a.linearise_in else None
    motions = solve_motions(a.hydrodb, a.loading, damping=a.damping, speeds=np.sort(rf.speeds), headings=a.headings,
                            omegas=a.omegas, sea_state=sea, roll_amplitude=a.roll_amplitude,
                            speed_method=a.speed_method, checks=a.checks, refine=a.refine)
    transfers = [r.transfer(motions) for r in a.responses]
    report("motions", 1, 1)
    imo = None
    if rf.imo is not None:
        if rf.imo["roll_period_s"] is not None:
            imo = ImoGuidance(ship_length=rf.imo["ship_length_m"], roll_period=rf.imo["roll_period_s"])
        else:
            imo = ImoGuidance.from_motions(motions, rf.imo["ship_length_m"])
    g = rf.graph
    land = LandMask(polygons=()) if g["land"] else False
    result = optimise(rf.start, rf.end, rf.departure, rf.forecast, transfers, a.criteria, speeds=rf.speeds,
                      corridor_width_nm=g["corridor_width_nm"], spacing_nm=g["spacing_nm"], stencil=g["stencil"],
                      max_wait=rf.max_wait, wait_step=rf.wait_step if rf.max_wait > 0 else None,
                      safety_margin=rf.safety_margin, imo=imo, land=land, exclusions=g["exclusions"],
                      max_site_distance_nm=rf.max_site_distance / NAUTICAL_MILE, progress=report)
    result.attrs["route"] = rf.name
    return result, (land or None)


def run_route(rf, out_dir, *, progress=None, overwrite: bool = False) -> list[str]:
    """Run a checked route file (:func:`load_route`) and write its results into ``out_dir``.

    Returns the names of the files written. The folder follows the rules of ``seakeep run`` (written atomically,
    replacing only a folder seakeep wrote unless ``overwrite``); nothing is written when the route fails.
    """
    from ._plots import plot_route_map, plot_utilisation_along_route

    result, land = solve_route(rf, progress=progress)
    out_dir = Path(out_dir)
    command = f"seakeep route {relative_path(rf.file, out_dir.resolve().parent)}"
    with output_directory(out_dir, overwrite=overwrite, command=command) as tmp:
        write_route_csv(result, tmp / "route.csv")
        result.to_netcdf(tmp / "route.nc", engine="h5netcdf")
        plot_route_map(result, rf.forecast, tmp / "route_map.png", land=land, panels=rf.output["map_panels"],
                       tick_hours=rf.output["tick_hours"])
        plot_utilisation_along_route(result, tmp / "route_utilisation.png")
        write_summary(result, tmp, rf.title)
        files = sorted(p.name for p in tmp.iterdir())
    return files


def write_route_csv(result, path) -> Path:
    """One row per leg, unit-named columns (docs/routing.md)."""
    recheck = "recheck_utilisation" in result
    header = ["leg", "depart_utc", "arrive_utc", "wait_h", "lat_start_deg", "lon_start_deg", "lat_end_deg",
              "lon_end_deg", "distance_nm", "course_deg", "speed_kn", "utilisation", "governing_criterion", "hs_m",
              "tp_s", "wave_from_deg"]
    if recheck:
        header += ["recheck_utilisation", "recheck_faster_utilisation", "recheck_ok"]
    rows = []
    columns = {name: result[name].values for name in result.data_vars if "leg" in result[name].dims}
    for k in range(result.sizes["leg"]):
        v = lambda name, k=k: columns[name][k]  # noqa: E731
        row = [k, np.datetime_as_string(v("depart"), unit="m"), np.datetime_as_string(v("arrive"), unit="m"),
               float(v("wait_h")), float(v("lat_start")), float(v("lon_start")), float(v("lat_end")),
               float(v("lon_end")), float(v("distance_nm")), float(v("course_deg")), float(v("speed_kn")),
               float(v("utilisation")), str(v("governing")), float(v("hs")), float(v("tp")), float(v("wave_dir_deg"))]
        if recheck:
            row += [float(v("recheck_utilisation")), float(v("recheck_faster_utilisation")), bool(v("recheck_ok"))]
        rows.append(row)
    return write_csv(Path(path), header, rows)


def write_summary(result, out: Path, title: str) -> Path:
    """summary.md: the route, the comparison with the great circle, the re-check table."""
    a = result.attrs
    speeds = result["speed_kn"].values
    lines = [f"# {title}", "",
             f"route {a.get('route', '')}: departure {a['departure']} UTC, arrival {a['arrival']} UTC",
             "", "| | optimised route | great circle (service speed, no reduction) |", "|---|---|---|",
             f"| duration [h] | {a['duration_h']:.1f} | {a['gc_duration_h']:.1f} |",
             f"| distance [nm] | {a['distance_nm']:.0f} | {a['gc_distance_nm']:.0f} |",
             f"| max utilisation [-] | {a['max_utilisation']:.3f} | {a['gc_max_utilisation']:.3f} |",
             f"| legs over the limit {a['utilisation_limit']:g} | 0 of {result.sizes['leg']} | "
             f"{a['gc_legs_violated']} of {a['gc_legs']} |",
             f"| legs crossing land | 0 | {a['gc_legs_on_land']} of {a['gc_legs']} |",
             "", f"speed set [kn]: {a['speeds_kn']}; speeds sailed {speeds.min():.1f}–{speeds.max():.1f} kn; "
             f"total wait {a['total_wait_h']:.1f} h; criteria: {a['criteria']}",
             f"graph: {a['graph_nodes']} nodes, {a['graph_edges']} edges; {a['nodes_expanded']} nodes expanded; "
             f"edge model on the {a.get('edge_model', 'partitions')}"]
    if a.get("imo_limited_legs", 0):
        lines.append(f"IMO MSC.1/Circ.1228 zones close the faster speeds on {a['imo_limited_legs']} of "
                     f"{result.sizes['leg']} legs (governing '{IMO_GOVERNING}')")
    if not a.get("gc_within_forecast", 1):
        lines.append("note: the great circle at service speed runs beyond the forecast; those legs are not evaluated")
    if "recheck_ok" in result:
        ok = result["recheck_ok"].values
        lines += ["", f"## Re-check (direct kernel path on the {a.get('edge_model', 'partitions')}, tolerance "
                  f"{100 * a['recheck_tolerance']:.2g} %)", "",
                  f"{int(ok.sum())} of {ok.size} legs pass: utilisation ≤ limit at the speed sailed and the next "
                  f"faster speed infeasible.", "",
                  "| leg | depart (UTC) | speed [kn] | utilisation (tables) | utilisation (direct) | "
                  "next faster (direct) | ok |", "|---|---|---|---|---|---|---|"]
        for k in range(ok.size):
            faster = result["recheck_faster_utilisation"].values[k]
            lines.append(f"| {k} | {np.datetime_as_string(result['depart'].values[k], unit='m')} | "
                         f"{speeds[k]:.1f} | {result['utilisation'].values[k]:.3f} | "
                         f"{result['recheck_utilisation'].values[k]:.3f} | "
                         f"{'—' if np.isnan(faster) else f'{faster:.3f}'} | {'yes' if ok[k] else 'NO'} |")
    lines += ["", "files: " + ", ".join([*sorted(p.name for p in out.iterdir()), "summary.md"])]
    path = out / "summary.md"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
