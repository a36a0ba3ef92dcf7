"""Route scatter diagrams, design Hs and design responses.

References: (1) the scatter diagram's hours sum to the route's duration per voyage (time weights of
the track samples); (2) a scatter built from an exact 3-parameter Weibull distribution gives back the
closed-form quantile h0 + α(−ln p)^(1/β) within 2 % (class-edge fit); (3) one design cell re-computed by
hand: JONSWAP γ 3.3 with cos-2s s = 10 from ``SeaState.from_components`` on the transfers' grid, then
``short_term(...).mpe`` at that Tp and heading, within 0.5 % (spreading quadrature); (4) the 0030/ND
Tp range √(13 Hs) … √(30 Hs) (reference criteria.md §2.3).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import xarray as xr

import seakeep_core as sk
from seakeep_core.errors import InputError
from seakeep_core.voyage import design_hs, design_responses, route_scatter

SPEED = 8.0 * sk.conventions.KNOT
DEPARTURES = np.arange("2001-01-01", "2001-02-07", np.timedelta64(1, "D"), dtype="datetime64[s]")


def test_scatter_sums_to_the_exposure(route, hindcast):
    sc = route_scatter(route, hindcast, DEPARTURES, sectors=12)
    assert float(sc.hours.sum()) == pytest.approx(route.duration / 3600.0, rel=1e-12)
    assert float(sc.probability.sum()) == pytest.approx(1.0, rel=1e-12)
    assert sc.sizes["sector"] == 12 and sc.hours.attrs["units"] == "h"
    assert sc.attrs["n_voyages"] == DEPARTURES.size


def _weibull_scatter(alpha, beta, h0, width=0.25):
    edges = np.arange(0.0, 20.0 + width, width)
    cdf = np.where(edges > h0, 1 - np.exp(-(np.clip(edges - h0, 0, None) / alpha) ** beta), 0.0)
    hours = np.diff(cdf)[None, :, None] * 100.0
    return xr.Dataset({"hours": (("sector", "hs", "tz"), hours), "hs_edges": ("hs_edge", edges)},
                      attrs={"exposure_h": 100.0})


def test_design_hs_recovers_a_known_weibull():
    alpha, beta, h0 = 1.8, 1.4, 0.6
    sc = _weibull_scatter(alpha, beta, h0)
    out = design_hs(sc, return_period_years=10.0)
    p = 3 * 3600.0 / (10 * 365.25 * 86400.0)
    assert float(out.exceedance_probability) == pytest.approx(p)
    assert float(out.design_hs) == pytest.approx(h0 + alpha * (-np.log(p)) ** (1 / beta), rel=0.02)
    voyage = design_hs(sc, exposure="voyage")
    assert float(voyage.design_hs) == pytest.approx(h0 + alpha * np.log(100.0 / 3.0) ** (1 / beta), rel=0.02)
    for kwargs in ({}, {"return_period_years": 10.0, "exposure": "voyage"}, {"return_period_years": -1.0},
                   {"exposure": "season"}):
        with pytest.raises(InputError):
            design_hs(sc, **kwargs)


def test_design_responses_against_a_hand_computed_cell(barge_transfers):
    hs = 6.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        out = design_responses(barge_transfers, hs, speed=SPEED)
    lo, hi = np.sqrt(13 * hs), np.sqrt(30 * hs)
    assert out.tp.values[0] == pytest.approx(lo) and out.tp.values[-1] == pytest.approx(hi)
    np.testing.assert_allclose(out.design_value.values, out.mpe.max(("tp", "heading_deg")).values)
    r = 2  # acc_z@jackup
    tp, heading = float(out.design_tp[r]), float(out.design_heading_deg[r])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)  # STF forward speed of the zero-speed barge
        sea = sk.SeaState.from_components([(sk.spectrum("jonswap", hs=hs, tp=tp, gamma=3.3), 0.0,
                                            sk.spreading("cos2s", s=10.0))], omega=barge_transfers[r].omega.values)
        stats = sk.short_term(barge_transfers[r], sea, ship_heading=np.mod(-np.deg2rad(heading), 2 * np.pi),
                              speed=SPEED)
    assert float(out.design_value[r]) == pytest.approx(float(np.squeeze(stats.mpe)), rel=5e-3)


def test_scatter_from_areas_weights_the_tables_by_time():
    """Two halves of an equatorial route in two areas: the hours are the time-weighted sum of their tables and
    add up to the route's duration; a route partly outside every area is refused."""
    from seakeep_core.criteria import ScatterDiagram
    from seakeep_core.voyage import Route, route_scatter_from_areas

    route = Route([(0.0, 0.0), (0.0, 2.0)], speed_kn=10.0)
    edges_h, edges_t = np.array([0.0, 1.0, 2.0]), np.array([4.0, 6.0, 8.0])
    west = ScatterDiagram.from_array(np.array([[0.5, 0.5], [0.0, 0.0]]), edges_h, edges_t)
    east = ScatterDiagram.from_array(np.array([[0.0, 0.0], [0.0, 1.0]]), edges_h, edges_t)
    areas = {"west": ([(-1, -1), (-1, 1), (1, 1), (1, -1)], west), "east": ([(-1, 1), (-1, 3), (1, 3), (1, 1)], east)}
    sc = route_scatter_from_areas(route, areas, step=60.0)
    half = route.duration / 7200.0
    np.testing.assert_allclose(sc.hours.values, [[0.5 * half, 0.5 * half], [0.0, half]], rtol=0.01)
    assert float(sc.hours.sum()) == pytest.approx(route.duration / 3600.0, rel=1e-9)
    iacs = ScatterDiagram.builtin("iacs-rec34-north-atlantic")
    atlantic = route_scatter_from_areas(route, {"IACS": ([(-5, -5), (-5, 5), (5, 5), (5, -5)], iacs)})
    np.testing.assert_allclose(atlantic.hours.values, iacs.probability / iacs.probability.sum()
                               * route.duration / 3600.0, rtol=1e-12)
    assert 5.0 < float(design_hs(atlantic, return_period_years=10.0).design_hs) < 25.0
    with pytest.raises(InputError, match="outside every sea area"):
        route_scatter_from_areas(route, {"west": areas["west"]})
    with pytest.raises(InputError, match="classes differ"):
        other = ScatterDiagram.from_array(np.ones((2, 2)) / 4, edges_h, edges_t + 1.0)
        route_scatter_from_areas(route, {"west": areas["west"], "east": (areas["east"][0], other)})
