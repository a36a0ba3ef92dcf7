"""GL Noble Denton 0030/ND default motion criteria pack, design accelerations and design sea states.

Pack ``noble-denton`` (option ``case``, see :func:`select_case`; option ``duration``, default
10 800 s). Functions: :func:`select_case`, :func:`design_accelerations`,
:func:`design_accelerations_from_pack`, :func:`design_peak_period_range`, :func:`design_mpe`.
Everything here comes from secondary sources (reference/criteria.md §2); what could not be
verified is a parameter without a default.
"""

from seakeep_core.criteria import TP_RANGE_COEFFICIENTS, design_mpe, design_peak_period_range

from ._design import CASES, LOAD_CASES, design_accelerations, design_accelerations_from_pack, select_case

__all__ = ["CASES", "LOAD_CASES", "TP_RANGE_COEFFICIENTS", "design_accelerations", "design_accelerations_from_pack",
           "design_mpe", "design_peak_period_range", "select_case"]
