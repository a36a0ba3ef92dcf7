"""The JSON API over loopback: what it serves is what the library computes; bad input is a 400 naming the field."""

from __future__ import annotations

import httpx
import numpy as np
import pytest

import seakeep_core as sk

SEA = {"sea_hs_m": 3.5, "sea_tp_s": 8.5, "sea_from_deg": 45.0, "sea_spreading_s": 15,
       "swell_hs_m": 1.5, "swell_tp_s": 13.0, "swell_from_deg": 300.0, "course_deg": 20.0, "speed_kn": 2.0}


def _direct_polar(session):
    """The polar computed directly from the library for SEA (independent of the server's parsing)."""
    theta = sk.conventions.direction_from_wave_from_deg
    sea = sk.SeaState.from_components([
        (sk.spectrum("jonswap", hs=3.5, tp=8.5), float(theta(45.0)), sk.spreading("cos2s", s=15.0)),
        (sk.spectrum("jonswap", hs=1.5, tp=13.0), float(theta(300.0)), sk.spreading("cos2s", s=50.0))])
    return sk.decision.polar(session.transfers, session.pack, sea, speeds=session.speeds, reference="north")


def test_post_sea_state_serves_the_library_polar(server, session):
    """POST /api/sea-state then GET /api/polar: every cell's utilisation, governing criterion and status equal
    a direct seakeep_core.decision.polar call on the hand-built sea + swell (1e-12 relative)."""
    with httpx.Client(base_url=server, timeout=30) as client:
        posted = client.post("/api/sea-state", json=SEA)
        assert posted.status_code == 200, posted.text
        got = client.get("/api/polar").json()
    ds = _direct_polar(session)
    np.testing.assert_allclose(np.asarray(got["utilisation"], float), ds["utilisation"].values, rtol=1e-12)
    assert got["governing"] == ds["governing"].values.tolist()
    assert got["status"] == ds["status"].values.astype(int).tolist()
    np.testing.assert_allclose(got["ship_heading_deg"], np.arange(0, 360, 5.0), atol=1e-9)
    np.testing.assert_allclose(got["speed_kn"], [0, 1, 2, 3], atol=1e-9)
    assert got["marker"] == {"course_deg": 20.0, "speed_kn": 2.0}
    assert posted.json()["svg"].startswith("<svg") and 'class="marker"' in posted.json()["svg"]
    assert got["hs_m"] == pytest.approx(np.hypot(3.5, 1.5), rel=5e-3)


def test_form_encoded_post_is_accepted(server):
    with httpx.Client(base_url=server, timeout=30) as client:
        r = client.post("/api/sea-state", data={"sea_hs_m": "2", "sea_tp_s": "7", "sea_from_deg": "10"})
    assert r.status_code == 200, r.text
    assert r.json()["sea_state"]["sea"]["hs_m"] == 2.0


def test_measured_spectrum_from_the_folder(server):
    with httpx.Client(base_url=server, timeout=30) as client:
        r = client.post("/api/sea-state", json={"spectrum_file": "ww3file.nc"})
    assert r.status_code == 200, r.text
    assert r.json()["sea_state"]["measured"]["spectrum_file"] == "ww3file.nc"
    assert 0.5 < r.json()["hs_m"] < 1.0  # WW3 sample record: Hs 0.65-0.83 m


@pytest.mark.parametrize(("body", "field"), [
    ({"sea_hs_m": -2, "sea_tp_s": 8, "sea_from_deg": 0}, "sea_hs_m"),
    ({"sea_hs_m": "high", "sea_tp_s": 8, "sea_from_deg": 0}, "sea_hs_m"),
    ({"sea_hs_m": 2, "sea_tp_s": 8, "sea_from_deg": 0, "speed_kn": "fast"}, "speed_kn"),
    ({"spectrum_file": "missing.nc"}, "spectrum_file"),
    ({"spectrum_file": "../outside.nc"}, "spectrum_file"),
    ({"spectrum_file": "/etc/passwd"}, "spectrum_file"),
    ("not json{", "body"),
    ([1, 2, 3], "body"),
])
def test_bad_input_is_a_400_naming_the_field_and_the_server_keeps_serving(server, session, body, field):
    """Each bad request: HTTP 400, JSON {error, field} naming the field; the polar shown is unchanged and the
    server answers the next request."""
    before = session.payload
    with httpx.Client(base_url=server, timeout=30) as client:
        if isinstance(body, str):
            r = client.post("/api/sea-state", content=body, headers={"content-type": "application/json"})
        else:
            r = client.post("/api/sea-state", json=body)
        assert r.status_code == 400
        assert r.json()["field"] == field
        assert field in r.json()["error"]
        assert client.get("/api/polar").status_code == 200
    assert session.payload is before


def test_oversized_body_is_refused(server):
    with httpx.Client(base_url=server, timeout=30) as client:
        r = client.post("/api/sea-state", content=b"{" + b" " * 70000 + b"}",
                        headers={"content-type": "application/json"})
    assert r.status_code == 400 and r.json()["field"] == "body"


def test_windows_without_a_forecast_is_a_404_saying_how(server):
    with httpx.Client(base_url=server, timeout=30) as client:
        r = client.get("/api/windows")
    assert r.status_code == 404
    assert r.json() == {"error": "no forecast loaded: start the server with --forecast FILE", "field": "forecast"}


def test_page_is_self_contained(server):
    """The page references no external resource (no http(s) URL besides the SVG namespace) and forbids any
    through its Content-Security-Policy; it carries the IMO §1.3 disclaimer."""
    with httpx.Client(base_url=server, timeout=30) as client:
        r = client.get("/")
    assert r.status_code == 200
    text = r.text.replace("http://www.w3.org/2000/svg", "")
    assert "http://" not in text and "https://" not in text and "//cdn" not in text
    assert "default-src 'none'" in r.headers["content-security-policy"]
    assert "only a supporting tool" in text.lower() or "supporting tool only" in text.lower()


FORECAST = """time,sea_hs_m,sea_tp_s,sea_from_deg
2026-12-17T00:00,0.5,7,0
2026-12-17T03:00,0.5,7,0
2026-12-17T06:00,0.6,7,0
2026-12-17T09:00,9.0,12,0
2026-12-17T12:00,9.0,12,0
2026-12-17T15:00,0.5,7,0
"""


def test_windows_of_a_hand_made_forecast(session, tmp_path):
    """Hand-made forecast: calm (Hs ≤ 0.6 m) 00-09 h, a 9 m storm 09-15 h, calm from 15 h. A 6 h operation
    fits only in 00:00-09:00 (the last calm step alone is 3 h). GET /api/windows serves exactly
    decision.windows_table of the same call, and the page lists the window."""
    from seakeep_onboard import OnboardSession, running_server

    path = tmp_path / "forecast.csv"
    path.write_text(FORECAST, encoding="utf-8")
    windows = sk.decision.weather_windows(session.transfers, session.pack, sk.decision.read_forecast(path),
                                          duration=6 * 3600.0, speeds=session.speeds)
    served = OnboardSession(session.transfers, session.pack, speeds=session.speeds, initial=session.request,
                            title="windows test", windows=windows)
    with running_server(served) as url, httpx.Client(base_url=url, timeout=30) as client:
        got = client.get("/api/windows").json()
        page = client.get("/").text
    assert got["windows"] == sk.decision.windows_table(windows)
    assert [(w["start"], w["end"]) for w in got["windows"]] == [("2026-12-17T00:00:00", "2026-12-17T09:00:00")]
    assert got["duration_h"] == 6.0 and got["step_h"] == 3.0
    assert [s["workable"] for s in got["steps"]] == [True, True, True, False, False, True]
    assert 'id="windows-table"' in page and "2026-12-17T00:00:00" in page
