"""Figures of a run: polar diagrams of short-term statistics, small multiples of the responses."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.ticker import MaxNLocator

from .._columns import report_units
from ..conventions import ms_to_knots
from ..plotting import new_figure, save_figure

#: responses per row of a small-multiples figure
PER_ROW = 3


def figure_units(units: str) -> tuple[float, str]:
    """Scale and name for figures: rad → deg, m/s² → g (as the summary), N·m → MN·m, N → kN."""
    if units in ("N·m", "N m", "Nm", "N*m"):
        return 1e-6, "MN·m"
    if units == "N":
        return 1e-3, "kN"
    return report_units(units)


def wave_directions(sea) -> list[float]:
    """Mean propagation directions [rad] of a sea state's components (from its parameters)."""
    params = getattr(sea, "parameters", None) or {}
    keys = sorted(k for k in params if k == "direction" or k.startswith("direction_"))
    return [float(np.atleast_1d(params[k])[0]) for k in keys]


def _xy(theta, r):
    """Page position of polar (θ [rad], r): θ = 0 at the bottom, counter-clockwise (180° at the top)."""
    return r * np.sin(theta), -r * np.cos(theta)


def _polar_frame(ax, r_max: float) -> None:
    """A polar panel drawn on a cartesian axes: rings at the radial ticks, spokes every 45°, labels.

    A matplotlib PolarAxes looks the same but costs ~10× more to create and draw (its tick machinery);
    here the grid is one line collection and the labels are plain texts.
    """
    import matplotlib as mpl
    from matplotlib.collections import LineCollection

    ticks = [t for t in MaxNLocator(4).tick_values(0.0, r_max) if 0.0 < t < r_max * (1 - 1e-9)]
    ring = np.linspace(0.0, 2 * np.pi, 241)
    spokes = np.deg2rad(np.arange(0, 360, 45))
    grid = [np.column_stack(_xy(ring, t)) for t in ticks]
    grid += [np.column_stack(_xy(np.full(2, a), np.array([0.0, r_max]))) for a in spokes]
    ax.add_collection(LineCollection(grid, colors=mpl.rcParams["grid.color"], linewidths=0.8, zorder=0.5))
    ax.plot(*_xy(ring, r_max), color="k", lw=0.8, zorder=2.5)
    for a in spokes:  # angle labels just outside the rim, offset in points whatever the panel's scale
        ax.annotate(f"{np.rad2deg(a):.0f}°", _xy(a, r_max), xytext=(12 * np.sin(a), -9 * np.cos(a)),
                    textcoords="offset points", ha="center", va="center", fontsize=7)
    for t in ticks:
        ax.text(*_xy(np.deg2rad(100), t), f"{t:g}", fontsize=7, ha="left", va="bottom")
    ax.set_xlim(-r_max, r_max)
    ax.set_ylim(-r_max, r_max)
    ax.set_aspect("equal")
    ax.set_axis_off()


def _draw_waves(ax, directions, r_max: float) -> None:
    """Arrows of the waves' propagation directions (into the plot's centre from where they come)."""
    for i, theta in enumerate(directions):
        # waves travelling towards θ come from θ + π: the arrow runs from there through the centre
        ax.annotate("", xy=_xy(theta, 0.45 * r_max), xytext=_xy(theta + np.pi, 0.95 * r_max),
                    arrowprops={"arrowstyle": "-|>", "color": "0.35", "lw": 1.4, "alpha": 0.8})
        label = "waves" if len(directions) == 1 else f"waves {i + 1}"
        ax.text(*_xy(theta + np.pi + np.deg2rad(9), 0.8 * r_max), label, ha="center", va="center", fontsize=7,
                color="0.25", bbox={"boxstyle": "round,pad=0.1", "fc": "w", "ec": "none", "alpha": 0.7})


def plot_statistics_polar(analysis, result, sea_name: str, path):
    """Significant amplitude of each response against ship heading: one polar panel per response.

    Small multiples (≤ :data:`PER_ROW` per row), ship heading 180° (head seas for waves travelling
    along 0°) at the top, the waves' propagation directions drawn as arrows, angles in degrees and
    accelerations in g; one curve per speed.
    """
    keys = [k for (s, k) in result.statistics if s == sea_name]
    n = len(keys)
    cols = min(PER_ROW, n)
    rows = math.ceil(n / cols)
    # fixed margins instead of a layout engine: measuring every label for the layout costs more than the drawing
    height = 3.0 * rows + 1.1
    fig = new_figure((3.3 * cols, height))
    fig.subplots_adjust(left=0.07, right=0.93, wspace=0.4, top=1 - 1.05 / height, bottom=0.45 / height, hspace=0.38)
    axes = [fig.add_subplot(rows, cols, i + 1) for i in range(n)]  # only the panels used
    psi = np.append(analysis.ship_headings, analysis.ship_headings[:1] + 2 * np.pi)
    directions = wave_directions(analysis.sea_states[sea_name])
    for ax, key in zip(axes, keys, strict=True):
        stats = result.statistics[(sea_name, key)]
        response = next(r for r in analysis.responses if r.key == key)
        scale, unit = figure_units(response.units)
        sig = scale * np.asarray(stats.significant, float).reshape(analysis.ship_headings.size, analysis.speeds.size)
        for s, u in enumerate(analysis.speeds):
            ax.plot(*_xy(psi, np.append(sig[:, s], sig[:1, s])), lw=1.4, label=f"{ms_to_knots(u):.0f} kn")
        r_max = 1.1 * float(np.nanmax(sig)) if np.isfinite(np.nanmax(sig)) and np.nanmax(sig) > 0 else 1.0
        _polar_frame(ax, r_max)
        ax.set_title(f"{key} [{unit}]", fontsize=9, y=1.1)  # a fixed y skips matplotlib's costly auto-placement
        _draw_waves(ax, directions, r_max)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncols=len(labels), fontsize=8, title="speed",
               title_fontsize=8, frameon=False)
    fig.suptitle(f"{analysis.vessel_name}\nsignificant amplitude (2√m0) vs ship heading [deg], sea state "
                 f"'{sea_name}'", fontsize=10, y=1 - 0.1 / height, va="top")
    save_figure(fig, path)
    return path
