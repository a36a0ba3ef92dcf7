"""Scatter diagrams: the built-in IACS Rec. 34 table, the CSV layout, records, and bad input.

Reference for the built-in table: shared/data/waves/scatter/README.md — table total 99 999.8 per
100 000 and the published row marginals (3050, 22575, 23810, 19128, 13289, 8328, 4806, 2586, 1309,
626, 285, 124, 51, 21, 8, 3, 1), which the transcription matches to the published rounding (±0.5).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from seakeep_core import InputError, SeakeepWarning
from seakeep_core.criteria import ScatterDiagram

PUBLISHED_HS_MARGINALS = [3050, 22575, 23810, 19128, 13289, 8328, 4806, 2586, 1309, 626, 285, 124, 51, 21, 8, 3, 1]


def test_builtin_iacs_rec34():
    sd = ScatterDiagram.builtin("iacs-rec34-north-atlantic")
    assert sd.probability.shape == (17, 18) and sd.period_kind == "tz"
    np.testing.assert_array_equal(sd.hs_edges, np.arange(18.0))
    np.testing.assert_array_equal(sd.period_edges, np.arange(1.0, 20.0))
    assert sd.total == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(sd.probability.sum(axis=1) * 99999.8, PUBLISHED_HS_MARGINALS, atol=0.5)
    # first row as published (README): ... 1.3, 133.7, 865.6, 1186.0 per 100 000 at Tz 3.5 ... 6.5 s
    np.testing.assert_allclose(sd.probability[0, 2:6] * 99999.8, [1.3, 133.7, 865.6, 1186.0], atol=1e-9)
    assert "iacs-rec34-north-atlantic" in ScatterDiagram.builtins()
    with pytest.raises(InputError, match="no built-in sea area 'iacs'"):
        ScatterDiagram.builtin("iacs")


def test_csv_round_trip_and_range_labels(tmp_path):
    sd = ScatterDiagram.builtin("iacs-rec34-north-atlantic")
    path = tmp_path / "sd.csv"
    sd.to_csv(path)
    back = ScatterDiagram.from_csv(path)
    np.testing.assert_allclose(back.probability, sd.probability, rtol=1e-15)
    np.testing.assert_array_equal(back.hs_edges, sd.hs_edges)
    np.testing.assert_array_equal(back.period_edges, sd.period_edges)
    assert back.period_kind == "tz"


def write(tmp_path, text):
    path = tmp_path / "s.csv"
    path.write_text(text, encoding="utf-8")
    return path


def test_csv_counts_and_probabilities(tmp_path):
    counts = write(tmp_path, "# comment\nhs_m,tp_5,tp_7,tp_9\n1,10,20,0\n3,5,15,50\n")
    sd = ScatterDiagram.from_csv(counts)
    assert sd.period_kind == "tp"
    np.testing.assert_allclose(sd.hs_edges, [0, 2, 4])
    np.testing.assert_allclose(sd.period_edges, [4, 6, 8, 10])
    np.testing.assert_allclose(sd.probability, np.array([[10, 20, 0], [5, 15, 50]]) / 100)
    np.testing.assert_allclose(sd.period_probability, [0.15, 0.35, 0.5])
    probs = write(tmp_path, "hs_m,tz_4-6,tz_6-8\n0-1,0.2,0.3\n1-2.5,0.1,0.3\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sd = ScatterDiagram.from_csv(probs)
    assert any(issubclass(w.category, SeakeepWarning) and "sum to 0.9" in str(w.message) for w in caught)
    assert sd.total == pytest.approx(0.9)  # kept as given
    np.testing.assert_allclose(sd.hs_edges, [0, 1, 2.5])
    assert ScatterDiagram.from_csv(probs, normalise=True).total == pytest.approx(1.0)


@pytest.mark.parametrize(("text", "message"), [
    ("hs_m,tz_5,tz_6\n1,3,-2\n", r"line 2 \(hs 1\), column 'tz_6': value -2 must be finite and >= 0"),
    ("hs_m,tz_6,tz_5\n1,3,2\n", "period column classes are not sorted: '5' follows '6'"),
    ("hs_m,tz_4-5,tz_6-7\n1,3,2\n", "not contiguous: '6-7' follows '4-5'"),
    ("hs_m,tz_5,tz_6\n3,1,1\n1,1,1\n", "hs row classes are not sorted: '1' follows '3'"),
    ("hs_m,tz_5,tp_6\n1,1,1\n", "one kind"),
    ("hs_m,tz_5,tz_6\n1,1\n", "line 2: 2 cells, but the header has 3"),
    ("hs_m,tz_5,tz_6\n1,1,x\n", "column 'tz_6': 'x' is not a number"),
    ("height,tz_5,tz_6\n1,1,1\n", "first header cell must be 'hs_m'"),
])
def test_csv_errors_name_line_and_column(tmp_path, text, message):
    with pytest.raises(InputError, match=message):
        ScatterDiagram.from_csv(write(tmp_path, text))


def test_array_errors():
    with pytest.raises(InputError, match=r"row 1 \(hs class\), column 0 \(period class\) is -1\.0"):
        ScatterDiagram.from_array([[1, 2], [-1, 3]], [0, 1, 2], [4, 5, 6])
    with pytest.raises(InputError, match="hs_edges must be strictly increasing: edge 2 \\(1\\) follows 2"):
        ScatterDiagram.from_array([[1, 2], [1, 3]], [0, 2, 1], [4, 5, 6])
    with pytest.raises(InputError, match="shape \\(2, 2\\), expected"):
        ScatterDiagram.from_array([[1, 2], [1, 3]], [0, 1, 2], [4, 5])


def test_partial_bin_counting():
    """P(Hs < h) counts whole cells below h and the cut cell pro rata (Hs uniform in a class)."""
    sd = ScatterDiagram.from_array([[0.2, 0.1], [0.3, 0.4]], [0, 1, 3], [4, 6, 8])
    # h = 2 m in period class 0: 0.2 + 0.3 · (2 − 1)/(3 − 1); h = 0.25 m in class 1: 0.1 · 0.25
    np.testing.assert_allclose(sd.probability_below([2.0, 0.25]), [0.2 + 0.15, 0.025], rtol=1e-15)
    np.testing.assert_allclose(sd.probability_below([np.inf, 0.0]), [0.5, 0.0])


def test_from_ndbc_benchmark_records(data_dir):
    """Dataset A of the EC benchmark (NDBC, 1996-2005): 82 805 hourly sea states, Hs max 7.10 m
    (records/ec-benchmark/README.md); all are counted once."""
    path = data_dir / "waves" / "records" / "ec-benchmark" / "A.txt"
    sd = ScatterDiagram.from_records_file(path, bins=(0.5, 1.0), name="ndbc-a")
    assert sd.total == pytest.approx(1.0)
    assert sd.source.startswith("82805 records")
    assert sd.hs_edges[-1] == pytest.approx(7.5)  # 0.5 m classes up to the class holding 7.10 m
    assert sd.period_kind == "tz" and sd.name == "ndbc-a"


def test_from_coastdat_records_and_explicit_bins(data_dir):
    """coastDat-2 North Sea 2014: 8 760 hourly rows, Hs max 8.36 m, Tz max 10.17 s (virocon README)."""
    path = data_dir / "waves" / "records" / "virocon" / "coastDat2_oneyear.csv"
    sd = ScatterDiagram.from_records_file(path, bins=(np.arange(0.0, 10.0), np.arange(0.0, 12.0)))
    counts = sd.probability * 8760
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-9)
    assert counts.sum() == pytest.approx(8760)
    with pytest.raises(InputError, match="fall outside the bin edges"):
        ScatterDiagram.from_records_file(path, bins=(np.arange(0.0, 6.0), 1.0))
    with pytest.raises(InputError, match="no column matches 'peak period'"):
        ScatterDiagram.from_records_file(path, period_column="peak period")


def test_records_errors():
    with pytest.raises(InputError, match="hs\\[1\\] = nan"):
        ScatterDiagram.from_records([1.0, np.nan], [5.0, 6.0])
    with pytest.raises(InputError, match="equal length"):
        ScatterDiagram.from_records([1.0], [5.0, 6.0])
