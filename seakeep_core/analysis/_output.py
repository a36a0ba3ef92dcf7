"""Atomic output folders and the tables a run writes."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from .._outdir import output_directory
from ..conventions import ms_to_knots
from ..plotting import ROTATIONS


def atomic_directory(target: Path, *, overwrite: bool = False, command: str = "seakeep"):
    """Yield a temporary folder beside ``target``; move it into place only if the block succeeds.

    Kept for compatibility: the same as :func:`seakeep_core._outdir.output_directory` (an existing
    ``target`` is replaced only if seakeep wrote it, or with ``overwrite=True``).
    """
    return output_directory(target, overwrite=overwrite, command=command)


def write_csv(path: Path, header: list[str], rows) -> Path:
    """Write rows (iterables of values) under a header; floats with 6 significant digits."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        for row in rows:
            writer.writerow([f"{v:.6g}" if isinstance(v, float | np.floating) else v for v in row])
    return path


def write_rao_table(path: Path, motions) -> Path:
    """Long-format RAO table: period, ω, heading, speed, DOF, amplitude (m/m or deg/m), phase (deg)."""
    data = motions.data
    rows = []
    for s, u in enumerate(motions.speed):
        for j, beta in enumerate(motions.heading):
            for i, w in enumerate(motions.omega):
                for d, dof in enumerate(data["dof"].values):
                    x = complex(data.values[i, j, s, d])
                    amp = np.rad2deg(abs(x)) if dof in ROTATIONS else abs(x)
                    rows.append((float(2 * np.pi / w), float(w), float(np.rad2deg(beta)),
                                 float(ms_to_knots(u)), dof, float(amp), float(np.rad2deg(np.angle(x)))))
    return write_csv(path, ["period_s", "omega_rad_s", "heading_deg", "speed_kn", "dof", "amplitude",
                            "phase_deg"], rows)


def write_motions_netcdf(path: Path, motions) -> Path:
    """The complex RAOs as netCDF (real and imaginary parts as two variables)."""
    data = motions.data
    attrs = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in data.attrs.items()
             if isinstance(v, str | float | int | np.ndarray)}
    ds = data.real.to_dataset(name="rao_re")
    ds["rao_im"] = data.imag
    ds.attrs.update({k: (np.asarray(v) if isinstance(v, list) else v) for k, v in attrs.items()})
    ds.to_netcdf(path, engine="h5netcdf")
    return path
