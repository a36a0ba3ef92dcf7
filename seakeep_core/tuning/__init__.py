"""Model tuning to measurements: parameters, sweeps (sensitivity) and identification (seed 002, issue 14).

* :data:`PARAMETERS` / :func:`parameter` — the documented perturbable parameters with their category;
* :class:`TuningModel` — the solvable model they change; :class:`Measurement` — a measured statistic;
* :func:`predict` — the model's statistics for measurements (batched solves);
* :func:`sweep` — statistics over parameter values, Diff and θ indicators, ranking tables (seed 002 eqs. 11–14);
* :func:`identify` — one parameter at a time, the value reproducing each measurement and its consistency.
"""

from ._measurement import Measurement
from ._model import TuningModel
from ._parameters import CATEGORIES, PARAMETERS, Parameter, parameter
from ._predict import predict
from ._statistic import STATISTICS

__all__ = ["CATEGORIES", "PARAMETERS", "STATISTICS", "Measurement", "Parameter", "TuningModel", "parameter",
           "predict"]
