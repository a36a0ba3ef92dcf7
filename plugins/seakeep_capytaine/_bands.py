"""Frequency-banded meshes: each ``[[mesh.band]]`` solves its frequencies on a mesh of its own.

A fine mesh is only needed where the waves are short: the base ``[mesh]`` solves ω below the first
band's ``omega_min``, each band the frequencies from its ``omega_min`` up to the next band's. The
results are merged into one database (docs/hydro-compute.md). A(0) comes from the base mesh (the
long-wave limit), A(∞) from the finest (last) band. The first frequency of every band is also solved
on the mesh below it: the relative change of A, B and |F| there (:func:`join_change`) measures the
step at the join, is stored in the database's ``source_band_joins`` attribute and warned about above
``[mesh] band_tolerance``.
"""

from __future__ import annotations

import attrs
import numpy as np
import xarray as xr

from ._hullfile import HullSpec, MeshOptions

#: Capytaine variables compared at a band join
_JOIN_VARIABLES = ("added_mass", "radiation_damping", "excitation_force")


@attrs.frozen(kw_only=True)
class Band:
    """One mesh and the frequencies it solves.

    Attributes
    ----------
    spec : HullSpec
        The hull description restricted to this band (its ω [rad/s], mesh options, A(0)/A(∞) flags).
    check_omega : float or None
        The first frequency of the next band [rad/s], also solved on this band's mesh (None for the last).
    """

    spec: HullSpec
    check_omega: float | None


def split_bands(spec: HullSpec) -> list[Band]:
    """The base mesh and every ``[[mesh.band]]`` as hull descriptions of their own frequency ranges.

    Parameters
    ----------
    spec : HullSpec
        A validated hull description with ``spec.mesh.bands`` (validated by the hull-file reader: every
        band holds at least one frequency).

    Returns
    -------
    list of Band
        In increasing frequency; a spec without bands gives one band, the spec itself.
    """
    if not spec.mesh.bands:
        return [Band(spec=spec, check_omega=None)]
    edges = [b.omega_min for b in spec.mesh.bands]
    base = attrs.evolve(spec.mesh, bands=())
    meshes = [base] + [MeshOptions(**{**attrs.asdict(base, recurse=False),
                                      **{k: v for k, v in attrs.asdict(b).items() if k != "omega_min"}})
                       for b in spec.mesh.bands]
    lows, highs = [-np.inf, *edges], [*edges, np.inf]
    bands = []
    for i, (mesh, low, high) in enumerate(zip(meshes, lows, highs, strict=True)):
        omega = spec.omega[(spec.omega >= low) & (spec.omega < high)]
        above = spec.omega[spec.omega >= high]
        band = attrs.evolve(spec, mesh=mesh, omega=omega, zero_frequency=spec.zero_frequency and i == 0,
                            infinite_frequency=spec.infinite_frequency and i == len(meshes) - 1)
        bands.append(Band(spec=band, check_omega=float(above[0]) if above.size else None))
    return bands


def join_change(lower: xr.Dataset, upper: xr.Dataset, omega: float) -> dict[str, tuple[float, str]]:
    """Relative change of A, B and F at a band join, from the lower band's mesh to the upper band's.

    For A and B: max over the DOFs i of |ΔX_ii| / |X_ii| (diagonal terms). For F: max over DOFs of
    max_β |ΔF_i(β)| / max_β |F_i(β)| (the change relative to the DOF's largest force over headings).
    DOFs whose term is below 1e-3 of the largest of the same kind (translations, rotations) are skipped:
    e.g. surge damping of a long barge at beam-sea frequencies, whose relative change means nothing.

    Parameters
    ----------
    lower, upper : xarray.Dataset
        Capytaine datasets (``assemble_dataset``) holding ``omega`` [rad/s].
    omega : float
        The join frequency [rad/s].

    Returns
    -------
    dict
        ``{"added_mass": (change [-], DOF name), "radiation_damping": ..., "excitation_force": ...}``.
    """
    change = {}
    for name in _JOIN_VARIABLES:
        a, b = (ds[name].sel(omega=omega) for ds in (lower, upper))
        dofs = list(b.influenced_dof.values)
        if name == "excitation_force":
            scale = np.abs(b).max("wave_direction").sel(influenced_dof=dofs).values
            delta = np.abs(a - b).max("wave_direction").sel(influenced_dof=dofs).values
        else:
            scale = np.abs(np.diagonal(b.sel(influenced_dof=dofs, radiating_dof=dofs).values))
            delta = np.abs(np.diagonal((a - b).sel(influenced_dof=dofs, radiating_dof=dofs).values))
        rotation = np.array([d in ("Roll", "Pitch", "Yaw") for d in dofs])
        significant = np.zeros(len(dofs), dtype=bool)
        for kind in (rotation, ~rotation):
            significant |= kind & (scale > 1e-3 * np.max(scale[kind], initial=0.0))
        ratio = np.where(significant, delta / np.where(significant, scale, 1.0), -np.inf)
        k = int(np.argmax(ratio))
        change[name] = (float(ratio[k]), str(dofs[k]).lower())
    return change


def merge_bands(datasets: list[xr.Dataset]) -> xr.Dataset:
    """One Capytaine dataset from the bands' datasets (disjoint frequencies), sorted by ω."""
    if len(datasets) == 1:
        return datasets[0]
    merged = xr.concat(datasets, dim="omega", data_vars="minimal", coords="minimal", compat="override",
                       join="outer", combine_attrs="override")
    return merged.sortby("omega")
