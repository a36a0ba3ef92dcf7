"""Sea-state-dependent RAOs: solve on a grid of sea states (Hs × Tp) and pick one for a design sea state.

With amplitude-dependent (Ikeda) roll damping the RAOs depend on the sea state through the
stochastic linearisation (seed 000). :func:`solve_motion_table` solves them once per cell of an
Hs × Tp grid; :meth:`MotionRAOTable.pick` returns the RAO of the nearest cell or a bilinear
interpolation of the complex RAOs between cells for any sea state within the grid.
"""

from __future__ import annotations

from collections.abc import Callable

import attrs
import numpy as np
import xarray as xr

from .._arguments import angle_argument
from .._validation import increasing
from ..errors import InputError
from ._rao import MotionRAO


@attrs.frozen(eq=False)
class MotionRAOTable:
    """Motion RAOs per sea state of an Hs × Tp grid.

    Attributes
    ----------
    data : xarray.DataArray
        Complex RAOs, dims ``(hs, tp, omega, heading, speed, dof)``; hs [m], tp [s].
    roll_std : xarray.DataArray
        Converged roll standard deviation σ_φ [rad], dims ``(hs, tp, heading, speed)``.
    """

    data: xr.DataArray
    roll_std: xr.DataArray

    def pick(self, hs: float, tp: float, *, method: str = "linear") -> MotionRAO:
        """The RAO for a design sea state (Hs [m], Tp [s]) within the grid.

        ``method="nearest"`` takes the closest grid cell (in Hs and Tp relative to the grid spacing);
        ``"linear"`` interpolates the complex RAOs bilinearly between the four surrounding cells.
        """
        for name, value in (("hs", hs), ("tp", tp)):
            grid = self.data[name].values
            if not grid.min() - 1e-9 <= value <= grid.max() + 1e-9:
                raise InputError(f"design {name} = {value:g} is outside the RAO table's range "
                                 f"[{grid.min():g}, {grid.max():g}]; extend the table")
        if method == "nearest":
            picked = self.data.sel(hs=hs, tp=tp, method="nearest")
        elif method == "linear":
            picked = self.data.interp(hs=hs, tp=tp) if self.data.hs.size > 1 or self.data.tp.size > 1 \
                else self.data.isel(hs=0, tp=0)
        else:
            raise InputError(f"method must be 'nearest' or 'linear', got {method!r}")
        picked = picked.drop_vars(["hs", "tp"], errors="ignore").transpose("omega", "heading", "speed", "dof")
        return MotionRAO(picked.assign_attrs(self.data.attrs), info={"hs": float(hs), "tp": float(tp),
                                                                     "picked_by": method})


def solve_motion_table(hydrodb, loading, *, damping, hs, tp, spectrum: str = "jonswap", direction=None,
                       spreading=None, spectrum_parameters: dict | None = None,
                       progress: Callable[[int, int], None] | None = None, direction_deg=None,
                       **solve_options) -> MotionRAOTable:
    """Solve the motions with stochastically linearised damping for every sea state of an Hs × Tp grid.

    Parameters
    ----------
    hydrodb, loading, damping
        As for :func:`seakeep_core.solve_motions` (damping should include an amplitude-dependent model).
    hs, tp : sequence of float
        Significant wave heights [m] and peak periods [s], increasing.
    spectrum : str
        Registered spectrum name, built as ``spectrum(name, hs=…, tp=…, **spectrum_parameters)``.
    direction : float
        Mean propagation direction θ̄ [rad] (earth frame, default 0) of the sea states; each RAO heading
        column is taken as the mean relative direction (see :func:`solve_motions`). Or
        ``direction_deg`` [deg], not both.
    spreading : Spreading, optional
        Directional spreading (``None``: long-crested).
    progress : callable, optional
        ``progress(done, total)`` after each sea state.
    **solve_options
        Passed to :func:`seakeep_core.solve_motions` (speeds or speeds_kn, headings or headings_deg,
        omegas, tolerance, checks, …).
    """
    from ..factories import spectrum as make_spectrum
    from ..waves import SeaState
    from ._solve import solve_motions

    direction = float(angle_argument("direction", direction, direction_deg, default=0.0))
    hs = increasing("hs [m]", hs)
    tp = increasing("tp [s]", tp)
    if np.any(hs <= 0) or np.any(tp <= 0):
        raise InputError(f"hs and tp must be > 0, got hs={hs.tolist()} m, tp={tp.tolist()} s")
    total, done = hs.size * tp.size, 0
    raos, stds = [], []
    for h in hs:
        row, row_std = [], []
        for t in tp:
            spec = make_spectrum(spectrum, hs=float(h), tp=float(t), **(spectrum_parameters or {}))
            sea = SeaState.from_components([(spec, direction, spreading)])
            rao = solve_motions(hydrodb, loading, damping=damping, sea_state=sea, **solve_options)
            row.append(rao.data.values)
            row_std.append(np.asarray(rao.info.get("roll_std", np.full(rao.data.shape[1:3], np.nan))))
            done += 1
            if progress is not None:
                progress(done, total)
        raos.append(row)
        stds.append(row_std)
    coords = {"hs": ("hs", hs, {"units": "m", "long_name": "significant wave height"}),
              "tp": ("tp", tp, {"units": "s", "long_name": "peak period"}),
              **{d: rao.data[d] for d in ("omega", "heading", "speed", "dof")}}
    data = xr.DataArray(np.asarray(raos), dims=("hs", "tp", "omega", "heading", "speed", "dof"), coords=coords,
                        attrs=dict(rao.data.attrs))
    roll_std = xr.DataArray(np.asarray(stds), dims=("hs", "tp", "heading", "speed"),
                            coords={k: coords[k] for k in ("hs", "tp", "heading", "speed")},
                            attrs={"units": "rad", "long_name": "roll standard deviation"})
    return MotionRAOTable(data=data, roll_std=roll_std)
