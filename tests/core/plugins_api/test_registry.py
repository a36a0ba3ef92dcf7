"""The plugin registry: discovery through entry points, duplicates, broken plugins, switches."""

from __future__ import annotations

import importlib.metadata as md
import sys
import types
from typing import ClassVar

import pytest

import seakeep_core as sk
from seakeep_core.registry import Registry


class _Flat(sk.Spectrum):
    name: ClassVar[str] = "flat-test"
    description: ClassVar[str] = "a flat spectrum for tests"

    def _density(self, omega):
        return omega * 0 + 1.0


def _module(name: str, **hooks) -> types.ModuleType:
    mod = types.ModuleType(name)
    for hook, value in hooks.items():
        def impl(value=value):
            return value
        impl.__name__ = hook
        setattr(mod, hook, sk.hookimpl(impl))
    sys.modules[name] = mod
    return mod


def _ep(name: str, module: str) -> md.EntryPoint:
    return md.EntryPoint(name=name, value=module, group="seakeep")


def test_entry_point_plugin_is_discovered():
    _module("fake_plugin_a", seakeep_spectra=[_Flat])
    reg = Registry(autoload=True, entry_points=[_ep("fake_a", "fake_plugin_a")])
    assert reg.get("spectrum", "flat-test") is _Flat
    entry = reg.list("spectrum")[0]
    assert (entry.kind, entry.name, entry.plugin) == ("spectrum", "flat-test", "fake_a")


def test_duplicate_names_raise_naming_both_sources():
    _module("fake_plugin_b", seakeep_spectra=[_Flat])
    _module("fake_plugin_c", seakeep_spectra=[_Flat])
    reg = Registry(autoload=True, entry_points=[_ep("fake_b", "fake_plugin_b"), _ep("fake_c", "fake_plugin_c")])
    with pytest.raises(sk.PluginError, match=r"named 'flat-test'.*fake_b.*fake_c"):
        reg.list()


def test_broken_plugin_warns_and_others_keep_working():
    _module("fake_plugin_d", seakeep_spectra=[_Flat])
    eps = [_ep("broken", "no_such_module_for_seakeep_tests"), _ep("fake_d", "fake_plugin_d")]
    with pytest.warns(sk.errors.PluginWarning, match="'broken'.*ModuleNotFoundError"):
        reg = Registry(autoload=True, entry_points=eps)
    assert reg.get("spectrum", "flat-test") is _Flat


def test_misspelt_hook_is_a_plugin_error():
    mod = _module("fake_plugin_e")
    mod.seakeep_spectrumz = sk.hookimpl(lambda: [])
    with pytest.raises(sk.PluginError, match="hook contract"):
        Registry(autoload=False, plugins=[mod])


def test_autoload_can_be_disabled_by_environment(monkeypatch):
    monkeypatch.setenv("SEAKEEP_DISABLE_PLUGIN_AUTOLOAD", "1")
    assert Registry().list() == []


def test_plugins_can_be_blocked_by_name(monkeypatch):
    _module("fake_plugin_f", seakeep_spectra=[_Flat])
    monkeypatch.setenv("SEAKEEP_DISABLED_PLUGINS", "fake_f")
    assert Registry(autoload=True, entry_points=[_ep("fake_f", "fake_plugin_f")]).list() == []


def test_unknown_component_suggests_the_closest_name():
    reg = Registry(autoload=False, plugins=[_module("fake_plugin_g", seakeep_spectra=[_Flat])])
    with pytest.raises(sk.PluginError, match="did you mean 'flat-test'"):
        reg.get("spectrum", "flat-tset")


def test_bad_component_name_is_rejected():
    class Bad(sk.Spectrum):
        name: ClassVar[str] = "Bad Name"

    reg = Registry(autoload=False, plugins=[_module("fake_plugin_h", seakeep_spectra=[Bad])])
    with pytest.raises(sk.PluginError, match="has name 'Bad Name'"):
        reg.list()


def test_import_builds_no_plugin_manager():
    """`import seakeep_core` is cheap: the default registry is built on first use only."""
    import seakeep_core.registry as registry

    old = registry.set_default_registry(None)
    try:
        assert registry._default is None
        sk.plugins.list("damping")
        assert registry._default is not None
    finally:
        registry.set_default_registry(old)


def test_every_builtin_plugin_is_listed_with_its_distribution():
    """Each entry point of the seakeep distribution loads and contributes components (no broken built-ins)."""
    eps = [ep for ep in md.entry_points(group="seakeep") if ep.dist is not None and ep.dist.name == "seakeep"]
    assert len(eps) >= 10
    reg = Registry(autoload=True, entry_points=eps)
    by_plugin = {e.plugin for e in reg.list()}
    assert {ep.name for ep in eps} <= by_plugin
    assert {e.distribution for e in reg.list()} == {"seakeep"}


def test_criteria_packs_are_registered_built_never_parsed_by_the_registry(tmp_path):
    """The registry does not depend on seakeep_core.criteria: a hook returning a pack path gets a PluginError
    naming load_pack; a built pack registers under its name."""
    path = tmp_path / "p.toml"
    path.write_text('schema_version = 1\nname = "reg-test"\nversion = "1"\ndescription = "d"\nsource = "s"\n'
                    'vessel_types = ["any"]\n[[criterion]]\nid = "r"\nkind = "rms"\nresponse = "roll"\nunits = "deg"\n'
                    "allowable = 4.0\n", encoding="utf-8")
    with pytest.raises(sk.PluginError, match=r"criteria_pack hook; expected a seakeep_core.CriteriaPack.*load_pack"):
        Registry(autoload=False, plugins=[_module("fake_plugin_path_pack", seakeep_criteria_packs=[path])]).list()
    pack = sk.load_pack(path)
    reg = Registry(autoload=False, plugins=[_module("fake_plugin_built_pack", seakeep_criteria_packs=[pack])])
    assert reg.get("criteria_pack", "reg-test") is pack
