"""One frequency grid for every model of a sweep, an identification or an estimate (issue 14 §2, §5).

With ``refine=True`` each model's solve would refine the database's ω grid around its own resonances, which move
with the parameter (inertia, GM, damping width). Statistics then jitter by ~1e-4 relative between nearby values
(the grid, not the physics, changes), and models on different grids cannot share one stacked solve. Instead the
grid is planned once, before any solve, from the refined grids of the models a study will solve (the swept
values, the scanned range of an identification, the prior box of an estimate), and every solve of the study —
including the root finding and the finite differences between them — uses it.

The common grid is the union of those grids, thinned so that it is nowhere finer than the finest of them: a
point of the union is kept when it is at least :data:`MERGE` × s(ω) from the last point kept, s(ω) being the
smallest local step any of the models' grids has there (the database's own points are always kept). Each
model's resonance is then resolved at least as finely as on its own grid (to the factor :data:`MERGE`), with
far fewer points than the plain union where the models' graded clusters overlap. ``tests/core/tuning/
test_stacked.py`` measures the agreement of the statistics with each model on its own grid.
"""

from __future__ import annotations

import numpy as np

#: a union point closer than this fraction of the finest local step to the last kept point is dropped
MERGE = 0.5


def model_grid(model, speeds) -> np.ndarray | None:
    """The ω grid [rad/s] ``model`` would solve on at ``speeds`` [m/s]; ``None`` when it is not refined.

    ``None`` means the grid does not depend on the parameter values: the model's ``omegas`` or the database's
    grid (``refine=False``), used as is. The grid is the plan of ``motions._solve.prepare_system``: fixed
    damping plus the amplitude-dependent models at their least, valid for every sea state the study meets.
    """
    from ..motions._solve import prepare_system

    options = model.solve_options
    if options.get("omegas") is not None or not options.get("refine", True):
        return None
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    restraints = {k: options[k] for k in ("restrained", "external_stiffness", "external_damping", "external_point")
                  if options.get(k) is not None}
    system, *_ = prepare_system(model.prepared(speeds), model.loading, damping=model.damping, speeds=speeds,
                                headings=model.headings, speed_method=options.get("speed_method", "stf"),
                                restraints=restraints, refine=True)
    return system.omega


def _local_step(grid: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The step of ``grid`` around each ``x``: the interval containing it (the end intervals outside)."""
    steps = np.diff(grid)
    i = np.clip(np.searchsorted(grid, x, side="right") - 1, 0, steps.size - 1)
    return steps[i]


def merge_grids(grids, base: np.ndarray) -> np.ndarray:
    """The thinned union of ``grids`` (each containing ``base``, the database's grid) [rad/s] (see module doc)."""
    grids = [np.asarray(g, dtype=float) for g in grids]
    union = np.unique(np.concatenate([base, *grids]))
    finest = np.min([_local_step(g, union) for g in grids], axis=0)
    fixed = np.isin(union, base)
    keep, last = [], -np.inf
    next_fixed = np.full(union.size, np.inf)  # the next database point at or after each union point
    positions = np.flatnonzero(fixed)
    after = np.searchsorted(positions, np.arange(union.size))
    inside = after < positions.size
    next_fixed[inside] = union[positions[after[inside]]]
    for i, x in enumerate(union.tolist()):
        gap = MERGE * finest[i]
        if fixed[i] or (x - last >= gap and next_fixed[i] - x >= gap):
            keep.append(i)
            last = x
    return union[keep]


def common_grid(models, speeds) -> np.ndarray | None:
    """One ω grid [rad/s] for all ``models`` at ``speeds`` [m/s] (``None``: their grids do not vary).

    A model with a speed of its own (``TuningModel.speed``, the ``speed`` parameter) is planned at that speed.
    """
    grids = [model_grid(m, speeds if m.speed is None else [m.speed]) for m in models]
    if any(g is None for g in grids):
        return None
    db = models[0].prepared(np.atleast_1d(np.asarray(speeds, dtype=float)))
    return merge_grids(grids, db.omega[db.omega > 0])


def with_grid(model, omegas):
    """``model`` solving on ``omegas`` [rad/s] (no refinement of its own); as is when ``omegas`` is None."""
    if omegas is None:
        return model
    return model.evolve(solve_options={**model.solve_options, "omegas": np.asarray(omegas, dtype=float),
                                       "refine": False})
