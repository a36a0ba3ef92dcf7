"""Seeded mutation fuzzing of the spectra readers: Octopus (the two-site documentation sample), WW3 (netCDF and
ASCII station), ERA5 netCDF, SWAN ASCII and NDBC real-time directional spectra (tests/data/waves/spectra).

Oracle, no tolerance: only :class:`InputError` with a short message naming the file, or a dataset of
finite, non-negative densities. Text files get byte/token mutations (:func:`fuzz_mutations.mutate_bytes`);
netCDF files get dataset mutations written back (:func:`fuzz_mutations.mutate_dataset`) in 70 % of the
mutants and byte mutations otherwise. ``SEAKEEP_FUZZ_MUTANTS`` sets the count (default 200, as for the
engines); ``SEAKEEP_FUZZ_SEED`` picks another set.
"""

from __future__ import annotations

import os
import random
import traceback
import warnings
import zlib
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from fuzz_mutations import mutate_bytes, mutate_dataset

from seakeep_core import InputError
from seakeep_core.waves import read_spectra

MUTANTS = int(os.environ.get("SEAKEEP_FUZZ_MUTANTS", "200"))
SEED = int(os.environ.get("SEAKEEP_FUZZ_SEED", "0"))
#: reader → sample file under tests/data/waves/spectra
SAMPLES = {
    "octopus": "octopusfile_docs.oct",
    "ww3": "wavespectra/ww3file.nc",
    "ww3_ascii": "wavespectra/ww3station.spec",
    "era5": "wavespectra/era5file.nc",
    "swan": "wavespectra/swanfile.spec",
    "ndbc": "wavespectra/ndbc/41010.data_spec",
}


def _mutant(rng: random.Random, ds: xr.Dataset | None, data: bytes, path: Path) -> str:
    """Write one mutant of the sample (its bytes ``data``, its dataset ``ds`` for netCDF) to ``path``."""
    if ds is not None and rng.random() < 0.7:
        for _ in range(5):
            mutant, what = mutate_dataset(rng, ds)
            try:
                path.unlink(missing_ok=True)
                mutant.to_netcdf(path, engine="scipy", format="NETCDF3_64BIT")  # ~10× faster to write than HDF5
                return what
            except Exception:  # xarray cannot write this mutant: draw another
                continue
    mutant, what = mutate_bytes(rng, data)
    path.write_bytes(mutant)
    return what


@pytest.mark.parametrize("reader", sorted(SAMPLES))
def test_spectra_mutants_fail_cleanly_or_read_finite(reader, data_dir, tmp_path):
    """Seeded mutations of each reader's sample: only InputError naming the file (≤ 600 characters), or a
    dataset of finite, non-negative densities."""
    source = data_dir / "waves" / "spectra" / SAMPLES[reader]
    data = source.read_bytes()
    ds = None
    if source.suffix == ".nc":
        with xr.open_dataset(source, decode_times=False) as raw:
            ds = raw.load()
    salt = zlib.crc32(reader.encode())
    failures = []
    for k in range(MUTANTS):
        rng = random.Random((SEED * 1_000_003 + k) ^ salt)
        path = tmp_path / f"m{k}{''.join(source.suffixes)}"
        what = _mutant(rng, ds, data, path)
        label = f"SEAKEEP_FUZZ_SEED={SEED} mutant {k} [{what}]"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                efth = np.asarray(read_spectra(path, format=reader).efth.values)
        except InputError as exc:
            if path.name not in str(exc) or len(str(exc)) > 600:
                failures.append(f"{label}: message {str(exc)[:200]!r}")
        except Exception as exc:
            tb = traceback.extract_tb(exc.__traceback__)[-1]
            failures.append(f"{label}: raw {type(exc).__name__} at {Path(tb.filename).name}:{tb.lineno}: "
                            f"{str(exc)[:200]}")
        else:
            if not (np.issubdtype(efth.dtype, np.number) and np.all(np.isfinite(efth)) and np.all(efth >= 0)):
                failures.append(f"{label}: non-finite or negative density")
        path.unlink(missing_ok=True)
    assert not failures, f"{len(failures)} of {MUTANTS} {reader} mutants:\n" + "\n".join(failures[:25])
