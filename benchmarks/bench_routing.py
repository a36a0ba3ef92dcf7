"""Benchmark of the routing search ``seakeep_core.routing.earliest_arrival`` (run on demand, not in CI).

    python benchmarks/bench_routing.py [--repeat 3] [--spacing-nm 10] [--width-nm 840] [--edge-model spectral]

Case (issue 13): a North-Atlantic corridor from off Ushant to off New York (≈ 2 700 nm; 10 nm grid, 840 nm wide:
> 20 000 nodes), 32 directions, a synthetic 10-day 3-hourly forecast on a 1° grid (a moving storm over a 2–3 m
background sea; Hs, Tp and wave direction), 5 speeds (8–16 kn), 10 responses, waits of 0–3 h in 1 h steps at
every node. The edge model is a unit-Hs-table lookup like the polar machinery's: at the edge midpoint and the
departure time, Hs, Tp and the direction are interpolated (bilinear in space, linear in time); the utilisation
of each response is Hs² × table[Tp, relative heading, speed, response] (bilinear in Tp and relative heading);
the edge is sailed at the largest of the 5 speeds whose maximum utilisation over the 10 responses is ≤ 1, and is
closed if none is. That synthetic model (``--edge-model synthetic``) measures the search alone; the default
``--edge-model real`` is the seakeeping model ``optimise`` uses (:class:`seakeep_core.routing.EdgeModel`): the
shipped barge's RAOs, 10 responses (heave, roll, pitch, sway; lateral and vertical accelerations at three
stations) with an RMS criterion each, unit-Hs tables of wind sea + swell, a moving storm of
:func:`~seakeep_core.routing.storm_forecast` on a 0.5° grid, 5 speeds from 16 kn down to 40 %.

Prints the graph build time (once per corridor, not per route), then the time per route, nodes expanded and
edge-model calls of A* (one node per call), the batched search (``batch=True``: all nodes final within the
shortest edge time expanded in one call, pruned by the heuristic once the end is labelled) and, in the same run,
plain Dijkstra (``heuristic=False``), with the ratio to Dijkstra and the share of the time spent in the edge
model. Goal: < 5 s per route on this 2-core machine.

``--edge-model spectral [--sites]``: the same storm discretised into 2-D spectra (36 frequencies × 24 directions on
a 2° grid, :func:`storm_spectra`) through :class:`~seakeep_core.routing.SpectralEdgeModel`, against the parametric
model in the same run: model build and batched search per route, and their ratios (``--sites``: as a point record,
one site per cell, read by the nearest-site search). Goal: build + search < 15 s.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from seakeep_core.conventions import KNOT
from seakeep_core.routing import LandMask, corridor_graph, earliest_arrival

START, END = (48.0, -6.5), (40.3, -69.0)
SPEEDS_KN = np.array([8.0, 10.0, 12.0, 14.0, 16.0])


def forecast(seed=0):
    """A 10-day, 3-hourly forecast on a 1° grid: Hs [m], Tp [s], wave direction θ [rad, going-to, CCW from E]."""
    lat = np.arange(30.0, 61.0, 1.0)
    lon = np.arange(-80.0, 1.0, 1.0)
    t = np.arange(81) * 3 * 3600.0
    tt, la, lo = np.meshgrid(t, lat, lon, indexing="ij")
    day = tt / 86400.0
    background = 2.0 + 0.8 * np.sin(np.deg2rad(3 * lo) + 0.5 * day) * np.cos(np.deg2rad(4 * la))
    storm_lat, storm_lon = 46.0 + 0.4 * day, -55.0 + 4.0 * day
    storm = 6.0 * np.exp(-(((la - storm_lat) / 7.0) ** 2 + ((lo - storm_lon) / 9.0) ** 2))
    hs = background + storm
    tp = 6.0 + 1.6 * np.sqrt(hs)
    theta = np.deg2rad(20.0) + 0.3 * np.sin(np.deg2rad(lo) + 0.3 * day)  # waves going ENE
    return {"lat": lat, "lon": lon, "t": t, "hs": hs, "tp": tp, "cos": np.cos(theta), "sin": np.sin(theta)}


def unit_table(seed=0):
    """Utilisation per unit Hs² [1/m²] over (Tp, relative heading, speed, response): (12, 13, 5, 10)."""
    rng = np.random.default_rng(seed)
    tp = np.linspace(4.0, 20.0, 12)
    beta = np.linspace(0.0, np.pi, 13)  # |wave direction − ship heading|: 0 following, π head seas
    speed = SPEEDS_KN * KNOT
    resonance = rng.uniform(7.0, 14.0, 10)  # a peak period per response
    head = rng.uniform(0.3, 1.0, 10)  # head-sea weight per response
    shape = np.exp(-(((tp[:, None] - resonance[None, :]) / 3.0) ** 2))  # (12, 10)
    heading = (1.0 - head)[None, :] + head[None, :] * (0.5 - 0.5 * np.cos(beta))[:, None]  # (13, 10)
    speedup = 0.4 + 1.2 * (speed / speed.max())  # (5,)
    table = 0.06 * shape[:, None, None, :] * heading[None, :, None, :] * speedup[None, None, :, None]
    return tp, beta, table


class TableModel:
    """The synthetic seakeeping edge model: ``edge_time(edges, t_depart) -> (travel time [s], speed index)``.

    Per edge, the four forecast cells around its midpoint and their bilinear weights are found once; a call then
    gathers the (time, corner) values of Hs, Tp and the direction vector in one indexing operation, interpolates
    them with one ``einsum``, and reads the (Tp, relative heading) table the same way.
    """

    def __init__(self, graph, fc, table):
        self.graph = graph
        self.tp_axis, self.beta_axis, table = table
        n_tp, n_beta, n_speed, n_resp = table.shape
        self.shape = (n_resp, n_speed)
        # rows (Tp, β) flattened; columns response-major so the max over responses reduces contiguous blocks
        self.table = np.ascontiguousarray(table.transpose(0, 1, 3, 2)).reshape(n_tp * n_beta, n_resp * n_speed)
        self.table_step = np.array([0, 1, n_beta, n_beta + 1])
        self.n_beta = n_beta
        self.speeds = SPEEDS_KN * KNOT
        lat, lon = fc["lat"], fc["lon"]
        fi = np.clip((graph.mid_lat - lat[0]) / (lat[1] - lat[0]), 0, lat.size - 1 - 1e-9)
        fj = np.clip((graph.mid_lon - lon[0]) / (lon[1] - lon[0]), 0, lon.size - 1 - 1e-9)
        i0, j0 = fi.astype(np.int64), fj.astype(np.int64)
        wi, wj = fi - i0, fj - j0
        base = i0 * lon.size + j0
        self.corner = np.stack([base, base + 1, base + lon.size, base + lon.size + 1], axis=1)  # (n_edges, 4)
        self.weight = np.stack([(1 - wi) * (1 - wj), (1 - wi) * wj, wi * (1 - wj), wi * wj], axis=1)
        self.n_cells = lat.size * lon.size
        self.n_times = fc["t"].size
        fields = np.stack([fc["hs"], fc["tp"], fc["cos"], fc["sin"]], axis=-1)  # (time, lat, lon, 4)
        # each step next to the following one, so one gather reads both ends of the time interval: (t·cell, 2, 4)
        pair = np.stack([fields, np.concatenate([fields[1:], fields[-1:]])], axis=-2)
        self.fields = pair.reshape(-1, 2, 4)
        self.dt = fc["t"][1] - fc["t"][0]
        self.cos_psi, self.sin_psi = np.cos(graph.heading), np.sin(graph.heading)
        self.calls = 0
        self.seconds = 0.0

    def __call__(self, edges, t_depart):
        t0 = time.perf_counter()
        m, w = t_depart.shape
        ft = np.clip(t_depart * (1.0 / self.dt), 0.0, self.n_times - 1 - 1e-9)  # (m, w)
        k = ft.astype(np.int64)
        a = ft - k
        flat = (k * self.n_cells)[..., None] + self.corner[edges][:, None, :]  # (m, w, 4 corners)
        # weights over (corner, time end): (m, w, 1, 8) @ values (m, w, 8, 4 fields)
        wt = self.weight[edges][:, None, :, None] * np.stack([1.0 - a, a], axis=-1)[:, :, None, :]
        val = np.matmul(wt.reshape(m, w, 1, 8), self.fields[flat].reshape(m, w, 8, 4))[:, :, 0, :]
        hs, tp, c, s = val[..., 0], val[..., 1], val[..., 2], val[..., 3]
        cos_beta = (c * self.cos_psi[edges][:, None] + s * self.sin_psi[edges][:, None]) / np.hypot(c, s)
        fb = np.minimum(np.arccos(np.clip(cos_beta, -1.0, 1.0)) * ((self.n_beta - 1) / np.pi), self.n_beta - 1 - 1e-9)
        tpa = self.tp_axis
        fp = np.clip((tp - tpa[0]) * (1.0 / (tpa[1] - tpa[0])), 0.0, tpa.size - 1 - 1e-9)
        p0, b0 = fp.astype(np.int64), fb.astype(np.int64)
        wp, wb = fp - p0, fb - b0
        w4 = (np.stack([1 - wp, wp], axis=-1)[..., :, None] * np.stack([1 - wb, wb], axis=-1)[..., None, :])
        rows = (p0 * self.n_beta + b0)[..., None] + self.table_step  # (m, w, 4)
        unit = np.matmul(w4.reshape(m, w, 1, 4), self.table[rows])  # (m, w, 1, responses × speeds)
        # max over responses: responses moved to the leading axis, where numpy reduces fastest
        worst = np.ascontiguousarray(unit.reshape(m * w, *self.shape).transpose(1, 0, 2)).max(axis=0)
        util = (hs * hs)[..., None] * worst.reshape(m, w, -1)  # (m, w, 5 speeds)
        choice = np.where(util <= 1.0, np.arange(util.shape[-1]), -1).max(axis=-1)
        travel = self.graph.length[edges][:, None] / self.speeds[choice]
        travel[choice < 0] = np.inf
        self.calls += 1
        self.seconds += time.perf_counter() - t0
        return travel, choice


def storm_spectra(fc, step_deg=2.0, n_freq=36, n_dir=24):
    """The storm forecast's partitions as a 2-D spectral record on a ``step_deg`` grid (:func:`partition_spectra`).

    Wind sea: JONSWAP γ 3.3, cos-2s s = 10 (the parametric model's); swell: JONSWAP γ 5 spread cos-2s s = 25 (a
    long-crested swell has no 2-D density); ``n_freq`` log-spaced frequencies 0.035–0.5 Hz × ``n_dir`` directions.
    """
    from seakeep_core.factories import spreading
    from seakeep_core.routing import partition_spectra
    from seakeep_core.voyage import SeaModel

    every = round(step_deg / float(fc["lat"][1] - fc["lat"][0]))
    swell = SeaModel("jonswap", {"gamma": 5.0}, spreading("cos2s", s=25.0))
    return partition_spectra(fc.isel(lat=slice(None, None, every), lon=slice(None, None, every)), {"swell": swell},
                             freq=np.geomspace(0.035, 0.5, n_freq), n_dir=n_dir)


class RealModel:
    """The seakeeping edge model of ``optimise`` on the benchmark's corridor, counting calls and time.

    ``spectral=True``: :class:`~seakeep_core.routing.SpectralEdgeModel` on :func:`storm_spectra` of the same storm.
    """

    def __init__(self, graph, spectral: bool = False, sites: bool = False):
        import warnings

        from bench_routing_edges import _pack, _transfers

        from seakeep_core import SeakeepWarning
        from seakeep_core.metocean import canonicalise
        from seakeep_core.routing import EdgeModel, Segments, speed_set, storm_forecast

        warnings.simplefilter("ignore", SeakeepWarning)
        self.speeds = speed_set(16.0)
        transfers = _transfers(self.speeds)
        pack = _pack(transfers)
        time_axis = np.arange("2001-01-01", "2001-01-11T03", np.timedelta64(3, "h"), dtype="datetime64[s]")
        fc = canonicalise(storm_forecast(np.arange(30.0, 60.01, 0.5), np.arange(-80.0, 0.01, 0.5), time_axis,
                                         track=[("2001-01-01", 44.0, -60.0), ("2001-01-10", 50.0, -15.0)]),
                          source="synthetic storm")
        if spectral:
            from seakeep_core.routing import SpectralEdgeModel

            spectra = storm_spectra(fc)
            if sites:  # the same spectra as a WW3-style point record: one site per cell
                spectra = spectra.stack(site=("lat", "lon"))
                lat, lon = spectra["lat"].values, spectra["lon"].values
                spectra = spectra.drop_vars(["site", "lat", "lon"]).assign_coords(
                    site=np.arange(lat.size), latitude=("site", lat), longitude=("site", lon))
            t0 = time.perf_counter()
            self.model = SpectralEdgeModel(Segments.of(graph), spectra, transfers, pack, speeds=self.speeds,
                                           epoch=time_axis[0], max_site_distance=100 * 1852.0)  # 2° sites
            self.n_cells = spectra.sizes["site"] if sites else spectra.sizes["lat"] * spectra.sizes["lon"]
            self.spectra_shape = (spectra.sizes["freq"], spectra.sizes["dir"])
        else:
            t0 = time.perf_counter()
            self.model = EdgeModel(Segments.of(graph), fc, transfers, pack, speeds=self.speeds, epoch=time_axis[0])
            self.n_cells = fc.sizes["lat"] * fc.sizes["lon"]
        self.build = time.perf_counter() - t0
        self.n_times = time_axis.size
        self.calls, self.seconds = 0, 0.0

    def __call__(self, edges, t_depart):
        t0 = time.perf_counter()
        out = self.model(edges, t_depart)
        self.calls += 1
        self.seconds += time.perf_counter() - t0
        return out


def _best(fn, repeat):
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=3, help="best of N runs per search")
    p.add_argument("--spacing-nm", type=float, default=10.0)
    p.add_argument("--width-nm", type=float, default=840.0)
    p.add_argument("--stencil", type=int, default=32)
    p.add_argument("--edge-model", choices=("real", "synthetic", "spectral"), default="real",
                   help="spectral: the 2-D spectral edge model against the parametric one in the same run")
    p.add_argument("--sites", action="store_true", help="spectral: the spectra as a point record (nearest site)")
    args = p.parse_args()
    t0 = time.perf_counter()
    LandMask().is_land(0.0, 0.0)  # loads the raster (once per process)
    t_mask = time.perf_counter() - t0
    t0 = time.perf_counter()
    graph = corridor_graph(START, END, spacing_nm=args.spacing_nm, width_nm=args.width_nm, stencil=args.stencil)
    t_graph = time.perf_counter() - t0
    if args.edge_model == "spectral":
        spectral_against_parametric(graph, args.repeat, args.sites)
        return
    t0 = time.perf_counter()
    model = RealModel(graph) if args.edge_model == "real" else TableModel(graph, forecast(), unit_table())
    t_model = time.perf_counter() - t0
    kw = {"max_speed": model.speeds.max(), "wait_step": 3600.0, "max_wait": 3 * 3600.0}

    def run(heuristic, batch=False):
        model.calls, model.seconds = 0, 0.0
        res = earliest_arrival(graph, 0.0, model, heuristic=heuristic, batch=batch, **kw)
        return res, model.seconds

    results = {}
    for name, heuristic, batch in (("A*", True, False), ("batched", True, True), ("Dijkstra", False, False)):
        results[name] = _best(lambda h=heuristic, b=batch: run(h, b), args.repeat)
    dijk = results["Dijkstra"][1][0]
    for name, (_, (res, _)) in results.items():
        assert abs(res.arrival - dijk.arrival) <= 1e-9 * dijk.arrival, (name, res.arrival, dijk.arrival)
    astar = results["A*"][1][0]
    sailed = graph.length[astar.edges].sum() / 1852.0
    speeds_kn = np.sort(model.speeds) / KNOT
    speeds = (model.speeds / KNOT)[astar.choice]
    print(f"corridor: {graph.n_nodes} nodes, {graph.n_edges} edges ({args.stencil} directions, "
          f"{args.spacing_nm:g} nm spacing, {args.width_nm:g} nm wide), built in {t_graph:.1f} s "
          f"(edge land screening included; once per corridor) after {t_mask:.1f} s loading the land mask")
    print(f"edge model ({args.edge_model}): {model.n_times} forecast steps × {model.n_cells} cells, 5 speeds × 10 "
          f"responses, "
          f"{kw['max_wait'] / 3600:g} h waits in 1 h steps; set up in {t_model:.2f} s")
    print(f"route: {astar.duration / 3600:.1f} h for {sailed:.0f} nm (great circle "
          f"{graph.to_end[graph.start] / 1852:.0f} nm), {astar.edges.size} legs, {astar.total_wait / 3600:g} h waiting,"
          f" legs below full speed: {int((speeds < speeds_kn[-1] - 1e-9).sum())}")
    t_dijk = results["Dijkstra"][0]
    for name, (t, (res, model_s)) in results.items():
        print(f"{name + ':':10s}{t:6.2f} s per route, {res.expanded:6d} nodes expanded, {res.calls:6d} edge-model "
              f"calls ({model_s / max(t, 1e-9) * 100:.0f} % of the time), {t_dijk / t:.2f}× faster than Dijkstra")
    print(f"goal < 5 s per route; same arrival ({astar.arrival / 3600:.3f} h) in all three; load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")

def spectral_against_parametric(graph, repeat: int, sites: bool = False) -> None:
    """Batched search per route with the spectral and the parametric edge model, same storm, same run."""
    kw = {"wait_step": 3600.0, "max_wait": 3 * 3600.0, "batch": True}
    rows = {}
    for name, spectral in (("parametric", False), ("spectral", True)):
        model = RealModel(graph, spectral=spectral, sites=sites)
        best, res = _best(lambda m=model: earliest_arrival(graph, 0.0, m, max_speed=m.speeds.max(), **kw), repeat)
        rows[name] = (model, best, res)
        extra = (f", {model.spectra_shape[0]} freq × {model.spectra_shape[1]} dir spectra, ψ grid "
                 f"{np.rad2deg(model.model.psi_step):g}° ({'exact' if model.model.psi_exact else 'interpolated'}), "
                 f"table {model.model._table.nbytes / 1e6:.0f} MB{', sites' if sites else ''}") if spectral else ""
        print(f"{name:10s}: model built in {model.build:5.2f} s ({model.n_times} steps × {model.n_cells} cells"
              f"{extra}); batched search {best:5.2f} s per route, {res.expanded} nodes expanded, arrival "
              f"{res.arrival / 3600:.2f} h")
    (pm, pt, pr), (sm, st, sr) = rows["parametric"], rows["spectral"]
    print(f"spectral / parametric: build {sm.build / pm.build:.2f}×, search {st / pt:.2f}×, build + search "
          f"{sm.build + st:.1f} s vs {pm.build + pt:.1f} s (goal < 15 s per route); arrivals differ by "
          f"{100 * (sr.arrival / pr.arrival - 1):+.2f} % (36 × 24 discretisation, spread swell); load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
