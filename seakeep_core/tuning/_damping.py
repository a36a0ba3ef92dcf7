"""Tune one damping-model field (e.g. an artificial bilge-keel height) to one measured statistic.

The one-parameter, one-measurement case of :func:`~seakeep_core.tuning.identify`: the field becomes a
:class:`Parameter` of a :class:`TuningModel` and the same scan-and-Brent root finder brackets the target.
"""

from __future__ import annotations

from collections.abc import Callable

import attrs
import numpy as np

from .._arguments import angle_argument, speed_argument
from ..errors import InputError
from ._identify import bracketed_roots
from ._model import TuningModel
from ._parameters import Parameter


@attrs.frozen(eq=False)
class TuningResult:
    """Outcome of :func:`tune_damping`.

    Attributes
    ----------
    parameter : str
        Name of the tuned damping-model field (``"fraction[roll]"`` for one DOF of a per-DOF field).
    value : float
        Tuned value (SI, the field's units); the root nearest the model's own value when several exist.
    achieved, target : float
        Computed and measured statistic (SI).
    before, after : MotionRAO
        RAOs with the initial and the tuned damping model.
    model : DampingModel
        The tuned damping model.
    evaluations : int
        Number of response evaluations used.
    roots : tuple of float
        Every value in the bracket that reproduces the target.
    """

    parameter: str
    value: float
    achieved: float
    target: float
    before: object
    after: object
    model: object
    evaluations: int
    roots: tuple = ()

    def plot(self, path, *, dof: str = "roll", heading=None, speed_index: int = 0):
        """Draw the before/after RAO amplitude of ``dof`` as a PNG at ``path``; returns the path."""
        from ..plotting import plot_rao_comparison

        return plot_rao_comparison({"before": self.before, f"tuned {self.parameter}={self.value:.4g}": self.after},
                                   path, dof=dof, heading=heading, speed_index=speed_index)


def _field(model, parameter: str, dof: str | None):
    """(label, get(model) → float, evolve(model, value) → model) for a numeric or per-DOF field."""
    if not isinstance(parameter, str) or not attrs.has(type(model)) or \
            parameter not in {f.name for f in attrs.fields(type(model))}:
        raise InputError(f"damping model {getattr(model, 'name', model)!r} has no parameter {parameter!r}")
    current = getattr(model, parameter)
    if isinstance(current, dict):  # a per-DOF field such as the linear model's fraction
        if dof is None:
            if len(current) != 1:
                raise InputError(f"damping model {model.name!r}: {parameter!r} holds one value per DOF "
                                 f"({', '.join(current) or 'none'}); say which with dof=")
            dof = next(iter(current))
        if dof not in current:
            raise InputError(f"damping model {model.name!r}: {parameter!r} has no entry for dof {dof!r} (it has "
                             f"{', '.join(current) or 'none'})")
        return (f"{parameter}[{dof}]", lambda m: float(getattr(m, parameter)[dof]),
                lambda m, v: attrs.evolve(m, **{parameter: {**getattr(m, parameter), dof: v}}))
    if dof is not None:
        raise InputError(f"dof= applies to per-DOF fields; {parameter!r} of {model.name!r} is one number")
    try:
        float(current)
    except (TypeError, ValueError):
        raise InputError(f"damping model {model.name!r}: {parameter!r} = {current!r} is not a number to tune") from None
    return parameter, lambda m: float(getattr(m, parameter)), lambda m, v: attrs.evolve(m, **{parameter: v})


def tune_damping(hydrodb, loading, *, model, parameter: str, bracket: tuple[float, float], target: float,
                 statistic: Callable, other_damping=(), rtol: float = 1e-4, dof: str | None = None,
                 n_scan: int = 2, **solve_options) -> TuningResult:
    """Find the value of ``model.<parameter>`` for which ``statistic(motions) == target``.

    Parameters
    ----------
    hydrodb, loading
        As for :func:`seakeep_core.solve_motions`.
    model : DampingModel
        The damping model to tune (an attrs instance; the field is replaced with ``attrs.evolve``).
    parameter : str
        The field to tune, e.g. ``"bk_breadth"`` [m] (bilge-keel height), ``"multiplier"`` [-], or a per-DOF
        field such as the linear model's ``"fraction"`` (with ``dof=`` unless it holds one DOF).
    bracket : (float, float)
        Lower and upper bound of the parameter.
    target : float
        Measured value of the statistic (SI: rad, m/s², …).
    statistic : callable
        Maps a MotionRAO to the compared number, e.g. significant roll in the measured sea state
        ``lambda m: short_term(m.dof("roll"), sea, ship_heading=psi).significant``.
    other_damping : sequence of DampingModel
        Damping models kept fixed.
    rtol : float
        Relative tolerance of Brent's method on the value.
    dof : str, optional
        The DOF entry of a per-DOF field.
    n_scan : int
        Values scanned over the bracket to find sign changes (default 2: the ends only, as before; more
        find several roots).
    **solve_options
        Passed to :func:`seakeep_core.solve_motions` (speeds, headings, sea_state, …).

    Raises
    ------
    InputError
        When the target is not reached in the bracket (naming the statistic at both ends), the field is not
        a number, or the bracket is not (low, high).
    """
    label, get, evolve = _field(model, parameter, dof)
    lo, hi = (float(b) for b in bracket)
    if not lo < hi:
        raise InputError(f"bracket must be (low, high) with low < high, got {bracket!r}")
    if int(n_scan) < 2:
        raise InputError(f"n_scan must be >= 2, got {n_scan!r}")
    index = len(tuple(other_damping))
    sea = solve_options.pop("sea_state", None)

    def set_(tm, value):
        damping = list(tm.damping)
        damping[index] = evolve(damping[index], value)
        return tm.evolve(damping=tuple(damping))

    field = Parameter(label, "sea_state", "SI", f"{model.name} damping field {label}", 1e-6, "damping",
                      get=lambda tm: get(tm.damping[index]), set=set_)
    speeds = speed_argument("speeds", solve_options.pop("speeds", None), solve_options.pop("speeds_kn", None),
                            default=0.0)
    headings = solve_options.pop("headings", None), solve_options.pop("headings_deg", None)
    headings = None if headings == (None, None) else angle_argument("headings", *headings)
    base = TuningModel(hydrodb=hydrodb, loading=loading, damping=(*other_damping, model), speeds=speeds,
                       headings=headings, solve_options=solve_options, linearise_in=sea)
    calls = {"n": 0}

    def run(value):
        calls["n"] += 1
        return field.apply(base, value).solve()

    def evaluate(value):
        return float(statistic(run(value)))

    grid = np.linspace(lo, hi, int(n_scan))
    scanned = np.array([evaluate(v) for v in grid])
    roots = bracketed_roots(evaluate, grid, scanned, float(target), xtol=2e-12, rtol=rtol)
    if not roots:
        raise InputError(f"the target {target:.6g} cannot be reached by {label} within [{lo:.6g}, {hi:.6g}]: the "
                         f"statistic is {scanned[0]:.6g} and {scanned[-1]:.6g} at the ends; widen the bracket or "
                         "check the measurement and sea state")
    value = min(roots, key=lambda r: abs(r - get(model)))
    tuned = field.apply(base, value)
    after = tuned.solve()
    before = base.solve()
    return TuningResult(parameter=label, value=float(value), achieved=float(statistic(after)), target=float(target),
                        before=before, after=after, model=tuned.damping[index], evaluations=calls["n"],
                        roots=tuple(roots))
