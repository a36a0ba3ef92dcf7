"""The same Capytaine box barge through three engines gives the same HydroDB.

Sources: ``box_barge.nc`` (Capytaine netCDF), ``box_barge.1/.3/.hst`` (Capytaine's WAMIT exporter:
transposed ``.1``, ULEN = 1, e^{+iωt}), ``nemoh_like/`` (Capytaine's Nemoh imitation, e^{−iωt}) and
the arrays they were written from, ``box_barge_reference.npz`` (e^{−iωt}) — formats.md §4.7, §5.5,
§11. The text exports carry 7 significant digits: rtol = 1e-5 plus atol = 1e-6 × the largest entry
(formats.md §12); the netCDF is float64.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

SOLVERS = ("capytaine", "wamit", "nemoh")


@pytest.fixture(scope="module")
def ref(data_dir):
    with np.load(data_dir / "hydro/generated/box_barge/box_barge_reference.npz") as z:
        return {k: z[k] for k in z.files}


def close(actual, expected):
    expected = np.asarray(expected)
    np.testing.assert_allclose(actual, expected, rtol=1e-5, atol=1e-6 * np.abs(expected).max())


@pytest.mark.parametrize("solver", SOLVERS)
def test_each_engine_matches_the_reference_arrays(load, ref, solver):
    ds = load("box_barge", solver).dataset
    close(ds.omega, ref["omega"][1:-1])
    np.testing.assert_allclose(ds.heading, ref["wave_direction_rad"], atol=1e-7)
    close(ds.added_mass[0], ref["added_mass"][1:-1])
    close(ds.radiation_damping[0], ref["radiation_damping"][1:-1])
    close(ds.excitation[0], np.conj(ref["excitation_force"][1:-1]))
    close(ds.hydrostatic_stiffness, ref["hydrostatic_stiffness"])
    assert (ds.attrs["rho"], ds.attrs["g"], ds.attrs["water_depth"]) == (1025.0, 9.81, np.inf)
    np.testing.assert_allclose(ds.attrs["reference_point"], [0, 0, 0])
    close(ds.attrs["waterplane_area"], 160.0)


@pytest.mark.parametrize("solver", ["capytaine", "wamit"])
def test_zero_and_infinite_frequency_limits(load, ref, solver):
    """ω = 0 and ω = ∞ rows (PER = −1 and 0 in WAMIT); the Nemoh export has none."""
    ds = load("box_barge", solver).dataset
    close(ds.added_mass_zero[0], ref["added_mass"][0])
    close(ds.added_mass_inf[0], ref["added_mass"][-1])


@pytest.mark.parametrize(("a", "b"), list(itertools.combinations(SOLVERS, 2)))
def test_engines_agree_pairwise(load, a, b):
    """Every shared variable and hull particular agrees between each pair of engines."""
    da, db = load("box_barge", a).dataset, load("box_barge", b).dataset
    shared = sorted(set(da.data_vars) & set(db.data_vars))
    assert {"added_mass", "radiation_damping", "excitation", "hydrostatic_stiffness"} <= set(shared)
    for name in shared:
        close(da[name].values, db[name].values)
    for attr in ("waterplane_area", "displacement_volume", "center_of_buoyancy", "center_of_flotation"):
        if attr in da.attrs and attr in db.attrs:
            np.testing.assert_allclose(da.attrs[attr], db.attrs[attr], rtol=1e-6, atol=1e-9)
