"""Draft × trim sets from one hull file: trimmed meshes and the assembled multi-condition database.

A trimmed condition (mean draft T at midship, trim by the stern t = T_aft − T_fwd over the length
between perpendiculars L) has the still waterline z = T + t/2 − (t/L) x in ship axes. The hull is
meshed up to the deepest end, T + |t|/2 plus a margin, rotated about the midship waterline point by
θ = −atan(t/L) so that this waterline is horizontal, clipped at the free surface by Capytaine and
given a lid on the new waterplane. Box and offsets hulls keep their shape above the design draft;
a Wigley hull is defined relative to its draft and is refused with trim by the hull file.

The BEM problem is solved in axes parallel to the still waterline, with the same reference point
(rotation centre) for every condition: A, B, the excitation and C of a trimmed condition refer to
those axes, which are turned by θ (0.5° for 1 m trim on 120 m) from the hull axes of the loading
condition. Hull particulars of a trimmed condition (centre of buoyancy) are likewise in those axes.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import attrs
import numpy as np

from seakeep_core import AnalysisFileError, HydroDB, concat_conditions

from ._hullfile import HullSpec
from ._mesh import HullMesh, build_hull_mesh, default_lid_z, default_panel_size

#: hull meshed above the deepest end of the trimmed waterline by this fraction of the draft
MARGIN = 0.1


def _lpp(spec: HullSpec) -> float:
    return spec.length if spec.kind != "offsets" else (spec.lpp or max(st[0] for st in spec.stations))


def condition_mesh(spec: HullSpec, draft: float, trim: float) -> HullMesh:
    """Mesh of one (draft [m], trim [m]) condition in Capytaine's frame (see the module docstring).

    ``spec.reference_point`` must be set (the common rotation centre of the set, ship axes).
    """
    if trim == 0.0:
        return build_hull_mesh(attrs.evolve(spec, draft=draft))
    import capytaine as cpt

    lpp = _lpp(spec)
    deepest = draft + abs(trim) / 2
    height = deepest + MARGIN * draft
    if spec.depth is not None:
        height = min(height, spec.depth)
    if height <= deepest:
        raise AnalysisFileError(f"{spec.path}: [conditions] draft {draft:g} m with trim {trim:g} m reaches "
                                f"{deepest:g} m at its deeper end, the hull depth {spec.depth:g} m")
    size = spec.mesh.panel_size or default_panel_size(attrs.evolve(spec, draft=draft))
    tall = build_hull_mesh(attrs.evolve(spec, draft=height, reference_point=None,
                                        mesh=attrs.evolve(spec.mesh, panel_size=size, lid=False, lid_z=None)))
    theta = -math.atan(trim / lpp)
    c, s = math.cos(theta), math.sin(theta)
    rot = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    pivot = np.array([lpp / 2, 0.0, draft])  # midship on the trimmed waterline (ship axes)
    reference = np.asarray(spec.reference_point, dtype=float)
    ref_earth = rot @ (reference - pivot)
    shift = np.array([ref_earth[0], 0.0, 0.0])  # Capytaine's origin above the reference point
    both = tall.hull.merged()  # both sides: the rotated, clipped hull is meshed without the symmetry
    vertices = (np.asarray(both.vertices) + tall.origin - pivot) @ rot.T - shift
    full = cpt.Mesh(vertices, np.asarray(both.faces), name=f"{spec.name} trim {trim:g} m", auto_check=False)
    hull = full.immersed_part()
    lid = None
    if spec.mesh.lid:
        lid_size = spec.mesh.lid_panel_size or size
        half_beam = float(np.max(np.abs(np.asarray(hull.vertices)[:, 1])))
        lid_z = spec.mesh.lid_z if spec.mesh.lid_z is not None else default_lid_z(
            attrs.evolve(spec, draft=draft), lpp, half_beam, lid_size)
        lid = hull.generate_lid(z=lid_z, faces_max_radius=lid_size / 2)
    origin = reference - np.array([0.0, 0.0, ref_earth[2]])
    return HullMesh(hull=hull, lid=lid, origin=origin, reference_point=reference, lpp=float(lpp),
                    beam=2.0 * float(np.max(np.abs(np.asarray(hull.vertices)[:, 1]))), draft=float(draft))


def compute_conditions(spec: HullSpec, *, progress: Callable[[int, int], None] | None = None) -> HydroDB:
    """Compute every (draft, trim) of ``spec``'s ``[conditions]`` and assemble one database.

    The reference point is the hull file's, or (L/2, 0, [hull] draft) for all conditions. ``progress``
    is called as ``progress(done, total)`` over the BEM problems of all conditions. One condition gives
    a single database carrying ``draft`` and ``trim`` attributes; several give a draft × trim grid
    (:func:`seakeep_core.concat_conditions`).
    """
    from ._compute import compute_hydrodb

    reference = spec.reference_point if spec.reference_point is not None else np.array(
        [_lpp(spec) / 2, 0.0, spec.draft])
    spec = attrs.evolve(spec, reference_point=np.asarray(reference, dtype=float))
    cases = [(d, t) for d in spec.condition_drafts for t in spec.condition_trims]
    extra = int(spec.zero_frequency) + int(spec.infinite_frequency)
    per_case = spec.omega.size * (6 + spec.heading.size) + 6 * extra
    dbs = []
    for n, (draft, trim) in enumerate(cases):
        def step(done, total, offset=n * per_case):
            if progress is not None:
                progress(offset + done, per_case * len(cases))

        sub = attrs.evolve(spec, draft=draft)
        db = compute_hydrodb(sub, progress=step, mesh=condition_mesh(sub, draft, trim))
        db.dataset.attrs.update(draft=float(draft), trim=float(trim))
        if trim != 0.0:
            db.dataset.attrs["trim_axes"] = "parallel to the still waterline (turned by atan(trim/lpp))"
        dbs.append(db)
    if len(dbs) == 1:
        return dbs[0]
    dims = tuple(d for d, values in (("draft", spec.condition_drafts), ("trim", spec.condition_trims))
                 if len(values) > 1)
    return concat_conditions(dbs, dims=dims)
