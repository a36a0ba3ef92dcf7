"""The Starlette application: the page, and the JSON API other onboard systems can call.

``GET /`` the page · ``GET /api/polar`` the polar grid · ``GET /api/polar.svg`` its SVG ·
``POST /api/sea-state`` a new sea state (JSON object or form) → the new polar and SVG ·
``GET /api/windows`` the forecast's weather windows. Bad input answers HTTP 400 with
``{"error": message, "field": name}``; the server keeps serving.
"""

from __future__ import annotations

import json
from urllib.parse import parse_qsl

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Route

import seakeep_core as sk

from ._input import FieldError
from ._page import render_page
from ._windows import windows_payload

#: Largest request body accepted [bytes]: a sea-state form is a few hundred bytes.
MAX_BODY = 65536
#: The page loads nothing but itself: inline styles and script, API calls to this server only.
CSP = ("default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; connect-src 'self'; "
       "img-src 'self' data:; form-action 'self'; base-uri 'none'; frame-ancestors 'none'")


def _error(message: str, field: str | None, status: int = 400) -> JSONResponse:
    return JSONResponse({"error": message, "field": field}, status_code=status)


async def _body(request: Request):
    length = request.headers.get("content-length")
    if length is not None and (not length.isdigit() or int(length) > MAX_BODY):
        raise FieldError("body", f"{length} bytes", f"a request body of at most {MAX_BODY} bytes")
    raw = await request.body()
    if len(raw) > MAX_BODY:
        raise FieldError("body", f"{len(raw)} bytes", f"a request body of at most {MAX_BODY} bytes")
    if request.headers.get("content-type", "").split(";")[0].strip() == "application/x-www-form-urlencoded":
        return dict(parse_qsl(raw.decode("utf-8", "replace"), keep_blank_values=True))
    try:
        return json.loads(raw.decode("utf-8") or "null")
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise FieldError("body", raw[:60].decode("utf-8", "replace"), f"a JSON object ({exc})") from None


def create_app(session) -> Starlette:
    """The ASGI application serving ``session`` (an :class:`OnboardSession`)."""

    async def page(request: Request) -> HTMLResponse:
        return HTMLResponse(render_page(session), headers={"Content-Security-Policy": CSP})

    async def polar(request: Request) -> JSONResponse:
        return JSONResponse(session.payload)

    async def polar_svg(request: Request) -> Response:
        return Response(session.svg, media_type="image/svg+xml")

    async def sea_state(request: Request) -> JSONResponse:
        try:
            data = await _body(request)
            payload = await run_in_threadpool(session.update, data)
        except FieldError as exc:
            return _error(str(exc), exc.field)
        except sk.SeakeepError as exc:  # e.g. a sea state the transfers cannot represent
            return _error(str(exc), "sea_state")
        return JSONResponse({**payload, "svg": session.svg, "compute_s": session.last_update_s})

    async def windows(request: Request) -> JSONResponse:
        if session.windows is None:
            return _error("no forecast loaded: start the server with --forecast FILE", "forecast", 404)
        return JSONResponse(windows_payload(session.windows))

    routes = [Route("/", page), Route("/api/polar", polar), Route("/api/polar.svg", polar_svg),
              Route("/api/sea-state", sea_state, methods=["POST"]), Route("/api/windows", windows)]
    return Starlette(routes=routes)
