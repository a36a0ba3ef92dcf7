"""PNG of an SKP curve fit: the points, the three polynomial sections, the matching zones."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError
from ._fit import SkpCurve
from ._forms import FORMS
from ._transfer import SkpFit


def plot_skp_fit(fits, path, *, reference=None, title: str | None = None) -> Path:
    """Fitted SKP curves against x = ωe √(L/g), one panel per fit.

    Parameters
    ----------
    fits : SkpFit or SkpCurve, or a sequence of them
        The fits to draw.
    path : str or pathlib.Path
        PNG file to write.
    reference : callable or sequence of callables, optional
        The true curve y(x) of each panel (synthetic tests), drawn dashed.
    title : str, optional
        Figure title.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    items = list(fits) if isinstance(fits, list | tuple) else [fits]
    if not items or not all(isinstance(f, SkpFit | SkpCurve) for f in items):
        raise InputError("plot_skp_fit needs SkpFit or SkpCurve objects")
    refs = list(reference) if isinstance(reference, list | tuple) else [reference] * len(items)
    fig = Figure(figsize=(5.2 * len(items), 4.2), dpi=100)
    FigureCanvasAgg(fig)
    axes = np.atleast_1d(fig.subplots(1, len(items), squeeze=False)).ravel()
    for ax, item, ref in zip(axes, items, refs, strict=True):
        curve = item.curve if isinstance(item, SkpFit) else item
        form = FORMS[item.form][0] if isinstance(item, SkpFit) else "y"
        x = curve.x
        grid = np.linspace(x[0], x[-1], 1200)
        for k, (a, b) in enumerate(curve.zones):
            ax.axvspan(a, b, color="0.88", label="matching zones (linear blend)" if k == 0 else None)
        ax.axvline(x[curve.n1 - 1], color="0.5", lw=0.6, ls=":")
        ax.axvline(x[curve.i3 - 1], color="0.5", lw=0.6, ls=":")
        if ref is not None:
            ax.plot(grid, ref(grid), "--", color="tab:green", lw=1.2, label="true curve")
        ax.plot(grid, curve(grid), color="tab:blue", lw=1.6,
                label=f"SKP fit (σ = {curve.goodness_of_fit:.3g}, eq. 7.1)")
        ax.plot(x[1:-1], curve.y[1:-1], "o", color="tab:red", ms=4, label="input points")
        ax.plot(x[[0, -1]], curve.y[[0, -1]], "s", color="k", ms=5, label="end values (Table 6.1)")
        for xs, text in ((x[curve.n1 - 1], " point n1"), (x[curve.i3 - 1], " point i3")):
            ax.annotate(text, (xs, 0.03), xycoords=("data", "axes fraction"), fontsize=7, color="0.35",
                        ha="left", va="bottom")
        ax.set_xlabel("non-dimensional encounter frequency x = ωe √(L/g) [-]")
        ax.set_ylabel(f"{form} [-]")
        ax.grid(True, lw=0.3, alpha=0.6)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title or "SKP curve fit (seed 001, Appendix 1)", fontsize=10)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path)
    return path
