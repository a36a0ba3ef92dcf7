"""Equations of motion: loading conditions, damping models and motion RAOs."""

from ._checks import PhysicalChecks
from ._damping import DampingContext, DampingModel
from ._loading import LoadingCondition
from ._rao import MotionRAO
from ._solve import solve_motions
from ._table import MotionRAOTable, solve_motion_table

__all__ = ["DampingContext", "DampingModel", "LoadingCondition", "MotionRAO", "MotionRAOTable", "PhysicalChecks",
           "solve_motion_table", "solve_motions"]
