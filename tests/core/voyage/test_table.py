"""UnitHsTable: the voyage's and router's tabulated unit-Hs moments against the direct kernel path."""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.criteria import unit_hs_moments
from seakeep_core.voyage._simulate import default_sea_models
from seakeep_core.voyage._table import UnitHsTable, spread_directions

WIND = default_sea_models()["wind"]  # JONSWAP γ 3.3, cos-2s s = 10
PERIODS = np.geomspace(4.0, 16.0, 48)
# the barge's database ends at 1.6 rad/s: the energy above it is lost alike on both sides of every comparison
pytestmark = pytest.mark.filterwarnings("ignore:the frequency grid:seakeep_core.errors.SeakeepWarning")


@pytest.fixture(scope="module")
def table(barge_transfers):
    return UnitHsTable.build(barge_transfers, spectrum=WIND.factory(), spreading=WIND.spreading, periods=PERIODS,
                             speeds=[0.0], orders=(0, 2))


def _direct(transfers, tp, beta, direction=None):
    """m̂_n straight from the kernel at one (Tp, β): β = θ̄ − ψ with θ̄ = 0, so ψ = −β."""
    m = unit_hs_moments(list(transfers), [tp], spectrum=WIND.factory(), period_kind="tp",
                        ship_heading=[np.mod(-beta, 2 * np.pi)], speed=[0.0], wave_direction=0.0,
                        spreading=WIND.spreading, direction=spread_directions() if direction is None else direction,
                        orders=(0, 2))
    return np.asarray(m.values).reshape(m.sizes["response"], -1)


def test_interpolation_between_grid_points_matches_the_kernel(table, barge_transfers):
    """Source: the kernel (unit_hs_moments) evaluated directly at off-grid (Tp, β) — halfway between the
    table's periods and headings, the worst place for linear interpolation. Tolerance 1 % of each response's
    largest m̂ over the cases (the default grid: 48 periods over 4–16 s, 2.5° headings; measured ≤ 0.3 %)."""
    rng = np.random.default_rng(3)
    i = rng.integers(0, PERIODS.size - 1, 12)
    tp = np.sqrt(PERIODS[i] * PERIODS[i + 1])  # halfway in ln Tp
    beta = (rng.integers(0, table.headings.size, 12) + 0.5) * (table.headings[1] - table.headings[0])
    got = table.moments(tp, beta, np.zeros(12, dtype=int))  # (case, response, order)
    want = np.stack([_direct(barge_transfers, t, b) for t, b in zip(tp, beta, strict=True)])
    scale = np.abs(want).max(axis=0, keepdims=True)
    assert np.max(np.abs(got - want) / scale) < 1e-2


def test_default_spreading_grid_converged(barge_transfers):
    """Source: the same moments on a 1° spreading grid (converged: 2.5° differs from it by ~0.1 %). The default
    5° grid is within 1 % wherever a response is at least 10 % of its largest value; the old 10° grid is not
    (this test tells them apart), which is why the default is 5°."""
    beta = np.deg2rad(np.arange(0.0, 360.0, 15.0))
    tp = 6.0  # short seas: the transfers vary fastest over the spread directions

    def moments(direction):
        return np.stack([_direct(barge_transfers, tp, b, direction) for b in beta])

    reference = moments(spread_directions(np.deg2rad(1.0)))
    significant = reference >= 0.1 * reference.max(axis=0, keepdims=True)

    def error(direction):
        return np.max(np.where(significant, np.abs(moments(direction) / reference - 1.0), 0.0))

    assert error(None) < 1e-2
    assert error(spread_directions(np.deg2rad(10.0))) > 2 * error(None)


@pytest.mark.parametrize(("step_deg", "rtol"), [(5.0, 1e-2), (1.0, 2e-3)])
def test_scales_with_hs_squared(barge_transfers, step_deg, rtol):
    """Source: linearity (seed 001 eq. 3.9) and a second quadrature: a SeaState of Hs = 3 m (spreading
    integrated over each direction cell) has 9 × the unit-Hs moments (spreading sampled at the nodes) on the same
    ω and direction grids. rtol 1e-2 at 5° (measured 0.56 %), 2e-3 at 1° — the two rules converge together."""
    grid = spread_directions(np.deg2rad(step_deg))
    direct = sk.short_term(barge_transfers, sk.SeaState.from_components(
        [(WIND.factory()(hs=3.0, tp=9.0), 0.0, WIND.spreading)], direction=grid,
        omega=barge_transfers[0]["omega"].values),
        ship_heading=[np.pi], speed=[0.0])
    unit = _direct(barge_transfers, 9.0, np.pi, grid)
    np.testing.assert_allclose(np.asarray(direct.m0).ravel(), 9.0 * unit[:, 0], rtol=rtol)


def test_spread_directions_are_centred_on_the_mean():
    """Exact: the grid holds the mean direction (0) and spans the circle evenly."""
    d = spread_directions(np.deg2rad(5.0))
    assert d.size == 72 and np.any(d == 0.0)
    np.testing.assert_allclose(np.diff(d), np.deg2rad(5.0))
