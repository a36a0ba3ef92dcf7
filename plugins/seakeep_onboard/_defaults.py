"""Defaults of the onboard server, importable without the ``onboard`` extra (the CLI parser needs them)."""

#: bind address: this machine only; the ship's LAN needs an explicit --host
DEFAULT_HOST = "127.0.0.1"
#: TCP port of the page and the JSON API
DEFAULT_PORT = 8750
