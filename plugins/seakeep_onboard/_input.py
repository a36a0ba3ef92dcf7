"""Validate what the bridge enters (form or JSON) and turn it into a sea state and a ship position.

Nautical edge: directions typed on the page are compass degrees — the waves' *coming-from*
direction and the ship's course, both clockwise from true North. The waves become seakeep's
propagation direction θ through :mod:`seakeep_core.conventions` (a swell from the west, 270°,
travels east, θ = 0); the course stays a true course in radians, as the polar takes it.
"""

from __future__ import annotations

import math
from pathlib import Path

import attrs
import numpy as np

import seakeep_core as sk

#: Accepted ranges of the typed numbers: name → (low, high, inclusive low, units, what).
LIMITS = {
    "hs_m": (0.01, 30.0, True, "m", "significant wave height"),
    "tp_s": (1.0, 30.0, True, "s", "peak period"),
    "from_deg": (-360.0, 360.0, True, "deg", "direction the waves come from (true)"),
    "spreading_s": (0.5, 100.0, True, "-", "cos-2s spreading exponent s"),
    "course_deg": (-360.0, 360.0, True, "deg", "ship's course (true)"),
    "speed_kn": (0.0, 60.0, True, "kn", "ship's speed"),
}
DEFAULT_SPREADING = {"sea": 10.0, "swell": 50.0}


class FieldError(sk.InputError):
    """One entered value is wrong; :attr:`field` names the form field (and the JSON key)."""

    def __init__(self, field: str, value, expected: str):
        self.field = field
        super().__init__(f"{field}: got {value!r}; expected {expected}")


@attrs.frozen
class Request:
    """A validated sea-state update.

    Parameters
    ----------
    sea_state : seakeep_core.SeaState
        The sea state to evaluate the polar in.
    description : dict
        What was entered, in edge units, for the page and the JSON answer.
    course : float or None
        Ship's true course [rad, clockwise from North], for the marker.
    speed : float or None
        Ship speed [m/s], for the marker.
    """

    sea_state: object
    description: dict
    course: float | None
    speed: float | None


def _number(data: dict, field: str, kind: str, *, required: bool) -> float | None:
    raw = data.get(field)
    if raw is None or (isinstance(raw, str) and not raw.strip()):
        if required:
            raise FieldError(field, raw, f"a number ({LIMITS[kind][4]} [{LIMITS[kind][3]}])")
        return None
    if isinstance(raw, bool):
        raise FieldError(field, raw, "a number, not true/false")
    try:
        value = float(raw)
    except (TypeError, ValueError):
        raise FieldError(field, raw, f"a number ({LIMITS[kind][4]} [{LIMITS[kind][3]}])") from None
    low, high, closed, units, what = LIMITS[kind]
    if not math.isfinite(value) or value > high or value < low or (value == low and not closed):
        bound = ">=" if closed else ">"
        raise FieldError(field, raw, f"{what} {bound} {low:g} and <= {high:g} {units}")
    return value


def _component(data: dict, prefix: str, *, required: bool):
    hs = _number(data, f"{prefix}_hs_m", "hs_m", required=required)
    if hs is None:
        for key in ("tp_s", "from_deg", "spreading_s"):
            if data.get(f"{prefix}_{key}") not in (None, ""):
                raise FieldError(f"{prefix}_hs_m", data.get(f"{prefix}_hs_m"),
                                 f"a {prefix} height, since {prefix}_{key} is given")
        return None, None
    tp = _number(data, f"{prefix}_tp_s", "tp_s", required=True)
    from_deg = _number(data, f"{prefix}_from_deg", "from_deg", required=True)
    s = _number(data, f"{prefix}_spreading_s", "spreading_s", required=False) or DEFAULT_SPREADING[prefix]
    spectrum = sk.spectrum("jonswap", hs=hs, tp=tp)
    theta = float(sk.conventions.direction_from_wave_from_deg(from_deg))
    component = (spectrum, theta, sk.spreading("cos2s", s=s))
    return component, {"hs_m": hs, "tp_s": tp, "from_deg": from_deg % 360.0, "spreading_s": s}


def spectrum_path(folder: Path | None, name) -> Path:
    """The measured-spectrum file ``name`` inside ``folder``; anything outside it is refused."""
    if folder is None:
        raise FieldError("spectrum_file", name, "no spectra folder: start the server with --spectra DIR")
    if not isinstance(name, str) or not name.strip():
        raise FieldError("spectrum_file", name, "a file name inside the spectra folder")
    root = folder.resolve()
    path = (root / name).resolve()
    if not path.is_relative_to(root):
        raise FieldError("spectrum_file", name, f"a file inside the spectra folder {root} (paths outside it "
                         "are refused)")
    if not path.is_file():
        raise FieldError("spectrum_file", name, f"an existing file in the spectra folder {root}")
    return path


def _measured(folder: Path | None, name):
    path = spectrum_path(folder, name)
    try:
        sea = sk.SeaState.from_wavespectra(sk.read_spectra(path))
    except sk.SeakeepError as exc:
        raise FieldError("spectrum_file", name, f"a readable 2-D spectrum file ({exc})") from None
    if sea.is_batched:  # a record of several spectra: the latest one is the present sea
        sea = sea.select(sea.n_sea_states - 1)
    return sea, {"spectrum_file": str(path.relative_to(folder.resolve())), "hs_m": float(np.asarray(sea.hs))}


def parse_request(data, spectra_dir: Path | None = None) -> Request:
    """Validate a sea-state update (a form or a JSON object) into a :class:`Request`.

    Parameters
    ----------
    data : dict
        ``sea_hs_m``, ``sea_tp_s``, ``sea_from_deg``, ``sea_spreading_s`` (optional), the same with
        ``swell_`` (all optional), or ``spectrum_file`` (a name inside ``spectra_dir``) instead of
        the sea and swell; ``course_deg`` and ``speed_kn`` (optional) place the marker.
    spectra_dir : pathlib.Path, optional
        The folder measured spectra are picked from.

    Raises
    ------
    FieldError
        Naming the field, the value and what was expected.
    """
    if not isinstance(data, dict):
        raise FieldError("body", type(data).__name__, "a JSON object of field names to values")
    course = _number(data, "course_deg", "course_deg", required=False)
    speed = _number(data, "speed_kn", "speed_kn", required=False)
    description: dict = {}
    if data.get("spectrum_file") not in (None, ""):
        sea_state, description["measured"] = _measured(spectra_dir, data["spectrum_file"])
    else:
        sea, description["sea"] = _component(data, "sea", required=True)
        swell, swell_desc = _component(data, "swell", required=False)
        components = [sea] if swell is None else [sea, swell]
        if swell is not None:
            description["swell"] = swell_desc
        sea_state = sk.SeaState.from_components(components)
    if course is not None:
        description["course_deg"] = course % 360.0
    if speed is not None:
        description["speed_kn"] = speed
    return Request(sea_state=sea_state, description=description,
                   course=None if course is None else float(np.deg2rad(course % 360.0)),
                   speed=None if speed is None else float(sk.conventions.knots_to_ms(speed)))
