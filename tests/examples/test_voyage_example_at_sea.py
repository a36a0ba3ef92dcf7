"""The shipped heavy-transport route stays at sea.

Reference: the global-land-mask raster (1 km; the routing land mask) sampled every 120 s of sailing at the
route's 8 kn (about 0.27 nm) along the geodesic legs; no sample may be on land. An earlier version of the
example cut across south-east England and the Bahamas.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
from global_land_mask import globe

from seakeep_core.voyage import Route

ROOT = Path(__file__).resolve().parents[2]


def test_heavy_transport_route_never_crosses_land():
    doc = tomllib.loads((ROOT / "examples/heavy_transport/voyage.toml").read_text(encoding="utf-8"))
    route = Route(doc["route"]["waypoints"], speed_kn=doc["route"]["speed_kn"])
    track = route.track(120.0)
    on_land = globe.is_land(track["lat_deg"], track["lon_deg"])
    assert not on_land.any(), np.c_[track["lat_deg"], track["lon_deg"]][on_land][:5]
