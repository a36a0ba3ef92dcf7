"""The polar diagram as one SVG element (a pure-Python string): the onboard page and reports draw one grid.

:func:`polar_svg` ``(ds, *, size=520, show_imo=True, title=None) -> str`` takes the Dataset of
:func:`~seakeep_core.decision.polar` and returns an ``<svg>`` element, north/head seas up, headings
clockwise, radius the speed. Every cell is a ``<path class="cell">`` with the data attributes

``data-heading_deg`` (polar angle [deg] in the polar's frame), ``data-course_deg`` (true course [deg]),
``data-speed_kn`` [kn], ``data-utilisation`` [-], ``data-governing`` (criterion id), ``data-status``
(0 green, 1 amber, 2 red), ``data-value`` and ``data-allowable`` (the governing criterion's statistic
and the allowable it is compared with, in the pack's report units) and ``data-units``.

IMO zones are ``<g class="imo-zone" data-zone="surf_riding|high_wave_attack|synchronous_roll|
parametric_roll">`` groups of hatched paths, the present heading/speed ``<g class="marker">``, the wave
directions ``<g class="waves">``. Nothing refers to an external resource.
"""

from __future__ import annotations

import math
from html import escape

import numpy as np
import xarray as xr

from ..errors import InputError

COLOURS = {0: "#2ca02c", 1: "#f5a623", 2: "#d62728"}
ZONE_STYLE = {"surf_riding": ("#1f3a93", 45), "high_wave_attack": ("#6a1b9a", -45),
              "synchronous_roll": ("#111111", 0), "parametric_roll": ("#00838f", 90)}
ZONE_LABELS = {"surf_riding": "surf-riding / broaching", "high_wave_attack": "successive high waves",
               "synchronous_roll": "synchronous rolling", "parametric_roll": "parametric rolling"}


def _num(x: float, digits: int = 5) -> str:
    x = float(x)
    return f"{x:.{digits}g}" if math.isfinite(x) else ("inf" if x > 0 else "nan")


def _nums(values, digits: int) -> list:
    """:func:`_num` of every element of an array (nested lists of the same shape)."""
    arr = np.asarray(values, dtype=float)
    fmt = f"%.{digits}g"
    flat = [fmt % x if math.isfinite(x) else ("inf" if x > 0 else "nan") for x in arr.ravel().tolist()]
    if arr.ndim <= 1:
        return flat
    n = arr.shape[-1]
    return [flat[k:k + n] for k in range(0, len(flat), n)]


def _xy(c: float, r: float, angle_deg):
    a = np.deg2rad(angle_deg)
    return c + r * np.sin(a), c - r * np.cos(a)


def heading_edges(heading_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Start and end angle [deg] of each heading's sector: half-way to its neighbours (periodic)."""
    order = np.argsort(np.mod(heading_deg, 360.0))
    h = np.mod(heading_deg, 360.0)[order]
    if h.size == 1:
        return np.array([heading_deg[0] - 180.0]), np.array([heading_deg[0] + 180.0])
    gap_after = np.diff(np.append(h, h[0] + 360.0))
    gap_before = np.roll(gap_after, 1)
    start, end = np.empty_like(h), np.empty_like(h)
    start[order], end[order] = h - gap_before / 2, h + gap_after / 2
    return start, end


def speed_edges(speed_kn: np.ndarray) -> np.ndarray:
    """Ring edges [kn]: 0, the mid-points between speeds, and half a step past the last."""
    s = np.asarray(speed_kn, dtype=float)
    if s.size == 1:
        return np.array([0.0, max(s[0], 1.0)])
    mid = (s[1:] + s[:-1]) / 2
    return np.concatenate([[max(0.0, s[0] - (mid[0] - s[0]))], mid, [s[-1] + (s[-1] - mid[-1])]])


def sector_path(c: float, r0: float, r1: float, a0: float, a1: float) -> str:
    """SVG path of an annular sector (radii r0 < r1 [px], angles a0 < a1 [deg] clockwise from up)."""
    large = 1 if a1 - a0 > 180 else 0
    x0, y0 = _xy(c, r1, a0)
    x1, y1 = _xy(c, r1, a1)
    outer = f"M{x0:.2f},{y0:.2f}A{r1:.2f},{r1:.2f} 0 {large} 1 {x1:.2f},{y1:.2f}"
    if r0 <= 1e-9:
        return f"{outer}L{c:.2f},{c:.2f}Z"
    x2, y2 = _xy(c, r0, a1)
    x3, y3 = _xy(c, r0, a0)
    return f"{outer}L{x2:.2f},{y2:.2f}A{r0:.2f},{r0:.2f} 0 {large} 0 {x3:.2f},{y3:.2f}Z"


def sector_paths(c: float, r0, r1, a0, a1) -> list[list[str]]:
    """:func:`sector_path` for every (angle sector i, ring j): radii ``r0``, ``r1`` (n_j,) [px], angles ``a0``,
    ``a1`` (n_i,) [deg]; the same strings, with the trigonometry done once in numpy."""
    r0, r1 = np.asarray(r0, dtype=float), np.asarray(r1, dtype=float)
    a0, a1 = np.deg2rad(np.asarray(a0, dtype=float))[:, None], np.deg2rad(np.asarray(a1, dtype=float))[:, None]
    large = (np.rad2deg(a1 - a0)[:, 0] > 180).astype(int).tolist()
    outer = [v.tolist() for v in (c + r1 * np.sin(a0), c - r1 * np.cos(a0), c + r1 * np.sin(a1),
                                              c - r1 * np.cos(a1))]
    inner = [v.tolist() for v in (c + r0 * np.sin(a1), c - r0 * np.cos(a1), c + r0 * np.sin(a0),
                                              c - r0 * np.cos(a0))]
    rings = [(f"{a:.2f}", f"{b:.2f}", a <= 1e-9) for a, b in zip(r0.tolist(), r1.tolist(), strict=True)]
    out = []
    for i, big in enumerate(large):
        row = []
        for j, (s0, s1, at_centre) in enumerate(rings):
            path = (f"M{outer[0][i][j]:.2f},{outer[1][i][j]:.2f}A{s1},{s1} 0 {big} 1 "
                    f"{outer[2][i][j]:.2f},{outer[3][i][j]:.2f}")
            if at_centre:
                row.append(f"{path}L{c:.2f},{c:.2f}Z")
            else:
                row.append(f"{path}L{inner[0][i][j]:.2f},{inner[1][i][j]:.2f}A{s0},{s0} 0 {big} 0 "
                           f"{inner[2][i][j]:.2f},{inner[3][i][j]:.2f}Z")
        out.append(row)
    return out


def polar_svg(ds: xr.Dataset, *, size: int = 520, show_imo: bool = True, title: str | None = None) -> str:
    """The polar diagram of ``ds`` (from :func:`polar`) as an ``<svg>`` string (module doc for the markup).

    Parameters
    ----------
    ds : xarray.Dataset
        A polar Dataset.
    size : int
        Width and height [px].
    show_imo : bool
        Draw the IMO zones present in ``ds`` (as toggleable groups).
    title : str, optional
        Caption above the diagram; default names the pack, Hs and the frame.
    """
    for name in ("utilisation", "governing", "status", "heading_deg", "speed_kn"):
        if name not in ds.variables:
            raise InputError(f"polar_svg needs a polar Dataset (from decision.polar); {name!r} is missing")
    margin, top = 70, 34
    radius = (size - 2 * margin) / 2
    c = margin + radius
    height = size + top
    edges_kn = speed_edges(ds["speed_kn"].values)
    scale = radius / edges_kn[-1]
    start, end = heading_edges(ds["heading_deg"].values)
    value, allowable, units = _governing_values(ds)
    north = ds.attrs.get("reference") == "north"
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" class="polar" width="{size}" height="{height}" '
           f'viewBox="0 {-top} {size} {height}" font-family="sans-serif" font-size="12">',
           f"<title>{escape(title or _title(ds))}</title>", _defs(),
           f'<text x="{size / 2:.1f}" y="{-top / 2 + 4:.1f}" text-anchor="middle" font-size="14">'
           f"{escape(title or _title(ds))}</text>", '<g class="cells" stroke="#ffffff" stroke-width="0.3">']
    paths = sector_paths(c, edges_kn[:-1] * scale, edges_kn[1:] * scale, start, end)
    course = ds["course_deg"].values if "course_deg" in ds.coords else ds["heading_deg"].values
    heading_s, course_s = _nums(ds["heading_deg"].values, 6), _nums(course, 6)
    speed_s = _nums(ds["speed_kn"].values, 5)
    util_s, value_s, allowable_s = _nums(ds["utilisation"].values, 4), _nums(value, 4), _nums(allowable, 4)
    status = ds["status"].values.astype(int).tolist()
    names = {g: escape(str(g)) for g in np.unique(ds["governing"].values)}
    gov = [[names[g] for g in row] for row in ds["governing"].values.tolist()]
    unit_names = {u: escape(str(u)) for u in np.unique(units)}
    units_s = [[unit_names[u] for u in row] for row in np.asarray(units).tolist()]
    for i in range(len(heading_s)):
        for j in range(len(speed_s)):
            out.append(f'<path class="cell" d="{paths[i][j]}" fill="{COLOURS[status[i][j]]}" '
                       f'data-heading_deg="{heading_s[i]}" data-course_deg="{course_s[i]}" '
                       f'data-speed_kn="{speed_s[j]}" data-utilisation="{util_s[i][j]}" '
                       f'data-governing="{gov[i][j]}" data-status="{status[i][j]}" '
                       f'data-value="{value_s[i][j]}" data-allowable="{allowable_s[i][j]}" '
                       f'data-units="{units_s[i][j]}"/>')
    out.append("</g>")
    if show_imo:
        out.extend(_zones(ds, c, scale, edges_kn, start, end))
    out.extend(_axes(ds, c, radius, edges_kn[-1], north))
    out.extend(_waves(ds, c, radius, north))
    out.extend(_marker(ds, c, scale))
    out.append("</svg>")
    return "\n".join(out)


def _title(ds) -> str:
    pack = ds.attrs.get("criteria_pack", "criteria")
    frame = "true courses" if ds.attrs.get("reference") == "north" else "heading relative to the waves"
    return f"{pack}: Hs {ds.attrs.get('hs', float('nan')):.2f} m, {frame}"


def _governing_values(ds):
    shape = ds["utilisation"].shape
    if "statistic" not in ds or "criterion" not in ds.dims:
        return np.full(shape, np.nan), np.full(shape, np.nan), np.full(shape, "", dtype=object)
    k = np.argmax(ds["per_criterion"].values, axis=0)
    scale = ds["report_scale"].values if "report_scale" in ds.coords else np.ones(ds.sizes["criterion"])
    allow = (ds["effective_allowable"] if "effective_allowable" in ds.coords else ds["allowable"]).values * scale
    stat = np.take_along_axis(ds["statistic"].values, k[None], axis=0)[0] * scale[k]
    units = np.asarray(ds["report_units"].values if "report_units" in ds.coords else [""] * scale.size)[k]
    return stat, allow[k], units


def _defs() -> str:
    patterns = []
    for zone, (colour, angle) in ZONE_STYLE.items():
        patterns.append(f'<pattern id="hatch-{zone}" width="7" height="7" patternUnits="userSpaceOnUse" '
                        f'patternTransform="rotate({angle})"><line x1="0" y1="0" x2="0" y2="7" stroke="{colour}" '
                        f'stroke-width="1.6"/></pattern>')
    marker = ('<marker id="arrowhead" markerWidth="8" markerHeight="8" refX="6" refY="4" orient="auto">'
              '<path d="M0,0L8,4L0,8Z" fill="#1565c0"/></marker>')
    return "<defs>" + "".join(patterns) + marker + "</defs>"


def _zones(ds, c, scale, edges_kn, start, end) -> list[str]:
    out = []
    for zone in ZONE_STYLE:
        name = f"imo_{zone}"
        if name not in ds:
            continue
        flags = ds[name].values
        out.append(f'<g class="imo-zone" data-zone="{zone}" fill="url(#hatch-{zone})" stroke="none">'
                   f'<title>IMO MSC.1/Circ.1228: {ZONE_LABELS[zone]}</title>')
        for i, j in zip(*np.nonzero(flags), strict=True):
            out.append(f'<path d="{sector_path(c, edges_kn[j] * scale, edges_kn[j + 1] * scale, start[i], end[i])}"/>')
        out.append("</g>")
    return out


def _axes(ds, c, radius, top_kn, north) -> list[str]:
    out = ['<g class="axes" fill="none" stroke="#555555" stroke-width="0.6">']
    step = 5.0 if top_kn > 8 else 1.0 if top_kn > 2 else 0.5
    rings = np.arange(step, top_kn + 1e-9, step)
    for s in rings:
        out.append(f'<circle cx="{c:.2f}" cy="{c:.2f}" r="{s / top_kn * radius:.2f}" stroke-dasharray="2,3"/>')
    out.append(f'<circle cx="{c:.2f}" cy="{c:.2f}" r="{radius:.2f}"/>')
    for a in range(0, 360, 30):
        x, y = _xy(c, radius, a)
        out.append(f'<line x1="{c:.2f}" y1="{c:.2f}" x2="{x:.2f}" y2="{y:.2f}" stroke-dasharray="1,4"/>')
    out.append('</g><g class="labels" fill="#222222">')
    names = {0: "N", 90: "E", 180: "S", 270: "W"} if north else {0: "head", 90: "90°", 180: "following",
                                                                 270: "270°"}
    for a in range(0, 360, 30):
        x, y = _xy(c, radius + 16, a)
        weight = ' font-weight="bold"' if a in names else ""
        out.append(f'<text x="{x:.1f}" y="{y + 4:.1f}" text-anchor="middle"{weight}>{names.get(a, f"{a}°")}</text>')
    for s in rings:
        x, y = _xy(c, s / top_kn * radius, 15)
        out.append(f'<text x="{x + 2:.1f}" y="{y:.1f}" font-size="10">{s:g} kn</text>')
    out.append("</g>")
    return out


def _waves(ds, c, radius, north) -> list[str]:
    """An arrow per wave system from where the waves come from towards the centre (outside the rings)."""
    ref = ds.attrs.get("wave_from_deg", 0.0)
    if "wave_system_direction" in ds.coords:
        froms = np.mod(270.0 - np.rad2deg(ds["wave_system_direction"].values), 360.0)
        hs = ds["wave_system_hs"].values
    else:
        froms, hs = np.array([ref]), np.array([ds.attrs.get("hs", np.nan)])
    out = ['<g class="waves" stroke="#1565c0" stroke-width="2.2" fill="#1565c0">']
    for f, h in zip(froms, hs, strict=True):
        angle = f if north else f - ref
        x0, y0 = _xy(c, radius + 64, angle)
        x1, y1 = _xy(c, radius + 36, angle)
        out.append(f'<line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" marker-end="url(#arrowhead)">'
                   f"<title>waves from {f:.0f}° true, Hs {h:.2f} m</title></line>")
    out.append("</g>")
    return out


def _marker(ds, c, scale) -> list[str]:
    if "present_heading_deg" not in ds.attrs or "present_speed_kn" not in ds.attrs:
        return []
    h, v = ds.attrs["present_heading_deg"], ds.attrs["present_speed_kn"]
    x, y = _xy(c, v * scale, h)
    return [f'<g class="marker" data-heading_deg="{_num(h, 6)}" data-speed_kn="{_num(v, 5)}">'
            f'<line x1="{c:.2f}" y1="{c:.2f}" x2="{x:.2f}" y2="{y:.2f}" stroke="#000000" stroke-width="1.5"/>'
            f'<circle cx="{x:.2f}" cy="{y:.2f}" r="6" fill="#ffffff" stroke="#000000" stroke-width="2.5"/>'
            f"<title>present: {h:.0f}°, {v:.1f} kn</title></g>"]
