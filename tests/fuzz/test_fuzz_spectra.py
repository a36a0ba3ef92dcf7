"""Seeded mutation fuzzing of the Octopus spectra reader (the two-site documentation sample).

Oracle, no tolerance: only :class:`InputError` with a short message naming the file, or a dataset of
finite, non-negative densities. ``SEAKEEP_FUZZ_MUTANTS`` sets the count (default 100, as for the
engines); ``SEAKEEP_FUZZ_SEED`` picks another set.
"""

from __future__ import annotations

import os
import random

import numpy as np
from fuzz_mutations import mutate_bytes

from seakeep_core import InputError
from seakeep_core.waves import read_spectra

MUTANTS = int(os.environ.get("SEAKEEP_FUZZ_MUTANTS", "100"))
SEED = int(os.environ.get("SEAKEEP_FUZZ_SEED", "0"))


def test_octopus_mutants_fail_cleanly_or_read_finite(data_dir, tmp_path):
    """Seeded byte/token mutations (tests/fuzz/fuzz_mutations.py): only InputError naming the file, or a
    dataset of finite, non-negative densities."""
    data = (data_dir / "waves" / "spectra" / "octopusfile_docs.oct").read_bytes()
    failures = []
    for k in range(MUTANTS):
        mutant, what = mutate_bytes(random.Random(SEED * 1_000_003 + k), data)
        label = f"SEAKEEP_FUZZ_SEED={SEED} mutant {k} [{what}]"
        path = tmp_path / f"m{k}.oct"
        path.write_bytes(mutant)
        try:
            efth = read_spectra(path).efth.values
        except InputError as exc:
            if path.name not in str(exc) or len(str(exc)) > 600:
                failures.append(f"{label}: message {str(exc)[:200]!r}")
            continue
        except Exception as exc:
            failures.append(f"{label}: raw {type(exc).__name__}: {str(exc)[:200]}")
            continue
        if not (np.all(np.isfinite(efth)) and np.all(efth >= 0)):
            failures.append(f"{label}: non-finite or negative density")
    assert not failures, "\n".join(failures)
