"""Fixtures of the onboard-page tests: one session (the small test analysis, computed once) and its server."""

from __future__ import annotations

import shutil
import warnings
from pathlib import Path

import pytest

pytest.importorskip("starlette", reason='the onboard page needs its extra: pip install "seakeep[onboard]"')
pytest.importorskip("uvicorn", reason='the onboard page needs its extra: pip install "seakeep[onboard]"')

from seakeep_onboard import OnboardSession, running_server

HERE = Path(__file__).parent
ANALYSIS = HERE / "data" / "analysis.toml"


@pytest.fixture(scope="session")
def spectra_dir(tmp_path_factory, data_dir) -> Path:
    """A spectra folder holding one measured WW3 file, with a second file *outside* it (to be refused)."""
    root = tmp_path_factory.mktemp("onboard")
    folder = root / "spectra"
    folder.mkdir()
    shutil.copy(data_dir / "onboard" / "ww3file.nc", folder / "ww3file.nc")
    shutil.copy(data_dir / "onboard" / "ww3file.nc", root / "outside.nc")
    return folder


@pytest.fixture(scope="session")
def session(spectra_dir) -> OnboardSession:
    """The onboard session of the small test analysis (motions, transfers: once per test run)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the shipped database's forward-speed approximation warnings
        return OnboardSession.from_analysis_file(ANALYSIS, spectra_dir=spectra_dir)


@pytest.fixture(scope="session")
def server(session):
    """Base URL of the session served on a free loopback port for the whole test run."""
    with running_server(session) as url:
        yield url
