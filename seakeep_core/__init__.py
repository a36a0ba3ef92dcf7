"""seakeep: ship seakeeping analysis from a hydrodynamic database to operability.

The public API is what ``__all__`` lists; built-in plugins import nothing else. Names are
loaded lazily, so ``import seakeep_core`` is cheap and builds no plugin manager.
"""

from __future__ import annotations

import importlib
from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("seakeep")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+unknown"

#: public name → module that defines it
_EXPORTS: dict[str, str] = {
    # plugin machinery
    "hookimpl": ".hookspecs",
    "Component": ".components",
    "Registry": ".registry",
    "default_registry": ".registry",
    # hydrodynamic databases
    "HydroDB": ".hydrodb",
    "HydroDBEngine": ".hydrodb",
    "build_dataset": ".hydrodb",
    "open_hydrodb": ".hydrodb",
    "concat_drafts": ".hydrodb._interp",
    "concat_conditions": ".hydrodb",
    # motions
    "LoadingCondition": ".motions",
    "MotionRAO": ".motions",
    "DampingModel": ".motions",
    "DampingContext": ".motions",
    "solve_motions": ".motions",
    "tune_damping": ".tuning",
    "TuningResult": ".tuning",
    "solve_motion_table": ".motions",
    "MotionRAOTable": ".motions",
    "PhysicalChecks": ".motions",
    # responses, waves, statistics
    "Response": ".responses",
    "Spectrum": ".waves",
    "Spreading": ".waves",
    "SeaState": ".waves",
    "read_spectra": ".waves",
    "Statistics": ".statistics",
    "short_term": ".statistics",
    "response_moments": ".statistics",
    "rms_per_unit_hs": ".statistics",
    "prepare_transfer": ".statistics",
    # criteria and operability
    "Criterion": ".criteria",
    "CriteriaPack": ".criteria",
    "ScatterDiagram": ".criteria",
    "load_pack": ".criteria",
    "limiting_hs": ".criteria",
    "limiting_hs_consistent": ".criteria",
    "operability": ".criteria",
    # long-term extremes and SKP curve fits of model tests
    "long_term": ".longterm",
    "iform_extreme": ".longterm",
    "fit_joint_hs_period": ".longterm",
    "fit_skp": ".skpfit",
    "skp_transfer": ".skpfit",
    # analysis files
    "load_analysis": ".analysis",
    # decision support
    "polar": ".decision",
    # factories by plugin name
    "response": ".factories",
    "spectrum": ".factories",
    "spreading": ".factories",
    "damping": ".factories",
    "criteria_pack": ".factories",
    # output folders and files that never replace a user's files
    "output_directory": "._outdir",
    "output_file": "._outdir",
    "check_output_file": "._outdir",
    "is_seakeep_netcdf": "._outdir",
    # errors
    "SeakeepError": ".errors",
    "HydroDBError": ".errors",
    "InputError": ".errors",
    "PluginError": ".errors",
    "AnalysisFileError": ".errors",
    "ConvergenceError": ".errors",
    "SeakeepWarning": ".errors",
    "ForwardSpeedWarning": ".errors",
}
_SUBMODULES = ("conventions", "criteria", "decision", "errors", "longterm", "parsing", "plugins", "plotting",
               "skpfit", "statistics", "testing", "waves")

__all__ = sorted([*_EXPORTS, *_SUBMODULES, "__version__"])


def __getattr__(name: str):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name], __name__), name)
        globals()[name] = value
        return value
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'seakeep_core' has no attribute {name!r}")


def __dir__() -> list[str]:
    return __all__
