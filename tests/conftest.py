"""Shared test fixtures.

``data_dir`` points to ``tests/data``: the sample files (solver outputs, hull offsets, wave records,
reference tables) the tests read. The repository carries them; ``tests/data/SOURCES.md`` names the origin
and licence of each. Nothing outside the clone is read.
"""

from __future__ import annotations

from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """Path to ``tests/data``: the sample files the tests read, carried by the repository (see SOURCES.md)."""
    return REPO_ROOT / "tests" / "data"


@pytest.fixture(scope="session")
def repo_root() -> Path:
    """The repository root."""
    return REPO_ROOT
