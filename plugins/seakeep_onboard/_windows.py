"""The forecast's weather windows for the page and for ``GET /api/windows``."""

from __future__ import annotations

import html
import math

import numpy as np

import seakeep_core as sk


def _plain(value):
    """A JSON-ready scalar: numpy numbers and datetimes to Python, NaN to None."""
    if isinstance(value, np.datetime64):
        return str(np.datetime_as_string(value, unit="s"))
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value if isinstance(value, str | int | float | bool) or value is None else str(value)


STEP_VARIABLES = ("workable", "fits", "best_utilisation", "best_course_deg", "best_speed_kn")


def windows_rows(windows) -> list[dict]:
    """The windows (from ``seakeep_core.decision.weather_windows``) as rows of plain values."""
    return [{str(k): _plain(v) for k, v in row.items()} for row in sk.decision.windows_table(windows)]


def step_rows(windows) -> list[dict]:
    """One row per forecast step: time, whether some cell is acceptable, and the best (course, speed)."""
    times = windows["time"].values.astype("datetime64[s]")
    columns = {name: windows[name].values for name in STEP_VARIABLES}
    return [{"time": _plain(t), **{name: _plain(columns[name][k]) for name in STEP_VARIABLES}}
            for k, t in enumerate(times)]


def windows_payload(windows) -> dict:
    """``GET /api/windows``: the windows where the operation fits, and the forecast steps they come from."""
    return {"duration_h": windows.attrs["duration_s"] / 3600.0, "step_h": windows.attrs["step_s"] / 3600.0,
            "windows": windows_rows(windows), "steps": step_rows(windows)}


def _table(rows: list[dict], table_id: str) -> str:
    head = "".join(f"<th>{html.escape(k)}</th>" for k in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{html.escape(_cell(v))}</td>" for v in r.values()) + "</tr>"
                   for r in rows)
    return f'<table id="{table_id}"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'


def _cell(value) -> str:
    if value is None:
        return ""
    return f"{value:.3g}" if isinstance(value, float) else str(value)


def windows_html(windows) -> str:
    """The windows as an HTML table (and the steps in a folded table), or a sentence saying why there is none."""
    if windows is None:
        return "<p>No forecast loaded (start the server with <code>--forecast FILE</code>).</p>"
    rows = windows_rows(windows)
    need = f"<p>Operation of {windows.attrs['duration_s'] / 3600.0:g} h, every criterion met (utilisation ≤ 1).</p>"
    found = (_table(rows, "windows-table") if rows else
             '<p id="no-window">The operation fits in no window of this forecast.</p>')
    steps = f"<details><summary>forecast steps</summary>{_table(step_rows(windows), 'steps-table')}</details>"
    return need + found + steps
