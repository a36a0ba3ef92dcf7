"""Shared pieces of the voyage tests: the departures simulated and a guard that no SeakeepWarning is raised."""

from __future__ import annotations

import contextlib
import warnings

import numpy as np

import seakeep_core as sk

#: six daily departures inside the small synthetic hindcast of conftest.py
DEPARTURES = np.arange("2001-01-02", "2001-01-08", np.timedelta64(1, "D"), dtype="datetime64[s]")


@contextlib.contextmanager
def no_warning():
    """No SeakeepWarning inside: the barge's database (to 3 rad/s) covers the test hindcast's spectra (the
    spectral-tail warning these calls gave when the database ended at 1.6 rad/s is gone)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", sk.SeakeepWarning)
        yield
