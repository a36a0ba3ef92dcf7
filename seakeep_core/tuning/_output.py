"""Sweep outputs: ranking tables (seed 002 Tables 3–4) as CSV with unit-named columns, and figures.

Tables and figures show report units (rad → deg, m/s² → g, m/s as is; ``_columns.report_units``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .._columns import column, report_units
from ..plotting import _pyplot, save_figure

#: panels per row of the sweep-curve figure
PER_ROW = 3


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in str(text)).strip("_") or "response"


def _fmt(x: float) -> str:
    return f"{x + 0.0:.6g}"  # + 0.0: no "-0"


def ranking(result: xr.Dataset, response: str) -> list[dict]:
    """Seed 002 Table 3 for one response: parameters ranked by their largest Diff over sea states and
    headings, each row with its category, Diff, θ at the same case and where that case is (report units)."""
    scale, unit = report_units(str(result.response_units.sel(response=response).values))
    d = result["diff"].sel(response=response)
    theta = result["theta"].sel(response=response)
    rows = []
    for p in result.parameter.values:
        dp = d.sel(parameter=p).values
        s, h = np.unravel_index(int(np.argmax(dp)), dp.shape)
        rows.append({"parameter": str(p), "category": str(result.category.sel(parameter=p).values),
                     column("diff_max", unit): dp[s, h] * scale,
                     column("theta", unit): float(theta.sel(parameter=p).values[s, h]) * scale,
                     "sea_state": str(result.sea_state.values[s]),
                     "ship_heading_deg": float(np.rad2deg(result.ship_heading.values[h]))})
    rows.sort(key=lambda r: -r[column("diff_max", unit)])
    return [{"rank": k + 1, **r} for k, r in enumerate(rows)]


def ranking_by_heading(result: xr.Dataset, response: str) -> list[dict]:
    """Seed 002 Table 4 for one response: per ship heading the parameters ranked by Diff (largest over sea
    states), with θ at that sea state."""
    scale, unit = report_units(str(result.response_units.sel(response=response).values))
    d = result["diff"].sel(response=response).values  # (parameter, sea_state, heading)
    theta = result["theta"].sel(response=response).values
    rank = result["rank"].sel(response=response).values  # (parameter, heading)
    rows = []
    for h, psi in enumerate(result.ship_heading.values):
        for a in np.argsort(rank[:, h], kind="stable"):
            s = int(np.argmax(d[a, :, h]))
            rows.append({"ship_heading_deg": float(np.rad2deg(psi)), "rank": int(rank[a, h]),
                         "parameter": str(result.parameter.values[a]),
                         "category": str(result.category.values[a]), column("diff_max", unit): d[a, s, h] * scale,
                         column("theta", unit): theta[a, s, h] * scale, "sea_state": str(result.sea_state.values[s])})
    return rows


def _write_csv(path: Path, rows: list[dict]) -> Path:
    keys = list(rows[0])
    text = [",".join(keys)]
    for r in rows:
        text.append(",".join(_fmt(v) if isinstance(v, float) else f'"{v}"' if "," in str(v) else str(v)
                             for v in (r[k] for k in keys)))
    path.write_text("\n".join(text) + "\n", encoding="utf-8")
    return path


def write_rankings(result: xr.Dataset, folder) -> list[Path]:
    """``ranking_<response>.csv`` (Table 3) and ``ranking_<response>_by_heading.csv`` (Table 4) in ``folder``."""
    folder = Path(folder)
    out = []
    for r in result.response.values:
        out.append(_write_csv(folder / f"ranking_{_slug(r)}.csv", ranking(result, str(r))))
        out.append(_write_csv(folder / f"ranking_{_slug(r)}_by_heading.csv", ranking_by_heading(result, str(r))))
    return out


def _elasticity(result: xr.Dataset, indicator: str) -> np.ndarray:
    """|indicator| / V₀, signed at the case of largest magnitude over sea states and headings (parameter, response)."""
    values = (result[indicator] / result["base"].where(result["base"] > 0)).values  # (p, s, r, h)
    if indicator == "theta":  # θ = Var0·dV/dVar says nothing about a parameter whose base value is 0
        values[result["base_value"].values == 0] = np.nan
    values = np.moveaxis(values, 2, 1).reshape(values.shape[0], values.shape[2], -1)
    magnitude = np.nan_to_num(np.abs(values), nan=-1.0)
    pick = np.argmax(magnitude, axis=-1)
    return np.take_along_axis(values, pick[..., None], axis=-1)[..., 0]


def plot_sensitivity(result: xr.Dataset, path, *, indicator: str = "theta", title: str | None = None) -> Path:
    """Heat map of θ/V₀ (or Diff/V₀) by parameter × response: the relative sensitivity, largest over the
    sea states and ship headings of the sweep (θ/V₀ = (dV/V₀)/(dVar/Var₀), the elasticity)."""
    if indicator not in ("theta", "diff"):
        from ..errors import InputError

        raise InputError(f"indicator must be 'theta' or 'diff', got {indicator!r}")
    plt = _pyplot()
    grid = _elasticity(result, indicator)
    params, responses = list(result.parameter.values), list(result.response.values)
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(responses), 1.2 + 0.45 * len(params)), layout="constrained")
    limit = max(float(np.nanmax(np.abs(grid), initial=0.0)), 1e-12)
    cmap = "RdBu_r" if indicator == "theta" else "viridis"
    image = ax.imshow(grid, cmap=cmap, vmin=-limit if indicator == "theta" else 0, vmax=limit, aspect="auto")
    for (i, j), v in np.ndenumerate(grid):
        text = f"{v + 0.0:.2g}" if np.isfinite(v) else "Var₀ = 0" if indicator == "theta" else "V₀ = 0"
        ax.text(j, i, text, ha="center", va="center", fontsize=8,
                color="white" if np.isfinite(v) and abs(v) > 0.6 * limit else "black")
    ax.set_xticks(range(len(responses)), responses, rotation=30, ha="right")
    ax.set_yticks(range(len(params)), [f"{p} ({c})" for p, c in zip(params, result.category.values, strict=True)])
    ax.set_xlabel("response (location)")
    ax.set_ylabel("parameter (category)")
    what = "θ/V₀ = (dV/V₀)/(dVar/Var₀)" if indicator == "theta" else "Diff/V₀ = (Vmax − Vmin)/V₀"
    fig.colorbar(image, ax=ax, label=f"{what} [-]")
    ax.set_title(title or f"Sensitivity of {result.attrs['statistic']}: {what},\nlargest over sea states and headings",
                 fontsize=10)
    path = save_figure(fig, path)
    plt.close(fig)
    return path


def plot_sweep(result: xr.Dataset, path, *, sea_state=None, ship_heading_deg=None, title: str | None = None) -> Path:
    """Sweep curves: V/V₀ of every response against each parameter's value (one panel per parameter), in one
    sea state and ship heading (default: the case with the largest Diff)."""
    plt = _pyplot()
    if sea_state is None or ship_heading_deg is None:
        d = result["diff"].max(["parameter", "response"])
        s, h = np.unravel_index(int(np.argmax(d.values)), d.shape)
        sea_state = result.sea_state.values[s] if sea_state is None else sea_state
        ship_heading_deg = float(np.rad2deg(result.ship_heading.values[h])) if ship_heading_deg is None \
            else ship_heading_deg
    h = int(np.argmin(np.abs(np.angle(np.exp(1j * (result.ship_heading.values - np.deg2rad(ship_heading_deg)))))))
    case = result.sel(sea_state=sea_state).isel(ship_heading=h)
    n = case.sizes["parameter"]
    rows = -(-n // PER_ROW)
    cols = min(n, PER_ROW)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.3 * rows), squeeze=False, layout="constrained")
    for k, p in enumerate(case.parameter.values):
        ax = axes[k // PER_ROW][k % PER_ROW]
        c = case.sel(parameter=p)
        x = c.value.values
        ok = np.isfinite(x)
        for r in case.response.values:
            base = float(c.base.sel(response=r))
            y = c.statistic.sel(response=r).values / base if base > 0 else np.full(x.shape, np.nan)
            ax.plot(x[ok], y[ok], marker="o", ms=3, label=str(r))
        ax.axvline(float(c.base_value), color="0.5", ls=":", lw=1, label="base value")
        unit = str(c.parameter_units.values)
        ax.set_xlabel(f"{p} [{'-' if unit == '1' else unit}]")
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.set_ylabel("V / V₀ [-]")
        ax.set_title(f"{p} ({c.category.values})", fontsize=10)
        ax.grid(alpha=0.3)
    for k in range(n, rows * cols):
        axes[k // PER_ROW][k % PER_ROW].set_visible(False)
    axes[0][0].legend(fontsize=8)
    fig.suptitle(title or f"{result.attrs['statistic']} relative to the base model: sea state {sea_state}, ship "
                 f"heading {float(np.rad2deg(result.ship_heading.values[h])):.0f}°", fontsize=11)
    path = save_figure(fig, path)
    plt.close(fig)
    return path
