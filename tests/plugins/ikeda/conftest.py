"""Fixtures for the Ikeda damping tests: the S-175 sections and a HydroDB with its particulars."""

from __future__ import annotations

import numpy as np
import pytest
from ikeda_cases import S175

import seakeep_core


@pytest.fixture(scope="session")
def s175_sections(data_dir):
    """Sections of the S-175 at its design draft 9.5 m, from the shared offsets."""
    from seakeep_ikeda import Sections

    return Sections.from_offsets_csv(data_dir / "hulls" / "s175_offsets_seaway.csv", draft=9.5)


@pytest.fixture(scope="session")
def s175_hydrodb():
    """A HydroDB (build_dataset) with the S-175's particulars and a simple roll-only radiation model."""
    rho, g = 1025.0, 9.81
    omega = np.linspace(0.1, 1.5, 57)  # 0.025 rad/s steps around the roll resonance near 0.36 rad/s
    n = omega.size
    i44 = rho * S175["volume"] * (0.328 * S175["beam"]) ** 2
    added = np.zeros((n, 6, 6))
    damping = np.zeros((n, 6, 6))
    for k in range(6):
        added[:, k, k] = 1e6
        damping[:, k, k] = 1e3
    added[:, 3, 3] = 0.1 * i44
    damping[:, 3, 3] = 1e6 * omega
    stiffness = np.zeros((6, 6))
    stiffness[2, 2] = rho * g * 3152.0
    stiffness[3, 3] = rho * g * S175["volume"] * S175["gm"]
    stiffness[4, 4] = rho * g * S175["volume"] * 206.6
    excitation = np.zeros((n, 1, 6), complex)
    excitation[:, 0, 3] = stiffness[3, 3] * omega**2 / g
    ds = seakeep_core.build_dataset(omega=omega, heading=[np.pi / 2], added_mass=added,
                                    radiation_damping=damping, excitation=excitation,
                                    hydrostatic_stiffness=stiffness, rho=rho, g=g,
                                    reference_point=(87.5, 0.0, S175["kg"]), lpp=S175["lpp"],
                                    beam=S175["beam"], draft=S175["draft"],
                                    displacement_volume=S175["volume"])
    return seakeep_core.HydroDB(ds)
