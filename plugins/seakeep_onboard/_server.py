"""Running the application with uvicorn: in the foreground (the CLI) or in a thread (tests, benchmarks)."""

from __future__ import annotations

import contextlib
import socket
import threading
import time

import uvicorn

import seakeep_core as sk

from ._app import create_app
from ._defaults import DEFAULT_HOST, DEFAULT_PORT


def _bind(host: str, port: int) -> socket.socket:
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        raise sk.InputError(f"cannot serve on host {host!r} port {port}: {exc.strerror or exc}; choose another "
                            "--port, or a --host address of this machine") from None
    return sock


def _server(session) -> uvicorn.Server:
    return uvicorn.Server(uvicorn.Config(create_app(session), log_level="warning", access_log=False,
                                         lifespan="off"))


def serve(session, *, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, ready=None) -> None:
    """Serve ``session`` until interrupted (Ctrl-C stops it cleanly).

    Parameters
    ----------
    session : OnboardSession
        What to serve.
    host : str
        Address to bind; loopback by default, the ship's LAN only when given explicitly.
    port : int
        TCP port.
    ready : callable, optional
        ``ready(url)`` once the port is bound.
    """
    sock = _bind(host, port)
    if ready is not None:
        ready(f"http://{host}:{sock.getsockname()[1]}/")
    try:
        _server(session).run(sockets=[sock])
    finally:
        sock.close()


@contextlib.contextmanager
def running_server(session, *, host: str = DEFAULT_HOST, port: int = 0, timeout: float = 10.0):
    """Serve ``session`` from a background thread; yields the base URL and stops the server on exit.

    Parameters
    ----------
    session : OnboardSession
        What to serve.
    host : str
        Address to bind (loopback by default).
    port : int
        Port; 0 picks a free one.
    timeout : float
        Seconds to wait for start-up and for shutdown [s].

    Yields
    ------
    str
        ``http://host:port``.
    """
    sock = _bind(host, port)
    server = _server(session)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, name="seakeep-onboard", daemon=True)
    thread.start()
    deadline = time.monotonic() + timeout
    while not server.started:
        if not thread.is_alive() or time.monotonic() > deadline:
            sock.close()
            raise RuntimeError("the onboard server did not start")
        time.sleep(0.01)
    try:
        yield f"http://{host}:{sock.getsockname()[1]}"
    finally:
        server.should_exit = True
        thread.join(timeout)
        sock.close()
        if thread.is_alive():
            raise RuntimeError(f"the onboard server did not stop within {timeout} s")
