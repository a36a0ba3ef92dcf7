"""Voyage simulation over a hindcast: one voyage per departure, every response against its criterion.

For each departure the ship sails the route at the planned speeds; every ``step`` seconds it meets the
sea state of the hindcast at its position and time (nearest cell, linear in time), made of the
hindcast's partitions (wind sea + swell when the file has them, else the total sea), each a parametric
spectrum with its own spreading and direction. The relative heading follows from the route's course.
Each criterion's utilisation (statistic / allowable) is evaluated at every sample; the voyage's
maximum normalised response is the largest over criteria and samples (seed 000: "voyage simulations",
the maximum normalised response along the voyage), and the voyage succeeds when it is ≤ 1. Voluntary
speed reduction and weather routing are not modelled here (see ``seakeep_core.routing``).

Moments come from :class:`~seakeep_core.voyage._table.UnitHsTable` (tabulated per unit Hs, scaled by
Hs²), so the cost per sea state is an interpolation, and the work is split in chunks of departures that
an ``executor`` may run in parallel; results do not depend on the executor.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence

import attrs
import numpy as np
import xarray as xr

from ..conventions import heading_from_course_deg
from ..errors import InputError, SeakeepWarning
from ..metocean import along_track, is_spectral, spectra_along_track
from ..statistics import prepare_transfer
from ..statistics._kernel import moment_array
from ._route import Route
from ._table import UnitHsTable, period_ratio, snap_speeds

_PARTS = ("wind", "swell", "swell1", "swell2", "swell3")
_PERIOD_KINDS = ("tp", "tm10", "t01", "t02")


@attrs.frozen
class SeaModel:
    """Spectrum shape and spreading of one partition of the hindcast's sea states.

    Parameters
    ----------
    spectrum : str
        Registered spectrum name (``"jonswap"``, ``"pierson_moskowitz"``…), built with ``hs`` and ``tp``.
    parameters : dict
        Further spectrum parameters (e.g. ``{"gamma": 3.3}``).
    spreading : Spreading, optional
        Directional spreading about the partition's mean direction; ``None`` for long-crested.
    """

    spectrum: str = "jonswap"
    parameters: dict = attrs.field(factory=dict)
    spreading: object = None

    def factory(self) -> Callable:
        """``f(hs=, tp=)`` → the spectrum."""
        from ..factories import spectrum

        return lambda hs, tp: spectrum(self.spectrum, hs=hs, tp=tp, **self.parameters)


def default_sea_models() -> dict[str, SeaModel]:
    """Wind sea: JONSWAP γ 3.3 with cos-2s spreading s = 10; swell: JONSWAP γ 5, long-crested.

    The same wind-sea model serves a hindcast that has only the total sea (key ``""``).
    """
    from ..factories import spreading

    wind = SeaModel("jonswap", {"gamma": 3.3}, spreading("cos2s", s=10.0))
    swell = SeaModel("jonswap", {"gamma": 5.0}, None)
    return {"": wind, "wind": wind, "swell": swell, "swell1": swell, "swell2": swell, "swell3": swell}


def _partitions(ds: xr.Dataset) -> list[tuple[str, str, str, str]]:
    """(part, hs, period, dir) variable names of the partitions to add (total swell beats its parts)."""
    parts = [p for p in _PARTS if f"hs_{p}" in ds]
    if "swell" in parts:
        parts = [p for p in parts if not p.startswith("swell") or p == "swell"]
    if not parts or (parts == ["wind"] and "hs" in ds):
        parts = [""] if "hs" in ds else parts
    out = []
    for part in parts:
        suffix = f"_{part}" if part else ""
        period = next((f"{k}{suffix}" for k in _PERIOD_KINDS if f"{k}{suffix}" in ds), None)
        direction = f"dir{suffix}"
        if period is None or direction not in ds:
            raise InputError(f"the hindcast's {part or 'total'} sea has hs{suffix} but no "
                             f"{'period' if period is None else direction}; tried "
                             f"{', '.join(k + suffix for k in _PERIOD_KINDS)} and {direction}")
        out.append((part, f"hs{suffix}", period, direction))
    return out


def _captured(factory, periods, omega) -> np.ndarray:
    """Fraction [-] of a unit spectrum's variance inside ``omega`` (trapezoid) for each peak period [s]."""
    reference = np.geomspace(0.01, 60.0, 6000)
    omega = np.asarray(omega, dtype=float)
    out = np.empty(periods.size)
    for k, tp in enumerate(periods):
        spectrum = factory(hs=1.0, tp=float(tp))
        out[k] = np.trapezoid(spectrum.density(omega), omega) / np.trapezoid(spectrum.density(reference), reference)
    return np.clip(out, 0.0, 1.0)


def _departures(departures) -> np.ndarray:
    d = np.atleast_1d(np.asarray(departures, dtype="datetime64[s]"))
    if d.ndim != 1 or d.size == 0:
        raise InputError("departures must be a non-empty 1-D sequence of date-times")
    if np.any(np.diff(d) <= np.timedelta64(0, "s")):
        i = int(np.flatnonzero(np.diff(d) <= np.timedelta64(0, "s"))[0])
        raise InputError(f"departures must be increasing and unique; departure {i + 1} ({d[i + 1]}) is not after "
                         f"{d[i]}")
    return d


def _table_chunk(tables, sea, speed_index, criteria, response_index, leg, n_legs):
    """Utilisation maxima of one chunk of departures from unit-Hs tables (module level: executors pickle it)."""
    total = None
    for part, table in tables.items():
        hs, tp, beta = sea[part]
        m = table.moments(tp, beta, speed_index) * (hs**2)[..., None, None]
        total = m if total is None else total + m
    orders = next(iter(tables.values())).orders
    return _maxima(total, orders, criteria, response_index, leg, n_legs)


def _spectral_chunk(transfer, spectra, psi, speed, orders, criteria, response_index, leg, n_legs):
    """Utilisation maxima of one chunk of departures from the spectra met (one kernel call per sample)."""
    n_dep, n_sample = spectra.time_index.shape
    total = np.empty((n_dep, n_sample, transfer.values.shape[0], len(orders)))
    for j in range(n_sample):
        sea = _Sea(spectra.omega, spectra.direction, spectra.variance_at(j))
        m = moment_array(transfer, sea, ship_heading=psi[j], speed=speed[j], orders=orders, energy_tolerance=1.0)[0]
        total[:, j] = m[:, :, 0, 0, :].transpose(2, 0, 1)  # (response, order, 1, 1, departure) → (departure, …)
    return _maxima(total, orders, criteria, response_index, leg, n_legs)


@attrs.frozen
class _Sea:
    omega: np.ndarray
    direction: np.ndarray
    variance: np.ndarray


def _maxima(total, orders, criteria, response_index, leg, n_legs):
    """Per criterion: the largest utilisation on each leg, the voyage maximum and where, the largest statistic."""
    n_dep = total.shape[0]
    per_leg = np.full((len(criteria), n_dep, n_legs), -np.inf)
    statistic = np.empty((len(criteria), n_dep))
    worst = np.empty((len(criteria), n_dep))
    worst_sample = np.empty((len(criteria), n_dep), dtype=int)
    for c, crit in enumerate(criteria):
        r = response_index[crit.response]
        mom = {o: total[..., r, k] for k, o in enumerate(orders)}
        u = crit.utilisation(mom)
        s = crit.statistic(mom)
        for k in range(n_legs):
            cols = leg == k
            if np.any(cols):
                per_leg[c, :, k] = u[:, cols].max(axis=1)
        worst_sample[c] = np.argmax(u, axis=1)
        worst[c] = u[np.arange(n_dep), worst_sample[c]]
        statistic[c] = s.max(axis=1)
    return per_leg, worst, worst_sample, statistic


def _run_chunks(function, args, executor, progress):
    """``function(*a)`` for every chunk, in this process or on ``executor``; results in chunk order."""
    report = progress or (lambda *a: None)
    results = []
    if executor is None:
        for k, a in enumerate(args):
            results.append(function(*a))
            report("voyages", k + 1, len(args))
    else:
        futures = [executor.submit(function, *a) for a in args]
        for k, f in enumerate(futures):
            results.append(f.result())
            report("voyages", k + 1, len(args))
    return [np.concatenate([r[i] for r in results], axis=1) for i in range(4)]


def _warn_outside(lost: float, total: float, omega, tolerance: float) -> None:
    if total > 0 and lost / total > tolerance:
        warnings.warn(f"{100 * lost / total:.3g} % of the wave variance the voyages meet lies outside the "
                      f"transfers' frequency range [{np.min(omega):.3g}, {np.max(omega):.3g}] rad/s, where the "
                      f"responses are taken as zero", SeakeepWarning, stacklevel=3)


def _route_key(route: Route) -> tuple:
    """What makes two routes sail identically (waypoints and speeds; the name and departure do not matter)."""
    return (route.waypoints.tobytes(), route.speed_kn.tobytes())


def _simulate_routed(plan, hindcast, transfers, pack, departures, kwargs) -> xr.Dataset:
    """The weather-routing hook: ``plan(departure) → Route``; departures with identical routes simulated together."""
    routes, groups = {}, {}
    for k, dep in enumerate(departures):
        route = plan(dep)
        if not isinstance(route, Route):
            raise InputError(f"the route callable returned {type(route).__name__} for departure {dep}; expected a "
                             "seakeep_core.voyage.Route")
        key = _route_key(route)
        routes.setdefault(key, route)
        groups.setdefault(key, []).append(k)
    parts, order = [], []
    for key, members in groups.items():
        ds = simulate(routes[key], hindcast, transfers, pack, departures=departures[members], **kwargs)
        n = len(members)
        ds["route_name"] = ("departure", np.full(n, routes[key].name), {"long_name": "route sailed"})
        ds["duration_h"] = ("departure", np.full(n, ds.attrs["duration_h"]), {"units": "h"})
        ds["distance_nm"] = ("departure", np.full(n, ds.attrs["distance_nm"]), {"units": "nmi"})
        parts.append(ds.drop_vars("success_rate"))
        order += members
    out = xr.concat(parts, dim="departure", join="outer", combine_attrs="drop_conflicts", data_vars="all",
                    coords="minimal", compat="override")
    out = out.isel(departure=np.argsort(np.asarray(order)))
    out["success_rate"] = ((), float(out["success"].values.mean()),
                           {"units": "1", "long_name": "fraction of successful voyages"})
    out.attrs.update({"route": "per departure (weather routing)", "n_routes": len(groups)})
    for name in ("duration_h", "distance_nm"):
        out.attrs.pop(name, None)
    return out


def simulate(route: Route | Callable, hindcast: xr.Dataset, transfers: Sequence[xr.DataArray], pack, *, departures,
             step: float = 3 * 3600.0, sea_models: dict | None = None, heading_step: float = np.deg2rad(2.5),
             n_periods: int = 48, chunk_size: int = 500, executor=None, energy_tolerance: float = 1e-2,
             progress: Callable[[str, int, int], None] | None = None) -> xr.Dataset:
    """Sail ``route`` from every departure through ``hindcast`` and check every criterion of ``pack``.

    Parameters
    ----------
    route : Route or callable
        The voyage plan (its own ``departure`` is ignored; ``departures`` place it in time). Or a callable
        ``route(departure) → Route`` (the weather-routing hook, e.g. one that calls
        :func:`seakeep_core.routing.optimise` and builds a Route from its legs): departures whose routes are
        identical (same waypoints and speeds) are simulated together, and the result gains ``route_name``,
        ``duration_h`` and ``distance_nm`` per departure (legs beyond a shorter route's are NaN).
    hindcast : xarray.Dataset
        Canonical met-ocean dataset (:func:`~seakeep_core.metocean.open_metocean`), gridded; or a spectral
        record (wavespectra-style ``efth`` over time, sites or a grid, ``freq`` and ``dir``, as
        :func:`~seakeep_core.waves.read_spectra` reads WW3, ERA5 ``d2fd``…), whose 2-D spectra are then met
        as they are (nearest site or cell, linear in time; ``sea_models``, ``heading_step`` and
        ``n_periods`` do not apply).
    transfers : sequence of xarray.DataArray
        Response transfer functions per unit wave amplitude (``Response.transfer(motions)``), labelled
        as the criteria name them, with the route's speeds among their ``speed`` values [m/s].
    pack : CriteriaPack or sequence of Criterion
        The criteria (a configured pack, safety margin included).
    departures : sequence of datetime64
        Departure times, increasing.
    step : float
        Sampling interval along the track [s] (default 3 h, the duration of a short-term sea state).
    sea_models : dict, optional
        :class:`SeaModel` per partition (``"wind"``, ``"swell"``, ``"swell1"``…, ``""`` for the total sea);
        defaults :func:`default_sea_models`.
    heading_step : float
        Relative-heading step of the unit-Hs tables [rad].
    n_periods : int
        Peak periods of the tables, geometric over the range the voyages meet.
    chunk_size : int
        Departures per chunk of work.
    energy_tolerance : float
        Warn (once) when more than this fraction of the wave variance met, weighted by Hs², lies outside the
        transfers' frequency range.
    executor : concurrent.futures.Executor, optional
        Runs the chunks (e.g. ``dask.distributed.Client(...).get_executor()``); ``None``: in this process.
    progress : callable, optional
        ``progress(step, done, total)`` after each chunk.

    Returns
    -------
    xarray.Dataset
        ``utilisation`` (departure, leg, criterion) [-]: the largest along each leg; ``max_utilisation``
        (departure) and ``governing`` (departure); ``criterion_max_utilisation`` (departure, criterion);
        ``statistic`` (departure, criterion): each criterion's statistic at its voyage maximum [SI units
        of the response, see ``statistic_units``]; ``worst_time`` (departure) and ``worst_hs`` [m] where
        the maximum occurs; ``success`` (departure); and ``success_rate`` [-].
    """
    from ..criteria._limiting import as_criteria

    departures = _departures(departures)
    if callable(route) and not isinstance(route, Route):
        return _simulate_routed(route, hindcast, transfers, pack, departures,
                                {"step": step, "sea_models": sea_models, "heading_step": heading_step,
                                 "n_periods": n_periods, "chunk_size": chunk_size, "executor": executor,
                                 "energy_tolerance": energy_tolerance, "progress": progress})
    criteria, _ = as_criteria(pack)
    labels = [str(t.attrs.get("label") or t.name) for t in transfers]
    missing = sorted({c.response for c in criteria} - set(labels))
    if missing:
        raise InputError(f"the criteria name responses {missing} that are not among the transfers {labels}")
    # tabulate only what the criteria read: their responses and moment orders
    needed = [lab for lab in labels if any(c.response == lab for c in criteria)]
    transfers = [transfers[labels.index(lab)] for lab in needed]
    labels = needed
    response_index = {lab: i for i, lab in enumerate(labels)}
    orders = tuple(sorted({int(o) for c in criteria for o in c.required_orders}))
    models = {**default_sea_models(), **(sea_models or {})}
    track = route.track(step)
    times = departures[:, None] + np.round(track["elapsed"]).astype("timedelta64[s]")[None, :]
    psi = heading_from_course_deg(track["course_deg"])
    speeds = snap_speeds(np.unique(route.speed), transfers[0], "route")
    speed_index = np.searchsorted(np.unique(route.speed), route.speed[track["leg"]])
    chunks = [slice(a, min(a + chunk_size, departures.size)) for a in range(0, departures.size, chunk_size)]
    if is_spectral(hindcast):
        spectra = spectra_along_track(hindcast, track["lat_deg"], track["lon_deg"], times)
        transfer = prepare_transfer(transfers)
        omega_t = np.asarray(transfer.omega)
        m0 = spectra.variance.sum(axis=(2, 3))
        outside = spectra.variance[:, :, (spectra.omega < omega_t.min()) | (spectra.omega > omega_t.max())]
        _warn_outside(float(spectra.blend(outside.sum(axis=(2, 3))).sum()), float(spectra.blend(m0).sum()), omega_t,
                      energy_tolerance)
        args = [(transfer, spectra.rows(sl), psi, speeds[speed_index], orders, criteria, response_index,
                 track["leg"], route.n_legs) for sl in chunks]
        maxima = _run_chunks(_spectral_chunk, args, executor, progress)
        hs_total, parts = spectra.hs(), "2-D spectra"
    else:
        tables, sea, hs_total, parts = _tables(hindcast, track, times, psi, transfers, speeds, models, orders,
                                               heading_step, n_periods, energy_tolerance)
        args = [(tables, {p: tuple(x[sl] for x in v) for p, v in sea.items()}, speed_index, criteria, response_index,
                 track["leg"], route.n_legs) for sl in chunks]
        maxima = _run_chunks(_table_chunk, args, executor, progress)
    return _assemble(route, departures, criteria, *maxima, step, times, hs_total, parts, labels, transfers)


def _tables(hindcast, track, times, psi, transfers, speeds, models, orders, heading_step, n_periods,
            energy_tolerance):
    """Unit-Hs tables per partition and the (Hs, Tp, β) met by every (departure, sample)."""
    parts = _partitions(hindcast)
    names = [v for p in parts for v in p[1:]]
    sea_raw = along_track(hindcast, track["lat_deg"], track["lon_deg"], times, variables=names)
    tables, sea, lost = {}, {}, [0.0, 0.0]  # Hs²-weighted variance outside the transfers, and in all
    for part, hs_name, period_name, dir_name in parts:
        model = models.get(part)
        if model is None:
            raise InputError(f"no sea model for partition {part!r}; give sea_models[{part!r}]")
        factory = model.factory()
        kind = period_name.partition("_")[0]
        tp = np.asarray(sea_raw[period_name].values) / period_ratio(factory, kind)
        hs = np.asarray(sea_raw[hs_name].values)
        beta = np.mod(np.asarray(sea_raw[dir_name].values) - psi[None, :], 2 * np.pi)
        lo, hi = float(tp.min()), float(tp.max())
        periods = np.geomspace(lo * 0.999, hi * 1.001, n_periods) if hi > lo else np.array([lo * 0.999, lo * 1.001])
        with warnings.catch_warnings():  # the energy outside the transfers is reported once, weighted by Hs²
            warnings.filterwarnings("ignore", message="the frequency grid", category=SeakeepWarning)
            tables[part] = UnitHsTable.build(transfers, spectrum=factory, spreading=model.spreading,
                                             periods=periods, heading_step=heading_step, speeds=speeds, orders=orders)
        sea[part] = (hs, tp, beta)
        captured = np.interp(tp, periods, _captured(factory, periods, transfers[0]["omega"].values))
        lost[0] += float(np.sum(hs**2 * (1.0 - captured)))
        lost[1] += float(np.sum(hs**2))
    _warn_outside(lost[0], lost[1], transfers[0]["omega"].values, energy_tolerance)
    hs_total = np.sqrt(sum(np.asarray(sea_raw[p[1]].values) ** 2 for p in parts))
    return tables, sea, hs_total, ", ".join(p[0] or "total" for p in parts)


def _assemble(route, departures, criteria, per_leg, worst, worst_sample, statistic, step, times, hs_total, parts,
              labels, transfers):
    keys = [c.key for c in criteria]
    overall = worst.max(axis=0)
    gov = np.argmax(worst, axis=0)
    n_dep = departures.size
    sample = worst_sample[gov, np.arange(n_dep)]
    units = {lab: str(t.attrs.get("units", "")) for lab, t in zip(labels, transfers, strict=True)}
    success = overall <= 1.0
    ds = xr.Dataset(
        {"utilisation": (("departure", "leg", "criterion"), per_leg.transpose(1, 2, 0),
                         {"units": "1", "long_name": "largest utilisation (statistic / allowable) on the leg"}),
         "criterion_max_utilisation": (("departure", "criterion"), worst.T,
                                       {"units": "1", "long_name": "largest utilisation along the voyage"}),
         "max_utilisation": ("departure", overall, {"units": "1", "long_name": "voyage maximum normalised response"}),
         "governing": ("departure", np.asarray(keys, dtype=str)[gov], {"long_name": "governing criterion"}),
         "statistic": (("departure", "criterion"), statistic.T,
                       {"long_name": "largest value of each criterion's statistic along the voyage"}),
         "worst_time": ("departure", times[np.arange(n_dep), sample].astype("datetime64[ns]"),
                        {"long_name": "when the voyage maximum occurs"}),
         "worst_hs": ("departure", hs_total[np.arange(n_dep), sample],
                      {"units": "m", "long_name": "significant wave height at the voyage maximum"}),
         "success": ("departure", success, {"long_name": "all criteria met along the whole voyage"}),
         "success_rate": ((), float(success.mean()), {"units": "1", "long_name": "fraction of successful voyages"})},
        coords={"departure": departures.astype("datetime64[ns]"), "leg": np.arange(route.n_legs),
                "criterion": np.asarray(keys, dtype=str),
                "response": ("criterion", np.asarray([c.response for c in criteria], dtype=str)),
                "statistic_units": ("criterion", np.asarray([units.get(c.response, "") for c in criteria], dtype=str)),
                "allowable": ("criterion", np.asarray([c.allowable * c.safety_margin for c in criteria]),
                              {"long_name": "allowable value, safety margin included (SI units of the statistic)"})},
        attrs={"route": route.name, "step_s": step, "partitions": parts,
               "duration_h": route.duration / 3600.0, "distance_nm": route.distance / 1852.0})
    return ds


def design_values(result: xr.Dataset, success_rate: float = 0.9) -> xr.Dataset:
    """Design values at a required success rate: per criterion, the statistic exceeded in only 1 − rate of voyages.

    Parameters
    ----------
    result : xarray.Dataset
        Output of :func:`simulate`.
    success_rate : float
        Required fraction of voyages (0 < rate ≤ 1), e.g. 0.9: the design value is exceeded on 10 % of
        departures (seed 000, "voyage simulations").

    Returns
    -------
    xarray.Dataset
        ``design_value`` (criterion) [SI units of the statistic], ``design_utilisation`` (criterion) [-] and
        ``design_max_utilisation`` [-] — the empirical ``success_rate`` quantiles over departures (linear
        interpolation between order statistics).
    """
    if not 0 < success_rate <= 1:
        raise InputError(f"success_rate must be in (0, 1], got {success_rate!r}")
    q = float(success_rate)
    return xr.Dataset(
        {"design_value": ("criterion", np.quantile(result["statistic"].values, q, axis=0),
                          {"long_name": f"statistic exceeded on {100 * (1 - q):.3g} % of voyages"}),
         "design_utilisation": ("criterion", np.quantile(result["criterion_max_utilisation"].values, q, axis=0),
                                {"units": "1"}),
         "design_max_utilisation": ((), float(np.quantile(result["max_utilisation"].values, q)), {"units": "1"})},
        coords={k: result[k] for k in ("criterion", "response", "statistic_units", "allowable")},
        attrs={"success_rate": q, "n_voyages": int(result.sizes["departure"])})
