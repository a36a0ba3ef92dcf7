"""Joint estimate and noise model on a TuningModel: the 1-DOF roll oscillator (tuning_cases.py).

Sources: the oscillator's closed-form roll spectrum (analytic |H|² × wave spectrum) for the noise model;
noise-free synthetic measurements made by ``predict`` at known parameters for the estimate.
"""

from __future__ import annotations

import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from tuning_cases import A44, F44, KXX, MASS, RHO, G, roll_sea

import seakeep_core as sk
from seakeep_core.tuning import Measurement, predict
from seakeep_core.tuning._estimate import Prior, estimate
from seakeep_core.tuning._noise import measurement_noise, record_noise


def _roll_spectrum(sea, gmt=1.5, zeta=0.05):
    inertia = MASS * KXX**2 + A44
    c44 = RHO * G * (MASS / RHO) * gmt
    b = zeta * 2 * np.sqrt(inertia * c44)
    w = sea.omega
    h2 = F44**2 / ((c44 - w**2 * inertia) ** 2 + (w * b) ** 2)
    return w, h2 * sea.variance.sum(axis=-1) / np.gradient(w)


@pytest.mark.parametrize("statistic", ["rms", "p90_max"])
def test_measurement_noise_equals_the_spectrum_formula(oscillator, statistic):
    """Zero speed, long-crested: the model's noise equals record_noise on the analytic roll spectrum (1 %).

    (1 %: the trapezoid of record_noise vs the per-cell sum of the model path.)
    """
    sea = roll_sea()
    m = Measurement("roll", sea, value=0.1, ship_heading_deg=90.0, statistic=statistic, duration=1800.0)
    w, spectrum = _roll_spectrum(sea)
    _, expected = record_noise(w, spectrum, statistic, 1800.0)
    assert measurement_noise(oscillator, [m])[0] == pytest.approx(expected, rel=0.01)


def _measurements(model, seas, statistics, heading_deg=90.0, rel_std=None):
    out = [Measurement("roll", s, value=1.0, ship_heading_deg=heading_deg, statistic=st, name=f"{st} sea {i}",
                       duration=1800.0)
           for i, s in enumerate(seas) for st in statistics]
    values = predict(model, out)
    return [Measurement(m.response, m.sea_state, value=v, ship_heading=m.ship_heading, statistic=m.statistic,
                        duration=1800.0, name=m.name, std=None if rel_std is None else rel_std * v)
            for m, v in zip(out, values, strict=True)]


def test_estimate_recovers_gmt_and_damping(oscillator):
    """Noise-free RMS and P90 in three sea states at GMT 1.2 m, ζ 0.08 (std 1e-4 of the values); priors
    1.5 ± 0.5 m, 0.04 × e^±0.7: recovered to 1e-3, both identified; threads equal serial. With the record
    noise model instead (30-min records) the truth lies inside the 95 % intervals."""
    truth = oscillator.with_values({"gmt": 1.2, "damping_roll": 0.08})
    seas = [roll_sea(hs=3.0, tp=tp) for tp in (6.0, 8.0, 11.0)]
    priors = [Prior("gmt", 1.5, 0.5), Prior("damping_roll", 0.04, 0.7)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        precise = _measurements(truth, seas, ("rms", "p90_max"), rel_std=1e-4)
        post = estimate(oscillator, precise, priors)
        with ThreadPoolExecutor(2) as pool:
            threaded = estimate(oscillator, precise, priors, executor=pool)
        noisy = estimate(oscillator, _measurements(truth, seas, ("rms", "p90_max")), priors)
    np.testing.assert_allclose(post.value, [1.2, 0.08], rtol=1e-3)
    np.testing.assert_array_equal(threaded.value, post.value)
    assert post.units == ("m", "1")
    assert post.identifiability.verdict == {"gmt": "identified", "damping_roll": "identified"}
    assert np.all(noisy.lower < [1.2, 0.08]) and np.all(noisy.upper > [1.2, 0.08])
    assert np.all(noisy.sigma > 0) and np.all(noisy.sigma < 0.3 * noisy.observed)
    ds = post.to_dataset()
    assert str(ds.measurement.values[0]) == "rms sea 0"


def test_estimate_refuses_unknown_parameters_and_responses(oscillator):
    """A prior on an unknown parameter suggests the name; a measurement of an undefined response is named."""
    sea = roll_sea()
    ok = Measurement("roll", sea, value=0.1, ship_heading_deg=90.0, std=0.01)
    with pytest.raises(sk.InputError, match="did you mean 'gmt'"):
        estimate(oscillator, [ok], [Prior("gtm", 1.0, 0.1)])
    with pytest.raises(sk.InputError, match="no response 'rol'"):
        estimate(oscillator, [Measurement("rol", sea, value=0.1, std=0.01)], [Prior("gmt", 1.0, 0.1)])
    with pytest.raises(sk.InputError, match="no measurements"):
        estimate(oscillator, [], [Prior("gmt", 1.0, 0.1)])
