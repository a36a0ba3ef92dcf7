"""The ``aqwa`` hydro-database engine: AQWA ``.AH1`` → seakeep schema.

Conventions converted:

* phase: AQWA phases are lags, x(t) = |X| cos(ωt − φ) (ANSYS Aqwa reference manual: "a positive
  phase angle indicates that a parameter reaches its peak value after the wave crest has passed
  the CoG"; checked on the WEC-Sim cylinder ``.LIS``, where velocity RAO phases are displacement
  phases − 90°) → X = |X| e^{−iφ} for e^{+iωt};
* phase reference: the wave crest at the structure's CoG, which is the reference point here;
* heading: AQWA directions are of propagation relative to the x-axis (0° = travelling along +x),
  the same as seakeep's; −180° and 180° coincide and are merged after checking they agree;
* units: from g and ρ in GENERAL.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import ClassVar

import numpy as np

import seakeep_core
from seakeep_core import HydroDB, HydroDBError, SeakeepWarning
from seakeep_core.parsing import infer_units

from ._ah1 import AH1, read_ah1

#: relative tolerance when merging directions that coincide after wrapping (−180°/180°)
DUPLICATE_RTOL = 1e-3


def _headings(ah: AH1):
    wrapped_deg = np.round(np.mod(ah.heading_deg, 360.0), 6) % 360.0  # −180 and 180 coincide
    unique, inverse = np.unique(wrapped_deg, return_inverse=True)
    return np.deg2rad(unique), inverse


def _frequency_matrices(ah: AH1, block: str, body: int, nf: int) -> np.ndarray:
    entries = ah.frequency_matrices.get(block)
    if not entries:
        raise HydroDBError(f"{ah.path}: no {block} block (frequency-dependent {block.lower()} matrices)")
    if any(k[0] != k[1] and body in k[:2] for k in entries):
        warnings.warn(f"{ah.path}: {block} coupling between bodies is dropped (a seakeep database holds one "
                      "rigid body)", SeakeepWarning, stacklevel=4)
    out = np.empty((nf, 6, 6))
    for ifr in range(1, nf + 1):
        if (body, body, ifr) not in entries:
            raise HydroDBError(f"{ah.path}: {block} is missing for body {body} at frequency {ifr} "
                               f"(omega {ah.omega[ifr - 1]:.6g} rad/s)")
        out[ifr - 1] = entries[body, body, ifr][0]
    return out


def _excitation(ah: AH1, body: int, headings, inverse) -> np.ndarray:
    nf, nh = ah.omega.size, ah.heading_deg.size
    out = np.full((nf, headings.size, 6), np.nan + 0j)
    for ih in range(1, nh + 1):
        for ifr in range(1, nf + 1):
            entry = ah.force.get((body, ih, ifr))
            if entry is None:
                raise HydroDBError(f"{ah.path}: FORCERAO is missing for body {body}, heading "
                                   f"{ah.heading_deg[ih - 1]:g} deg, frequency {ah.omega[ifr - 1]:.6g} rad/s")
            amplitude, phase_deg, line = entry
            value = amplitude * np.exp(-1j * np.deg2rad(phase_deg))  # AQWA phase lag → e^{+iωt} lead
            j = inverse[ih - 1]
            if not np.isnan(out[ifr - 1, j, 0]):
                if not np.allclose(out[ifr - 1, j], value, rtol=DUPLICATE_RTOL,
                                   atol=DUPLICATE_RTOL * np.abs(value).max()):
                    raise HydroDBError(f"{ah.path}, line {line}: FORCERAO at heading {ah.heading_deg[ih - 1]:g} "
                                       f"deg differs from the heading that coincides with it after wrapping to "
                                       f"[0, 360) deg ({np.rad2deg(headings[j]):g} deg)")
                continue
            out[ifr - 1, j] = value
    return out


def _point(ah: AH1, block: str, body: int, required: bool = False):
    value = ah.points.get(block, {}).get(body)
    if value is None and required:
        raise HydroDBError(f"{ah.path}: no {block} for body {body} (the reference point of the database)")
    return value


class AqwaEngine(seakeep_core.HydroDBEngine):
    """ANSYS AQWA hydrodynamic database (``.AH1``), about the structure's CoG."""

    name: ClassVar[str] = "aqwa"
    description: ClassVar[str] = "ANSYS AQWA hydrodynamic databases (.AH1)"
    suffixes: ClassVar[tuple[str, ...]] = (".ah1",)
    url: ClassVar[str] = "https://ansyshelp.ansys.com/public/Views/Secured/corp/v251/en/aqwa_ref/aqwaref_intro_phaseangle.html"

    def guess_can_open(self, path) -> bool:
        """An ``.AH1`` file whose first data line starts with three integers (NB NH NF)."""
        try:
            if Path(path).suffix.lower() not in self.suffixes:
                return False
            with open(path, "rb") as handle:
                head = handle.read(4096).decode("latin-1")
        except (OSError, TypeError, ValueError):
            return False
        for line in head.splitlines():
            text = line.strip()
            if text and not text.startswith("*"):
                fields = text.split()
                return len(fields) >= 3 and all(f.isdigit() for f in fields[:3])
        return False

    def open(self, path, *, body: int | None = None, length_unit_m: float | None = None,
             mass_unit_kg: float | None = None, origin=(0.0, 0.0, 0.0)) -> HydroDB:
        """Read an ``.AH1`` file into a hydro database.

        Parameters
        ----------
        path : path-like
            The ``.AH1`` file.
        body : int, optional
            Body number (1-based) when the file holds several structures.
        length_unit_m, mass_unit_kg : float, optional
            Sizes of the file's length unit [m] and mass unit [kg]; recognised from g and ρ if omitted.
        origin : sequence of 3 floats
            Position [m] of AQWA's fixed-reference-axes origin in seakeep ship axes; the database
            reference point is the body's CoG, shifted by this.

        Returns
        -------
        HydroDB
        """
        ah = read_ah1(path)
        if body is None:
            if ah.n_bodies != 1:
                raise HydroDBError(f"{path}: the file holds {ah.n_bodies} structures; choose one with body=")
            body = 1
        if not 1 <= body <= ah.n_bodies:
            raise HydroDBError(f"{path}: body must be 1…{ah.n_bodies}, got {body!r}")
        offset = np.asarray(origin, dtype=float)
        if offset.shape != (3,) or not np.all(np.isfinite(offset)):
            raise HydroDBError(f"{path}: origin must be 3 finite coordinates [m], got {origin!r}")
        gen = ah.general
        units = infer_units(gen["g"], gen["rho"], where=f"{path}, line {gen['line']} (GENERAL)",
                            length_unit_m=length_unit_m, mass_unit_kg=mass_unit_kg)
        length, mass, how = units.length_m, units.mass_kg, units.describe()
        omega = ah.omega
        if np.any(omega < 0) or np.any(np.diff(omega) <= 0):
            raise HydroDBError(f"{path}: frequencies must be ≥ 0 rad/s and strictly increasing, got "
                               f"{omega.tolist()}")
        if not gen["depth"] > 0:
            raise HydroDBError(f"{path}, line {gen['line']}: water depth must be > 0, got {gen['depth']:g}")
        headings, inverse = _headings(ah)
        mfac, ffac = units.matrix_factor(), units.force_factor()
        for block in ("HYDSTIFFNESS", "MASS"):
            if body not in ah.matrices.get(block, {}):
                raise HydroDBError(f"{path}: no {block} matrix for body {body}")
        extra = {"mass_matrix": ah.matrices["MASS"][body][0] * mfac}
        # ADDEDMASS_HF is A at 100 rad/s, within 0.8 % of WAMIT's A(∞) on the sphere. ADDEDMASS_LF (at
        # 0.001 rad/s) is not used as A(0): in finite depth its heave term is 60 % above WAMIT's ω = 0 limit.
        high = ah.matrices.get("ADDEDMASS_HF", {}).get((body, body))
        if high is not None:
            extra["added_mass_inf"] = high[0] * mfac
        cog = _point(ah, "COG", body, required=True) * length + offset
        rho, g = gen["rho"] * mass / length**3, gen["g"] * length
        stiffness = ah.matrices["HYDSTIFFNESS"][body][0] * mfac
        hull = {"waterplane_area": stiffness[2, 2] / (rho * g)}
        for block, key, scale in (("COB", "center_of_buoyancy", length), ("DRAFT", "draft", length),
                                  ("DISPLACEMENT", "displacement_volume", length**3)):
            value = _point(ah, block, body)
            if value is not None:
                hull[key] = value * scale + (offset if block == "COB" else 0.0)
        hull = {k: (v.item() if np.size(v) == 1 else v) for k, v in hull.items()}
        ds = seakeep_core.build_dataset(
            omega=omega, heading=headings,
            added_mass=_frequency_matrices(ah, "ADDEDMASS", body, omega.size) * mfac,
            radiation_damping=_frequency_matrices(ah, "DAMPING", body, omega.size) * mfac,
            excitation=_excitation(ah, body, headings, inverse) * ffac, hydrostatic_stiffness=stiffness,
            rho=rho, g=g, water_depth=gen["depth"] * length, reference_point=cog, extra=extra,
            source={"units": how, "body": body}, **hull)
        # AQWA's stiffness is about the CoG, where the weight term vanishes: it is the total restoring.
        ds.attrs.update(hydrostatics_gravity="included", hydrostatics_cog=cog)
        return HydroDB(ds)
