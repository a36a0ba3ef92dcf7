"""Gantt-style chart of weather windows (PNG, matplotlib Agg canvas).

Top: one bar row per criterion (coloured by the status of its best allowed cell at each step), the
combined "all criteria" row and the windows where the operation fits. Bottom: the best utilisation over
the allowed cells against time, with the amber and red thresholds.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import InputError
from ._polar import status_of
from ._svg import COLOURS


def plot_windows(ds: xr.Dataset, path, *, title: str | None = None) -> Path:
    """Write the weather-window chart of ``ds`` (from :func:`weather_windows`) as a PNG; returns the path."""
    import matplotlib as mpl
    import matplotlib.dates as mdates
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    for name in ("fits", "criterion_best", "best_utilisation"):
        if name not in ds:
            raise InputError(f"plot_windows needs a weather_windows Dataset; {name!r} is missing")
    t = ds["time"].values.astype("datetime64[s]").astype("datetime64[us]").astype(object)
    step = ds.attrs["step_s"] / 86400.0
    x = mdates.date2num(t)
    amber = ds.attrs.get("amber_from", 0.75)
    keys = list(ds["criterion"].values)
    rows = [(k, status_of(ds["criterion_best"].values[:, i], amber)) for i, k in enumerate(keys)]
    rows.append(("all criteria", status_of(ds["best_utilisation"].values, amber)))
    fig = Figure(figsize=(12.0, 2.2 + 0.42 * (len(rows) + 1) + 2.4), dpi=110)
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, 1, height_ratios=[0.42 * (len(rows) + 1) + 0.8, 2.4], hspace=0.12)
    ax = fig.add_subplot(grid[0])
    labels = []
    for r, (label, status) in enumerate(rows):
        for code in (0, 1, 2):
            spans = [(x[i], step) for i in np.nonzero(status == code)[0]]
            ax.broken_barh(spans, (r - 0.38, 0.76), facecolors=COLOURS[code], edgecolor="none")
        labels.append(label)
    r = len(rows)
    fits = ds["fits"].values
    ax.broken_barh([(x[i], step) for i in np.nonzero(fits)[0]], (r - 0.38, 0.76), facecolors="#1565c0")
    hours = ds.attrs["duration_s"] / 3600.0
    labels.append(f"operation fits ({hours:g} h)")
    ax.set_yticks(range(len(labels)))
    ax.set_yticklabels(labels, fontsize=9)
    ax.set_ylim(len(labels) - 0.5, -0.5)
    ax.set_xlim(x[0], x[-1] + step)
    ax.xaxis.set_major_locator(mdates.DayLocator())
    ax.xaxis.set_minor_locator(mdates.HourLocator(byhour=[6, 12, 18]))
    ax.tick_params(labelbottom=False)
    ax.grid(True, axis="x", which="both", alpha=0.3)
    handles = [mpl.patches.Patch(color=COLOURS[0], label=f"below {100 * amber:.0f} %"),
               mpl.patches.Patch(color=COLOURS[1], label=f"{100 * amber:.0f}–100 %"),
               mpl.patches.Patch(color=COLOURS[2], label="above 100 % (no allowed course/speed)"),
               mpl.patches.Patch(color="#1565c0", label="window")]
    ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, fontsize=8.5, frameon=False)
    bx = fig.add_subplot(grid[1], sharex=ax)
    best = ds["best_utilisation"].values
    bx.step(np.append(x, x[-1] + step), np.append(best, best[-1]), where="post", color="black", lw=1.5,
            label="best utilisation over the allowed cells")
    bx.axhline(1.0, color=COLOURS[2], lw=1.2, ls="--")
    bx.axhline(amber, color=COLOURS[1], lw=1.2, ls="--")
    bx.set_ylabel("utilisation [-]")
    bx.set_ylim(0.0, max(1.3, float(np.nanmax(np.where(np.isfinite(best), best, 0.0))) * 1.05))
    bx.xaxis.set_major_formatter(mdates.DateFormatter("%d %b\n%H:%M"))
    bx.set_xlabel("time (UTC)")
    bx.grid(True, which="both", alpha=0.3)
    bx.legend(loc="upper right", fontsize=8.5)
    fig.suptitle(title or f"weather windows — {ds.attrs.get('criteria_pack', 'criteria')}, operation of {hours:g} h"
                 + (" at one course and speed" if ds.attrs.get("same_cell") else ""), fontsize=12)
    fig.subplots_adjust(left=0.2, right=0.98, top=0.86, bottom=0.12)
    path = Path(path)
    fig.savefig(path)
    return path
