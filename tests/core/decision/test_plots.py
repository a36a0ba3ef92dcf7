"""plot_polar writes a PNG for both frames (zones, marker, governing panel); non-polar input is refused."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from seakeep_core import InputError
from seakeep_core.decision import ImoGuidance, plot_polar, polar


@pytest.mark.parametrize("reference", ["north", "waves"])
def test_plot_polar_writes_a_png(transfers, criteria, sea_swell, tmp_path, reference):
    """A PNG of report size (two panels at 110 dpi: 1430 × 770 px) is written and returned."""
    from PIL import Image

    ds = polar(transfers, criteria, sea_swell, speeds=[0.0, 2.5, 5.0], reference=reference,
               imo=ImoGuidance(ship_length=60.0, roll_period=12.0), course=np.deg2rad(300.0), present_speed=2.5)
    out = plot_polar(ds, tmp_path / f"polar_{reference}.png")
    with Image.open(out) as image:
        assert image.size == (1430, 770)
        assert len(np.unique(np.asarray(image.convert("RGB")).reshape(-1, 3), axis=0)) > 50  # not blank


def test_plot_polar_refuses_other_datasets(tmp_path):
    """A Dataset that is not a polar: the error names the missing variable."""
    with pytest.raises(InputError, match="utilisation"):
        plot_polar(xr.Dataset(), tmp_path / "x.png")
