"""Fixtures for the WAMIT engine tests: the box-barge reference arrays and a WAMIT-format writer.

The writer produces files in WAMIT's own convention (I = influenced DOF, J = radiating DOF,
e^{+iωt}, non-dimensional with ULEN = L per the WAMIT manual ch. 4 / formats.md §4.4) from the
Capytaine reference arrays, so tests can exercise options the sample files do not have.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

ROT = np.arange(6) >= 3
K_AB = 3 + ROT[:, None].astype(int) + ROT[None, :]
K_C = 2 + ROT[:, None].astype(int) + ROT[None, :]
K_F = 2 + ROT.astype(int)


@pytest.fixture(scope="session")
def box_dir(data_dir) -> Path:
    """The generated Capytaine box barge (formats.md §11)."""
    return data_dir / "hydro" / "generated" / "box_barge"


@pytest.fixture(scope="session")
def box_ref(box_dir) -> dict:
    """``box_barge_reference.npz``: dimensional SI arrays in Capytaine's e^{−iωt} convention."""
    with np.load(box_dir / "box_barge_reference.npz") as z:
        return {k: z[k] for k in z.files}


def write_wamit(folder: Path, ref: dict, *, stem: str = "barge", ulen: float = 1.0, iperout: int = 1,
                header: bool = False, drop_below: float = 0.0) -> Path:
    """Write ``stem.1/.3/.hst`` from the reference arrays; returns the ``.1`` path.

    ``drop_below`` omits entries whose non-dimensional magnitude is below it, as WAMIT does.
    """
    rho, g = float(ref["rho"]), float(ref["g"])
    omega = ref["omega"]
    first = {1: lambda w: 2 * np.pi / w, 2: lambda w: w, 3: lambda w: w**2 * ulen / g}[iperout]
    lines1, lines3, lines_h = [], [], []
    for n, w in enumerate(omega):
        per = -1.0 if w == 0 else 0.0 if np.isinf(w) else first(w)
        a = ref["added_mass"][n] / (rho * ulen**K_AB)
        b = ref["radiation_damping"][n] / (rho * w * ulen**K_AB) if np.isfinite(w) and w > 0 else None
        for i in range(6):
            for j in range(6):
                if abs(a[i, j]) < drop_below and (b is None or abs(b[i, j]) < drop_below):
                    continue
                tail = "" if b is None else f" {b[i, j]: .6E}"
                lines1.append(f"{per: .6E} {i + 1:5d} {j + 1:5d} {a[i, j]: .6E}{tail}")
        if b is None:
            continue
        for h, beta in enumerate(ref["wave_direction_rad"]):
            x = np.conj(ref["excitation_force"][n, h]) / (rho * g * ulen**K_F)
            for i in range(6):
                lines3.append(f"{per: .6E} {np.rad2deg(beta): .6E} {i + 1:5d} {abs(x[i]): .6E} "
                              f"{np.rad2deg(np.angle(x[i])): .6E} {x[i].real: .6E} {x[i].imag: .6E}")
    c = ref["hydrostatic_stiffness"] / (rho * g * ulen**K_C)
    lines_h = [f"{i + 1:5d} {j + 1:5d} {c[i, j]: .6E}" for i in range(6) for j in range(6)]
    head = [" WAMIT Numeric Output -- Filename  test  01-Jan-2020  00:00:00"] if header else []
    for suffix, lines in ((".1", lines1), (".3", lines3), (".hst", lines_h)):
        (folder / f"{stem}{suffix}").write_text("\n".join(head + lines) + "\n")
    return folder / f"{stem}.1"


@pytest.fixture
def wamit_writer():
    """:func:`write_wamit`, for tests that need WAMIT files with particular options."""
    return write_wamit
