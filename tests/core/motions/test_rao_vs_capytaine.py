"""Zero-speed RAOs against Capytaine's own ``capytaine.post_pro.rao`` on the same database."""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk


@pytest.fixture(scope="module")
def barge(data_dir):
    folder = data_dir / "hydro" / "generated" / "box_barge"
    return sk.open_hydrodb(folder / "box_barge.nc"), np.load(folder / "box_barge_reference.npz")


def test_box_barge_raos_equal_capytaine_post_pro(barge):
    """box_barge_reference.npz holds `capytaine.post_pro.rao` (Capytaine 3.0.0, e^{-iωt}) for the barge with its
    rigid-body inertia and hydrostatic stiffness. seakeep's solver with the same mass, inertia and stiffness
    (GMT = C44/(ρg∇), GML = C55/(ρg∇)) must give the complex conjugate (e^{+iωt}); relative tolerance 1e-6 of
    each DOF's largest RAO (the only differences are interpolation-free rounding)."""
    db, ref = barge
    rho, g = float(ref["rho"]), float(ref["g"])
    inertia = ref["inertia_matrix"]
    stiffness = ref["hydrostatic_stiffness"]
    mass = inertia[0, 0]
    volume = mass / rho
    lc = sk.LoadingCondition(mass=mass, cog=(0.0, 0.0, 0.0), inertia=inertia[3:, 3:],
                             gmt=stiffness[3, 3] / (rho * g * volume), gml=stiffness[4, 4] / (rho * g * volume))
    headings = ref["wave_direction_rad"]
    rao = sk.solve_motions(db, lc, omegas=ref["rao_omega"], headings=headings)
    ours = rao.data.values[:, :, 0, :]
    expected = np.conj(ref["rao"])
    scale = np.max(np.abs(expected), axis=(0, 1), keepdims=True)
    scale = np.where(scale > 0, scale, 1.0)
    assert np.max(np.abs(ours - expected) / scale) < 1e-6


def test_heave_rao_tends_to_one_in_long_waves(barge):
    """Heave RAO → 1 as ω → 0 (hydrostatic equilibrium with the wave; Newman 1977 §6.17): at ω = 0.3 rad/s
    (λ ≈ 685 m ≫ L = 20 m) |ξ3| = 1 within 3 %."""
    db, ref = barge
    lc = sk.LoadingCondition(mass=328000.0, cog=(0, 0, 0), inertia=ref["inertia_matrix"][3:, 3:], gmt=1.625,
                             gml=47.9)
    rao = sk.solve_motions(db, lc, omegas=[0.3])
    heave = np.abs(rao.dof("heave").values[0, :, 0])
    assert np.allclose(heave, 1.0, atol=0.03)


@pytest.mark.parametrize(("vessel", "expected"), [("monohull", (6.16, 15.5, 6.08)), ("barge", (8.74, 15.6, 8.39))])
def test_natural_periods_of_the_shipped_vessels(repo_root, vessel, expected):
    """MotionRAO.natural_periods against an independent root of C_ii = ω²(M_ii + A_ii(ω)) about the COG (the
    vessels' READMEs, computed separately in tests/plugins/capytaine_compute); tolerance 0.05 s."""
    from seakeep_core.analysis import load_analysis

    analysis = load_analysis(repo_root / "examples" / vessel / "analysis.toml")
    rao = sk.solve_motions(analysis.hydrodb, analysis.loading, omegas=[0.5])
    for dof, period in zip(("heave", "roll", "pitch"), expected, strict=True):
        assert rao.natural_periods[dof] == pytest.approx(period, abs=0.05), dof
    # and the undamped heave resonance check: √((M + A)/C) with the COG-frame added mass
    c33 = analysis.loading.restoring_matrix(analysis.hydrodb)[2, 2]
    m = analysis.loading.ship_mass(analysis.hydrodb.rho)
    a33 = np.interp(2 * np.pi / rao.natural_periods["heave"], analysis.hydrodb.omega,
                    analysis.hydrodb.dataset["added_mass"].values[0, :, 2, 2])
    assert rao.natural_periods["heave"] == pytest.approx(2 * np.pi * np.sqrt((m + a33) / c33), rel=1e-6)
