"""Exceptions and warnings raised by seakeep.

Every error a user can cause derives from :class:`SeakeepError`; the CLI turns these into one
clear paragraph and exit code 2. Anything else escaping is an internal error (exit code 1).
"""

from __future__ import annotations


class SeakeepError(Exception):
    """Base class of every error caused by the user's input (files, parameters, plugins)."""


class PluginError(SeakeepError):
    """A plugin is missing, duplicated or breaks its contract."""


class HydroDBError(SeakeepError):
    """A hydrodynamic database cannot be read, is inconsistent or is used outside its range."""


class AnalysisFileError(SeakeepError):
    """An analysis TOML file is malformed; the message names the file, key, value and expectation."""


class InputError(SeakeepError, ValueError):
    """A parameter passed through the Python API has an impossible or unsupported value."""


class ConvergenceError(SeakeepError):
    """An iteration (e.g. stochastic linearisation) did not converge."""


class SeakeepWarning(UserWarning):
    """Base class of seakeep's warnings."""


class PluginWarning(SeakeepWarning):
    """A plugin failed to load; everything else keeps working."""


class ForwardSpeedWarning(SeakeepWarning):
    """Forward speed approximated from a zero-speed database (STF or encounter frequency), and where.

    ``seakeep run`` records these in the run's ``summary.md`` (the analysis file chose the method with
    ``[motions] speed_method``) instead of printing them; the Python API warns.
    """
