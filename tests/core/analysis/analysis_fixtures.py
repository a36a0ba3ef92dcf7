"""The valid analysis text and synthetic database shared by the analysis tests."""

from __future__ import annotations

import numpy as np

import seakeep_core as sk

VALID = """
title = "test analysis"

[vessel]
name = "test barge"
hydrodb = "db.nc"

[loading]
mass = 1.0e6
cog = [50.0, 0.0, 4.0]
radii_of_gyration = [6.0, 25.0, 25.0]
gmt = 2.0
gml = 120.0

[[damping]]
model = "linear"
fraction = { roll = 0.05 }

[motions]
speeds_kn = [0.0, 5.0]

[[response]]
kind = "motion"
label = "roll"
dof = "roll"

[[response]]
kind = "point_acceleration"
label = "acc_z@bow"
point = [90.0, 0.0, 8.0]
axis = "z"

[[sea_state]]
name = "design"
[[sea_state.component]]
name = "jonswap"
parameters = { hs = 3.0, tp = 9.0, gamma = 3.3 }
direction_deg = 180.0

[statistics]
ship_heading_deg = [0.0, 90.0, 180.0, 270.0]

[checks]
allow_implausible_periods = true  # synthetic 100 m barge of 0.5 m draft: heave 1.9 s, roll 2.8 s
"""


def write_database(path):
    """A 100 m barge-like database with smooth frequency-dependent coefficients (seakeep netCDF)."""
    omega = np.linspace(0.2, 2.5, 24)
    heading = np.deg2rad(np.arange(0.0, 181.0, 30.0))
    a = np.diag([5e4, 3e5, 8e5, 2e6, 5e8, 5e8]) * (1 + 0.2 / (1 + omega**2))[:, None, None]
    b = np.diag([1e3, 5e4, 6e5, 1e5, 2e8, 2e8]) * (omega**2 * np.exp(-omega))[:, None, None]
    f = np.zeros((omega.size, heading.size, 6), complex)
    k = omega**2 / 9.81
    f[:, :, 2] = (1025 * 9.81 * 2000.0 * np.exp(-k * 3.0))[:, None]
    f[:, :, 3] = (2e6 * np.sin(heading))[None, :] * np.exp(-k * 3.0)[:, None]
    f[:, :, 4] = (-1e7j * np.cos(heading))[None, :] * (omega / 2.5)[:, None]
    c = np.diag([0.0, 0.0, 1025 * 9.81 * 2000.0, 0.0, 0.0, 0.0])
    ds = sk.build_dataset(omega=omega, heading=heading, added_mass=a, radiation_damping=b, excitation=f,
                          hydrostatic_stiffness=c, reference_point=(50.0, 0.0, 0.0), displacement_volume=1e6 / 1025,
                          lpp=100.0, beam=20.0, draft=0.5)
    sk.HydroDB(ds).to_netcdf(path)
    return path
