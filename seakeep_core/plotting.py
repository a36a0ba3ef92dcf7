"""PNG figures of motion RAOs (matplotlib, Agg backend; no screen needed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

ROTATIONS = ("roll", "pitch", "yaw")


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


def resonance_omegas(rao, dof: str, heading_index: int, speed_index: int) -> np.ndarray:
    """Wave frequencies ω [rad/s] at which |ωe(ω)| equals the DOF's natural frequency (empty if none).

    At zero speed the natural frequency itself; at forward speed every root on the RAO's ω range (in
    following seas there may be two).
    """
    tn = rao.natural_periods.get(dof, np.nan)
    if not np.isfinite(tn):
        return np.empty(0)
    f = np.abs(rao.encounter_omega.values[:, heading_index, speed_index]) - 2 * np.pi / tn
    w = rao.omega
    i = np.flatnonzero(np.sign(f[:-1]) * np.sign(f[1:]) <= 0)
    i = i[f[i] != f[i + 1]]
    return w[i] - f[i] * (w[i + 1] - w[i]) / (f[i + 1] - f[i])


def _mark_peaks(ax, rao, dof, j, speed_index, values, color) -> None:
    """A small marker on the amplitude curve where the encounter frequency is the natural frequency."""
    for w in resonance_omegas(rao, dof, j, speed_index):
        amp = np.interp(w, rao.omega, _amplitude(values, dof)[0])
        ax.plot(2 * np.pi / w, amp, "v", color=color, ms=5, mec="k", mew=0.5)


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
    (:func:`resonance_omegas`; at forward speed this moves with heading).
    """
    plt = _pyplot()
    fig, axes = plt.subplots(2, len(dofs), figsize=(4.2 * len(dofs), 6.4), sharex=True, squeeze=False)
    period = 2 * np.pi / rao.omega
    for col, dof in enumerate(dofs):
        for j in _heading_indices(rao, headings_deg):
            values = rao.data.sel(dof=dof).values[:, j, speed_index]
            amp, unit = _amplitude(values, dof)
            label = f"β = {np.rad2deg(rao.heading[j]):.0f}°"
            line, = axes[0, col].plot(period, amp, label=label)
            axes[1, col].plot(period, np.rad2deg(np.angle(values)), ".", ms=3, label=label)
            _mark_peaks(axes[0, col], rao, dof, j, speed_index, values, line.get_color())
        tn = rao.natural_periods.get(dof, np.nan)
        if np.isfinite(tn) and tn < min(30.0, period.max()):
            axes[0, col].axvline(tn, color="0.4", ls=":", lw=1)
            axes[0, col].annotate(f"$T_n$ = {tn:.1f} s", (tn, 1.0), xycoords=("data", "axes fraction"),
                                  xytext=(3, -12), textcoords="offset points", fontsize=8, color="0.3")
        axes[0, col].set_title(dof)
        axes[0, col].set_ylabel(f"amplitude [{unit}]")
        axes[1, col].set_ylabel("phase [deg]")
        axes[1, col].set_xlabel("wave period [s]")
        axes[1, col].set_ylim(-180, 180)
        axes[1, col].set_xlim(0, min(30.0, period.max()))
        for ax in axes[:, col]:
            ax.grid(True, alpha=0.3)
    axes[0, 0].plot([], [], "v", color="0.6", mec="k", mew=0.5, ms=5, label="|ωe| = ωn")
    axes[0, 0].legend(fontsize=8)
    speed = rao.speed[speed_index]
    fig.suptitle(title or f"Motion RAOs at U = {speed:.2f} m/s ({speed / 0.514444:.1f} kn)")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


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
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
