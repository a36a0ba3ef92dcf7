"""PNG charts of limiting wave heights and operability (matplotlib, Agg canvas, no global state).

No layout engine (it would measure every label and draw each figure twice): margins are fixed in inches
for tick and axis labels, and measured for the parts whose size depends on the data (legends, bar names).

Criteria are shown by readable names (:func:`criterion_label`, or the ``labels`` mapping the caller
passes), ship headings in degrees with head seas (180° for waves along 0°) at the top of polar
charts, speeds in knots.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr

from ..conventions import KNOT
from ..errors import InputError
from ..plotting import extent_inches, new_figure, save_figure, set_margins
from ._scatter import ScatterDiagram

_WORDS = {"fp": "FP", "ap": "AP", "rms": "RMS", "mpe": "MPE", "acc": "acceleration", "rel": "relative",
          "all": "all criteria", "steepness": "wave steepness limit"}


def criterion_label(key: str, labels: Mapping[str, str] | None = None) -> str:
    """Readable name of a criterion id: ``labels[key]`` if given, else the id in words.

    ``"vertical_acceleration_fp"`` → ``"vertical acceleration FP"``; ``"all"`` → ``"all criteria"``.
    """
    key = str(key)
    if labels and key in labels:
        return labels[key]
    words = key.replace(":", " ").replace("@", " at ").replace("_", " ").split()
    return " ".join(_WORDS.get(w.lower(), w) for w in words) or key


#: room [in] for a suptitle over the axes (one line of 10 pt, or two with "\n")
_TITLE = 0.32
#: room [in] left of an axes for its tick labels and y label; below it for tick labels and x label
_YLABEL, _XLABEL = 0.7, 0.55


def _title_room(title: str) -> float:
    return _TITLE + 0.18 * title.count("\n")


def _text_width(fig, text: str, fontsize: float) -> float:
    """Width [in] of ``text`` drawn at ``fontsize`` [pt] in ``fig``."""
    artist = fig.text(0.0, 0.0, text, fontsize=fontsize)
    width = extent_inches(fig, artist)[0]
    artist.remove()
    return width


def _select(obj: xr.Dataset | xr.DataArray, keep: tuple[str, ...], **where) -> tuple:
    """Pick one value (nearest) of every dim not in ``keep``; return the selection and a caption."""
    caption = []
    for dim in [d for d in obj.dims if d not in keep]:
        value = where.get(dim)
        if value is None:
            obj = obj.isel({dim: 0})
        elif obj[dim].dtype.kind in "fi":
            obj = obj.sel({dim: value}, method="nearest")
        else:
            obj = obj.sel({dim: value})
        caption.append(_show(dim, obj[dim].values.item()))
    return obj, ", ".join(caption)


def _show(dim: str, value) -> str:
    if dim == "ship_heading":
        return f"heading {np.rad2deg(value):.0f}°"
    if dim == "speed":
        return f"{value / KNOT:.1f} kn"
    return f"{dim} {value}"


def _finite(values: np.ndarray) -> np.ndarray:
    return np.where(np.isfinite(values), values, np.nan)


def _scatter_ratio(scatter: ScatterDiagram | None, kind: str, period_ratio: float | None) -> tuple[float, str]:
    if scatter is None or scatter.period_kind == kind:
        return 1.0, kind
    if period_ratio is None:
        raise InputError(f"the scatter diagram is in {scatter.period_kind!r}, the limiting wave heights in "
                         f"{kind!r}: give period_ratio")
    return float(period_ratio), scatter.period_kind


def _draw_scatter(fig, ax, scatter: ScatterDiagram, colorbar: bool = True) -> None:
    from matplotlib.colors import LogNorm

    p = np.ma.masked_less_equal(scatter.probability, 0.0)
    mesh = ax.pcolormesh(scatter.period_edges, scatter.hs_edges, p, cmap="Greys", norm=LogNorm(), alpha=0.45)
    if colorbar:
        fig.colorbar(mesh, ax=ax, label=f"probability of occurrence\n({scatter.name})", shrink=0.6, aspect=25)


def plot_limiting_hs(limiting: xr.Dataset, path, *, scatter: ScatterDiagram | None = None,
                     period_ratio: float | None = None, title: str | None = None,
                     labels: Mapping[str, str] | None = None, by: str | None = None, **where) -> Path:
    """Limiting-Hs curves per criterion over the lowest of them (the governing limit).

    Parameters
    ----------
    limiting : xarray.Dataset
        Result of :func:`limiting_hs`.
    path : str or pathlib.Path
        PNG file to write.
    scatter : ScatterDiagram, optional
        Sea area drawn underneath (cell probabilities); the period axis is then the scatter's.
    period_ratio : float, optional
        Scatter period / limiting-Hs period when their kinds differ (e.g. Tz/Tp = 0.710).
    title : str, optional
        Figure title.
    labels : mapping, optional
        Readable criterion names by criterion id (default :func:`criterion_label`).
    by : str, optional
        A dim (e.g. ``"speed"``) drawn as small multiples, one panel per value (≤ 3 per row).
    **where
        Values of other dims to show, e.g. ``ship_heading=np.pi`` [rad], ``speed=5.0`` [m/s]
        (nearest; default the first).
    """
    ratio, kind = _scatter_ratio(scatter, limiting.attrs.get("period_kind", "period"), period_ratio)
    if by is not None and by not in limiting.dims:
        raise InputError(f"by={by!r} is not a dim of the limiting-Hs result {tuple(limiting.dims)}")
    values = [None] if by is None else list(limiting[by].values)
    cols = min(3, len(values))
    rows = math.ceil(len(values) / cols)
    fig = new_figure((3.5 * cols + 0.6, 3.3 * rows + 1.5) if by else (8.5, 5.0))
    axes = fig.subplots(rows, cols, squeeze=False, sharey=True)
    for ax, value in zip(axes.flat, values, strict=False):
        sub = limiting if by is None else limiting.sel({by: value})
        sel, caption = _select(sub, ("period", "criterion"), **{k: v for k, v in where.items() if k != by})
        if scatter is not None:
            _draw_scatter(fig, ax, scatter, colorbar=False)
        x = ratio * sel["period"].values
        env = sel["limiting_hs"].values
        ax.plot(x, _finite(env), color="k", lw=6, alpha=0.3, solid_capstyle="round", label="limiting Hs (lowest)")
        for crit in sel["criterion"].values:
            ax.plot(x, _finite(sel["criterion_limiting_hs"].sel(criterion=crit).values), lw=1.4,
                    ls=":" if str(crit) == "steepness" else "-", label=criterion_label(crit, labels))
        ax.set_xlim(x.min(), x.max())
        ax.set_xlabel(f"{kind.upper()} [s]")
        ax.grid(alpha=0.3)
        if by is not None:
            ax.set_title(_show(by, value), fontsize=9)
    for ax in axes.flat[len(values):]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("significant wave height Hs [m]")
    top = scatter.hs_edges[-1] if scatter is not None else np.nanmax(_finite(limiting["limiting_hs"].values)) * 1.5
    axes[0, 0].set_ylim(0.0, top)
    title = title or f"limiting significant wave height{' — ' + caption if caption else ''}"
    fig.suptitle(title, fontsize=10)
    handles, names = axes[0, 0].get_legend_handles_labels()
    if scatter is not None:
        from matplotlib.patches import Patch

        handles.append(Patch(color="0.6", alpha=0.6))
        names.append(f"sea states ({scatter.name}),\ndarker = more frequent")
    gaps = {"wgap": 0.25, "hgap": _XLABEL + 0.35, "rows": rows, "cols": cols}
    if by is None:
        legend = fig.legend(handles, names, loc="upper right", bbox_to_anchor=(1.0, 1.0 - _title_room(title) /
                                                                               fig.get_figheight()),
                            fontsize=8, title="criterion", title_fontsize=8)
        set_margins(fig, left=_YLABEL, right=extent_inches(fig, legend)[0] + 0.2, bottom=_XLABEL,
                    top=_title_room(title), **gaps)
    else:
        legend = fig.legend(handles, names, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncols=3, fontsize=8,
                            title="criterion", title_fontsize=8)
        set_margins(fig, left=_YLABEL, right=0.2, bottom=extent_inches(fig, legend)[1] + _XLABEL,
                    top=_title_room(title) + 0.22, **gaps)
    return save_figure(fig, path)


def _headings_to_draw(limiting: xr.Dataset) -> np.ndarray:
    """Ship headings [rad] to draw: 0–180° when the port and starboard headings give equal limits."""
    psi = np.asarray(limiting["ship_heading"].values, float)
    deg = np.round(np.rad2deg(psi) % 360.0, 6)
    half = deg <= 180.0
    mirror = [int(np.argmin(np.abs((deg + d + 180.0) % 360.0 - 180.0))) for d in deg]
    env = np.asarray(limiting["limiting_hs"].transpose("ship_heading", ...).values, float)
    # 1 %: Capytaine's mirrored panels leave ~1e-3 asymmetries, invisible in the chart
    symmetric = all(np.allclose(env[i], env[j], rtol=1e-2, equal_nan=True) for i, j in enumerate(mirror))
    return psi[half] if symmetric and half.any() else psi


def plot_limiting_hs_headings(limiting: xr.Dataset, path, *, scatter: ScatterDiagram | None = None,
                              period_ratio: float | None = None, title: str | None = None) -> Path:
    """Governing limiting Hs against period for every ship heading: one panel per speed (≤ 3 per row).

    Headings 180–360° are left out when they mirror 0–180° (a port/starboard symmetric ship in
    long-crested seas gives the same limits); a colour scale gives the heading [deg].
    """
    import matplotlib as mpl
    from matplotlib.collections import LineCollection

    ratio, kind = _scatter_ratio(scatter, limiting.attrs.get("period_kind", "period"), period_ratio)
    speeds = np.atleast_1d(limiting["speed"].values) if "speed" in limiting.dims else np.array([None])
    cols = min(3, speeds.size)
    rows = math.ceil(speeds.size / cols)
    fig = new_figure((3.6 * cols + 1.2, 3.4 * rows + 0.6))
    title = title or "limiting significant wave height, all criteria"
    set_margins(fig, left=_YLABEL, right=1.25, bottom=_XLABEL, top=_title_room(title) + 0.22, wgap=0.25,
                hgap=_XLABEL + 0.35, rows=rows, cols=cols)
    axes = fig.subplots(rows, cols, squeeze=False, sharey=True)
    psi = _headings_to_draw(limiting)
    cmap = mpl.colormaps["viridis"]
    norm = mpl.colors.Normalize(0.0, 180.0 if np.rad2deg(psi).max() <= 180.0 else 360.0)
    for ax, u in zip(axes.flat, speeds, strict=False):
        sel = limiting["limiting_hs"] if u is None else limiting["limiting_hs"].sel(speed=u)
        if scatter is not None:
            _draw_scatter(fig, ax, scatter, colorbar=False)
        x = ratio * sel["period"].values
        curves = _finite(sel.sel(ship_heading=psi).transpose("ship_heading", "period").values)
        # one collection per panel, not one line per heading (NaN, no limit, leaves a gap as in a line)
        ax.add_collection(LineCollection([np.column_stack([x, y]) for y in curves], lw=1.3,
                                         colors=cmap(norm(np.rad2deg(psi)))), autolim=False)
        ax.set_title("" if u is None else f"{u / KNOT:.1f} kn", fontsize=9)
        ax.set_xlim(x.min(), x.max())
        ax.set_xlabel(f"{kind.upper()} [s]")
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("limiting Hs [m]")
    top = scatter.hs_edges[-1] if scatter is not None else np.nanmax(_finite(limiting["limiting_hs"].values)) * 1.2
    axes[0, 0].set_ylim(0.0, top)
    for ax in axes.flat[speeds.size:]:
        ax.set_visible(False)
    right = axes[0, -1].get_position()
    cax = fig.add_axes((right.x1 + 0.3 / fig.get_figwidth(), axes[-1, 0].get_position().y0,
                        0.15 / fig.get_figwidth(), right.y1 - axes[-1, 0].get_position().y0))
    fig.colorbar(mpl.cm.ScalarMappable(norm=norm, cmap=cmap), cax=cax, label="ship heading [deg] (180 = head seas)")
    fig.suptitle(title, fontsize=10)
    return save_figure(fig, path)


def plot_operability_vs_heading(result: xr.Dataset, path, *, criterion: str = "all", title: str | None = None,
                                labels: Mapping[str, str] | None = None, **where) -> Path:
    """Operability [%] against ship heading [deg], one line per speed [kn]."""
    op = result["operability"]
    if "ship_heading" not in op.dims:
        raise InputError("the operability result has no 'ship_heading' dim to plot against")
    op = op.sel(criterion=criterion)
    keep = ("ship_heading", "speed") if "speed" in op.dims else ("ship_heading",)
    sel, caption = _select(op, keep, **where)
    title = title or f"operability, {criterion_label(criterion, labels)}{' — ' + caption if caption else ''}"
    fig = new_figure((8.0, 5.0))
    set_margins(fig, left=_YLABEL, right=0.25, bottom=_XLABEL, top=_title_room(title))
    ax = fig.add_subplot()
    heading = np.rad2deg(sel["ship_heading"].values)
    speeds = sel["speed"].values if "speed" in sel.dims else [None]
    for s in speeds:
        y = sel.sel(speed=s).values if s is not None else sel.values
        ax.plot(heading, y, marker="o", ms=3, label=f"{s / KNOT:.1f} kn" if s is not None else None)
    ax.set_xlabel("ship heading [deg] (180 = head seas)")
    ax.set_xticks(np.arange(0, 361, 45))
    ax.set_ylabel("operability [%]")
    ax.set_ylim(0.0, 100.0)
    fig.suptitle(title, fontsize=10)
    ax.grid(alpha=0.3)
    if speeds[0] is not None:
        ax.legend(title="speed", fontsize=8)
    return save_figure(fig, path)


def plot_operability_polar(result: xr.Dataset, path, *, criterion: str = "all", title: str | None = None,
                           labels: Mapping[str, str] | None = None) -> Path:
    """Operability polar: colour = operability [%] over ship heading (angle, 180° at the top) × speed (radius).

    Each ring is one speed [kn] (the lowest innermost, listed in the centre), each sector one ship
    heading, with the value written in the cell.
    """
    op = result["operability"].sel(criterion=criterion)
    if "ship_heading" not in op.dims or "speed" not in op.dims:
        raise InputError("the operability polar needs 'ship_heading' and 'speed' dims in the result")
    op, _ = _select(op, ("ship_heading", "speed"))
    op = op.transpose("speed", "ship_heading")
    psi = np.asarray(op["ship_heading"].values, float)
    order = np.argsort(psi % (2 * np.pi))
    psi, values = psi[order] % (2 * np.pi), np.asarray(op.values, float)[:, order]
    gaps = np.diff(np.concatenate([psi, psi[:1] + 2 * np.pi]))
    edges = np.concatenate([[psi[0] - gaps[-1] / 2], psi + gaps / 2])
    speeds = np.asarray(op["speed"].values, float) / KNOT
    radii = 1.2 + np.arange(speeds.size + 1, dtype=float)  # rings of equal width round a hole (room for labels)
    title = title or f"operability, {criterion_label(criterion, labels)}: ship heading [deg] × speed"
    fig = new_figure((6.4, 5.6))
    # the polar axes is square: room round it for the angle labels, the title above and the colour bar right
    set_margins(fig, left=0.45, right=1.45, bottom=0.3, top=_title_room(title) + 0.25)
    ax = fig.add_subplot(projection="polar")
    mesh = ax.pcolormesh(edges, radii, values, cmap="RdYlGn", vmin=0.0, vmax=100.0, shading="flat",
                         edgecolors="w", linewidth=0.5)
    if psi.size * speeds.size <= 150:
        for i in range(speeds.size):
            for j, p in enumerate(psi):
                ax.text(p, radii[i] + 0.5, f"{values[i, j]:.0f}", ha="center", va="center", fontsize=6)
    ax.set_theta_zero_location("S")
    ax.set_xticks(np.deg2rad(np.arange(0, 360, 45)))
    ax.set_yticks([])
    ax.text(0.0, 0.0, "speed,\ninside out:\n" + "\n".join(f"{s:.0f} kn" for s in speeds), ha="center",
            va="center", fontsize=7)
    ax.tick_params(axis="x", labelsize=8)
    ax.set_ylim(0.0, radii[-1])
    ax.grid(False)
    box = ax.get_position()
    side = min(box.width * fig.get_figwidth(), box.height * fig.get_figheight())  # [in] of the square drawn
    x1 = box.x0 + box.width / 2 + side / 2 / fig.get_figwidth()
    y0 = box.y0 + box.height / 2 - 0.4 * side / fig.get_figheight()
    width, height = fig.get_size_inches()
    cax = fig.add_axes((x1 + 0.55 / width, y0, 0.15 / width, 0.8 * side / height))
    fig.colorbar(mesh, cax=cax, label="operability [%]")
    fig.suptitle(title, fontsize=10)
    return save_figure(fig, path)


def plot_operability_per_criterion(result: xr.Dataset, path, *, variable: str | None = None,
                                   title: str | None = None, labels: Mapping[str, str] | None = None,
                                   **where) -> Path:
    """Horizontal bars of operability [%] per criterion (``all`` included), readable criterion names.

    ``variable`` defaults to ``mission_operability`` when present, else ``operability`` at the
    heading and speed chosen by ``**where`` (nearest; default the first).
    """
    variable = variable or ("mission_operability" if "mission_operability" in result else "operability")
    if variable not in result:
        raise InputError(f"no variable {variable!r} in the operability result")
    sel, caption = _select(result[variable], ("criterion",), **where)
    keys = [str(c) for c in sel["criterion"].values]
    names = [criterion_label(k, labels) for k in keys]
    title = title or f"{variable.replace('_', ' ')} per criterion{' — ' + caption if caption else ''}"
    fig = new_figure((8.0, max(3.0, 0.9 + 0.38 * len(keys))))
    set_margins(fig, left=max(_text_width(fig, n, 8) for n in names) + 0.2, right=0.2, bottom=_XLABEL,
                top=_title_room(title))  # the widest bar name sets the left margin
    ax = fig.add_subplot()
    bars = ax.barh(names, sel.values, color=["k" if k == "all" else "tab:blue" for k in keys])
    ax.bar_label(bars, fmt="%.1f", fontsize=8, padding=2)
    ax.invert_yaxis()
    ax.set_xlabel(f"{variable.replace('_', ' ')} [%]")
    ax.set_xlim(0.0, 108.0)
    ax.tick_params(axis="y", labelsize=8)
    ax.grid(axis="x", alpha=0.3)
    fig.suptitle(title, fontsize=10)
    return save_figure(fig, path)
