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


def windows_rows(windows) -> list[dict]:
    """The windows (from ``seakeep_core.decision.weather_windows``) as rows of plain values."""
    return [{str(k): _plain(v) for k, v in row.items()} for row in sk.decision.windows_table(windows)]


def windows_payload(windows) -> dict:
    """``GET /api/windows``: the windows where the operation fits, and the forecast it was judged on."""
    return {"windows": windows_rows(windows), "attrs": {str(k): _plain(v) for k, v in windows.attrs.items()}}


def windows_html(windows) -> str:
    """An HTML table of the windows, or a sentence saying why there is none."""
    if windows is None:
        return "<p>No forecast loaded (start the server with <code>--forecast FILE</code>).</p>"
    rows = windows_rows(windows)
    if not rows:
        return '<p id="no-window">The operation fits in no window of this forecast.</p>'
    head = "".join(f"<th>{html.escape(k)}</th>" for k in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{html.escape('' if v is None else str(v))}</td>" for v in r.values())
                   + "</tr>" for r in rows)
    return f'<table id="windows-table"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'
