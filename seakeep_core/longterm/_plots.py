"""PNG of long-term exceedance-probability curves with the n-year values marked."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._columns import report_units
from ..conventions import KNOT
from ..errors import InputError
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
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    if not isinstance(dist, LongTermDistribution):
        raise InputError(f"plot_long_term needs a LongTermDistribution, got {type(dist).__name__}")
    years = np.atleast_1d(np.asarray(years, dtype=float))
    extremes = dist.extreme(years).values.reshape(len(dist.responses), -1, years.size)  # (R, G, Y)
    total = dist.cycle_rate.values.reshape(len(dist.responses), -1)
    n_r, n_g = extremes.shape[:2]
    cols = min(n_r, 3)
    rows = int(np.ceil(n_r / cols))
    fig = Figure(figsize=(4.6 * cols, 3.8 * rows + 0.6), dpi=100)
    FigureCanvasAgg(fig)
    axes = np.atleast_1d(fig.subplots(rows, cols, squeeze=False)).ravel()
    for r in range(n_r):
        ax = axes[r]
        top = 1.15 * float(np.max(extremes[r]))
        levels = np.linspace(0.0, top if top > 0 else 1.0, 200)
        q = dist.exceedance_probability(levels).values.reshape(n_r, n_g, levels.size)[r]
        groups = range(n_g) if n_g <= MAX_CURVES else [int(np.argmax(extremes[r, :, -1]))]
        scale, unit = report_units(dist.units[r])
        for g in [g for g in groups if extremes[r, g, -1] > 1e-6 * extremes[r, :, -1].max()]:  # unexcited: no curve
            line, = ax.semilogy(scale * levels, np.where(q[g] > 0, q[g], np.nan), label=_label(dist, g))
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
        ax.grid(True, which="both", lw=0.3, alpha=0.6)
        if r == 0 and ax.lines:
            ax.legend(fontsize=7, loc="upper right")
    for ax in axes[n_r:]:
        ax.set_visible(False)
    fig.suptitle(title or f"Long-term exceedance ({dist.method}, {dist.attrs.get('scatter', '')}); "
                 "dots: n-year values", fontsize=10)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path)
    return path
