"""The ``wamit`` hydro-database engine: WAMIT numeric output to the seakeep schema.

Conventions (formats.md §4.5): WAMIT uses Re{X e^{+iωt}} like seakeep, phases relative to the
incident wave at the global origin X = Y = 0, and BETA = direction of wave propagation relative
to +x in degrees; seakeep's heading is BETA mod 360° in radians and the phase is moved to the
reference point (the body origin XBODY).
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

import seakeep_core
from seakeep_core import HydroDB, HydroDBEngine, HydroDBError, SeakeepWarning

from ._assemble import K_AB, K_C, K_F, K_RAO, Scale, hydrostatics, n_bodies, radiation, wave_table
from ._metadata import FAMILY, Metadata, family, read_metadata
from ._numeric import read_table

NUMERIC = (".1", ".2", ".3", ".3fk", ".3sc", ".4", ".hst")
EXCITATION = {"auto": (".3", ".2"), "diffraction": (".3",), "haskind": (".2",)}


def _option(name: str, user, found: tuple[float, str] | None, default: float, unit: str,
            allow_inf: bool = False) -> tuple[float, str]:
    """Resolve a dimensional constant: user option, else the run's metadata, else a warned default."""
    if user is not None:
        try:
            value = float(user)
        except (TypeError, ValueError):
            raise HydroDBError(f"wamit option {name}={user!r} is not a number") from None
        if not (value > 0 and (np.isfinite(value) or allow_inf)):
            raise HydroDBError(f"wamit option {name}={user!r} must be > 0{' (or inf)' if allow_inf else ''}")
        if found is not None and not np.isclose(found[0], value, rtol=1e-6):
            warnings.warn(f"WAMIT: {name}={value:g} {unit} given, but {found[1]} says {found[0]:g}; using "
                          f"{value:g}", SeakeepWarning, stacklevel=4)
        return value, "option"
    if found is not None:
        if not (found[0] > 0 and (np.isfinite(found[0]) or allow_inf)):
            raise HydroDBError(f"WAMIT: {found[1]} gives {name} = {found[0]:g}; expected > 0 (pass {name}= "
                               f"to override)")
        return float(found[0]), found[1]
    warnings.warn(f"WAMIT: the run's files do not give {name}; assuming {default:g} {unit} (pass {name}= to "
                  f"set it)", SeakeepWarning, stacklevel=4)
    return default, "default"


def _match(grid: np.ndarray, other: np.ndarray, ref: Path, path: Path, what: str, unit: str) -> None:
    """Both grids must hold the same values (relative 1e-5: files print 6 or 7 digits), else name the gap."""
    for a, b, file_a, file_b in ((grid, other, ref, path), (other, grid, path, ref)):
        missing = a[~np.isclose(b[None, :], a[:, None], rtol=1e-5, atol=1e-9).any(axis=1)]
        if missing.size:
            raise HydroDBError(f"{file_b}: missing {what} {missing[0]:.7g} {unit} (present in {file_a.name})")


def _hull(c: np.ndarray, rho: float, g: float, ref: np.ndarray, body) -> dict:
    """Hull particulars from the restoring matrix and the .out/.mmx metadata (``ref`` in ship axes)."""
    hull: dict = {}
    if c[2, 2] > 0:
        hull["waterplane_area"] = c[2, 2] / (rho * g)
        # C34 = ρg∫(y − y_r)dA, C35 = −ρg∫(x − x_r)dA about the reference point
        hull["center_of_flotation"] = (ref[0] - c[2, 4] / c[2, 2], ref[1] + c[2, 3] / c[2, 2])
    if body.volume is not None:
        hull["displacement_volume"] = body.volume
    if body.cob is not None:
        hull["center_of_buoyancy"] = ref + body.cob
    return hull


class WamitEngine(HydroDBEngine):
    """WAMIT ``.1``/``.3``/``.hst`` output (and the same files written by Capytaine, HAMS, Wadam…).

    Open any member file of the run (``sphere.1``, ``sphere.out`` …) or its stem; siblings with
    the same stem are found (case-insensitively). See ``docs/engines/wamit.md``.
    """

    name = "wamit"
    description = "WAMIT numeric output (.1, .3/.2, .hst; optional .4, .3fk/.3sc, .out/.pot/.mmx metadata)"
    suffixes = FAMILY
    url = "https://www.wamit.com/manualv7.4/"

    def guess_can_open(self, path) -> bool:
        """True for WAMIT numeric files, for metadata files with a ``.1`` sibling, and for a run's stem."""
        try:
            p = Path(path)
            if p.is_dir():
                return False
            suffix = p.suffix.lower()
            if suffix in NUMERIC:
                return True
            if suffix in FAMILY:
                if suffix == ".out":
                    with open(p, "rb") as fh:
                        if b"WAMIT" not in fh.read(4096):
                            return False
                return (p.parent / (p.stem + ".1")).is_file()
            return not p.exists() and (p.parent / (p.name + ".1")).is_file()
        except Exception:  # the contract: never raise
            return False

    def open(self, path, *, rho=None, g=None, ulen=None, water_depth=None, body=None,
             transposed_radiation: bool = False, iperout=None, excitation: str = "auto",
             read_rao: bool = False, origin=(0.0, 0.0, 0.0)) -> HydroDB:
        """Read a WAMIT run.

        Parameters
        ----------
        path : path-like
            A member file of the run or its stem.
        rho : float, optional
            Water density [kg/m³]; WAMIT files do not store it (``.frc`` form 2 does). Default 1025
            with a warning.
        g : float, optional
            Gravity [m/s²]; default from ``.out``/``.mmx``/``.gdf``, else 9.81 with a warning.
        ulen : float, optional
            WAMIT length scale ULEN [m]; default from ``.out``/``.mmx``/``.gdf``, else 1 with a warning.
        water_depth : float, optional
            Depth [m] (``inf`` deep); default from ``.out``/``.pot``, else ``inf`` with a warning.
        body : int, optional
            1-based body number of a multi-body run (required when there are several).
        transposed_radiation : bool
            The ``.1`` has I = radiating, J = influenced DOF (Capytaine's exporter).
        iperout : int, optional
            Meaning of the first column: 1 period [s], 2 ω [rad/s], 3 KL, 4 νL; default from
            ``.cfg``/``config.wam``, else 1.
        excitation : {"auto", "diffraction", "haskind"}
            Use ``.3`` (diffraction), ``.2`` (Haskind), or ``.3`` falling back to ``.2``.
        read_rao : bool
            Also read the ``.4`` motion RAOs into a ``motion_rao`` variable.
        origin : sequence of 3 floats
            Position [m] of WAMIT's global origin in seakeep ship axes (x = 0 at the AP, z = 0 at
            the keel); added to XBODY and the centres of buoyancy, flotation and gravity.

        Returns
        -------
        HydroDB
            SI, e^{+iωt}, per unit wave amplitude, phases relative to the wave at the body origin.
        """
        path = Path(path)
        files = family(path)
        if excitation not in EXCITATION:
            raise HydroDBError(f"wamit option excitation={excitation!r}; expected one of "
                               f"{', '.join(EXCITATION)}")
        exc_suffix = next((s for s in EXCITATION[excitation] if s in files), None)
        needed = ((".1", ".1" in files), (" or ".join(EXCITATION[excitation]), exc_suffix),
                  (".hst", ".hst" in files), (".4", ".4" in files or not read_rao))
        missing = [s for s, ok in needed if not ok]
        if missing:
            raise HydroDBError(f"{path}: the WAMIT run lacks {', '.join(missing)} (found: "
                               f"{', '.join(sorted(files)) or 'nothing'} beside {path.name})")
        meta = read_metadata(files)
        scale, provenance = self._scale(meta, rho, g, ulen, water_depth, iperout)
        tab1, tab3, tabh = (read_table(files[s], s) for s in (".1", exc_suffix, ".hst"))
        nb = max(n_bodies(tab1, (1, 2)), n_bodies(tabh, (0, 1)))
        b = self._body(body, nb, meta, path)
        rad = radiation(tab1, scale, b, transposed_radiation)
        omega, beta, xbar = wave_table(tab3, scale, b)
        _match(rad.omega, omega, files[".1"], files[exc_suffix], "frequency", "rad/s")
        info = meta.body(b - 1)
        xbody = info.xbody if info.xbody is not None else np.zeros(4)
        if xbody[3] != 0:
            raise HydroDBError(f"{path}: body {b} has PHIBODY = {xbody[3]:g} deg; rotated body frames are "
                               f"not supported (rerun with PHIBODY = 0)")
        heading = np.mod(np.deg2rad(beta), 2 * np.pi)
        order = np.argsort(heading, kind="stable")
        if np.any(np.diff(heading[order]) == 0):
            raise HydroDBError(f"{files[exc_suffix]}: two BETA values give the same heading mod 360 deg "
                               f"({beta.tolist()} deg)")
        heading = heading[order]
        try:
            shift = np.asarray(origin, dtype=float).reshape(3)
        except (TypeError, ValueError):
            shift = np.full(3, np.nan)
        if not np.all(np.isfinite(shift)):
            raise HydroDBError(f"wamit option origin={origin!r}: expected 3 finite numbers [m]")
        ref = xbody[:3]
        phase = seakeep_core.conventions.wave_phase_at(ref[0], ref[1], omega[:, None], heading[None, :],
                                                       (0.0, 0.0, 0.0), scale.water_depth, scale.g)[..., None]

        def wave(suffix: str, factor: np.ndarray) -> np.ndarray:
            """A (ω, heading, DOF) wave-frequency table, dimensional, phase moved to the reference point."""
            w, bt, x = (omega, beta, xbar) if suffix == exc_suffix else wave_table(
                read_table(files[suffix], suffix), scale, b)
            _match(omega, w, files[exc_suffix], files[suffix], "frequency", "rad/s")
            _match(beta, bt, files[exc_suffix], files[suffix], "heading BETA", "deg")
            return x[:, order] * factor / phase

        force = scale.rho * scale.g * scale.ulen ** K_F
        extra = {name: wave(sfx, force) for name, sfx in
                 (("froude_krylov", ".3fk"), ("diffraction", ".3sc")) if sfx in files}
        if rad.added_mass_inf is not None:
            extra["added_mass_inf"] = rad.added_mass_inf
        if rad.added_mass_zero is not None:
            extra["added_mass_zero"] = rad.added_mass_zero
        if info.mass is not None:
            extra["mass_matrix"] = info.mass * scale.rho * scale.ulen ** K_AB
        c = hydrostatics(tabh, b) * scale.rho * scale.g * scale.ulen ** K_C
        ds = seakeep_core.build_dataset(
            omega=omega, heading=heading, added_mass=rad.added_mass, radiation_damping=rad.damping,
            excitation=wave(exc_suffix, force), hydrostatic_stiffness=c, rho=scale.rho, g=scale.g,
            water_depth=scale.water_depth, reference_point=ref + shift, extra=extra,
            source={"solver": "WAMIT", "excitation_file": files[exc_suffix].name,
                    "transposed_radiation": transposed_radiation, **provenance},
            **_hull(c, scale.rho, scale.g, ref + shift, info))
        if info.cog is not None:  # the .hst holds hydrostatic and gravitational restoring for this CoG
            ds.attrs.update(hydrostatics_gravity="included", hydrostatics_cog=ref + shift + info.cog)
        if read_rao:
            ds["motion_rao"] = (("speed", "omega", "heading", "influenced_dof"),
                                wave(".4", scale.ulen ** -K_RAO.astype(float))[None],
                                {"units": "m/m, rad/m",
                                 "long_name": "motion RAO from the WAMIT .4 file, e^{+iωt}"})
        return HydroDB(ds)

    # -- helpers -----------------------------------------------------------------------------------
    @staticmethod
    def _scale(meta: Metadata, rho, g, ulen, water_depth, iperout) -> tuple[Scale, dict[str, str]]:
        values = {
            "rho": _option("rho", rho, meta.rho, seakeep_core.conventions.SEAWATER_DENSITY, "kg/m³"),
            "g": _option("g", g, meta.g, 9.81, "m/s²"),
            "ulen": _option("ulen", ulen, meta.ulen, 1.0, "m"),
            "water_depth": _option("water_depth", water_depth, meta.water_depth, np.inf, "m", allow_inf=True),
        }
        mode = iperout if iperout is not None else (meta.iperout[0] if meta.iperout else 1)
        if mode not in (1, 2, 3, 4):
            where = "option iperout" if iperout is not None else meta.iperout[1]
            raise HydroDBError(f"WAMIT {where} = {mode!r}: expected 1 (period), 2 (ω), 3 (KL) or 4 (νL)")
        provenance = {f"{k}_from": v[1] for k, v in values.items()}
        return Scale(*(v[0] for v in values.values()), iperout=mode), provenance

    @staticmethod
    def _body(body, nb: int, meta: Metadata, path: Path) -> int:
        names = [f"{k + 1}" + (f" ({meta.bodies[k].name})" if k < len(meta.bodies) and meta.bodies[k].name
                               else "") for k in range(min(nb, 8))] + (["…"] if nb > 8 else [])
        if body is None:
            if nb > 1:
                raise HydroDBError(f"{path}: the WAMIT run has {nb} bodies: {', '.join(names)}; choose one "
                                   f"with body=<number>")
            return 1
        if not isinstance(body, (int, np.integer)) or isinstance(body, bool) or not 1 <= body <= nb:
            raise HydroDBError(f"{path}: body={body!r}; expected an integer among {', '.join(names)}")
        return int(body)
