"""Shared test fixtures.

``shared_data`` points to the project's shared sample data, which lives beside the clone
(``../shared/data``) in development and in CI; ``SEAKEEP_SHARED_DATA`` overrides the location.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
SHARED_DATA = Path(os.environ.get("SEAKEEP_SHARED_DATA", REPO_ROOT.parent / "shared" / "data"))


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """Path to ``shared/data`` (solver outputs, hull offsets, wave records)."""
    if not SHARED_DATA.is_dir():
        pytest.fail(f"shared sample data not found at {SHARED_DATA}; set SEAKEEP_SHARED_DATA")
    return SHARED_DATA


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """Path to ``tests/data``: the sample files the tests read, carried by the repository (see SOURCES.md)."""
    return REPO_ROOT / "tests" / "data"


@pytest.fixture(scope="session")
def repo_root() -> Path:
    """The repository root."""
    return REPO_ROOT
