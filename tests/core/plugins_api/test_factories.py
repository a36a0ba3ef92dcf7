"""Factories check keyword names like the analysis file does: did-you-mean, as an InputError naming the component.

Reference: the suggestion is difflib's closest match (seakeep_core._suggest), the same as the TOML loader's.
"""

from __future__ import annotations

import numpy as np
import pytest

import seakeep_core as sk
from seakeep_core.factories import edge_params, parameter_names


@pytest.mark.parametrize(("factory", "name", "kwargs", "match"), [
    (sk.damping, "ikeda", {"bk_lenght": 30.0}, r"damping 'ikeda': unknown parameter 'bk_lenght' \(did you mean "
                                               r"'bk_length'\?\)"),
    (sk.spectrum, "jonswap", {"hs": 3.0, "tp": 9.0, "gama": 3.3}, r"spectrum 'jonswap'.*'gama'.*did you mean 'gamma'"),
    (sk.response, "point_acceleration", {"point": (0, 0, 0), "axis": "z", "lable": "a"},
     r"response 'point_acceleration'.*'lable'.*did you mean 'label'"),
    (sk.spreading, "cos2s", {"ss": 10}, r"spreading 'cos2s'.*'ss'.*its parameters:.*\bs\b"),
])
def test_keyword_typos_get_a_suggestion(factory, name, kwargs, match):
    with pytest.raises(sk.InputError, match=match):
        factory(name, **kwargs)


def test_degree_and_knot_twins_of_component_parameters():
    """A component taking ``x`` [rad] also accepts ``x_deg`` (exact np.deg2rad); both at once is refused."""
    a = sk.response("relative_motion", point=(100.0, 0.0), label="r")
    assert a.label == "r"
    spread = sk.spreading("cos2s", s=10)
    assert spread.s == 10
    fields = parameter_names(type(spread))
    assert "s" in fields
    converted = edge_params({"direction_deg": 90.0}, {"direction"})
    assert converted == {"direction": float(np.deg2rad(90.0))}
    with pytest.raises(sk.InputError, match="either 'direction' or 'direction_deg'"):
        edge_params({"direction": 1.0, "direction_deg": 90.0}, {"direction"})
