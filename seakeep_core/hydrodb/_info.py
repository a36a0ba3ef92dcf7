"""A readable summary of a hydro database for ``seakeep hydro info``: ranges, variables, hydrostatics."""

from __future__ import annotations

import numpy as np

_PARTICULARS = (("lpp", "Lpp", "m"), ("beam", "beam", "m"), ("draft", "draft", "m"), ("depth", "depth", "m"),
                ("displacement_volume", "displaced volume", "m³"), ("waterplane_area", "waterplane area", "m²"),
                ("center_of_buoyancy", "centre of buoyancy (x, y, z)", "m"),
                ("center_of_flotation", "centre of flotation (x, y)", "m"))


def _fmt(value) -> str:
    arr = np.atleast_1d(np.asarray(value, dtype=float))
    text = ", ".join(f"{v:.6g}" for v in arr)
    return text if arr.size == 1 else f"({text})"


def _range(values, scale: float = 1.0, unit: str = "") -> str:
    v = np.asarray(values, dtype=float) * scale
    if v.size == 0:
        return "none"
    if v.size == 1:
        return f"{v[0]:.4g} {unit}".rstrip()
    steps = np.diff(v)
    spacing = (f"every {steps[0]:.4g}" if np.allclose(steps, steps[0], rtol=1e-6)
               else f"steps {steps.min():.3g} to {steps.max():.3g}")
    return f"{v.size} values, {v[0]:.4g} to {v[-1]:.4g} {unit} ({spacing})"


def describe_hydrodb(db) -> list[str]:
    """Lines describing a :class:`HydroDB`: grids, environment, variables with units, hydrostatics.

    Parameters
    ----------
    db : HydroDB
        An opened database.

    Returns
    -------
    list of str
        Human-readable lines (SI units; headings also in degrees, ω also as periods).
    """
    ds = db.dataset
    omega = np.asarray(ds["omega"].values, dtype=float)
    lines = [repr(db), "grids:"]
    lines.append(f"  omega: {_range(omega, unit='rad/s')}")
    positive = omega[omega > 0]
    if positive.size:
        lines.append(f"    periods {2 * np.pi / positive.max():.3g} to {2 * np.pi / positive.min():.3g} s; "
                     f"deep-water wavelengths {2 * np.pi * db.g / positive.max() ** 2:.3g} to "
                     f"{2 * np.pi * db.g / positive.min() ** 2:.4g} m")
    lines.append(f"  heading: {_range(ds['heading'].values, 180 / np.pi, 'deg')}")
    lines.append(f"  speed: {_range(ds['speed'].values, unit='m/s')}")
    lines.append("environment:")
    for key, unit in (("rho", "kg/m³"), ("g", "m/s²"), ("water_depth", "m")):
        if key in ds.attrs:
            lines.append(f"  {key} = {_fmt(ds.attrs[key])} {unit}")
    if "reference_point" in ds.attrs:
        lines.append(f"  reference point = {_fmt(ds.attrs['reference_point'])} m (ship axes)")
    lines.append("variables:")
    for name, var in ds.data_vars.items():
        units = var.attrs.get("units")
        lines.append(f"  {name} ({', '.join(var.dims)})" + (f" [{units}]" if units else ""))
    lines.append("hydrostatics:")
    for key, label, unit in _PARTICULARS:
        if key in ds.attrs:
            lines.append(f"  {label} = {_fmt(ds.attrs[key])} {unit}")
    if "hydrostatic_stiffness" in ds:
        c = ds["hydrostatic_stiffness"]
        for dof, unit in (("heave", "N/m"), ("roll", "N·m/rad"), ("pitch", "N·m/rad")):
            value = float(c.sel(influenced_dof=dof, radiating_dof=dof).values)
            lines.append(f"  C_{dof} = {value:.6g} {unit}")
        if "displacement_volume" in ds.attrs:
            rho_g_v = db.rho * db.g * float(ds.attrs["displacement_volume"])
            ref_z = float(np.asarray(ds.attrs.get("reference_point", [0, 0, 0]), dtype=float)[2])
            for dof, label in (("roll", "KM_T"), ("pitch", "KM_L")):
                value = float(c.sel(influenced_dof=dof, radiating_dof=dof).values)
                if ds.attrs.get("hydrostatics_gravity") == "excluded" and rho_g_v > 0:
                    lines.append(f"  {label} = {ref_z + value / rho_g_v:.6g} m above the keel "
                                 "(buoyancy stiffness only: GM = KM − KG of the loading condition)")
    sources = sorted(k for k in ds.attrs if k.startswith("source_"))
    if sources:
        lines.append("source:")
        lines += [f"  {key[7:]} = {ds.attrs[key]}" for key in sources]
    return lines
