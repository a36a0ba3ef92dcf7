"""Long-term distribution of response maxima over a scatter diagram (full long-term integration).

For sea-state cells i (probability p_i, Hs_i at the class centre, period T_i at the class centre),
ship headings h and speeds u (time fractions w_hu as in :func:`seakeep_core.criteria.operability`)
the long-term mean rate of response maxima (cycles) above a level x is

    ν(x) = Σ_{i,h,u} p_i w_hu ν_ihu Q_ihu(x)                                       [1/s]

with ν_ihu the short-term rate of maxima and Q_ihu the short-term probability that one maximum
exceeds x (Battjes 1970; Ochi 1978; DNV-RP-C205 §3.6 / DNV-CG-0130 §3.3):

* ``method="rayleigh"``: Q = exp(−x²/(2 m0)), ν = 1/Tz = √(m2/m0)/(2π) — ν Q is Rice's upcrossing
  rate of level x, so this is the long-term distribution of cycle amplitudes;
* ``method="rice"``: Q the Cartwright & Longuet-Higgins (1956) distribution with bandwidth ε and
  ν = 1/Tc = √(m4/m2)/(2π), the rate of all maxima.

The per-cycle long-term exceedance probability is Q(x) = ν(x)/ν(0⁻) (ν(0⁻) the total rate of
cycles, weighted by number of cycles), and the n-year value x_n solves ν(x_n) · T = 1 for an
exposure T of n years: the level exceeded once on average in the exposure.
Cell moments are m_k = Hs_i² m_k(T_i) from unit-Hs moments (linear in spectral period between the
computed periods).
"""

from __future__ import annotations

import attrs
import numpy as np
import xarray as xr

from ..criteria import ScatterDiagram
from ..criteria._operability import _weights
from ..errors import ConvergenceError, InputError
from ..statistics._distributions import rice_pdf, rice_survival
from ._moments import check_moments, moments_at, response_units

#: seconds per (Julian) year
YEAR = 365.25 * 86400.0
_ITERATIONS = 200
#: largest (response · cell · group · level) block evaluated at once
_BLOCK = 1 << 22


def exposure_seconds(years) -> np.ndarray:
    """Exposure(s) in years → seconds; every value finite and > 0, else :class:`InputError`."""
    arr = np.atleast_1d(np.asarray(years, dtype=float))
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr) & (arr > 0)):
        raise InputError(f"years (exposure) must be finite and > 0, got {years!r}")
    return arr * YEAR


@attrs.frozen(eq=False)
class LongTermDistribution:
    """Long-term distribution of response maxima; build it with :func:`long_term`.

    Attributes
    ----------
    sigma, eps, rate : ndarray, shape (n_response, n_summed, n_group)
        Short-term RMS [u], bandwidth [-] and rate of maxima [1/s] of each summed term (sea-state
        cell × the heading/speed combinations summed by weights) for each output group.
    weight : ndarray, shape (n_summed, n_group)
        Time fraction of each term [-]; sums to 1 over terms for each group.
    method : str
        ``"rayleigh"`` or ``"rice"``.
    responses, units : list of str
        Response labels and units.
    group_dims : tuple of str
        The kept dims (``ship_heading``, ``speed`` without weights) and ``group_coords`` their values.
    """

    sigma: np.ndarray
    eps: np.ndarray
    rate: np.ndarray
    weight: np.ndarray
    method: str
    responses: list
    units: list
    group_dims: tuple
    group_coords: dict
    attrs: dict = attrs.field(factory=dict)

    # -- the distribution ------------------------------------------------------------------------
    def _rate_of(self, x: np.ndarray, slope: bool = False):
        """ν(x) [1/s] (and dν/dx with ``slope``) for levels x of shape (n_response, n_group, n_level)."""
        n_r, n_k, n_g = self.sigma.shape
        out, d_out = np.empty(x.shape), np.empty(x.shape)
        per = max(1, _BLOCK // max(1, n_k * n_g * x.shape[-1]))
        for start in range(0, n_r, per):
            s = slice(start, start + per)
            sig = self.sigma[s][..., None]
            xs = x[s][:, None]
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                eta = np.where(sig > 0, xs / sig, np.where(xs > 0, np.inf, -np.inf))
                if self.method == "rayleigh":
                    q = np.where(eta > 0, np.exp(-0.5 * np.square(np.maximum(eta, 0.0))), 1.0)
                    dq = np.where(eta > 0, -eta * q, 0.0)
                else:
                    eps = self.eps[s][..., None]
                    q = rice_survival(eta, eps)
                    dq = -rice_pdf(eta, eps) if slope else None
            wr = self.weight[None, :, :, None] * self.rate[s][..., None]
            out[s] = np.einsum("rkgl,rkgl->rgl", wr, q)
            if slope:
                with np.errstate(divide="ignore", invalid="ignore"):
                    d_out[s] = np.einsum("rkgl,rkgl->rgl", wr, np.where(sig > 0, dq / sig, 0.0))
        return (out, d_out) if slope else out

    @property
    def cycle_rate(self) -> xr.DataArray:
        """Long-term mean rate of maxima ν(0⁻) = Σ p w ν [1/s] (cycles counted by number)."""
        total = np.einsum("kg,rkg->rg", self.weight, self.rate)
        return self._wrap(total, [], {"units": "1/s", "long_name": "long-term mean rate of response maxima"})

    def exceedance_rate(self, level) -> xr.DataArray:
        """Long-term mean rate [1/s] of maxima above ``level`` [u] (scalar or 1-D, new dim ``level``)."""
        lev = self._levels(level)
        rate = self._rate_of(np.broadcast_to(lev, (*self.sigma.shape[::2], lev.size)))
        return self._wrap(rate, [("level", lev)], {"units": "1/s", "long_name": "rate of maxima above level"})

    def exceedance_probability(self, level) -> xr.DataArray:
        """Long-term probability [-] that one maximum (cycle) exceeds ``level`` [u]: ν(x)/ν(0⁻)."""
        lev = self._levels(level)
        rate = self._rate_of(np.broadcast_to(lev, (*self.sigma.shape[::2], lev.size)))
        total = np.einsum("kg,rkg->rg", self.weight, self.rate)[..., None]
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.where(total > 0, rate / total, 0.0)
        return self._wrap(q, [("level", lev)], {"units": "1", "long_name": "long-term exceedance probability per "
                                                                           "cycle"})

    def extreme(self, years) -> xr.DataArray:
        """The n-year value: the level with one expected exceedance in ``years`` of exposure [u].

        ``years`` is a scalar or a 1-D sequence (new dim ``years``), each > 0. Raises
        :class:`InputError` when the exposure holds fewer than one expected maximum.
        """
        seconds = exposure_seconds(years)
        n_r, _, n_g = self.sigma.shape
        target = 1.0 / seconds  # rate of one exceedance per exposure
        total = np.einsum("kg,rkg->rg", self.weight, self.rate)
        short = (total[..., None] * seconds <= 1.0) & (total[..., None] > 0)
        if np.any(short):
            raise InputError(f"an exposure of {np.min(np.asarray(years, dtype=float)):g} years holds fewer than one "
                             "expected response maximum; give a longer exposure")
        sig_max = self.sigma.max(axis=1)[..., None]
        hi = np.broadcast_to(sig_max * (np.sqrt(2.0 * np.log(np.maximum(total[..., None] * seconds, 2.0))) + 10.0),
                             (n_r, n_g, seconds.size)).copy()
        lo = np.zeros_like(hi)
        if self.method == "rice":  # maxima may be negative; the n-year level is far above zero anyway
            lo -= 10.0 * sig_max
        log_target = np.broadcast_to(np.log(target)[None, None, :], hi.shape)
        active = np.broadcast_to(total[..., None] > 0, hi.shape)  # an unexcited response has x_n = 0
        # start at the single-sea-state estimate of the most severe cell, then Newton on ln ν(x) − ln(1/T),
        # kept inside a shrinking bracket (bisection when a step leaves it)
        x = np.minimum(sig_max * np.sqrt(2.0 * np.log(np.maximum(total[..., None] * seconds, 2.0))), hi)
        for _ in range(_ITERATIONS):
            rate, d_rate = self._rate_of(x, slope=True)
            with np.errstate(divide="ignore", invalid="ignore"):
                f = np.log(rate) - log_target
                step = f * rate / d_rate
            lo, hi = np.where(f > 0, x, lo), np.where(f > 0, hi, x)
            new = x - step
            bad = ~np.isfinite(new) | (new < lo) | (new > hi)
            new = np.where(bad, 0.5 * (lo + hi), new)
            done = ~active | (np.abs(new - x) <= 1e-12 * sig_max)
            x = new
            if np.all(done):
                break
        else:
            raise ConvergenceError(f"the n-year level did not converge in {_ITERATIONS} iterations")
        value = np.where(active, x, 0.0)
        extra = [("years", np.atleast_1d(np.asarray(years, dtype=float)))]
        out = self._wrap(value, extra, {"long_name": "n-year extreme response (one expected exceedance)",
                                        "method": self.method})
        out["years"].attrs.update(units="year", long_name="exposure")
        return out if np.ndim(years) else out.squeeze("years", drop=True)

    def to_dataset(self, years) -> xr.Dataset:
        """Table of n-year values: ``extreme`` (over ``years``), the ``units`` of each response as text
        (responses differ in units, so CSV rows carry them) and ``cycle_rate`` [1/s]; for :func:`write_table`."""
        extreme = self.extreme(np.atleast_1d(np.asarray(years, dtype=float)))
        extreme = extreme.drop_vars("units").assign_attrs(units="see the units variable")
        return xr.Dataset({"extreme": extreme, "cycle_rate": self.cycle_rate.drop_vars("units"),
                           "units": ("response", np.asarray(self.units, dtype=str))}, attrs=dict(self.attrs))

    # -- helpers -------------------------------------------------------------------------------------
    @staticmethod
    def _levels(level) -> np.ndarray:
        lev = np.atleast_1d(np.asarray(level, dtype=float))
        if lev.ndim != 1 or not np.all(np.isfinite(lev)):
            raise InputError(f"level must be a finite scalar or 1-D array, got {level!r}")
        return lev

    def _wrap(self, values: np.ndarray, extra, attrs_: dict) -> xr.DataArray:
        groups = tuple(self.group_coords[d].size for d in self.group_dims)
        shape = (len(self.responses), *groups, *(v.size for _, v in extra))
        dims = ("response", *self.group_dims, *(d for d, _ in extra))
        coords = {"response": self.responses, "units": ("response", self.units),
                  **self.group_coords, **dict(extra)}
        return xr.DataArray(values.reshape(shape), dims=dims, coords=coords, attrs={**self.attrs, **attrs_})


def long_term(moments: xr.DataArray, scatter: ScatterDiagram, *, method: str = "rayleigh", heading_weights=None,
              speed_weights=None) -> LongTermDistribution:
    """Long-term distribution of response maxima over a scatter diagram.

    Parameters
    ----------
    moments : xarray.DataArray
        Unit-Hs moments from :func:`seakeep_core.criteria.unit_hs_moments` with orders 0, 2 (and 4
        for ``method="rice"``), over periods of the scatter diagram's kind (``period_kind``)
        covering its period-class centres.
    scatter : ScatterDiagram
        The sea area; each cell is a sea state with Hs and period at the class centres.
    method : {"rayleigh", "rice"}
        Short-term distribution of maxima (see the module docstring).
    heading_weights, speed_weights : array_like or xarray.DataArray, optional
        Time fractions of ship headings (over ``ship_heading`` or ``(speed, ship_heading)``) and of
        speeds, as in :func:`~seakeep_core.criteria.operability`; a weighted dim is summed out.

    Returns
    -------
    LongTermDistribution
        With :meth:`~LongTermDistribution.extreme`, :meth:`~LongTermDistribution.exceedance_probability`.
    """
    if method not in ("rayleigh", "rice"):
        raise InputError(f"method must be 'rayleigh' or 'rice', got {method!r}")
    if not isinstance(scatter, ScatterDiagram):
        raise InputError(f"scatter must be a ScatterDiagram, got {type(scatter).__name__}")
    orders = (0, 2, 4) if method == "rice" else (0, 2)
    moments = check_moments(moments, orders)
    kind = moments.attrs.get("period_kind", moments["period"].attrs.get("period_kind"))
    if kind != scatter.period_kind:
        raise InputError(f"the moments are over {kind!r} but scatter diagram {scatter.name!r} is tabulated in "
                         f"{scatter.period_kind!r}; compute unit_hs_moments with period_kind={scatter.period_kind!r}")
    p = scatter.probability
    rows, cols = np.nonzero(p > 0)
    unit = moments_at(moments, scatter.period_centres[cols], orders, f"scatter diagram {scatter.name!r}")
    hs2 = scatter.hs_centres[rows] ** 2
    m = {n: v * hs2[None, :, None, None] for n, v in unit.items()}  # (R, C, H, U)
    with np.errstate(divide="ignore", invalid="ignore"):
        if method == "rayleigh":
            rate = np.where(m[0.0] > 0, np.sqrt(m[2.0] / m[0.0]) / (2 * np.pi), 0.0)
            eps = np.zeros_like(rate)
        else:
            rate = np.where(m[2.0] > 0, np.sqrt(m[4.0] / m[2.0]) / (2 * np.pi), 0.0)
            eps = np.where(m[0.0] * m[4.0] > 0, np.sqrt(np.clip(1 - m[2.0] ** 2 / (m[0.0] * m[4.0]), 0, 1)), 0.0)
    sigma = np.sqrt(m[0.0])
    weight, summed = _combined_weights(moments, p[rows, cols], heading_weights, speed_weights)
    kept = [d for d in ("ship_heading", "speed") if d not in summed]
    axes = {"ship_heading": 2, "speed": 3}
    order = [0, 1, *(axes[d] for d in summed), *(axes[d] for d in kept)]

    def group(a: np.ndarray) -> np.ndarray:
        a = np.transpose(a, order)
        n_k = int(np.prod(a.shape[1:2 + len(summed)]))
        return a.reshape(a.shape[0], n_k, -1)

    coords = {d: moments[d].values for d in kept}
    return LongTermDistribution(
        sigma=group(sigma), eps=group(eps), rate=group(rate), weight=group(weight[None])[0], method=method,
        responses=[str(r) for r in moments["response"].values], units=response_units(moments),
        group_dims=tuple(kept), group_coords=coords,
        attrs={"scatter": scatter.name, "period_kind": scatter.period_kind, "method": method,
               "spectrum": str(moments.attrs.get("spectrum", ""))})


def _combined_weights(moments, cell_p, heading_weights, speed_weights) -> tuple[np.ndarray, list]:
    """Weights (C, H, U) = p_i · p(h | u) · p(u) and the dims they sum out."""
    coords = {d: moments[d] for d in ("ship_heading", "speed")}
    w = np.broadcast_to(cell_p[:, None, None] / cell_p.sum(),
                        (cell_p.size, moments.sizes["ship_heading"], moments.sizes["speed"])).copy()
    summed = []
    if heading_weights is not None:
        wh = _weights(heading_weights, ("speed", "ship_heading"), coords, "heading_weights")
        w *= wh.broadcast_like(xr.DataArray(w[0], dims=("ship_heading", "speed"), coords=coords)).transpose(
            "ship_heading", "speed").values[None]
        summed.append("ship_heading")
    if speed_weights is not None:
        wu = _weights(speed_weights, ("speed",), coords, "speed_weights")
        w *= wu.values[None, None, :]
        summed.append("speed")
    return w, summed
