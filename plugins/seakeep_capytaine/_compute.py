"""Compute a seakeep hydro database with Capytaine from a hull description file.

``compute_hull_file`` meshes the hull (``_mesh``), solves the radiation problems of the six rigid-body
DOFs about the reference point and the diffraction problems for every heading at every frequency,
converts Capytaine's results (e^{−iωt}, Capytaine DOF names, free-surface frame) into the seakeep
schema (e^{+iωt}, ship axes with z = 0 at the keel, x = 0 at the aft perpendicular) with the engine's
``from_capytaine_dataset``, adds the hull particulars and writes the seakeep netCDF
(``docs/hydro-compute.md``). Capytaine is the optional ``capytaine`` extra.
"""

from __future__ import annotations

import math
import os
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import xarray as xr

import seakeep_core
from seakeep_core import HydroDB, HydroDBError, PluginError, SeakeepWarning

from ._bands import Band, join_change, merge_bands, split_bands
from ._engine import from_capytaine_dataset
from ._hullfile import HullSpec, load_hull_file
from ._mesh import HullMesh, build_hull_mesh

_CPT_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def _capytaine():
    try:
        import capytaine
    except ImportError:
        raise PluginError("computing a hydro database needs Capytaine, which is not installed; install the "
                          "optional extra: pip install 'seakeep[capytaine]'") from None
    return capytaine


def _body(cpt, spec: HullSpec, mesh: HullMesh):
    """Floating body (hull + lid) with the six rigid-body DOFs about the reference point."""
    centre = mesh.reference_point - mesh.origin
    return cpt.FloatingBody(mesh=mesh.hull, lid_mesh=mesh.lid, dofs=cpt.rigid_body_dofs(rotation_center=centre),
                            name=spec.name)


def _hydrostatics(cpt, spec: HullSpec, mesh: HullMesh) -> tuple[np.ndarray, dict]:
    """Buoyancy stiffness about the reference point and hull particulars (ship axes, SI).

    The centre of mass is put at the rotation centre (and the mass left at ρ∇) so that Capytaine's
    rigid-body stiffness has no gravity term: the loading condition supplies it (attribute
    ``hydrostatics_gravity = "excluded"``).

    Integrated with the two-point Gauss–Legendre rule on every panel (exact for the quadratic
    waterplane moments of planar panels; Capytaine's default one-point rule underestimates I_wp by
    Σ A Δy²/12, e.g. C44/(ρg) = 520 instead of 533.3 for the 20 × 8 × 2 m box of shared/data).
    """
    reference = mesh.reference_point
    hull = mesh.hull.with_quadrature("Gauss-Legendre 2")
    centre = reference - mesh.origin
    body = cpt.FloatingBody(mesh=hull, dofs=cpt.rigid_body_dofs(rotation_center=centre), center_of_mass=centre)
    stiffness = _matrix(body.compute_hydrostatic_stiffness(rho=spec.rho, g=spec.g))
    particulars = {
        "lpp": mesh.lpp, "beam": mesh.beam, "draft": mesh.draft,
        "displacement_volume": float(hull.volume), "waterplane_area": float(hull.waterplane_area),
        "center_of_buoyancy": np.asarray(hull.center_of_buoyancy, dtype=float) + mesh.origin,
        "center_of_flotation": np.asarray(hull.waterplane_center, dtype=float)[:2] + mesh.origin[:2]}
    return stiffness, particulars


def _problems(cpt, spec: HullSpec, body, omegas=None) -> list:
    """Radiation (6 DOFs) and diffraction (every heading) problems, grouped by frequency.

    ``omegas`` [rad/s]: these frequencies only, without ω = 0 / ∞ (default: the spec's, with them).
    """
    common = {"body": body, "water_depth": spec.water_depth, "rho": spec.rho, "g": spec.g}
    extra = [w for w, wanted in ((0.0, spec.zero_frequency), (np.inf, spec.infinite_frequency)) if wanted]
    if omegas is not None:
        extra = []
    problems = []
    for omega in spec.omega if omegas is None else omegas:
        problems += [cpt.RadiationProblem(omega=float(omega), radiating_dof=d, **common) for d in _CPT_DOFS]
        problems += [cpt.DiffractionProblem(omega=float(omega), wave_direction=float(b), **common)
                     for b in spec.heading]
    for omega in extra:
        problems += [cpt.RadiationProblem(omega=omega, radiating_dof=d, **common) for d in _CPT_DOFS]
    return problems


def default_jobs() -> int:
    """Parallel Capytaine processes by default: the CPU cores available to this process (1 without joblib)."""
    try:
        import joblib  # noqa: F401  (Capytaine's parallel solve needs it)
    except ImportError:
        return 1
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _chunks(problems: list, n_jobs: int, n_reports: int = 10) -> list[list]:
    """Problems in about ``n_reports`` batches of whole frequencies (a multiple of ``n_jobs`` each).

    Capytaine reuses the influence matrices and their LU factors within one frequency (of one body), so a
    frequency is never split; batches of ``n_jobs`` frequencies keep every process busy. Problems given
    grouped by body and frequency keep their order.
    """
    by_omega: dict[tuple, list] = {}
    for problem in problems:
        by_omega.setdefault((id(problem.body), float(problem.omega)), []).append(problem)
    groups = list(by_omega.values())
    size = n_jobs * max(1, math.ceil(len(groups) / (n_reports * n_jobs)))
    return [[p for g in groups[i:i + size] for p in g] for i in range(0, len(groups), size)]


def _solve(cpt, problems, progress: Callable[[int, int], None] | None, n_jobs: int = 1) -> list:
    """Solve with ``n_jobs`` Capytaine processes, calling ``progress(done, total)`` after each batch."""
    solver = cpt.BEMSolver()
    options = {"n_jobs": n_jobs, "progress_bar": False, "_check_wavelength": False, "_display_errors": False,
               "keep_details": False}
    if n_jobs > 1:
        options["n_threads"] = 1  # one BLAS thread per process: n_jobs processes share the cores
    results: list = []
    if progress is not None:
        progress(0, len(problems))  # the total is known (and shown) before the first, slowest batch
    for batch in _chunks(problems, n_jobs):
        try:
            with warnings.catch_warnings():
                # joblib's loky recycles a worker whose memory grew past 300 MB (it holds dense BEM matrices) and
                # reports it with this generic warning (joblib/joblib#869, loky PR #641); the recycling is
                # planned and the results are complete (the barge's 1.2 m band raised it 6 times and regenerated
                # the shipped database to 1e-15). A worker that really dies raises TerminatedWorkerError.
                warnings.filterwarnings("ignore", message="A worker stopped while some jobs were given",
                                        category=UserWarning)
                solved = solver.solve_all(batch, **options)
        except Exception as exc:  # Capytaine's own errors → one clear seakeep error
            raise HydroDBError(f"Capytaine failed: {type(exc).__name__}: {exc}") from exc
        failed = [r for r in solved if type(r).__name__.startswith("Failed")]
        if failed:
            raise HydroDBError(f"Capytaine failed on {len(failed)} problem(s), the first {failed[0].problem}: "
                               f"{getattr(failed[0], 'exception', 'unknown error')}")
        results += solved
        if progress is not None:
            progress(len(results), len(problems))
    return results


def _matrix(da) -> np.ndarray:
    """(influenced, radiating) 6 × 6 array in seakeep DOF order from a Capytaine DataArray."""
    return da.sel(influenced_dof=list(_CPT_DOFS), radiating_dof=list(_CPT_DOFS)).transpose(
        "influenced_dof", "radiating_dof").values.astype(float)


def _dof_matrix(values: np.ndarray) -> xr.DataArray:
    return xr.DataArray(values, dims=("influenced_dof", "radiating_dof"),
                        coords={"influenced_dof": list(_CPT_DOFS), "radiating_dof": list(_CPT_DOFS)})


def to_hydrodb(ds, spec: HullSpec, mesh: HullMesh, stiffness: np.ndarray, particulars: dict, *,
               source: dict) -> HydroDB:
    """Convert the Capytaine dataset of this computation into a seakeep :class:`HydroDB` (not validated).

    Conventions (e^{−iωt} → e^{+iωt}, DOF names, ω = 0 / ∞ rows → ``added_mass_zero`` / ``added_mass_inf``)
    are the capytaine engine's :func:`seakeep_capytaine.from_capytaine_dataset`; Capytaine's frame is
    moved to ship axes by the mesh origin. The particulars, the buoyancy-only stiffness and, when the
    hull file gives mass and radii of gyration, the mass matrix about the reference point are added.

    Parameters
    ----------
    ds : xarray.Dataset
        ``capytaine.assemble_dataset`` of the radiation/diffraction results.
    spec : HullSpec
        The hull description that was computed.
    mesh : HullMesh
        Its mesh (frame origin).
    stiffness : ndarray (6, 6)
        Hydrostatic stiffness about the reference point, buoyancy part only [N/m, N, N·m/rad].
    particulars : dict
        Hull particulars in SI and ship axes (``lpp``, ``beam``, ``draft`` [m],
        ``displacement_volume`` [m³], ``waterplane_area`` [m²], ``center_of_buoyancy`` (3,) [m],
        ``center_of_flotation`` (2,) [m]).
    source : dict
        Provenance stored as ``source_*`` attributes.
    """
    reference = mesh.reference_point
    ds = ds.assign(hydrostatic_stiffness=_dof_matrix(stiffness))
    if spec.mass is not None:
        cog = spec.cog if spec.cog is not None else reference
        loading = seakeep_core.LoadingCondition(mass=spec.mass, cog=cog, radii_of_gyration=spec.radii_of_gyration)
        ds["inertia_matrix"] = _dof_matrix(loading.mass_matrix(reference, spec.rho))
    db = from_capytaine_dataset(ds, reference_point=reference - mesh.origin, origin=mesh.origin,
                                validate=False, where=str(spec.path))
    attrs = db.dataset.attrs
    attrs.update({k: (np.asarray(v, dtype=float) if np.ndim(v) else float(v)) for k, v in particulars.items()})
    attrs.update({f"source_{k}": str(v) for k, v in source.items()})
    attrs["hydrostatics_gravity"] = "excluded"
    if spec.depth is not None:
        attrs["depth"] = float(spec.depth)
    return db


def compute_hydrodb(spec: HullSpec, *, progress: Callable[[int, int], None] | None = None,
                    mesh: HullMesh | None = None, n_jobs: int | None = None) -> HydroDB:
    """Mesh and solve a validated hull description with Capytaine; the HydroDB is not validated.

    Parameters
    ----------
    spec : HullSpec
        From :func:`load_hull_file`.
    progress : callable, optional
        Called as ``progress(done, total)`` [problems] after each batch of solved BEM problems (about
        every 10 %).
    n_jobs : int, optional
        Capytaine processes solving in parallel (joblib); default :func:`default_jobs`.
    mesh : HullMesh, optional
        A mesh of this condition (e.g. trimmed, :mod:`seakeep_capytaine._trim`); default the hull file's.

    Returns
    -------
    HydroDB
        The database, in memory.
    """
    cpt = _capytaine()
    start = time.perf_counter()
    bands = split_bands(spec) if mesh is None else [Band(spec=spec, check_omega=None)]
    meshes = [build_hull_mesh(b.spec) for b in bands] if mesh is None else [mesh]
    bodies = [_body(cpt, b.spec, m) for b, m in zip(bands, meshes, strict=True)]
    for band, body in zip(bands, bodies, strict=True):
        _check_wavelength(band.spec, body, spec.path)
    stiffness, particulars = _hydrostatics(cpt, spec, meshes[0])
    n_jobs = default_jobs() if n_jobs is None else int(n_jobs)
    groups = []  # per band: its own problems, then those at the next band's first frequency (the join check)
    for band, body in zip(bands, bodies, strict=True):
        check = [] if band.check_omega is None else _problems(cpt, band.spec, body, [band.check_omega])
        groups.append((_problems(cpt, band.spec, body), check))
    results = _solve(cpt, [p for own, check in groups for p in own + check], progress, n_jobs)
    datasets, checks, at = [], [], 0  # _solve keeps the order of problems grouped by body and frequency
    for own, check in groups:
        datasets.append(cpt.assemble_dataset(results[at:at + len(own)], hydrostatics=False))
        checks.append(cpt.assemble_dataset(results[at + len(own):at + len(own) + len(check)], hydrostatics=False)
                      if check else None)
        at += len(own) + len(check)
    joins = _joins(spec, bands, datasets, checks)
    source = {"engine": "capytaine", "file": spec.path, "capytaine_version": cpt.__version__,
              "hull_kind": spec.kind, "hull_panels": ", ".join(str(m.hull.nb_faces) for m in meshes),
              "lid_panels": ", ".join(str(0 if m.lid is None else m.lid.nb_faces) for m in meshes),
              "mesh_symmetry": ", ".join("port_starboard+fore_aft" if m.fore_aft else "port_starboard"
                                         for m in meshes),
              "compute_seconds": f"{time.perf_counter() - start:.1f}", "compute_jobs": n_jobs}
    if len(bands) > 1:
        source["mesh_bands"] = "; ".join(
            f"omega {b.spec.omega[0]:.4g}-{b.spec.omega[-1]:.4g} rad/s: {m.hull.nb_faces} hull + "
            f"{0 if m.lid is None else m.lid.nb_faces} lid panels" for b, m in zip(bands, meshes, strict=True))
        source["band_joins"] = joins
    return to_hydrodb(merge_bands(datasets), spec, meshes[0], stiffness, particulars, source=source)


def _check_wavelength(spec: HullSpec, body, where) -> None:
    """Warn when the shortest wave of ``spec`` is shorter than Capytaine's resolution of ``body``'s mesh."""
    shortest = 2 * np.pi * spec.g / float(np.max(spec.omega)) ** 2
    if shortest < body.minimal_computable_wavelength:
        warnings.warn(f"{where}: the shortest wave ({shortest:.3g} m at omega = {np.max(spec.omega):.3g} "
                      f"rad/s) is shorter than the mesh resolves ({body.minimal_computable_wavelength:.3g} m, "
                      "8 panel radii); refine [mesh] panel_size or lower omega_max", SeakeepWarning,
                      stacklevel=4)


def _joins(spec: HullSpec, bands, datasets, checks) -> str:
    """Describe (and warn beyond ``[mesh] band_tolerance``) the change of A, B, |F| at each band join."""
    parts = []
    for band, upper, check in zip(bands, datasets[1:], checks, strict=False):
        change = join_change(check, upper, band.check_omega)
        text = f"omega {band.check_omega:.4g} rad/s: " + ", ".join(
            f"{label} {value:.2%} ({dof})" for label, (value, dof) in zip("ABF", change.values(), strict=True))
        parts.append(text)
        if max(value for value, _ in change.values()) > spec.mesh.band_tolerance:
            warnings.warn(f"{spec.path}: at the band join {text} (largest relative change of a diagonal A, B or "
                          f"a DOF's |F| between the two meshes) exceeds [mesh] band_tolerance = "
                          f"{spec.mesh.band_tolerance:g}; refine the lower band's mesh or move the join lower",
                          SeakeepWarning, stacklevel=3)
    return "; ".join(parts)


def compute_hull_file(hull_file, out=None, *, progress: Callable[[int, int], None] | None = None,
                      overwrite: bool = False, n_jobs: int | None = None) -> Path:
    """Compute a hydro database with Capytaine from a hull TOML file and write seakeep netCDF.

    Parameters
    ----------
    hull_file : str or Path
        Hull description (``docs/hydro-compute.md``).
    out : str or Path, optional
        Output netCDF file; default ``[output] file`` of the hull file (``<name>.nc`` beside it).
    progress : callable, optional
        Called as ``progress(done, total)`` [problems] after each batch of solved BEM problems.
    n_jobs : int, optional
        Capytaine processes solving in parallel; default all available cores (:func:`default_jobs`).
    overwrite : bool, optional
        Replace an existing ``out`` even if seakeep did not write it (a seakeep netCDF is always
        replaced; anything else is refused before computing unless ``overwrite``).

    Returns
    -------
    Path
        The written netCDF file (written to a temporary file first, then moved into place).

    Raises
    ------
    AnalysisFileError
        The hull file is invalid.
    InputError
        ``out`` is a folder, or a file seakeep did not write and ``overwrite`` is false.
    PluginError
        Capytaine is not installed.
    HydroDBError
        Capytaine failed, or the result fails :meth:`HydroDB.validate` other than by asymmetry (which is
        reported as a SeakeepWarning, the database written as computed); nothing is written then.
    """
    spec = load_hull_file(hull_file)
    path = Path(out) if out is not None else spec.output
    seakeep_core.check_output_file(path, ours=seakeep_core.is_seakeep_netcdf, overwrite=overwrite)
    if spec.condition_drafts:  # a [conditions] draft × trim set (docs/hydro-compute.md)
        from ._trim import compute_conditions

        db = compute_conditions(spec, progress=progress)
    else:
        db = compute_hydrodb(spec, progress=progress, n_jobs=n_jobs)
    hint = ("refine [mesh] panel_size (Capytaine's A and B become symmetric as the panels shrink) or lower "
            "[frequencies] omega_max")
    if not spec.mesh.lid:
        hint = "set [mesh] lid = true: without a lid, irregular frequencies corrupt the results near them; or " + hint
    try:
        db.validate()
    except HydroDBError as exc:
        if "is not symmetric" not in str(exc):
            raise HydroDBError(f"{exc}. The computed database is not written: {hint}") from exc
        # Reported, never silently fixed: the database is written as Capytaine computed it.
        warnings.warn(f"{exc}. The database is written as computed; to reduce the asymmetry {hint}",
                      SeakeepWarning, stacklevel=2)
        db.validate(symmetry_rtol=np.inf)  # the remaining checks, without repeating the warning
    with seakeep_core.output_file(path, ours=seakeep_core.is_seakeep_netcdf, overwrite=overwrite) as tmp:
        db.to_netcdf(tmp)
    return path
