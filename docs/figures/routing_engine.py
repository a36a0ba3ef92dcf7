"""Figures of docs/routing-engine.md: Zermelo's linear shear (graph paths against the exact extremal) and the
route around Brittany over the land mask.

    python docs/figures/routing_engine.py [OUT_DIR]      # default: docs/figures
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from pyproj import Geod
from scipy.integrate import solve_ivp

from seakeep_core.routing import LandMask, corridor_graph, earliest_arrival, planar_graph

T_STAR, THETA0 = 3.055707, np.deg2rad(56.7947)


def _zermelo(ax):
    x = np.round(np.arange(41) * 0.1, 12)
    y = np.round(np.arange(-3, 13) * 0.1, 12)
    for stencil, colour in ((8, "tab:red"), (16, "tab:orange"), (32, "tab:blue")):
        g = planar_graph(x, y, start=(0.0, 0.0), end=(4.0, 0.0), stencil=stencil)

        def edge_time(edges, t, g=g):
            c = g.mid_lat[edges]
            ce = c * np.cos(g.heading[edges])
            disc = 1.0 - c**2 + ce**2
            gs = ce + np.sqrt(np.maximum(disc, 0.0))
            ok = (disc >= 0) & (gs > 0)
            tt = np.where(ok, g.length[edges] / np.where(ok, gs, 1.0), np.inf)[:, None]
            return np.broadcast_to(tt, t.shape), np.zeros(t.shape, dtype=np.int64)

        r = earliest_arrival(g, 0.0, edge_time, max_speed=2.2)
        ax.plot(g.lon[r.nodes], g.lat[r.nodes], "-", color=colour, lw=1.4,
                label=f"{stencil} directions: T = {r.arrival:.4f} (+{(r.arrival / T_STAR - 1) * 100:.2f} %)")

    # the exact extremal: heading θ(t) with tan θ = tan θ0 − t, ship speed 1 through a current u = y
    def rhs(t, s):
        theta = np.arctan(np.tan(THETA0) - t)
        return [np.cos(theta) + s[1], np.sin(theta)]

    sol = solve_ivp(rhs, (0.0, T_STAR), [0.0, 0.0], max_step=1e-3, rtol=1e-10, atol=1e-12)
    ax.plot(sol.y[0], sol.y[1], "k--", lw=1.2, label=f"exact extremal: T* = {T_STAR}")
    ax.plot([0, 4], [0, 0], "o", color="k", ms=4)
    ax.set_xlabel("x [-]")
    ax.set_ylabel("y [-]")
    ax.set_title("Zermelo: ship speed 1, current u = y along x, grid h = 0.1")
    ax.set_aspect("equal")
    ax.set_ylim(-0.1, 1.6)
    ax.legend(loc="upper left", fontsize=8, framealpha=0.9, ncol=2)


def _brittany(ax):
    south, north = (47.3, -3.8), (49.0, -4.0)
    g = corridor_graph(south, north, spacing_nm=3.0, width_nm=160.0, stencil=32)

    def edge_time(edges, t):
        return np.broadcast_to((g.length[edges] / 7.0)[:, None], t.shape), np.zeros(t.shape, dtype=np.int64)

    r = earliest_arrival(g, 0.0, edge_time, max_speed=7.0)
    lat = np.linspace(46.9, 49.5, 400)
    lon = np.linspace(-6.6, -1.8, 500)
    land = LandMask().is_land(*np.meshgrid(lat, lon, indexing="ij"))
    ax.pcolormesh(lon, lat, land, cmap=matplotlib.colors.ListedColormap(["#dbe9f6", "#c8b88a"]), shading="auto",
                  rasterized=True)
    ax.plot(g.lon, g.lat, ".", color="0.45", ms=1.0, label=f"graph nodes at sea ({g.n_nodes}, 3 nm)")
    gc = np.array(Geod(ellps="WGS84").npts(south[1], south[0], north[1], north[0], 100))
    ax.plot(gc[:, 0], gc[:, 1], "k--", lw=1.0, label="great circle (crosses land)")
    ax.plot(g.lon[r.nodes], g.lat[r.nodes], "-", color="tab:red", lw=1.6,
            label=f"fastest route, 32 directions: {g.length[r.edges].sum() / 1852:.0f} nm")
    ax.plot([south[1], north[1]], [south[0], north[0]], "o", color="k", ms=4)
    ax.set_xlabel("longitude [deg E]")
    ax.set_ylabel("latitude [deg N]")
    ax.set_title("Around Brittany: land from global-land-mask")
    ax.set_aspect(1 / np.cos(np.deg2rad(48.2)))
    ax.set_xlim(lon[0], lon[-1])
    ax.set_ylim(lat[0], lat[-1])
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)


def main(out_dir: Path) -> Path:
    fig, axes = plt.subplots(2, 1, figsize=(8.0, 9.6), gridspec_kw={"height_ratios": [1, 1.9]},
                             layout="constrained")
    _zermelo(axes[0])
    _brittany(axes[1])
    out = out_dir / "routing_engine.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


if __name__ == "__main__":
    print(main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent))
