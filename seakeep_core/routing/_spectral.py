"""The router's edge model on full 2-D spectra (issue 13 §2, "or full 2-D spectra when given").

When the forecast is a spectral record (:func:`~seakeep_core.metocean.is_spectral`: ``efth`` over time and sites
or a grid, ``freq``, ``dir``), a segment departed at t meets the 2-D spectrum at its midpoint: the nearest site
(within ``max_site_distance``) or grid cell — :func:`~seakeep_core.metocean._spectra.spectra_points`, the logic of
:func:`~seakeep_core.metocean.spectra_along_track` — linear in time between records (gaps refused as by the
parametric model). The moments of every response are those of the short-term kernel
(:func:`~seakeep_core.statistics._kernel.moment_array`, the voyage's spectral path)::

    m_n(ψ, U) = Σ_ω Σ_θ v(ω, θ) K_n(ω, θ − ψ, U),   K_n(ω, β, U) = |H(ω, β, U)|² |ω_e(ω, β, U)|^n

with v the variance per (ω, θ) cell and K linear in β between the transfer's headings (the kernel's own
interpolation). The ship heading ψ enters only as a rotation, so per (record time, point) the moments are
tabulated on a ψ grid by a circular correlation over the direction axis: with a uniform direction grid of step
Δθ and ψ_l = θ_0 − β_0 + l Δψ (Δψ = Δθ / p, β_0 the transfer's first heading), θ_k − ψ_l = β_0 + (k p − l) Δψ
falls on the grid β_d = β_0 + d Δψ at which K is tabulated — by the kernel itself, one unit-variance sea state
per frequency at every β_d — and m(ψ_l) = IFFT_l[Σ_ω V̂(ω, q) · conj(K̂(ω, q))] (V̂, K̂ discrete Fourier transforms
over direction). The tabulated nodes equal the kernel's moments to rounding.

Between nodes the model interpolates linearly in ψ. m(ψ) is piecewise linear in ψ with kinks at ψ = θ_k − β_j
(K is linear in β between the transfer's headings β_j), so when every β_j − β_0 is a multiple of Δψ all kinks are
nodes and the interpolation is exact; ``refine`` = p is chosen as the smallest integer making that so (p ≤ 8),
else p = ⌈Δθ / 2.5°⌉ and the error is that of linear interpolation of a piecewise-linear function over a step
Δψ (measured in tests/core/routing/test_spectral.py and docs/routing.md). In time the spectrum, hence every
moment, is linear between records: exact.

Utilisation, the largest feasible speed, the governing criterion, IMO zones (Hs = 4√m0, the peak period Tp of
the frequency spectrum and the mean propagation direction) and the safety margin are those of
:class:`~seakeep_core.routing._edges.EdgeModelBase`, shared with the parametric model.
"""

from __future__ import annotations

import warnings

import numpy as np

from ..conventions import NAUTICAL_MILE
from ..errors import InputError, SeakeepWarning
from ..voyage._simulate import _Sea
from ._edges import EdgeModelBase, Segments, check_time_grid

#: ψ step [deg] of the fallback grid when the transfer's headings are not commensurate with the spectra's
FALLBACK_PSI_STEP_DEG = 2.5
#: largest refinement p tried to make every transfer heading a ψ node
MAX_REFINE = 8
#: re-check tolerance [-] when the ψ nodes hold every kink (the table equals the direct path to rounding)
EXACT_TOLERANCE = 1e-9
#: re-check tolerance [-] on the fallback ψ grid (linear interpolation between 2.5° nodes): off the kinks the error
#: is 3.4 % of the largest moment at Δψ = 15° and 0.42 % at 5° (tests/core/routing/test_spectral.py), below 1 % at 2.5°
PSI_GRID_TOLERANCE = 0.01
#: warn when more than this fraction of the forecast's wave variance lies outside the transfers' frequencies
ENERGY_TOLERANCE = 1e-2
#: (record time × point) sea states per block of the tabulation (bounds the temporaries)
BLOCK = 4096


def spectral_bulk(omega, direction, variance) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hs = 4√m0 [m], peak period Tp [s] and mean propagation direction [rad] of variances (..., n_w, n_d) [m²].

    Tp = 2π/ω at the largest frequency density Σ_θ v / Δω (Δω the frequency bin, ``np.gradient``); the mean
    direction is that of the variance-weighted unit vectors (θ going-to, counter-clockwise from East).
    """
    variance = np.asarray(variance, dtype=float)
    m0 = variance.sum(axis=(-2, -1))
    density = variance.sum(axis=-1) / np.gradient(omega)
    tp = 2 * np.pi / omega[np.argmax(density, axis=-1)]
    c = variance.sum(axis=-2) @ np.cos(direction)
    s = variance.sum(axis=-2) @ np.sin(direction)
    return 4.0 * np.sqrt(m0), tp, np.mod(np.arctan2(s, c), 2 * np.pi)


def _refinement(step: float, heading: np.ndarray, refine: int | None) -> tuple[int, bool]:
    """(p, exact): ψ grid step Δθ / p, and whether every transfer heading offset is a multiple of it."""
    offsets = np.asarray(heading, dtype=float) - float(heading[0])

    def commensurate(p: int) -> bool:
        k = offsets / (step / p)
        return bool(np.all(np.abs(k - np.round(k)) < 1e-6))

    if refine is not None:
        if int(refine) < 1:
            raise InputError(f"refine must be an integer >= 1, got {refine!r}")
        return int(refine), commensurate(int(refine))
    for p in range(1, MAX_REFINE + 1):
        if commensurate(p):
            return p, True
    return max(1, int(np.ceil(step / np.deg2rad(FALLBACK_PSI_STEP_DEG) - 1e-9))), False


class SpectralEdgeModel(EdgeModelBase):
    """``edge_time(edge_ids, t)`` on a 2-D spectral forecast (module docstring).

    Parameters
    ----------
    segments : Segments
        The segments (graph edges, then any extra segments such as the great-circle route's).
    spectra : xarray.Dataset
        wavespectra-style ``efth(time, site | lat, lon, freq, dir)`` [m²/Hz/deg, nautical coming-from], as
        :func:`~seakeep_core.waves.read_spectra` reads WW3, ERA5 ``d2fd``, SWAN… files.
    transfers, criteria, speeds, epoch, limit, imo
        As :class:`~seakeep_core.routing.EdgeModel`.
    max_site_distance : float
        For point records: the farthest a segment midpoint may be from its nearest site [m] (default 60 nm).
    refine : int, optional
        p of the ψ grid (Δψ = Δθ / p); default: the smallest p ≤ 8 making the interpolation in ψ exact.
    """

    kind = "2-D spectra"

    @property
    def recheck_tolerance(self) -> float:
        """Relative tolerance [-] of the re-check: rounding (EXACT_TOLERANCE) when the ψ interpolation is exact, else
        that of the ψ grid (PSI_GRID_TOLERANCE, measured in docs/routing.md)."""
        return EXACT_TOLERANCE if self.psi_exact else PSI_GRID_TOLERANCE

    def __init__(self, segments: Segments, spectra, transfers, criteria, *, speeds, epoch, limit: float = 1.0,
                 imo=None, max_site_distance: float = 60 * NAUTICAL_MILE, refine: int | None = None):
        from ..metocean import is_spectral
        from ..metocean._spectra import spectra_points, spectra_variance

        super().__init__(segments, transfers, criteria, speeds=speeds, epoch=epoch, limit=limit, imo=imo)
        if not is_spectral(spectra):
            have = sorted(map(str, getattr(spectra, "data_vars", {})))
            raise InputError(f"a spectral forecast needs an 'efth' variable over 'freq' and 'dir'; it has {have}")
        if "time" not in spectra["efth"].dims:
            raise InputError(f"the spectral forecast's 'efth' has no 'time' dim (dims {spectra['efth'].dims})")
        self.forecast = spectra
        self.max_site_distance = float(max_site_distance)
        grid = check_time_grid(spectra["time"].values, "the spectral forecast")
        self.time_grid = grid
        self._t = (grid - self.epoch).astype(np.int64).astype(float)
        seg = self.segments
        try:
            series, self._point = spectra_points(spectra, seg.mid_lat, seg.mid_lon,
                                                 max_site_distance=max_site_distance)
        except InputError as exc:
            if "nearest spectral site" not in str(exc):
                raise
            what = str(exc).replace("track sample", "segment midpoint")
            raise InputError(f"the corridor reaches beyond the spectral sites: {what}; narrow the corridor, raise "
                             "max_site_distance_nm or give a denser record") from None
        series = series.transpose("time", "point", "freq", "dir")
        if np.any(np.diff(series["freq"].values) <= 0):
            series = series.sortby("freq")
        values = np.asarray(series.values, dtype=float)
        bad = ~np.isfinite(values) | (values < 0)
        if np.any(bad):
            t, p = (int(i) for i in np.argwhere(bad)[0][:2])
            e = int(np.flatnonzero(self._point == p)[0])
            raise InputError(f"the spectral forecast has a missing or negative density at {grid[t]} at the point "
                             f"read by ({seg.mid_lat[e]:.3f}°, {seg.mid_lon[e]:.3f}°), which a route may cross")
        self.omega, self.direction, variance = spectra_variance(values, series["freq"].values, series["dir"].values)
        self._bulk = spectral_bulk(self.omega, self.direction, variance)  # each (time, point)
        self._tabulate(variance, refine)

    # -- construction ---------------------------------------------------------------------------------------
    def _kernel(self, tr, beta: np.ndarray) -> np.ndarray:
        """K (response, order, speed, β, ω): the kernel's moments of one unit variance at (ω, β), ψ = 0."""
        from ..statistics._kernel import moment_array

        n_w = self.omega.size
        unit = _Sea(self.omega, np.zeros(1), np.eye(n_w)[:, :, None])  # sea state i: unit variance at ω_i, θ = 0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SeakeepWarning)
            k = moment_array(tr, unit, ship_heading=np.mod(-beta, 2 * np.pi), speed=self._table_speeds,
                             orders=self.orders, energy_tolerance=1.0)[0]
        return k  # (r, n, U, β, ω): direction 0 − ψ = β

    def _tabulate(self, variance: np.ndarray, refine: int | None) -> None:
        n_t, n_p, n_w, n_d = variance.shape
        step = 2 * np.pi / n_d
        if n_d < 2 or not np.allclose(np.diff(self.direction), step, rtol=0, atol=1e-6):
            raise InputError(f"the spectral forecast's directions must be a uniform grid over the full circle; got "
                             f"{n_d} directions {np.round(np.rad2deg(self.direction), 3).tolist()} [deg, going-to]")
        from ..statistics import prepare_transfer

        tr = prepare_transfer(self.transfers)
        outside = (self.omega < tr.omega.min()) | (self.omega > tr.omega.max())
        lost = float(variance[:, :, outside].sum()) / max(float(variance.sum()), 1e-300)
        if lost > ENERGY_TOLERANCE:
            warnings.warn(f"{100 * lost:.3g} % of the wave variance of the spectral forecast at the corridor's points "
                          f"lies outside the transfers' frequency range [{tr.omega.min():.3g}, {tr.omega.max():.3g}] "
                          f"rad/s, where the responses are taken as zero", SeakeepWarning, stacklevel=4)
        p, self.psi_exact = _refinement(step, tr.heading, refine)
        n = n_d * p
        self.refine, self.psi_step = p, step / p
        beta0 = float(tr.heading[0])
        self._psi0 = float(self.direction[0]) - beta0
        k = self._kernel(tr, beta0 + np.arange(n) * self.psi_step)  # (r, o, U, n, ω)
        n_r, n_o, n_u = k.shape[:3]
        # columns ordered (speed, response, order), the layout detail() reads
        k_hat = np.conj(np.fft.rfft(k, axis=3)).transpose(3, 4, 2, 0, 1).reshape(n // 2 + 1, n_w, -1)  # (q, ω, c)
        q = np.arange(n // 2 + 1) % n_d
        flat = variance.reshape(n_t * n_p, n_w, n_d)
        table = np.empty((n_t * n_p, n, n_u * n_r * n_o))
        for a in range(0, flat.shape[0], BLOCK):
            v_hat = np.ascontiguousarray(np.fft.fft(flat[a:a + BLOCK], axis=2)[:, :, q].transpose(2, 0, 1))  # (q,s,ω)
            m_hat = np.ascontiguousarray(np.matmul(v_hat, k_hat).transpose(1, 2, 0))  # (s, c, q): BLAS per mode q
            table[a:a + BLOCK] = np.fft.irfft(m_hat, n=n, axis=2).transpose(0, 2, 1)
        np.maximum(table, 0.0, out=table)  # moments are ≥ 0; the FFT leaves rounding of either sign
        self._table = table.reshape(n_t, n_p, n, n_u * n_r * n_o)
        self._shape = (n_u, n_r, n_o)

    # -- evaluation -----------------------------------------------------------------------------------------
    def sea(self, edge_ids, t) -> tuple[dict, np.ndarray]:
        """{"spectrum": (Hs [m], Tp [s], mean θ [rad])} at segments ``edge_ids`` and times ``t`` [s], and inside.

        Hs from the blended m0, the mean direction from the blended variance-weighted unit vectors, Tp linear.
        """
        ids, t = self._broadcast(edge_ids, t)
        point = self._point[ids]
        i, w, inside = self._time_weights(t)
        hs, tp, d = self._bulk
        blend = lambda x: (1 - w) * x[i, point] + w * x[i + 1, point]  # noqa: E731
        m0 = blend(hs**2)
        c, s = blend(hs**2 * np.cos(d)), blend(hs**2 * np.sin(d))
        return {"spectrum": (np.sqrt(m0), blend(tp), np.mod(np.arctan2(s, c), 2 * np.pi))}, inside

    def moments_at(self, edge_ids, t) -> np.ndarray:
        """Moments (..., speed, response, order) [SI²·(rad/s)^n] of segments at ``t``: bilinear in (time, ψ)."""
        ids, t = self._broadcast(edge_ids, t)
        point = self._point[ids]
        i, w, _ = self._time_weights(t)
        x = np.mod(self.segments.heading[ids] - self._psi0, 2 * np.pi) / self.psi_step
        n = self._table.shape[2]
        l0 = np.floor(x).astype(np.int64) % n
        f = (x - np.floor(x))[..., None]
        l1 = (l0 + 1) % n
        w = w[..., None]
        tab = self._table
        m = ((1 - w) * ((1 - f) * tab[i, point, l0] + f * tab[i, point, l1])
             + w * ((1 - f) * tab[i + 1, point, l0] + f * tab[i + 1, point, l1]))
        return m.reshape(*m.shape[:-1], *self._shape)

    def _moments(self, edge_ids, t):
        sea, inside = self.sea(edge_ids, t)
        return self.moments_at(edge_ids, t), sea, inside

    # -- the re-check's direct path ---------------------------------------------------------------------------
    def _direct_seas(self, lat, lon, times):
        from ..metocean import spectra_along_track

        times = np.asarray(times, dtype="datetime64[s]")[None, :]
        return spectra_along_track(self.forecast, lat, lon, times, max_site_distance=self.max_site_distance,
                                   max_gap=np.median(np.diff(self.time_grid)) * 1.5)

    def direct_utilisation(self, lat, lon, times, psi, speeds) -> np.ndarray:
        """Utilisation (leg, speed) [-] by the direct path: the spectrum at the leg's midpoint interpolated at its
        time (:func:`~seakeep_core.metocean.spectra_along_track`), ``response_moments`` at the leg's heading and
        ``speeds`` [m/s], every criterion; no ψ grid, no table."""
        from ._recheck import utilisation_in

        lat, lon = np.atleast_1d(np.asarray(lat, dtype=float)), np.atleast_1d(np.asarray(lon, dtype=float))
        track = self._direct_seas(lat, lon, times)
        out = np.empty((lat.size, len(speeds)))
        for k in range(lat.size):
            out[k] = utilisation_in(self, _Sea(track.omega, track.direction, track.variance_at(k)[0]), psi[k], speeds)
        return out

    def imo_closed(self, lat, lon, times, psi) -> np.ndarray:
        """(point, speed) bool: an IMO zone closes the speed at the spectrum met (read directly)."""
        if self.imo is None:
            return np.zeros((np.size(lat), self.speeds.size), dtype=bool)
        track = self._direct_seas(np.atleast_1d(lat), np.atleast_1d(lon), times)
        variance = np.stack([track.variance_at(k)[0] for k in range(np.size(lat))])
        return self._imo_points({"spectrum": spectral_bulk(track.omega, track.direction, variance)}, psi)
