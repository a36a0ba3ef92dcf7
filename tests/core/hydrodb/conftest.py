"""Small real databases for the hydro-DB tests: an analytic one and the Capytaine box barge."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk

RHO, G = 1025.0, 9.81
ANTI = np.array([False, True, False, True, False, True])  # sway, roll, yaw change sign in a mirror


def analytic_arrays(omega, heading):
    """Analytic A(ω), B(ω) of a port/starboard-symmetric body and excitation X(ω, β).

    A and B couple only DOFs of equal mirror parity; X_i ∝ cos(nβ) for surge, heave, pitch and
    ∝ sin(nβ) for sway, roll, yaw, so X_i(2π − β) = ±X_i(β) holds exactly (the mirror relation).
    """
    omega = np.asarray(omega, float)[:, None, None]
    base = np.array([[2.0, 0.0, 0.3, 0.0, 0.5, 0.0],
                     [0.0, 3.0, 0.0, 0.4, 0.0, 0.6],
                     [0.3, 0.0, 5.0, 0.0, 0.7, 0.0],
                     [0.0, 0.4, 0.0, 4.0, 0.0, 0.2],
                     [0.5, 0.0, 0.7, 0.0, 9.0, 0.0],
                     [0.0, 0.6, 0.0, 0.2, 0.0, 8.0]]) * 1e5
    added = base * (1.0 + 0.3 / (1.0 + omega**2))
    damping = base * omega * np.exp(-omega)
    beta = np.asarray(heading, float)[None, :, None]
    w = np.asarray(omega)[:, :, 0][:, :, None]
    n = np.arange(1, 7)[None, None, :]
    shape = np.where(ANTI, np.sin(n * beta), np.cos(n * beta) + 1.5)
    amplitude = 1e5 * (1.0 + w) * np.exp(-0.5 * w)
    phase = np.exp(1j * (w * n / 3.0 + 0.7 * np.cos(beta)))
    excitation = amplitude * shape * phase
    return added, damping, excitation


def build_analytic_db(omega=None, heading=None, **attrs) -> sk.HydroDB:
    """A HydroDB from :func:`analytic_arrays` (10 ω in 0.2–2 rad/s, headings every 30° by default)."""
    omega = np.linspace(0.2, 2.0, 10) if omega is None else np.asarray(omega, float)
    heading = np.deg2rad(np.arange(0.0, 360.0, 30.0)) if heading is None else np.asarray(heading, float)
    a, b, x = analytic_arrays(omega, heading)
    c = np.diag([0.0, 0.0, 1.6e6, 8e6, 4e8, 0.0])
    ds = sk.build_dataset(omega=omega, heading=heading, added_mass=a, radiation_damping=b, excitation=x,
                          hydrostatic_stiffness=c, rho=RHO, g=G, source={"engine": "analytic"},
                          extra={"diffraction": 0.25 * x, "froude_krylov": 0.75 * x,
                                 "added_mass_inf": a[-1]}, **attrs)
    return sk.HydroDB(ds)


def capytaine_to_hydrodb(ds: xr.Dataset) -> sk.HydroDB:
    """Convert a zero-speed Capytaine dataset (merged complex values) to the seakeep schema.

    Capytaine uses e^{-iωt}: forces are conjugated; its wave_direction is the direction of
    propagation with 0 towards +x, the same as seakeep's heading (formats.md §6). Only finite,
    non-zero frequencies are kept.
    """
    ds = ds.sel(omega=ds.omega.values[(ds.omega.values > 0) & np.isfinite(ds.omega.values)])
    dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    order = {"influenced_dof": dofs, "radiating_dof": dofs}

    def mat(name):
        return ds[name].sel(order).transpose("omega", "influenced_dof", "radiating_dof").values

    def force(name):
        return np.conj(ds[name].sel(influenced_dof=dofs).transpose("omega", "wave_direction",
                                                                  "influenced_dof").values)

    out = sk.build_dataset(
        omega=ds.omega.values, heading=ds.wave_direction.values, added_mass=mat("added_mass"),
        radiation_damping=mat("radiation_damping"), excitation=force("excitation_force"),
        hydrostatic_stiffness=ds["hydrostatic_stiffness"].sel(order).values,
        rho=float(ds.rho), g=float(ds.g), water_depth=float(ds.water_depth),
        extra={"diffraction": force("diffraction_force"), "froude_krylov": force("Froude_Krylov_force")},
        source={"engine": "capytaine (test conversion)"}, lpp=20.0, beam=8.0, draft=2.0)
    return sk.HydroDB(out)


def read_capytaine_netcdf(path) -> xr.Dataset:
    """Capytaine's netCDF (complex split along a ``complex`` dim) merged back into complex values."""
    with xr.open_dataset(path, engine="scipy") as raw:
        raw = raw.load()
    for name in list(raw.data_vars):
        if "complex" in raw[name].dims:
            raw[name] = raw[name].sel(complex="re") + 1j * raw[name].sel(complex="im")
    return raw.drop_dims("complex")


@pytest.fixture(scope="session")
def analytic_db():
    """The builder :func:`build_analytic_db` (keyword overrides: omega, heading, hull attributes)."""
    return build_analytic_db


@pytest.fixture(scope="session")
def capytaine_converter():
    """The test conversion :func:`capytaine_to_hydrodb`."""
    return capytaine_to_hydrodb


@pytest.fixture(scope="session")
def capytaine_reader():
    """The test reader :func:`read_capytaine_netcdf`."""
    return read_capytaine_netcdf


@pytest.fixture(scope="session")
def box_barge_db(data_dir) -> sk.HydroDB:
    """The Capytaine box barge of shared/data (headings 0–180° step 45°, 10 finite ω)."""
    return capytaine_to_hydrodb(read_capytaine_netcdf(data_dir / "hydro/generated/box_barge/box_barge.nc"))
