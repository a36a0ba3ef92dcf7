"""Forward speed: Capytaine's ``box_barge_speed.nc`` (U = 0 and 2 m/s, ω = 0.5–1.4 rad/s, β = 0 and π).

Capytaine stores radiation per (speed, wave direction, ω) at the encounter frequency
ωe = ω − kU cos β (formats.md §6); seakeep stores radiation on the frequency of oscillation and
excitation on the absolute ω, on one ``omega`` grid (DESIGN.md §2). The engine keeps every computed
sample inside the ω range exactly and interpolates linearly in between (docs/engines/capytaine.md);
these tests check both halves of that statement against the file (rtol 1e-12 for exact samples,
hand-computed linear interpolation for the others).
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
from seakeep_capytaine import from_capytaine_dataset

from seakeep_core import HydroDBError, open_hydrodb

EXACT = {"rtol": 1e-12, "atol": 0.0}


@pytest.fixture(scope="module")
def raw(data_dir):
    with xr.open_dataset(data_dir / "hydro/generated/box_barge/box_barge_speed.nc") as ds:
        return ds.load()


@pytest.fixture(scope="module")
def db(data_dir):
    # its zero-speed damping has the box barge's coarse-mesh sway–roll asymmetry (11 % at 1.4 rad/s), beyond
    # HydroDB.validate()'s 5 %: opened without validate()
    return open_hydrodb(data_dir / "hydro/generated/box_barge/box_barge_speed.nc", validate=False).dataset


def heave(da, **sel):
    return da.sel(influenced_dof="Heave", radiating_dof="Heave", **sel).values


def test_axes(db, raw):
    """ω grid = the four wave frequencies plus the U = 2 m/s encounter frequencies inside [0.5, 1.4]."""
    we = raw.encounter_omega.sel(forward_speed=2.0).values.ravel()
    inside = we[(we >= 0.5) & (we <= 1.4)]
    np.testing.assert_allclose(db.omega, np.unique(np.r_[raw.omega.values, inside]), **EXACT)
    np.testing.assert_array_equal(db.speed, [0.0, 2.0])
    np.testing.assert_allclose(db.heading, [0.0, np.pi])


def test_radiation_exact_at_computed_frequencies(db, raw):
    """At U = 2, A(ωe) at every computed encounter frequency inside the grid is the file's value; at U = 0
    A(ω) at the wave frequencies (the U = 0, β = π entries are NaN in the file: Capytaine solves once)."""
    for beta in (0.0, np.pi):
        for w in raw.omega.values:
            we = float(raw.encounter_omega.sel(forward_speed=2.0, wave_direction=beta, omega=w))
            if 0.5 <= we <= 1.4:
                got = db.added_mass.sel(speed=2.0, omega=we, influenced_dof="heave", radiating_dof="heave")
                np.testing.assert_allclose(got, heave(raw.added_mass, forward_speed=2.0, wave_direction=beta,
                                                      omega=w), **EXACT)
    np.testing.assert_allclose(db.radiation_damping.sel(speed=0.0, omega=raw.omega.values),
                               raw.radiation_damping.sel(forward_speed=0.0, wave_direction=0.0)
                               .transpose("omega", "influenced_dof", "radiating_dof"), **EXACT)


def test_radiation_interpolated_in_encounter_frequency(db, raw):
    """A(U = 2, ω = 0.5) lies between the samples at ωe = 0.449 (β = 0, ω = 0.5) and 0.551 (β = π, ω = 0.5):
    linear interpolation by hand."""
    w0 = float(raw.encounter_omega.sel(forward_speed=2.0, wave_direction=0.0, omega=0.5))
    w1 = float(raw.encounter_omega.sel(forward_speed=2.0, wave_direction=np.pi, omega=0.5))
    a0 = heave(raw.added_mass, forward_speed=2.0, wave_direction=0.0, omega=0.5)
    a1 = heave(raw.added_mass, forward_speed=2.0, wave_direction=np.pi, omega=0.5)
    expected = a0 + (a1 - a0) * (0.5 - w0) / (w1 - w0)
    got = db.added_mass.sel(speed=2.0, omega=0.5, influenced_dof="heave", radiating_dof="heave")
    np.testing.assert_allclose(got, expected, rtol=1e-12)


def test_excitation_on_absolute_frequency(db, raw):
    """Excitation at the wave frequencies is the file's, conjugated (e^{−iωt} → e^{+iωt})."""
    x = raw.excitation_force.sel(complex="re") + 1j * raw.excitation_force.sel(complex="im")
    expected = np.conj(x.transpose("forward_speed", "omega", "wave_direction", "influenced_dof").values)
    np.testing.assert_allclose(db.excitation.sel(omega=raw.omega.values), expected, **EXACT)


def test_forward_speed_breaks_radiation_symmetry(db):
    """With speed A and B are not symmetric (Timman–Newman: A_ij(U) = A_ji(−U)); the engine keeps them as
    Capytaine computed them: B35 − B53 is of order U·A33 (Salvesen, Tuck & Faltinsen 1970)."""
    b = db.radiation_damping.sel(speed=2.0, omega=1.1).values
    a33 = db.added_mass.sel(speed=2.0, omega=1.1, influenced_dof="heave", radiating_dof="heave").item()
    assert 0.5 < abs(b[2, 4] - b[4, 2]) / (2.0 * a33) < 4.0


def test_range_not_covered_by_encounter_frequencies(raw):
    """Head seas only: at U = 2 every ωe > ω, so ω = 0.5 would need extrapolation → clear error."""
    head = raw.sel(wave_direction=[np.pi]).copy(deep=True)
    for name in ("added_mass", "radiation_damping"):  # Capytaine stores U = 0 radiation under β = 0 only
        head[name][{"forward_speed": 0}] = raw[name].sel(forward_speed=0.0, wave_direction=[0.0]).values
    with pytest.raises(HydroDBError, match=r"at speed 2 m/s .* 0\.551–1\.8 rad/s, which does not span the wave "
                                           r"frequencies 0\.5–1\.4"):
        from_capytaine_dataset(head, validate=False)


def test_flipped_encounter_direction_refused(raw):
    """Following seas at high speed give ωe < 0, which Capytaine stores with a flipped direction."""
    flipped = raw.copy()
    flipped["encounter_wave_direction"] = raw.encounter_wave_direction + np.pi
    with pytest.raises(HydroDBError, match="negative encounter frequencies"):
        from_capytaine_dataset(flipped, validate=False)
