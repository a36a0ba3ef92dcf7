"""PNG of long-term exceedance-probability curves with the n-year values marked."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._columns import report_units
from ..conventions import KNOT
from ..errors import InputError
from ..plotting import new_figure, power_of_ten_label, save_figure, set_margins
from ._distribution import YEAR, LongTermDistribution

#: at most this many heading/speed curves per panel (else the governing one is drawn)
MAX_CURVES = 8


def _label(dist: LongTermDistribution, g: int) -> str:
    if not dist.group_dims:
        return "mission profile"
    sizes = [dist.group_coords[d].size for d in dist.group_dims]
    index = np.unravel_index(g, sizes)
    parts = []
    for d, i in zip(dist.group_dims, index, strict=True):
        v = float(dist.group_coords[d][i])
        parts.append(f"ship heading {np.rad2deg(v):.0f}°" if d == "ship_heading" else f"{v / KNOT:.1f} kn")
    return ", ".join(parts)


def plot_long_term(dist: LongTermDistribution, path, *, years=(1.0, 20.0, 100.0), title: str | None = None) -> Path:
    """Long-term probability of exceedance per cycle against response level, one panel per response.

    Levels are drawn in report units (rad → deg, m/s² → g, as the run's tables and figures).

    Parameters
    ----------
    dist : LongTermDistribution
        Result of :func:`long_term`.
    path : str or pathlib.Path
        PNG file to write.
    years : sequence of float
        Exposures [years] whose n-year values are marked (one expected exceedance).
    title : str, optional
        Figure title.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    import matplotlib as mpl
    from matplotlib.ticker import FuncFormatter, LogLocator, NullLocator

    if not isinstance(dist, LongTermDistribution):
        raise InputError(f"plot_long_term needs a LongTermDistribution, got {type(dist).__name__}")
    years = np.atleast_1d(np.asarray(years, dtype=float))
    extremes = dist.extreme(years).values.reshape(len(dist.responses), -1, years.size)  # (R, G, Y)
    total = dist.cycle_rate.values.reshape(len(dist.responses), -1)
    n_r, n_g = extremes.shape[:2]
    cols = min(n_r, 3)
    rows = int(np.ceil(n_r / cols))
    fig = new_figure((4.6 * cols, 3.8 * rows + 0.6))
    # fixed margins [in] (no layout engine): log tick labels and the y label left, the title on top
    set_margins(fig, left=0.8, right=0.2, bottom=0.55, top=0.4, wgap=0.95, hgap=0.75, rows=rows, cols=cols)
    axes = np.atleast_1d(fig.subplots(rows, cols, squeeze=False)).ravel()
    tops = 1.15 * extremes.reshape(n_r, -1).max(axis=1)
    levels = np.linspace(0.0, np.where(tops > 0, tops, 1.0), 200, axis=-1)  # (R, 200): each response its own
    with np.errstate(divide="ignore", invalid="ignore"):  # all responses at once: ν(x) / ν(0⁻)
        probability = np.where(total[..., None] > 0, dist._rate_of(np.broadcast_to(
            levels[:, None, :], (n_r, n_g, levels.shape[-1])).copy()) / total[..., None], 0.0)
    for r in range(n_r):
        ax = axes[r]
        q = probability[r]
        groups = range(n_g) if n_g <= MAX_CURVES else [int(np.argmax(extremes[r, :, -1]))]
        scale, unit = report_units(dist.units[r])
        for g in [g for g in groups if extremes[r, g, -1] > 1e-6 * extremes[r, :, -1].max()]:  # unexcited: no curve
            line, = ax.semilogy(scale * levels[r], np.where(q[g] > 0, q[g], np.nan), label=_label(dist, g))
            with np.errstate(divide="ignore"):
                q_n = 1.0 / (total[r, g] * years * YEAR)
            ax.plot(scale * extremes[r, g], q_n, "o", color=line.get_color(), ms=4)
        for y, qn in zip(years, 1.0 / (total[r].max() * years * YEAR), strict=True):
            ax.axhline(qn, color="0.6", lw=0.6, ls=":")
            ax.annotate(f"{y:g} y", (0.98, qn), xycoords=("axes fraction", "data"), fontsize=7, color="0.35",
                        va="bottom", ha="right")
        unit = unit or "-"
        ax.set_xlabel(f"{dist.responses[r]} level [{unit}]")
        ax.set_ylabel("P(maximum > level) per cycle [-]")
        ax.set_ylim(bottom=0.3 / (total[r].max() * years.max() * YEAR), top=1.5)
        ax.yaxis.set_major_locator(LogLocator(numticks=8))
        ax.yaxis.set_major_formatter(FuncFormatter(power_of_ten_label))
        ax.grid(True, lw=0.3, alpha=0.6)
        # grid lines at the decades between the labelled ones as one collection (minor ticks: a Tick object each)
        low, high = ax.get_ylim()
        minor = 10.0 ** np.arange(np.ceil(np.log10(low)), np.floor(np.log10(high)) + 1)
        minor = minor[~np.isin(np.round(np.log10(minor)), np.round(np.log10(ax.yaxis.get_majorticklocs())))]
        ax.yaxis.set_minor_locator(NullLocator())
        ax.hlines(minor, 0.0, 1.0, transform=ax.get_yaxis_transform(), lw=0.3, alpha=0.6,
                  color=mpl.rcParams["grid.color"], zorder=0.5)
        if r == 0 and ax.lines:
            ax.legend(fontsize=7, loc="upper right")
    for ax in axes[n_r:]:
        ax.set_visible(False)
    fig.suptitle(title or f"Long-term exceedance ({dist.method}, {dist.attrs.get('scatter', '')}); "
                 "dots: n-year values", fontsize=10)
    return save_figure(fig, path)
