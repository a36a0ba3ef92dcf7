"""Figure of examples/vessels/barge/README.md: the barge database's heave, roll and pitch damping and excitation.

Radiation damping B33, B44, B55 and excitation |F3|, |F4|, |F5| (three headings; roll and pitch vanish by
symmetry in head and beam seas respectively and are not drawn on the log scale) against ω, with the band join
(2.5 m panels below 1.6 rad/s, 1.2 m above), the box's irregular frequencies (which the lid removes) and, if
given, the values of a coarser mesh at a few frequencies (the convergence check of the README).

    python docs/figures/barge_hydro.py [DATABASE.nc [COARSE.nc [OUT.png]]]
    # defaults: examples/vessels/barge/barge.nc, no coarse points, docs/figures/barge_hydro.png
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from seakeep_core import HydroDB

ROOT = Path(__file__).resolve().parents[2]
DOFS = (("heave", 2, 1e6, "MN·s/m", "MN/m"), ("roll", 3, 1e9, "GN·m·s/rad", "MN·m/m"),
        ("pitch", 4, 1e9, "GN·m·s/rad", "MN·m/m"))
HEADINGS_DEG = (180.0, 135.0, 90.0)


def irregular_frequencies(length, beam, draft, g, omega_max):
    """Interior Dirichlet eigenfrequencies of a box [rad/s]: ω² = g k coth(kT), k = π√((m/L)² + (n/B)²)."""
    m, n = np.meshgrid(np.arange(1, 60), np.arange(1, 60))
    k = np.pi * np.hypot(m / length, n / beam).ravel()
    omega = np.sqrt(g * k / np.tanh(k * draft))
    return np.unique(np.round(omega[omega <= omega_max], 4))


def main(database, coarse=None, out=ROOT / "docs" / "figures" / "barge_hydro.png"):
    db = HydroDB.from_netcdf_dataset(xr.open_dataset(database))
    ds, omega = db.dataset, db.omega
    coarse_ds = HydroDB.from_netcdf_dataset(xr.open_dataset(coarse)).dataset if coarse else None
    fig, axes = plt.subplots(2, 3, figsize=(11, 6.2), sharex=True, layout="constrained")
    irregular = irregular_frequencies(db.attr("lpp"), db.attr("beam"), db.attr("draft"), db.g, omega.max())
    colours = ("tab:blue", "tab:orange", "tab:green")
    for col, (name, k, scale, b_unit, f_unit) in enumerate(DOFS):
        ax = axes[0, col]
        ax.plot(omega, ds["radiation_damping"].values[0, :, k, k] / scale, ".-", ms=3, lw=1, color="k",
                label="database")
        if coarse_ds is not None:
            ax.plot(coarse_ds.omega, coarse_ds["radiation_damping"].values[0, :, k, k] / scale, "s", mfc="none",
                    color="tab:red", ms=6, label="coarser mesh (1.5 m)")
        ax.set_title(f"{name} damping B{k + 1}{k + 1}")
        ax.set_ylabel(f"B{k + 1}{k + 1} [{b_unit}]")
        ax = axes[1, col]
        for heading, colour in zip(HEADINGS_DEG, colours, strict=True):
            j = int(np.argmin(np.abs(np.rad2deg(db.heading) - heading)))
            ax.plot(omega, np.abs(ds["excitation"].values[0, :, j, k]) / 1e6, ".-", ms=3, lw=1, color=colour,
                    label=f"{heading:.0f}°")
            if coarse_ds is not None:
                jc = int(np.argmin(np.abs(np.rad2deg(coarse_ds.heading.values) - heading)))
                ax.plot(coarse_ds.omega, np.abs(coarse_ds["excitation"].values[0, :, jc, k]) / 1e6, "s",
                        mfc="none", ms=6, color=colour)
        ax.set_title(f"{name} excitation |F{k + 1}|")
        ax.set_ylabel(f"|F{k + 1}| [{f_unit}]")
        ax.set_xlabel("wave frequency ω [rad/s]")
    for ax in axes.ravel():
        ax.axvline(1.6, color="grey", ls="--", lw=0.8)
        ax.plot(irregular, np.zeros_like(irregular), "|", color="tab:purple", ms=6,
                transform=ax.get_xaxis_transform())
        ax.grid(alpha=0.3, which="both")
        ax.set_xlim(0, omega.max() * 1.02)
        ax.set_yscale("log")  # the short-wave band is 2-3 decades below the peaks; spikes would show
        top = max(line.get_ydata().max() for line in ax.get_lines() if len(line.get_ydata()) > 5)
        ax.set_ylim(top * 1e-4, top * 2)
    axes[0, 0].plot([], [], "|", color="tab:purple", label="irregular frequencies\n(removed by the lid)")
    axes[0, 0].plot([], [], "--", color="grey", lw=0.8, label="band join: 2.5 m | 1.2 m panels")
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[1, 0].legend(title="wave heading", fontsize=7, title_fontsize=7, loc="upper right")
    fig.suptitle("Barge 150 × 40 × 6 m: Capytaine database (zero speed, per unit wave amplitude; "
                 "heading 180° = head seas)", fontsize=10)
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    args = sys.argv[1:]
    main(args[0] if args else ROOT / "examples" / "vessels" / "barge" / "barge.nc",
         args[1] if len(args) > 1 else None, *(Path(a) for a in args[2:3]))
