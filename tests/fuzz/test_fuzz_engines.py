"""Seeded mutation fuzzing of every hydro-database engine (issue 9 §4).

Source: the engines' own sample files (``tests/data/fuzz``, see ``tests/data/SOURCES.md``), mutated
by :mod:`fuzz_mutations` (truncation, byte flips, numeric tokens replaced by nan/inf/1e308/text,
lines deleted/duplicated/swapped, labels renamed; netCDF datasets mutated and written back).
Each mutant is opened (``validate=False``), validated, and — when it opens — run through a small
``solve_motions``. The oracle, with no tolerance: only :class:`SeakeepError` subclasses escape
(``validate()`` only :class:`HydroDBError`), every message is at most a few lines and names the file,
and a database that passes gives finite RAOs. A mutant that only ``open_hydrodb``'s catch-all wrapper
catches counts as a failure too: the engine must name the field it could not read.

The real Nemoh v3 layout (``nemoh_real``: the WEC-Sim sphere, ``Nemoh.cal`` with ``Mesh/``, ``Mechanics/``
and ``Results/``) mutates ``Nemoh.cal`` in half of its mutants and one of the other files otherwise.

``SEAKEEP_FUZZ_MUTANTS`` (default 200 per engine) and ``SEAKEEP_FUZZ_SEED`` (default 0) choose how
many mutants and which; the CI default keeps the whole file to about a minute on a busy 2-core machine.
"""

from __future__ import annotations

import os
import random
import shutil
import traceback
import warnings
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from fuzz_mutations import mutate_bytes, mutate_dataset

import seakeep_core as sk
from seakeep_core import HydroDBError, SeakeepError

MUTANTS = int(os.environ.get("SEAKEEP_FUZZ_MUTANTS", "200"))
SEED = int(os.environ.get("SEAKEEP_FUZZ_SEED", "0"))
#: A clean error is short: at most this many lines and characters.
MAX_LINES, MAX_CHARS = 6, 1200
SI = {"rho": 1025.0, "g": 9.81}


@dataclass(frozen=True)
class Case:
    """One engine's sample run: files (relative to the case folder) and how to open it."""

    engine: str
    folder: str
    files: tuple[str, ...]
    open: str  # the path passed to open_hydrodb, relative to the case folder ("" = the folder)
    options: dict = field(default_factory=dict)
    netcdf: bool = False
    root: str = "fuzz"  # folder under tests/data holding ``folder``
    focus: str | None = None  # a file that takes half of the mutants


CASES = {
    "netcdf": Case("netcdf", "box_barge", ("box_barge_seakeep.nc",), "box_barge_seakeep.nc", netcdf=True),
    "capytaine": Case("capytaine", "box_barge", ("box_barge.nc",), "box_barge.nc", netcdf=True),
    "wamit": Case("wamit", "box_barge", ("box_barge.1", "box_barge.3", "box_barge.hst"), "box_barge.1", SI),
    "nemoh": Case("nemoh", "box_barge/nemoh_like", ("ExcitationForce.tec", "Hydrostatics.dat", "KH.dat",
                                                   "RadiationCoefficients.tec"), "",
                  {**SI, "water_depth": np.inf, "reference_point": (0.0, 0.0, 0.0)}),
    "sesam": Case("sesam", "sesam", ("slowdrift_G1.SIF",), "slowdrift_G1.SIF"),
    "aqwa": Case("aqwa", "aqwa", ("sphere.AH1",), "sphere.AH1"),
    "nemoh_real": Case("nemoh", "nemoh_v3.0.2/sphere",
                       ("Nemoh.cal", "Mesh/Hydrostatics.dat", "Mesh/KH.dat", "Mesh/Inertia_hull.dat",
                        "Mechanics/Inertia.dat", "Mechanics/Kh.dat", "Mechanics/Km.dat", "Mechanics/Badd.dat",
                        "Results/ExcitationForce.tec", "Results/DiffractionForce.tec", "Results/FKForce.tec",
                        "Results/RadiationCoefficients.tec"), "", root="hydro/real/wecsim", focus="Nemoh.cal"),
}


@pytest.fixture(scope="module")
def originals(data_dir, tmp_path_factory) -> dict[str, dict[str, bytes]]:
    """The bytes of every case's files (the seakeep netCDF written from the Capytaine box barge)."""
    out = {}
    for name, case in CASES.items():
        if name == "netcdf":
            path = tmp_path_factory.mktemp("seakeep_nc") / "box_barge_seakeep.nc"
            sk.open_hydrodb(data_dir / "fuzz" / "box_barge" / "box_barge.nc", engine="capytaine").to_netcdf(path)
            out[name] = {"box_barge_seakeep.nc": path.read_bytes()}
        else:
            out[name] = {f: (data_dir / case.root / case.folder / f).read_bytes() for f in case.files}
    return out


def _loading(db: sk.HydroDB) -> sk.LoadingCondition:
    """A plausible loading condition for the clean database (mass from its C33 and volume)."""
    volume = db.attr("displacement_volume")
    if volume is None:  # a box-like hull on the database's waterplane area
        area = float(db.dataset["hydrostatic_stiffness"].values[2, 2]) / (db.rho * db.g)
        volume = 0.1 * area**1.5
    ref = db.reference_point
    length = float(db.attr("lpp", 2 * volume ** (1 / 3)))
    return sk.LoadingCondition(displacement=volume, cog=(ref[0], ref[1], ref[2] - 0.1 * length),
                               radii_of_gyration=(0.35 * length, 0.25 * length, 0.25 * length),
                               gmt=0.1 * length, gml=length)


def _mutant(case: Case, files: dict[str, bytes], rng: random.Random, folder: Path) -> tuple[Path, str]:
    """Write the case's files into ``folder`` with one of them mutated; returns the path to open."""
    target = case.focus if case.focus and rng.random() < 0.5 else rng.choice(sorted(files))
    for name, data in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_bytes(data)
    path = folder / target
    if case.netcdf and rng.random() < 0.7:
        with xr.open_dataset(path, engine="scipy", decode_times=False) as raw:
            ds = raw.load()
        for _ in range(5):
            mutant, what = mutate_dataset(rng, ds)
            try:
                path.unlink()
                mutant.to_netcdf(path, engine="scipy", format="NETCDF3_64BIT")
                break
            except Exception:  # xarray cannot write this mutant: draw another
                continue
        else:
            path.write_bytes(files[target])
            what = "unwritable mutants; original"
    else:
        mutant, what = mutate_bytes(rng, files[target])
        path.write_bytes(mutant)
    return folder / case.open, f"{target}: {what}"


def _check_message(exc: BaseException, folder: Path) -> str | None:
    text = str(exc)
    if len(text) > MAX_CHARS or text.count("\n") >= MAX_LINES:
        return f"message of {len(text)} characters / {text.count(chr(10)) + 1} lines"
    if str(folder) not in text:
        return "message does not name the file"
    if "could not read the file (corrupt" in text:
        return "only open_hydrodb's catch-all caught it (the engine does not check this field)"
    return None


def _run(case: Case, path: Path, folder: Path, loading) -> str | None:
    """None when the mutant is handled cleanly, else what went wrong."""
    stage = "open"
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            db = sk.open_hydrodb(path, engine=case.engine, validate=False, **case.options)
            stage = "validate"
            try:
                db.validate(strict_symmetry=False)
            except HydroDBError:
                raise
            except SeakeepError as exc:
                return f"validate raised {type(exc).__name__} (expected HydroDBError): {exc}"
            stage = "solve"
            rao = sk.solve_motions(db, loading, headings=db.heading, checks=None)  # WEC-Sim bodies are no ships
    except SeakeepError as exc:
        problem = _check_message(exc, folder) if stage != "solve" else None
        return f"{stage}: {problem}: {str(exc)[:300]}" if problem else None
    except Exception as exc:
        tb = traceback.extract_tb(exc.__traceback__)[-1]
        return f"{stage}: raw {type(exc).__name__} at {Path(tb.filename).name}:{tb.lineno}: {str(exc)[:200]}"
    if not np.all(np.isfinite(rao.data.values)):
        return "solve: non-finite RAO from a database that validated"
    return None


@pytest.mark.parametrize("engine", sorted(CASES))
def test_mutants_fail_cleanly_or_solve_finite(engine, originals, tmp_path):
    """Only SeakeepError (validate: HydroDBError) with a short message naming the file, or finite RAOs."""
    case = CASES[engine]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        clean = sk.open_hydrodb(_write_clean(case, originals, tmp_path), engine=case.engine, **case.options)
        loading = _loading(clean)
        assert np.all(np.isfinite(sk.solve_motions(clean, loading, headings=clean.heading, checks=None).data.values))
    salt = zlib.crc32(engine.encode())
    failures = []
    for k in range(MUTANTS):
        seed = SEED * 1_000_003 + k
        rng = random.Random(seed ^ salt)
        folder = tmp_path / f"m{k}"
        folder.mkdir()
        path, what = _mutant(case, originals[engine], rng, folder)
        problem = _run(case, path, folder, loading)
        if problem:
            failures.append(f"SEAKEEP_FUZZ_SEED={SEED} mutant {k} [{what}]: {problem}")
        shutil.rmtree(folder)
    assert not failures, f"{len(failures)} of {MUTANTS} {engine} mutants:\n" + "\n".join(failures[:25])


def engine_key(case: Case) -> str:
    """The CASES key of ``case``."""
    return next(k for k, c in CASES.items() if c is case)


def _write_clean(case: Case, originals, tmp_path: Path) -> Path:
    folder = tmp_path / "clean"
    folder.mkdir()
    for name, data in originals[engine_key(case)].items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_bytes(data)
    return folder / case.open


@pytest.mark.parametrize("version", [np.inf, np.nan, "one"])
def test_schema_version_inf_nan_or_text_is_refused(originals, tmp_path, version):
    """Found by the fuzzer (seed 5, mutant 420): ``seakeep_schema = inf`` overflowed ``int()``."""
    path = tmp_path / "x.nc"
    path.write_bytes(originals["netcdf"]["box_barge_seakeep.nc"])
    with xr.open_dataset(path, engine="scipy") as raw:
        ds = raw.load()
    path.unlink()
    ds.assign_attrs(seakeep_schema=version).to_netcdf(path, engine="scipy")
    with pytest.raises(HydroDBError, match=r"schema version .* is not supported"):
        sk.open_hydrodb(path, engine="netcdf")
