"""Polar diagrams: the maximum normalised response of a criteria pack over ship headings × speeds.

For one sea state the moments of every response at every (heading, speed) cell come from one call of
the statistics kernel (:func:`~seakeep_core.statistics.response_moments`) on a prepared transfer; each
criterion turns its response's moments into a utilisation (statistic / allowable as Hs / Hs_limit,
:meth:`Criterion.utilisation`), and the polar keeps the largest (seed 000, "Display of results": the
"maximum normalised response"), the criterion that gives it, and a traffic-light status.
"""

from __future__ import annotations

import attrs
import numpy as np
import xarray as xr

from ..conventions import course_deg_true, ms_to_knots
from ..criteria._units import SI_UNITS, dimension_of, parse_units
from ..errors import InputError
from ..statistics import moment_array
from ._imo import ImoGuidance, zone_arrays
from ._inputs import (
    REFERENCES,
    criteria_of,
    headings_of,
    internal_headings,
    sea_state_of,
    speeds_of,
    transfer_of,
    units_of,
    wave_from_of,
)

#: status codes of a cell
GREEN, AMBER, RED = 0, 1, 2
STATUS_MEANINGS = "green amber red"


def status_of(utilisation, amber_from: float = 0.75) -> np.ndarray:
    """Status per cell [int8]: 0 green (u < ``amber_from``), 1 amber (``amber_from`` ≤ u ≤ 1), 2 red (u > 1)."""
    u = np.asarray(utilisation, dtype=float)
    return np.where(u > 1.0, RED, np.where(u >= amber_from, AMBER, GREEN)).astype(np.int8)


def check_amber(amber_from) -> float:
    """``amber_from`` as a float in (0, 1]."""
    if isinstance(amber_from, bool) or not isinstance(amber_from, int | float) or not 0 < amber_from <= 1:
        raise InputError(f"amber_from must be a number in (0, 1] (fraction of the allowable), got {amber_from!r}")
    return float(amber_from)


def utilisations(tr, criteria, index, sea_state, psi, speeds, energy_tolerance, *, statistics: bool = False):
    """Utilisation [-] per criterion, (criterion, ship_heading, speed[, sea_state]), from one kernel call.

    With ``statistics=True`` returns ``(utilisation, statistic)``, the statistic [SI] of the same shape; for
    amplitude kinds (statistic ∝ Hs) it is utilisation × allowable × margin (the criterion contract), so only
    the probability kinds evaluate their statistic again.
    """
    orders = sorted({n for c in criteria for n in c.required_orders})
    m, _, _, _, _, batched = moment_array(tr, sea_state, ship_heading=psi, speed=speeds, orders=orders,
                                          energy_tolerance=energy_tolerance)  # (response, order, U, ψ, s)
    m = np.ascontiguousarray(m.transpose(0, 1, 3, 2, 4) if batched else m[..., 0].transpose(0, 1, 3, 2))
    # (response, order, ψ, U, [s]): contiguous per criterion
    per = [{n: m[r, k] for k, n in enumerate(orders)} for r in index]
    util = np.stack([c.utilisation(mc, check=False) for c, mc in zip(criteria, per, strict=True)])  # kernel moments
    if not statistics:
        return util
    stat = [u * c.allowable * c.safety_margin if c.allowable_dimensions[0] == "response" else
            c.statistic(mc, check=False)
            for c, u, mc in zip(criteria, util, per, strict=True)]
    return util, np.stack(stat)


def criterion_coords(criteria, response_units: dict) -> dict:
    """Coordinates along ``criterion``: SI allowable, margin, SI units of the statistic and report units/scale."""
    units, report, scale = [], [], []
    for c in criteria:
        dims = c.allowable_dimensions[0]
        si = SI_UNITS.get(dims) if dims != "response" else (
            c.response_units or response_units.get(c.response, ""))
        si = SI_UNITS.get(dimension_of(si), si) if si else ""
        units.append(si)
        edge = c.units if c.units and dimension_of(c.units) == dimension_of(si) else si
        report.append(edge)
        scale.append(1.0 / parse_units(edge, where=f"criterion {c.key!r}")[1] if dimension_of(edge) else 1.0)
    effective = [c.allowable * c.safety_margin if c.allowable_dimensions[0] == "response" else c.allowable
                 for c in criteria]
    return {"allowable": ("criterion", [c.allowable for c in criteria], {"long_name": "allowable value (SI)"}),
            "effective_allowable": ("criterion", effective, {
                "long_name": "allowable the statistic is compared with (SI; amplitude kinds: allowable × margin)"}),
            "safety_margin": ("criterion", [c.safety_margin for c in criteria]),
            "criterion_units": ("criterion", np.asarray(units, dtype=str)),
            "report_units": ("criterion", np.asarray(report, dtype=str)),
            "report_scale": ("criterion", np.asarray(scale), {"long_name": "factor from SI to report units"})}


def polar(transfers, pack, sea_state, *, speeds, ship_headings=None, reference: str = "waves",
          amber_from: float = 0.75, course: float | None = None, present_speed: float | None = None,
          wave_from: float | None = None, imo: ImoGuidance | None = None, energy_tolerance: float = 1e-3) -> xr.Dataset:
    """Polar diagram of the maximum normalised response of ``pack`` in one sea state.

    Parameters
    ----------
    transfers : prepared transfer, xarray.DataArray, list of DataArray or mapping label → DataArray
        Response transfer functions per unit wave amplitude (``Response.transfer(motions)``), over
        the full circle of wave headings and at every polar speed. Pass
        ``seakeep_core.prepare_transfer(list_of_transfers)`` when the polar is redrawn for new sea
        states: the preparation is then done once.
    pack : CriteriaPack, Criterion or list of Criterion
        The criteria; each names its response by label (missing ones are named in the error).
    sea_state : SeaState, wavespectra-style xarray.Dataset or path of a spectra file
        One sea state: parametric components (sea + swell with spreading) or a measured 2-D spectrum.
    speeds : array_like
        Ship speeds [m/s] (the polar's radius); each must be one of the transfers' speeds.
    ship_headings : array_like, optional
        Polar angles [rad] in ``reference`` (default every 5° over 360°).
    reference : {"waves", "north"}
        ``"waves"``: angles clockwise from the course into the reference waves (0 head seas, π
        following seas); ``"north"``: true courses clockwise from North.
    amber_from : float
        Utilisation [-] from which a cell is amber (default 0.75, seed 000's 75 % margin); above 1 red.
    course, present_speed : float, optional
        The ship's present true course [rad, clockwise from North] and speed [m/s], marked on plots.
    wave_from : float, optional
        Direction the reference waves come from [rad true]; default the mean direction of the component
        with the largest Hs (parametric sea states) or the peak direction (measured spectra).
    imo : ImoGuidance, optional
        Ship length, roll period and tolerance bands of the IMO MSC.1/Circ.1228 zones.
    energy_tolerance : float
        Warn when more than this fraction of the wave variance lies outside the transfers' frequencies.

    Returns
    -------
    xarray.Dataset
        Dims (``ship_heading`` [rad], ``speed`` [m/s], ``criterion``) with coordinates ``heading_deg``,
        ``course_deg`` (true course), ``psi`` (internal heading, CCW from east), ``speed_kn`` and
        variables ``utilisation`` [-], ``governing`` (criterion id), ``per_criterion`` [-] and
        ``status`` (0 green, 1 amber, 2 red); with ``imo``, the boolean zones ``imo_surf_riding``,
        ``imo_high_wave_attack``, ``imo_synchronous_roll``, ``imo_parametric_roll`` and
        ``imo_encounter_period`` [s] per wave system (:func:`imo_zones`). Attributes: ``reference``,
        ``wave_from_deg``, ``amber_from``, ``hs`` [m] and, when given, ``present_heading_deg`` (in the
        polar's frame), ``present_course_deg`` and ``present_speed_kn``.

    Raises
    ------
    InputError
        Criteria naming responses the transfers lack, speeds not in the transfers, headings the
        transfers do not cover, or a batch of several sea states.
    """
    prepared = prepare_polar(transfers, pack, speeds=speeds, ship_headings=ship_headings, reference=reference,
                             amber_from=amber_from, imo=imo, energy_tolerance=energy_tolerance)
    return prepared(sea_state, course=course, present_speed=present_speed, wave_from=wave_from)


def prepare_polar(transfers, pack, *, speeds, ship_headings=None, reference: str = "waves",
                  amber_from: float = 0.75, imo: ImoGuidance | None = None,
                  energy_tolerance: float = 1e-3) -> PreparedPolar:
    """Check and prepare everything of a polar that does not depend on the sea state (arguments of :func:`polar`).

    Returns a :class:`PreparedPolar`; calling it with a sea state gives the polar Dataset. Onboard, where the
    RAOs and criteria are fixed and the sea state changes, this does the validation and the |H|² pass once.
    """
    tr = transfer_of(transfers)
    criteria, index, provenance = criteria_of(pack, tr)
    if reference not in REFERENCES:
        raise InputError(f"reference must be one of {REFERENCES}, got {reference!r}")
    if imo is not None and not isinstance(imo, ImoGuidance):
        raise InputError(f"imo must be an ImoGuidance, got {type(imo).__name__}")
    return PreparedPolar(tr, tuple(criteria), tuple(index), headings_of(ship_headings), speeds_of(speeds, tr),
                         reference, check_amber(amber_from), imo, float(energy_tolerance),
                         criterion_coords(criteria, units_of(transfers, tr)), provenance)


@attrs.frozen(eq=False)
class PreparedPolar:
    """A polar ready for sea states (from :func:`prepare_polar`): ``prepared(sea_state, ...)`` → Dataset."""

    transfer: object
    criteria: tuple
    index: tuple
    angles: np.ndarray
    speeds: np.ndarray
    reference: str
    amber_from: float
    imo: ImoGuidance | None
    energy_tolerance: float
    criterion_coords: dict
    provenance: dict

    def __call__(self, sea_state, *, course: float | None = None, present_speed: float | None = None,
                 wave_from: float | None = None) -> xr.Dataset:
        """The polar Dataset in ``sea_state`` (one sea state; ``course``, ``present_speed``, ``wave_from`` as for
        :func:`polar`)."""
        sea = sea_state_of(sea_state)
        if np.ndim(sea.variance) == 3:
            if np.shape(sea.variance)[0] != 1:
                raise InputError(f"polar takes one sea state, got a batch of {np.shape(sea.variance)[0]}; use "
                                 "weather_windows for a forecast, or SeaState.select(i)")
            sea = sea.select(0)
        wave_from_ = wave_from_of(wave_from, sea)
        psi = internal_headings(self.angles, self.reference, wave_from_)
        per, stat = utilisations(self.transfer, self.criteria, self.index, sea, psi, self.speeds,
                                 self.energy_tolerance, statistics=True)
        attrs_ = {**self.provenance, "reference": self.reference, "wave_from_deg": float(np.rad2deg(wave_from_)),
                  "amber_from": self.amber_from, "hs": float(4.0 * np.sqrt(np.sum(sea.variance)))}
        if course is not None:
            present = np.mod(course - (wave_from_ if self.reference == "waves" else 0.0), 2 * np.pi)
            attrs_["present_heading_deg"] = float(np.rad2deg(present))
            attrs_["present_course_deg"] = float(np.rad2deg(np.mod(course, 2 * np.pi)))
        if present_speed is not None:
            attrs_["present_speed_kn"] = float(ms_to_knots(present_speed))
        zones = zone_arrays(self.imo, sea, psi, self.speeds) if self.imo is not None else None
        return _dataset(self, per, stat, psi, attrs_, zones)


def _dataset(prepared, per, stat, psi, attrs_, zones) -> xr.Dataset:
    keys = [c.key for c in prepared.criteria]
    utilisation = per.max(axis=0)
    governing = np.where(utilisation > 0, np.asarray(keys)[np.argmax(per, axis=0)], "none")
    convention = ("clockwise from the course into the reference waves (0 head seas, 180 following)"
                  if prepared.reference == "waves" else "true course, clockwise from North")
    cell, angles, speeds = ("ship_heading", "speed"), prepared.angles, prepared.speeds
    data = {
        "utilisation": (cell, utilisation, {"units": "1", "long_name": "maximum normalised response "
                                            "(statistic / allowable over all criteria)"}),
        "governing": (cell, governing.astype(str), {"long_name": "governing criterion"}),
        "per_criterion": (("criterion", *cell), per, {"units": "1", "long_name": "utilisation per criterion"}),
        "statistic": (("criterion", *cell), stat, {"long_name": "statistic of each criterion (SI, units in "
                                                   "criterion_units)"}),
        "status": (cell, status_of(utilisation, prepared.amber_from), {
            "long_name": "status (green below amber_from, amber up to 1, red above)",
            "flag_values": np.array([0, 1, 2], dtype=np.int8), "flag_meanings": STATUS_MEANINGS})}
    coords = {
        "ship_heading": ("ship_heading", angles, {"units": "rad", "long_name": f"ship heading, {convention}"}),
        "heading_deg": ("ship_heading", np.rad2deg(angles), {"units": "degree",
                                                             "long_name": f"ship heading, {convention}"}),
        "course_deg": ("ship_heading", course_deg_true(psi), {"units": "degree", "long_name": "true course"}),
        "psi": ("ship_heading", psi, {"units": "rad", "long_name": "ship heading, CCW from east"}),
        "speed": ("speed", speeds, {"units": "m/s", "long_name": "ship speed"}),
        "speed_kn": ("speed", ms_to_knots(speeds), {"units": "knot", "long_name": "ship speed"}),
        "criterion": ("criterion", np.asarray(keys, dtype=str)),
        "criterion_response": ("criterion", np.asarray([c.response for c in prepared.criteria], dtype=str)),
        **prepared.criterion_coords}
    if zones is not None:
        data.update(zones["data_vars"])
        coords.update(zones["coords"])
        attrs_.update(zones["attrs"])
    return xr.Dataset(data, coords=coords, attrs=attrs_)
