"""Fixtures for the Nemoh engine tests.

``small_sphere`` is WEC-Sim's NEMOH v3.0.2 sphere run cut to its first 20 frequencies (so the
corruption tests stay fast); ``write_nemoh`` writes a case from arrays in Nemoh's own layout
(strict) or Capytaine's imitation (lenient), for layouts the samples do not have (several bodies).
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

DOF_LINES = ("1 1. 0. 0. 0. 0. 0.", "1 0. 1. 0. 0. 0. 0.", "1 0. 0. 1. 0. 0. 0.",
             "2 1. 0. 0. 0. 0. {z}", "2 0. 1. 0. 0. 0. {z}", "2 0. 0. 1. 0. 0. {z}")
N_SMALL = 20


@pytest.fixture(scope="session")
def box_ref(data_dir) -> dict:
    """``box_barge_reference.npz`` (Capytaine 3.0.0, e^{−iωt}, SI)."""
    with np.load(data_dir / "hydro/generated/box_barge/box_barge_reference.npz") as z:
        return {k: z[k] for k in z.files}


@pytest.fixture(scope="session")
def sphere_dir(data_dir) -> Path:
    return data_dir / "hydro/real/wecsim/nemoh_v3.0.2/sphere"


def _cut(path: Path, n: int) -> None:
    """Keep the first ``n`` rows of every zone of a Nemoh .tec file (and fix ``I=``)."""
    out, count = [], None
    for line in path.read_text().splitlines():
        if line.lstrip().lower().startswith("zone"):
            out.append(re.sub(r"I=\s*\d+", f"I={n:6d}", line))
            count = 0
        elif count is not None:
            count += 1
            if count <= n:
                out.append(line)
        else:
            out.append(line)
    path.write_text("\n".join(out) + "\n")


@pytest.fixture(scope="session")
def small_sphere_template(sphere_dir, tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("small_sphere")
    for sub in ("Mesh", "Mechanics"):
        shutil.copytree(sphere_dir / sub, root / sub)
    (root / "Results").mkdir()
    for name in ("RadiationCoefficients.tec", "ExcitationForce.tec", "FKForce.tec", "DiffractionForce.tec"):
        shutil.copy(sphere_dir / "Results" / name, root / "Results" / name)
        _cut(root / "Results" / name, N_SMALL)
    cal = (sphere_dir / "Nemoh.cal").read_text().replace("1   420\t0.02\t8.4", f"1   {N_SMALL}\t0.02\t0.4")
    (root / "Nemoh.cal").write_text(cal)
    return root


@pytest.fixture
def small_sphere(small_sphere_template, tmp_path) -> Path:
    """A private copy of the 20-frequency sphere case."""
    return Path(shutil.copytree(small_sphere_template, tmp_path / "sphere"))


def write_nemoh(root: Path, ref: dict, factors=(1.0,), *, strict: bool) -> Path:
    """Write a Nemoh case for ``len(factors)`` uncoupled copies of the box barge, body k scaled by
    ``factors[k]``; strict = Nemoh v2 layout with a ``Nemoh.cal``, else Capytaine's imitation."""
    w = ref["omega"][1:-1]
    beta = ref["wave_direction_rad"]
    nb = len(factors)
    names = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    dofs = [f"b{k}__{d}" if nb > 1 else d for k in range(nb) for d in names]
    n = 6 * nb
    a, b, x = np.zeros((w.size, n, n)), np.zeros((w.size, n, n)), np.zeros((w.size, beta.size, n), complex)
    for k, f in enumerate(factors):
        s = slice(6 * k, 6 * k + 6)
        a[:, s, s], b[:, s, s] = f * ref["added_mass"][1:-1], f * ref["radiation_damping"][1:-1]
        x[:, :, s] = f * ref["excitation_force"][1:-1]
    res = root / ("Results" if strict else "")
    res.mkdir(parents=True, exist_ok=True)
    head_r = ['VARIABLES="w (rad/s)"'] + [f'"A   1{j + 1:4d}" "B   1{j + 1:4d}"' for j in range(n)] if strict \
        else ["..."] * (n + 1)
    head_x = ['VARIABLES="w (rad/s)"'] + [f'"abs(F   1{j + 1:4d})" "angle(F   1{j + 1:4d})"' for j in range(n)] \
        if strict else ["..."] * (n + 1)
    rad, exc = list(head_r), list(head_x)
    for r in range(n):  # zone = radiating DOF, columns = influenced DOF (formats.md §5.2)
        rad.append(f'Zone t="Motion of body {r // 6 + 1:4d} in DoF {r % 6 + 1:3d}",I={w.size:6d},F=POINT'
                   if strict else dofs[r])
        rad += ["  ".join(f"{v:e}" for v in [w[m], *np.ravel(np.c_[a[m, :, r], b[m, :, r]])]) for m in range(w.size)]
    for h, bt in enumerate(beta):
        exc.append(f'Zone t="Diffraction force - beta = {np.rad2deg(bt):8.3f} deg",I={w.size:6d},F=POINT'
                   if strict else f"angle={bt}")
        exc += ["  ".join(f"{v:e}" for v in [w[m], *np.ravel(np.c_[abs(x[m, h]), np.angle(x[m, h])])])
                for m in range(w.size)]
    (res / "RadiationCoefficients.tec").write_text("\n".join(rad) + "\n")
    (res / "ExcitationForce.tec").write_text("\n".join(exc) + "\n")
    for k, f in enumerate(factors):
        kh = (root / "Mesh" / (f"KH_{k}.dat" if nb > 1 else "KH.dat")) if strict else \
            root / (f"KH_{k}.dat" if nb > 1 else "KH.dat")
        kh.parent.mkdir(exist_ok=True)
        np.savetxt(kh, f * ref["hydrostatic_stiffness"], fmt="%1.6E")
    if strict:
        body = "\n".join(f"b{k}.dat\n100 50\n6\n" + "\n".join(ln.format(z=0.0) for ln in DOF_LINES) + "\n6\n"
                         + "\n".join(ln.format(z=0.0) for ln in DOF_LINES) + "\n0" for k in range(nb))
        (root / "Nemoh.cal").write_text(
            f"--- Environment ---\n1025.0 ! RHO\n9.81 ! G\n0. ! DEPTH\n0. 0. ! XEFF YEFF\n--- Bodies ---\n{nb}\n"
            f"{body}\n--- Load cases ---\n{w.size} {w[0]} {w[-1]}\n{beta.size} 0. 180.\n--- Post ---\n0 0.1 10.\n")
    return root


@pytest.fixture
def nemoh_writer():
    """:func:`write_nemoh`, for tests that need cases the samples do not have."""
    return write_nemoh
