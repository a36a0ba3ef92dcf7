"""``seakeep onboard``: exit 2 with the install hint without the extra, clear errors, and a real start/stop."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from seakeep_core.cli import main

ANALYSIS = Path(__file__).parent / "data" / "analysis.toml"



def test_without_the_extra_exits_2_naming_the_install_command(monkeypatch, capsys):
    monkeypatch.setattr("seakeep_onboard.cli.missing_requirements", lambda: ["starlette", "uvicorn"])
    assert main(["onboard", str(ANALYSIS)]) == 2
    err = capsys.readouterr().err
    assert 'pip install "seakeep[onboard]"' in err and "starlette" in err


@pytest.mark.parametrize(("args", "words"), [
    (["--port", "70000"], "--port"),
    (["--duration-h", "-1"], "--duration-h"),
])
def test_bad_options_exit_2(capsys, args, words):
    assert main(["onboard", str(ANALYSIS), *args]) == 2
    assert words in capsys.readouterr().err


def test_missing_analysis_file_exits_2(tmp_path, capsys):
    assert main(["onboard", str(tmp_path / "nope.toml"), "--quiet"]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_serves_until_interrupted_then_stops_cleanly(tmp_path, spectra_dir):
    """The real command on a free loopback port (--port 0) with a forecast: it prints the URL, answers the
    page and the three API routes, and exits 0 on Ctrl-C (SIGINT) saying it stopped."""
    forecast = tmp_path / "forecast.csv"
    forecast.write_text("time,sea_hs_m,sea_tp_s,sea_from_deg\n2026-12-17T00:00,1.0,8,0\n2026-12-17T03:00,1.0,8,0\n",
                        encoding="utf-8")
    cmd = [sys.executable, "-m", "seakeep_core.cli", "onboard", str(ANALYSIS), "--port", "0", "--quiet",
           "--forecast", str(forecast), "--duration-h", "3", "--spectra", str(spectra_dir)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONWARNINGS": "ignore"})
    try:
        deadline = time.monotonic() + 180
        line = ""
        while "serving" not in line:
            assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read() if proc.poll() else line
            line = proc.stdout.readline()
        url = re.search(r"http://127\.0\.0\.1:\d+/", line).group(0)
        with httpx.Client(base_url=url, timeout=30) as client:
            assert "seakeep onboard" in client.get("/").text
            assert client.get("/api/polar").status_code == 200
            assert client.get("/api/windows").json()["windows"][0]["length_h"] == 6.0
            posted = client.post("/api/sea-state", json={"spectrum_file": "ww3file.nc"})
            assert posted.status_code == 200, posted.text
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    assert "stopped" in out


def test_every_seakeep_command_parses_without_the_onboard_extra():
    """A plain `pip install .` has no starlette/uvicorn: building the parser (every `seakeep` command) must not
    import them (CI failed once on exactly this). A fresh interpreter with both imports blocked."""
    code = ("import sys; sys.modules['uvicorn'] = None; sys.modules['starlette'] = None; "
            "from seakeep_core.cli import _parser, _plugin_commands; argv = ['onboard', 'x.toml']; "
            "a = _parser(_plugin_commands(argv)).parse_args(argv); "
            "print(a.host, a.port)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["127.0.0.1", "8750"]
