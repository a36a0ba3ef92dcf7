"""The :class:`HydroDB` container: a validated xarray Dataset in the seakeep schema."""

from __future__ import annotations

import os
import warnings

import numpy as np
import xarray as xr

from ..errors import HydroDBError, SeakeepWarning
from ._checks import check_attributes, check_coordinates, check_values
from ._schema import CONDITION_DIMS, DRAFT_DIM, REQUIRED, SCHEMA_VERSION, VARIABLES, allowed_dims

SYMMETRY_RTOL = 0.05  # real BEM files show a few % at high frequency (AQWA cylinder: 4.4 %)


class HydroDB:
    """A hydrodynamic database: added mass, damping, excitation and hydrostatics, SI.

    Parameters
    ----------
    dataset : xarray.Dataset
        Data in the seakeep schema (see :func:`seakeep_core.hydrodb.build_dataset` and
        ``docs/hydrodb.md``).
    """

    #: Version of the netCDF layout written by :meth:`to_netcdf` (global attribute ``seakeep_schema``).
    schema_version: int = SCHEMA_VERSION

    def __init__(self, dataset: xr.Dataset):
        if not isinstance(dataset, xr.Dataset):
            raise HydroDBError(f"HydroDB needs an xarray.Dataset, got {type(dataset).__name__}")
        self.dataset = dataset

    def __repr__(self) -> str:
        ds = self.dataset
        return (f"<HydroDB {ds.attrs.get('source_file', '')!s} engine={ds.attrs.get('source_engine', '?')} "
                f"omega={ds.sizes.get('omega')} heading={ds.sizes.get('heading')} "
                f"speed={ds.sizes.get('speed')}>")

    # -- convenient views ----------------------------------------------------------------------
    @property
    def omega(self) -> np.ndarray:
        """Frequencies [rad/s]."""
        return self.dataset["omega"].values

    @property
    def heading(self) -> np.ndarray:
        """Wave headings [rad]."""
        return self.dataset["heading"].values

    @property
    def speed(self) -> np.ndarray:
        """Forward speeds [m/s]."""
        return self.dataset["speed"].values

    @property
    def rho(self) -> float:
        """Water density [kg/m³]."""
        return self._scalar("rho")

    @property
    def g(self) -> float:
        """Acceleration of gravity [m/s²]."""
        return self._scalar("g")

    @property
    def water_depth(self) -> float:
        """Water depth [m] (inf for deep water); a database over several depths must be interpolated first."""
        if "water_depth" in self.dataset.dims:
            raise HydroDBError(f"{self.dataset.attrs.get('source_file', '<in memory>')}: the database spans water "
                               f"depths {self.dataset['water_depth'].values.tolist()} m; pick one with "
                               "interp(water_depth=...)")
        return float(self.dataset.attrs["water_depth"])

    @property
    def reference_point(self) -> np.ndarray:
        """Reference point (x, y, z) [m] in ship axes."""
        return np.asarray(self.dataset.attrs["reference_point"], dtype=float)

    def _scalar(self, name: str) -> float:
        value = self.dataset.attrs.get(name)
        try:
            return float(np.asarray(value).reshape(()))
        except (TypeError, ValueError):
            where = self.dataset.attrs.get("source_file", "<in memory>")
            raise HydroDBError(f"{where}: attribute {name!r} must be a number, got {str(value)[:40]!r}") from None

    def attr(self, name: str, default=None):
        """A dataset attribute (hull particular) or ``default``."""
        return self.dataset.attrs.get(name, default)

    # -- checks ----------------------------------------------------------------------------------
    def validate(self, *, symmetry_rtol: float = SYMMETRY_RTOL, strict_symmetry: bool = True) -> HydroDB:
        """Check shapes, finiteness and ranges, monotone axes, A/B symmetry and heave stiffness.

        Returns ``self`` so calls chain. Every attribute, coordinate and value is checked finite and
        within the ranges of :mod:`seakeep_core.hydrodb._checks` (``docs/hydrodb.md``). Asymmetry
        |A_ij − A_ji| of A or B beyond ``symmetry_rtol`` relative to √(max_ω |A_ii| · max_ω |A_jj|)
        (unit-consistent for every DOF pair) is reported, never silently fixed: an error when
        ``strict_symmetry`` (the default, for databases seakeep computes), a :class:`SeakeepWarning`
        otherwise (``open_hydrodb`` on third-party files, whose real BEM output often shows a few tens
        of per cent at irregular frequencies).

        Raises
        ------
        HydroDBError
            Naming the source file, the variable and what failed.
        """
        ds = self.dataset
        where = ds.attrs.get("source_file", "<in memory>")
        for name in REQUIRED:
            if name not in ds:
                raise HydroDBError(f"{where}: hydro database has no variable {name!r}")
        check_coordinates(ds, where)
        for name, var in ds.data_vars.items():
            if name in VARIABLES and tuple(var.dims) not in allowed_dims(name):
                raise HydroDBError(f"{where}: variable {name!r} has dims {var.dims}, expected "
                                   f"{VARIABLES[name][0]} (optionally preceded by {CONDITION_DIMS} in that order)")
            if name in VARIABLES or np.issubdtype(var.dtype, np.number):
                check_values(where, str(name), var)
        check_attributes(ds, where)
        if DRAFT_DIM in ds.dims:
            drafts = ds[DRAFT_DIM].values if DRAFT_DIM in ds.coords else np.array([np.nan])
            if not (np.all(drafts > 0) and np.all(np.isfinite(drafts)) and np.all(np.diff(drafts) > 0)):
                raise HydroDBError(f"{where}: draft must be > 0 m and strictly increasing (and finite), got "
                                   f"{drafts.tolist()[:20]}")
            if DRAFT_DIM in ds.attrs:
                raise HydroDBError(f"{where}: both a draft dimension and a scalar draft attribute "
                                   f"({ds.attrs[DRAFT_DIM]!r}); keep only the dimension")
        for dim in CONDITION_DIMS[1:]:
            if dim in ds.dims:
                values = ds[dim].values
                if not np.all(np.isfinite(values)) or np.any(np.diff(values) <= 0) or (
                        dim == "water_depth" and np.any(values <= 0)):
                    raise HydroDBError(f"{where}: {dim} must be finite{', > 0 m' if dim == 'water_depth' else ''} "
                                       f"and strictly increasing, got {values.tolist()}")
                if dim in ds.attrs:
                    raise HydroDBError(f"{where}: both a {dim} dimension and a scalar {dim} attribute "
                                       f"({ds.attrs[dim]!r}); keep only the dimension")
        # Symmetry A_ij = A_ji holds at zero speed only; with forward speed the Timman–Newman
        # relations A_ij(U) = A_ji(−U) apply instead, so speed > 0 is not checked.
        for name in ("added_mass", "radiation_damping"):
            da = ds[name].sel(speed=ds.speed.values[ds.speed.values == 0])
            m = da.values
            # A_ij has the units of √(A_ii A_jj): scale each pair by the diagonal peaks over frequency
            peak = np.max(np.abs(np.diagonal(m, axis1=-2, axis2=-1)), axis=-2, keepdims=True)
            scale = np.sqrt(peak[..., :, None] * peak[..., None, :])
            asym = np.abs(m - np.swapaxes(m, -1, -2)) / np.where(scale > 0, scale, 1.0)
            if np.max(asym, initial=0.0) > symmetry_rtol:
                at = dict(zip(da.dims, np.unravel_index(np.argmax(asym), asym.shape), strict=True))
                i, j = at.pop("influenced_dof"), at.pop("radiating_dof")
                place = ", ".join(f"{d}={ds[d].values[k]:.4g}" for d, k in at.items())
                message = (
                    f"{where}: {name} is not symmetric: [{ds.influenced_dof.values[i]}, "
                    f"{ds.radiating_dof.values[j]}] differs from its transpose by "
                    f"{asym.flat[np.argmax(asym)]:.3g} of √(peak A_ii · peak A_jj) at {place} (omega in "
                    f"rad/s, speed in m/s; tolerance {symmetry_rtol}); check the file's row/column "
                    f"convention")
                if strict_symmetry:
                    raise HydroDBError(message)
                warnings.warn(message, SeakeepWarning, stacklevel=2)
        c33 = ds["hydrostatic_stiffness"].sel(influenced_dof="heave", radiating_dof="heave").values
        if not np.all(c33 > 0):
            raise HydroDBError(f"{where}: hydrostatic heave stiffness C33 must be > 0 N/m, got "
                               f"{np.atleast_1d(c33).tolist()}")
        return self

    # -- I/O ---------------------------------------------------------------------------------------
    def to_netcdf(self, path: str | os.PathLike) -> None:
        """Write the database as seakeep netCDF.

        The file is netCDF-3 (64-bit offset), written with scipy so that no HDF5 library is
        needed; complex variables are split into ``<name>_re``/``<name>_im`` (attribute
        ``complex_part``) and the global attribute ``seakeep_schema`` records the layout version.
        Values, attributes (including array attributes such as ``reference_point``) and
        coordinates round-trip exactly through :meth:`from_netcdf_dataset`.
        """
        ds = self.dataset.copy()
        for name in list(ds.data_vars):
            if np.iscomplexobj(ds[name].values):
                attrs = dict(ds[name].attrs)
                ds[f"{name}_re"] = ds[name].real.assign_attrs(attrs, complex_part="real")
                ds[f"{name}_im"] = ds[name].imag.assign_attrs(attrs, complex_part="imag")
                ds = ds.drop_vars(name)
        for key, value in ds.attrs.items():
            if isinstance(value, bool | np.bool_):
                ds.attrs[key] = int(value)
        ds.attrs["seakeep_schema"] = SCHEMA_VERSION
        ds.to_netcdf(path, engine="scipy", format="NETCDF3_64BIT")

    @classmethod
    def from_netcdf_dataset(cls, ds: xr.Dataset) -> HydroDB:
        """Rebuild a HydroDB from a Dataset written by :meth:`to_netcdf` (recombining complex parts)."""
        ds = ds.load()
        for name in [n for n in ds.data_vars if str(n).endswith("_re")]:
            base = str(name)[:-3]
            if f"{base}_im" in ds:
                attrs = {k: v for k, v in ds[name].attrs.items() if k != "complex_part"}
                re, im = ds[name], ds[f"{base}_im"]
                if re.dims != im.dims or not all(np.issubdtype(v.dtype, np.number) for v in (re, im)):
                    where = ds.attrs.get("source_file", "<netCDF dataset>")
                    raise HydroDBError(f"{where}: {name!r} and {base}_im must be numeric with the same dims, "
                                       f"got {re.dtype}{re.dims} and {im.dtype}{im.dims}")
                ds[base] = (re + 1j * im).assign_attrs(attrs)
                ds = ds.drop_vars([name, f"{base}_im"])
        ds["influenced_dof"] = ds["influenced_dof"].astype(str)
        ds["radiating_dof"] = ds["radiating_dof"].astype(str)
        # netCDF returns big-endian arrays and numpy scalars: give back native floats and arrays
        attrs = {}
        for key, value in ds.attrs.items():
            if key == "seakeep_schema":
                continue
            if isinstance(value, np.ndarray):
                value = value.astype(value.dtype.newbyteorder("="))
            elif isinstance(value, np.floating):
                value = float(value)
            elif isinstance(value, np.integer):
                value = int(value)
            attrs[key] = value
        ds.attrs = attrs
        return cls(ds)

    # -- derived databases ---------------------------------------------------------------------
    def interp(self, *, omega=None, heading=None, speed=None, draft=None, trim=None, water_depth=None,
               extrapolate: bool = False) -> HydroDB:
        """Interpolate onto new frequencies [rad/s], headings [rad], speeds [m/s] or a draft [m].

        A and B are linear in ω; excitation is interpolated through its real and imaginary parts
        (never amplitude/phase); headings are periodic over 2π, and a database covering only
        0–π is first expanded with port/starboard symmetry. A ``draft`` dimension is interpolated
        linearly; a scalar ``draft`` attribute only accepts that draft; ``trim`` [m] and ``water_depth`` [m]
        likewise (:func:`seakeep_core.hydrodb._conditions.at_conditions`). Values outside the database
        raise :class:`HydroDBError` unless ``extrapolate=True`` (constant extension). See
        :func:`seakeep_core.hydrodb._interp.interpolate` and ``docs/hydrodb.md`` §3.
        """
        from ._interp import interpolate

        return interpolate(self, omega=omega, heading=heading, speed=speed, draft=draft, trim=trim,
                           water_depth=water_depth, extrapolate=extrapolate)

    def expand_headings(self) -> HydroDB:
        """Expand a 0–π database to 0–2π using port/starboard symmetry (sway, roll, yaw change sign)."""
        from ._interp import expand_symmetric_headings

        return expand_symmetric_headings(self)

    def with_forward_speed(self, speeds, *, method: str = "stf",
                           min_encounter_omega: float | None = None) -> HydroDB:
        """Add forward speeds [m/s] to a zero-speed database (Salvesen–Tuck–Faltinsen corrections).

        ``method="encounter"`` keeps the zero-speed coefficients; ``min_encounter_omega`` [rad/s]
        regularises the STF diffraction term near ωe = 0. See
        :func:`seakeep_core.hydrodb._forward_speed.add_forward_speed` and ``docs/hydrodb.md`` §5.
        """
        from ._forward_speed import add_forward_speed

        return add_forward_speed(self, speeds, method=method, min_encounter_omega=min_encounter_omega)
