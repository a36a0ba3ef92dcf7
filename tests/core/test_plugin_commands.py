"""Plugin commands: ``seakeep <name>`` subcommands supplied through the ``seakeep_commands`` hook.

The onboard page's command is registered exactly as a third party's would be (an entry point); a registered
command is parsed and run with a progress reporter; a name the core already uses is refused; a built-in
command does not load the plugins.
"""

from __future__ import annotations

import pytest

import seakeep_core as sk
from seakeep_core import Command, cli
from seakeep_core.registry import Registry, default_registry, set_default_registry


class Echo(Command):
    name = "echo"
    description = "print the word given"

    @classmethod
    def add_arguments(cls, parser):
        parser.add_argument("word")
        parser.add_argument("--quiet", action="store_true")

    @classmethod
    def run(cls, args, progress):
        if args.word == "bad":
            raise sk.InputError("echo: 'bad' is not a word")
        print(f"echo {args.word}")
        return 0


class Clash(Echo):
    name = "run"


def _registry_with(command):
    class Plugin:
        @staticmethod
        @sk.hookimpl
        def seakeep_commands():
            return [command]

    return Registry(autoload=False, plugins=[Plugin()])


@pytest.fixture
def registry():
    def use(command):
        old = set_default_registry(_registry_with(command))
        used.append(old)

    used = []
    yield use
    set_default_registry(used[0] if used else None)


def test_onboard_is_a_plugin_command():
    entries = {e.name: e for e in default_registry().list("command")}
    assert "onboard" in entries and entries["onboard"].distribution == "seakeep"


def test_a_registered_command_runs(registry, capsys):
    registry(Echo)
    assert cli.main(["echo", "hello", "--quiet"]) == 0
    assert "echo hello" in capsys.readouterr().out
    assert cli.main(["echo", "bad", "--quiet"]) == 2
    assert "'bad' is not a word" in capsys.readouterr().err


def test_a_command_named_like_a_built_in_is_refused(registry, capsys):
    registry(Clash)
    assert cli.main(["--help"]) == 2
    assert "which seakeep already has" in capsys.readouterr().err


def test_built_in_commands_do_not_load_plugins(registry, monkeypatch):
    def boom(*a, **k):
        raise AssertionError("plugins loaded")

    registry(Echo)
    monkeypatch.setattr(Registry, "list", boom)
    assert cli._plugin_commands(["validate", "x.toml"]) == {}
