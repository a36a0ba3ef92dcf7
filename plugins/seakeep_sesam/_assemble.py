"""Put one body condition of a decoded G-file on a sorted (ω, heading) grid, in SI units.

Result cases are mapped through WDRESREF (IWRES → direction, frequency), never by assuming an
order (formats.md §2.3). Directions are wrapped to [0, 2π); two directions that coincide after
wrapping (0 and 2π, −π and π) must carry the same data and are merged. Conventions: Wadam writes
x(t) = Re{X e^{+iωt}} with phases relative to the wave crest at the origin and directions of
propagation relative to +x, the same as seakeep's (checked in tests/plugins/sesam/), so only units
change here.
"""

from __future__ import annotations

import warnings

import attrs
import numpy as np

from seakeep_core import HydroDBError, SeakeepWarning
from seakeep_core.parsing import UnitSystem, infer_units

from ._gfile import FREQUENCY_DEPENDENT, MATRIX_TYPES, TIME, GFile

#: relative tolerance when checking that duplicated directions carry the same data
DUPLICATE_RTOL = 1e-5


@attrs.frozen(eq=False)
class GFileArrays:
    """One body condition of a G-file on a sorted grid, SI units, seakeep conventions.

    Attributes
    ----------
    omega : ndarray (n_omega,)
        Wave frequencies [rad/s], increasing.
    heading : ndarray (n_heading,)
        Wave headings [rad] in [0, 2π), increasing (propagation relative to +x).
    matrices : dict
        Name → SI array: ``added_mass`` and ``radiation_damping`` (n_omega, 6, 6) [kg, kg·m, kg·m²;
        N·s/m, N·s, N·m·s]; ``mass_matrix``, ``viscous_damping``, ``hydrostatic_stiffness``,
        ``mooring_stiffness`` (6, 6), each only when in the file.
    excitation, motion : ndarray (n_omega, n_heading, 6) complex or None
        Wave excitation [N/m, N·m/m] and motion RAOs [m/m, rad/m], e^{+iωt}.
    mean_drift : ndarray (n_omega, n_heading, 6) or None
        Mean drift force [N/m², N·m/m²] (W2MDRIFT).
    horizontal_drift : ndarray (n_omega, n_heading, 3) or None
        Horizontal mean drift Fx, Fy [N/m²], Mz [N·m/m²] (W2HDRIFT).
    rho, g, water_depth : float
        [kg/m³], [m/s²], [m] (``inf`` for deep water).
    body : dict
        ``mass`` [kg], ``volume`` [m³], ``cog`` and ``cob`` (3,) [m, file axes], ``clenb`` [m].
    units : UnitSystem
        The file's units.
    ibcond, ibody : int
        Internal body-condition and external body numbers.
    producer : str
        Program that wrote the file.
    """

    omega: np.ndarray
    heading: np.ndarray
    matrices: dict
    excitation: np.ndarray | None
    motion: np.ndarray | None
    mean_drift: np.ndarray | None
    horizontal_drift: np.ndarray | None
    rho: float
    g: float
    water_depth: float
    body: dict
    units: UnitSystem
    ibcond: int
    ibody: int
    producer: str


def _select_condition(gf: GFile, body: int | None, condition: int | None) -> tuple[int, int]:
    conditions = dict(gf.conditions)
    if not conditions:  # no WBODCON: take the conditions used by the result records, body = condition
        used = {key[0] for recs in gf.vectors.values() for key in recs} | {k[1] for k in gf.matrices}
        conditions = {ib: (ib, None) for ib in sorted(used)}
    if condition is not None:
        if condition not in conditions:
            raise HydroDBError(f"{gf.path}: no body condition IBCOND = {condition}; the file has "
                               f"{sorted(conditions)}")
        return condition, conditions[condition][0]
    choice = [ib for ib, (ibody, _) in conditions.items() if body is None or ibody == body]
    if len(choice) != 1:
        listing = ", ".join(f"IBCOND {ib} (body {ibody})" for ib, (ibody, _) in conditions.items())
        what = f"body {body}" if body is not None else "the file"
        raise HydroDBError(f"{gf.path}: {what} has {len(choice)} body conditions ({listing or 'none'}); "
                           "choose one with condition= (IBCOND) or body= (IBODY)")
    return choice[0], conditions[choice[0]][0]


#: directions closer than this [rad] after wrapping are one heading (files hold 7–9 digits)
DIRECTION_ATOL = 1e-6


def _wrap(direction: float) -> float:
    """Direction [rad] in [0, 2π); values within DIRECTION_ATOL below 2π become 0."""
    wrapped = float(np.mod(direction, 2 * np.pi))
    return 0.0 if wrapped > 2 * np.pi - DIRECTION_ATOL else wrapped


def _grid(gf: GFile):
    freq_cases = {iw: c for iw, c in gf.cases.items() if c.omega is not None and c.direction is not None}
    if not freq_cases:
        n_time = sum(1 for c in gf.cases.values() if c.time is not None)
        kind = f"time-domain results only ({n_time} cases with IREFTY = {TIME})" if n_time else "no result cases"
        raise HydroDBError(f"{gf.path}: WDRESREF defines {kind}; a hydrodynamic database needs "
                           "frequency-domain results (direction and frequency per result case)")
    omegas = np.unique([c.omega for c in freq_cases.values()])
    wrapped = {iw: _wrap(c.direction) for iw, c in freq_cases.items()}
    headings = []
    for value in sorted(wrapped.values()):
        if not headings or value - headings[-1] > DIRECTION_ATOL:
            headings.append(value)
    headings = np.array(headings)
    index = {iw: (int(np.searchsorted(omegas, c.omega)), int(np.argmin(np.abs(headings - wrapped[iw]))))
             for iw, c in freq_cases.items()}
    return omegas, headings, index


def _gather(gf: GFile, name: str, records: dict, ibcond: int, index: dict, omegas, headings, width: int):
    """Fill (n_omega, n_heading, width) from records keyed (IBCOND, IWRES); None if there are none."""
    mine = {iw: rec for (ib, iw), rec in records.items() if ib == ibcond}
    if not mine:
        return None
    out = np.full((omegas.size, headings.size, width), np.nan + 0j)
    origin = np.full((omegas.size, headings.size), -1)
    for iw, (value, line) in mine.items():
        if iw not in index:
            raise HydroDBError(f"{gf.path}, record {name} at line {line}: result case IWRES = {iw} is not a "
                               "frequency-domain case defined by WDRESREF")
        i, j = index[iw]
        if origin[i, j] >= 0:
            if not np.allclose(out[i, j], value, rtol=DUPLICATE_RTOL, atol=DUPLICATE_RTOL * np.abs(value).max()):
                raise HydroDBError(f"{gf.path}, record {name} at line {line}: directions that coincide after "
                                   f"wrapping to [0, 360) deg ({np.rad2deg(headings[j]):g} deg) carry different "
                                   f"data (first at line {origin[i, j]})")
            continue
        out[i, j], origin[i, j] = value, line
    missing = np.argwhere(origin < 0)
    if missing.size:
        i, j = missing[0]
        raise HydroDBError(f"{gf.path}: {name} for IBCOND {ibcond} is missing at period "
                           f"{2 * np.pi / omegas[i]:.6g} s (omega {omegas[i]:.6g} rad/s), heading "
                           f"{np.rad2deg(headings[j]):.6g} deg ({len(missing)} of {origin.size} cases missing)")
    return out


def _matrices(gf: GFile, ibcond: int, omegas) -> dict:
    out = {}
    for (imtyp, ibi, ibj), entries in gf.matrices.items():
        if ibi != ibcond or ibj != ibcond:
            if ibcond in (ibi, ibj):
                warnings.warn(f"{gf.path}: {MATRIX_TYPES[imtyp]} coupling between body conditions {ibi} and "
                              f"{ibj} is dropped (a seakeep database holds one rigid body)", SeakeepWarning,
                              stacklevel=4)
            continue
        if imtyp in FREQUENCY_DEPENDENT:
            mats = np.full((omegas.size, 6, 6), np.nan)
            for iwres, mat, line in entries:
                case = gf.cases.get(iwres)
                i = int(np.searchsorted(omegas, case.omega)) if case and case.omega is not None else omegas.size
                if i >= omegas.size or omegas[i] != case.omega:
                    raise HydroDBError(f"{gf.path}, record W1MATRIX at line {line}: {MATRIX_TYPES[imtyp]} refers "
                                       f"to result case IWRES = {iwres}, which is not a frequency-domain case of "
                                       "WDRESREF")
                if not np.isnan(mats[i, 0, 0]) and not np.allclose(mats[i], mat):
                    raise HydroDBError(f"{gf.path}, record W1MATRIX at line {line}: second, different "
                                       f"{MATRIX_TYPES[imtyp]} matrix at omega {case.omega:.6g} rad/s")
                mats[i] = mat
            missing = np.flatnonzero(np.isnan(mats[:, 0, 0]))
            if missing.size:
                raise HydroDBError(f"{gf.path}: W1MATRIX {MATRIX_TYPES[imtyp]} (IMTYP {imtyp}) is missing at "
                                   f"period {2 * np.pi / omegas[missing[0]]:.6g} s ({missing.size} of {omegas.size} "
                                   "frequencies missing)")
        else:
            if len(entries) != 1:
                raise HydroDBError(f"{gf.path}, record W1MATRIX at line {entries[1][2]}: {len(entries)} "
                                   f"{MATRIX_TYPES[imtyp]} matrices (IMTYP {imtyp}) for IBCOND {ibcond}, expected 1")
            mats = entries[0][1]
        out[imtyp] = mats
    return out


def gfile_arrays(gf: GFile, *, body: int | None = None, condition: int | None = None,
                 length_unit_m: float | None = None, mass_unit_kg: float | None = None) -> GFileArrays:
    """Arrays of one body condition on a sorted grid, converted to SI.

    Parameters
    ----------
    gf : GFile
        From :func:`seakeep_sesam.read_gfile`.
    body : int, optional
        External body number IBODY (WBODCON); needed when the file has several bodies.
    condition : int, optional
        Internal body-condition number IBCOND; needed when a body has several conditions.
    length_unit_m, mass_unit_kg : float, optional
        Sizes of the file's length unit [m] and mass unit [kg]; inferred from g and ρ when omitted.

    Returns
    -------
    GFileArrays
    """
    units = infer_units(gf.g, gf.rho, where=f"{gf.path}, record WGLOBDEF", length_unit_m=length_unit_m,
                        mass_unit_kg=mass_unit_kg)
    ibcond, ibody = _select_condition(gf, body, condition)
    omegas, headings, index = _grid(gf)
    raw = _matrices(gf, ibcond, omegas)
    names = {11: "mass_matrix", 12: "added_mass", 21: "radiation_damping", 22: "viscous_damping",
             31: "hydrostatic_stiffness", 32: "mooring_stiffness"}
    matrices = {names[k]: v * units.matrix_factor() for k, v in raw.items()}
    vec = {name: _gather(gf, name, gf.vectors[name], ibcond, index, omegas, headings, 6) for name in gf.vectors}
    drift = {name: _gather(gf, name, gf.drift[name], ibcond, index, omegas, headings, n)
             for name, n in (("W2MDRIFT", 6), ("W2HDRIFT", 3))}
    length = units.length_m
    wbody = gf.bodies.get(ibcond)
    body_si = {}
    if wbody is not None:
        if not np.allclose(wbody["t"], np.eye(4), atol=1e-6):
            warnings.warn(f"{gf.path}, record WBODY at line {wbody['line']}: the body transformation matrix is "
                          "not the identity; positions and results are taken as written", SeakeepWarning,
                          stacklevel=2)
        body_si = {"mass": wbody["bmass"] * units.mass_kg, "volume": wbody["vol"] * length**3,
                   "cog": np.array([wbody["xcg"], wbody["ycg"], wbody["zcg"]]) * length,
                   "cob": np.array([wbody["xcb"], wbody["ycb"], wbody["zcb"]]) * length,
                   "clenb": wbody["clenb"] * length}
    hdrift = drift["W2HDRIFT"]
    return GFileArrays(
        omega=omegas, heading=headings, matrices=matrices,
        excitation=None if vec["W1EXFORC"] is None else vec["W1EXFORC"] * units.force_factor(),
        motion=None if vec["W1MOTION"] is None else vec["W1MOTION"] * units.motion_factor(),
        mean_drift=None if drift["W2MDRIFT"] is None else drift["W2MDRIFT"].real * units.drift_factor(),
        horizontal_drift=None if hdrift is None else hdrift.real * units.drift_factor()[[0, 1, 5]],
        rho=units.density(gf.rho), g=gf.g * length, water_depth=gf.water_depth * length, body=body_si,
        units=units, ibcond=ibcond, ibody=ibody, producer=gf.producer)
