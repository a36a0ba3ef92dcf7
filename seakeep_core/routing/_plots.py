"""Figures of an optimised route: the route over the forecast Hs (small multiples) and utilisation along it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..plotting import _pyplot, draw_land, land_grid


def _hours(times, origin) -> np.ndarray:
    return (np.asarray(times, dtype="datetime64[s]") - np.datetime64(origin, "s")).astype(float) / 3600.0


def _track(result):
    lat = np.concatenate([result["lat_start"].values, result["lat_end"].values[-1:]])
    lon = np.concatenate([result["lon_start"].values, result["lon_end"].values[-1:]])
    t = np.concatenate([result["depart"].values, result["arrive"].values[-1:]]).astype("datetime64[s]")
    return lat, lon, t


def _position_at(result, when):
    """The ship's (lat, lon) at ``when`` along the route (linear along each leg, at rest while waiting)."""
    lat, lon, _ = _track(result)
    dep = result["depart"].values.astype("datetime64[s]")
    arr = result["arrive"].values.astype("datetime64[s]")
    when = np.datetime64(when, "s")
    if when <= dep[0]:
        return lat[0], lon[0]
    if when >= arr[-1]:
        return lat[-1], lon[-1]
    k = int(np.searchsorted(arr, when, side="left"))
    f = float(np.clip((when - dep[k]) / max(arr[k] - dep[k], np.timedelta64(1, "s")), 0.0, 1.0))
    return lat[k] + f * (lat[k + 1] - lat[k]), lon[k] + f * (lon[k + 1] - lon[k])


def _hs_fields(forecast, times, la0, la1, lo0, lo1):
    """(lon, lat, Hs per panel time, gridded) of the forecast in the box; a spectral record gives Hs = 4√m0 of
    its spectra (:func:`~seakeep_core.metocean.mean_hs` of the record interpolated at each time), at its sites
    (``gridded`` False: points) or cells."""
    from ..metocean import is_spectral, mean_hs

    stamps = times.astype("datetime64[ns]")
    if not is_spectral(forecast):
        box = forecast.sel(lat=slice(la0, la1), lon=slice(lo0, lo1))
        return box["lon"].values, box["lat"].values, box["hs"].interp(time=stamps).values, True
    from ..metocean._spectra import _LAT_NAMES, _LON_NAMES, _coordinate, _site_positions

    lat_name, lon_name = _coordinate(forecast, _LAT_NAMES, "latitude"), _coordinate(forecast, _LON_NAMES, "longitude")
    record = forecast["time"].values
    stamps = np.clip(stamps, record[0], record[-1])
    at = [mean_hs(forecast[["efth"]].interp(time=[t])) for t in stamps]
    if "site" in forecast["efth"].dims:
        hs = np.stack([h.transpose("site").values for h in at])
        return _site_positions(forecast, lon_name), _site_positions(forecast, lat_name), hs, False
    hs = np.stack([h.transpose(lat_name, lon_name).values for h in at])
    return forecast[lon_name].values.astype(float), forecast[lat_name].values.astype(float), hs, True


def plot_route_map(result, forecast, path, *, land=None, panels: int = 4, tick_hours: float = 6.0) -> Path:
    """Small multiples: the route (red) and the great circle (dashed) over the forecast's total Hs at
    ``panels`` times from departure to arrival, the ship's position at each, land filled from ``land``
    (a LandMask), time ticks every ``tick_hours`` [h] along the route. A spectral forecast draws Hs = 4√m0 of its
    spectra, at its sites (dots) or cells. PNG; axes latitude/longitude [deg]."""
    plt = _pyplot()
    lat, lon, t = _track(result)
    gc_lat, gc_lon = result["gc_lat"].values, result["gc_lon"].values
    pad = 1.0
    la0, la1 = min(lat.min(), gc_lat.min()) - pad, max(lat.max(), gc_lat.max()) + pad
    lo0, lo1 = min(lon.min(), gc_lon.min()) - pad, max(lon.max(), gc_lon.max()) + pad
    grid = land_grid(land.is_land, (la0, la1), (lo0, lo1)) if land else None
    times = t[0] + (t[-1] - t[0]) * np.linspace(0.0, 1.0, panels)
    field_lon, field_lat, hs_all, gridded = _hs_fields(forecast, times, la0, la1, lo0, lo1)
    vmax = float(np.nanmax(hs_all))
    # sites: a scale spanning the values met (a few sites of similar Hs would all look alike from 0)
    vmin = 0.0 if gridded else max(0.0, float(np.nanmin(hs_all)) - 0.1 * max(vmax - float(np.nanmin(hs_all)), 0.5))
    aspect = 1.0 / np.cos(np.deg2rad(0.5 * (la0 + la1)))
    ratio = (la1 - la0) * aspect / (lo1 - lo0)  # panel height / width
    cols = panels if ratio > 1.2 else min(panels, 2)
    rows = int(np.ceil(panels / cols))
    width = 3.4 if cols > 2 else 4.8
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols + 1.2, width * ratio * rows + 0.8),
                             layout="constrained", squeeze=False, sharex=True, sharey=True)
    hours = _hours(t, t[0])
    ticks = np.arange(tick_hours, hours[-1], tick_hours)
    tick_lat, tick_lon = np.interp(ticks, hours, lat), np.interp(ticks, hours, lon)
    mesh = None
    for k, ax in enumerate(axes.ravel()):
        if k >= panels:
            ax.set_visible(False)
            continue
        if gridded:
            mesh = ax.pcolormesh(field_lon, field_lat, hs_all[k], shading="nearest", cmap="viridis", vmin=vmin,
                                 vmax=vmax)
        else:
            ax.set_facecolor("0.8")
            mesh = ax.scatter(field_lon, field_lat, c=hs_all[k], s=140, cmap="viridis", vmin=vmin, vmax=vmax,
                              edgecolors="k", linewidths=0.6, zorder=3, label="spectral sites")
            if field_lon.size <= 30:
                for x, y, h in zip(field_lon, field_lat, hs_all[k], strict=True):
                    ax.annotate(f"{h:.2f} m", (x, y), xytext=(7, 5), textcoords="offset points", fontsize=7,
                                zorder=7)
        draw_land(ax, grid)
        ax.plot(gc_lon, gc_lat, "--", color="white", lw=1.4, label="great circle", zorder=4)
        ax.plot(lon, lat, "-", color="tab:red", lw=2.0, label="optimised route", zorder=5)
        ax.plot(tick_lon, tick_lat, "|", color="tab:red", ms=7, mew=1.5, zorder=5)
        ship = _position_at(result, times[k])
        ax.plot(ship[1], ship[0], "o", color="white", mec="k", ms=8, zorder=6, label="ship")
        ax.plot(lon[[0, -1]], lat[[0, -1]], "s", color="tab:red", mec="k", ms=6, zorder=6)
        ax.set_title(f"{np.datetime_as_string(times[k], unit='m')} UTC (+{_hours([times[k]], t[0])[0]:.0f} h)",
                     fontsize=9)
        ax.set_xlim(lo0, lo1)
        ax.set_ylim(la0, la1)
        ax.set_aspect(aspect)
        if k % cols == 0:
            ax.set_ylabel("latitude [deg]")
        if k // cols == rows - 1:
            ax.set_xlabel("longitude [deg]")
    axes.ravel()[0].legend(fontsize=7, loc="lower left", framealpha=0.8)
    fig.colorbar(mesh, ax=axes, label="total significant wave height Hs [m]", shrink=0.7)
    fig.suptitle(f"optimised route {result.attrs['duration_h']:.1f} h vs great circle "
                 f"{result.attrs['gc_duration_h']:.1f} h at service speed (ticks every {tick_hours:g} h)",
                 fontsize=10)
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return Path(path)


def plot_utilisation_along_route(result, path) -> Path:
    """Utilisation per leg against time from departure, route vs great circle, with the speed sailed. PNG."""
    plt = _pyplot()
    origin = result["depart"].values[0]
    dep = _hours(result["depart"].values, origin)
    arr = _hours(result["arrive"].values, origin)
    fig, (ax, sx) = plt.subplots(2, 1, figsize=(9, 5.6), sharex=True, layout="constrained",
                                 gridspec_kw={"height_ratios": [2, 1]})
    limit = float(result.attrs["utilisation_limit"])
    ax.hlines(result["utilisation"].values, dep, arr, color="tab:red", lw=1.8, label="optimised route (tables)")
    if "recheck_utilisation" in result:
        ax.plot(0.5 * (dep + arr), result["recheck_utilisation"].values, ".", color="k", ms=3,
                label="re-check (direct kernel)")
    gc_t = _hours(result["gc_depart"].values, origin)
    gc_u = result["gc_utilisation"].values
    gc_end = np.append(gc_t[1:], float(result.attrs["gc_duration_h"]))
    ax.hlines(gc_u, gc_t, gc_end, color="tab:blue", lw=1.4,
              label=f"great circle at service speed ({int(result.attrs['gc_legs_violated'])} legs violated, "
                    f"{int(result.attrs.get('gc_legs_on_land', 0))} cross land)")
    if "imo_limited" in result and bool(result["imo_limited"].any()):
        imo = result["imo_limited"].values.astype(bool)
        ax.plot(0.5 * (dep + arr)[imo], result["utilisation"].values[imo], "v", color="tab:purple", ms=7, zorder=5,
                label="faster speed closed by an IMO Circ.1228 zone")
    ax.axhline(limit, color="k", lw=0.8)
    ax.text(0.0, limit, f" limit {limit:g}", va="bottom", fontsize=8)
    ax.set_ylabel("max utilisation over criteria [-]")
    ax.set_title("utilisation along the route (statistic / allowable, largest over criteria)", fontsize=10)
    ax.legend(fontsize=8, loc="best", framealpha=0.9)
    ax.grid(alpha=0.3)
    sx.hlines(result["speed_kn"].values, dep, arr, color="tab:red", lw=1.8, label="speed through the water")
    sx.set_ylabel("speed [kn]")
    sx.set_ylim(0.0, 1.1 * float(result["speed_kn"].max()))
    sx.set_xlabel("time from departure [h]")
    wait = result["wait_h"].values > 0
    if np.any(wait):
        for a, w in zip(dep[wait], result["wait_h"].values[wait], strict=True):
            sx.axvspan(a - w, a, color="0.8", lw=0)
        sx.plot([], [], color="0.8", lw=6, label="waiting")
    sx.legend(fontsize=8, loc="lower right")
    sx.grid(alpha=0.3)
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return Path(path)
