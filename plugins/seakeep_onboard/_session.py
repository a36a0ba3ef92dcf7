"""The onboard session: the analysis computed once at start-up, the present sea state and its polar.

Start-up does the expensive part of the chain once — open the hydro database, solve the motions
at every polar speed, build the response transfers and prepare them for the statistics kernel.
Each sea-state update then reruns only the polar (``seakeep_core.decision.prepare_polar``, prepared
once: one kernel call per sea state).
"""

from __future__ import annotations

import threading
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np

import seakeep_core as sk

from ._input import Request, parse_request
from ._payload import polar_payload

Progress = Callable[[str, int, int], None]

def polar_speeds(analysis_speeds) -> np.ndarray:
    """The polar speeds [m/s]: 0 to the largest analysis speed in steps of at most 1 kn (issue 11's default)."""
    top = float(np.max(analysis_speeds))
    return sk.decision.polar_grid(top)[1] if top > 0 else np.array([0.0])


def _noop(step: str, done: int, total: int) -> None:
    return None


class OnboardSession:
    """What the onboard page shows, shared by every request (updates are serialised by a lock).

    Parameters
    ----------
    transfers : prepared transfer
        ``seakeep_core.prepare_transfer`` of the labelled response transfers the criteria name.
    pack : seakeep_core.CriteriaPack
        The criteria the polar is coloured by.
    speeds : array_like
        Polar speeds [m/s] (the transfers' speeds).
    initial : Request
        The sea state shown before the bridge enters one.
    title : str
        Vessel and analysis name for the page header.
    spectra_dir : pathlib.Path, optional
        Folder of measured spectrum files the page may pick from.
    windows : object, optional
        The forecast's weather windows (from :func:`seakeep_core.decision.weather_windows`).
    amber_from : float
        Utilisation from which a cell is amber [-].
    imo : seakeep_core.decision.ImoGuidance, optional
        Ship length and roll period for the IMO MSC.1/Circ.1228 zones (none drawn without it).
    ship_headings : array_like, optional
        Polar true courses [rad, clockwise from North]; default every 5°.
    """

    def __init__(self, transfers, pack, *, speeds, initial: Request, title: str, spectra_dir: Path | None = None,
                 windows=None, amber_from: float = 0.75, imo=None, ship_headings=None):
        self.transfers = transfers
        self.pack = pack
        self.speeds = np.asarray(speeds, float)
        self.title = title
        self.spectra_dir = None if spectra_dir is None else Path(spectra_dir).resolve()
        self.windows = windows
        self.amber_from = amber_from
        self.imo = imo
        self.prepared = sk.decision.prepare_polar(transfers, pack, speeds=self.speeds, reference="north",
                                                  amber_from=amber_from, imo=imo, ship_headings=ship_headings)
        self._lock = threading.Lock()
        self.updates = 0
        self._apply(initial)

    @classmethod
    def from_analysis_file(cls, path, *, spectra_dir=None, forecast=None, duration: float = 6 * 3600.0,
                           progress: Progress | None = None, **options) -> OnboardSession:
        """Load an analysis TOML and compute everything that does not depend on the sea state.

        The analysis's ``[polar]`` table, when present, sets the first sea state shown, the present course
        and speed, ``amber_from``, the heading step and the IMO ship length / roll period.

        Parameters
        ----------
        path : path-like
            The analysis file; it must have ``[criteria]``.
        spectra_dir : path-like, optional
            Folder of measured spectra the page may pick from (must exist).
        forecast : path-like, optional
            A forecast file for the weather windows (``seakeep_core.decision.read_forecast``).
        duration : float
            How long the operation of the weather windows needs [s] (default 6 h).
        progress : callable, optional
            ``progress(step, done, total)``.
        """
        progress = progress or _noop
        steps = 4 if forecast is None else 5
        progress("analysis file", 0, steps)
        analysis = sk.load_analysis(path)
        if analysis.criteria is None:
            raise sk.AnalysisFileError(f"{analysis.file}: the onboard page colours the polar by a criteria pack, "
                                       "but the analysis has no [criteria] table")
        if spectra_dir is not None and not Path(spectra_dir).is_dir():
            raise sk.InputError(f"spectra folder {str(spectra_dir)!r} does not exist or is not a folder")
        speeds = polar_speeds(analysis.speeds)
        progress("motions at the polar speeds", 1, steps)
        sea = analysis.sea_states.get(analysis.linearise_in) if analysis.linearise_in else None
        rao = sk.solve_motions(analysis.hydrodb, analysis.loading, damping=analysis.damping, speeds=speeds,
                               headings=analysis.headings, omegas=analysis.omegas, sea_state=sea,
                               roll_amplitude=analysis.roll_amplitude, speed_method=analysis.speed_method,
                               refine=analysis.refine, **analysis.restraints)
        progress("response transfers", 2, steps)
        labels = sorted({c.response for c in analysis.criteria.criteria})
        by_key = {r.key: r for r in analysis.responses}
        transfers = sk.prepare_transfer([by_key[key].transfer(rao) for key in labels])
        initial = _initial_request(analysis)
        table = analysis.polar or {}
        imo = _imo_guidance(table, analysis.hydrodb.dataset.attrs.get("lpp"), rao)
        if "amber_from" in table:
            options.setdefault("amber_from", table["amber_from"])
        if "heading_step_deg" in table:
            options.setdefault("ship_headings", np.deg2rad(np.arange(0.0, 360.0, table["heading_step_deg"])))
        windows = None
        if forecast is not None:
            progress("weather windows", 3, steps)
            windows = sk.decision.weather_windows(transfers, analysis.criteria, sk.decision.read_forecast(forecast),
                                                  duration=duration, speeds=speeds)
        progress("polar", steps - 1, steps)
        session = cls(transfers, analysis.criteria, speeds=speeds, initial=initial, spectra_dir=spectra_dir,
                      title=analysis.vessel_name, windows=windows, imo=imo, **options)
        progress("ready", steps, steps)
        return session

    def _apply(self, request: Request) -> None:
        start = time.perf_counter()
        with warnings.catch_warnings(record=True) as caught:  # shown on the page (e.g. energy the RAOs miss)
            warnings.simplefilter("always", sk.SeakeepWarning)
            ds = self.prepared(request.sea_state, course=request.course, present_speed=request.speed)
        payload = polar_payload(ds, request)
        payload["warnings"] = list(dict.fromkeys(str(w.message) for w in caught))
        svg = sk.decision.polar_svg(ds, size=600, title=f"{self.title}: Hs {ds.attrs['hs']:.2f} m, true courses")
        self.dataset, self.request, self.payload, self.svg = ds, request, payload, svg
        self.updates += 1
        self.last_update_s = time.perf_counter() - start

    def update(self, data: dict) -> dict:
        """Validate ``data`` (see :func:`parse_request`), rerun the polar and return the new payload.

        Raises
        ------
        FieldError
            For bad input; the session is unchanged.
        """
        request = parse_request(data, self.spectra_dir)
        with self._lock:
            self._apply(request)
            return self.payload

    def spectrum_files(self) -> list[str]:
        """Names of the files in the spectra folder (sorted), for the page's picker."""
        if self.spectra_dir is None:
            return []
        return sorted(p.name for p in self.spectra_dir.iterdir() if p.is_file() and not p.name.startswith("."))


def _imo_guidance(table: dict, lpp, rao):
    """IMO zones from ``[polar]`` (ship_length, roll_period_s) or the database's Lpp and the motions' roll period."""
    length = table.get("ship_length") or lpp
    if length is None:
        return None
    if table.get("roll_period_s"):
        return sk.decision.ImoGuidance(ship_length=float(length), roll_period=float(table["roll_period_s"]))
    return sk.decision.ImoGuidance.from_motions(rao, ship_length=float(length))


def _initial_request(analysis) -> Request:
    """The first ``[polar]`` sea state, else the design (linearisation) one, else the first [[sea_state]], else a
    moderate sea; the marker at ``[polar]``'s present course and speed (default 000°, 0 kn)."""
    table = analysis.polar or {}
    course_deg, speed_kn = table.get("course_deg") or 0.0, table.get("speed_kn") or 0.0
    names = table.get("sea_states") or [analysis.linearise_in or next(iter(analysis.sea_states), None)]
    if names[0] is not None:
        return Request(sea_state=analysis.sea_states[names[0]], description={
            "analysis_sea_state": names[0], "course_deg": course_deg % 360.0, "speed_kn": speed_kn},
            course=float(np.deg2rad(course_deg % 360.0)), speed=float(sk.conventions.knots_to_ms(speed_kn)))
    return parse_request({"sea_hs_m": 2.0, "sea_tp_s": 8.0, "sea_from_deg": 0.0, "course_deg": course_deg,
                          "speed_kn": speed_kn})
