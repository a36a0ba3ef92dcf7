"""The one module that owns seakeep's conventions (DESIGN.md §2).

Units are SI inside seakeep: m, s, kg, N, N·m, rad and rad/s (circular frequency).
Degrees, knots, g and Hz appear only at input/output edges, always with the unit in the
name (``heading_deg``, ``speed_kn``, ``acc_g``).

Axes are body-fixed: x forward (x = 0 at the aft perpendicular), y to port, z up (z = 0 at
the keel). Degrees of freedom 1–6 are surge, sway, heave, roll, pitch, yaw; rotations are
positive right-handed about x, y, z.

The wave heading β is the direction of wave *propagation* relative to the ship's x-axis,
counter-clockwise: 0 following seas, π/2 beam seas travelling towards port, π head seas.
Complex amplitudes follow x(t) = Re{X e^{+iωt}}; RAOs are per unit wave amplitude with the
phase relative to the wave crest at the reference point.
"""

from __future__ import annotations

import numpy as np

#: Names of the six rigid-body degrees of freedom, in order.
DOFS: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")
#: Degrees of freedom that change sign under a port/starboard mirror (y → −y).
ANTISYMMETRIC_DOFS: tuple[str, ...] = ("sway", "roll", "yaw")
#: Standard gravity [m/s²], used to convert accelerations to and from g at the edges.
STANDARD_GRAVITY = 9.80665
#: Default sea-water density [kg/m³].
SEAWATER_DENSITY = 1025.0
#: Default duration of a short-term sea state [s] (3 hours).
DEFAULT_DURATION = 10800.0
#: One nautical mile [m].
NAUTICAL_MILE = 1852.0
#: One knot [m/s].
KNOT = NAUTICAL_MILE / 3600.0


def deg_to_rad(angle_deg):
    """Convert an angle from degrees to radians."""
    return np.deg2rad(angle_deg)


def rad_to_deg(angle_rad):
    """Convert an angle from radians to degrees."""
    return np.rad2deg(angle_rad)


def knots_to_ms(speed_kn):
    """Convert a speed from knots to m/s."""
    return np.asarray(speed_kn, dtype=float) * KNOT


def ms_to_knots(speed_ms):
    """Convert a speed from m/s to knots."""
    return np.asarray(speed_ms, dtype=float) / KNOT


def wrap_angle(angle):
    """Wrap an angle [rad] into [0, 2π)."""
    return np.mod(angle, 2.0 * np.pi)


def wavenumber(omega, water_depth=np.inf, g=9.81):
    """Wave number k [rad/m] from the linear dispersion relation ω² = g k tanh(k h).

    Parameters
    ----------
    omega : array_like
        Wave circular frequency [rad/s], ≥ 0.
    water_depth : float
        Water depth h [m]; ``inf`` for deep water (k = ω²/g).
    g : float
        Acceleration of gravity [m/s²].

    Returns
    -------
    ndarray
        Wave number [rad/m], same shape as ``omega``. Solved by Newton iteration to machine
        precision from the Eckart (1952) starting value.
    """
    omega = np.asarray(omega, dtype=float)
    if np.any(omega < 0) or not np.all(np.isfinite(omega)):
        raise ValueError(f"wave frequencies must be finite and >= 0 rad/s, got {omega!r}")
    if not water_depth > 0:
        raise ValueError(f"water depth must be > 0 m (or inf), got {water_depth!r}")
    k_deep = omega**2 / g
    if np.isinf(water_depth):
        return k_deep
    h = float(water_depth)
    x0 = k_deep * h
    # Eckart's approximation, then Newton on f(x) = x tanh x − ω²h/g with x = k h.
    x = np.where(x0 > 0, x0 / np.sqrt(np.tanh(np.maximum(x0, 1e-300))), 0.0)
    for _ in range(50):
        t = np.tanh(x)
        f = x * t - x0
        df = t + x * (1.0 - t**2)
        step = np.where(df > 0, f / np.where(df > 0, df, 1.0), 0.0)
        x = x - step
        if np.all(np.abs(step) <= 1e-14 * np.maximum(x, 1.0)):
            break
    return x / h


def encounter_frequency(omega, heading, speed, water_depth=np.inf, g=9.81):
    """Encounter frequency ωe = ω − k U cos β [rad/s] (may be negative in following seas).

    Parameters
    ----------
    omega : array_like
        Absolute wave frequency ω [rad/s].
    heading : array_like
        Wave heading β [rad], propagation relative to the ship's x-axis (0 = following).
    speed : array_like
        Ship forward speed U [m/s] along +x.
    water_depth, g : float
        Water depth [m] and gravity [m/s²] for the dispersion relation.

    The arguments broadcast against each other with numpy rules.
    """
    k = wavenumber(omega, water_depth, g)
    return np.asarray(omega, dtype=float) - k * np.asarray(speed, dtype=float) * np.cos(heading)


def wave_phase_at(point_x, point_y, omega, heading, reference_point=(0.0, 0.0, 0.0), water_depth=np.inf,
                  g=9.81):
    """Complex incident-wave elevation at a horizontal point per unit amplitude at the reference point.

    With ζ(x, y, t) = Re{exp(i(ωt − k((x−x_r) cos β + (y−y_r) sin β)))}, the elevation at the point is
    exp(−i k (Δx cos β + Δy sin β)) relative to the crest at the reference point.
    """
    k = wavenumber(omega, water_depth, g)
    dx = np.asarray(point_x, dtype=float) - reference_point[0]
    dy = np.asarray(point_y, dtype=float) - reference_point[1]
    return np.exp(-1j * k * (dx * np.cos(heading) + dy * np.sin(heading)))


# -- nautical edges (DESIGN.md §5) ------------------------------------------------------------------
# Inside seakeep the earth frame has x east, y north; a ship heading ψ and a wave propagation direction θ
# are radians counter-clockwise from east (θ: where the waves travel *towards*). Ship's officers and
# met-ocean sources speak compass: a course clockwise from true North, waves by where they come *from*.
# These four helpers are the only place where the two meet.


def course_deg_true(psi):
    """True course [deg, clockwise from North, in [0, 360)] of a ship heading ψ [rad, CCW from east]."""
    return np.mod(90.0 - np.rad2deg(np.asarray(psi, dtype=float)), 360.0)


def heading_from_course_deg(course_deg):
    """Ship heading ψ [rad, CCW from east, in [0, 2π)] of a true course [deg, clockwise from North]."""
    return np.mod(np.deg2rad(90.0 - np.asarray(course_deg, dtype=float)), 2.0 * np.pi)


def wave_from_deg_true(theta):
    """Direction the waves come *from* [deg true, clockwise from North] of a propagation direction θ [rad].

    A swell travelling east (θ = 0) comes from the west: 270°.
    """
    return np.mod(270.0 - np.rad2deg(np.asarray(theta, dtype=float)), 360.0)


def direction_from_wave_from_deg(wave_from_deg):
    """Propagation direction θ [rad, CCW from east, in [0, 2π)] of waves coming from ``wave_from_deg`` [deg true]."""
    return np.mod(np.deg2rad(270.0 - np.asarray(wave_from_deg, dtype=float)), 2.0 * np.pi)
