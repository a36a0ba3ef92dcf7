"""Figures of a voyage study: utilisation over departures, and the route over the hindcast's mean Hs."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..metocean import is_spectral, mean_hs
from ..plotting import _pyplot, draw_land, land_grid


def plot_voyage_utilisation(result, path, *, success_rate: float = 0.9) -> Path:
    """Voyage maximum normalised response per departure (left) and its distribution (right), PNG."""
    plt = _pyplot()
    u = result["max_utilisation"].values
    dep = result["departure"].values
    fig, (ax, hx) = plt.subplots(1, 2, figsize=(10, 3.6), gridspec_kw={"width_ratios": [3, 1]}, sharey=True,
                                 layout="constrained")
    ok = u <= 1.0
    ax.plot(dep[ok], u[ok], ".", ms=3, color="tab:green", label="success")
    ax.plot(dep[~ok], u[~ok], ".", ms=3, color="tab:red", label="failure")
    ax.axhline(1.0, color="k", lw=0.8)
    design = float(np.quantile(u, success_rate))
    ax.axhline(design, color="tab:blue", lw=0.8, ls="--", label=f"{100 * success_rate:.0f} % of voyages below")
    ax.set_xlabel("departure (UTC)")
    ax.set_ylabel("voyage maximum normalised response [-]")
    ax.set_title(f"{result.attrs.get('route', '')}: success rate {100 * float(result['success_rate']):.1f} % "
                 f"of {u.size} voyages", fontsize=10)
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    hx.hist(u, bins=40, orientation="horizontal", color="0.6")
    hx.axhline(1.0, color="k", lw=0.8)
    hx.axhline(design, color="tab:blue", lw=0.8, ls="--")
    hx.set_xlabel("voyages")
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return Path(path)


def _point_positions(ds, name: str) -> np.ndarray:
    """A position coordinate [deg] per point (WW3 writes site positions per time too: the first is used)."""
    var = ds[name]
    return np.asarray(var.isel(time=0).values if "time" in var.dims else var.values, dtype=float)


def plot_route_map(route, hindcast, path, *, step: float = 3600.0, coastline: bool = True) -> Path:
    """The route (waypoints and track) over the hindcast's mean Hs on a plate-carrée map, PNG.

    A spectral record is drawn as the Hs of its mean spectrum per grid cell, or per site (markers). With
    ``coastline`` the land of global-land-mask (the routing land mask's raster) is filled in grey; axes are
    latitude/longitude [deg].
    """
    plt = _pyplot()
    track = route.track(step)
    fig, ax = plt.subplots(figsize=(8, 4.8), layout="constrained")
    if is_spectral(hindcast):
        field = mean_hs(hindcast)
        lat_name = "latitude" if "latitude" in hindcast.variables else "lat"
        lon_name = "longitude" if "longitude" in hindcast.variables else "lon"
        lat, lon = _point_positions(hindcast, lat_name), _point_positions(hindcast, lon_name)
        label = "Hs of the record's mean spectrum [m]"
    else:
        field, lat, lon = hindcast["hs"].mean("time"), hindcast["lat"].values, hindcast["lon"].values
        label = "mean Hs over the record [m]"
    if "site" in field.dims:
        mesh = ax.scatter(lon, lat, c=field.values, cmap="Blues", edgecolors="k", s=40, zorder=3,
                          label="spectral record sites")
    else:
        mesh = ax.pcolormesh(lon, lat, field.transpose(*[d for d in field.dims if "lat" in d],
                                                       *[d for d in field.dims if "lon" in d]).values,
                             shading="nearest", cmap="Blues")
    fig.colorbar(mesh, ax=ax, label=label, shrink=0.6, pad=0.02)
    if coastline:
        from global_land_mask import globe  # the 1 km raster loads on import: only when drawn

        draw_land(ax, land_grid(globe.is_land, ax.get_ylim(), ax.get_xlim()))
    line_lon = np.concatenate([route.waypoints[:1, 1], track["lon_deg"], route.waypoints[-1:, 1]])
    line_lat = np.concatenate([route.waypoints[:1, 0], track["lat_deg"], route.waypoints[-1:, 0]])
    ax.plot(line_lon, line_lat, color="tab:red", lw=1.8, label="route (geodesic legs)")
    ax.plot(route.waypoints[:, 1], route.waypoints[:, 0], "o", color="tab:red", ms=4)
    ax.annotate("departure", (route.waypoints[0, 1], route.waypoints[0, 0]), textcoords="offset points",
                xytext=(5, 5), fontsize=8)
    ax.annotate("arrival", (route.waypoints[-1, 1], route.waypoints[-1, 0]), textcoords="offset points",
                xytext=(5, -10), fontsize=8)
    ax.set_xlabel("longitude [deg]")
    ax.set_ylabel("latitude [deg]")
    ax.set_aspect(1.0 / np.cos(np.deg2rad(np.mean(lat))))
    ax.set_title(f"{route.name}: {route.distance / 1852:.0f} nm, {route.duration / 86400:.1f} days", fontsize=10)
    ax.legend(fontsize=8, loc="best")
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return Path(path)
