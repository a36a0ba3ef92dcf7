"""The spectral-moment kernel: responses × ω × direction × ship heading × speed × sea state, vectorised.

For response r, ship heading ψ, speed U and sea state s the moment of order n is

    m_n = Σ_{ω, θ} |H_r(ω, θ − ψ, U)|² |ωe(ω, θ − ψ, U)|^n · v_s(ω, θ)

with v_s the sea state's variance per (ω, θ) cell [m²] and ωe = ω − k(ω) U cos β the encounter
frequency. The sum runs over *absolute* wave frequency with |ωe| inside, so there is no Jacobian and
following seas (where one ωe comes from up to three ω) need no special case (DESIGN.md §2).

Interpolation. The transfer is interpolated linearly in ω (real and imaginary parts) onto the sea
state's frequencies and is zero outside its range. In heading, the product P_n = |H|² |ωe|^n is
interpolated periodically and linearly from the transfer's headings β_j to β = θ − ψ. Interpolating
the non-negative product (rather than the complex H) keeps every weight positive, cannot lose energy
through phase cancellation between neighbouring headings, and makes the heading step a fixed sparse
matrix W[(θ, ψ), β_j] (two entries per row), so the whole computation is two contractions:

    m[R, ψ, s] = Σ_{ω, θ} ( Σ_j W[θ, ψ, j] P[R, j, ω] ) v[s, ω, θ]          R = (response, speed, order)

It is exact when θ − ψ falls on the transfer's headings; otherwise its error is second order in the
heading step, as for any linear interpolation. The contraction order is picked by a cost model:
"heading first" (gather P onto (ψ, θ), then one matmul against all sea states; best for many sea
states) or "frequency first" (one matmul over ω, then the sparse heading weights; best for few sea
states and many ship headings, e.g. a polar diagram). Both give the same numbers to rounding.
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.sparse as sp
import xarray as xr

from .._arguments import angle_argument, speed_argument
from ..conventions import encounter_frequency
from ..errors import InputError, SeakeepWarning
from ._inputs import Transfer, angles, sea_state_arrays, speed_index, transfer_arrays
from ._weights import heading_weights, omega_weights

#: largest intermediate block [float64 elements] built at once (32 MB)
BLOCK_ELEMENTS = 1 << 22
#: relative cost of gathering/copying one element versus one multiply-add in a matmul
_GATHER_COST = 10.0
#: up to this many (order × sea state × direction) combinations the ω sum is an einsum
_EINSUM_COMBINATIONS = 8


def response_moments(transfer, sea_state, *, ship_heading=None, speed=None, orders=(0, 1, 2, 4), g=None,
                     water_depth=None, energy_tolerance=1e-3, method="auto", ship_heading_deg=None,
                     speed_kn=None) -> xr.DataArray:
    """Spectral moments of responses in the encounter-frequency domain.

    Parameters
    ----------
    transfer : xarray.DataArray, list of xarray.DataArray, or the result of :func:`prepare_transfer`
        Complex transfer functions per unit wave amplitude [response units/m], dims ``omega``
        (absolute wave frequency [rad/s]), ``heading`` (wave heading β relative to the ship [rad],
        strictly increasing in [0, 2π)), optional ``speed`` [m/s] and optional ``response``. A list is
        stacked on ``response`` using each item's ``label`` attribute. ``attrs["g"]`` [m/s²] and
        ``attrs["water_depth"]`` [m] (as set by the response plugins) define ωe; defaults 9.81 and inf.
        Without a ``speed`` dim the transfer is taken to hold at every requested speed.
    sea_state : SeaState or any object with ``omega``, ``direction``, ``variance``
        ``omega`` (n_w,) [rad/s], ``direction`` (n_d,) absolute propagation directions [rad],
        ``variance`` (n_w, n_d) or batched (n_ss, n_w, n_d) [m²] per cell (sums to m0 of the
        elevation). Optional ``labels`` / ``parameters`` (dict of per-sea-state arrays) become
        coordinates of the ``sea_state`` dim.
    ship_heading : float or array_like
        Ship heading(s) ψ [rad] in the frame of ``direction``, |ψ| ≤ 2π (default 0); the relative wave
        heading is θ − ψ. Or ``ship_heading_deg`` [deg], not both. Results follow the order given.
    speed : float or array_like
        Ship speed(s) U [m/s], ≥ 0 (default 0), or ``speed_kn`` [kn], not both; each must be one of the
        transfer's speeds (selected exactly, within 1e-6 m/s; no interpolation), otherwise
        :class:`InputError` names it.
    orders : sequence of float
        Moment orders n ≥ 0 [-]; m_n has units (response units)²·(rad/s)^n.
    g, water_depth : float, optional
        Override the transfer's gravity [m/s²] and water depth [m] used for ωe.
    energy_tolerance : float
        Warn (:class:`SeakeepWarning`) when more than this fraction [-] of a sea state's variance lies
        outside the transfer's frequency range, where the response is taken as zero.
    method : {"auto", "heading_first", "frequency_first"}
        Contraction order; ``"auto"`` picks the cheaper one (same result to rounding).
    ship_heading_deg, speed_kn : float or array_like, optional
        The ship heading(s) in degrees and speed(s) in knots, instead of ``ship_heading`` / ``speed``.

    Returns
    -------
    xarray.DataArray
        Moments with dims (``response``?, ``ship_heading``, ``speed``, ``sea_state``?, ``order``):
        ``response`` iff the transfer has it, ``sea_state`` iff the sea state is batched;
        ``ship_heading`` and ``speed`` are always present (length 1 for scalars). Scalar attributes
        of the transfer (``label``, ``units``, …) are carried over.

    Raises
    ------
    InputError
        Malformed transfer or sea state, speeds missing from the transfer, relative headings outside
        the transfer's heading coverage (named in degrees), or non-finite transfer values that
        reach a moment (where the sea state has energy; the message names the first one).
    """
    m, tr, psi, speeds, order, batched = moment_array(
        transfer, sea_state, ship_heading=ship_heading, speed=speed, orders=orders, g=g, water_depth=water_depth,
        energy_tolerance=energy_tolerance, method=method, ship_heading_deg=ship_heading_deg, speed_kn=speed_kn)
    return _as_dataarray(m, tr, psi, speeds, order, sea_state, batched)


def moment_array(transfer, sea_state, *, ship_heading=None, speed=None, orders=(0, 1, 2, 4), g=None,
                 water_depth=None, energy_tolerance=1e-3, method="auto", ship_heading_deg=None, speed_kn=None):
    """The moments of :func:`response_moments` as a bare array, for hot paths that need no coordinates.

    Same arguments. Returns ``(m, transfer, ship_heading, speed, order, batched)``: ``m`` with axes
    (response, order, speed, ship_heading, sea_state) [SI²·(rad/s)^n], then the checked inputs.
    """
    tr = transfer if isinstance(transfer, Transfer) else transfer_arrays(transfer, g, water_depth,
                                                                         check_finite=False)
    omega, direction, variance, batched = sea_state_arrays(sea_state)
    psi = angles(angle_argument("ship_heading", ship_heading, ship_heading_deg, default=0.0), "ship_heading")
    speeds, u_index = speed_index(tr, speed_argument("speed", speed, speed_kn, default=0.0))
    order = np.atleast_1d(np.asarray(orders, dtype=float))
    if order.ndim != 1 or order.size == 0 or not np.all(np.isfinite(order)) or np.any(order < 0):
        raise InputError(f"orders must be a non-empty sequence of finite numbers >= 0, got {orders!r}")
    if method not in ("auto", "heading_first", "frequency_first"):
        raise InputError(f"method must be 'auto', 'heading_first' or 'frequency_first', got {method!r}")

    lo_w, hi_w, t_w, inside = omega_weights(tr.omega, omega)
    wave_outside = _wave_fraction_outside(variance, inside)
    # With a cached |H|² a gather of the energetic frequencies costs more than summing a few zero rows
    active_w = inside if tr.power is not None else inside & (variance.sum(axis=(0, 2)) > 0)
    active_d = variance[:, active_w, :].sum(axis=(0, 1)) > 0
    n_r, n_u, n_p, n_s, n_n = tr.values.shape[0], speeds.size, psi.size, variance.shape[0], order.size
    moments = np.zeros((n_r, n_n, n_u, n_p, n_s))
    if active_w.any() and active_d.any():
        v = variance[:, active_w][:, :, active_d]
        lo, hi, t = heading_weights(tr.heading, direction[active_d][None, :] - psi[:, None])
        we = np.abs(encounter_frequency(omega[active_w][:, None, None], tr.heading[None, :, None],
                                        speeds[None, None, :], tr.water_depth, tr.g))  # (ω, β_j, U)
        we_n = np.stack([_power_of(we, n) for n in order])  # (n, ω, β_j, U)
        if method == "auto":
            method = _cheaper_order(n_r * n_n * n_u, tr.heading.size, we.shape[0], n_p, v.shape[2], n_s)
        contract = _heading_first if method == "heading_first" else _frequency_first
        w_weights = (lo_w[active_w], hi_w[active_w], t_w[active_w])
        per_sea = contract(None, we_n, (lo, hi, t), v[:1])  # intermediate elements per response and sea state
        s_block = max(1, BLOCK_ELEMENTS // per_sea) if method == "frequency_first" else n_s
        block = max(1, BLOCK_ELEMENTS // contract(None, we_n, (lo, hi, t), v[:s_block]))
        for r0 in range(0, n_r, block):
            rows = slice(r0, min(r0 + block, n_r))
            power = _power(tr, rows, u_index, w_weights)
            for s0 in range(0, n_s, s_block):
                seas = slice(s0, min(s0 + s_block, n_s))
                moments[rows, ..., seas] = contract(power, we_n, (lo, hi, t), v[seas])
        if not np.all(np.isfinite(moments)):  # NaN/inf in the transfer where the sea has energy propagate here
            tr.raise_non_finite()
    if wave_outside.max(initial=0.0) > energy_tolerance:
        _check_response_tail(tr, omega, direction, variance, inside, psi, u_index, order, moments, energy_tolerance,
                             float(wave_outside.max()))
    return moments, tr, psi, speeds, order, batched


#: |H|² rising over the last grid step by more than this fraction of its peak: the edge value is no bound beyond
EDGE_RISE = 1e-2


def _wave_fraction_outside(variance, inside) -> np.ndarray:
    """Fraction [-] of each sea state's wave variance outside the transfer's frequency range."""
    total = variance.sum(axis=(1, 2))
    outside = variance[:, ~inside, :].sum(axis=(1, 2))
    return np.divide(outside, total, out=np.zeros_like(total), where=total > 0)


def _check_energy_outside(variance, inside, omega_t, tolerance) -> None:
    """Warn when more than ``tolerance`` of a sea state's wave variance is outside ``omega_t`` (no transfer known)."""
    worst = float(_wave_fraction_outside(variance, inside).max(initial=0.0))
    if worst > tolerance:
        warnings.warn(f"{100 * worst:.3g} % of the sea state's wave variance lies outside the transfer's "
                      f"frequency range [{omega_t[0]:.4g}, {omega_t[-1]:.4g}] rad/s, where the response is "
                      "taken as zero; extend the RAO frequencies", SeakeepWarning, stacklevel=3)


def _check_response_tail(tr, omega, direction, variance, inside, psi, u_index, order, moments, tolerance,
                         wave_fraction) -> None:
    """Warn when the response variance missed outside the transfer's frequencies may exceed ``tolerance``.

    Bound (docs/statistics.md): beyond a grid edge ω_e (ω_max or ω_min) the response is taken as zero. For
    each response, transfer heading β_j and speed, |H(ω, β_j)|² beyond the edge is bounded by B = |H(ω_e, β_j)|²
    where |H|² does not rise towards the edge over the last grid step (by more than :data:`EDGE_RISE` of its
    largest value at that β_j and speed), else
    by the largest |H(ω, β_j)|² on the grid (a resonance or a rise cut by the edge). The missed variance is then
    at most

        m0_tail = Σ_{ω outside, θ} B(θ − ψ, U) v(ω, θ)     (heading interpolation as the kernel's),

    and the check is m0_tail / (m0 + m0_tail) ≤ ``tolerance`` for every response, speed, ship heading and sea
    state. Without order 0 among the moments the wave variance outside is checked instead.
    """
    zero = np.nonzero(order == 0.0)[0]
    if zero.size == 0 or tr.omega.size < 2:
        _check_energy_outside(variance, inside, tr.omega, tolerance)
        return
    power = np.abs(tr.values[..., u_index]) ** 2  # (r, ω, β_j, U)
    peak = power.max(axis=1)  # (r, β_j, U)
    lo, hi, t = heading_weights(tr.heading, direction[None, :] - psi[:, None])  # (ψ, θ)
    tail = np.zeros((power.shape[0], power.shape[3], psi.size, variance.shape[0]))  # (r, U, ψ, s)
    for node, inner, side in ((-1, -2, omega > tr.omega[-1]), (0, 1, omega < tr.omega[0])):
        side = side & ~inside
        if not side.any():
            continue
        edge, before = power[:, node], power[:, inner]
        bound = np.where(edge - before > EDGE_RISE * peak, peak, edge)  # (r, β_j, U)
        v_side = variance[:, side, :].sum(axis=1)  # (s, θ)
        w = bound[:, lo] * (1.0 - t)[None, :, :, None] + bound[:, hi] * t[None, :, :, None]  # (r, ψ, θ, U)
        tail += np.einsum("rptu,st->rups", w, v_side)
    m0 = moments[:, zero[0]]  # (r, U, ψ, s)
    with np.errstate(divide="ignore", invalid="ignore"):
        fraction = np.where(tail > 0, tail / (m0 + tail), 0.0)
    worst = np.unravel_index(int(np.argmax(fraction)), fraction.shape)
    if fraction[worst] > tolerance:
        warnings.warn(f"up to {100 * fraction[worst]:.3g} % of the variance of {_label(tr, int(worst[0]))!r} may "
                      f"lie outside the transfer's frequency range [{tr.omega[0]:.4g}, {tr.omega[-1]:.4g}] rad/s "
                      f"(bound from the transfer at the grid edge; {100 * wave_fraction:.3g} % of the sea state's "
                      "wave variance lies there), where the response is taken as zero; extend the RAO frequencies",
                      SeakeepWarning, stacklevel=3)


def _label(tr, r: int) -> str:
    if tr.responses is not None:
        return str(tr.responses[r])
    return str(tr.attrs.get("label") or "the response")


def _power(tr, rows: slice, u_index, w_weights) -> np.ndarray:
    """|H|² for a block of responses on the sea state's active ω and the requested speeds: (b, ω, β_j, U)."""
    lo, hi, t = w_weights
    exact = (t == 0.0) | (t == 1.0)  # sea-state frequencies on the transfer's grid need no interpolation
    if tr.power is not None and np.all(exact):  # |H|² cached by prepare_transfer
        power = tr.power[rows]
        nodes = np.where(t == 1.0, hi, lo)
        if not np.array_equal(nodes, np.arange(power.shape[1])):
            power = power[:, nodes]
        return power if np.array_equal(u_index, np.arange(power.shape[3])) else power[..., u_index]
    h = tr.values[rows]
    if not np.array_equal(u_index, np.arange(h.shape[3])):
        h = h[..., u_index]
    if not np.all(exact):
        h = h[:, lo] * (1.0 - t)[:, None, None] + h[:, hi] * t[:, None, None]
    else:
        nodes = np.where(t == 1.0, hi, lo)
        if not np.array_equal(nodes, np.arange(h.shape[1])):
            h = h[:, nodes]
    if np.iscomplexobj(h):
        power = h.real * h.real
        power += h.imag * h.imag
    else:
        power = h * h
    return power


def _power_of(x: np.ndarray, n: float) -> np.ndarray:
    """x**n, by repeated squaring for integer n (much faster than pow for the usual orders 1, 2, 4)."""
    if n != int(n):
        return x**n
    out, base, k = np.ones_like(x), x, int(n)
    while k:
        if k & 1:
            out = out * base
        k >>= 1
        if k:
            base = base * base
    return out


def _cheaper_order(rows, n_j, n_w, n_p, n_d, n_s) -> str:
    """Estimated cost (multiply-adds plus weighted element copies) of the two contraction orders."""
    heading_first = rows * n_p * n_d * n_w * (n_s + 2 * _GATHER_COST)
    frequency_first = rows * n_s * n_d * (n_j * n_w + _GATHER_COST * (n_j + 2 * n_p))
    return "heading_first" if heading_first <= frequency_first else "frequency_first"


def _heading_first(power, we_n, heading, v):
    """Gather P onto (ψ, θ), then one matmul over (θ, ω) against all sea states: (b, n, U, ψ, s).

    With ``power=None`` returns the intermediate size per response row [elements].
    """
    lo, hi, t = heading
    n_n, n_w, _, n_u = we_n.shape
    n_p, n_d = lo.shape
    if power is None:
        return n_n * n_u * n_p * n_d * n_w
    a = power.transpose(0, 3, 2, 1)[:, None] * we_n.transpose(0, 3, 2, 1)[None]  # (b, n, U, β_j, ω)
    gathered = a[:, :, :, lo]  # (b, n, U, ψ, θ, ω)
    if not np.all(t == 0.0):
        gathered *= (1.0 - t)[:, :, None]
        gathered += t[:, :, None] * a[:, :, :, hi]
    vt = v.transpose(2, 1, 0).reshape(n_d * n_w, -1)  # (θ·ω, s)
    return (gathered.reshape(-1, n_d * n_w) @ vt).reshape(*gathered.shape[:4], -1)


def _low_rank(v: np.ndarray, rtol: float = 1e-13):
    """Exact low-rank form of each sea state's variance, or ``None`` when that would not be cheaper.

    ``v`` (s, ω, θ) → ``basis`` (s, θ, r) and ``spectra`` (s·r, ω) with v[s] = (basis[s] @ spectra[s]).T;
    singular values below ``rtol`` of the largest are dropped (a sum of k spread components has rank ≤ k).
    """
    u, sigma, vt = np.linalg.svd(v.transpose(0, 2, 1), full_matrices=False)  # (s, θ, m), (s, m), (s, m, ω)
    keep = sigma > rtol * sigma[:, :1]
    rank = int(keep.sum(axis=1).max())
    if 2 * rank > min(v.shape[1], v.shape[2]) or rank * v.shape[0] > _EINSUM_COMBINATIONS:
        return None
    sigma = np.where(keep, sigma, 0.0)[:, :rank]
    return u[:, :, :rank], (sigma[:, :, None] * vt[:, :rank]).reshape(-1, v.shape[1])


def _frequency_first(power, we_n, heading, v):
    """One contraction over ω for every (β_j, U, s, θ), then the sparse heading weights onto ψ: (b, n, U, ψ, s).

    With few (order, sea state, direction) combinations the ω sum is an einsum with |ωe|^n folded into
    the variances (no temporaries the size of the transfer); otherwise one BLAS matmul per order.
    With ``power=None`` returns the intermediate size per response row [elements].
    """
    lo, hi, t = heading
    n_n, n_w, n_j, n_u = we_n.shape
    n_p, n_d = lo.shape
    n_s = v.shape[0]
    if power is None:
        return n_j * n_u * (2 * n_w + n_n * n_s * n_d)
    n_b = power.shape[0]
    vt = v.transpose(0, 2, 1).reshape(n_s * n_d, n_w)  # (s·θ, ω)
    low = _low_rank(v) if n_n * n_s * n_d > _EINSUM_COMBINATIONS else None
    if n_n * n_s * n_d <= _EINSUM_COMBINATIONS:
        folded = (we_n.reshape(n_n, 1, n_w, n_j * n_u) * vt[None, :, :, None]).reshape(-1, n_w, n_j * n_u)
        g = np.einsum("bwk,qwk->bqk", power.reshape(n_b, n_w, n_j * n_u), folded)  # (b, n·s·θ, β_j·U)
        g = g.reshape(n_b, n_n, n_s, n_d, n_j, n_u).transpose(4, 3, 0, 1, 2, 5)
    elif low is not None:
        # v_s(ω, θ) = Σ_r S_sr(ω) D_sr(θ) exactly (rank ≤ the number of spectral components): sum over ω once
        # per rank term, then spread onto θ — (θ·ω) products become (r·ω) + (r·θ).
        basis, spectra = low  # (s, θ, r), (s·r, ω)
        n_r = basis.shape[2]
        folded = (we_n.reshape(n_n, 1, n_w, n_j * n_u) * spectra[None, :, :, None]).reshape(-1, n_w, n_j * n_u)
        g_low = np.einsum("bwk,qwk->bqk", power.reshape(n_b, n_w, n_j * n_u), folded)
        g_low = g_low.reshape(n_b, n_n, n_s, n_r, n_j, n_u)
        g = np.einsum("sdr,bnsrju->jdbnsu", basis, g_low, optimize=True)
    else:
        by_omega = np.ascontiguousarray(power.transpose(1, 0, 2, 3)).reshape(n_w, n_b, n_j * n_u)
        g = np.stack([(vt @ (by_omega * we_n[i].reshape(n_w, 1, -1)).reshape(n_w, -1))
                      for i in range(n_n)])  # (n, s·θ, b·β_j·U); a handful of orders
        g = g.reshape(n_n, n_s, n_d, n_b, n_j, n_u).transpose(4, 2, 3, 0, 1, 5)
    g = g.reshape(n_j * n_d, -1)  # (β_j·θ, b·n·s·U)
    d_index = np.broadcast_to(np.arange(n_d)[None, :], lo.shape).ravel()
    p_index = np.broadcast_to(np.arange(n_p)[:, None], lo.shape).ravel()
    weights = sp.csr_matrix((np.concatenate([(1.0 - t).ravel(), t.ravel()]),
                             (np.concatenate([p_index, p_index]),
                              np.concatenate([lo.ravel() * n_d + d_index, hi.ravel() * n_d + d_index]))),
                            shape=(n_p, n_j * n_d))  # (ψ, β_j·θ)
    weights.eliminate_zeros()  # on-grid headings: an unused neighbour must not matter (not even a NaN there)
    out = (weights @ g).reshape(n_p, n_b, n_n, n_s, n_u)
    return out.transpose(1, 2, 4, 0, 3)


def _as_dataarray(m, tr, psi, speeds, order, sea_state, batched) -> xr.DataArray:
    # m: (response, order, speed, ship_heading, sea_state)
    dims = ["response", "ship_heading", "speed", "sea_state", "order"]
    m = m.transpose(0, 3, 2, 4, 1)
    coords = {"ship_heading": ("ship_heading", psi, {"units": "rad", "long_name": "ship heading"}),
              "speed": ("speed", speeds, {"units": "m/s", "long_name": "ship speed"}),
              "order": ("order", order.astype(int) if np.all(order == np.round(order)) else order,
                        {"units": "1", "long_name": "moment order n"})}
    if tr.responses is None:
        m, dims = m[0], dims[1:]
    else:
        coords["response"] = ("response", np.asarray(tr.responses))
    if batched:
        coords.update(_sea_state_coords(sea_state, m.shape[dims.index("sea_state")]))
    else:
        m = m[..., 0, :]
        dims.remove("sea_state")
    units = tr.attrs.get("units", "")
    attrs = {**tr.attrs, "long_name": "spectral moments m_n (encounter frequency domain)",
             "units": f"({units})²·(rad/s)^n" if units else "(rad/s)^n", "response_units": units}
    return xr.DataArray(m, dims=dims, coords=coords, attrs=attrs)


def _sea_state_coords(sea_state, n_s) -> dict:
    coords = {"sea_state": ("sea_state", np.arange(n_s))}
    labels = getattr(sea_state, "labels", None)
    if labels is not None and len(labels) == n_s:
        coords["sea_state"] = ("sea_state", np.asarray(labels))
    for key, value in (getattr(sea_state, "parameters", None) or {}).items():
        value = np.asarray(value)
        if value.shape == (n_s,):
            coords[key] = ("sea_state", value)
    return coords
