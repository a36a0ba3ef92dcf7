"""Fixtures for the Sesam G-file tests: the real Wadam sample and a test-only G-file writer.

The writer emits the formatted-SIF layout of formats.md §2.1–2.2 (E16.8 fields, four per line,
NFIELD first, one non-data line with a negative first number before some record groups, as in
the Wadam sample) so that WASIM-labelled files, several body conditions, unit systems and
corruptions can be exercised without a WASIM licence.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest


def _record(name: str, values) -> list[str]:
    values = [float(v) for v in values]
    lines = []
    for start in range(0, len(values), 4):
        prefix = name.ljust(8) if start == 0 else " " * 8
        lines.append(prefix + "".join(f"{v:16.8E}" for v in values[start:start + 4]))
    return lines


def write_gfile(path: Path, *, omega, heading, added_mass, damping, stiffness, excitation, mass=None,
                motion=None, g=9.81, rho=1025.0, depth=None, producer="SESAM WADAM", conditions=(1,),
                cog=(0.0, 0.0, 0.0), volume=1.0) -> Path:
    """Write a formatted G-file in the file units given (no conversion is done here).

    ``added_mass``, ``damping``: (n_omega, 6, 6) [influenced, radiating]; ``excitation``, ``motion``:
    (n_omega, n_heading, 6) complex, e^{+iωt}; ``heading`` [rad]. Every body condition in
    ``conditions`` (IBCOND = IBODY) gets the same data.
    """
    omega, heading = np.asarray(omega, float), np.asarray(heading, float)
    lines = _record("IDENT", [1, 1, 0, 0]) + _record("DATE", [1, 0, 4, 72])
    lines += ["        DATE:     01-JAN-2024         TIME:         00:00:00",
              f"        PROGRAM:  {producer:<20}VERSION:      test",
              "        COMPUTER: test", "        USER:     seakeep tests"]
    for ib in conditions:
        lines += _record("WBODCON", [7, ib, ib, 1, 1, 1, 0.0])
    cases = [(j, i) for j in range(heading.size) for i in range(omega.size)]  # direction-major (Wadam)
    for iwres, (j, i) in enumerate(cases, start=1):
        lines += _record("WDRESREF", [10, iwres, 1, 2, 1, iwres, heading[j], 2, iwres, omega[i]])
    lines += _record("WGLOBDEF", [-4, 0, 1, 0])
    lines += _record("WGLOBDEF", [5, g, rho, 1, depth] if depth is not None else [4, g, rho, 0])
    for ib in conditions:
        lines += _record("WBODY", [32, ib, 10.0, rho * volume, 0.0, 0.0, volume, *cog, *cog, 0, 0, 0,
                                   *np.eye(4).ravel()])
    for name, data in (("W1EXFORC", excitation), ("W1MOTION", motion)):
        if data is None:
            continue
        lines += _record(name, [-4, 2, 1, len(cases)])
        for ib in conditions:
            for iwres, (j, i) in enumerate(cases, start=1):
                pairs = np.column_stack([data[i, j].real, data[i, j].imag]).ravel()
                lines += _record(name, [16, ib, iwres, 1, *pairs])
    imatrx = 0
    for ib in conditions:
        fixed = [(11, mass), (31, stiffness)] if mass is not None else [(31, stiffness)]
        for imtyp, mat in fixed:
            imatrx += 1
            lines += _record("W1MATRIX", [42, imatrx, ib, ib, 0, imtyp, *np.asarray(mat).ravel()])
        for imtyp, mats in ((12, added_mass), (21, damping)):
            for i in range(omega.size):
                imatrx += 1
                lines += _record("W1MATRIX", [42, imatrx, ib, ib, 1 + i, imtyp, *mats[i].ravel()])
    lines.append("IEND                1.00            0.00            0.00            0.00")
    Path(path).write_text("\r\n".join(lines) + "\r\n", encoding="latin-1")
    return Path(path)


@pytest.fixture(scope="session")
def gfile_writer():
    """The test-only G-file writer :func:`write_gfile`."""
    return write_gfile


@pytest.fixture(scope="session")
def slowdrift(data_dir) -> Path:
    """The real Wadam 9.0-04 G-file from freesif's test data (formats.md §2.5)."""
    return data_dir / "hydro" / "real" / "freesif" / "slowdrift_G1.SIF"


@pytest.fixture(scope="session")
def box_barge(data_dir) -> dict:
    """Capytaine box-barge reference arrays converted to seakeep's e^{+iωt} convention (finite ω only)."""
    ref = np.load(data_dir / "hydro" / "generated" / "box_barge" / "box_barge_reference.npz")
    finite = np.isfinite(ref["omega"]) & (ref["omega"] > 0)
    rao_index = np.searchsorted(ref["rao_omega"], ref["omega"][finite])
    return {"omega": ref["omega"][finite], "heading": ref["wave_direction_rad"],
            "added_mass": ref["added_mass"][finite], "damping": ref["radiation_damping"][finite],
            "excitation": np.conj(ref["excitation_force"][finite]), "motion": np.conj(ref["rao"][rao_index]),
            "stiffness": ref["hydrostatic_stiffness"], "mass": ref["inertia_matrix"],
            "rho": float(ref["rho"]), "g": float(ref["g"])}
