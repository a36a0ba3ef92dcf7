"""The ``capytaine`` hydro-database engine: Capytaine datasets (netCDF or in memory) → seakeep.

Parsed with xarray only; the ``capytaine`` package is not needed (formats.md §6). Conversions:

* complex amplitudes: Capytaine's e^{−iωt} → seakeep's e^{+iωt} (complex conjugate), the phase
  moved from the wave at the origin to the wave at the reference point (``rotation_center``);
* ``wave_direction`` (propagation, 0 → +x, ship at rest along x) → ``heading`` = direction mod 2π;
* DOF names ``Surge`` … ``Yaw`` (multi-body ``<body>__Surge``: one body chosen with ``body=``);
* ω = 0 and ω = ∞ rows → ``added_mass_zero`` / ``added_mass_inf`` (their excitation is NaN);
* forward speed: radiation computed at encounter frequencies (per speed and wave direction) is
  pooled per speed as a function of the frequency of oscillation ωe and put, with the excitation
  (absolute ω), on one ω grid — see ``docs/engines/capytaine.md``.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import xarray as xr

import seakeep_core
from seakeep_core import HydroDB, HydroDBEngine, HydroDBError, SeakeepWarning

DOFS = seakeep_core.conventions.DOFS
_FREQUENCY_DIMS = ("period", "freq", "wavenumber", "wavelength")
_FORCES = {"excitation": "excitation_force", "froude_krylov": "Froude_Krylov_force",
           "diffraction": "diffraction_force"}
#: Variables and coordinates read as numbers.
_NUMERIC = ("added_mass", "radiation_damping", "hydrostatic_stiffness", "inertia_matrix", *_FORCES.values(),
            "omega", "wave_direction", "forward_speed", "encounter_omega", "encounter_wave_direction", "rho",
            "g", "water_depth", "rotation_center", "center_of_mass", "center_of_buoyancy", "disp_mass",
            "draught")


def _merge_complex(ds: xr.Dataset, where: str) -> xr.Dataset:
    """Recombine variables split on a ``complex`` dimension (``re``, ``im``) as written to netCDF.

    The variables seakeep reads must be numeric (checked here, before any arithmetic on them).
    """
    for name in _NUMERIC:
        if name in ds.variables and not np.issubdtype(ds[name].dtype, np.number):
            raise HydroDBError(f"{where}: {name!r} must be numeric, got dtype {ds[name].dtype}")
    if "complex" not in ds.dims:
        return ds
    labels = [str(v) for v in ds["complex"].values] if "complex" in ds.coords else ["re", "im"]
    if sorted(labels) != ["im", "re"]:
        raise HydroDBError(f"{where}: the 'complex' dimension has labels {str(labels)[:80]}; expected 're' "
                           f"and 'im'")
    re, im = labels.index("re"), labels.index("im")
    out = {name: (var.isel(complex=re) + 1j * var.isel(complex=im)) if "complex" in var.dims else var
           for name, var in ds.data_vars.items()}
    return xr.Dataset(out, attrs=ds.attrs).drop_vars("complex", errors="ignore")


def _numbers(ds: xr.Dataset, name: str, where: str) -> np.ndarray:
    """The values of a coordinate or variable as floats, or an error naming it."""
    try:
        return np.asarray(ds[name].values, dtype=float).ravel()
    except (TypeError, ValueError):
        raise HydroDBError(f"{where}: {name!r} is not numeric ({ds[name].dtype})") from None


def _scalar(ds: xr.Dataset, name: str, where: str) -> float:
    """A scalar coordinate or variable (``rho``, ``g``, ``water_depth``), squeezing a length-1 dim."""
    if name not in ds.variables:
        raise HydroDBError(f"{where}: the Capytaine dataset has no {name!r}")
    values = _numbers(ds, name, where)
    if values.size != 1:
        raise HydroDBError(f"{where}: the dataset holds {values.size} values of {name!r} "
                           f"({values.tolist()}); select one with ds.sel({name}=...)")
    return float(values[0])


def _dof_order(names: list[str], body: str | None, where: str, axis: str) -> tuple[list[str], str | None]:
    """The dataset's DOF labels of one body, ordered surge…yaw, and the body name (if prefixed)."""
    prefixes = sorted({n.split("__", 1)[0] for n in names if "__" in n})
    if prefixes:
        if body is None and len(prefixes) > 1:
            raise HydroDBError(f"{where}: the dataset holds several bodies ({', '.join(prefixes)}); choose "
                               f"one with body=<name>")
        body = body if body is not None else prefixes[0]
        if body not in prefixes:
            raise HydroDBError(f"{where}: body={body!r} is not in the dataset (bodies: "
                               f"{', '.join(prefixes)})")
        names = [n for n in names if n.startswith(f"{body}__")]
    short = {n.split("__", 1)[-1].lower(): n for n in names}
    if set(short) != set(DOFS):
        raise HydroDBError(f"{where}: {axis} {sorted(short)} are not the six rigid-body DOFs "
                           f"{', '.join(d.capitalize() for d in DOFS)}")
    return [short[d] for d in DOFS], body


def _pick(da: xr.DataArray, body: str | None) -> xr.DataArray:
    """Select ``body`` on a per-body variable (multi-body datasets)."""
    return da.sel(body=body) if "body" in da.dims and body is not None else da


def _interp_rows(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """Linear interpolation of ``fp`` (n, …) sampled at increasing ``xp`` onto ``x`` (exact at samples)."""
    if xp.size == 1:
        return np.repeat(fp, x.size, axis=0)
    j = np.clip(np.searchsorted(xp, x, side="right") - 1, 0, xp.size - 2)
    t = ((x - xp[j]) / (xp[j + 1] - xp[j])).reshape(-1, *([1] * (fp.ndim - 1)))
    return fp[j] * (1.0 - t) + fp[j + 1] * t


def _radiation_on_grid(samples: list[tuple[np.ndarray, np.ndarray]], omega: np.ndarray, speeds, where):
    """Per speed, radiation sampled at frequencies of oscillation → values on the ``omega`` grid."""
    out = []
    for (we, values), u in zip(samples, speeds, strict=True):
        if omega[0] < we[0] * (1 - 1e-12) or omega[-1] > we[-1] * (1 + 1e-12) or (
                we.size == 1 and not np.isclose(omega, we[0]).all()):
            raise HydroDBError(f"{where}: at speed {u:g} m/s the radiation coefficients cover frequencies "
                               f"of oscillation {we[0]:.4g}–{we[-1]:.4g} rad/s, which does not span the wave "
                               f"frequencies {omega[0]:.4g}–{omega[-1]:.4g} rad/s; extrapolation would be "
                               f"needed")
        out.append(_interp_rows(omega, we, values))
    return np.stack(out)


def _point(value, name: str, where: str) -> np.ndarray:
    """A point (x, y, z) [m] as 3 finite floats, or an error naming it."""
    try:
        out = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        out = np.empty(0)
    if out.shape != (3,) or not np.all(np.isfinite(out)):
        raise HydroDBError(f"{where}: {name} must be 3 finite numbers [m], got {value!r}")
    return out


def _value(da: xr.DataArray, where: str) -> float:
    """A scalar variable as a float, or an error naming it."""
    values = np.asarray(da.values).ravel()
    if values.size != 1 or not np.issubdtype(values.dtype, np.number):
        raise HydroDBError(f"{where}: {da.name!r} must be one number, got {values[:4].tolist()}")
    return float(values[0])


def _matrix(ds: xr.Dataset, name: str, where: str) -> np.ndarray:
    """A (influenced_dof, radiating_dof) variable as a 6 × 6 float array."""
    da = ds[name]
    if set(da.dims) != {"influenced_dof", "radiating_dof"}:
        raise HydroDBError(f"{where}: {name!r} has dimensions {list(da.dims)}; expected influenced_dof, "
                           f"radiating_dof")
    return np.asarray(da.transpose("influenced_dof", "radiating_dof").values, dtype=float)


def _hull(ds: xr.Dataset, c: np.ndarray, rho: float, g: float, ref: np.ndarray, body, origin, where) -> dict:
    """Hull particulars the dataset gives or implies, in ship axes (file frame shifted by ``origin``)."""
    hull: dict = {}
    if "center_of_buoyancy" in ds:
        cob = _pick(ds["center_of_buoyancy"], body).values
        hull["center_of_buoyancy"] = _point(cob, "center_of_buoyancy", where) + origin
    if "disp_mass" in ds:
        hull["displacement_volume"] = _value(_pick(ds["disp_mass"], body), where) / rho
    if "draught" in ds:
        hull["draft"] = _value(_pick(ds["draught"], body), where)
    if c[2, 2] > 0:
        hull["waterplane_area"] = c[2, 2] / (rho * g)
        # C34 = ρg∫(y − y_r)dA, C35 = −ρg∫(x − x_r)dA about the reference point
        hull["center_of_flotation"] = (ref[:2] + origin[:2] + (-c[2, 4] / c[2, 2], c[2, 3] / c[2, 2]))
    bad = next((k for k, v in hull.items() if not np.all(np.isfinite(v))), None)
    if bad is not None:
        raise HydroDBError(f"{where}: {bad} from the dataset is not finite ({hull[bad]!r})")
    return hull


def _normalise(ds: xr.Dataset, body: str | None, where: str) -> tuple[xr.Dataset, str | None]:
    """Merged complex values, an ``omega`` dimension sorted, the chosen body's DOFs as surge…yaw."""
    if not isinstance(ds, xr.Dataset):
        raise HydroDBError(f"{where}: expected an xarray.Dataset, got {type(ds).__name__}")
    ds = _merge_complex(ds, where)
    if "omega" not in ds.dims:
        dim = next((d for d in _FREQUENCY_DIMS if d in ds.dims and "omega" in ds.coords), None)
        if dim is None:
            raise HydroDBError(f"{where}: the dataset has no 'omega' frequency dimension (dims: "
                               f"{dict(ds.sizes)})")
        ds = ds.swap_dims({dim: "omega"})
    for name in ("added_mass", "radiation_damping", "hydrostatic_stiffness"):
        if name not in ds:
            raise HydroDBError(f"{where}: the Capytaine dataset has no {name!r} variable")
    if "excitation_force" not in ds and {"Froude_Krylov_force", "diffraction_force"} <= set(ds.data_vars):
        ds["excitation_force"] = ds["Froude_Krylov_force"] + ds["diffraction_force"]
    if "excitation_force" not in ds:
        raise HydroDBError(f"{where}: the dataset has no excitation_force (no diffraction problems solved)")
    for name in ("omega", "wave_direction", "influenced_dof", "radiating_dof"):
        if name not in ds.coords:
            raise HydroDBError(f"{where}: the dataset has no {name!r} coordinate")
    ds = ds.sortby("omega")
    infl, body = _dof_order([str(v) for v in ds["influenced_dof"].values], body, where, "influenced DOFs")
    radi, _ = _dof_order([str(v) for v in ds["radiating_dof"].values], body, where, "radiating DOFs")
    ds = ds.sel(influenced_dof=infl, radiating_dof=radi)
    return ds.assign_coords(influenced_dof=list(DOFS), radiating_dof=list(DOFS)), body


def _arranged(da: xr.DataArray, dims: tuple[str, ...], where: str) -> np.ndarray:
    """``da`` as an array with axes ``dims``, adding a length-1 forward_speed / wave_direction axis."""
    for d in ("forward_speed", "wave_direction"):  # radiation at zero speed has no wave_direction
        if d in dims and d not in da.dims:
            da = da.expand_dims(d) if d in da.coords else da.expand_dims({d: 1})
    if set(da.dims) != set(dims):
        raise HydroDBError(f"{where}: {da.name!r} has dimensions {list(da.dims)}; expected {list(dims)} "
                           f"(select one value of any other dimension with ds.sel(...))")
    return np.asarray(da.transpose(*dims).values)


def _limits(added: np.ndarray, omega: np.ndarray, where: str) -> dict[str, np.ndarray]:
    """A(0) and A(∞) per speed from the ω = 0 and ω = ∞ rows of A (speed, direction, ω, 6, 6)."""
    out = {}
    for name, mask in (("added_mass_zero", omega == 0), ("added_mass_inf", np.isinf(omega))):
        if mask.any():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN directions
                value = np.nanmean(added[:, :, mask], axis=(1, 2))
            if np.all(np.isfinite(value)):
                out[name] = value
            else:
                warnings.warn(f"{where}: {name} is NaN for some speed; not stored", SeakeepWarning,
                              stacklevel=3)
    return out


def _complete(omega, excitation, added, damping, drop: bool, where: str) -> np.ndarray:
    """Mask of the finite frequencies with complete results; NaN rows raise unless ``drop``."""
    radiation_ok = np.isfinite(added + damping).all(axis=(-1, -2)).any(axis=1).all(axis=0)
    bad = ~np.isfinite(excitation).all(axis=(0, 2, 3)) | ~radiation_ok
    if bad.any():
        listed = ", ".join(f"{w:.4g}" for w in omega[bad][:8])
        if not drop:
            raise HydroDBError(f"{where}: NaN excitation or radiation at omega = {listed} rad/s (failed "
                               f"solves); pass drop_nan_frequencies=True to drop these frequencies")
        warnings.warn(f"{where}: dropped {bad.sum()} frequencies with NaN results: {listed} rad/s",
                      SeakeepWarning, stacklevel=3)
    if bad.all():
        raise HydroDBError(f"{where}: no finite frequency with complete results")
    return ~bad


def _one_axis(omega, forces: dict, added, damping, encounter, speeds, where):
    """Radiation (per speed, at encounter frequencies) and forces (at ω) on one ``omega`` grid.

    Radiation samples of all wave directions are pooled per speed as functions of the frequency of
    oscillation ωe; the grid is ω ∪ {ωe in [ω_min, ω_max]}; both are interpolated linearly onto it,
    exactly at their own samples. Returns the grid, A and B (speed, grid, 6, 6) and the forces.
    """
    samples = []
    for s in range(speeds.size):
        ok = np.isfinite(added[s] + damping[s]).all(axis=(-1, -2)).ravel()
        we, first = np.unique(encounter[s].ravel()[ok], return_index=True)
        ab = np.stack([m[s].reshape(-1, 6, 6)[ok][first] for m in (added, damping)], axis=1)
        samples.append((we, ab))
    inside = [we[(we >= omega[0]) & (we <= omega[-1])] for we, _ in samples]
    grid = np.unique(np.concatenate([omega, *inside]))
    ab = _radiation_on_grid(samples, grid, speeds, where)
    forces = {k: _interp_rows(grid, omega, np.moveaxis(v, 1, 0)).swapaxes(0, 1) for k, v in forces.items()}
    return grid, ab[:, :, 0], ab[:, :, 1], forces


def _reference(ds: xr.Dataset, option, body, where: str) -> tuple[np.ndarray, str]:
    """The reference point [m, dataset frame] and where it came from."""
    if option is not None:
        return _point(option, "the reference point (option)", where), "option"
    if "rotation_center" in ds.variables:
        return _point(_pick(ds["rotation_center"], body).values, "rotation_center", where), "rotation_center"
    warnings.warn(f"{where}: no rotation_center in the dataset; using reference point (0, 0, 0) (pass "
                  f"reference_point= to set it)", SeakeepWarning, stacklevel=3)
    return np.zeros(3), "default"


def from_capytaine_dataset(ds: xr.Dataset, *, body: str | None = None, reference_point=None,
                           origin=(0.0, 0.0, 0.0), drop_nan_frequencies: bool = False, validate: bool = True,
                           where: str = "<in-memory Capytaine dataset>") -> HydroDB:
    """Convert a Capytaine dataset (``fill_dataset`` output, merged or split complex) to a HydroDB.

    Parameters
    ----------
    ds : xarray.Dataset
        As returned by ``capytaine.BEMSolver().fill_dataset`` or read from Capytaine's netCDF.
    body : str, optional
        Body name in a multi-body dataset (DOFs ``<body>__Surge`` …); required if there are several.
        Coupling terms between bodies are not kept.
    reference_point : sequence of 3 floats, optional
        Reference point [m, in the dataset's frame]; default the dataset's ``rotation_center``, else
        (0, 0, 0) with a warning.
    origin : sequence of 3 floats
        Position [m] of the dataset's origin in seakeep ship axes (x = 0 at the AP, z = 0 at the keel);
        added to the reference point, centres of buoyancy, flotation and gravity.
    drop_nan_frequencies : bool
        Drop finite frequencies whose excitation or radiation is NaN (failed solves) with a warning,
        instead of raising.
    validate : bool
        Run :meth:`HydroDB.validate` on the result.
    where : str
        How to name the data in messages (the file path when read from disk).

    Returns
    -------
    HydroDB
        SI, e^{+iωt}, per unit wave amplitude, phases relative to the wave at the reference point.
    """
    ds, body = _normalise(ds, body, where)
    rho, g, depth = (_scalar(ds, name, where) for name in ("rho", "g", "water_depth"))
    if not (rho > 0 and g > 0 and depth > 0):
        raise HydroDBError(f"{where}: rho={rho}, g={g}, water_depth={depth} must all be > 0")
    speeds = _numbers(ds, "forward_speed", where) if "forward_speed" in ds.variables else np.zeros(1)
    omega_all, direction = _numbers(ds, "omega", where), _numbers(ds, "wave_direction", where)
    for name, values in (("omega", omega_all), ("wave_direction", direction), ("forward_speed", speeds)):
        if np.any(np.isnan(values)) or (name != "omega" and not np.all(np.isfinite(values))):
            raise HydroDBError(f"{where}: coordinate {name!r} has non-finite values {values.tolist()}")
    if np.any(np.diff(omega_all) == 0):
        raise HydroDBError(f"{where}: omega {omega_all.tolist()} lists a frequency twice")
    rad_dims = ("forward_speed", "wave_direction", "omega", "influenced_dof", "radiating_dof")
    added, damping = (_arranged(ds[n], rad_dims, where) for n in ("added_mass", "radiation_damping"))
    if "encounter_omega" in ds:
        if "encounter_wave_direction" in ds and not np.allclose(
                np.mod(_arranged(ds["encounter_wave_direction"], rad_dims[:3], where), 2 * np.pi),
                np.mod(direction[None, :, None], 2 * np.pi)):
            raise HydroDBError(f"{where}: negative encounter frequencies (Capytaine flipped the encounter "
                               f"wave direction) are not supported")
        encounter = _arranged(ds["encounter_omega"], rad_dims[:3], where)
    else:
        encounter = np.broadcast_to(omega_all, added.shape[:3])
    limits = _limits(added, omega_all, where)
    finite = np.isfinite(omega_all) & (omega_all > 0)
    force_dims = ("forward_speed", "omega", "wave_direction", "influenced_dof")
    forces = {k: np.conj(_arranged(ds[v], force_dims, where))[:, finite]  # e^{−iωt} → e^{+iωt}
              for k, v in _FORCES.items() if v in ds}
    added, damping, encounter = (x[:, :, finite] for x in (added, damping, encounter))
    keep = _complete(omega_all[finite], forces["excitation"], added, damping, drop_nan_frequencies, where)
    forces = {k: v[:, keep] for k, v in forces.items()}
    grid, added, damping, forces = _one_axis(omega_all[finite][keep], forces, added[:, :, keep],
                                             damping[:, :, keep], encounter[:, :, keep], speeds, where)
    heading = np.mod(direction, 2 * np.pi)
    order = np.argsort(heading, kind="stable")
    if np.any(np.diff(heading[order]) < 1e-9):
        raise HydroDBError(f"{where}: wave directions {np.rad2deg(direction).round(3).tolist()} deg give the "
                           f"same heading twice (mod 360 deg)")
    heading = heading[order]
    ref, ref_from = _reference(ds, reference_point, body, where)
    origin = _point(origin, "origin", where)
    phase = seakeep_core.conventions.wave_phase_at(ref[0], ref[1], grid[:, None], heading[None, :],
                                                   (0.0, 0.0, 0.0), depth, g)[None, :, :, None]
    forces = {k: v[:, :, order] / phase for k, v in forces.items()}
    c = _matrix(ds, "hydrostatic_stiffness", where)
    extra = {k: v for k, v in forces.items() if k != "excitation"} | limits
    if "inertia_matrix" in ds:
        extra["mass_matrix"] = _matrix(ds, "inertia_matrix", where)
    version = ds.attrs.get("capytaine_version", "unknown version")
    out = seakeep_core.build_dataset(
        omega=grid, heading=heading, speed=speeds, added_mass=added, radiation_damping=damping,
        excitation=forces["excitation"], hydrostatic_stiffness=c, rho=rho, g=g, water_depth=depth,
        reference_point=ref + origin, extra=extra,
        source={"solver": f"Capytaine {version}", "reference_point_from": ref_from,
                **({"body": body} if body else {})},
        **_hull(ds, c, rho, g, ref, body, origin, where))
    if "center_of_mass" in ds.variables:  # Capytaine's stiffness includes −m g (z_G − z_ref)
        cog = _point(_pick(ds["center_of_mass"], body).values, "center_of_mass", where)
        out.attrs.update(hydrostatics_gravity="included", hydrostatics_cog=cog + origin)
    out.attrs.update(source_engine="capytaine", source_file=where)
    db = HydroDB(out)
    return db.validate(strict_symmetry=False) if validate else db


class CapytaineEngine(HydroDBEngine):
    """Capytaine netCDF files (``save_dataset_as_netcdf`` / ``separate_complex_values`` + ``to_netcdf``)."""

    name = "capytaine"
    description = "Capytaine netCDF datasets (radiation, diffraction, hydrostatics; forward speed)"
    suffixes = (".nc",)
    url = "https://capytaine.org"

    def guess_can_open(self, path) -> bool:
        """True for a ``.nc`` file whose header names Capytaine's dimensions and is not seakeep's own."""
        try:
            p = Path(path)
            if p.suffix.lower() != ".nc" or not p.is_file():
                return False
            with open(p, "rb") as fh:
                head = fh.read(65536)
            capytaine = b"capytaine_version" in head or b"wave_direction" in head
            return capytaine and b"seakeep_schema" not in head
        except Exception:  # the contract: never raise
            return False

    def open(self, path, *, body: str | None = None, reference_point=None, origin=(0.0, 0.0, 0.0),
             drop_nan_frequencies: bool = False) -> HydroDB:
        """Read a Capytaine netCDF file; options as in :func:`from_capytaine_dataset`."""
        path = Path(path)
        try:
            with xr.open_dataset(path) as raw:
                ds = raw.load()
        except Exception as exc:  # any failure of the netCDF backends means an unreadable file
            text = (str(exc).strip().splitlines() or [""])[0][:100]
            raise HydroDBError(f"{path}: not a readable netCDF file ({type(exc).__name__}: {text})") from None
        return from_capytaine_dataset(ds, body=body, reference_point=reference_point, origin=origin,
                                      drop_nan_frequencies=drop_nan_frequencies, validate=False,
                                      where=str(path))

    @staticmethod
    def compute(hull_file, out=None, *, progress=None, overwrite=False, n_jobs=None):
        """Compute a database with Capytaine from a hull TOML file (needs the ``capytaine`` extra).

        Parameters
        ----------
        hull_file : path-like
            Hull description (box barge, Wigley hull or offsets) with frequencies [rad/s] and headings.
        out : path-like, optional
            Where to write the seakeep netCDF.
        progress : callable, optional
            ``progress(done, total)`` [BEM problems], called about every 10 % of the solve.
        overwrite : bool, optional
            Replace ``out`` even if seakeep did not write it.
        n_jobs : int, optional
            Parallel Capytaine processes; default all available cores.
        """
        from ._compute import compute_hull_file

        return compute_hull_file(hull_file, out, progress=progress, overwrite=overwrite, n_jobs=n_jobs)
