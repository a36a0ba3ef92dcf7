"""The ``ikeda`` damping model: registration, defaults from the database and loading, and the damping matrix."""

from __future__ import annotations

import warnings

import attrs
import numpy as np
import pytest
import seakeep_ikeda.plugin
from ikeda_cases import S175, loading_standin, make_context
from seakeep_ikeda import Ikeda, IkedaRangeWarning, sectional_components, simplified_components

import seakeep_core
from seakeep_core import InputError

S175_KW = {"cm": S175["cm"], "bk_length": S175["bk_length"], "bk_breadth": S175["bk_breadth"]}


def test_registered_through_the_plugin_hook():
    """Entry point ``ikeda`` → seakeep_ikeda.plugin provides the damping model named "ikeda"."""
    registry = seakeep_core.Registry(autoload=False, plugins=[seakeep_ikeda.plugin])
    cls = registry.get("damping", "ikeda")
    assert cls is Ikeda
    assert issubclass(cls, seakeep_core.DampingModel)
    assert cls.amplitude_dependent is True
    model = cls(**S175_KW)
    with pytest.raises(attrs.exceptions.FrozenInstanceError):
        model.multiplier = 2.0


def test_harmonic_damping_is_the_simplified_sum_in_the_roll_entry(s175_hydrodb):
    """[roll, roll] = Σ friction + eddy + lift + bilge keel of simplified_components (dimensional) at |ωe|, U and
    φa; OG = d − KG from the loading; every other entry 0 (rel 1e-12)."""
    omega, speed = np.array([0.25, 0.36, 0.5]), np.array([0.0, 4.0, 8.0])
    b = Ikeda(**S175_KW).damping(make_context(s175_hydrodb, omega=omega, speed=speed, n_heading=2,
                                              roll_amplitude=np.deg2rad(12.0)))
    assert b.shape == (3, 2, 3, 6, 6)
    c = simplified_components(lpp=175.0, beam=25.4, draft=9.5, cb=24016.0 / (175.0 * 25.4 * 9.5), cm=S175["cm"],
                              og=9.5 - S175["kg"], bk_length=S175["bk_length"], bk_breadth=S175["bk_breadth"],
                              roll_amplitude=np.deg2rad(12.0), omega=omega[:, None], speed=speed, dimensional=True)
    expected = c["friction"] + c["eddy"] + c["lift"] + c["bilge_keel"]
    assert b[:, 0, :, 3, 3] == pytest.approx(expected, rel=1e-12)
    assert b[:, 1, :, 3, 3] == pytest.approx(expected, rel=1e-12)
    mask = np.ones((6, 6), bool)
    mask[3, 3] = False
    assert np.all(b[..., mask] == 0.0)


def test_og_from_loading_condition_sign(s175_hydrodb):
    """OG = draft − KG (positive downward; Kawahara Fig. 1): KG = 11.5 m at d = 9.5 m is og = −2.0 m."""
    model = Ikeda(**S175_KW)
    ctx = make_context(s175_hydrodb, omega=[0.4], loading=loading_standin(kg=11.5), roll_amplitude=0.1)
    assert model.hull(ctx)["og"] == pytest.approx(-2.0, rel=1e-15)
    explicit = Ikeda(**S175_KW, og=-2.0).damping(make_context(s175_hydrodb, omega=[0.4], roll_amplitude=0.1))
    assert model.damping(ctx) == pytest.approx(explicit, rel=1e-15)


def test_particulars_from_hydrodb_and_loading_condition(s175_hydrodb):
    """Defaults: lpp, beam from the HydroDB attributes, draft from the loading, cb = ∇/(L B d), overrides win;
    with a seakeep_core.LoadingCondition ∇ = mass/ρ."""
    ctx = make_context(s175_hydrodb, omega=[0.4], roll_amplitude=0.1)
    h = Ikeda(**S175_KW).hull(ctx)
    assert (h["lpp"], h["beam"], h["draft"]) == (175.0, 25.4, 9.5)
    assert h["cb"] == pytest.approx(24016.0 / (175.0 * 25.4 * 9.5), rel=1e-12)
    assert Ikeda(**S175_KW, cb=0.6, lpp=170.0).hull(ctx)["cb"] == 0.6
    loading = seakeep_core.LoadingCondition(mass=1025.0 * 23000.0, cog=(87.5, 0.0, 9.0), radii_of_gyration=(8.3,
                                            44.0, 44.0), gmt=1.0, gml=200.0, draft=9.4)
    h = Ikeda(**S175_KW).hull(make_context(s175_hydrodb, omega=[0.4], loading=loading, roll_amplitude=0.1))
    assert h["draft"] == 9.4 and h["og"] == pytest.approx(0.4, rel=1e-12)
    assert h["cb"] == pytest.approx(23000.0 / (175.0 * 25.4 * 9.4), rel=1e-12)


def test_multiplier_and_bilge_keel_height_scale(s175_hydrodb):
    """multiplier scales the added damping (rel 1e-12); bk_height_scale is a factor on bk_breadth (rel 1e-12)."""
    ctx = make_context(s175_hydrodb, omega=[0.3, 0.4], roll_amplitude=0.15)
    base = Ikeda(**S175_KW).damping(ctx)
    assert Ikeda(**S175_KW, multiplier=2.5).damping(ctx) == pytest.approx(2.5 * base, rel=1e-12)
    scaled = Ikeda(**S175_KW, bk_height_scale=1.5).damping(ctx)
    wider = Ikeda(**{**S175_KW, "bk_breadth": 1.5 * S175["bk_breadth"]}).damping(ctx)
    assert scaled == pytest.approx(wider, rel=1e-12)
    assert np.all(scaled[..., 3, 3] > base[..., 3, 3])


def test_wave_damping_ikeda_replaces_the_database_value(s175_hydrodb):
    """wave_damping="ikeda": B_rad + B_add = Ikeda wave + viscous, i.e. the database's B44 is not counted twice."""
    ctx = make_context(s175_hydrodb, omega=[0.3, 0.5], speed=[0.0, 5.0], roll_amplitude=0.1)
    viscous = Ikeda(**S175_KW).damping(ctx)[..., 3, 3]
    replaced = Ikeda(**S175_KW, wave_damping="ikeda").damping(ctx)[..., 3, 3]
    wave = Ikeda(**S175_KW).components(ctx, 0.1, ("wave",))["wave"]
    assert replaced + ctx.radiation_damping[..., 3, 3] == pytest.approx(viscous + wave, rel=1e-12)


def test_sectional_model_uses_the_sections(s175_hydrodb, s175_sections):
    """method="sectional": [roll, roll] = sectional_components (dimensional) on the given sections (rel 1e-12)."""
    model = Ikeda(method="sectional", sections=s175_sections, bk_length=S175["bk_length"],
                  bk_breadth=S175["bk_breadth"])
    omega = np.array([0.3, 0.4])
    b = model.damping(make_context(s175_hydrodb, omega=omega, roll_amplitude=0.2))[:, 0, 0, 3, 3]
    c = sectional_components(sections=s175_sections, lpp=175.0, og=9.5 - S175["kg"], bk_length=S175["bk_length"],
                             bk_breadth=S175["bk_breadth"], roll_amplitude=0.2, omega=omega, dimensional=True,
                             wave_damping=0.0)
    assert b == pytest.approx(c["friction"] + c["eddy"] + c["lift"] + c["bilge_keel"], rel=1e-12)


def test_range_warning_in_the_model(s175_hydrodb):
    """Simplified method outside Kawahara's range (Cb = 0.45 given) warns; the S-175 itself does not."""
    ctx = make_context(s175_hydrodb, omega=[0.4], roll_amplitude=0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Ikeda(**S175_KW).damping(ctx)
    with pytest.warns(IkedaRangeWarning, match="cb"):
        Ikeda(**S175_KW, cb=0.45).damping(ctx)


# The errors below are checked on ``_damping`` (the plugin's contract): DampingModel.damping currently wraps
# the call in ``except ValueError`` and re-raises InputError (a ValueError) as a PluginError.


def test_missing_amplitude_and_missing_particulars_are_clear_errors(s175_hydrodb):
    """No roll amplitude and no sea-state statistics, or no cm: InputError saying what to give."""
    with pytest.raises(InputError, match="roll_amplitude"):
        Ikeda(**S175_KW)._damping(make_context(s175_hydrodb, omega=[0.4]))
    with pytest.raises(InputError, match="cm="):
        Ikeda(bk_length=10.0, bk_breadth=0.4)._damping(make_context(s175_hydrodb, omega=[0.4], roll_amplitude=0.1))


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"method": "full"}, "method"), ({"bk_breadth": -0.1}, "bk_breadth"), ({"multiplier": -1.0}, "multiplier"),
    ({"include": ("wave",)}, "include"), ({"wave_damping": "both"}, "wave_damping"), ({"lpp": 0.0}, "lpp"),
    ({"method": "sectional"}, "sections"), ({"fit_amplitudes_deg": (5.0,)}, "fit_amplitudes_deg"),
    ({"bk_height_scale": float("nan")}, "bk_height_scale"),
])
def test_bad_fields_raise_input_error(kwargs, match):
    """Bad field values raise InputError naming the field."""
    with pytest.raises(InputError, match=match):
        Ikeda(**{**S175_KW, **kwargs})


def test_bilge_keel_wider_than_half_beam_is_rejected(s175_hydrodb):
    """A bilge keel of 13 m on a 25.4 m beam is no bilge keel: InputError naming bk_breadth and its value."""
    with pytest.raises(InputError, match=r"bk_breadth = 13\.0"):
        Ikeda(**{**S175_KW, "bk_breadth": 13.0})._damping(make_context(s175_hydrodb, omega=[0.4],
                                                                       roll_amplitude=0.1))


def test_roll_rao_at_resonance_matches_one_dof_closed_form(s175_hydrodb):
    """solve_motions with Ikeda at a fixed roll amplitude: the decoupled roll RAO equals the 1-DOF closed form
    |F|/|C − ω²(I + A) + iω(B_rad + B_Ikeda)| at every frequency (rel 1e-8); the Ikeda damping lowers the roll."""
    lc = seakeep_core.LoadingCondition(mass=1025.0 * S175["volume"], cog=(87.5, 0.0, S175["kg"]),
                                       radii_of_gyration=(0.328 * S175["beam"], 44.0, 44.0), gmt=S175["gm"],
                                       gml=206.6)
    model = Ikeda(**S175_KW)
    phi_a = np.deg2rad(8.0)
    # refine=False: the closed form is evaluated on the database's own frequencies
    rao = seakeep_core.solve_motions(s175_hydrodb, lc, damping=model, roll_amplitude=phi_a, headings=[np.pi / 2],
                                     refine=False)
    bare = seakeep_core.solve_motions(s175_hydrodb, lc, headings=[np.pi / 2], refine=False)
    ds = s175_hydrodb.dataset
    w = ds["omega"].values
    i44 = 1025.0 * S175["volume"] * (0.328 * S175["beam"]) ** 2
    a44 = ds["added_mass"].values[0, :, 3, 3]
    b44 = ds["radiation_damping"].values[0, :, 3, 3]
    c44 = 1025.0 * 9.81 * S175["volume"] * S175["gm"]
    f44 = np.abs(ds["excitation"].values[0, :, 0, 3])
    c = simplified_components(lpp=175.0, beam=25.4, draft=9.5, cb=24016.0 / (175.0 * 25.4 * 9.5), cm=S175["cm"],
                              og=9.5 - S175["kg"], bk_length=S175["bk_length"], bk_breadth=S175["bk_breadth"],
                              roll_amplitude=phi_a, omega=w, dimensional=True, check_range=False)
    b_ikeda = c["friction"] + c["eddy"] + c["bilge_keel"]
    expected = f44 / np.abs(c44 - w**2 * (i44 + a44) + 1j * w * (b44 + b_ikeda))
    roll = np.abs(rao.dof("roll").values[:, 0, 0])
    assert roll == pytest.approx(expected, rel=1e-8)
    bare_roll = np.abs(bare.dof("roll").values[:, 0, 0])
    assert np.all(roll <= bare_roll * (1 + 1e-12))
    near = np.argmin(np.abs(w - np.sqrt(c44 / (i44 + a44))))
    assert roll[near] < 0.75 * bare_roll[near]
