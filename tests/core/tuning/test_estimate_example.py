"""examples/digital_twin (quick version): seed 002's identification logic and the joint estimate on the monohull.

Source: seed 002 §"Parameter identification" (Tables 5–8): one measurement is reproduced by several
parameters; a second sea state excludes XCG; a second response type identifies GMT. The truth is known
(synthetic measurements by ``predict``): GMT 0.80 m against the model's 0.71 m; step 4 adds roll damping.
"""

from __future__ import annotations

import importlib.util
import warnings
from pathlib import Path

import numpy as np
import pytest

import seakeep_core as sk

EXAMPLE = Path(__file__).parents[3] / "examples" / "digital_twin" / "digital_twin.py"


@pytest.fixture(scope="module")
def result():
    spec = importlib.util.spec_from_file_location("digital_twin", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sk.SeakeepWarning)
        return module, module.run(quick=True)


def test_one_measurement_does_not_identify(result):
    """(1) GMT, roll damping and XCG each reproduce V_P90 at the tip in SS1 (identify: "untested", a root each);
    GMT's value is the truth (1e-3 m)."""
    module, r = result
    assert r["one_measurement"] == {"gmt": "untested", "damping_roll": "untested", "xcg": "untested"}
    assert r["roots"]["gmt"][0] == pytest.approx([module.TRUE_GMT], abs=1e-3)


def test_two_sea_states_exclude_xcg(result):
    """(2) With SS2 too, GMT's two values agree and XCG's do not (a loading parameter must agree); roll damping,
    sea-state dependent, cannot be tested by another sea state (seed 002 Table 6)."""
    _, r = result
    assert r["two_sea_states"] == {"gmt": "consistent", "damping_roll": "untested", "xcg": "inconsistent"}


def test_two_response_types_identify_gmt(result):
    """(3) V_P90 at the tip and roll P90 in SS1: only GMT's values agree."""
    _, r = result
    assert r["two_responses"] == {"gmt": "consistent", "damping_roll": "inconsistent", "xcg": "inconsistent"}


def test_joint_estimate_recovers_gmt_and_damping(result):
    """(4) Noisy measurements (3-h record noise, seed 1): GMT and roll damping identified, truth inside the 95 %
    intervals, GMT's interval narrower than ±0.05 m; XCG (not changed) stays near its prior."""
    module, r = result
    post = r["posterior"]
    gmt, zeta = post["gmt"], post["damping_roll"]
    assert gmt["lower"] < module.TRUE_GMT < gmt["upper"] and gmt["upper"] - gmt["lower"] < 0.1
    assert zeta["lower"] < module.TRUE_DAMPING < zeta["upper"]
    assert gmt["verdict"] == zeta["verdict"] == "identified"
    assert np.all(np.abs(post.predicted - post.observed) < 4 * post.sigma)
