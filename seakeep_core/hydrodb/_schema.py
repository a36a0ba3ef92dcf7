"""The seakeep hydrodynamic-database schema: names, dimensions, units and a builder.

Radiation coefficients are functions of the frequency of oscillation (the encounter frequency
when the ship has speed), on the ``omega`` coordinate; excitation is a function of the absolute
wave frequency ``omega`` and the wave heading. All arrays are per unit wave amplitude, SI, with
complex amplitudes in the e^{+iωt} convention (DESIGN.md §2).
"""

from __future__ import annotations

import itertools

import numpy as np
import xarray as xr

from ..conventions import DOFS

#: variable name → (dims, units, long_name)
VARIABLES: dict[str, tuple[tuple[str, ...], str, str]] = {
    "added_mass": (("speed", "omega", "influenced_dof", "radiating_dof"), "kg, kg·m, kg·m²",
                   "added mass A(ω) (units by DOF pair)"),
    "radiation_damping": (("speed", "omega", "influenced_dof", "radiating_dof"),
                          "N·s/m, N·s, N·m·s/rad", "radiation damping B(ω) (units by DOF pair)"),
    "excitation": (("speed", "omega", "heading", "influenced_dof"), "N/m, N·m/m",
                   "wave excitation force per unit wave amplitude, e^{+iωt}"),
    "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), "N/m, N, N·m/rad",
                              "hydrostatic restoring matrix C"),
    "added_mass_inf": (("speed", "influenced_dof", "radiating_dof"), "kg, kg·m, kg·m²",
                       "infinite-frequency added mass A(∞)"),
    "added_mass_zero": (("speed", "influenced_dof", "radiating_dof"), "kg, kg·m, kg·m²",
                        "zero-frequency added mass A(0)"),
    "froude_krylov": (("speed", "omega", "heading", "influenced_dof"), "N/m, N·m/m",
                      "Froude–Krylov force per unit wave amplitude, e^{+iωt}"),
    "diffraction": (("speed", "omega", "heading", "influenced_dof"), "N/m, N·m/m",
                    "diffraction force per unit wave amplitude, e^{+iωt}"),
    "mass_matrix": (("influenced_dof", "radiating_dof"), "kg, kg·m, kg·m²",
                    "rigid-body mass matrix stored with the database (about the reference point)"),
}
REQUIRED = ("added_mass", "radiation_damping", "excitation", "hydrostatic_stiffness")
COORDINATES: dict[str, tuple[str, str]] = {
    "omega": ("rad/s", "wave circular frequency (frequency of oscillation for radiation)"),
    "heading": ("rad", "wave propagation direction relative to the ship's x-axis (0 = following)"),
    "speed": ("m/s", "ship forward speed"),
    "influenced_dof": ("", "influenced degree of freedom"),
    "radiating_dof": ("", "radiating degree of freedom"),
}
#: Attributes describing the hull, in SI (m, m², m³; points in ship axes).
HULL_ATTRIBUTES = ("lpp", "beam", "draft", "displacement_volume", "waterplane_area",
                   "center_of_buoyancy", "center_of_flotation")
#: Optional leading dimension of every variable: several loading drafts in one database. Its
#: coordinate ``draft`` [m] replaces the scalar ``draft`` attribute; hull particulars that vary
#: with draft may then be stored as variables with a leading ``draft`` dimension.
DRAFT_DIM = "draft"
DRAFT_COORDINATE = ("m", "loading draft (keel to waterline) of each set of coefficients")
#: Optional leading condition dimensions, in this order (any subset): draft [m], trim by the stern
#: (draft aft − draft forward) [m] and water depth [m]; each replaces the scalar attribute of that name.
CONDITION_DIMS = (DRAFT_DIM, "trim", "water_depth")
CONDITION_COORDINATES: dict[str, tuple[str, str]] = {
    DRAFT_DIM: DRAFT_COORDINATE,
    "trim": ("m", "trim by the stern (draft aft - draft forward) of each set of coefficients"),
    "water_depth": ("m", "water depth of each set of coefficients"),
}
#: Version of the on-disk layout written by :meth:`HydroDB.to_netcdf` (global attribute ``seakeep_schema``).
SCHEMA_VERSION = 1


def allowed_dims(name: str) -> tuple[tuple[str, ...], ...]:
    """The dims a schema variable may have: its own, preceded by any subset of :data:`CONDITION_DIMS` in order."""
    dims = VARIABLES[name][0]
    subsets = [c for n in range(len(CONDITION_DIMS) + 1) for c in itertools.combinations(CONDITION_DIMS, n)]
    return tuple((*lead, *dims) for lead in subsets)


def build_dataset(*, omega, heading, added_mass, radiation_damping, excitation, hydrostatic_stiffness,
                  speed=(0.0,), rho=1025.0, g=9.81, water_depth=np.inf, reference_point=(0.0, 0.0, 0.0),
                  source=None, extra=None, **attributes) -> xr.Dataset:
    """Assemble a Dataset in the seakeep schema from plain numpy arrays.

    Parameters
    ----------
    omega : array_like, shape (n_omega,)
        Frequencies [rad/s].
    heading : array_like, shape (n_heading,)
        Wave headings [rad] (propagation relative to the ship's x-axis).
    added_mass, radiation_damping : array_like, shape ([n_speed,] n_omega, 6, 6)
        [influenced, radiating] coefficients in SI.
    excitation : array_like, shape ([n_speed,] n_omega, n_heading, 6)
        Complex excitation per unit wave amplitude, e^{+iωt} convention.
    hydrostatic_stiffness : array_like, shape (6, 6)
        Restoring matrix [N/m, N, N·m/rad].
    speed : array_like, shape (n_speed,)
        Forward speeds [m/s]; a leading speed axis may be omitted for a single speed.
    rho, g, water_depth : float
        Water density [kg/m³], gravity [m/s²], depth [m] (``inf`` = deep water).
    reference_point : sequence of 3 floats
        Point [m, ship axes] about which moments and rotations are defined.
    source : dict, optional
        Provenance (``engine``, ``file``, …) stored as ``source_*`` attributes.
    extra : dict of name → array, optional
        Optional schema variables (``added_mass_inf``, ``froude_krylov``, ``mass_matrix``, …).
    **attributes
        Hull particulars (``lpp``, ``beam``, ``draft``, ``displacement_volume``, …) in SI.
    """
    speed = np.atleast_1d(np.asarray(speed, dtype=float))
    arrays = {"added_mass": added_mass, "radiation_damping": radiation_damping,
              "excitation": excitation, "hydrostatic_stiffness": hydrostatic_stiffness, **(extra or {})}
    data_vars = {}
    for name, value in arrays.items():
        if value is None:
            continue
        dims = VARIABLES[name][0]
        value = np.asarray(value)
        if dims[0] == "speed" and value.ndim == len(dims) - 1:
            value = np.broadcast_to(value, (speed.size, *value.shape)).copy()
        data_vars[name] = (dims, value, {"units": VARIABLES[name][1], "long_name": VARIABLES[name][2]})
    coords = {
        "omega": np.asarray(omega, dtype=float), "heading": np.asarray(heading, dtype=float),
        "speed": speed, "influenced_dof": list(DOFS), "radiating_dof": list(DOFS),
    }
    ds = xr.Dataset(data_vars, coords=coords)
    for name, (units, long_name) in COORDINATES.items():
        ds[name].attrs.update(units=units, long_name=long_name)
    ds.attrs.update(rho=float(rho), g=float(g), water_depth=float(water_depth),
                    reference_point=np.asarray(reference_point, dtype=float))
    for key, value in (source or {}).items():
        ds.attrs[f"source_{key}"] = str(value)
    for key, value in attributes.items():
        if value is not None:
            ds.attrs[key] = np.asarray(value, dtype=float) if np.ndim(value) else float(value)
    return ds
