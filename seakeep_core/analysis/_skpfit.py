"""``[[skpfit]]`` tables: SKP curve fits of measured response points as responses of an analysis.

The points file is a CSV whose column names carry their units (docs/analysis-file.md):

* ``heading_deg`` — wave heading relative to the ship (0 following, 180 head seas);
* ``speed_kn`` — ship speed;
* ``omega_e_rad_per_s`` (encounter frequency |ωe|) or ``omega_rad_per_s`` (absolute wave frequency);
* one amplitude column per unit wave amplitude: ``amplitude_m_per_m``, ``amplitude_rad_per_m``,
  ``amplitude_deg_per_m``, ``amplitude_m_per_s2_per_m`` or ``amplitude_g_per_m``.

One SKP curve is fitted per (heading, speed) group of rows (:func:`seakeep_core.skpfit.fit_skp`); the
fits give an amplitude-only transfer function on the motions' frequency grid
(:func:`seakeep_core.skpfit.skp_transfer`).
"""

from __future__ import annotations

import csv
from pathlib import Path

import attrs
import numpy as np

from .._suggest import did_you_mean
from ..conventions import STANDARD_GRAVITY, knots_to_ms
from ..errors import AnalysisFileError, SeakeepError

#: amplitude column → (factor to SI, SI unit)
AMPLITUDE_COLUMNS = {
    "amplitude_m_per_m": (1.0, "m"),
    "amplitude_rad_per_m": (1.0, "rad"),
    "amplitude_deg_per_m": (np.pi / 180.0, "rad"),
    "amplitude_m_per_s2_per_m": (1.0, "m/s²"),
    "amplitude_g_per_m": (STANDARD_GRAVITY, "m/s²"),
}
FREQUENCY_COLUMNS = {"omega_e_rad_per_s": "encounter", "omega_rad_per_s": "wave"}


@attrs.frozen(eq=False)
class SkpResponse:
    """A response defined by SKP fits of measured points, one fit per (wave heading, speed).

    Quacks like :class:`~seakeep_core.responses.Response` for the run (``key``, ``units``,
    ``statistic``, :meth:`transfer`), but its transfer does not depend on the motions: amplitudes only.
    """

    label: str
    form: str
    fits: tuple
    file: Path
    statistic: str = "amplitude"

    @property
    def key(self) -> str:
        return self.label

    @property
    def name(self) -> str:
        return "skpfit"

    @property
    def units(self) -> str:
        from ..skpfit import FORMS

        return FORMS[self.form][1]

    @property
    def headings(self) -> np.ndarray:
        return np.unique([np.mod(f.heading, 2 * np.pi) for f in self.fits])

    @property
    def speeds(self) -> np.ndarray:
        return np.unique([f.speed for f in self.fits])

    def transfer(self, motions):
        """Amplitude transfer [SI per m] on the motions' ω grid, dims (omega, heading, speed).

        Port/starboard symmetry is assumed (as :meth:`HydroDB.expand_headings`): a fit at heading β in
        (0°, 180°) also stands for 360° − β unless the file gives that heading too.
        """
        from ..skpfit import skp_transfer

        given = {(round(float(np.mod(f.heading, 2 * np.pi)), 9), f.speed) for f in self.fits}
        mirrored = [attrs.evolve(f, heading=2 * np.pi - np.mod(f.heading, 2 * np.pi)) for f in self.fits
                    if 0 < np.mod(f.heading, 2 * np.pi) < np.pi
                    and (round(float(2 * np.pi - np.mod(f.heading, 2 * np.pi)), 9), f.speed) not in given]
        return skp_transfer([*self.fits, *mirrored], np.asarray(motions.omega, float), label=self.label)


def read_points(path: Path, where: str) -> tuple[str, dict, str]:
    """The frequency kind, the points per (heading [rad], speed [m/s]) — {(β, U): (f [rad/s], amplitude [SI])} —
    and the SI unit of the amplitudes (per m of wave amplitude)."""
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError) as exc:
        raise AnalysisFileError(f"{where}: cannot read {str(path)!r}: {exc}") from None
    rows = [r for r in rows if r and any(c.strip() for c in r) and not r[0].lstrip().startswith("#")]
    if len(rows) < 2:
        raise AnalysisFileError(f"{where}: {str(path)!r} has no data rows; expected a header and measured points")
    header = [h.strip() for h in rows[0]]
    allowed = ["heading_deg", "speed_kn", *FREQUENCY_COLUMNS, *AMPLITUDE_COLUMNS]
    for h in header:
        if h not in allowed:
            raise AnalysisFileError(f"{where}: {str(path)!r}: unknown column {h!r}{did_you_mean(h, allowed)}; "
                                    f"columns: heading_deg, speed_kn, one of {', '.join(FREQUENCY_COLUMNS)}, one of "
                                    f"{', '.join(AMPLITUDE_COLUMNS)}")
    freq = [h for h in header if h in FREQUENCY_COLUMNS]
    amp = [h for h in header if h in AMPLITUDE_COLUMNS]
    if "heading_deg" not in header or "speed_kn" not in header or len(freq) != 1 or len(amp) != 1:
        raise AnalysisFileError(f"{where}: {str(path)!r}: header {header} must hold heading_deg, speed_kn, exactly "
                                f"one of {', '.join(FREQUENCY_COLUMNS)} and exactly one of "
                                f"{', '.join(AMPLITUDE_COLUMNS)}")
    for n, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise AnalysisFileError(f"{where}: {str(path)!r}: data row {n} has {len(r)} values; the header has "
                                    f"{len(header)}")
    try:
        data = np.array([[float(c) for c in r] for r in rows[1:]], dtype=float)
    except ValueError as exc:
        raise AnalysisFileError(f"{where}: {str(path)!r}: a value is not a number ({exc})") from None
    if not np.all(np.isfinite(data)):
        raise AnalysisFileError(f"{where}: {str(path)!r}: values must be finite numbers")
    col = {h: data[:, i] for i, h in enumerate(header)}
    if np.any(col["speed_kn"] < 0):
        raise AnalysisFileError(f"{where}: {str(path)!r}: speed_kn must be >= 0")
    factor = AMPLITUDE_COLUMNS[amp[0]][0]
    groups: dict = {}
    for beta, u in sorted({(b, s) for b, s in zip(col["heading_deg"], col["speed_kn"], strict=True)}):
        rows_ = (col["heading_deg"] == beta) & (col["speed_kn"] == u)
        key = (float(np.deg2rad(np.mod(beta, 360.0))), float(knots_to_ms(u)))
        groups[key] = (col[freq[0]][rows_], factor * col[amp[0]][rows_])
    return FREQUENCY_COLUMNS[freq[0]], groups, AMPLITUDE_COLUMNS[amp[0]][1]


def build_skpfit(checker, table: dict, path: str) -> SkpResponse:
    """Fit every (heading, speed) group of a ``[[skpfit]]`` table's points file."""
    from ..skpfit import FORMS, fit_skp

    where = f"{checker.file}: [{path}]"
    kind, groups, si_unit = read_points(table["file"], where)
    form = table["form"]
    if si_unit != FORMS[form][1]:
        raise AnalysisFileError(f"{where}: the amplitude column of {table['file'].name!r} is in {si_unit} per m but "
                                f"the {form} form is a response in {FORMS[form][1]} per m")
    if table["end_values"] is not None and table["end_x"] is None:
        raise AnalysisFileError(f"{where}: 'end_values' needs 'end_x' (where the end values are added)")
    fits = []
    for (beta, u), (f, amplitude) in groups.items():
        try:
            fits.append(fit_skp(f, amplitude, form=form, length=table["length"], heading=beta, speed=u,
                                frequency_kind=kind, branch=table["branch"], end_x=table["end_x"],
                                end_values=table["end_values"] or "table"))
        except SeakeepError as exc:
            raise AnalysisFileError(f"{where}: points at heading {np.rad2deg(beta):.4g} deg, speed "
                                    f"{u / knots_to_ms(1.0):.4g} kn in {table['file'].name!r}: {exc}") from None
    return SkpResponse(label=table["label"], form=form, fits=tuple(fits), file=table["file"])


def check_speeds(checker, response: SkpResponse, speeds: np.ndarray, path: str) -> None:
    """Every [motions] speed needs fits (the statistics select speeds exactly)."""
    have = response.speeds
    missing = [u for u in speeds if not np.any(np.isclose(have, u, rtol=1e-6, atol=1e-6))]
    if missing:
        kn = knots_to_ms(1.0)
        raise AnalysisFileError(f"{checker.file}: [{path}] ({response.label!r}): no measured points at speed(s) "
                                f"{', '.join(f'{u / kn:.4g}' for u in missing)} kn of [motions]; the file gives "
                                f"{', '.join(f'{u / kn:.4g}' for u in have)} kn")
    for u in have:
        headings = {np.mod(f.heading, 2 * np.pi) for f in response.fits if np.isclose(f.speed, u)}
        if len(headings) != response.headings.size:
            raise AnalysisFileError(f"{checker.file}: [{path}] ({response.label!r}): give points at the same "
                                    f"headings for every speed ({response.headings.size} headings in all, "
                                    f"{len(headings)} at {u / knots_to_ms(1.0):.4g} kn)")
