"""The motions path refuses corrupt databases with a clean error, never ZeroDivisionError or NaN RAOs.

Source: issue 9 §4 (corruptions found by the mutation fuzzer, tests/fuzz). No numerical tolerance:
each case asserts the error class and that the message names the variable.
"""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core import HydroDBError, InputError

LOADING = dict(mass=1025.0 * 1000.0, cog=(0.0, 0.0, 0.0), radii_of_gyration=(5.0, 20.0, 20.0), gmt=1.0, gml=50.0)


def _db(make_db, **attrs):
    db = make_db(force=[0, 0, 1e5, 0, 0, 0])
    db.dataset.attrs.update(attrs)
    return db


@pytest.mark.parametrize("volume", [0.0, -3.0, np.inf, np.nan, "text"])
def test_restoring_matrix_refuses_a_bad_database_volume(make_db, volume):
    lc = sk.LoadingCondition(**LOADING)
    with pytest.raises(HydroDBError, match="displacement_volume"):
        lc.restoring_matrix(_db(make_db, displacement_volume=volume))


@pytest.mark.parametrize(("attr", "value"), [("rho", np.inf), ("g", 0.0), ("rho", "abc"), ("g", np.nan),
                                             ("reference_point", [0.0, np.nan, 0.0]),
                                             ("displacement_volume", 0.0)])
def test_solve_refuses_bad_constants(make_db, attr, value):
    with pytest.raises(HydroDBError, match=attr):
        sk.solve_motions(_db(make_db, **{attr: value}), sk.LoadingCondition(**LOADING))


@pytest.mark.parametrize("value", [np.nan, np.inf, 1e308])
def test_solve_refuses_corrupt_coefficients(make_db, value):
    db = _db(make_db)
    db.dataset["radiation_damping"].values[0, 3, 2, 2] = value
    with pytest.raises(HydroDBError, match="radiation_damping"):
        sk.solve_motions(db, sk.LoadingCondition(**LOADING))


def test_solve_refuses_an_emptied_axis(make_db):
    db = sk.HydroDB(_db(make_db).dataset.isel(speed=slice(0, 0)))
    with pytest.raises(HydroDBError, match="'speed' is empty"):
        sk.solve_motions(db, sk.LoadingCondition(**LOADING))


def test_overflowing_motions_are_an_error_not_nan(make_db):
    """Additional damping of 1e308 (what a corrupt damping model could return) overflows the equations of
    motion: InputError naming the frequency, not NaN RAOs."""
    from seakeep_core.motions._solve import MotionSystem

    db = _db(make_db)
    system = MotionSystem(db, sk.LoadingCondition(**LOADING), db.omega, db.heading, np.zeros(1))
    with pytest.raises(InputError, match="non-finite motions at omega"):
        system.solve(np.full((6, 6), 1e308))
