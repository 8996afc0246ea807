"""Compiled templates kept between runs (mechrecon.templating._CompiledTemplates): a run after the
first loads them instead of compiling, renders the same text, and a cache folder that is broken or
cannot be written costs only the compiling."""

import stat
from types import SimpleNamespace

import jinja2
import pytest

from conftest import MECHANISMS
from mechrecon import templating
from mechrecon.interpret.real_splitting import absolute_script
from mechrecon.model.mechanism import load_mechanism
from mechrecon.pipeline.analysis import computation_system
from mechrecon.views.equations import to_singular


def _fresh_environment():
    """The environment as a new process builds it (the module keeps one per folder)."""
    templating.environment.cache_clear()
    return templating.environment("singular")


def _scripts() -> str:
    """Scripts rendered from templates with includes, through the module's environment."""
    system = computation_system(load_mechanism(MECHANISMS / "fourbar-grashof.yaml"))
    modes = [SimpleNamespace(generators=list(system.equations))]
    return absolute_script(system, modes) + to_singular(system)


@pytest.fixture
def cache_home(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    yield tmp_path
    templating.environment.cache_clear()


def _compiles(monkeypatch) -> list:
    calls = []
    original = jinja2.Environment._compile

    def spy(self, source, filename):
        calls.append(filename)
        return original(self, source, filename)

    monkeypatch.setattr(jinja2.Environment, "_compile", spy)
    return calls


def test_a_second_run_loads_the_compiled_templates_and_renders_the_same(cache_home, monkeypatch):
    calls = _compiles(monkeypatch)
    _fresh_environment()
    _scripts()
    assert calls, "the first run compiles"
    folder = cache_home / "mechrecon" / "templates"
    assert any(folder.iterdir())
    assert stat.S_IMODE(folder.stat().st_mode) == 0o700  # code this tool loads: the owner's alone
    calls.clear()
    _fresh_environment()
    loaded = _scripts()
    assert calls == []
    monkeypatch.setattr(templating, "_compiled_templates", lambda: None)
    _fresh_environment()
    assert loaded == _scripts()
    assert calls, "without the cache every template is compiled"


def test_a_changed_template_is_compiled_again(cache_home, monkeypatch, tmp_path):
    templates = tmp_path / "templates" / "singular"
    templates.mkdir(parents=True)
    (templates / "t.j2").write_text("one {{ x }}\n")
    monkeypatch.setattr(templating, "templates_dir", lambda: tmp_path / "templates")
    assert _fresh_environment().get_template("t.j2").render(x=1) == "one 1\n"
    (templates / "t.j2").write_text("two {{ x }}\n")
    assert _fresh_environment().get_template("t.j2").render(x=1) == "two 1\n"


def test_broken_entries_are_compiled_afresh(cache_home, monkeypatch):
    _fresh_environment()
    expected = _scripts()
    folder = cache_home / "mechrecon" / "templates"
    for entry in folder.iterdir():
        entry.write_bytes(entry.read_bytes()[:40])  # cut short, as by a full disk
    calls = _compiles(monkeypatch)
    _fresh_environment()
    assert _scripts() == expected
    assert calls


def test_a_cache_that_cannot_be_written_costs_only_the_compiling(tmp_path, monkeypatch):
    _fresh_environment()
    expected = _scripts()
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    try:
        _fresh_environment()
        assert _scripts() == expected
    finally:
        templating.environment.cache_clear()
