"""Server robustness on loopback: 200 concurrent API requests all answered, then a clean stop."""

from __future__ import annotations

import asyncio
import socket
from urllib.parse import urlsplit

import httpx
from seakeep_onboard import running_server

N_REQUESTS = 200


async def _burst(url: str) -> list[httpx.Response]:
    """200 requests in flight at once (bounded: one client, 200 connections, 60 s overall): reads of the
    polar and the SVG, sea-state updates, and bad updates, interleaved."""
    good = {"sea_hs_m": 2.5, "sea_tp_s": 8.0, "sea_from_deg": 90.0}
    limits = httpx.Limits(max_connections=N_REQUESTS, max_keepalive_connections=20)
    async with httpx.AsyncClient(base_url=url, timeout=60, limits=limits) as client:
        def request(i: int):
            kind = i % 10
            if i % 40 == 0:
                return client.post("/api/sea-state", json={**good, "sea_hs_m": 1.0 + i / 100})
            if kind == 1:
                return client.post("/api/sea-state", json={**good, "sea_hs_m": -1})
            if kind == 2:
                return client.get("/api/polar.svg")
            return client.get("/api/polar")
        return await asyncio.wait_for(asyncio.gather(*(request(i) for i in range(N_REQUESTS))), timeout=60)


def test_200_concurrent_requests_none_lost_and_clean_stop(session):
    """Every one of 200 concurrent requests gets its expected answer (200, or 400 for the bad updates, whose
    JSON names sea_hs_m); the polar after the burst is one of the posted sea states; the server thread stops
    and the port is released."""
    with running_server(session) as url:
        responses = asyncio.run(_burst(url))
        port = urlsplit(url).port
        final = httpx.get(url + "/api/polar", timeout=30).json()
    assert len(responses) == N_REQUESTS
    for i, r in enumerate(responses):
        if i % 10 == 1:
            assert r.status_code == 400 and r.json()["field"] == "sea_hs_m"
        else:
            assert r.status_code == 200, (i, r.status_code, r.text[:200])
    posted = {round(1.0 + i / 100, 9) for i in range(0, N_REQUESTS, 40)}
    assert final["sea_state"]["sea"]["hs_m"] in posted
    with socket.socket() as probe:
        assert probe.connect_ex(("127.0.0.1", port)) != 0, "the port still accepts connections after the stop"
