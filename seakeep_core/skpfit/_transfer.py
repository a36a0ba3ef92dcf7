"""SKP fits in dimensional form and as amplitude transfer functions for the statistics kernel."""

from __future__ import annotations

from collections.abc import Sequence

import attrs
import numpy as np
import xarray as xr

from ..errors import InputError
from ._fit import SkpCurve, fit_skp_curve
from ._forms import FORMS, check_form, scale, table_end_values
from ._frequency import encounter, wave_frequencies

_BRANCHES = ("low", "middle", "high")


@attrs.frozen(eq=False)
class SkpFit:
    """One fitted SKP curve of a response at one wave heading and speed.

    Attributes
    ----------
    curve : SkpCurve
        The non-dimensional fit against x = ωe √(L/g).
    form : str
        The Table 6.1 form (``heave``, ``pitch``, ``roll``, ``relative_motion``, ``acceleration``).
    length : float
        Ship length L [m] of the non-dimensional frequency.
    heading, speed : float
        Wave heading β [rad] (0 following) and ship speed U [m/s].
    g : float
        Gravity [m/s²].
    """

    curve: SkpCurve
    form: str
    length: float
    heading: float
    speed: float
    g: float = 9.81

    @property
    def goodness_of_fit(self) -> float:
        """Eq. 7.1 standard deviation of the fit in form units [-]."""
        return self.curve.goodness_of_fit

    def amplitude(self, omega) -> np.ndarray:
        """Response amplitude per unit wave amplitude at absolute wave frequencies ω [rad/s] (SI units).

        ωe(ω) is unique, so every ω gets the curve's value at its own |ωe| √(L/g); in following seas
        the three ω sharing one |ωe| share the form value (they differ by the scale factor k or ωe²).
        """
        omega = np.asarray(omega, dtype=float)
        we = encounter(omega, self.heading, self.speed, self.g)
        x = np.abs(we) * np.sqrt(self.length / self.g)
        return self.curve(x) * scale(self.form, omega, we, self.g)


def fit_skp(frequency, amplitude, *, form: str, length: float, heading: float, speed: float = 0.0,
            frequency_kind: str = "encounter", branch: str | None = None, end_x=None, end_values="table",
            g: float = 9.81) -> SkpFit:
    """Fit SKP's curve to measured response amplitudes at one heading and speed.

    Parameters
    ----------
    frequency : array_like
        Encounter frequencies |ωe| (``frequency_kind="encounter"``) or absolute wave frequencies ω
        (``"wave"``) [rad/s] of the measured points.
    amplitude : array_like
        Measured amplitudes per unit wave amplitude in SI (m/m; rad/m for pitch and roll; m/s²/m).
    form : str
        Table 6.1 form the fit is made in.
    length : float
        Ship length L [m] (x = ωe √(L/g)).
    heading : float
        Wave heading β [rad] (0 following, π head seas).
    speed : float
        Ship speed U [m/s].
    frequency_kind : {"encounter", "wave"}
        What ``frequency`` is.
    branch : {"low", "middle", "high"}, optional
        For pitch and roll forms (k needs ω) given encounter frequencies in following seas, which of
        the up to three ω per ωe the points belong to (see :func:`wave_frequencies`); required there.
    end_x : (float, float), optional
        x-coordinates of the end values to add below and above the points; ``None``: the first and
        last points are the end values, as in SKP's input.
    end_values : "table" or (float, float)
        End values added at ``end_x``: Table 6.1 (default) or given.
    g : float
        Gravity [m/s²].
    """
    form = check_form(form)
    if not (np.isfinite(length) and length > 0):
        raise InputError(f"length must be a finite ship length > 0 m, got {length!r}")
    if frequency_kind not in ("encounter", "wave"):
        raise InputError(f"frequency_kind must be 'encounter' or 'wave', got {frequency_kind!r}")
    f = np.asarray(frequency, dtype=float).ravel()
    y = np.asarray(amplitude, dtype=float).ravel()
    if f.shape != y.shape or f.size == 0:
        raise InputError(f"frequency and amplitude must be non-empty and of equal length, got {f.size} and {y.size}")
    if not (np.all(np.isfinite(f)) and np.all(f >= 0) and np.all(np.isfinite(y))):
        raise InputError("frequencies must be finite and >= 0 rad/s, amplitudes finite")
    if frequency_kind == "wave":
        omega, we = f, np.abs(encounter(f, heading, speed, g))
    else:
        we = f
        omega = _wave_frequency(f, heading, speed, g, branch) if form in ("pitch", "roll") else np.full_like(f, np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = scale(form, omega, we, g)
        ynd = np.where(s > 0, y / s, np.nan)
    if not np.all(np.isfinite(ynd)):
        raise InputError(f"the {form} form {FORMS[form][0]} is undefined at zero frequency: drop points with "
                         "ω = 0 or ωe = 0 (the end values stand for them)")
    x = we * np.sqrt(length / g)
    order = np.argsort(x, kind="stable")
    x, ynd = x[order], ynd[order]
    if end_x is not None:
        lo_x, hi_x = (float(v) for v in end_x)
        if not (0 <= lo_x < x[0] and hi_x > x[-1]):
            raise InputError(f"end_x = {end_x!r} must lie below and above the points' range "
                             f"x = {x[0]:.4g}-{x[-1]:.4g} (x = ωe√(L/g))")
        ends = table_end_values(form, heading) if isinstance(end_values, str) and end_values == "table" \
            else tuple(float(v) for v in end_values)
        x, ynd = np.concatenate([[lo_x], x, [hi_x]]), np.concatenate([[ends[0]], ynd, [ends[1]]])
    return SkpFit(fit_skp_curve(x, ynd), form, float(length), float(heading), float(speed), float(g))


def _wave_frequency(omega_e, heading, speed, g, branch) -> np.ndarray:
    roots = wave_frequencies(omega_e, heading, speed, g)
    count = np.sum(np.isfinite(roots), axis=-1)
    if np.all(count == 1):
        return roots[..., 0]
    if branch not in _BRANCHES:
        raise InputError(f"in following seas (heading {np.rad2deg(heading):.0f}°, speed {speed:g} m/s) one encounter "
                         f"frequency comes from up to three wave frequencies; the pitch/roll form needs k(ω), so give "
                         f"branch= one of {_BRANCHES} (or frequency_kind='wave' with the wave-maker frequencies)")
    pick = {"low": 0, "middle": 1, "high": 2}[branch]
    return np.where(count == 3, roots[..., pick], roots[..., 0])  # above g/(4U cos β) only the overtaking root


def skp_transfer(fits: Sequence[SkpFit], omega, *, label: str) -> xr.DataArray:
    """Amplitude transfer function |H|(ω, β, U) from SKP fits, one per (heading, speed).

    Parameters
    ----------
    fits : sequence of SkpFit
        One fit per combination of the headings and speeds (all of one form and length).
    omega : array_like
        Absolute wave frequencies [rad/s] of the transfer, increasing.
    label : str
        Response label for statistics and criteria.

    Returns
    -------
    xarray.DataArray
        Real amplitudes, dims (``omega``, ``heading``, ``speed``), usable by
        :func:`~seakeep_core.statistics.short_term` and the criteria. Amplitudes only: no phases, so it
        cannot be combined with other responses (SKP's limitation).
    """
    fits = list(fits)
    if not fits or not all(isinstance(f, SkpFit) for f in fits):
        raise InputError("fits must be a non-empty sequence of SkpFit")
    forms = {f.form for f in fits}
    if len(forms) > 1:
        raise InputError(f"fits mix forms {sorted(forms)}; one transfer holds one response")
    omega = np.asarray(omega, dtype=float)
    if omega.ndim != 1 or np.any(np.diff(omega) <= 0) or np.any(omega < 0):
        raise InputError("omega must be 1-D, >= 0 rad/s and strictly increasing")
    headings = np.unique([np.mod(f.heading, 2 * np.pi) for f in fits])
    speeds = np.unique([f.speed for f in fits])
    values = np.full((omega.size, headings.size, speeds.size), np.nan)
    for f in fits:
        i, j = np.searchsorted(headings, np.mod(f.heading, 2 * np.pi)), np.searchsorted(speeds, f.speed)
        if np.isfinite(values[0, i, j]):
            raise InputError(f"two fits at heading {np.rad2deg(f.heading):.4g}° and speed {f.speed:g} m/s")
        values[:, i, j] = f.amplitude(omega)
    missing = np.argwhere(~np.isfinite(values[0]))
    if missing.size:
        i, j = missing[0]
        raise InputError(f"no fit at heading {np.rad2deg(headings[i]):.4g}°, speed {speeds[j]:g} m/s; give one per "
                         "combination of headings and speeds")
    form = forms.pop()
    return xr.DataArray(values, dims=("omega", "heading", "speed"),
                        coords={"omega": ("omega", omega, {"units": "rad/s"}),
                                "heading": ("heading", headings, {"units": "rad"}),
                                "speed": ("speed", speeds, {"units": "m/s"})},
                        attrs={"units": FORMS[form][1],
                               "long_name": f"SKP curve fit ({FORMS[form][0]}), amplitude only",
                               "label": label, "statistic": "amplitude", "g": fits[0].g, "water_depth": np.inf,
                               "phases": "none (amplitudes only)"})
