"""PNG figures of motion RAOs (matplotlib, Agg backend; no screen needed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

ROTATIONS = ("roll", "pitch", "yaw")
#: resolution of the PNG figures [dots per inch]: sharp in a report at the figures' 6–10 inch widths
DPI = 110


def save_figure(fig, path) -> Path:
    """Write ``fig`` as PNG at :data:`DPI` with fast zlib compression (same pixels, ~4× faster)."""
    path = Path(path)
    fig.savefig(path, dpi=DPI, pil_kwargs={"compress_level": 1})
    return path


def new_figure(size):
    """A :class:`matplotlib.figure.Figure` of ``size`` (width, height) [inches] at :data:`DPI` on an Agg canvas.

    No pyplot state (no figure manager, nothing to close) and no layout engine: a layout engine
    measures every label and draws the whole figure once more on saving, which costs more than the
    drawing itself. Place the axes with :func:`set_margins` instead.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, dpi=DPI)
    FigureCanvasAgg(fig)
    return fig


def set_margins(fig, *, left: float, right: float, bottom: float, top: float, wgap: float = 0.0,
                hgap: float = 0.0, rows: int = 1, cols: int = 1) -> None:
    """Place a grid of ``rows`` × ``cols`` subplots by margins and gaps in inches (not figure fractions).

    ``left``/``right``/``bottom``/``top`` [in] are the room left for tick labels, axis labels, titles
    and legends; ``wgap``/``hgap`` [in] the room between panels. Inches keep the room for a label the
    same whatever the figure's size.
    """
    width, height = fig.get_size_inches()
    panel_w = (width - left - right - (cols - 1) * wgap) / cols
    panel_h = (height - bottom - top - (rows - 1) * hgap) / rows
    fig.subplots_adjust(left=left / width, right=1.0 - right / width, bottom=bottom / height, top=1.0 - top / height,
                        wspace=wgap / panel_w if cols > 1 else None, hspace=hgap / panel_h if rows > 1 else None)


def extent_inches(fig, artist) -> tuple[float, float]:
    """Width and height [in] of an artist (a legend, a text) as it will be drawn: for placing it."""
    box = artist.get_window_extent(fig.canvas.get_renderer())
    return box.width / fig.dpi, box.height / fig.dpi


_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def power_of_ten_label(value: float, _position=None) -> str:
    """Tick label ``10⁻⁶`` of a log axis in plain Unicode (no mathtext: its parser costs ~0.1 s a label).

    For ``matplotlib.ticker.FuncFormatter``; a value that is not a power of ten gets no label.
    """
    if not value > 0:
        return ""
    exponent = np.log10(value)
    if abs(exponent - round(exponent)) > 1e-9:
        return ""
    return "10" + str(round(exponent)).translate(_SUPERSCRIPTS)


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def _amplitude(values: np.ndarray, dof: str) -> tuple[np.ndarray, str]:
    if dof in ROTATIONS:
        return np.rad2deg(np.abs(values)), "deg/m"
    return np.abs(values), "m/m"


def _heading_indices(rao, headings_deg):
    h = np.rad2deg(rao.heading)
    if headings_deg is None:
        wanted = [b for b in (0, 45, 90, 135, 180) if np.any(np.isclose(h, b))] or list(h[:: max(1, h.size // 5)])
    else:
        wanted = list(np.atleast_1d(headings_deg))
    return [int(np.argmin(np.abs((h - b + 180) % 360 - 180))) for b in wanted]


def resonance_omegas(rao, dof: str, heading_index: int, speed_index: int, *, encounter=None) -> np.ndarray:
    """Wave frequencies ω [rad/s] at which |ωe(ω)| equals the DOF's natural frequency (empty if none).

    At zero speed the natural frequency itself; at forward speed every root on the RAO's ω range (in
    following seas there may be two). ``encounter`` [rad/s], shape (omega, heading, speed), is
    ``rao.encounter_omega.values`` if the caller already has it (it is computed on each access).
    """
    tn = rao.natural_periods.get(dof, np.nan)
    if not np.isfinite(tn):
        return np.empty(0)
    encounter = rao.encounter_omega.values if encounter is None else encounter
    f = np.abs(encounter[:, heading_index, speed_index]) - 2 * np.pi / tn
    w = rao.omega
    i = np.flatnonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)  # strict sign changes; roots on a node once
    return np.sort(np.concatenate([w[f == 0], w[i] - f[i] * (w[i + 1] - w[i]) / (f[i + 1] - f[i])]))


def _mark_peaks(ax, rao, dof, j, speed_index, values, color, encounter=None) -> None:
    """Small markers on the amplitude curve where the encounter frequency is the natural frequency.

    ``encounter`` is ``rao.encounter_omega.values`` when the caller has it (it is computed per call).
    """
    w = resonance_omegas(rao, dof, j, speed_index, encounter=encounter)
    if w.size:  # one artist for all the markers of a curve
        ax.plot(2 * np.pi / w, np.interp(w, rao.omega, _amplitude(values, dof)[0]), "v", color=color, ms=5,
                mec="k", mew=0.5, ls="none")


def plot_rao(rao, path, *, dofs=("heave", "roll", "pitch"), headings_deg=None, speed_index: int = 0,
             title: str | None = None) -> Path:
    """Amplitude and phase of motion RAOs against wave period, one column per DOF.

    Parameters
    ----------
    rao : MotionRAO
        The RAOs to draw.
    path : str or Path
        PNG file to write.
    dofs : sequence of str
        DOFs to draw (rotations in deg/m, translations in m/m).
    headings_deg : sequence of float, optional
        Wave headings [deg] to draw; default 0, 45, 90, 135, 180 where present.
    speed_index : int
        Which speed of the RAO to draw.

    The natural periods (``rao.natural_periods``) are marked by a dotted line with their value, and each
    amplitude curve by a small triangle where its encounter frequency equals the natural frequency
    (:func:`resonance_omegas`; at forward speed this moves with heading). :func:`plot_rao_speeds`
    draws one such figure per speed faster.
    """
    return plot_rao_speeds(rao, {speed_index: path}, dofs=dofs, headings_deg=headings_deg,
                           titles=None if title is None else {speed_index: title})[0]


def plot_rao_speeds(rao, paths, *, dofs=("heave", "roll", "pitch"), headings_deg=None, titles=None) -> list[Path]:
    """:func:`plot_rao` for several speeds: ``paths`` maps a speed index to its PNG file.

    The axes, labels, ticks and legend are built once and only the curves are redrawn per speed (the
    axes cost more than the curves). ``titles`` optionally maps a speed index to its title. Returns the
    files written, in the order of ``paths``.
    """
    import matplotlib as mpl
    from matplotlib.lines import Line2D

    # fixed margins (no layout engine: measuring every label costs more than drawing the figure)
    fig = new_figure((3.3 * len(dofs), 5.6))
    axes = fig.subplots(2, len(dofs), sharex=True, squeeze=False,
                        gridspec_kw={"left": 0.25 / len(dofs), "right": 0.985, "top": 0.9, "bottom": 0.21,
                                     "wspace": 0.36, "hspace": 0.1})
    period = 2 * np.pi / rao.omega
    indices = _heading_indices(rao, headings_deg)
    cycle = mpl.rcParams["axes.prop_cycle"].by_key()["color"]
    colors = [cycle[k % len(cycle)] for k in range(len(indices))]
    for col, dof in enumerate(dofs):
        tn = rao.natural_periods.get(dof, np.nan)
        if np.isfinite(tn) and tn < min(30.0, period.max()):
            axes[0, col].axvline(tn, color="0.4", ls=":", lw=1, label="_tn")
            axes[0, col].annotate(f"Tₙ = {tn:.1f} s", (tn, 1.0), xycoords=("data", "axes fraction"),
                                  xytext=(3, -12), textcoords="offset points", fontsize=8, color="0.3")
        axes[0, col].set_title(dof, fontsize=10, y=1.0)
        axes[0, col].set_ylabel(f"amplitude [{_amplitude(np.zeros(1), dof)[1]}]")
        axes[1, col].set_ylabel("phase [deg] (where ≥ 1 % of peak)", fontsize=8)
        axes[1, col].set_xlabel("wave period [s]")
        axes[1, col].set_ylim(-180, 180)
        axes[1, col].set_yticks(np.arange(-180, 181, 90))
        axes[1, col].set_xlim(0, min(30.0, period.max()))
        for ax in axes[:, col]:
            ax.grid(True, alpha=0.3)
            ax.tick_params(labelsize=8)
    handles = [Line2D([], [], lw=1.2, color=c) for c in colors]
    handles.append(Line2D([], [], marker="v", ls="none", color="0.6", mec="k", mew=0.5, ms=5))
    labels = [f"β = {np.rad2deg(rao.heading[j]):.0f}°" for j in indices] + ["|ωe| = ωn"]
    fig.legend(handles, labels, loc="lower center", ncols=len(labels), fontsize=8, frameon=False,
               title="wave heading (180° head seas)", title_fontsize=8)
    encounter = rao.encounter_omega.values
    written = []
    for speed_index, path in paths.items():
        curves = _draw_rao_curves(axes, rao, dofs, indices, colors, speed_index, encounter)
        speed = rao.speed[speed_index]
        title = (titles or {}).get(speed_index) or f"Motion RAOs at U = {speed:.2f} m/s ({speed / 0.514444:.1f} kn)"
        suptitle = fig.suptitle(title, fontsize=10, y=0.975)
        written.append(save_figure(fig, path))
        for artist in [*curves, suptitle]:
            artist.remove()
    return written


def _draw_rao_curves(axes, rao, dofs, indices, colors, speed_index, encounter) -> list:
    """The amplitude, phase and resonance-marker artists of one speed (returned, to be removed after saving)."""
    period = 2 * np.pi / rao.omega
    for col, dof in enumerate(dofs):
        all_values = rao.data.sel(dof=dof).values[:, :, speed_index]
        floor = 0.01 * np.abs(all_values).max()  # phases of responses below 1 % of the peak are noise: not drawn
        for j, color in zip(indices, colors, strict=True):
            values = all_values[:, j]
            axes[0, col].plot(period, _amplitude(values, dof)[0], lw=1.2, color=color)
            shown = np.abs(values) >= floor
            axes[1, col].plot(period[shown], np.rad2deg(np.angle(values[shown])), ".", ms=2, color=color)
            _mark_peaks(axes[0, col], rao, dof, j, speed_index, values, color, encounter)
        axes[0, col].relim()  # the amplitude scale of this speed (the limits of a previous one forgotten)
        axes[0, col].autoscale_view(scalex=False)
    return [line for ax in axes.flat for line in ax.lines if line.get_label() != "_tn"]


def plot_rao_comparison(raos: dict, path, *, dof: str = "roll", heading=None, speed_index: int = 0) -> Path:
    """Amplitude of one DOF for several labelled MotionRAOs (e.g. before/after tuning) at one heading [rad]."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for label, rao in raos.items():
        j = int(np.argmin(np.abs(np.angle(np.exp(1j * (rao.heading - (np.pi / 2 if heading is None
                                                                        else heading)))))))
        amp, unit = _amplitude(rao.data.sel(dof=dof).values[:, j, speed_index], dof)
        ax.plot(2 * np.pi / rao.omega, amp, label=f"{label} (β = {np.rad2deg(rao.heading[j]):.0f}°)")
    ax.set_xlabel("wave period [s]")
    ax.set_ylabel(f"{dof} amplitude [{unit}]")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return Path(path)


def land_grid(is_land, lat_range, lon_range, *, max_points: int = 600):
    """(lon, lat, mask) of ``is_land(lat, lon)`` [deg → bool] on a regular grid for drawing land on a map.

    The step is 0.04° or coarser so that no axis has more than ``max_points`` samples.
    """
    step = max(0.04, (lat_range[1] - lat_range[0]) / max_points, (lon_range[1] - lon_range[0]) / max_points)
    lat = np.clip(np.arange(lat_range[0], lat_range[1] + step / 2, step), -90.0, 90.0)
    lon = np.arange(lon_range[0], lon_range[1] + step / 2, step)
    glat, glon = np.meshgrid(lat, lon, indexing="ij")
    wrapped = (glon + 180.0) % 360.0 - 180.0
    return lon, lat, np.asarray(is_land(glat.ravel(), wrapped.ravel()), dtype=bool).reshape(glat.shape)


def draw_land(ax, grid, *, zorder: float = 1.5) -> None:
    """Fill the land of :func:`land_grid` in grey with a dark coastline (nothing for ``None`` or all sea)."""
    if grid is None:
        return
    lon, lat, mask = grid
    if not mask.any():
        return
    ax.contourf(lon, lat, mask.astype(float), levels=[0.5, 1.5], colors=["0.72"], zorder=zorder)
    ax.contour(lon, lat, mask.astype(float), levels=[0.5], colors=["0.25"], linewidths=0.6, zorder=zorder)
