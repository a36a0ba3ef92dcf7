"""Atomic output folders and the tables a run writes."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from .._columns import column, rao_units, report_units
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
    """Write rows (iterables of values) under a header; floats with 6 significant digits.

    Each header names its unit (``roll_rms_deg``) or is a label (see :mod:`seakeep_core._columns`).
    """
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        for row in rows:
            writer.writerow([f"{v:.6g}" if isinstance(v, float | np.floating) else v for v in row])
    return path


def write_float_csv(path: Path, header: list[str], columns) -> Path:
    """Write equal-length float columns under a header: the same bytes as :func:`write_csv` (6 significant
    digits, csv's ``\\r\\n`` line ends), formatted a row at a time (~3× faster for large tables)."""
    columns = [np.asarray(c, float).tolist() for c in columns]
    row = ",".join(["%.6g"] * len(columns)) + "\r\n"
    with open(path, "w", newline="", encoding="utf-8") as fh:
        csv.writer(fh).writerow(header)
        fh.write("".join(row % values for values in zip(*columns, strict=True)))
    return path


def write_rao_table(path: Path, motions) -> Path:
    """RAO table, one row per (speed, heading, ω) and two columns per DOF.

    Columns: ``period_s``, ``omega_rad_per_s``, ``heading_deg``, ``speed_kn``, then for each DOF
    ``<dof>_amplitude_m_per_m`` (translations) or ``<dof>_amplitude_deg_per_m`` (rotations) and
    ``<dof>_phase_deg``.
    """
    data = motions.data.transpose("speed", "heading", "omega", "dof")
    grid = np.meshgrid(motions.speed, motions.heading, motions.omega, indexing="ij")
    u, beta, w = (g.ravel() for g in grid)
    values = data.values.reshape(-1, data.sizes["dof"])
    header = ["period_s", "omega_rad_per_s", "heading_deg", "speed_kn"]
    columns = [2 * np.pi / w, w, np.rad2deg(beta), ms_to_knots(u)]
    for d, dof in enumerate(data["dof"].values):
        scale, unit = rao_units(dof in ROTATIONS)
        header += [column(f"{dof}_amplitude", unit), f"{dof}_phase_deg"]
        columns += [scale * np.abs(values[:, d]), np.rad2deg(np.angle(values[:, d]))]
    return write_float_csv(path, header, columns)


def write_statistics_table(path: Path, statistics: dict, units: dict, ship_headings, speeds) -> Path:
    """Short-term statistics, one row per (sea state, ship heading, speed), four columns per response.

    ``statistics`` maps (sea state name, response label) to a :class:`~seakeep_core.Statistics` over
    (ship_heading, speed); ``units`` maps a response label to its SI unit. Columns: ``sea_state``,
    ``ship_heading_deg``, ``speed_kn``, then ``<label>_rms_<u>``, ``<label>_significant_<u>``,
    ``<label>_mpe_<u>`` (u the report unit: deg for rad, g for m/s², …) and ``<label>_tz_s``.
    """
    ship_headings, speeds = np.asarray(ship_headings, float), np.asarray(speeds, float)
    seas = list(dict.fromkeys(sea for sea, _ in statistics))
    labels = list(dict.fromkeys(label for _, label in statistics))
    header = ["sea_state", "ship_heading_deg", "speed_kn"]
    for label in labels:
        unit = report_units(units[label])[1]
        header += [column(f"{label}_{name}", unit) for name in ("rms", "significant", "mpe")]
        header.append(f"{label}_tz_s")
    shape = (ship_headings.size, speeds.size)
    psi, u = (g.ravel() for g in np.meshgrid(np.rad2deg(ship_headings), ms_to_knots(speeds), indexing="ij"))
    rows = []
    for sea in seas:
        columns = [psi, u]
        for label in labels:
            stats, scale = statistics[(sea, label)], report_units(units[label])[0]
            rms = np.asarray(stats.rms, float).reshape(shape).ravel()
            mpe = np.asarray(stats.mpe, float).reshape(shape).ravel()
            columns += [scale * rms, 2 * scale * rms, scale * mpe, np.asarray(stats.tz, float).reshape(shape).ravel()]
        rows += [(sea, *values) for values in zip(*(c.tolist() for c in columns), strict=True)]
    return write_csv(path, header, rows)


def write_motions_netcdf(path: Path, motions) -> Path:
    """The complex RAOs as netCDF (real and imaginary parts as two variables)."""
    data = motions.data
    attrs = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in data.attrs.items()
             if isinstance(v, str | float | int | np.ndarray)}
    units = data.attrs.get("units", "m/m (translations), rad/m (rotations)")
    ds = data.real.to_dataset(name="rao_re")
    ds["rao_im"] = data.imag
    ds["rao_re"].attrs = {"units": units, "long_name": "motion RAO, real part"}
    ds["rao_im"].attrs = {"units": units, "long_name": "motion RAO, imaginary part"}
    ds.attrs.update({k: (np.asarray(v) if isinstance(v, list) else v) for k, v in attrs.items()})
    ds.to_netcdf(path, engine="h5netcdf")
    return path
