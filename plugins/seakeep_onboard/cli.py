"""``seakeep onboard``: start the session (the analysis computed once) and serve the page."""

from __future__ import annotations

import sys

import seakeep_core as sk

from . import INSTALL_HINT, missing_requirements


class OnboardCommand(sk.Command):
    """``seakeep onboard``."""

    name = "onboard"
    description = "serve the onboard page: live polar diagram and JSON API (onboard extra)"

    @classmethod
    def add_arguments(cls, p) -> None:
        from pathlib import Path

        from ._defaults import DEFAULT_HOST, DEFAULT_PORT

        p.add_argument("analysis", type=Path, help="analysis TOML file (with [criteria])")
        p.add_argument("--forecast", type=Path, default=None, help="forecast file for the weather windows")
        p.add_argument("--duration-h", type=float, default=6.0,
                       help="hours the operation needs, for the weather windows (default 6)")
        p.add_argument("--spectra", type=Path, default=None,
                       help="folder of measured spectrum files the page may pick from (nothing outside it is read)")
        p.add_argument("--port", type=int, default=DEFAULT_PORT, help=f"TCP port (default {DEFAULT_PORT})")
        p.add_argument("--host", default=DEFAULT_HOST,
                       help=f"address to bind (default {DEFAULT_HOST}, this machine only; give the ship's LAN "
                       "address explicitly to expose the page there)")
        p.add_argument("--quiet", action="store_true", help="no progress bar")

    @classmethod
    def run(cls, args, progress) -> int:
        return run(args, progress)


def run(args, progress) -> int:
    """Run ``seakeep onboard`` with parsed ``args``; returns the exit code."""
    missing = missing_requirements()
    if missing:
        print(f"seakeep onboard: the onboard page needs {', '.join(missing)}, which is not installed: "
              f"{INSTALL_HINT}", file=sys.stderr)
        return 2
    if not 0 <= args.port <= 65535:
        raise sk.InputError(f"--port: got {args.port}; expected a TCP port 0-65535")
    if not (args.duration_h > 0 and args.duration_h < 1e4):
        raise sk.InputError(f"--duration-h: got {args.duration_h}; expected hours > 0")
    from ._server import serve
    from ._session import OnboardSession

    session = OnboardSession.from_analysis_file(args.analysis, spectra_dir=args.spectra, forecast=args.forecast,
                                                duration=args.duration_h * 3600.0, progress=progress)
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        print(f"seakeep onboard: listening on {args.host}: every computer that reaches it can see the page and "
              "change the sea state shown", flush=True)
    try:
        serve(session, host=args.host, port=args.port,
              ready=lambda url: print(f"seakeep onboard: serving {url} (Ctrl-C to stop)", flush=True))
    except KeyboardInterrupt:
        pass
    print("seakeep onboard: stopped")
    return 0
