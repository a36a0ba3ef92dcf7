"""Model tuning to measurements: parameters, sweeps (sensitivity) and identification (seed 002, issue 14).

* :data:`PARAMETERS` / :func:`parameter` — the documented perturbable parameters with their category;
* :class:`TuningModel` — the solvable model they change; :class:`Measurement` — a measured statistic;
* :func:`predict` — the model's statistics for measurements (batched solves);
* :func:`sweep` — statistics over parameter values, Diff and θ indicators, ranking tables (seed 002 eqs. 11–14);
* :func:`identify` — one parameter at a time, the value reproducing each measurement and its consistency.
"""

from ._damping import TuningResult, tune_damping
from ._identification import Identification
from ._identify import identify
from ._measurement import Measurement
from ._model import TuningModel
from ._output import plot_sensitivity, plot_sweep, ranking, ranking_by_heading, write_rankings
from ._parameters import CATEGORIES, PARAMETERS, Parameter, parameter
from ._predict import predict
from ._statistic import STATISTICS
from ._sweep import sweep

__all__ = ["CATEGORIES", "PARAMETERS", "STATISTICS", "Identification", "Measurement", "Parameter", "TuningModel",
           "TuningResult", "identify", "parameter", "plot_sensitivity", "plot_sweep", "predict", "ranking",
           "ranking_by_heading", "sweep", "tune_damping", "write_rankings"]
