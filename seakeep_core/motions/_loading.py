"""The loading condition: mass distribution and stability of one floating condition."""

from __future__ import annotations

import attrs
import numpy as np

from ..errors import HydroDBError, InputError


def _vector3(name):
    def convert(value):
        try:
            arr = np.asarray(value, dtype=float).reshape(3)
        except (TypeError, ValueError):
            raise InputError(f"{name} must be three numbers (x, y, z) in metres, got {value!r}") from None
        if not np.all(np.isfinite(arr)):
            raise InputError(f"{name} must be finite, got {value!r}")
        return arr
    return convert


def _optional_float(name, *, positive=False, allow_negative=True):
    def convert(value):
        if value is None:
            return None
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise InputError(f"{name} must be a number, got {value!r}") from None
        if not np.isfinite(x) or (positive and x <= 0) or (not allow_negative and x < 0):
            raise InputError(f"{name} must be {'> 0' if positive else 'finite'}, got {value!r}")
        return x
    return convert


def _where(hydrodb) -> str:
    return str(hydrodb.dataset.attrs.get("source_file", "<in-memory hydro database>"))


def _database_constants(hydrodb) -> tuple[float, float]:
    """ρ [kg/m³] and g [m/s²] of the database, refused unless finite and > 0."""
    rho, g = hydrodb.rho, hydrodb.g
    if not (np.isfinite(rho) and rho > 0 and np.isfinite(g) and g > 0):
        raise HydroDBError(f"{_where(hydrodb)}: rho = {rho!r} kg/m³ and g = {g!r} m/s² must be finite and > 0")
    return rho, g


def _database_volume(hydrodb, default):
    """The database's ``displacement_volume`` [m³] (``default`` if absent), refused unless finite and > 0."""
    value = hydrodb.attr("displacement_volume")
    if value is None:
        return default
    try:
        volume = float(value)
    except (TypeError, ValueError):
        volume = float("nan")
    if not (np.isfinite(volume) and volume > 0):
        raise HydroDBError(f"{_where(hydrodb)}: attribute 'displacement_volume' = {str(value)[:40]} m³ must be "
                           f"finite and > 0")
    return volume


def skew(v) -> np.ndarray:
    """Cross-product matrix [v]× with [v]× w = v × w."""
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


@attrs.frozen(kw_only=True)
class LoadingCondition:
    """Mass, centre of gravity, inertia and stability of one loading condition (SI).

    Parameters
    ----------
    mass : float, optional
        Ship mass [kg]. Give either ``mass`` or ``displacement``.
    displacement : float, optional
        Displaced volume ∇ [m³]; the mass is then ρ∇ with the database's water density.
    cog : sequence of 3 floats
        Centre of gravity (x, y, z) [m] in ship axes (x from AP, y to port, z up from the keel).
    radii_of_gyration : sequence of 3 floats, optional
        kxx, kyy, kzz [m] about axes through the COG.
    inertia : array_like (3, 3), optional
        Full inertia tensor about the COG [kg·m²] (instead of the radii).
    gmt, gml : float, optional
        Transverse and longitudinal metacentric heights [m] (solid); when omitted they are derived
        from the database's hydrostatics (``docs/motions.md``).
    free_surface_gmt, free_surface_gml : float
        Free-surface corrections [m] subtracted from GMT and GML (≥ 0).
    draft, trim : float, optional
        Mean draft [m] and trim [m, positive by the stern] of the condition; the database is
        selected or interpolated at this draft.
    name : str
        Label used in reports.
    """

    mass: float | None = attrs.field(default=None, converter=_optional_float("mass", positive=True))
    displacement: float | None = attrs.field(default=None,
                                             converter=_optional_float("displacement", positive=True))
    cog: np.ndarray = attrs.field(converter=_vector3("cog"), eq=False)
    radii_of_gyration: np.ndarray | None = attrs.field(
        default=None, converter=attrs.converters.optional(_vector3("radii_of_gyration")), eq=False)
    inertia: np.ndarray | None = attrs.field(default=None, eq=False)
    gmt: float | None = attrs.field(default=None, converter=_optional_float("gmt"))
    gml: float | None = attrs.field(default=None, converter=_optional_float("gml"))
    free_surface_gmt: float = attrs.field(default=0.0, converter=_optional_float("free_surface_gmt",
                                                                                 allow_negative=False))
    free_surface_gml: float = attrs.field(default=0.0, converter=_optional_float("free_surface_gml",
                                                                                 allow_negative=False))
    draft: float | None = attrs.field(default=None, converter=_optional_float("draft", positive=True))
    trim: float | None = attrs.field(default=None, converter=_optional_float("trim"))
    name: str = "loading condition"

    def __attrs_post_init__(self):
        if (self.mass is None) == (self.displacement is None):
            raise InputError("LoadingCondition needs exactly one of mass [kg] or displacement [m³]")
        if (self.radii_of_gyration is None) == (self.inertia is None):
            raise InputError("LoadingCondition needs exactly one of radii_of_gyration [m] or inertia [kg·m²]")
        if self.radii_of_gyration is not None and np.any(self.radii_of_gyration <= 0):
            raise InputError(f"radii_of_gyration must be > 0 m, got {self.radii_of_gyration.tolist()}")
        if self.inertia is not None:
            inertia = np.asarray(self.inertia, dtype=float)
            if inertia.shape != (3, 3) or not np.all(np.isfinite(inertia)):
                raise InputError(f"inertia must be a finite 3×3 matrix [kg·m²], got {self.inertia!r}")
            if not np.allclose(inertia, inertia.T, rtol=1e-9, atol=1e-9 * np.abs(inertia).max()):
                raise InputError("inertia tensor must be symmetric")
            if np.any(np.linalg.eigvalsh(inertia) <= 0):
                raise InputError(f"inertia tensor must be positive definite, eigenvalues "
                                 f"{np.linalg.eigvalsh(inertia).tolist()}")

    # -- mass properties -----------------------------------------------------------------------
    def ship_mass(self, rho: float) -> float:
        """Mass [kg] (from the displacement with density ``rho`` [kg/m³] when given as a volume)."""
        return self.mass if self.mass is not None else rho * self.displacement

    def inertia_about_cog(self, rho: float) -> np.ndarray:
        """Inertia tensor about the COG [kg·m²]."""
        if self.inertia is not None:
            return np.asarray(self.inertia, dtype=float)
        return self.ship_mass(rho) * np.diag(self.radii_of_gyration**2)

    def mass_matrix(self, reference_point, rho: float) -> np.ndarray:
        """6×6 rigid-body mass matrix about ``reference_point`` [kg, kg·m, kg·m²].

        With r = COG − reference point: M = [[m I, −m[r]×], [m[r]×, I_G − m[r]×[r]×]], so that the
        COG offset couples translations and rotations (e.g. M15 = m z_G, M24 = −m z_G).
        """
        m = self.ship_mass(rho)
        r = self.cog - np.asarray(reference_point, dtype=float)
        s = skew(r)
        out = np.zeros((6, 6))
        out[:3, :3] = m * np.eye(3)
        out[:3, 3:] = -m * s
        out[3:, :3] = m * s
        out[3:, 3:] = self.inertia_about_cog(rho) - m * s @ s
        return out

    # -- stability -------------------------------------------------------------------------------
    def metacentric_heights(self, hydrodb, *, unchecked=()) -> tuple[float, float]:
        """Effective (fluid) GMT and GML [m] including free-surface corrections.

        Solid values come from ``gmt``/``gml`` when given, else from the database hydrostatics
        (attributes ``hydrostatics_gravity`` = ``"excluded"``, or ``"included"`` together with
        ``hydrostatics_cog``); see ``docs/motions.md``. GMT (GML) ≤ 0 raises unless ``"roll"``
        (``"pitch"``) is in ``unchecked`` — a DOF held or stabilised by a restraint, checked by the solver.
        """
        solid = []
        for axis, given, index in (("GMT", self.gmt, 3), ("GML", self.gml, 4)):
            value = given if given is not None else self._gm_from_database(hydrodb, index, axis)
            solid.append(value)
        gmt = solid[0] - self.free_surface_gmt
        gml = solid[1] - self.free_surface_gml
        if gmt <= 0 and "roll" not in unchecked:
            raise InputError(f"{self.name}: transverse metacentric height GMT = {gmt:.4g} m (solid "
                             f"{solid[0]:.4g} m minus free-surface correction {self.free_surface_gmt:.4g} m) "
                             "must be > 0: the ship is unstable and linear motions are meaningless")
        if gml <= 0 and "pitch" not in unchecked:
            raise InputError(f"{self.name}: longitudinal metacentric height GML = {gml:.4g} m must be > 0")
        return gmt, gml

    def _gm_from_database(self, hydrodb, index: int, axis: str) -> float:
        ds = hydrodb.dataset
        rho, g = _database_constants(hydrodb)
        volume = self.ship_mass(rho) / rho
        c = float(ds["hydrostatic_stiffness"].values[index, index])
        mode = ds.attrs.get("hydrostatics_gravity")
        z_ref = hydrodb.reference_point[2]
        if mode == "excluded":
            # C = ρg(I_wp + ∇_db (z_B − z_ref)) is the buoyancy part about the reference point.
            db_volume = _database_volume(hydrodb, volume)
            km = z_ref + c / (rho * g * db_volume)
            return km - self.cog[2]
        if mode == "included":
            # C = ρg∇ GM0 with the gravity term of the COG used by the solver.
            db_volume = _database_volume(hydrodb, volume)
            cog0 = np.asarray(ds.attrs.get("hydrostatics_cog", np.nan), dtype=float).ravel()
            if cog0.size != 3 or not np.all(np.isfinite(cog0)):
                raise HydroDBError(f"{_where(hydrodb)}: attribute 'hydrostatics_cog' must be 3 finite "
                                   f"numbers [m], got {str(ds.attrs.get('hydrostatics_cog'))[:60]}")
            return c / (rho * g * db_volume) + cog0[2] - self.cog[2]
        raise InputError(f"{self.name}: {axis} is not given and the hydro database "
                         f"({ds.attrs.get('source_file', 'in memory')}) does not say whether its hydrostatic "
                         "stiffness includes gravity; give gmt and gml [m] in the loading condition")

    def restoring_matrix(self, hydrodb, *, unchecked=()) -> np.ndarray:
        """6×6 restoring matrix for this condition about the database reference point.

        Heave and heave–pitch coupling come from the waterplane (database), roll and pitch from
        C44 = ρg∇·GMT and C55 = ρg∇·GML with the effective metacentric heights, and the yaw
        couplings from the COG (C46 = −ρg∇(x_B − x_G) is taken as 0 for a ship in equilibrium).
        Whether the mass matches the database's displaced volume is checked by
        :class:`~seakeep_core.PhysicalChecks` (in :func:`~seakeep_core.solve_motions`), not here.
        ``unchecked`` names DOFs whose positive stiffness is not required here (see
        :meth:`metacentric_heights`).
        """
        rho, g = _database_constants(hydrodb)
        volume = self.ship_mass(rho) / rho
        _database_volume(hydrodb, None)  # a corrupt displacement_volume is refused here, naming it
        gmt, gml = self.metacentric_heights(hydrodb, unchecked=unchecked)
        c = np.array(hydrodb.dataset["hydrostatic_stiffness"].values, dtype=float)
        if c.shape != (6, 6) or not np.all(np.isfinite(c)):
            raise HydroDBError(f"{_where(hydrodb)}: hydrostatic_stiffness must be a finite 6×6 matrix, got "
                               f"shape {c.shape}")
        out = np.zeros((6, 6))
        out[2, 2] = c[2, 2]
        out[2, 3] = out[3, 2] = 0.5 * (c[2, 3] + c[3, 2])
        out[2, 4] = out[4, 2] = 0.5 * (c[2, 4] + c[4, 2])
        out[3, 3] = rho * g * volume * gmt
        out[4, 4] = rho * g * volume * gml
        if out[2, 2] <= 0 and "heave" not in unchecked:
            raise InputError(f"{self.name}: heave stiffness C33 = {out[2, 2]:.4g} N/m must be > 0")
        return out
