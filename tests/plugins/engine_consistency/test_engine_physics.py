"""Physics checks on what the engines return: long-wave limits, phase and heading conventions,
symmetry of A and B, and the heave added mass and damping of a floating hemisphere (Hulme 1982).

References
----------
* Long-wave (ω → 0) excitation: the body feels the undisturbed wave pressure and acceleration,
  X₃ ≈ ρgA_wp − ω²(ρ∇ + A₃₃) per unit amplitude, X₁ ∝ +i (leads the crest by 90°), pitch
  X₅ ≈ +iρgk I_yy cos β and roll X₄ ≈ −iρgk I_xx sin β from the hydrostatic pressure ρgζ on the
  waterplane with ζ = exp(−ik(x cos β + y sin β)) (Newman 1977, *Marine Hydrodynamics* §6.17;
  DESIGN.md §2 for the e^{+iωt} and heading conventions).
* Symmetry A_ij = A_ji, B_ij = B_ji at zero speed (Newman 1977 §6.11).
* Hulme, A. (1982) The wave forces acting on a floating hemisphere undergoing forced periodic
  oscillations. J. Fluid Mech. 121, 443–463, heave table: μ = A₃₃/(ρ⅔πa³), ν = B₃₃/(ρ⅔πa³ω) vs ka
  in deep water (values as transcribed in LHEEA/Hulme_Heaving_Sphere, comparison/HulmeResult.dat);
  μ → 1/2 as ka → ∞ (half the added mass of a sphere in unbounded fluid, by the image argument).
"""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core

BOX = ("capytaine", "wamit", "nemoh")
SPHERE = ("wamit", "nemoh", "capytaine")
RHO_BOX, G = 1025.0, 9.81
L, B, T = 20.0, 8.0, 2.0  # box barge (box_barge/README.md)
A_SPHERE = 5.0  # WEC-Sim sphere radius [m] (volume 261.4 m³ = ⅔πa³)

# Hulme (1982) heave: ka, μ, ν
HULME = np.array([
    [0.4, 0.6452, 0.3410], [0.5, 0.5861, 0.3391], [0.6, 0.5381, 0.3271], [0.7, 0.4999, 0.3098],
    [0.8, 0.4698, 0.2899], [0.9, 0.4464, 0.2691], [1.0, 0.4284, 0.2484], [1.2, 0.4047, 0.2096],
    [1.4, 0.3924, 0.1756], [1.6, 0.3871, 0.1469], [1.8, 0.3864, 0.1229], [2.0, 0.3884, 0.1031],
    [2.5, 0.3988, 0.0674], [3.0, 0.4111, 0.0452], [4.0, 0.4322, 0.0219], [5.0, 0.4471, 0.0116]])


@pytest.mark.parametrize("solver", BOX)
def test_box_heave_excitation_tends_to_rho_g_awp(load, solver):
    """|X₃| → ρgA_wp (A_wp = 20 × 8 m²) as ω → 0: a quadratic in ω² through the three lowest frequencies
    (0.3–0.7 rad/s) extrapolates to within 1 % (measured 0.42 %); at ω = 0.3 rad/s |X₃| matches the
    long-wave formula ρgA_wp − ω²(ρ∇ + A₃₃) within 0.5 % (measured 0.08 %), ∇ = 20 × 8 × 2 m³."""
    ds = load("box_barge", solver).dataset
    w = ds.omega.values
    x3 = np.abs(ds.excitation.sel(speed=0.0, heading=0.0, influenced_dof="heave").values)
    c = RHO_BOX * G * L * B
    fit = np.polyfit(w[:3] ** 2, x3[:3], 2)
    assert abs(np.polyval(fit, 0.0) / c - 1) < 0.01
    a33 = ds.added_mass.sel(speed=0.0, influenced_dof="heave", radiating_dof="heave").values
    long_wave = c - w**2 * (RHO_BOX * L * B * T + a33)
    assert abs(x3[0] / long_wave[0] - 1) < 0.005


@pytest.mark.parametrize("solver", SPHERE)
def test_sphere_heave_excitation_at_the_lowest_frequency(load, solver):
    """Sphere at ω = 0.02 rad/s (Capytaine: 0.08, its first valid frequency): |X₃| equals
    ρgπa² − ω²(ρ⅔πa³ + A₃₃) within 0.3 % (panelled waterplane 0.07 % small)."""
    db = load("sphere", solver)
    ds = db.dataset
    w = ds.omega.values[0]
    x3 = abs(complex(ds.excitation.sel(speed=0.0, heading=0.0, influenced_dof="heave")[0]))
    a33 = float(ds.added_mass.sel(speed=0.0, influenced_dof="heave", radiating_dof="heave")[0])
    long_wave = db.rho * db.g * np.pi * A_SPHERE**2 - w**2 * (db.rho * 2 / 3 * np.pi * A_SPHERE**3 + a33)
    assert abs(x3 / long_wave - 1) < 0.003


#: (heading [deg], DOF, long-wave phase [deg]) in seakeep's e^{+iωt} convention
LONG_WAVE_PHASES = [(0, "surge", 90), (0, "heave", 0), (0, "pitch", 90), (180, "surge", -90), (180, "pitch", -90),
                    (90, "sway", 90), (90, "roll", -90), (90, "heave", 0), (45, "heave", 0)]


@pytest.mark.parametrize("solver", BOX)
def test_box_long_wave_phases_fix_the_conventions(load, solver):
    """At ω = 0.3 rad/s (kL = 0.18) the phases are the long-wave ones within 1° (measured ≤ 0.4°). A missing
    conjugation flips every ±90°; a mirrored heading flips sway/roll at 90°; a reversed one surge/pitch."""
    ds = load("box_barge", solver).dataset
    for heading_deg, dof, expected in LONG_WAVE_PHASES:
        x = complex(ds.excitation.sel(speed=0.0, influenced_dof=dof).isel(omega=0)
                    .sel(heading=np.deg2rad(heading_deg), method="nearest"))
        assert abs(np.angle(x, deg=True) - expected) < 1.0, (heading_deg, dof, np.angle(x, deg=True))


def asymmetry(m: np.ndarray) -> float:
    """max |M_ij − M_ji| / sqrt(max_ω|M_ii| · max_ω|M_jj|) over ω and i ≠ j (dimensionally consistent)."""
    diag = np.abs(np.diagonal(m, axis1=-2, axis2=-1)).max(axis=0)
    scale = np.sqrt(np.outer(diag, diag))
    return float((np.abs(m - np.swapaxes(m, -1, -2)) / np.where(scale > 0, scale, 1.0)).max())


@pytest.mark.parametrize("solver", SPHERE)
def test_sphere_added_mass_and_damping_are_symmetric(load, solver):
    """Fine meshes: A within 1 % and B within 2 % (measured WAMIT 0.27 % and 1.4 %, others < 0.2 %)."""
    ds = load("sphere", solver).dataset
    assert asymmetry(ds.added_mass.values[0]) < 0.01
    assert asymmetry(ds.radiation_damping.values[0]) < 0.02


@pytest.mark.parametrize("solver", BOX)
def test_box_added_mass_is_symmetric(load, solver):
    """The coarse 1 m-panel box: A within 2 % (measured 1.3 %, sway–roll). Its B is Capytaine's as
    computed: sway–roll differs from roll–sway by up to 19 % of √(B22 B44) at ω ≥ 1.5 rad/s (about 7
    panels per wavelength); the engines pass that through unchanged (test_engine_consistency_box_barge)."""
    assert asymmetry(load("box_barge", solver).dataset.added_mass.values[0]) < 0.02


@pytest.mark.parametrize(("solver", "ka_max"), [("wamit", 5.0), ("capytaine", 5.0), ("nemoh", 2.0)])
def test_sphere_heave_against_hulme(load, solver, ka_max):
    """μ within 0.012 (≈ 2–3 %) and ν within 0.004 of Hulme's deep-water values for 0.4 ≤ ka ≤ 5, where the
    50 m depth is deep water (kh ≥ 4, tanh kh > 0.999). Measured: WAMIT ≤ 0.0013 / 0.0022, Capytaine
    ≤ 0.0089 / 0.0022, NEMOH ≤ 0.0081 / 0.0030 for ka ≤ 2 (its run keeps the irregular frequency at
    ka ≈ 2.5, which spoils ν there by 0.024)."""
    db = load("sphere", solver)
    w = db.omega
    ka = seakeep_core.conventions.wavenumber(w, db.water_depth, db.g) * A_SPHERE
    volume = 2 / 3 * np.pi * A_SPHERE**3
    heave = {"influenced_dof": "heave", "radiating_dof": "heave", "speed": 0.0}
    mu = db.dataset.added_mass.sel(**heave).values / (db.rho * volume)
    nu = db.dataset.radiation_damping.sel(**heave).values / (db.rho * volume * w)
    rows = HULME[HULME[:, 0] <= ka_max]
    np.testing.assert_allclose(np.interp(rows[:, 0], ka, mu), rows[:, 1], atol=0.012)
    np.testing.assert_allclose(np.interp(rows[:, 0], ka, nu), rows[:, 2], atol=0.004)


def test_sphere_infinite_frequency_added_mass_is_half(load):
    """WAMIT's PER = 0 row: μ(∞) = 1/2 within 0.5 % (measured 0.49984)."""
    db = load("sphere", "wamit")
    mu_inf = db.dataset.added_mass_inf.values[0, 2, 2] / (db.rho * 2 / 3 * np.pi * A_SPHERE**3)
    assert abs(mu_inf / 0.5 - 1) < 0.005


@pytest.mark.parametrize("solver", BOX)
def test_box_motions_reproduce_capytaine_raos(load, solver, data_dir):
    """End to end: seakeep's equations of motion on each engine's box-barge database give Capytaine's own
    RAOs (``capytaine.post_pro.rao``, stored conjugated in the npz) within 1e-3 of each DOF's peak. The
    mass is the npz inertia matrix (CoG = reference point = origin, so GM = C44/(ρg∇)); any slip in
    conjugation, transposition or heading would show here."""
    with np.load(data_dir / "hydro/generated/box_barge/box_barge_reference.npz") as z:
        inertia, rao_ref, headings = z["inertia_matrix"], np.conj(z["rao"]), z["wave_direction_rad"]
    db = load("box_barge", solver)
    c = db.dataset.hydrostatic_stiffness.values
    volume = L * B * T
    loading = seakeep_core.LoadingCondition(mass=inertia[0, 0], cog=(0.0, 0.0, 0.0), inertia=inertia[3:, 3:],
                                            gmt=c[3, 3] / (RHO_BOX * G * volume),
                                            gml=c[4, 4] / (RHO_BOX * G * volume))
    # refine=False: Capytaine's RAOs are on the database's own frequencies
    rao = seakeep_core.solve_motions(db, loading, headings=headings, refine=False).data.sel(speed=0.0).values
    peak = np.abs(rao_ref).max(axis=(0, 1))
    assert np.all(np.abs(rao - rao_ref).max(axis=(0, 1)) <= 1e-3 * peak)
