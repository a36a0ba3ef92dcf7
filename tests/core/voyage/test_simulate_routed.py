"""The weather-routing hook of ``voyage.simulate``: ``route`` may be a callable departure → Route.

Sources: the callable path must equal the plain path exactly (same code per group of departures): a callable
returning a fixed Route gives the identical Dataset values; two routes chosen by departure give, per departure,
exactly the results of separate simulations of each route on its own departures (rtol 0).
"""

from __future__ import annotations

import numpy as np
import pytest
from voyage_cases import DEPARTURES, no_warning

from seakeep_core.errors import InputError
from seakeep_core.voyage import Route, simulate


def test_fixed_route_callable_equals_the_route(route, hindcast, barge_transfers, small_pack):
    """A callable returning the same Route → the same utilisations, maxima and success rate (exact)."""
    with no_warning():
        plain = simulate(route, hindcast, barge_transfers, small_pack, departures=DEPARTURES)
    with no_warning():
        hooked = simulate(lambda dep: route, hindcast, barge_transfers, small_pack, departures=DEPARTURES)
    for name in ("utilisation", "max_utilisation", "criterion_max_utilisation", "statistic", "success"):
        np.testing.assert_array_equal(hooked[name].values, plain[name].values)
    assert float(hooked["success_rate"]) == float(plain["success_rate"])
    assert hooked.attrs["n_routes"] == 1


def test_two_routes_by_departure_equal_separate_simulations(route, hindcast, barge_transfers, small_pack):
    """Even departures sail the 2-leg route, odd ones a 1-leg direct route: per departure, identical to separate
    simulations; legs beyond the direct route's are NaN; the success rate is over all departures."""
    direct = Route([(57.0, 1.0), (51.0, -4.5)], speed_kn=8.0, name="direct")
    plan = lambda dep: route if int((dep - DEPARTURES[0]) / np.timedelta64(1, "D")) % 2 == 0 else direct  # noqa: E731
    with no_warning():
        hooked = simulate(plan, hindcast, barge_transfers, small_pack, departures=DEPARTURES)
    with no_warning():
        even = simulate(route, hindcast, barge_transfers, small_pack, departures=DEPARTURES[0::2])
    with no_warning():
        odd = simulate(direct, hindcast, barge_transfers, small_pack, departures=DEPARTURES[1::2])
    np.testing.assert_array_equal(hooked["departure"].values, DEPARTURES.astype("datetime64[ns]"))
    for name in ("max_utilisation", "criterion_max_utilisation", "success"):
        np.testing.assert_array_equal(hooked[name].values[0::2], even[name].values)
        np.testing.assert_array_equal(hooked[name].values[1::2], odd[name].values)
    np.testing.assert_array_equal(hooked["utilisation"].values[1::2, :1], odd["utilisation"].values)
    assert np.all(np.isnan(hooked["utilisation"].values[1::2, 1:]))
    assert list(hooked["route_name"].values[:2]) == [route.name, "direct"]
    assert float(hooked["success_rate"]) == pytest.approx(hooked["success"].values.mean(), abs=0)
    assert hooked.attrs["n_routes"] == 2


def test_callable_must_return_a_route(hindcast, barge_transfers, small_pack):
    with pytest.raises(InputError, match=r"expected a seakeep_core\.voyage\.Route"):
        simulate(lambda dep: [(57.0, 1.0), (51.0, -4.5)], hindcast, barge_transfers, small_pack,
                 departures=DEPARTURES)
