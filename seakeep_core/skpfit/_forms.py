"""SKP's non-dimensional response forms (seed 001, Table 6.1) and their scale factors.

    response          form          low-frequency end   high-frequency end
    heave             z / A         1.0                 0
    pitch             θ / (k A)     |cos μ|             0
    roll              φ / (k A)     |sin μ|             0
    relative motion   r / A         0                   2 (as the scanned table reads)
    acceleration      a / (ωe² A)   1.0                 0

against x = ωe √(L/g) (eq. 6.1); A wave amplitude, k wave number, ωe encounter frequency, μ the
wave heading. The end values are what the first and last input points must carry (SKP's
"asymptotic values", at x-coordinates the user chooses).
"""

from __future__ import annotations

import numpy as np

from .._suggest import did_you_mean
from ..errors import InputError

#: form name → (description, units of the response, per unit wave amplitude as for every transfer)
FORMS = {
    "heave": ("z/A", "m"),
    "pitch": ("theta/(kA)", "rad"),
    "roll": ("phi/(kA)", "rad"),
    "relative_motion": ("r/A", "m"),
    "acceleration": ("a/(omega_e^2 A)", "m/s²"),
}


def check_form(form: str) -> str:
    """The form name, or :class:`InputError` listing the forms."""
    if form not in FORMS:
        raise InputError(f"unknown SKP form {form!r}{did_you_mean(form, FORMS)}; forms: {', '.join(FORMS)}")
    return form


def table_end_values(form: str, heading: float) -> tuple[float, float]:
    """(low, high) end values of Table 6.1 for ``form`` at wave heading ``heading`` [rad]."""
    check_form(form)
    return {"heave": (1.0, 0.0), "pitch": (abs(np.cos(heading)), 0.0), "roll": (abs(np.sin(heading)), 0.0),
            "relative_motion": (0.0, 2.0), "acceleration": (1.0, 0.0)}[form]


def scale(form: str, omega, omega_e, g: float = 9.81) -> np.ndarray:
    """Dimensional amplitude / form value: 1, k = ω²/g (deep water) or ωe² [rad/s]²."""
    omega, omega_e = np.asarray(omega, dtype=float), np.asarray(omega_e, dtype=float)
    if form in ("pitch", "roll"):
        return omega**2 / g
    if form == "acceleration":
        return omega_e**2
    return np.ones(np.broadcast(omega, omega_e).shape)
