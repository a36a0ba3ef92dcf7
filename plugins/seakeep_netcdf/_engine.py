"""The ``netcdf`` hydro-database engine: seakeep's own netCDF layout (``HydroDB.to_netcdf``)."""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

import xarray as xr

import seakeep_core

from ._header import file_kind, global_attributes, hdf5_readable

#: Variables every seakeep netCDF file holds (complex ones split into ``_re``/``_im``).
REQUIRED_VARIABLES = ("added_mass", "radiation_damping", "excitation", "hydrostatic_stiffness")
REQUIRED_COORDINATES = ("omega", "heading", "speed", "influenced_dof", "radiating_dof")
REQUIRED_ATTRIBUTES = ("rho", "g", "water_depth", "reference_point")
SCHEMA_ATTRIBUTE = "seakeep_schema"


class NetCDFEngine(seakeep_core.HydroDBEngine):
    """Reader of seakeep netCDF files (any file with the global attribute ``seakeep_schema``).

    Files written by other programs, Capytaine's included, are not claimed: they lack that
    attribute (the ``capytaine`` engine reads Capytaine's netCDF).
    """

    name: ClassVar[str] = "netcdf"
    description: ClassVar[str] = "seakeep's native netCDF hydro database (written by HydroDB.to_netcdf)"
    suffixes: ClassVar[tuple[str, ...]] = (".nc",)
    url: ClassVar[str] = "https://docs.unidata.ucar.edu/netcdf-c/current/file_format_specifications.html"

    def guess_can_open(self, path: Path) -> bool:
        """True for a ``.nc`` file whose global attributes include ``seakeep_schema``.

        Reads only the file header (never the data) and never raises.
        """
        try:
            if Path(path).suffix.lower() not in self.suffixes:
                return False
            attrs = global_attributes(Path(path))
        except Exception:  # never raise, whatever the path
            return False
        return attrs is not None and SCHEMA_ATTRIBUTE in attrs

    def open(self, path: Path) -> seakeep_core.HydroDB:
        """Read a seakeep netCDF file.

        Parameters
        ----------
        path : pathlib.Path
            A file written by :meth:`seakeep_core.HydroDB.to_netcdf` (netCDF-3), or a netCDF-4
            copy of one (needs h5py).

        Raises
        ------
        seakeep_core.HydroDBError
            Naming the file: not netCDF, not a seakeep file, an unsupported schema version, or
            a missing variable, coordinate or attribute.
        """
        path = Path(path)
        kind = file_kind(path)
        if kind is None:
            raise seakeep_core.HydroDBError(f"{path}: not a netCDF file (no netCDF-3 or HDF5 signature)")
        if kind == "hdf5" and not hdf5_readable():
            raise seakeep_core.HydroDBError(f"{path}: is netCDF-4/HDF5; reading it needs h5py "
                                            f"(pip install h5py), or rewrite it with HydroDB.to_netcdf")
        engine = "scipy" if kind == "netcdf3" else "h5netcdf"
        try:
            raw = xr.open_dataset(path, engine=engine, decode_times=False)
        except Exception as exc:  # any failure of the netCDF backend means an unreadable file
            raise seakeep_core.HydroDBError(f"{path}: not a readable netCDF file ({_short(exc)})") from None
        with raw:
            _check(raw, path)
            raw.attrs["source_file"] = str(path)  # open_hydrodb stamps it too; here for the messages below
            try:
                return seakeep_core.HydroDB.from_netcdf_dataset(raw)
            except (ValueError, TypeError, KeyError, OSError) as exc:
                raise seakeep_core.HydroDBError(f"{path}: the seakeep netCDF variables cannot be decoded "
                                                f"({_short(exc)}); is the file corrupt?") from None


def _short(exc: BaseException) -> str:
    """``Type: first line of the message``, at most ~100 characters."""
    text = (str(exc).strip().splitlines() or [""])[0]
    return f"{type(exc).__name__}: {text if len(text) <= 100 else text[:100] + '…'}"


def _check(raw: xr.Dataset, path: Path) -> None:
    version = raw.attrs.get(SCHEMA_ATTRIBUTE)
    version = version.item() if hasattr(version, "item") else version
    if version is None:
        raise seakeep_core.HydroDBError(
            f"{path}: not a seakeep netCDF file (no global attribute {SCHEMA_ATTRIBUTE!r}); a Capytaine "
            f"dataset is read with engine='capytaine'")
    supported = seakeep_core.HydroDB.schema_version
    try:
        ok = int(version) == supported and float(version) == supported
    except (TypeError, ValueError, OverflowError):  # text, a list, nan, inf
        ok = False
    if not ok:
        raise seakeep_core.HydroDBError(
            f"{path}: seakeep netCDF schema version {version!r} is not supported (this seakeep reads "
            f"version {supported}); upgrade seakeep or rewrite the file")
    for name in REQUIRED_VARIABLES:
        parts = [f"{name}_re" in raw, f"{name}_im" in raw]
        if name not in raw and not all(parts):
            detail = f" ({name}_{'im' if parts[0] else 're'} is missing)" if any(parts) else ""
            raise seakeep_core.HydroDBError(f"{path}: seakeep netCDF file has no variable {name!r}{detail}")
    for name in REQUIRED_COORDINATES:
        if name not in raw.coords:
            raise seakeep_core.HydroDBError(f"{path}: seakeep netCDF file has no coordinate {name!r}")
    for name in REQUIRED_ATTRIBUTES:
        if name not in raw.attrs:
            raise seakeep_core.HydroDBError(f"{path}: seakeep netCDF file has no global attribute {name!r}")
