"""The ``seakeep`` command line: a thin layer over the Python API.

Exit codes: 0 success, 2 user error (one clear paragraph, no traceback), 1 internal error.
"""

from __future__ import annotations

import argparse
import re
import sys
import traceback
import warnings
from pathlib import Path

from . import __version__
from ._progress import ProgressReporter
from .errors import InputError, SeakeepError

BUILT_IN = ("run", "validate", "voyage", "route", "tune", "plugins", "hydro")


def _parser(plugin_commands: dict | None = None) -> argparse.ArgumentParser:
    """The argument parser; ``plugin_commands`` (name → Command class) adds the plugins' subcommands."""
    p = argparse.ArgumentParser(prog="seakeep", description="Ship seakeeping analysis: from a hydrodynamic "
                                "database to motions, statistics, criteria and operability.")
    p.add_argument("--version", action="version", version=f"seakeep {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    _file_command_parser(sub, "run", "analysis", "run an analysis file and write tables and figures")
    val = sub.add_parser("validate", help="check an analysis file without computing anything")
    val.add_argument("analysis", type=Path)
    _file_command_parser(sub, "voyage", "voyage", "simulate a voyage over a hindcast: success rate and design values")
    _file_command_parser(sub, "tune", "tune", "tune model parameters to measurements: estimate, identify or sweep")
    _file_command_parser(sub, "route", "route", "optimise a route through a forecast under every motion criterion")
    sub.add_parser("plugins", help="list the installed plugin components")
    hydro = sub.add_parser("hydro", help="hydrodynamic databases")
    hsub = hydro.add_subparsers(dest="hydro_command", metavar="HYDRO_COMMAND")
    comp = hsub.add_parser("compute", help="compute a database with Capytaine from a hull file (capytaine extra)")
    comp.add_argument("hull", type=Path, help="hull TOML file")
    comp.add_argument("--out", type=Path, default=None, help="output netCDF file (default from the hull file)")
    comp.add_argument("--overwrite", action="store_true",
                      help="replace the output file even if seakeep did not write it")
    comp.add_argument("--quiet", action="store_true", help="no progress report")
    comp.add_argument("--jobs", type=int, default=None, metavar="N",
                      help="parallel Capytaine processes (default: all available cores)")
    info = hsub.add_parser("info", help="summarise a hydro database file")
    info.add_argument("path", type=Path)
    info.add_argument("--engine", default=None)
    for name, command in (plugin_commands or {}).items():
        command.add_arguments(sub.add_parser(name, help=command.description))
    return p


def _file_command_parser(sub, name: str, file: str, help: str) -> None:
    """A subcommand reading one ``<file>`` TOML and writing ``<file name>-results/`` beside it (or ``--out``)."""
    p = sub.add_parser(name, help=help)
    p.add_argument(file, type=Path, help=f"{file} TOML file")
    p.add_argument("--out", type=Path, default=None,
                   help=f"output folder (default: <{file} name>-results beside the {file} file)")
    p.add_argument("--overwrite", action="store_true",
                   help="replace the output folder even if it holds files seakeep did not write")
    p.add_argument("--quiet", action="store_true", help="no progress report")


def _plugin_commands(argv: list[str]) -> dict:
    """The plugins' commands (name → class), loaded only when ``argv`` names no built-in command.

    A plugin command named like a built-in one is an error naming its plugin.
    """
    first = next((a for a in argv if not a.startswith("-")), None)
    if first in BUILT_IN:
        return {}
    from .errors import PluginError
    from .registry import default_registry

    commands = {}
    for entry in default_registry().list("command"):
        if entry.name in BUILT_IN:
            raise PluginError(f"plugin {entry.source} adds a command {entry.name!r}, which seakeep already has")
        commands[entry.name] = entry.obj
    return commands


def _cmd_run(args) -> int:
    from .analysis import load_analysis, run_analysis

    return _file_command(args, args.analysis, load_analysis, lambda a, out, **kw: run_analysis(a, out, **kw).files)


def _file_command(args, path, load, run) -> int:
    """A command that reads one TOML file and writes an output folder: ``run(load(path), out, …)``.

    The output folder is checked before anything is loaded (a user's folder is never replaced, nothing is half
    written).
    """
    from ._outdir import check_output_directory, default_output_dir

    out = args.out or default_output_dir(path)
    check_output_directory(out, overwrite=args.overwrite)  # refuse before loading anything
    loaded = load(path)
    with ProgressReporter(enabled=not args.quiet) as bar:
        try:
            files = run(loaded, out, progress=bar, overwrite=args.overwrite)
        except SeakeepError as error:  # a value found wrong while running: name the file it came from
            if path.name not in str(error):
                error.args = (f"{path}: {error}",)
            raise
    return _wrote(out, files)


def _cmd_voyage(args) -> int:
    from .voyage._file import load_voyage
    from .voyage._run import run_voyage

    return _file_command(args, args.voyage, load_voyage, run_voyage)


def _cmd_tune(args) -> int:
    from .tuning._file import load_tune
    from .tuning._run import run_tune

    return _file_command(args, args.tune, load_tune, run_tune)


def _cmd_route(args) -> int:
    from .routing._file import load_route
    from .routing._run import run_route

    return _file_command(args, args.route, load_route, run_route)


def _wrote(out, files) -> int:
    """Report the files a command wrote into ``out``; exit code 0."""
    print(f"seakeep: wrote {len(files)} files to {out}")
    for name in files:
        print(f"  {name}")
    return 0


def _cmd_validate(args) -> int:
    from .analysis import load_analysis

    a = load_analysis(args.analysis)
    print(f"{args.analysis}: valid ({len(a.responses)} responses, {len(a.sea_states)} sea states, "
          f"{len(a.damping)} damping models, {a.speeds.size} speeds)")
    return 0


def _cmd_plugins(args) -> int:
    from .registry import default_registry

    entries = default_registry().list()
    rows = [("KIND", "NAME", "DISTRIBUTION", "VERSION", "DESCRIPTION")]
    rows += [(e.kind, e.name, e.distribution, e.version, e.description) for e in entries]
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r[:4], widths, strict=True)) + "  " + r[4])
    return 0


def _cmd_hydro(args) -> int:
    from .registry import default_registry

    if args.hydro_command == "compute":
        engine = default_registry().get("hydrodb_engine", "capytaine")
        if args.jobs is not None and args.jobs < 1:
            raise InputError(f"--jobs {args.jobs}: expected a number of processes >= 1")
        with ProgressReporter(enabled=not args.quiet) as bar:
            path = engine.compute(args.hull, args.out, n_jobs=args.jobs,
                                  progress=lambda done, total: bar("BEM problems", done, total),
                                  overwrite=args.overwrite)
        print(f"seakeep: wrote {path}")
        return 0
    if args.hydro_command == "info":
        from .hydrodb import open_hydrodb
        from .hydrodb._info import describe_hydrodb

        print("\n".join(describe_hydrodb(open_hydrodb(args.path, args.engine))))
        return 0
    print("seakeep hydro: choose a command: compute, info", file=sys.stderr)
    return 2


def _plugin_runner(command):
    """Run a plugin command with a progress reporter (quiet when the command has ``--quiet`` and it is set)."""
    def run(args) -> int:
        with ProgressReporter(enabled=not getattr(args, "quiet", False)) as bar:
            return command.run(args, bar)

    return run


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _report_warnings(caught: list) -> None:
    """Print the warnings of a run once each, grouped after everything else (never inside the progress bar).

    Warnings that differ only in their numbers (the same resonance warning at many headings, one per solve of a
    sweep) are one entry: the first of them, with how many such warnings there were.
    """
    groups: dict[str, list[str]] = {}
    for w in caught:
        text = str(w.message)
        groups.setdefault(_NUMBER.sub("#", text), []).append(text)
    if not groups:
        return
    print(f"seakeep: {len(groups)} warning{'s' if len(groups) > 1 else ''}:", file=sys.stderr)
    for texts in groups.values():
        distinct = len(set(texts))
        if distinct > 1:
            suffix = f" (and {distinct - 1} more like it with other values; {len(texts)} in all)"
        else:
            suffix = f" (x{len(texts)})" if len(texts) > 1 else ""
        print(f"  - {texts[0]}{suffix}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``seakeep`` console script; returns the exit code.

    Warnings raised while a command runs are collected and printed once each at the end.
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        plugin_commands = _plugin_commands(argv)
    except SeakeepError as exc:
        print(f"seakeep: error: {exc}", file=sys.stderr)
        return 2
    parser = _parser(plugin_commands)
    args = parser.parse_args(argv)
    commands = {"run": _cmd_run, "validate": _cmd_validate, "plugins": _cmd_plugins, "hydro": _cmd_hydro,
                "voyage": _cmd_voyage, "route": _cmd_route, "tune": _cmd_tune}
    for name, command in plugin_commands.items():
        commands[name] = _plugin_runner(command)
    if args.command is None:
        parser.print_help()
        return 2
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            return commands[args.command](args)
        except SeakeepError as exc:
            _report_warnings(caught)
            caught.clear()
            print(f"seakeep: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print("seakeep: interrupted", file=sys.stderr)
            return 1
        except Exception:
            print("seakeep: internal error (please report it with the traceback below)", file=sys.stderr)
            traceback.print_exc()
            return 1
        finally:
            _report_warnings(caught)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
