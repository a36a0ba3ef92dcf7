"""SeaState: wave variance on a frequency × direction grid, single or batched.

Earth frame: x east, y north, z up; directions θ [rad] are the directions waves travel *towards*,
counter-clockwise from east, in [0, 2π) (waves coming from the north travel towards θ = 3π/2). A ship
heading ψ is measured in the same frame (counter-clockwise from east, the way the bow points; a
compass course C clockwise from north is ψ = π/2 − C), so the wave heading relative to the ship is
β = θ − ψ (0 following, π head seas; DESIGN.md §2).
"""

from __future__ import annotations

import warnings

import attrs
import numpy as np

from ..errors import InputError, SeakeepWarning
from . import _grid
from ._spectrum import Spectrum, Spreading

#: Warn when a grid captures less than this fraction of the spectra's energy m0 [-].
CAPTURE_WARNING = 0.99


def _readonly(arr: np.ndarray) -> np.ndarray:
    arr = np.array(arr, dtype=float)
    arr.setflags(write=False)
    return arr


def _labels(value) -> tuple[str, ...] | None:
    return None if value is None else tuple(map(str, value))


def _check_omega(omega) -> np.ndarray:
    w = np.asarray(omega, dtype=float)
    if w.ndim != 1 or w.size < 2 or not np.all(np.isfinite(w)) or np.any(w < 0) or np.any(np.diff(w) <= 0):
        raise InputError(f"omega must be a 1-D, finite, >= 0, strictly increasing grid of at least 2 "
                         f"frequencies [rad/s], got {np.array2string(w, threshold=8)}")
    return w


def _check_direction(direction) -> tuple[np.ndarray, np.ndarray]:
    """Directions wrapped to [0, 2π) and sorted, with the sorting permutation."""
    d = np.atleast_1d(np.asarray(direction, dtype=float))
    if d.ndim != 1 or d.size == 0 or not np.all(np.isfinite(d)):
        raise InputError(f"direction must be a 1-D, finite grid [rad], got {np.array2string(d, threshold=8)}")
    wrapped = np.mod(d, 2 * np.pi)
    order = np.argsort(wrapped, kind="stable")
    sorted_ = wrapped[order]
    gaps = np.diff(np.append(sorted_, sorted_[0] + 2 * np.pi))
    if d.size > 1 and np.any(gaps < 1e-9):
        raise InputError(f"direction grid has duplicate directions (modulo 2π): "
                         f"{np.rad2deg(d).round(6).tolist()}"
                         f" deg")
    return sorted_, order


@attrs.frozen(eq=False, repr=False)
class SeaState:
    """Wave elevation variance per (ω, θ) quadrature cell; one sea state or a batch.

    Parameters
    ----------
    omega : array_like, shape (n_w,)
        Wave circular frequencies [rad/s], strictly increasing, >= 0.
    direction : array_like, shape (n_d,)
        Propagation directions θ [rad] in [0, 2π), strictly increasing (earth frame of the module doc).
    variance : array_like, shape (n_w, n_d) or (n_ss, n_w, n_d)
        Variance [m²] carried by each cell, S(ω, θ) Δω Δθ with the weights of :mod:`._grid`, so that
        the sum over (ω, θ) is m0 of the wave elevation.
    labels : sequence of str, optional
        One label per sea state (batched) or one for the single sea state.
    parameters : dict of str to array_like, optional
        Descriptive parameters per sea state (e.g. ``hs`` [m], ``tp`` [s], ``time``); arrays of
        length n_ss when batched, scalars otherwise.
    """

    omega: np.ndarray = attrs.field(converter=_readonly)
    direction: np.ndarray = attrs.field(converter=_readonly)
    variance: np.ndarray = attrs.field(converter=_readonly)
    labels: tuple[str, ...] | None = attrs.field(default=None, kw_only=True, converter=_labels)
    parameters: dict = attrs.field(factory=dict, kw_only=True)

    def __attrs_post_init__(self):
        _check_omega(self.omega)
        d, _ = _check_direction(self.direction)
        if not np.array_equal(d, self.direction):
            raise InputError("direction must be sorted and in [0, 2π) rad (use SeaState.from_grid to sort)")
        v = self.variance
        if v.ndim not in (2, 3) or v.shape[-2:] != (self.omega.size, self.direction.size):
            raise InputError(f"variance must have shape (n_omega, n_direction) = "
                             f"{(self.omega.size, self.direction.size)} or (n_sea_states, n_omega, "
                             f"n_direction),"
                             f" got {v.shape}")
        if not np.all(np.isfinite(v)) or np.any(v < 0):
            bad = tuple(int(i) for i in np.argwhere(~np.isfinite(v) | (v < 0))[0])
            raise InputError(f"variance must be finite and >= 0 m², got {float(v[bad])!r} at index {bad}")
        n = self.n_sea_states
        if self.labels is not None and len(self.labels) != n:
            raise InputError(f"labels must have {n} entries (one per sea state), got {len(self.labels)}")
        params = {}
        for key, value in self.parameters.items():
            arr = np.asarray(value)
            if self.is_batched and (arr.ndim != 1 or arr.size != n):
                raise InputError(f"parameter {key!r} must have one value per sea state ({n}), got shape "
                                 f"{arr.shape}")
            params[str(key)] = arr if self.is_batched else arr.reshape(()).item() if arr.size == 1 else arr
        object.__setattr__(self, "parameters", params)

    # -- properties ------------------------------------------------------------------------------
    @property
    def is_batched(self) -> bool:
        """True when ``variance`` has a leading sea-state axis."""
        return self.variance.ndim == 3

    @property
    def n_sea_states(self) -> int:
        """Number of sea states (1 when not batched)."""
        return self.variance.shape[0] if self.is_batched else 1

    @property
    def m0(self):
        """Zeroth moment of the wave elevation [m²]: float, or array (n_ss,) when batched."""
        m0 = self.variance.sum(axis=(-2, -1))
        return m0 if self.is_batched else float(m0)

    @property
    def hs(self):
        """Significant wave height Hm0 = 4√m0 [m]: float, or array (n_ss,) when batched."""
        return 4.0 * np.sqrt(self.m0)

    def __len__(self) -> int:
        return self.n_sea_states

    def __repr__(self) -> str:
        hs = np.atleast_1d(self.hs)
        batch = f"{self.n_sea_states} sea states, " if self.is_batched else ""
        return (f"SeaState({batch}{self.omega.size} frequencies "
                f"{self.omega[0]:.3g}–{self.omega[-1]:.3g} rad/s, "
                f"{self.direction.size} directions, Hs {hs.min():.3g}–{hs.max():.3g} m)")

    # -- batches ---------------------------------------------------------------------------------
    def select(self, index: int) -> SeaState:
        """The single sea state ``index`` of a batch (a non-batched sea state returns itself for 0)."""
        n = self.n_sea_states
        if not isinstance(index, int | np.integer) or not -n <= index < n:
            raise InputError(f"sea-state index must be an integer in [{-n}, {n}), got {index!r}")
        if not self.is_batched:
            return self
        return SeaState(self.omega, self.direction, self.variance[index],
                        labels=None if self.labels is None else (self.labels[index],),
                        parameters={k: v[index] for k, v in self.parameters.items()})

    @classmethod
    def batch(cls, sea_states) -> SeaState:
        """Stack sea states (single or batched) on identical ω and θ grids into one batch.

        Parameters present in every input are kept; labels default to the running index.
        """
        states = list(sea_states)
        if not states or not all(isinstance(s, SeaState) for s in states):
            raise InputError("SeaState.batch needs a non-empty sequence of SeaState objects")
        first = states[0]
        for i, s in enumerate(states[1:], start=1):
            if not (np.array_equal(s.omega, first.omega) and np.array_equal(s.direction, first.direction)):
                raise InputError(f"SeaState.batch: sea state {i} has a different omega/direction grid "
                                 f"from sea "
                                 f"state 0; interpolate onto one grid first")
        variance = np.concatenate([s.variance.reshape(-1, *s.variance.shape[-2:]) for s in states])
        keys = set.intersection(*(set(s.parameters) for s in states))
        params = {k: np.concatenate([np.atleast_1d(s.parameters[k]) for s in states]) for k in sorted(keys)}
        labels, start = [], 0
        for s in states:
            own = s.labels if s.labels is not None else [str(start + j) for j in range(s.n_sea_states)]
            labels += list(own)
            start += s.n_sea_states
        return cls(first.omega, first.direction, variance, labels=labels, parameters=params)

    # -- constructors ----------------------------------------------------------------------------
    @classmethod
    def from_grid(cls, omega, direction, density, *, frequency_quadrature: str = "trapezoid", labels=None,
                  parameters=None) -> SeaState:
        """A sea state from a directional density sampled on a grid (wave radar, hindcast, model).

        Parameters
        ----------
        omega : array_like, shape (n_w,)
            Frequencies [rad/s], strictly increasing, >= 0.
        direction : array_like, shape (n_d,), n_d >= 2
            Propagation directions [rad] (any order; wrapped into [0, 2π) and sorted).
        density : array_like, shape (n_w, n_d) or (n_ss, n_w, n_d)
            Directional spectral density E(ω, θ) [m²·s/rad²], finite and >= 0.
        frequency_quadrature : {"trapezoid", "bins"}
            Frequency weights (see :mod:`seakeep_core.waves._grid`).
        labels, parameters : optional
            As for the class; ``hs`` [m] (4√m0) and ``tp`` [s] (peak of the direction-integrated
            spectrum) are added unless given.
        """
        w = _check_omega(omega)
        theta, order = _check_direction(direction)
        if theta.size < 2:
            raise InputError("from_grid needs at least 2 directions; build long-crested seas with "
                             "SeaState.from_components([(spectrum, direction, None)])")
        e = np.asarray(density, dtype=float)
        if e.ndim not in (2, 3) or e.shape[-2:] != (w.size, theta.size):
            raise InputError(f"density must have shape (n_omega, n_direction) = {(w.size, theta.size)} or "
                             f"(n_sea_states, n_omega, n_direction), got {e.shape}")
        if not np.all(np.isfinite(e)) or np.any(e < 0):
            bad = tuple(np.argwhere(~np.isfinite(e) | (e < 0))[0])
            raise InputError(f"density must be finite and >= 0 m²·s/rad², got {float(e[bad])!r} at index "
                             f"{tuple(int(i) for i in bad)}")
        e = e[..., order]
        dw = _grid.frequency_weights(w, frequency_quadrature)
        dtheta = _grid.direction_weights(theta)
        variance = e * dw[:, None] * dtheta
        s1 = (e * dtheta).sum(axis=-1)  # direction-integrated density [m²·s/rad]
        params = {"hs": 4.0 * np.sqrt(variance.sum(axis=(-2, -1))),
                  "tp": 2 * np.pi / w[np.argmax(s1, axis=-1)]}
        params.update(parameters or {})
        return cls(w, theta, variance, labels=labels, parameters=params)

    @classmethod
    def from_components(cls, components, omega=None, direction=None) -> SeaState:
        """Combine spectra with spreading and mean directions (e.g. wind sea + swell).

        Parameters
        ----------
        components : sequence of (Spectrum, mean_direction, Spreading or None)
            ``mean_direction`` [rad] is the propagation direction in the earth frame (scalar, or one
            per sea state of a batched spectrum). ``None`` (or a ``long_crested`` spreading) puts the
            component's energy on its exact direction, which is merged into the direction grid.
        omega : array_like, optional
            Frequencies [rad/s]. Default: log-spaced (step 0.02 in ln ω, ≥ 64 points) over the range
            holding all but 0.05 % (below) and 0.15 % (above) of every component's m0.
        direction : array_like, optional
            Directions [rad] for spread components. Default: 36 directions every 10° from 0.

        Batched spectra (array parameters) give a batched sea state, n_ss = their flattened size
        (C order). A ``SeakeepWarning`` reports the fraction of m0 captured when a grid integrates
        to less than 99 % (or more than 101 %) of the spectra's exact m0.
        """
        comps = [_component(c, i) for i, c in enumerate(components)]
        if not comps:
            raise InputError("from_components needs at least one (spectrum, mean_direction, spreading) tuple")
        sizes = {n for c in comps for n in (c["n"], c["direction"].size) if n != 1}
        if len(sizes) > 1:
            raise InputError(f"batched components have different numbers of sea states: {sorted(sizes)}")
        n_ss = sizes.pop() if sizes else 1
        batched = any(c["batched"] for c in comps)
        w = _grid.default_omega([c["spectrum"] for c in comps]) if omega is None else _check_omega(omega)
        spread = [c for c in comps if not c["long"]]
        base = None
        if direction is not None:
            base, _ = _check_direction(direction)
        elif spread:
            base = np.arange(36) * _grid.DEFAULT_DIRECTION_STEP
        long_dirs = [c["direction"] for c in comps if c["long"]]
        theta = _grid.merge_directions(base, np.concatenate(long_dirs) if long_dirs else np.empty(0))
        dw = _grid.frequency_weights(w, "trapezoid")
        variance = np.zeros((n_ss, w.size, theta.size))
        exact = np.zeros(n_ss)
        for c in comps:
            energy = c["spectrum"].density(w).reshape(c["n"], w.size) * dw
            if c["long"]:
                weights = np.zeros((c["direction"].size, theta.size))
                weights[np.arange(c["direction"].size), _grid.direction_index(theta, c["direction"])] = 1.0
            else:
                weights = _grid.spreading_weights(c["spreading"], theta, c["direction"])
            variance += energy[:, :, None] * weights[:, None, :]
            exact = exact + np.asarray(c["spectrum"].moments((0,))[0], dtype=float).reshape(c["n"])
        _warn_capture(variance.sum(axis=(1, 2)) / exact, w)
        params = _component_parameters(comps, n_ss)
        if not batched:
            return cls(w, theta, variance[0], parameters={k: v[0] for k, v in params.items()})
        return cls(w, theta, variance, parameters=params)

    @classmethod
    def from_wavespectra(cls, dataset, *, frequency_quadrature: str = "bins") -> SeaState:
        """A sea state from a ``wavespectra``-style xarray Dataset (see :func:`.from_wavespectra`)."""
        from ._wavespectra import from_wavespectra

        return from_wavespectra(cls, dataset, frequency_quadrature=frequency_quadrature)


def _component(item, index: int) -> dict:
    try:
        spectrum, mean_direction, *rest = item
    except (TypeError, ValueError):
        raise InputError(f"component {index} must be (spectrum, mean_direction[, spreading]), got "
                         f"{item!r}") from None
    if len(rest) > 1:
        raise InputError(f"component {index} has {2 + len(rest)} entries; expected (spectrum, "
                         f"mean_direction, "
                         f"spreading)")
    spreading = rest[0] if rest else None
    if not isinstance(spectrum, Spectrum):
        raise InputError(f"component {index}: expected a seakeep Spectrum, got {type(spectrum).__name__}")
    if spreading is not None and not isinstance(spreading, Spreading):
        raise InputError(f"component {index}: spreading must be a seakeep Spreading or None, got "
                         f"{type(spreading).__name__}")
    d = np.asarray(mean_direction, dtype=float)
    if d.ndim > 1 or not np.all(np.isfinite(d)):
        raise InputError(f"component {index}: mean_direction must be a finite scalar or 1-D array [rad], "
                         f"got {mean_direction!r}")
    if np.any(np.abs(d) > 2 * np.pi + 1e-9):
        raise InputError(f"component {index}: mean_direction is in radians, but {mean_direction!r} is beyond 2π: "
                         "degrees? pass np.deg2rad(...)")
    shape = spectrum.batch_shape
    return {"spectrum": spectrum, "spreading": spreading, "direction": np.mod(np.atleast_1d(d), 2 * np.pi),
            "long": spreading is None or spreading.long_crested, "n": int(np.prod(shape)) if shape else 1,
            "batched": bool(shape) or d.ndim == 1}


def _component_parameters(comps, n_ss: int) -> dict:
    def flat(value):
        return np.broadcast_to(np.ravel(np.asarray(value, dtype=float)), (n_ss,)).copy()

    params = {"hs": np.sqrt(sum(flat(c["spectrum"].hs) ** 2 for c in comps if hasattr(c["spectrum"], "hs")))}
    for i, c in enumerate(comps):
        suffix = "" if len(comps) == 1 else f"_{i}"
        for key in ("hs", "tp", "tz", "t1", "gamma"):
            value = getattr(c["spectrum"], key, None)
            if value is not None and (key != "hs" or suffix):
                params[key + suffix] = flat(value)
        params["direction" + suffix] = flat(c["direction"])
    return params


def _warn_capture(fraction: np.ndarray, omega: np.ndarray) -> None:
    off = np.abs(fraction - 1.0)
    worst = int(np.argmax(off))
    if off[worst] > 1.0 - CAPTURE_WARNING:
        n_bad = int(np.sum(off > 1.0 - CAPTURE_WARNING))
        where = (f" (sea state {worst}; {n_bad} of {fraction.size} sea states off by > 1 %)"
                 if fraction.size > 1 else "")
        what = "captures only" if fraction[worst] < 1.0 else "over-represents it at"
        warnings.warn(f"the frequency/direction grid {what} {fraction[worst]:.1%} of the spectral "
                      f"energy m0{where}; "
                      f"omega spans {omega[0]:.3g}–{omega[-1]:.3g} rad/s with {omega.size} points: "
                      f"widen or refine "
                      f"the grid", SeakeepWarning, stacklevel=3)
