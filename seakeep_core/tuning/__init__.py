"""Model tuning to measurements: parameters, sweeps (sensitivity) and identification (seed 002, issue 14).

* :data:`PARAMETERS` / :func:`parameter` — the documented perturbable parameters with their category;
* :class:`TuningModel` — the solvable model they change; :class:`Measurement` — a measured statistic;
* :func:`predict` — the model's statistics for measurements (batched solves);
* :func:`common_grid` / :func:`with_grid` — one refined frequency grid for many models (sweeps, identifications
  and estimates plan theirs; a study of several calls can share one);
* :func:`sweep` — statistics over parameter values, Diff and θ indicators, ranking tables (seed 002 eqs. 11–14);
* :func:`identify` — one parameter at a time, the value reproducing each measurement and its consistency;
* :func:`estimate` → :class:`Posterior` — several parameters at once from noisy measurements with
  :class:`Prior` s: Laplace posterior, Fisher identifiability report, optional MCMC check;
  :func:`measurement_noise` — the sampling noise of a statistic from a record of finite length.
"""

from ._damping import TuningResult, tune_damping
from ._estimate import Identifiability, Posterior, Prior, estimate, estimate_function
from ._grid import common_grid, with_grid
from ._identification import Identification
from ._identify import identify
from ._measurement import Measurement
from ._model import TuningModel
from ._noise import measurement_noise, record_noise
from ._output import plot_sensitivity, plot_sweep, ranking, ranking_by_heading, write_rankings
from ._parameters import CATEGORIES, EFFECTS, PARAMETERS, Parameter, parameter
from ._predict import predict
from ._statistic import STATISTICS
from ._sweep import sweep

__all__ = ["CATEGORIES", "EFFECTS", "PARAMETERS", "STATISTICS", "Identifiability", "Identification", "Measurement",
           "Parameter", "Posterior", "Prior", "TuningModel", "TuningResult", "common_grid", "estimate",
           "estimate_function", "identify", "measurement_noise", "parameter", "plot_sensitivity", "plot_sweep",
           "predict", "ranking", "ranking_by_heading", "record_noise", "sweep", "tune_damping", "with_grid",
           "write_rankings"]
