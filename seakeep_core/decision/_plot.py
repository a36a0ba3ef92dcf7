"""The polar diagram as a report figure (PNG, matplotlib Agg canvas, no global state).

Left panel: green/amber/red status per (heading, speed) cell with the IMO MSC.1/Circ.1228 zones hatched,
the wave directions as arrows and the present heading/speed marked. Right panel: the governing
criterion of each cell, one colour per criterion, with the utilisation contours 0.75 (amber_from) and 1.
Angles are clockwise from the top: the true course with North up (``reference="north"``), or the
heading relative to the reference waves with head seas up (``reference="waves"``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import InputError
from ._svg import COLOURS, ZONE_LABELS, ZONE_STYLE, heading_edges, speed_edges

_HATCHES = {"surf_riding": "////", "high_wave_attack": "\\\\\\\\", "synchronous_roll": "....",
            "parametric_roll": "xx"}
_CRITERION_COLOURS = ("#1f77b4", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#ff7f0e")


def _figure(size):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, dpi=110)
    FigureCanvasAgg(fig)
    return fig


def _polar_axes(fig, position, ds, north):
    ax = fig.add_subplot(position, projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)
    ticks = np.arange(0, 360, 30)
    ax.set_xticks(np.deg2rad(ticks))
    names = {0: "N", 90: "E", 180: "S", 270: "W"} if north else {0: "head\nseas", 180: "following\nseas"}
    ax.set_xticklabels([names.get(int(t), f"{t}°") for t in ticks], fontsize=9)
    top = speed_edges(ds["speed_kn"].values)[-1]
    ax.set_ylim(0.0, top)
    step = 5.0 if top > 8 else 1.0
    rings = np.arange(step, top + 1e-9, step)
    ax.set_yticks(rings)
    ax.set_yticklabels([f"{r:g} kn" for r in rings], fontsize=8)
    ax.set_rlabel_position(22.5)
    ax.grid(True, color="#444444", alpha=0.35, linewidth=0.6)
    return ax


def _cells(ax, ds, values, cmap, norm):
    start, end = heading_edges(ds["heading_deg"].values)
    order = np.argsort(start)
    theta = np.deg2rad(np.append(start[order], end[order][-1]))
    r = speed_edges(ds["speed_kn"].values)
    ax.pcolormesh(theta, r, np.asarray(values)[order].T, cmap=cmap, norm=norm, shading="flat",
                  edgecolors="face", linewidth=0.0)
    return theta[:-1], np.deg2rad(end[order] - start[order]), r, order


def _zone_path(theta, width, r, cells):
    """One compound path (θ, r data coordinates) of the cells' annular sectors, arcs sampled every ≤ 2.5°."""
    from matplotlib.path import Path as MplPath

    n_arc = max(2, int(np.ceil(np.max(width) / np.deg2rad(2.5))) + 1)
    verts, codes = [], []
    for i, j in cells:
        a = np.linspace(theta[i], theta[i] + width[i], n_arc)
        ring = np.concatenate([np.column_stack([a, np.full(n_arc, r[j])]),
                               np.column_stack([a[::-1], np.full(n_arc, r[j + 1])]), [[a[0], r[j]]]])
        verts.append(ring)
        codes += [MplPath.MOVETO] + [MplPath.LINETO] * (2 * n_arc - 1) + [MplPath.CLOSEPOLY]
    return MplPath(np.concatenate(verts), codes)


def _zones(ax, ds, theta, width, r, order):
    import matplotlib as mpl
    from matplotlib.patches import PathPatch

    handles = []
    for zone, (colour, _) in ZONE_STYLE.items():
        name = f"imo_{zone}"
        if name not in ds or not ds[name].values.any():
            continue
        cells = list(zip(*np.nonzero(ds[name].values[order]), strict=True))
        with mpl.rc_context({"hatch.color": colour, "hatch.linewidth": 0.9}):
            ax.add_patch(PathPatch(_zone_path(theta, width, r, cells), fill=False, hatch=_HATCHES[zone],
                                   edgecolor=colour, linewidth=0.0, transform=ax.transData))
        handles.append(mpl.patches.Patch(facecolor="white", edgecolor=colour, hatch=_HATCHES[zone],
                                         label=f"IMO: {ZONE_LABELS[zone]}"))
    return handles


def _waves(ax, ds, north, top):
    ref = ds.attrs.get("wave_from_deg", 0.0)
    if "wave_system_direction" in ds.coords:
        froms = np.mod(270.0 - np.rad2deg(ds["wave_system_direction"].values), 360.0)
        labels = [f"waves from {f:.0f}° (Hs {h:.1f} m, T {t:.1f} s)" for f, h, t in
                  zip(froms, ds["wave_system_hs"].values, ds["wave_system_period"].values, strict=True)]
    else:
        froms, labels = np.array([ref]), [f"waves from {ref:.0f}° true"]
    for f in froms:
        a = np.deg2rad(f if north else f - ref)
        ax.annotate("", xy=(a, 0.62 * top), xytext=(a, 1.0 * top), xycoords="data",
                    arrowprops={"arrowstyle": "-|>", "color": "#1565c0", "lw": 2.2, "mutation_scale": 16},
                    annotation_clip=False)
    return labels


def _marker(ax, ds):
    if "present_heading_deg" in ds.attrs and "present_speed_kn" in ds.attrs:
        a, v = np.deg2rad(ds.attrs["present_heading_deg"]), ds.attrs["present_speed_kn"]
        ax.plot([a, a], [0, v], color="black", lw=1.4)
        ax.plot([a], [v], marker="o", ms=9, mfc="white", mec="black", mew=2.2, zorder=5)
        return f"present: {ds.attrs['present_heading_deg']:.0f}°, {v:.1f} kn"
    return None


def _contours(ax, theta, r, values, amber):
    """Utilisation contours drawn piece by piece: a polar axes would join a contour's separate pieces by chords."""
    import contourpy

    generator = contourpy.contour_generator(theta, r, values, line_type="Separate")
    for level, style in ((amber, {"color": "#333333", "lw": 1.0, "ls": "--"}), (1.0, {"color": "black", "lw": 2.0})):
        for line in generator.lines(level):
            ax.plot(line[:, 0], line[:, 1], **style)


def plot_polar(ds: xr.Dataset, path, *, title: str | None = None, show_imo: bool = True) -> Path:
    """Write the polar diagram of ``ds`` (from :func:`polar`) as a PNG (module doc for the layout).

    Parameters
    ----------
    ds : xarray.Dataset
        A polar Dataset.
    path : path-like
        The PNG to write.
    title : str, optional
        Figure title; default names the pack, Hs and the frame.
    show_imo : bool
        Hatch the IMO zones present in ``ds``.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    import matplotlib as mpl
    from matplotlib.colors import BoundaryNorm, ListedColormap

    for name in ("utilisation", "governing", "status", "per_criterion"):
        if name not in ds.variables:
            raise InputError(f"plot_polar needs a polar Dataset (from decision.polar); {name!r} is missing")
    north = ds.attrs.get("reference") == "north"
    fig = _figure((13.0, 7.0))
    ax = _polar_axes(fig, 121, ds, north)
    top = ax.get_ylim()[1]
    status_map = ListedColormap([COLOURS[0], COLOURS[1], COLOURS[2]])
    theta, width, r, order = _cells(ax, ds, ds["status"].values, status_map, BoundaryNorm([-0.5, 0.5, 1.5, 2.5], 3))
    handles = _zones(ax, ds, theta, width, r, order) if show_imo else []
    wave_labels = _waves(ax, ds, north, top)
    present = _marker(ax, ds)
    amber = ds.attrs.get("amber_from", 0.75)
    handles = [mpl.patches.Patch(color=COLOURS[0], label=f"green: below {100 * amber:.0f} % of the allowable"),
               mpl.patches.Patch(color=COLOURS[1], label=f"amber: {100 * amber:.0f}–100 %"),
               mpl.patches.Patch(color=COLOURS[2], label="red: above 100 %"), *handles,
               mpl.lines.Line2D([], [], color="#1565c0", lw=2.2, marker=">", label="; ".join(wave_labels))]
    if present:
        handles.append(mpl.lines.Line2D([], [], marker="o", color="black", mfc="white", lw=0, label=present))
    ax.set_title("status (maximum normalised response)", fontsize=11, pad=30)
    # governing criterion
    ax2 = _polar_axes(fig, 122, ds, north)
    keys = list(ds["criterion"].values)
    gov = np.vectorize(lambda g: keys.index(g) if g in keys else -1)(ds["governing"].values)
    colours = [_CRITERION_COLOURS[k % len(_CRITERION_COLOURS)] for k in range(len(keys))]
    _cells(ax2, ds, gov, ListedColormap(colours), BoundaryNorm(np.arange(len(keys) + 1) - 0.5, len(keys)))
    heading = np.mod(ds["heading_deg"].values, 360.0)
    o = np.argsort(heading)
    mid = np.deg2rad(heading[o])
    theta_c = np.append(mid, mid[0] + 2 * np.pi)
    util = ds["utilisation"].values[o]
    util = np.vstack([util, util[:1]])
    _contours(ax2, theta_c, ds["speed_kn"].values, util.T, amber)
    used = sorted(set(gov.ravel()) - {-1})
    crit_handles = [mpl.patches.Patch(color=colours[k], label=keys[k]) for k in used]
    crit_handles.append(mpl.lines.Line2D([], [], color="black", lw=2.0, label="utilisation = 1"))
    crit_handles.append(mpl.lines.Line2D([], [], color="#333333", lw=1.0, ls="--", label=f"utilisation = {amber:g}"))
    ax2.set_title("governing criterion", fontsize=11, pad=30)
    fig.legend(handles=handles, loc="lower left", bbox_to_anchor=(0.01, 0.0), fontsize=8.5, ncol=2, frameon=False)
    fig.legend(handles=crit_handles, loc="lower right", bbox_to_anchor=(0.99, 0.0), fontsize=8.5, ncol=2,
               frameon=False)
    frame = "true course, North up" if north else "heading relative to the waves, head seas up"
    fig.suptitle(title or f"{ds.attrs.get('criteria_pack', 'criteria')}: Hs {ds.attrs.get('hs', np.nan):.2f} m — "
                 f"{frame}; radius: speed", fontsize=12, y=0.985)
    fig.subplots_adjust(left=0.04, right=0.96, top=0.82, bottom=0.2, wspace=0.25)
    path = Path(path)
    fig.savefig(path)
    return path
