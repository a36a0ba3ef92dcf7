"""The shipped monohull example runs silently and every figure it writes is a readable, non-blank PNG.

Runs ``seakeep run examples/monohull/analysis.toml`` once (the README quick start) through the CLI and
opens each PNG back: its size must be a report figure's (6–12 inches wide at the figures' 110 dpi,
at most 1400 px high) and it must have content (pixel standard deviation > 0.05 and ≥ 1 % non-white
pixels). Warnings: none may appear (spectral tail, coverage of the limiting-Hs spectra, forward-speed
approximations, thin resonance peaks).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pytest

from seakeep_core.cli import main

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "monohull" / "analysis.toml"
FIGURES = {"rao_0kn.png", "rao_10kn.png", "rao_15kn.png", "polar_design.png", "polar_sea_and_swell.png",
           "limiting_hs_headings.png", "limiting_hs_head_seas.png", "operability_polar.png",
           "operability_vs_heading.png", "operability_per_criterion.png", "longterm_exceedance.png"}


@pytest.fixture(scope="module")
def example_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("example") / "results"
    import contextlib
    import io

    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(["run", str(EXAMPLE), "--out", str(out), "--quiet"])
    return code, out, err.getvalue()


def test_example_runs_with_zero_warnings(example_run):
    """The shipped example prints no warning at all (issue 9 §5). The CLI records every warning with the filter
    "always" and prints them grouped at the end of stderr, so an empty stderr means none was raised.

    The spectral-tail warning is gone honestly: the kernel bounds each response's missed variance by
    |H(ω_max)|² × the wave variance above ω_max (docs/statistics.md) and the example states its accepted
    response coverage. The thin-peak warning is gone because the refinement plans with the damping the solve
    uses (docs/motions.md): the roll peak of the overtaking root at 52.5°, 10 kn (ω ≈ 2.65 rad/s, 11 % of the roll
    peak), which the radiation-only plan left at 0.89 steps per half-power band, now spans at least 4."""
    code, _, err = example_run
    assert code == 0, err
    assert err.strip() == "", err


def test_example_writes_every_figure(example_run):
    _, out, _ = example_run
    assert {p.name for p in out.glob("*.png")} == FIGURES


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_figure_size_and_content(example_run, name):
    _, out, _ = example_run
    image = mpimg.imread(out / name)
    height, width = image.shape[:2]
    assert 660 <= width <= 1320 and 400 <= height <= 1400, (width, height)
    rgb = image[..., :3]
    if image.shape[-1] == 4:
        assert image[..., 3].min() == pytest.approx(1.0)  # opaque: prints on any page colour
    assert rgb.std() > 0.05
    assert np.mean(rgb.sum(axis=-1) < 2.9) > 0.01
