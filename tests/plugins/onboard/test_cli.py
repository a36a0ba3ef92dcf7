

def test_the_seakeep_parser_needs_no_onboard_extra(monkeypatch):
    """`pip install .` has no starlette/uvicorn: building the CLI parser (every `seakeep` command) must not
    import them (CI failed once on exactly this)."""
    import sys

    for name in [m for m in sys.modules if m.startswith(("seakeep_onboard._server", "seakeep_onboard._app"))]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "uvicorn", None)  # import uvicorn → ImportError
    monkeypatch.setitem(sys.modules, "starlette", None)
    from seakeep_core.cli import _parser

    args = _parser().parse_args(["onboard", "analysis.toml"])
    assert args.port == 8750 and args.host == "127.0.0.1"
