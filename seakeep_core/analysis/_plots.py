"""Figures of a run: polar diagrams of short-term statistics, small multiples of the responses."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.ticker import MaxNLocator

from .._columns import report_units
from ..conventions import ms_to_knots
from ..plotting import save_figure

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


def _draw_waves(ax, directions, r_max: float) -> None:
    """Arrows of the waves' propagation directions (into the plot's centre from where they come)."""
    for i, theta in enumerate(directions):
        # waves travelling towards θ come from θ + π: the arrow runs from there through the centre
        ax.annotate("", xy=(theta, 0.45 * r_max), xytext=(theta + np.pi, 0.95 * r_max),
                    arrowprops={"arrowstyle": "-|>", "color": "0.35", "lw": 1.4, "alpha": 0.8})
        label = "waves" if len(directions) == 1 else f"waves {i + 1}"
        ax.text(theta + np.pi + np.deg2rad(9), 0.8 * r_max, label, ha="center", va="center", fontsize=7,
                color="0.25", bbox={"boxstyle": "round,pad=0.1", "fc": "w", "ec": "none", "alpha": 0.7})


def plot_statistics_polar(analysis, result, sea_name: str, path):
    """Significant amplitude of each response against ship heading: one polar panel per response.

    Small multiples (≤ :data:`PER_ROW` per row), ship heading 180° (head seas for waves travelling
    along 0°) at the top, the waves' propagation directions drawn as arrows, angles in degrees and
    accelerations in g; one curve per speed.
    """
    from ..plotting import _pyplot

    plt = _pyplot()
    keys = [k for (s, k) in result.statistics if s == sea_name]
    n = len(keys)
    cols = min(PER_ROW, n)
    rows = math.ceil(n / cols)
    # fixed margins instead of a layout engine: measuring every label for the layout costs more than the drawing
    height = 3.0 * rows + 1.1
    fig = plt.figure(figsize=(3.3 * cols, height))
    fig.subplots_adjust(left=0.07, right=0.93, wspace=0.4, top=1 - 1.05 / height, bottom=0.45 / height, hspace=0.38)
    axes = [fig.add_subplot(rows, cols, i + 1, projection="polar") for i in range(n)]  # only the panels used
    psi = np.append(analysis.ship_headings, analysis.ship_headings[:1] + 2 * np.pi)
    directions = wave_directions(analysis.sea_states[sea_name])
    for ax, key in zip(axes, keys, strict=True):
        stats = result.statistics[(sea_name, key)]
        response = next(r for r in analysis.responses if r.key == key)
        scale, unit = figure_units(response.units)
        sig = scale * np.asarray(stats.significant, float).reshape(analysis.ship_headings.size, analysis.speeds.size)
        for s, u in enumerate(analysis.speeds):
            ax.plot(psi, np.append(sig[:, s], sig[:1, s]), lw=1.4, label=f"{ms_to_knots(u):.0f} kn")
        r_max = 1.1 * float(np.nanmax(sig)) if np.isfinite(np.nanmax(sig)) and np.nanmax(sig) > 0 else 1.0
        ax.set_ylim(0.0, r_max)
        ax.yaxis.set_major_locator(MaxNLocator(4))
        ax.set_theta_zero_location("S")  # ship heading 0° at the bottom, 180° at the top
        ax.set_xticks(np.deg2rad(np.arange(0, 360, 45)))
        ax.tick_params(labelsize=7, pad=1)
        ax.set_rlabel_position(100)
        ax.set_title(f"{key} [{unit}]", fontsize=9, y=1.1)  # a fixed y skips matplotlib's costly auto-placement
        _draw_waves(ax, directions, r_max)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncols=len(labels), fontsize=8, title="speed",
               title_fontsize=8, frameon=False)
    fig.suptitle(f"{analysis.vessel_name}\nsignificant amplitude (2√m0) vs ship heading [deg], sea state "
                 f"'{sea_name}'", fontsize=10, y=1 - 0.1 / height, va="top")
    save_figure(fig, path)
    plt.close(fig)
    return path
