"""``write_float_csv`` (the fast writer of raos.csv) writes the same bytes as the generic ``write_csv``.

Reference: ``write_csv`` itself (csv module, ``f"{v:.6g}"`` per value); exact byte equality, for any floats
including inf, NaN, -0.0, subnormal and huge values (hypothesis).
"""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from seakeep_core.analysis._output import write_csv, write_float_csv

floats = st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 5).flatmap(lambda n: st.lists(st.lists(floats, min_size=n, max_size=n), min_size=0,
                                                      max_size=12)))
def test_same_bytes_as_write_csv(tmp_path_factory, rows):
    """Byte-identical to write_csv for the same header and rows (so raos.csv did not change)."""
    folder = tmp_path_factory.mktemp("csv")
    n = len(rows[0]) if rows else 2
    header = [f"column_{i}_m" for i in range(n)]
    columns = [np.array([r[i] for r in rows], float) for i in range(n)]
    write_csv(folder / "generic.csv", header, ([float(v) for v in r] for r in rows))
    write_float_csv(folder / "fast.csv", header, columns)
    assert (folder / "fast.csv").read_bytes() == (folder / "generic.csv").read_bytes()
