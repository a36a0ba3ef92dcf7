"""AQWA 2020 R1 ``.AH1`` against WAMIT 7.2 on the same bodies (WEC-Sim BEMIO examples, Apache-2.0).

Sources: ``shared/data/hydro/real/wecsim/aqwa/{sphere,cylinder}/*.AH1`` and
``shared/data/hydro/real/wecsim/wamit/{sphere,cylinder}/`` (``.1``, ``.3``, ``.hst``; WAMIT
non-dimensional with ULEN = 1, e^{+iωt}, phases leading). Both sphere runs: R = 5 m floating
sphere, 50 m depth, reference point (0, 0, −2) m (AQWA CoG; WAMIT XBODY); both cylinder runs:
3 m depth, reference point at the origin. (The Capytaine cylinder is at 50 m depth and is *not*
comparable.) The WAMIT values are parsed here by a 20-line reader and dimensionalised with AQWA's
ρ = 1025 kg/m³ and g = 9.807 m/s², then interpolated linearly onto AQWA's frequencies (WAMIT's grid
is 0.02 / 0.04 rad/s, fine enough for < 0.1 % interpolation error away from resonances).

The solvers' mutual differences (measured here, AQWA low-order panels vs WAMIT higher-order
geometry; AQWA's displaced volume is 260.56 m³, 0.5 % below the exact 261.8 m³), as a fraction of
each curve's peak: sphere A ≤ 1.8 %, B ≤ 3.1 %, X ≤ 0.7 %; cylinder (ω ≤ 10 rad/s; AQWA's
10.29 rad/s point is an outlier) A ≤ 2.4 %, B ≤ 3.8 %, X ≤ 1.3 %. Tolerances are these plus about
a third. The phase sign is settled by the same comparison: conjugating AQWA's excitation makes
the surge and pitch differences ≈ 200 % of peak.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import seakeep_aqwa

from seakeep_core import SeakeepWarning

#: (i, j) pairs of A and B compared (1-based DOFs) and excitation DOFs
PAIRS = [(1, 1), (3, 3), (4, 4), (5, 5), (1, 5), (2, 4)]
FORCES = (1, 3, 5)
CASES = {
    "sphere": {"aqwa": "aqwa/sphere/sphere.AH1", "wamit": "wamit/sphere/sphere", "omega_max": np.inf,
               "A": 0.025, "B": 0.04, "X": 0.01},
    "cylinder": {"aqwa": "aqwa/cylinder/cylinder.AH1", "wamit": "wamit/cylinder/cyl", "omega_max": 10.0,
                 "A": 0.03, "B": 0.05, "X": 0.02},
}


def read_wamit(stem):
    """WAMIT .1 (PER I J Ā B̄) and .3 (PER BETA I Mod Pha Re Im), finite periods, β = 0 only."""
    def rows(path, ncol):
        out = []
        for line in path.read_text().splitlines():
            try:
                values = [float(v) for v in line.split()]
            except ValueError:  # the header line
                continue
            if len(values) == ncol:  # .1 rows with PER = -1, 0 have no damping column
                out.append(values)
        return np.array(out)

    r1, r3 = rows(stem.with_suffix(".1"), 5), rows(stem.with_suffix(".3"), 7)
    r1, r3 = r1[r1[:, 0] > 0], r3[(r3[:, 0] > 0) & (r3[:, 1] == 0)]
    periods = np.unique(r1[:, 0])[::-1]  # decreasing period → increasing ω
    index = {p: k for k, p in enumerate(periods)}
    a, b = np.zeros((periods.size, 6, 6)), np.zeros((periods.size, 6, 6))
    x = np.zeros((periods.size, 6), complex)
    for per, i, j, abar, bbar in r1:
        a[index[per], int(i) - 1, int(j) - 1], b[index[per], int(i) - 1, int(j) - 1] = abar, bbar
    for per, _, i, _, _, re, im in r3:
        x[index[per], int(i) - 1] = re + 1j * im
    hst = rows(stem.with_suffix(".hst"), 3)
    c = np.zeros((6, 6))
    c[hst[:, 0].astype(int) - 1, hst[:, 1].astype(int) - 1] = hst[:, 2]
    return 2 * np.pi / periods, a, b, x, c


@pytest.fixture(scope="module", params=sorted(CASES))
def pair(request, data_dir):
    case = CASES[request.param]
    root = data_dir / "hydro" / "real" / "wecsim"
    db = seakeep_aqwa.AqwaEngine().open(root / case["aqwa"])
    omega, abar, bbar, xbar, cbar = read_wamit(root / case["wamit"])
    rho, g = db.rho, db.g
    keep = db.omega <= case["omega_max"]
    wa = db.omega[keep]

    def on_aqwa_grid(values):
        flat = values.reshape(omega.size, -1)
        return np.stack([np.interp(wa, omega, flat[:, k].real) + 1j * np.interp(wa, omega, flat[:, k].imag)
                         for k in range(flat.shape[1])], axis=-1).reshape(wa.size, *values.shape[1:])

    wamit = {"A": on_aqwa_grid(abar * rho).real, "B": on_aqwa_grid(bbar * rho * omega[:, None, None]).real,
             "X": on_aqwa_grid(xbar * rho * g), "C": cbar * rho * g}
    ds = db.dataset
    aqwa = {"A": ds["added_mass"].values[0, keep], "B": ds["radiation_damping"].values[0, keep],
            "X": ds["excitation"].sel(heading=0.0).values[0, keep], "C": ds["hydrostatic_stiffness"].values}
    return request.param, case, aqwa, wamit, db


def peak_fraction(ours, theirs):
    return np.max(np.abs(ours - theirs)) / np.max(np.abs(theirs))


def test_added_mass_and_damping_agree(pair):
    _, case, aqwa, wamit, _ = pair
    for i, j in PAIRS:
        for key in ("A", "B"):
            assert peak_fraction(aqwa[key][:, i - 1, j - 1], wamit[key][:, i - 1, j - 1]) < case[key], (key, i, j)


def test_excitation_agrees_and_fixes_the_phase_sign(pair):
    _, case, aqwa, wamit, _ = pair
    for k in FORCES:
        assert peak_fraction(aqwa["X"][:, k - 1], wamit["X"][:, k - 1]) < case["X"], k
    for k in (1, 5):  # surge and pitch are ±90° out of phase with the crest: the wrong sign is obvious
        assert peak_fraction(np.conj(aqwa["X"][:, k - 1]), wamit["X"][:, k - 1]) > 1.5


def test_hydrostatics_agree(pair):
    """C33, C44, C55 within 0.5 % (WAMIT's .hst includes the weight about the same point)."""
    _, _, aqwa, wamit, _ = pair
    for k in (2, 3, 4):
        assert aqwa["C"][k, k] == pytest.approx(wamit["C"][k, k], rel=5e-3)


def test_high_frequency_limit_agrees(pair, data_dir):
    """AQWA's A at 100 rad/s (ADDEDMASS_HF → added_mass_inf) vs WAMIT's PER = 0 rows (ω = ∞): within 2.5 %
    (measured: sphere A11 0.7 %, A33 0.8 %, A55 1.7 %; cylinder 1.7 %, 0.5 %, 0.3 %).

    (ADDEDMASS_LF, at 0.001 rad/s, is deliberately not imported as A(0): in this 50 m depth its heave
    term is 3.34e5 kg against WAMIT's ω = 0 limit of 2.07e5 kg.)"""
    name, case, _, _, db = pair
    rows = [line.split() for line in (data_dir / "hydro" / "real" / "wecsim" /
                                      case["wamit"]).with_suffix(".1").read_text().splitlines()[1:]]
    assert "added_mass_zero" not in db.dataset
    for i, j in ((1, 1), (3, 3), (5, 5)):
        value = next(float(r[3]) for r in rows if float(r[0]) == 0 and (int(r[1]), int(r[2])) == (i, j))
        ours = float(db.dataset["added_mass_inf"].values[0, i - 1, j - 1])
        assert ours == pytest.approx(value * db.rho, rel=0.025), (name, i, j)


def test_through_the_wamit_engine(pair, data_dir):
    """The same comparison through the ``wamit`` engine when it is installed (same tolerances)."""
    wamit_plugin = pytest.importorskip("seakeep_wamit")
    _, case, aqwa, _, db = pair
    root = data_dir / "hydro" / "real" / "wecsim"
    with warnings.catch_warnings():  # its .out says g = 9.81; AQWA's 9.807 is used for both on purpose
        warnings.simplefilter("ignore", SeakeepWarning)
        other = wamit_plugin.WamitEngine().open((root / case["wamit"]).with_suffix(".1"), rho=db.rho, g=db.g)
    keep = db.omega <= case["omega_max"]
    ds = other.interp(omega=db.omega[keep]).dataset
    np.testing.assert_allclose(other.reference_point, db.reference_point, atol=1e-9)
    assert other.water_depth == db.water_depth
    for i, j in PAIRS:
        assert peak_fraction(aqwa["A"][:, i - 1, j - 1], ds["added_mass"].values[0, :, i - 1, j - 1]) < case["A"]
    for k in FORCES:
        theirs = ds["excitation"].sel(heading=0.0).values[0, :, k - 1]
        assert peak_fraction(aqwa["X"][:, k - 1], theirs) < case["X"]
