"""The shipped monohull example runs silently and every figure it writes is a readable, non-blank PNG.

Runs ``seakeep run examples/monohull/analysis.toml`` once (the README quick start) through the CLI and opens
each PNG back: its size must be a report figure's (6–12 inches wide at the figures' 110 dpi, at most 1400 px
high) and it must have content (pixel standard deviation > 0.05 and ≥ 1 % non-white pixels), and no label may
be clipped: every visible text (titles, tick and axis labels, legends, annotations) lies inside the figure to
within 1 px, and no tick label of one panel overlaps one of another panel — the figures have fixed margins,
not a layout engine, so this is what keeps them readable. Warnings: none may appear (spectral tail, coverage
of the limiting-Hs spectra, forward-speed approximations, thin resonance peaks).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.text import Text

from seakeep_core.cli import main

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "monohull" / "analysis.toml"
FIGURES = {"rao_0kn.png", "rao_10kn.png", "rao_15kn.png", "polar_design.png", "polar_sea_and_swell.png",
           "limiting_hs_headings.png", "limiting_hs_head_seas.png", "operability_polar.png",
           "operability_vs_heading.png", "operability_per_criterion.png", "longterm_exceedance.png"}


#: where each figure's texts were drawn: {file name: (figure box, [(text, box, axes)])}, filled by the run
LAYOUT: dict = {}


def _record_layout(save):
    """Wrap Figure.savefig: note the window extent of every text and legend as it is drawn into the file."""
    def savefig(fig, fname, *args, **kwargs):
        drawn = []

        def recording(draw):
            def wrapped(artist, renderer):
                draw(artist, renderer)
                if artist.get_visible() and (not isinstance(artist, Text) or artist.get_text().strip()):
                    drawn.append((artist, artist.get_window_extent(renderer), artist.axes))
            return wrapped

        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(Text, "draw", recording(Text.draw))
            mp.setattr(Legend, "draw", recording(Legend.draw))
            result = save(fig, fname, *args, **kwargs)
        LAYOUT[Path(fname).name] = (fig.bbox, drawn)
        return result
    return savefig


@pytest.fixture(scope="module")
def example_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("example") / "results"
    import contextlib
    import io

    err = io.StringIO()
    with (pytest.MonkeyPatch.context() as mp, contextlib.redirect_stderr(err),
          contextlib.redirect_stdout(io.StringIO())):
        mp.setattr(Figure, "savefig", _record_layout(Figure.savefig))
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


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_no_clipped_or_colliding_labels(example_run, name):
    """Every visible text and legend lies inside the figure (1 px tolerance) and tick labels of different
    panels do not overlap (e.g. the "30" of one panel's period axis and the "5" of the next one's)."""
    figure_box, texts = LAYOUT[name]
    clipped = [(getattr(a, "get_text", lambda: "legend")(), tuple(np.round(b.extents)))
               for a, b, _ in texts if b.x0 < -1 or b.y0 < -1 or b.x1 > figure_box.x1 + 1 or b.y1 > figure_box.y1 + 1]
    assert not clipped, (figure_box.extents, clipped)
    ticks = [(a.get_text(), b, ax) for a, b, ax in texts
             if ax is not None and isinstance(a, Text) and a in (*ax.get_xticklabels(), *ax.get_yticklabels())]
    collisions = [(t1, t2) for i, (t1, b1, ax1) in enumerate(ticks) for t2, b2, ax2 in ticks[i + 1:]
                  if ax1 is not ax2 and b1.overlaps(b2)]
    assert not collisions, collisions
