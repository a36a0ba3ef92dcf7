"""IMO MSC.1/Circ.1228 (2007) dangerous zones on a polar grid (reference/criteria.md §3).

For each wave system (Hs, wave period T_W, direction) and each cell (ship heading, speed V) the
encounter angle α is 0 in head seas and π in following seas, and the encounter period is the
deep-water Doppler relation

    T_E = 2π / |ω + ω² V cos α / g|,   ω = 2π / T_W,

of which the Circular's nomogram T_E = 3 T_W² / (3 T_W + V cos α) (V in knots) is the approximation
2π·0.5144/g ≈ 1/3. ω + ω² V cos α / g changes sign in following seas faster than the waves, so T_E is
taken in absolute value (T_E → ∞ where the ship rides with the waves). Zones (each band a parameter of
:class:`ImoGuidance`):

* surf-riding / broaching-to (§4.2.1): 135° < α < 225° and V > 1.8 √L knots (L in m);
* successive high-wave attack (§4.2.2): λ = g T_W²/2π > 0.8 L, Hs > 0.04 L and 1.8 ≤ T_E/T_W ≤ 3.0;
* synchronous rolling (§4.2.3.1): T_E ≈ T_R (band on T_E/T_R, default 0.9–1.1);
* parametric rolling (§4.2.3.2): T_E ≈ T_R or T_E ≈ T_R/2 (bands, default 0.9–1.1 and 0.45–0.55).

The Circular gives no number for "≈": the default bands are this module's choice (±10 %), to be set
per ship. A zone is flagged when any wave system puts the cell in it.
"""

from __future__ import annotations

import attrs
import numpy as np
import xarray as xr

from ..conventions import KNOT
from ..errors import InputError

ZONES = ("imo_surf_riding", "imo_high_wave_attack", "imo_synchronous_roll", "imo_parametric_roll")
PERIOD_KINDS = ("tp", "t1", "tz")


def _positive(instance, attribute, value):
    if value is not None and not (np.isfinite(value) and value > 0):
        raise InputError(f"ImoGuidance: {attribute.name} must be finite and > 0, got {value!r}")


def _band(instance, attribute, value):
    lo, hi = value
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 <= lo < hi):
        raise InputError(f"ImoGuidance: {attribute.name} must be a (low, high) pair with 0 <= low < high, got "
                         f"{value!r}")


def _pair(value) -> tuple[float, float]:
    try:
        lo, hi = value
        return float(lo), float(hi)
    except (TypeError, ValueError):
        raise InputError(f"ImoGuidance: expected a (low, high) pair, got {value!r}") from None


@attrs.frozen(kw_only=True)
class ImoGuidance:
    """The ship data and tolerance bands of the IMO MSC.1/Circ.1228 zones (module doc).

    Parameters
    ----------
    ship_length : float
        Ship length L [m].
    roll_period : float, optional
        Natural roll period T_R [s]; without it the two rolling zones are not evaluated (all False).
        :meth:`from_motions` takes it from a MotionRAO's natural periods.
    surf_riding_speed : float
        Factor c of the surf-riding speed c √L [kn, L in m] (Circ.1228 §4.2.1: 1.8).
    surf_riding_sector : (float, float)
        Encounter angles [rad] bounding the surf-riding sector (default 135°–225°, open interval).
    high_wave_length_ratio, high_wave_height_ratio : float
        λ/L and Hs/L above which successive high-wave attack is considered (0.8 and 0.04, §4.2.2).
    high_wave_period_ratio : (float, float)
        Band of T_E/T_W of the successive-high-wave zone (1.8–3.0, §4.2.2).
    synchronous_band : (float, float)
        Band of T_E/T_R of synchronous rolling (default 0.9–1.1; the Circular says "nearly equal").
    parametric_bands : tuple of (float, float)
        Bands of T_E/T_R of parametric rolling (default 0.9–1.1 and 0.45–0.55: T_E ≈ T_R, T_E ≈ T_R/2).
    wave_period : {"tp", "t1", "tz"}
        Which spectral period is the observed wave period T_W of a wave system (default the peak period).
    g : float
        Gravity [m/s²].
    """

    ship_length: float = attrs.field(converter=float, validator=_positive)
    roll_period: float | None = attrs.field(default=None, validator=_positive)
    surf_riding_speed: float = attrs.field(default=1.8, converter=float, validator=_positive)
    surf_riding_sector: tuple[float, float] = attrs.field(default=(0.75 * np.pi, 1.25 * np.pi), converter=_pair,
                                                         validator=_band)
    high_wave_length_ratio: float = attrs.field(default=0.8, converter=float, validator=_positive)
    high_wave_height_ratio: float = attrs.field(default=0.04, converter=float, validator=_positive)
    high_wave_period_ratio: tuple[float, float] = attrs.field(default=(1.8, 3.0), converter=_pair, validator=_band)
    synchronous_band: tuple[float, float] = attrs.field(default=(0.9, 1.1), converter=_pair, validator=_band)
    parametric_bands: tuple = attrs.field(default=((0.9, 1.1), (0.45, 0.55)),
                                          converter=lambda bands: tuple(_pair(b) for b in bands))
    wave_period: str = attrs.field(default="tp", validator=attrs.validators.in_(PERIOD_KINDS))
    g: float = attrs.field(default=9.81, converter=float, validator=_positive)

    @classmethod
    def from_motions(cls, motions, ship_length: float, **bands) -> ImoGuidance:
        """Guidance with the roll period from ``motions.natural_periods["roll"]`` [s] (a MotionRAO)."""
        periods = getattr(motions, "natural_periods", None) or {}
        if "roll" not in periods:
            raise InputError(f"motions have no natural roll period (natural_periods: {sorted(periods)}); pass "
                             "ImoGuidance(roll_period=...)")
        return cls(ship_length=ship_length, roll_period=float(periods["roll"]), **bands)

    @property
    def surf_speed(self) -> float:
        """Speed [m/s] above which surf-riding may occur: c √L knots."""
        return self.surf_riding_speed * np.sqrt(self.ship_length) * KNOT


def encounter_period(wave_period, encounter_angle, speed, g: float = 9.81):
    """Encounter period T_E [s] of deep-water waves of period T_W [s] at angle α [rad] (0 head seas), V [m/s].

    ``inf`` where the ship moves with the waves' phase speed (ω_e = 0). Arguments broadcast.
    """
    omega = 2 * np.pi / np.asarray(wave_period, dtype=float)
    omega_e = np.abs(omega + omega**2 * np.asarray(speed, dtype=float) * np.cos(encounter_angle) / g)
    with np.errstate(divide="ignore"):
        return np.where(omega_e > 0, 2 * np.pi / np.where(omega_e > 0, omega_e, 1.0), np.inf)


def wave_systems(sea_state, period: str = "tp") -> list[tuple[float, float, float]]:
    """(Hs [m], T_W [s], θ [rad] propagation direction) of each wave system of a sea state.

    Parametric sea states (``SeaState.from_components``) give one system per component from their
    parameters; a measured spectrum is one system: Hs = 4√m0, the period from its frequency spectrum and
    the peak direction.
    """
    p = getattr(sea_state, "parameters", None) or {}
    n = 0
    while f"direction_{n}" in p:
        n += 1
    keys = [("hs", period, "direction")] if n == 0 else [(f"hs_{i}", f"{period}_{i}", f"direction_{i}")
                                                           for i in range(n)]
    if all(k in p for key in keys for k in key):
        return [(float(p[h]), float(p[t]), float(p[d])) for h, t, d in keys]
    from ._inputs import dominant_direction

    omega = np.asarray(sea_state.omega, dtype=float)
    per_w = np.asarray(sea_state.variance, dtype=float).reshape(-1, omega.size, np.size(sea_state.direction))
    per_w = per_w.sum(axis=(0, 2))
    m = [float(np.sum(per_w * omega**k)) for k in (0, 1, 2)]
    if m[0] <= 0:
        raise InputError("the sea state holds no wave energy")
    if period == "tp":
        tw = 2 * np.pi / omega[int(np.argmax(per_w / np.gradient(omega)))]
    else:
        tw = 2 * np.pi * (m[0] / m[1] if period == "t1" else np.sqrt(m[0] / m[2]))
    return [(4 * np.sqrt(m[0]), float(tw), dominant_direction(sea_state))]


def imo_zones(guidance: ImoGuidance, sea_state, psi, speeds, *, dims=("ship_heading", "speed")) -> xr.Dataset:
    """Boolean IMO zones over (ship heading ψ [rad, CCW from east], speed [m/s]) cells in a sea state.

    Returns a Dataset with the boolean variables of :data:`ZONES` over ``dims``, ``imo_encounter_period``
    [s] over (``wave_system``, *dims) and the wave systems' Hs, period and direction.
    """
    return xr.Dataset(**zone_arrays(guidance, sea_state, psi, speeds, dims=dims))


def _system_zones(guidance: ImoGuidance, hs, tw, theta, psi, v) -> tuple[dict, np.ndarray]:
    """Zones (bool per :data:`ZONES`) and encounter period [s] of one wave system; all arguments broadcast.

    ``hs`` [m], ``tw`` wave period [s], ``theta`` propagation direction and ``psi`` ship heading [rad, CCW from
    East], ``v`` speed [m/s].
    """
    L, g = guidance.ship_length, guidance.g
    hs, tw = np.asarray(hs, dtype=float), np.asarray(tw, dtype=float)
    alpha = np.mod(np.pi - (np.asarray(theta) - np.asarray(psi)), 2 * np.pi)  # encounter angle: 0 head seas
    te = encounter_period(tw, alpha, v, g)
    lo, hi = guidance.surf_riding_sector
    zones = {"imo_surf_riding": (alpha > lo) & (alpha < hi) & (np.asarray(v) > guidance.surf_speed)}
    long_high = (g * tw**2 / (2 * np.pi) > guidance.high_wave_length_ratio * L) & (hs > guidance.high_wave_height_ratio
                                                                                   * L)
    lo, hi = guidance.high_wave_period_ratio
    zones["imo_high_wave_attack"] = long_high & (te / tw >= lo) & (te / tw <= hi)
    sync = np.zeros(np.shape(te), dtype=bool)
    para = np.zeros(np.shape(te), dtype=bool)
    if guidance.roll_period is not None:
        ratio = te / guidance.roll_period
        lo, hi = guidance.synchronous_band
        sync = (ratio >= lo) & (ratio <= hi)
        for lo, hi in guidance.parametric_bands:
            para = para | ((ratio >= lo) & (ratio <= hi))
    zones["imo_synchronous_roll"], zones["imo_parametric_roll"] = sync, para
    return zones, te


def zone_masks(guidance: ImoGuidance, hs, tw, theta, psi, v) -> np.ndarray:
    """True where any zone of one wave system covers the cell; arguments broadcast (see :func:`_system_zones`)."""
    if not isinstance(guidance, ImoGuidance):
        raise InputError(f"imo must be an ImoGuidance, got {type(guidance).__name__}")
    zones, _ = _system_zones(guidance, hs, tw, theta, psi, v)
    return np.logical_or.reduce([np.asarray(z) for z in zones.values()])


def zone_arrays(guidance: ImoGuidance, sea_state, psi, speeds, *, dims=("ship_heading", "speed")) -> dict:
    """What :func:`imo_zones` returns, as ``{"data_vars", "coords", "attrs"}`` for one Dataset constructor."""
    if not isinstance(guidance, ImoGuidance):
        raise InputError(f"imo must be an ImoGuidance, got {type(guidance).__name__}")
    psi = np.asarray(psi, dtype=float)[:, None]
    v = np.asarray(speeds, dtype=float)[None, :]
    shape = (psi.shape[0], v.shape[1])
    systems = wave_systems(sea_state, guidance.wave_period)
    zones = {z: np.zeros(shape, dtype=bool) for z in ZONES}
    periods = []
    for hs, tw, theta in systems:
        found, te = _system_zones(guidance, hs, tw, theta, psi, v)
        periods.append(np.broadcast_to(te, shape))
        for z in ZONES:
            zones[z] |= np.broadcast_to(found[z], shape)
    L = guidance.ship_length
    names = {"imo_surf_riding": "surf-riding / broaching-to zone (MSC.1/Circ.1228 4.2.1)",
             "imo_high_wave_attack": "successive high-wave attack zone (MSC.1/Circ.1228 4.2.2)",
             "imo_synchronous_roll": "synchronous rolling zone (MSC.1/Circ.1228 4.2.3.1)",
             "imo_parametric_roll": "parametric rolling zone (MSC.1/Circ.1228 4.2.3.2)"}
    data = {z: (dims, zones[z], {"long_name": names[z]}) for z in ZONES}
    data["imo_encounter_period"] = (("wave_system", *dims), np.stack(periods),
                                    {"units": "s", "long_name": "encounter period of each wave system"})
    attrs_ = {"imo_ship_length": L, "imo_roll_period": guidance.roll_period or np.nan,
              "imo_wave_period": guidance.wave_period}
    coords = {"wave_system": ("wave_system", np.arange(len(systems))),
              "wave_system_hs": ("wave_system", [s[0] for s in systems], {"units": "m"}),
              "wave_system_period": ("wave_system", [s[1] for s in systems], {"units": "s"}),
              "wave_system_direction": ("wave_system", [s[2] for s in systems],
                                        {"units": "rad", "long_name": "propagation direction, CCW from east"})}
    return {"data_vars": data, "coords": coords, "attrs": attrs_}
