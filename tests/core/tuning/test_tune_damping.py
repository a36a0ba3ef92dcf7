"""tune_damping as the one-parameter, one-measurement case of identify (issue 14 §3)."""

from __future__ import annotations

import numpy as np
import pytest
from tuning_cases import HELD, oscillator_model, roll_sea

import seakeep_core as sk


def _significant_roll(sea):
    return lambda rao: sk.short_term(rao.dof("roll"), sea, ship_heading=np.pi / 2).significant


def test_linear_fraction_tunes_instead_of_crashing():
    """``parameter="fraction"`` of the linear model used to crash (TypeError: attrs.evolve put a float where the
    per-DOF dict goes). It now tunes the single DOF entry: the target made with ζ = 0.08 gives back 0.08 within
    Brent's rtol (1e-6 asked, 1e-5 asserted) and the statistic matches to 1e-6."""
    model, sea = oscillator_model(), roll_sea()
    stat = _significant_roll(sea)
    options = {"restrained": HELD, "checks": None, "omegas": sea.omega}
    truth = sk.solve_motions(model.hydrodb, model.loading, damping=sk.damping("linear", fraction={"roll": 0.08}),
                             **options)
    result = sk.tune_damping(model.hydrodb, model.loading, model=sk.damping("linear", fraction={"roll": 0.03}),
                             parameter="fraction", bracket=(0.01, 0.3), target=stat(truth), statistic=stat, rtol=1e-6,
                             **options)
    assert result.parameter == "fraction[roll]"
    assert result.value == pytest.approx(0.08, rel=1e-5)
    assert result.achieved == pytest.approx(stat(truth), rel=1e-6)
    assert result.model.fraction == {"roll": pytest.approx(0.08, rel=1e-5)} and result.roots == (result.value,)


def test_per_dof_field_needs_dof_when_ambiguous():
    model, sea = oscillator_model(), roll_sea()
    two = sk.damping("linear", fraction={"roll": 0.03, "heave": 0.02})
    kwargs = {"bracket": (0.01, 0.3), "target": 0.1, "statistic": _significant_roll(sea), "restrained": HELD,
              "checks": None}
    with pytest.raises(sk.InputError, match=r"'fraction' holds one value per DOF .*say which with dof="):
        sk.tune_damping(model.hydrodb, model.loading, model=two, parameter="fraction", **kwargs)
    with pytest.raises(sk.InputError, match="no entry for dof 'pitch'"):
        sk.tune_damping(model.hydrodb, model.loading, model=two, parameter="fraction", dof="pitch", **kwargs)
    with pytest.raises(sk.InputError, match="has no parameter 'fractoin'"):
        sk.tune_damping(model.hydrodb, model.loading, model=two, parameter="fractoin", **kwargs)
    result = sk.tune_damping(model.hydrodb, model.loading, model=two, parameter="fraction", dof="roll",
                             **{**kwargs, "target": _significant_roll(sea)(sk.solve_motions(
                                 model.hydrodb, model.loading, damping=sk.damping("linear", fraction={
                                     "roll": 0.1, "heave": 0.02}), restrained=HELD, checks=None))})
    assert result.value == pytest.approx(0.1, rel=1e-3) and result.model.fraction["heave"] == 0.02
