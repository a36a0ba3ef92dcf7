"""Corrupt counts and indices (a WAMIT mode index of 1e8, an AQWA body count of 1e8, …) are refused
without allocating memory in proportion and with a message of a few lines.

Source: issue 9 §4. Oracle: a :class:`SeakeepError`, a message of at most 6 lines / 1200 characters,
and a Python-heap peak (tracemalloc, which numpy reports to) below 100 MB — the clean files need a few MB.
"""

from __future__ import annotations

import re
import shutil
import tracemalloc

import pytest

import seakeep_core as sk
from seakeep_core import SeakeepError

PEAK_BYTES = 100 * 2**20

#: (engine, case folder, file to corrupt, file to open, regex, replacement, options)
CASES = [
    ("wamit", "box_barge", "box_barge.1", "box_barge.1", r"^(\S+\s+)1(\s)", r"\g<1>100000000\2", {}),
    ("wamit", "box_barge", "box_barge.1", "box_barge.1", r"^(\S+\s+)1(\s)", r"\g<1>1e300\2", {}),
    ("wamit", "box_barge", "box_barge.hst", "box_barge.1", r"^(\s*)1(\s)", r"\g<1>99999999999999999999\2", {}),
    ("aqwa", "aqwa", "sphere.AH1", "sphere.AH1", r"^  1  3  50", "  100000000  3  50", {}),
    ("aqwa", "aqwa", "sphere.AH1", "sphere.AH1", r"^  1  3  50", "  1  3  100000000", {}),
    ("sesam", "sesam", "slowdrift_G1.SIF", "slowdrift_G1.SIF", r"^(WDRESREF  1.00000000E\+01  )1.00000000E\+00",
     r"\g<1>1.00000000E+08", {}),
    ("sesam", "sesam", "slowdrift_G1.SIF", "slowdrift_G1.SIF", r"^WDRESREF  1.00000000E\+01",
     "WDRESREF  1.00000000E+09", {}),
    ("sesam", "sesam", "slowdrift_G1.SIF", "slowdrift_G1.SIF",
     r"^(WDRESREF  1.00000000E\+01  1.00000000E\+00  )1.00000000E\+00", r"\g<1>1.00000000E+308", {}),
]


@pytest.mark.parametrize(("engine", "folder", "target", "main", "pattern", "new", "options"), CASES)
def test_corrupt_count_is_refused_cheaply(data_dir, tmp_path, engine, folder, target, main, pattern, new,
                                          options):
    work = tmp_path / "run"
    shutil.copytree(data_dir / "fuzz" / folder, work)
    text = (work / target).read_bytes().decode("latin-1")
    corrupt, n = re.subn(pattern, new, text, count=1, flags=re.MULTILINE)
    assert n == 1, "the pattern must hit the sample"
    (work / target).write_bytes(corrupt.encode("latin-1"))
    opts = {"rho": 1025.0, "g": 9.81} if engine == "wamit" else options
    tracemalloc.start()
    try:
        with pytest.raises(SeakeepError) as info:
            sk.open_hydrodb(work / main, engine=engine, **opts)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    message = str(info.value)
    assert peak < PEAK_BYTES, f"peak {peak / 2**20:.0f} MB"
    assert message.count("\n") < 6 and len(message) <= 1200, message[:400]
    assert str(work) in message
