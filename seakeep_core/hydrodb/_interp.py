"""Interpolation of a :class:`HydroDB` in frequency, heading, speed and draft; heading symmetry.

Rules (``docs/hydrodb.md`` §3):

* every variable is interpolated linearly along each requested axis, as
  ``(1 − t)·v[i] + t·v[i+1]`` so that grid points are reproduced exactly; complex variables
  (excitation) are thereby interpolated through their real and imaginary parts, never through
  amplitude and phase;
* headings are periodic over 2π: the interval from the last heading to the first + 2π is used
  when the database covers the full circle (that gap no wider than its widest interior spacing);
  a database confined to one side, 0–π, is first mirrored with :func:`expand_symmetric_headings`;
* nothing is extrapolated silently: a request outside the data raises :class:`HydroDBError`
  naming the axis, the requested and the available range, unless ``extrapolate=True``, which
  holds the end values constant (and bridges a heading gap by periodic linear interpolation);
* a database with a ``draft`` dimension is interpolated linearly in draft; one with a scalar
  ``draft`` attribute is only valid at that draft (within :data:`DRAFT_TOLERANCE`).
"""

from __future__ import annotations

import warnings

import numpy as np
import xarray as xr

from ..conventions import ANTISYMMETRIC_DOFS
from ..errors import HydroDBError, InputError, SeakeepWarning
from ._conditions import at_conditions, blend_along, hull_variables_to_attributes
from ._hydrodb import HydroDB
from ._schema import DRAFT_COORDINATE, DRAFT_DIM, HULL_ATTRIBUTES

TWO_PI = 2.0 * np.pi
#: A requested draft must match a database's scalar ``draft`` attribute to within this [m].
DRAFT_TOLERANCE = 1e-3
#: Requests this close to an end of an axis (relative to the axis span, or absolute [rad] for
#: headings) are snapped onto it rather than called extrapolation.
SNAP_RTOL = 1e-9
_UNITS = {"omega": "rad/s", "speed": "m/s", DRAFT_DIM: "m"}


def _where(ds: xr.Dataset) -> str:
    return str(ds.attrs.get("source_file", "<in-memory hydro database>"))


def _target(name: str, values, unit: str) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be a finite number or 1-D sequence [{unit}], got {values!r}")
    return arr


def _linear_weights(grid: np.ndarray, target: np.ndarray, dim: str, extrapolate: bool, where: str):
    """Indices ``i0, i1`` and weights ``t`` with value = (1 − t)·v[i0] + t·v[i1]."""
    unit = _UNITS.get(dim, "")
    if not np.all(np.isfinite(grid)):
        raise HydroDBError(f"{where}: the {dim} axis holds non-finite values {grid.tolist()}; store limits "
                           f"such as A(∞) in their own variables (added_mass_inf)")
    lo, hi = float(grid[0]), float(grid[-1])
    snap = SNAP_RTOL * max(hi - lo, abs(hi), 1.0)
    x = np.where(np.abs(target - lo) <= snap, lo, np.where(np.abs(target - hi) <= snap, hi, target))
    outside = (x < lo) | (x > hi)
    if np.any(outside) and not extrapolate:
        bad = target[outside]
        raise HydroDBError(
            f"{where}: {dim} = {bad.min():.6g}–{bad.max():.6g} {unit} requested, outside the database's "
            f"{dim} range {lo:.6g}–{hi:.6g} {unit}; pass extrapolate=True to hold the end values constant")
    x = np.clip(x, lo, hi)
    if grid.size == 1:
        zeros = np.zeros(x.size, dtype=int)
        return zeros, zeros, np.zeros(x.size)
    i0 = np.clip(np.searchsorted(grid, x, side="right") - 1, 0, grid.size - 2)
    t = (x - grid[i0]) / (grid[i0 + 1] - grid[i0])
    return i0, i0 + 1, t


# -- headings ---------------------------------------------------------------------------------------
def _one_sided(heading: np.ndarray, tol: float = 1e-9) -> bool:
    """All headings within [0, π] (port side) or within {0} ∪ [π, 2π) (starboard side)."""
    port = np.all(heading <= np.pi + tol)
    starboard = np.all((heading >= np.pi - tol) | (heading <= tol))
    return bool(port or starboard)


def _full_circle(heading: np.ndarray) -> bool:
    """Whether the wrap gap (last → first + 2π) is no wider than the widest interior spacing."""
    if heading.size < 2:
        return False
    gap = heading[0] + TWO_PI - heading[-1]
    return bool(gap <= np.max(np.diff(heading)) * (1.0 + 1e-6))


def _wrap(heading: np.ndarray) -> np.ndarray:
    """Headings [rad] wrapped into [0, 2π), values within SNAP_RTOL below 2π taken as 0."""
    x = np.mod(heading, TWO_PI)
    return np.where(np.abs(x - TWO_PI) <= SNAP_RTOL, 0.0, x)


def _heading_weights(grid: np.ndarray, target: np.ndarray, extrapolate: bool, where: str):
    x = _wrap(target)
    for end in (grid[0], grid[-1]):
        x = np.where(np.abs(x - end) <= SNAP_RTOL, end, x)
    in_gap = (x < grid[0]) | (x > grid[-1])
    if np.any(in_gap) and not (extrapolate or _full_circle(grid)):
        bad = np.rad2deg(x[in_gap])
        raise HydroDBError(
            f"{where}: heading = {bad.min():.6g}–{bad.max():.6g} deg requested, outside the database's "
            f"headings {np.rad2deg(grid[0]):.6g}–{np.rad2deg(grid[-1]):.6g} deg (not the full circle); "
            f"pass extrapolate=True to interpolate periodically across the gap")
    ext = np.concatenate([grid, [grid[0] + TWO_PI]])
    xe = np.where(x < grid[0], x + TWO_PI, x)
    i0 = np.clip(np.searchsorted(ext, xe, side="right") - 1, 0, ext.size - 2)
    t = (xe - ext[i0]) / (ext[i0 + 1] - ext[i0])
    return i0, np.where(i0 + 1 == grid.size, 0, i0 + 1), t, x


def _interp_heading(ds: xr.Dataset, heading: np.ndarray, extrapolate: bool) -> xr.Dataset:
    grid = ds["heading"].values
    target = _wrap(heading)
    outside = (target < grid[0] - SNAP_RTOL) | (target > grid[-1] + SNAP_RTOL)
    if np.any(outside) and _one_sided(grid):
        ds = expand_symmetric_headings(HydroDB(ds)).dataset
        grid = ds["heading"].values
    i0, i1, t, wrapped = _heading_weights(grid, heading, extrapolate, _where(ds))
    return blend_along(ds, "heading", i0, i1, t, wrapped)


# -- drafts -----------------------------------------------------------------------------------------
def _at_draft(ds: xr.Dataset, draft, extrapolate: bool) -> xr.Dataset:
    where = _where(ds)
    target = _target("draft", draft, "m")
    if DRAFT_DIM in ds.dims:
        i0, i1, t = _linear_weights(ds[DRAFT_DIM].values, target, DRAFT_DIM, extrapolate, where)
        out = blend_along(ds, DRAFT_DIM, i0, i1, t, target)
        if np.ndim(draft) == 0:
            out = out.isel({DRAFT_DIM: 0}, drop=True)
            out.attrs[DRAFT_DIM] = float(target[0])
            out = hull_variables_to_attributes(out)
        return out
    if DRAFT_DIM in ds.attrs:
        have = float(ds.attrs[DRAFT_DIM])
        if np.any(np.abs(target - have) > DRAFT_TOLERANCE):
            raise HydroDBError(
                f"{where}: draft {target.tolist()} m requested, but this database was computed at draft "
                f"{have:.6g} m only (tolerance {DRAFT_TOLERANCE} m); open a database for that draft or "
                f"combine several with concat_drafts")
        return ds
    warnings.warn(f"{where}: the hydro database records no draft; assuming it applies to draft "
                  f"{target.tolist()} m", SeakeepWarning, stacklevel=4)
    return ds


def concat_drafts(databases) -> HydroDB:
    """Stack single-draft databases into one with a leading ``draft`` dimension.

    Parameters
    ----------
    databases : sequence of HydroDB
        Each with a scalar ``draft`` attribute [m] and identical ``omega`` [rad/s], ``heading``
        [rad], ``speed`` [m/s] axes, variables, ``rho``, ``g``, ``water_depth`` and
        ``reference_point`` [m].

    Returns
    -------
    HydroDB
        Sorted by draft. Hull particulars that differ between drafts become variables with a
        leading ``draft`` dimension; equal ones stay attributes.
    """
    dbs = sorted(databases, key=lambda db: float(db.attr(DRAFT_DIM, np.nan)))
    if len(dbs) < 2:
        raise InputError(f"concat_drafts needs at least two databases, got {len(dbs)}")
    first = dbs[0].dataset
    for db in dbs:
        ds = db.dataset
        if DRAFT_DIM not in ds.attrs or DRAFT_DIM in ds.dims:
            raise HydroDBError(f"{_where(ds)}: concat_drafts needs a scalar draft attribute on every "
                               f"database")
        for axis in ("omega", "heading", "speed"):
            if not np.array_equal(ds[axis].values, first[axis].values):
                raise HydroDBError(f"{_where(ds)}: its {axis} axis differs from that of {_where(first)}; "
                                   f"interpolate both onto one grid first")
        if set(ds.data_vars) != set(first.data_vars):
            raise HydroDBError(f"{_where(ds)}: variables {sorted(ds.data_vars)} differ from "
                               f"{sorted(first.data_vars)} of {_where(first)}")
        for key in ("rho", "g", "water_depth", "reference_point"):
            if not np.array_equal(np.asarray(ds.attrs[key]), np.asarray(first.attrs[key])):
                raise HydroDBError(f"{_where(ds)}: attribute {key} = {ds.attrs[key]!r} differs from "
                                   f"{first.attrs[key]!r} of {_where(first)}")
    drafts = np.array([float(db.attr(DRAFT_DIM)) for db in dbs])
    if np.any(np.diff(drafts) <= 0):
        raise HydroDBError(f"concat_drafts: drafts must differ, got {drafts.tolist()} m")
    stripped = [db.dataset.drop_attrs(deep=False) for db in dbs]
    out = xr.concat(stripped, dim=DRAFT_DIM, data_vars="all", coords="minimal", join="exact")
    out = out.assign_coords({DRAFT_DIM: (DRAFT_DIM, drafts, dict(zip(("units", "long_name"),
                                                                     DRAFT_COORDINATE, strict=True)))})
    attrs = {}
    for key, value in first.attrs.items():
        if key == DRAFT_DIM:
            continue
        values = [db.dataset.attrs.get(key) for db in dbs]
        if all(np.array_equal(np.asarray(v), np.asarray(value)) for v in values):
            attrs[key] = value
        elif key in HULL_ATTRIBUTES:
            stacked = np.asarray(values, dtype=float)
            dims = (DRAFT_DIM,) if stacked.ndim == 1 else (DRAFT_DIM, f"{key}_component")
            out[key] = (dims, stacked, {"units": "m, m², m³ (SI)", "long_name": f"{key} at each draft"})
        else:
            attrs[key] = "; ".join(str(v) for v in values)
    out.attrs = attrs
    return HydroDB(out)


# -- symmetry ---------------------------------------------------------------------------------------
def _check_symmetric(ds: xr.Dataset, rtol: float) -> None:
    """Raise unless the database looks symmetric about the centreline (y = 0)."""
    where = _where(ds)
    anti = np.isin(ds["influenced_dof"].values, ANTISYMMETRIC_DOFS)
    y_ref = float(np.asarray(ds.attrs["reference_point"])[1])
    if abs(y_ref) > 1e-6 * max(1.0, float(ds.attrs.get("beam", 1.0))):
        raise HydroDBError(f"{where}: cannot mirror headings: the reference point is off the centreline "
                           f"(y = {y_ref:.6g} m)")
    for name in ("added_mass", "radiation_damping", "hydrostatic_stiffness"):
        m = np.abs(ds[name].values)
        diag = np.diagonal(m, axis1=-2, axis2=-1)
        if name != "hydrostatic_stiffness":  # largest over frequency (and speed)
            diag = diag.max(axis=tuple(range(diag.ndim - 1)))
        scale = np.sqrt(np.multiply.outer(diag, diag)) if diag.ndim == 1 else \
            np.sqrt(diag[..., :, None] * diag[..., None, :])
        mixed = anti[:, None] != anti[None, :]
        ratio = np.where(mixed & (scale > 0), m / np.where(scale > 0, scale, 1.0), 0.0)
        if np.max(ratio) > rtol:
            i, j = np.unravel_index(np.argmax(ratio), ratio.shape)[-2:]
            dofs = ds["influenced_dof"].values
            raise HydroDBError(
                f"{where}: cannot mirror headings: {name}[{dofs[i]}, {dofs[j]}] couples a symmetric and "
                f"an antisymmetric DOF ({np.max(ratio):.3g} of sqrt(M_ii·M_jj), tolerance {rtol}); the "
                f"hull is not symmetric about its centreline")
    heading = ds["heading"].values
    ends = np.isclose(heading, 0.0, atol=1e-9) | np.isclose(heading, np.pi, atol=1e-9)
    if np.any(ends):
        x = np.abs(ds["excitation"].transpose(..., "heading", "influenced_dof").values)
        for group in (("surge", "sway", "heave"), ("roll", "pitch", "yaw")):
            cols = np.isin(ds["influenced_dof"].values, group)
            scale = x[..., cols].max()
            bad = x[..., ends, :][..., cols & anti]
            if scale > 0 and bad.max() > rtol * scale:
                names = "/".join(g for g in group if g in ANTISYMMETRIC_DOFS)
                raise HydroDBError(
                    f"{where}: cannot mirror headings: the excitation of {names} in head or following "
                    f"seas is {bad.max() / scale:.3g} of the largest force/moment "
                    f"(tolerance {rtol}); the hull is not symmetric about its centreline")


#: Largest coupling between symmetric and antisymmetric DOFs (fraction of √(M_ii M_jj)) that still counts as a
#: port/starboard-symmetric hull when mirroring headings.
MIRROR_RTOL = 1e-2


def expand_symmetric_headings(db: HydroDB, *, rtol: float = MIRROR_RTOL) -> HydroDB:
    """Expand a one-sided (0–π) database to the full circle with port/starboard symmetry.

    For a hull symmetric about y = 0 the mirror y → −y maps heading β to 2π − β; surge, heave
    and pitch excitation are unchanged and sway, roll and yaw change sign; A, B and C are
    unchanged (their symmetric/antisymmetric couplings vanish, which is checked).

    Parameters
    ----------
    db : HydroDB
        Headings [rad] all within [0, π] (or all within {0} ∪ [π, 2π)), ends optional.
    rtol : float
        Tolerance [-] of the symmetry checks (coupling terms relative to sqrt(M_ii·M_jj),
        antisymmetric excitation at 0 and π relative to the largest force or moment).

    Returns
    -------
    HydroDB
        Headings in [0, 2π) without duplicates (0 and π are their own mirrors). A database with
        headings on both sides already is returned unchanged.

    Raises
    ------
    HydroDBError
        If the database is detectably asymmetric, or a heading-dependent variable has no
        ``influenced_dof`` dimension (its mirror transform is unknown).
    """
    ds = db.dataset
    heading = ds["heading"].values
    if not _one_sided(heading):
        return db
    _check_symmetric(ds, rtol)
    mirrored = np.mod(TWO_PI - heading, TWO_PI)
    self_mirror = np.isclose(heading, 0.0, atol=1e-9) | np.isclose(heading, np.pi, atol=1e-9)
    new_heading = np.concatenate([heading, mirrored[~self_mirror]])
    source = np.concatenate([np.arange(heading.size), np.flatnonzero(~self_mirror)])
    flip = np.concatenate([np.zeros(heading.size, bool), np.ones((~self_mirror).sum(), bool)])
    order = np.argsort(new_heading)
    new_heading, source, flip = new_heading[order], source[order], flip[order]
    sign_dof = np.where(np.isin(ds["influenced_dof"].values, ANTISYMMETRIC_DOFS), -1.0, 1.0)
    sign = xr.DataArray(np.where(flip[:, None], sign_dof[None, :], 1.0), dims=("heading", "influenced_dof"))
    data_vars = {}
    for name, var in ds.data_vars.items():
        if "heading" not in var.dims:
            data_vars[name] = var
            continue
        if "influenced_dof" not in var.dims:
            raise HydroDBError(f"{_where(ds)}: cannot mirror variable {name!r}: it depends on heading but "
                               f"has no influenced_dof dimension")
        picked = var.isel(heading=xr.DataArray(source, dims="heading"), drop=True)
        data_vars[name] = (picked * sign).transpose(*var.dims).variable.copy(deep=False)
        data_vars[name].attrs = dict(var.attrs)
    coords = {c: ds.coords[c].variable for c in ds.coords if "heading" not in ds.coords[c].dims}
    coords["heading"] = xr.Variable("heading", new_heading, ds["heading"].attrs)
    attrs = dict(ds.attrs, heading_expansion="port/starboard mirror of a one-sided database")
    return HydroDB(xr.Dataset(data_vars, coords=coords, attrs=attrs))


# -- entry point ------------------------------------------------------------------------------------
def interpolate(db: HydroDB, *, omega=None, heading=None, speed=None, draft=None, trim=None, water_depth=None,
                extrapolate: bool = False) -> HydroDB:
    """Interpolate a database onto new frequencies, headings, speeds or a draft.

    Parameters
    ----------
    db : HydroDB
        The database.
    omega : float or array_like, optional
        Frequencies [rad/s] (of oscillation for A and B, of the wave for the excitation).
    heading : float or array_like, optional
        Wave headings [rad], any real values (wrapped into [0, 2π)); order is kept.
    speed : float or array_like, optional
        Forward speeds [m/s] within the database's speed axis.
    draft : float or array_like, optional
        Draft [m]: interpolated along a ``draft`` dimension (a scalar removes the dimension and
        sets the ``draft`` attribute); for a single-draft database, checked against its ``draft``
        attribute.
    trim, water_depth : float or array_like, optional
        Trim by the stern [m] and water depth [m], as for ``draft`` (see :func:`at_conditions`; a value
        outside the computed set raises naming the nearest computed one).
    extrapolate : bool
        Hold end values constant outside the data (and bridge heading gaps periodically)
        instead of raising.

    Returns
    -------
    HydroDB
        A new database; requested axes keep the order given.

    Raises
    ------
    HydroDBError
        Naming the axis, the requested and the available range, when a request lies outside the
        data and ``extrapolate`` is false, or a draft the database does not cover.
    """
    ds = at_conditions(db, trim=trim, water_depth=water_depth, extrapolate=extrapolate).dataset
    if draft is not None:
        ds = _at_draft(ds, draft, extrapolate)
    for dim, values in (("speed", speed), ("omega", omega)):
        if values is not None:
            target = _target(dim, values, _UNITS[dim])
            i0, i1, t = _linear_weights(ds[dim].values, target, dim, extrapolate, _where(ds))
            ds = blend_along(ds, dim, i0, i1, t, target)
    if heading is not None:
        ds = _interp_heading(ds, _target("heading", heading, "rad"), extrapolate)
    return HydroDB(ds)
