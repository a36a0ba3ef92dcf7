"""The spectral edge model of the router (issue 13 §2 "or full 2-D spectra when given") and its re-check.

References: the short-term kernel itself (``moment_array`` / ``response_moments`` on the same 2-D spectrum, the
voyage's spectral path) for the tabulated moments; the parametric :class:`EdgeModel` (unit-Hs tables of the same
JONSWAP + spreading partitions) for a spectral forecast discretised from those partitions; a WAVEWATCH III point
file from the wavespectra test data (tests/data/waves/spectra/wavespectra/ww3file.nc) for a real record.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from _routing_case import (
    END,
    SPEEDS_KN,
    START,
    barge_transfers,
    coarse_storm,
    pack,
    spectra_from_partitions,
    spread_swell_models,
)
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import seakeep_core as sk
from seakeep_core.errors import InputError
from seakeep_core.routing import EdgeModel, Segments, SpectralEdgeModel, corridor_graph, optimise
from seakeep_core.routing._spectral import PSI_GRID_TOLERANCE, _Sea
from seakeep_core.statistics._kernel import moment_array

SPEEDS = np.asarray(SPEEDS_KN) * sk.conventions.KNOT
GRAPH = {"corridor_width_nm": 160.0, "spacing_nm": 8.0, "stencil": 16, "land": False}


@pytest.fixture(scope="module")
def ww3(data_dir):
    from seakeep_core.waves import read_spectra

    return read_spectra(data_dir / "waves/spectra/wavespectra/ww3file.nc")


@pytest.fixture(scope="module")
def partitions():
    """The coarse passing-storm forecast, its spread sea models and the same partitions as 2-D spectra."""
    fc = coarse_storm()
    models = spread_swell_models()
    return fc, models, spectra_from_partitions(fc, models)


def _exact(model, ids, t):
    """The kernel's moments (segment, speed, response, order) on the spectrum interpolated at each (segment, t)."""
    from seakeep_core.metocean import spectra_along_track

    seg = model.segments
    times = model.epoch + np.round(t).astype("timedelta64[s]")
    track = spectra_along_track(model.forecast, seg.mid_lat[ids], seg.mid_lon[ids], times[None, :])
    out = []
    for k, e in enumerate(ids):
        sea = _Sea(track.omega, track.direction, track.variance_at(k)[0])
        m = moment_array(model.transfers, sea, ship_heading=seg.heading[e], speed=model._table_speeds,
                         orders=model.orders, energy_tolerance=1.0)[0][:, :, :, 0, 0]  # (r, o, U)
        out.append(m.transpose(2, 0, 1))
    return np.stack(out)


def _segments(ww3, n=60, seed=1):
    rng = np.random.default_rng(seed)
    return Segments(mid_lat=19.75 + 0.3 * rng.random(n), mid_lon=91.9 + 0.3 * rng.random(n),
                    heading=2 * np.pi * rng.random(n), length=np.full(n, 5e3)), rng


def test_psi_grid_exact_when_headings_commensurate(ww3):
    """The transfer's headings (7.5° steps) are multiples of Δψ = 15°/2: the ψ interpolation is exact, so the
    table equals the kernel's moments on the time-interpolated spectrum at random headings and times to rounding
    (1e-12 of each response's largest moment). Source: ``moment_array`` directly, no table."""
    seg, rng = _segments(ww3)
    model = SpectralEdgeModel(seg, ww3, barge_transfers(), pack(), speeds=SPEEDS, epoch=ww3["time"].values[0])
    assert model.psi_exact and model.refine == 2
    ids = np.arange(seg.size)
    t = np.round(rng.random(seg.size) * 4 * 86400.0)
    got, want = model.moments_at(ids, t), _exact(model, ids, t)
    scale = want.max(axis=(0, 1), keepdims=True)
    np.testing.assert_allclose(got / scale, want / scale, rtol=0, atol=1e-12)


def test_psi_grid_error_is_first_order_and_bounded(ww3):
    """On a ψ grid that misses the kinks (``refine`` 1 and 3: Δψ = 15° and 5°, not divisors of the 7.5° transfer
    grid) the linear interpolation of the piecewise-linear m(ψ) is not exact: its error against the direct kernel
    (fraction of each response's largest moment) falls at least linearly with Δψ, and extrapolated to the 2.5°
    fallback grid stays below PSI_GRID_TOLERANCE. Measured: 3.4 % at 15°, 0.42 % at 5°."""
    seg, rng = _segments(ww3, seed=2)
    ids = np.arange(seg.size)
    t = np.round(rng.random(seg.size) * 4 * 86400.0)
    err = {}
    for refine in (1, 3):
        model = SpectralEdgeModel(seg, ww3, barge_transfers(), pack(), speeds=SPEEDS, epoch=ww3["time"].values[0],
                                  refine=refine)
        assert not model.psi_exact
        want = _exact(model, ids, t)
        err[refine] = float((np.abs(model.moments_at(ids, t) - want) / want.max(axis=(0, 1), keepdims=True)).max())
    assert 1e-6 < err[3] <= err[1] * (5.0 / 15.0) * 1.2
    assert err[1] * (2.5 / 15.0) * 1.2 < PSI_GRID_TOLERANCE


def test_spectral_equals_parametric_on_discretised_partitions(partitions):
    """A spectral forecast discretised from the parametric partitions (48 frequencies 0.03–0.6 Hz, 72 directions)
    gives the parametric EdgeModel's utilisation on every edge of the corridor at five departure times within
    1 % (measured 0.40 %: the frequency bins of the record against the tables' integration and 5° spreading
    grid), and the same feasible speed on ≥ 99 % of (edge, time, speed) (the rest within 1 % of the limit)."""
    fc, models, spectra = partitions
    graph = corridor_graph(START, END, spacing_nm=8.0, width_nm=160.0, stencil=16, land=False)
    seg = Segments.of(graph)
    kw = {"speeds": SPEEDS, "epoch": fc["time"].values[0]}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        para = EdgeModel(seg, fc, barge_transfers(), pack(), sea_models=models, **kw)
    spec = SpectralEdgeModel(seg, spectra, barge_transfers(), pack(), **kw)
    ids = np.arange(seg.size)
    t = np.broadcast_to(np.array([0.0, 5.0, 12.0, 27.0, 40.0]) * 3600.0, (ids.size, 5))
    a, b = para.detail(ids, t), spec.detail(ids, t)
    np.testing.assert_allclose(b.utilisation, a.utilisation, rtol=0.01)
    assert (a.choice == b.choice).mean() >= 0.99
    differ = a.choice != b.choice
    near = np.abs(a.utilisation[differ] - 1.0).min(axis=-1) < 0.01
    assert np.all(near)
    np.testing.assert_allclose(b.hs, a.hs, rtol=0.01)


def test_spectral_route_equals_parametric_route_and_rechecks(partitions):
    """optimise() on the discretised spectra finds the parametric route (same nodes, speeds, duration to 1e-9 h),
    and its re-check on the direct spectral path passes on every leg with the table equal to it to 1e-9."""
    fc, models, spectra = partitions
    kw = {"speeds_kn": SPEEDS_KN, "max_wait": 12 * 3600.0, "wait_step": 3 * 3600.0, **GRAPH}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        a = optimise(START, END, "2001-01-01", fc, barge_transfers(), pack(), sea_models=models, **kw)
    b = optimise(START, END, "2001-01-01", spectra, barge_transfers(), pack(), **kw)
    assert b.attrs["edge_model"] == "2-D spectra" and a.attrs["edge_model"] == "partitions"
    assert a.sizes["leg"] == b.sizes["leg"]
    for name in ("lat_end", "lon_end", "speed_kn"):
        np.testing.assert_allclose(b[name].values, a[name].values, rtol=0, atol=1e-9)
    assert abs(a.attrs["duration_h"] - b.attrs["duration_h"]) < 1e-9
    assert b.attrs["recheck_all_ok"] == 1 and b.attrs["recheck_tolerance"] <= 1e-9
    np.testing.assert_allclose(b["recheck_utilisation"].values, b["utilisation"].values, rtol=1e-9)
    assert b.attrs["gc_legs_violated"] > 0  # the storm makes the great circle unsafe: the route is not trivial


def test_recheck_catches_a_direction_flipped_model(partitions, monkeypatch):
    """A model whose table has the waves turned by 180° (the coming-from / going-to pitfall: ψ grid rolled by half
    a turn) routes through seas it misjudges; the re-check, which reads the spectra directly, flags legs of that
    route (at least one recheck_ok False), so the check is not vacuous."""
    _, _, spectra = partitions
    original = SpectralEdgeModel._tabulate

    def flipped(self, variance, refine):
        original(self, variance, refine)
        self._table = np.roll(self._table, self._table.shape[2] // 2, axis=2)

    monkeypatch.setattr(SpectralEdgeModel, "_tabulate", flipped)
    kw = {"speeds_kn": SPEEDS_KN, "max_wait": 12 * 3600.0, "wait_step": 3 * 3600.0, **GRAPH}
    wrong = optimise(START, END, "2001-01-01", spectra, barge_transfers(), pack(), **kw)
    assert wrong.attrs["recheck_all_ok"] == 0
    bad = ~wrong["recheck_ok"].values
    assert bad.sum() >= 1
    worse = wrong["recheck_utilisation"].values[bad] > wrong.attrs["utilisation_limit"] * (1 + 1e-9)
    slower = wrong["recheck_faster_utilisation"].values[bad] <= wrong.attrs["utilisation_limit"]
    assert np.all(worse | slower)


def test_real_ww3_record_short_route(ww3):
    """A WAVEWATCH III point record (2 sites off Myanmar, 12-hourly): a 25 nm route with allowables scaled
    (× 0.113) so that the sea binds (the route waits 27 h for the sea to ease; the great circle now has 8 legs
    over the limit); every leg re-checks on the direct spectral path (to 1e-9), utilisation ≤ 1, and the legs read
    the record's spectra (Hs within the record's range)."""
    from seakeep_core.metocean import mean_hs

    tight = [type(c)(response=c.response, allowable=c.allowable * 0.113, id=c.id) for c in pack()]
    res = optimise((19.7, 91.85), (20.05, 92.25), "2014-12-01T06:00", ww3, barge_transfers(), tight,
                   speeds_kn=SPEEDS_KN, corridor_width_nm=20.0, spacing_nm=2.0, stencil=16, land=False,
                   max_wait=36 * 3600.0, wait_step=3 * 3600.0)
    assert res.attrs["recheck_all_ok"] == 1
    assert float(res["utilisation"].max()) <= 1.0
    binds = float(res["speed_kn"].min()) < SPEEDS_KN[0] or res.attrs["total_wait_h"] > 0
    assert binds or res.attrs["distance_nm"] > 1.01 * res.attrs["gc_distance_nm"]  # the sea binds the route
    hs = mean_hs(ww3).values
    assert np.all((res["hs"].values > 0.5 * hs.min()) & (res["hs"].values < 2.0 * hs.max()))


def test_bad_spectral_forecasts(ww3):
    """Clean InputErrors: no efth/dir, a start farther than max_site_distance from every site, a corridor reaching
    beyond the sites (94 nm from the nearest, limit 60 nm), a departure outside the record, a gap in the record;
    a warning when the record's energy lies beyond the transfers' frequencies (the barge's RAOs cut at 1.6 rad/s:
    13 % of the WW3 variance; the shipped barge database reaches 3 rad/s, beyond the record's 2.6 rad/s)."""
    kw = {"speeds_kn": SPEEDS_KN, "corridor_width_nm": 20.0, "spacing_nm": 2.0, "stencil": 16, "land": False}
    args = (barge_transfers(), pack())
    seg, _ = _segments(ww3, n=4)
    short = [t.sel(omega=t["omega"] <= 1.6) for t in args[0]]  # the barge's RAOs cut at 1.6 rad/s
    with pytest.warns(sk.SeakeepWarning, match=r"% of the wave variance of the spectral forecast .* outside"):
        SpectralEdgeModel(seg, ww3, short, args[1], speeds=SPEEDS, epoch=ww3["time"].values[0])  # WW3 to 2.6 rad/s
    with pytest.raises(InputError, match="efth"):
        SpectralEdgeModel(seg, ww3.drop_vars("efth"), *args, speeds=SPEEDS, epoch=ww3["time"].values[0])
    with pytest.raises(InputError, match="'dir'"):
        SpectralEdgeModel(seg, ww3.rename({"dir": "direction"}), *args, speeds=SPEEDS, epoch=ww3["time"].values[0])
    with pytest.raises(InputError, match=r"start: .* nm from the nearest spectral site"):
        optimise((18.0, 90.0), (20.05, 92.25), "2014-12-01T06:00", ww3, *args, **kw)
    with pytest.raises(InputError, match="outside the spectral forecast's record"):
        optimise((19.7, 91.85), (20.05, 92.25), "2015-01-01T06:00", ww3, *args, **kw)
    with pytest.raises(InputError, match=r"corridor reaches beyond the spectral sites: segment midpoint .* 94 nm"):
        optimise((19.7, 91.85), (20.05, 92.25), "2014-12-01T06:00", ww3, *args,
                 **{**kw, "corridor_width_nm": 200.0, "spacing_nm": 10.0})
    gappy = ww3.isel(time=[0, 1, 2, 5, 6])
    with pytest.raises(InputError, match="gap"):
        optimise((19.7, 91.85), (20.05, 92.25), "2014-12-01T06:00", gappy, *args, **kw)


def test_edge_model_equals_the_voyage_spectral_path(ww3):
    """Cross-check with the voyage's spectral path (``voyage.simulate`` on the same WW3 record): segments placed at
    the samples of a one-leg route (position, course, time) give, per criterion, the voyage's largest utilisation
    along the leg to rounding (1e-9 relative) for two departures."""
    from seakeep_core.conventions import heading_from_course_deg
    from seakeep_core.voyage import Route, simulate

    route = Route([(19.75, 91.9), (20.0, 92.2)], speed_kn=SPEEDS_KN[1])
    step = 1800.0
    departures = np.array(["2014-12-01T03:00", "2014-12-02T10:00"], dtype="datetime64[s]")
    voyage = simulate(route, ww3, barge_transfers(), pack(), departures=departures, step=step)
    track = route.track(step)
    seg = Segments(mid_lat=np.asarray(track["lat_deg"], dtype=float), mid_lon=np.asarray(track["lon_deg"], dtype=float),
                   heading=heading_from_course_deg(np.asarray(track["course_deg"], dtype=float)),
                   length=np.full(track["elapsed"].size, 1.0))
    model = SpectralEdgeModel(seg, ww3, barge_transfers(), pack(), speeds=SPEEDS, epoch=departures[0])
    ids = np.arange(seg.size)
    speed = list(SPEEDS_KN).index(SPEEDS_KN[1])
    for k, dep in enumerate(departures):
        t = (dep - departures[0]).astype(float) + np.round(track["elapsed"])
        mom = model.moments_at(ids, t)[:, speed]  # (sample, response, order)
        for c, crit in enumerate(model.criteria):
            r = model.responses.index(crit.response)
            u = crit.utilisation({o: mom[:, r, j] for j, o in enumerate(model.orders)})
            np.testing.assert_allclose(u.max(), voyage["utilisation"].values[k, 0, c], rtol=1e-9)


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(alpha=st.floats(-360.0, 360.0), psi=st.floats(0.0, 2 * np.pi), hours=st.floats(0.0, 90.0))
def test_rotating_sea_and_ship_together_changes_nothing(ww3, alpha, psi, hours):
    """Invariant (hypothesis): turning the record's directions by α (``dir`` − α, nautical coming-from: every wave
    turns α counter-clockwise) and the ship heading by the same α leaves every moment unchanged, for any α (the
    relative headings θ − ψ are the same numbers); 1e-12 of the largest moment. Catches a sign error in the
    direction conversion or in the ψ grid's origin."""
    t = np.array([np.round(hours * 3600.0)])
    moments = []
    for turn in (0.0, alpha):
        record = ww3.assign_coords(dir=np.mod(ww3["dir"].values - turn, 360.0))
        seg = Segments(mid_lat=np.array([19.9]), mid_lon=np.array([92.05]),
                       heading=np.array([np.mod(psi + np.deg2rad(turn), 2 * np.pi)]), length=np.array([1e3]))
        model = SpectralEdgeModel(seg, record, barge_transfers(), pack(), speeds=SPEEDS, epoch=ww3["time"].values[0])
        moments.append(model.moments_at(np.array([0]), t))
    scale = moments[0].max(axis=(0, 1), keepdims=True)
    np.testing.assert_allclose(moments[1] / scale, moments[0] / scale, rtol=0, atol=1e-12)


def test_partition_spectra_keeps_the_partitions_energy(partitions):
    """partition_spectra: Hs = 4√m0 of each discretised spectrum (frequency bins of the record, as the router
    reads it) equals √(Hs_wind² + Hs_swell²) of the forecast within 1 % (the 0.03–0.6 Hz range and bins); a
    long-crested partition is refused with a message naming it."""
    from seakeep_core.metocean._spectra import spectra_variance
    from seakeep_core.routing import partition_spectra

    fc, _, spectra = partitions
    _, _, variance = spectra_variance(spectra["efth"].values, spectra["freq"].values, spectra["dir"].values)
    hs = 4.0 * np.sqrt(variance.sum(axis=(-2, -1)))
    want = np.sqrt(fc["hs_wind"].values.astype(float) ** 2 + fc["hs_swell"].values.astype(float) ** 2)
    np.testing.assert_allclose(hs, want, rtol=0.01)
    with pytest.raises(InputError, match="partition 'swell' needs a sea model with a spreading"):
        partition_spectra(fc)
