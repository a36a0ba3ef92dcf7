"""The ``[longterm]`` step of a run: n-year extremes of responses over a scatter diagram (docs/longterm.md).

Unit-Hs moments are computed at the scatter diagram's period-class centres (its period kind, the table's
``spectrum``, long-crested, waves along 0 as for limiting Hs) and integrated by
:func:`seakeep_core.long_term`. The wave variance outside the RAO frequencies is checked once for the
whole diagram, weighted by probability × Hs² (short, low waves of little probability do not count as
much as the sea states that make the extremes), against ``spectrum_coverage``.
"""

from __future__ import annotations

import warnings

import numpy as np

from .._columns import column
from .._outdir import relative_path
from .._suggest import did_you_mean
from ..conventions import ms_to_knots
from ..errors import AnalysisFileError, SeakeepError, SeakeepWarning
from ._output import write_csv
from ._plots import figure_units


def check_longterm_table(checker, table: dict | None, responses, ship_headings: np.ndarray, speeds: np.ndarray,
                         operability: dict | None):
    """Validate ``[longterm]`` against the responses, ship headings and speeds; returns the table or None."""
    if table is None:
        return None
    from ..criteria import ScatterDiagram

    amplitude = {r.key: r for r in responses if r.statistic == "amplitude"}
    labels = table["responses"] or list(amplitude)
    if not labels:
        raise AnalysisFileError(f"{checker.file}: [longterm] needs at least one amplitude response "
                                "([[response]] or [[skpfit]])")
    for i, label in enumerate(labels):
        if label not in amplitude:
            others = [r.key for r in responses if r.key not in amplitude]
            why = " (an event probability, not an amplitude)" if label in others else ""
            raise checker.fail(f"longterm.responses[{i}]", label, f"the label of an amplitude response{why}"
                               f"{did_you_mean(label, amplitude)}; defined: {', '.join(amplitude) or 'none'}")
    if len(set(labels)) != len(labels):
        raise checker.fail("longterm.responses", labels, "distinct labels")
    years = np.asarray(table["years"], float)
    if np.any(years <= 0):
        raise checker.fail("longterm.years", table["years"], "exposures in years, each > 0")
    for key, n, what in (("heading_weights", ship_headings.size, "[statistics] ship_heading_deg"),
                         ("speed_weights", speeds.size, "[motions] speeds")):
        w = table[key]
        if w is not None and (len(w) != n or not sum(w) > 0):
            raise checker.fail(f"longterm.{key}", w, f"{n} weights >= 0 (one per {what}) with a positive sum")
    if table["scatter"] is not None and table["scatter_file"] is not None:
        raise AnalysisFileError(f"{checker.file}: [longterm] give either 'scatter' or 'scatter_file', not both")
    op = operability or {}
    if table["scatter"] is None and table["scatter_file"] is None:
        table = {**table, "scatter": op.get("scatter"), "scatter_file": op.get("scatter_file")}
    try:
        if table["scatter"] is not None:
            scatter = ScatterDiagram.builtin(table["scatter"])
        elif table["scatter_file"] is not None:
            scatter = ScatterDiagram.from_csv(table["scatter_file"],
                                              name=relative_path(table["scatter_file"], checker.file.parent))
        else:
            raise AnalysisFileError(f"{checker.file}: [longterm] needs 'scatter' (a built-in sea area: "
                                    f"{', '.join(ScatterDiagram.builtins())}) or 'scatter_file', or an "
                                    "[operability] table that names one")
        from ..factories import spectrum

        spectrum(table["spectrum"], hs=1.0, **{scatter.period_kind: 10.0})
    except AnalysisFileError:
        raise
    except SeakeepError as exc:
        raise AnalysisFileError(f"{checker.file}: [longterm]: {exc}") from None
    return {**table, "responses": labels, "scatter_diagram": scatter}


def longterm_step(analysis, result, out):
    """Write ``longterm_extremes.csv`` (report units), ``longterm.nc`` (SI) and ``longterm_exceedance.png``."""
    from ..criteria import unit_hs_moments, write_table
    from ..longterm import long_term, plot_long_term

    lt = analysis.longterm
    scatter = lt["scatter_diagram"]
    labels = lt["responses"]
    transfers = [result.transfers[label] for label in labels]
    periods = np.unique(scatter.period_centres)
    with warnings.catch_warnings():  # the variance outside the RAO frequencies is checked once below, Hs²-weighted
        warnings.simplefilter("ignore", SeakeepWarning)
        moments = unit_hs_moments(transfers, periods, spectrum=lt["spectrum"], period_kind=scatter.period_kind,
                                  ship_heading=analysis.ship_headings, speed=analysis.speeds, wave_direction=0.0,
                                  orders=(0, 2, 4) if lt["method"] == "rice" else (0, 2), energy_tolerance=1.0)
    omega = np.asarray(transfers[0]["omega"].values, float)
    _check_coverage(scatter, lt, omega)
    weights = {}
    if lt["heading_weights"] is not None:
        weights["heading_weights"] = np.asarray(lt["heading_weights"], float) / sum(lt["heading_weights"])
    if lt["speed_weights"] is not None:
        weights["speed_weights"] = np.asarray(lt["speed_weights"], float) / sum(lt["speed_weights"])
    dist = long_term(moments, scatter, method=lt["method"], **weights)
    result.criteria["longterm"] = dist
    years = np.asarray(lt["years"], float)
    table = dist.to_dataset(years)
    _write_extremes(out / "longterm_extremes.csv", dist, table)
    if analysis.output["netcdf"]:
        write_table(table, out / "longterm.nc")
    if analysis.output["plots"]:
        plot_long_term(dist, out / "longterm_exceedance.png", years=years,
                       title=f"{analysis.vessel_name}: long-term exceedance ({lt['method']}), {scatter.name}")
    summary = result.criteria.setdefault("summary", [])
    summary += ["", f"long-term extremes ({scatter.name}, {lt['method']}, {lt['spectrum']} long-crested; largest "
                    "over the ship headings and speeds kept):"]
    extreme = table["extreme"]
    for r, label in enumerate(labels):
        scale, unit = figure_units(dist.units[r])
        values = np.asarray(extreme.isel(response=r).values, float).reshape(-1, years.size).max(axis=0)
        summary.append(f"  {label}: " + ", ".join(f"{y:g} y {scale * v:.3g} {unit}"
                                                   for y, v in zip(years, values, strict=True)))


def _check_coverage(scatter, lt: dict, omega: np.ndarray) -> None:
    """Warn when more than 1 − spectrum_coverage of the scatter's wave variance (p × Hs²) is outside ω."""
    from ..factories import spectrum

    rows, cols = np.nonzero(scatter.probability > 0)
    reference = np.geomspace(0.01, 60.0, 6000)
    captured = {}
    for t in np.unique(scatter.period_centres[cols]):
        s = spectrum(lt["spectrum"], hs=1.0, **{scatter.period_kind: float(t)})
        captured[t] = min(1.0, np.trapezoid(s.density(omega), omega) / np.trapezoid(s.density(reference), reference))
    weight = scatter.probability[rows, cols] * scatter.hs_centres[rows] ** 2
    kept = np.array([captured[t] for t in scatter.period_centres[cols]])
    lost = float(np.sum(weight * (1.0 - kept)) / np.sum(weight))
    if lost > 1.0 - lt["spectrum_coverage"]:
        warnings.warn(f"[longterm]: {100 * lost:.3g} % of the wave variance of {scatter.name} (weighted by "
                      f"probability × Hs²) lies outside the RAO frequencies [{omega[0]:.3g}, {omega[-1]:.3g}] rad/s, "
                      f"where the responses are taken as zero (spectrum_coverage = {lt['spectrum_coverage']:g})",
                      SeakeepWarning, stacklevel=2)


def _write_extremes(path, dist, table) -> None:
    """One row per (kept ship heading / speed, exposure), a column ``<label>_extreme_<u>`` per response (deg, g)."""
    extreme = table["extreme"].transpose("response", ..., "years")
    kept = list(dist.group_dims)
    grids = np.meshgrid(*(dist.group_coords[d] for d in kept), table["years"].values, indexing="ij")
    header = [{"ship_heading": "ship_heading_deg", "speed": "speed_kn"}[d] for d in kept] + ["exposure_years"]
    columns = [np.rad2deg(g.ravel()) if d == "ship_heading" else ms_to_knots(g.ravel())
               for d, g in zip(kept, grids, strict=False)]
    columns.append(grids[-1].ravel())
    for r, label in enumerate(dist.responses):
        scale, unit = figure_units(dist.units[r])
        header.append(column(f"{label}_extreme", unit))
        columns.append(scale * np.asarray(extreme.isel(response=r).values, float).ravel())
    write_csv(path, header, zip(*(np.asarray(c, float).tolist() for c in columns), strict=True))
