"""Fixtures of the tuning tests (the cases are in tuning_cases.py)."""

from __future__ import annotations

import pytest
from tuning_cases import oscillator_model


@pytest.fixture
def oscillator():
    return oscillator_model()
