"""``seakeep_core.parsing``: the text, number and unit-system helpers shared by the solver-file engines.

References: Fortran list-directed output writes ``D`` exponents (``-0.1D+01``); the unit systems are
those of Sesam's and AQWA's manuals as summarised in docs/engines/sesam.md (g = 9.81 m/s², 9810 mm/s²
or 32.174 ft/s²; ρ of water 990–1060 kg/m³). Factors are exact powers: tolerance 1e-12 relative.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from seakeep_core import HydroDBError, parsing


@given(st.floats(allow_nan=False, allow_infinity=False, width=64))
def test_number_reads_fortran_and_c_exponents(x):
    text = f"{x:.15E}"
    assert parsing.number(text) == float(text)
    assert parsing.number(text.replace("E", "D")) == float(text)
    assert parsing.number(text.replace("E", "d")) == float(text)


def test_number_and_leading_numbers_never_raise():
    assert parsing.number("abc") is None and parsing.number("") is None
    assert parsing.leading_numbers("1 2.5D0 -3e1 name 4") == [1.0, 2.5, -30.0]
    assert parsing.leading_numbers("") == []


def test_read_text_decodes_any_byte_and_names_a_missing_file(tmp_path):
    (tmp_path / "f.dat").write_bytes(b"1.0 \xff\xfe 2.0\n")
    assert parsing.read_text(tmp_path / "f.dat").split()[0] == "1.0"
    with pytest.raises(HydroDBError, match=r"missing.dat: cannot read the file"):
        parsing.read_text(tmp_path / "missing.dat")


@pytest.mark.parametrize(("g", "rho", "length", "mass"), [
    (9.81, 1025.0, 1.0, 1.0),            # SI
    (9.81, 1.025, 1.0, 1e3),             # tonnes, kN
    (9.81, 1.025e-3, 1.0, 1e6),          # 10⁶ kg, MN (Sesam's usual)
    (9810.0, 1.025e-9, 1e-3, 1e3),       # mm and tonnes: ρ = 1.025 t/m³ = 1.025e-9 t/mm³
    (32.174, 1.9888, 0.3048, 14.593903),  # ft and slug
])
def test_infer_units(g, rho, length, mass):
    units = parsing.infer_units(g, rho, where="file")
    assert (units.length_m, units.mass_kg) == (length, mass) and "inferred" in units.describe()
    assert 990 <= units.density(rho) <= 1060
    r = np.array([0, 0, 0, 1, 1, 1])
    np.testing.assert_allclose(units.matrix_factor(), mass * length ** np.add.outer(r, r), rtol=1e-12)
    np.testing.assert_allclose(units.force_factor() / units.motion_factor(), mass * length ** (2 * r), rtol=1e-12)


def test_unknown_units_name_the_file_and_the_override():
    with pytest.raises(HydroDBError, match=r"G1.SIF, record WGLOBDEF: unknown units: gravity g = 3.0 .*length_unit_m="):
        parsing.infer_units(3.0, 1025.0, where="G1.SIF, record WGLOBDEF")
    with pytest.raises(HydroDBError, match=r"unknown units: water density rho = 5.0 .*mass_unit_kg="):
        parsing.infer_units(9.81, 5.0, where="x")
    with pytest.raises(HydroDBError, match=r"water density is 1.025e\+06 kg/m³"):
        parsing.infer_units(9.81, 1025.0, where="x", mass_unit_kg=1e3)
    assert parsing.infer_units(1.0, 1.0, where="x", length_unit_m=1.0, mass_unit_kg=1025.0).how == "given"
