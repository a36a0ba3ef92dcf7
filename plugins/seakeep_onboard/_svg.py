"""The polar as an inline SVG: one hoverable annular cell per (heading, speed), North up.

Angle = the polar's heading (true course for ``reference="north"``, clockwise from the top), radius =
speed. Each cell carries its numbers as ``data-*`` attributes (heading, speed, utilisation, status,
governing criterion, its value and allowable), so the page shows them on hover and tests read the
DOM instead of pixels. IMO zones are hatched overlays in ``<g class="imo-zone" data-zone=…>``.
"""

from __future__ import annotations

import html

import numpy as np

import seakeep_core as sk

from ._payload import GRID_DIMS, zone_names

SIZE = 560  # px, square
RADIUS = 220  # px, outer ring
COLOURS = ("#2f9e44", "#f59f00", "#e03131")  # green, amber, red
HATCH = ("#1c3f94", "#6b2f94", "#0b7285", "#862e9c", "#5c3d10")


def _xy(angle, radius):
    """Screen point of a polar angle [rad, clockwise from the top] and radius [px]."""
    c = SIZE / 2
    return c + radius * np.sin(angle), c - radius * np.cos(angle)


def _cell_paths(angles, speeds):
    """SVG path data of the annular cells, (n_heading, n_speed), and the radius scale [px per m/s]."""
    step = 2 * np.pi / angles.size if angles.size > 1 else 2 * np.pi
    edges = np.concatenate([[0.0], (speeds[1:] + speeds[:-1]) / 2,
                            [speeds[-1] + (speeds[-1] - speeds[-2]) / 2 if speeds.size > 1 else 1.0]])
    r = RADIUS * edges / edges[-1]
    a0, a1 = angles[:, None] - step / 2, angles[:, None] + step / 2
    ri, ro = r[None, :-1], r[None, 1:]
    xo0, yo0 = _xy(a0, ro)
    xo1, yo1 = _xy(a1, ro)
    xi1, yi1 = _xy(a1, ri)
    xi0, yi0 = _xy(a0, ri)
    ro, ri = np.broadcast_to(ro, xo0.shape), np.broadcast_to(ri, xo0.shape)
    return [[f"M{xo0[i, j]:.1f},{yo0[i, j]:.1f}A{ro[i, j]:.1f},{ro[i, j]:.1f} 0 0 1 {xo1[i, j]:.1f},{yo1[i, j]:.1f}"
             f"L{xi1[i, j]:.1f},{yi1[i, j]:.1f}A{ri[i, j]:.1f},{ri[i, j]:.1f} 0 0 0 {xi0[i, j]:.1f},{yi0[i, j]:.1f}Z"
             for j in range(xo0.shape[1])] for i in range(xo0.shape[0])], RADIUS / edges[-1]


def _governing_numbers(ds):
    """Value and allowable of the governing criterion per cell (SI), when the polar carries statistics."""
    if "statistic" not in ds or "allowable" not in ds.coords:
        return None, None
    stat = ds["statistic"].transpose("criterion", *GRID_DIMS).values
    idx = np.argmax(ds["per_criterion"].transpose("criterion", *GRID_DIMS).values, axis=0)
    value = np.take_along_axis(stat, idx[None], axis=0)[0]
    return value, np.asarray(ds["allowable"].values, float)[idx]


def _grid(ds, paths):
    util = ds["utilisation"].values
    status = ds["status"].values.astype(int)
    gov = ds["governing"].values.astype(str)
    heading_deg = np.rad2deg(ds["ship_heading"].values)
    speed_kn = sk.conventions.ms_to_knots(ds["speed"].values)
    value, allowable = _governing_numbers(ds)
    cells = []
    for i in range(util.shape[0]):
        for j in range(util.shape[1]):
            extra = "" if value is None else f' data-value="{value[i, j]:.6g}" data-allowable="{allowable[i, j]:.6g}"'
            cells.append(f'<path class="cell" d="{paths[i][j]}" fill="{COLOURS[status[i, j]]}" '
                         f'data-heading_deg="{heading_deg[i]:.6g}" data-speed_kn="{speed_kn[j]:.6g}" '
                         f'data-utilisation="{util[i, j]:.9g}" data-status="{status[i, j]}" '
                         f'data-governing="{html.escape(gov[i, j])}"{extra}/>')
    return cells


def _zones(ds, paths):
    defs, groups = [], []
    for k, name in enumerate(zone_names(ds)):
        colour = HATCH[k % len(HATCH)]
        angle = 45 + 40 * k
        defs.append(f'<pattern id="hatch-{name}" width="6" height="6" patternUnits="userSpaceOnUse" '
                    f'patternTransform="rotate({angle})"><line x1="0" y1="0" x2="0" y2="6" stroke="{colour}" '
                    'stroke-width="1.6"/></pattern>')
        mask = ds[name].values.astype(bool)
        cells = "".join(f'<path d="{paths[i][j]}"/>' for i, j in zip(*np.nonzero(mask), strict=True))
        groups.append(f'<g class="imo-zone" data-zone="{name}" fill="url(#hatch-{name})" stroke="{colour}" '
                      f'stroke-width="0.4" pointer-events="none">{cells}</g>')
    return defs, groups


def _axes(speeds_kn, scale_kn):
    c = SIZE / 2
    parts = []
    for kn in np.unique(np.round(np.linspace(0, speeds_kn[-1], 4)))[1:]:
        rr = kn * scale_kn
        parts.append(f'<circle cx="{c}" cy="{c}" r="{rr:.1f}" fill="none" stroke="#495057" stroke-width="0.6" '
                     f'stroke-dasharray="3,3"/><text x="{c + 3}" y="{c - rr - 2:.1f}" class="tick">{kn:g} kn</text>')
    for deg in range(0, 360, 30):
        x, y = _xy(np.deg2rad(deg), RADIUS)
        tx, ty = _xy(np.deg2rad(deg), RADIUS + 16)
        parts.append(f'<line x1="{c}" y1="{c}" x2="{x:.1f}" y2="{y:.1f}" stroke="#495057" stroke-width="0.4"/>'
                     f'<text x="{tx:.1f}" y="{ty + 4:.1f}" text-anchor="middle" class="tick">{deg:03d}°</text>')
    return parts


def _wave_arrow(ds):
    wave_from = np.deg2rad(float(ds.attrs.get("wave_from_deg", 0.0)))
    if ds.attrs.get("reference") == "waves":
        wave_from = 0.0  # the reference waves come from the top of a relative polar
    x0, y0 = _xy(wave_from, RADIUS + 48)
    x1, y1 = _xy(wave_from, RADIUS + 26)
    return (f'<g class="wave-arrow"><line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" '
            'stroke="#1864ab" stroke-width="3" marker-end="url(#arrowhead)"/>'
            f'<text x="{x0:.1f}" y="{y0 - 6:.1f}" text-anchor="middle" class="tick">waves from '
            f'{float(ds.attrs.get("wave_from_deg", 0.0)) % 360:03.0f}°</text></g>')


def _marker(ds, scale_kn):
    if "present_heading_deg" not in ds.attrs or "present_speed_kn" not in ds.attrs:
        return ""
    heading, kn = float(ds.attrs["present_heading_deg"]), float(ds.attrs["present_speed_kn"])
    c = SIZE / 2
    x, y = _xy(np.deg2rad(heading), kn * scale_kn)
    tip_x, tip_y = _xy(np.deg2rad(heading), RADIUS)
    return (f'<g class="marker" data-heading_deg="{heading:.6g}" data-speed_kn="{kn:.6g}">'
            f'<line x1="{c}" y1="{c}" x2="{tip_x:.1f}" y2="{tip_y:.1f}" stroke="#000" stroke-width="1.5" '
            f'stroke-dasharray="6,3"/><circle cx="{x:.1f}" cy="{y:.1f}" r="7" fill="none" stroke="#000" '
            'stroke-width="3"/></g>')


def polar_svg(ds) -> str:
    """One ``<svg>`` element of a polar Dataset (from ``seakeep_core.decision.polar``)."""
    ds = ds.transpose(*GRID_DIMS, ...)
    speeds_kn = sk.conventions.ms_to_knots(ds["speed"].values)
    paths, scale = _cell_paths(ds["ship_heading"].values, ds["speed"].values)
    scale_kn = scale * sk.conventions.KNOT
    defs, zones = _zones(ds, paths)
    defs.append('<marker id="arrowhead" markerWidth="8" markerHeight="8" refX="4" refY="4" orient="auto">'
                '<path d="M0,0 L8,4 L0,8 Z" fill="#1864ab"/></marker>')
    title = "true course" if ds.attrs.get("reference") == "north" else "heading relative to the waves (0 = head)"
    return (f'<svg xmlns="http://www.w3.org/2000/svg" id="polar-svg" viewBox="-40 -40 {SIZE + 80} {SIZE + 80}" '
            f'width="{SIZE + 80}" height="{SIZE + 80}" role="img" aria-label="polar diagram, angle = {title}, '
            f'radius = speed"><style>.tick{{font:11px sans-serif;fill:#212529}}'
            '.cell{stroke:#fff;stroke-width:0.3}.cell:hover{stroke:#000;stroke-width:1.5}</style>'
            f'<defs>{"".join(defs)}</defs><g class="cells">{"".join(_grid(ds, paths))}</g>{"".join(zones)}'
            f'{"".join(_axes(speeds_kn, scale_kn))}{_wave_arrow(ds)}{_marker(ds, scale_kn)}</svg>')
