"""The onboard page in a real browser: Playwright driving the system's Chromium (Debian's ``chromium``).

No browser is downloaded (never ``playwright install``); without Chromium these tests skip and say how to
install it. One browser per module; the server is the session fixture's loopback server.
"""

from __future__ import annotations

import os
import shutil
from urllib.parse import urlsplit

import numpy as np
import pytest
from PIL import Image

sync_api = pytest.importorskip("playwright.sync_api", reason='browser tests need playwright: pip install ".[test]"')
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
if CHROMIUM is None:
    pytest.skip("browser tests need Chromium: install it with `apt-get install -y chromium` (Debian/Ubuntu)",
                allow_module_level=True)

CELL = '#polar path.cell[data-course_deg="30"][data-speed_kn="2"]'


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield b
        b.close()


@pytest.fixture
def page(browser, server):
    """A fresh page on the server, recording the host of every request it makes."""
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    pg = context.new_page()
    pg.hosts = []
    pg.on("request", lambda request: pg.hosts.append(urlsplit(request.url).netloc))
    pg.goto(server, wait_until="load")
    yield pg
    context.close()


def _submit(page, values: dict) -> None:
    for name, value in values.items():
        page.fill(f"#{name}", str(value))
    page.click("#submit")


def _api_utilisation(server, course: float, speed: float) -> float:
    import httpx

    got = httpx.get(server + "/api/polar", timeout=30).json()
    i = int(np.argmin(np.abs(np.asarray(got["ship_heading_deg"]) - course)))
    j = int(np.argmin(np.abs(np.asarray(got["speed_kn"]) - speed)))
    return got["utilisation"][i][j]


def test_sea_state_update_redraws_the_svg_with_the_new_utilisation(page, server, tmp_path):
    """Enter a sea state in the form: the SVG is replaced, the hovered cell (course 030°, 2 kn) shows the new
    utilisation, equal to GET /api/polar's value for that cell (to the SVG's 4 significant digits); only the
    local server is contacted; the screenshot is not blank (many distinct colours; each cell status in the SVG
    painted in its colour)."""
    _submit(page, {"sea_hs_m": 1.0, "sea_tp_s": 7.0, "sea_from_deg": 30.0, "course_deg": 30, "speed_kn": 2})
    page.wait_for_selector("body[data-updates='1']")
    page.hover(CELL)
    low = float(page.get_attribute("#cell-info", "data-utilisation"))
    assert low == pytest.approx(_api_utilisation(server, 30, 2), rel=5e-4)

    _submit(page, {"sea_hs_m": 4.0})
    page.wait_for_selector("body[data-updates='2']")
    page.hover(CELL)
    high = float(page.get_attribute("#cell-info", "data-utilisation"))
    assert high == pytest.approx(_api_utilisation(server, 30, 2), rel=5e-4)
    assert high > 3 * low  # Hs × 4 (JONSWAP γ follows Tp/√Hs, so not exactly × 4)
    text = page.inner_text("#cell-info")
    assert "governing:" in text and "allowable" in text
    assert page.get_attribute("#polar g.marker", "data-heading_deg") == "30"
    assert "Supporting tool only" in page.inner_text("#disclaimer")

    shot = tmp_path / "onboard.png"
    page.screenshot(path=str(shot), full_page=True)
    if os.environ.get("SEAKEEP_ONBOARD_SCREENSHOT"):  # to look at it by eye
        shutil.copy(shot, os.environ["SEAKEEP_ONBOARD_SCREENSHOT"])
    pixels = np.asarray(Image.open(shot).convert("RGB")).reshape(-1, 3).astype(int)
    assert len({tuple(c) for c in pixels[::97]}) > 50  # not blank: text, axes, hatching, cells
    statuses = {int(s) for s in page.eval_on_selector_all("#polar path.cell", "cs => cs.map(c => c.dataset.status)")}
    for status in statuses:  # each status shown in the SVG is painted in its colour on at least 0.2 % of the page
        rgb = page.eval_on_selector(f'#polar path.cell[data-status="{status}"]', "c => getComputedStyle(c).fill")
        target = [int(v) for v in rgb[rgb.index("(") + 1:-1].split(",")]
        assert (np.abs(pixels - target).sum(axis=1) < 12).mean() > 0.002, (status, rgb)
    local = urlsplit(server).netloc
    assert page.hosts and set(page.hosts) == {local}, page.hosts


BAD = [({"sea_hs_m": -1}, "sea_hs_m"), ({"sea_tp_s": "long"}, "sea_tp_s"),
       ({"spectrum_file": "not-there.nc"}, "spectrum_file"), ({"spectrum_file": "../outside.nc"}, "spectrum_file")]


def test_bad_form_input_shows_a_clear_message_and_the_page_keeps_working(page):
    """Negative Hs, text, a missing file, a path outside the spectra folder: each shows a message naming the
    field and leaves the shown polar as it was; a good entry afterwards still updates the page."""
    before = page.inner_html("#polar")
    for values, field in BAD:
        _submit(page, {"sea_hs_m": 2.0, "sea_tp_s": 8.0, "sea_from_deg": 0.0, "spectrum_file": "", **values})
        page.wait_for_selector(f'#message.error[data-field="{field}"]')
        assert field in page.inner_text("#message")
        assert page.inner_html("#polar") == before
        page.evaluate("document.getElementById('message').className = ''")
    _submit(page, {"sea_hs_m": 2.0, "sea_tp_s": 8.0, "sea_from_deg": 0.0, "spectrum_file": ""})
    page.wait_for_selector("#message.ok")
    assert page.inner_html("#polar") != before


def test_imo_overlays_toggle(page):
    """Unticking a zone hides its hatched group; ticking shows it again."""
    zone = page.get_attribute("input.zone-toggle", "value")
    group = f'#polar g.imo-zone[data-zone="{zone}"]'
    assert page.eval_on_selector(group, "g => getComputedStyle(g).display") != "none"
    page.uncheck(f'input.zone-toggle[value="{zone}"]')
    assert page.eval_on_selector(group, "g => getComputedStyle(g).display") == "none"
    page.check(f'input.zone-toggle[value="{zone}"]')
    assert page.eval_on_selector(group, "g => getComputedStyle(g).display") != "none"


def test_measured_spectrum_picked_from_the_folder(page):
    page.fill("#spectrum_file", "ww3file.nc")
    page.click("#submit")
    page.wait_for_selector("#message.ok")
    assert "ww3file.nc" in page.inner_text("#sea-now")
