"""Lark's built parser is cached in the user's own cache directory, keyed by the grammar,
and only where that is safe; cached or not, every error reads the same."""
from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

from rimmp_fm.lang import grammar_cache

ROOT = Path(__file__).resolve().parents[2]

#: every malformed spec of the shared table, loaded in a fresh interpreter: the messages
PROBE = """
import json, sys
sys.path.insert(0, "tests/lang")
from lang_cases import BAD
from rimmp_fm import SpecError, load_spec
out = {}
for case in BAD:
    try:
        load_spec(case.text)
    except SpecError as e:
        out[case.name] = [str(e), e.context()]
    else:
        out[case.name] = None
json.dump(out, sys.stdout)
"""


def _messages(cache_home: Path) -> dict:
    env = dict(os.environ, XDG_CACHE_HOME=str(cache_home))
    run = subprocess.run([sys.executable, "-c", PROBE], cwd=ROOT, env=env, capture_output=True,
                         text=True, check=True, timeout=600)
    return json.loads(run.stdout)


def _files(cache_home: Path) -> list[Path]:
    d = cache_home / "rimmp-fm"
    return sorted(d.glob("*.lark-cache")) if d.is_dir() else []


def test_errors_read_the_same_built_loaded_from_the_cache_and_without_one(tmp_path):
    fresh = tmp_path / "cache"
    built = _messages(fresh)                  # no file yet: built, then written
    (written,) = _files(fresh)
    before = written.stat().st_mtime_ns
    loaded = _messages(fresh)                 # loaded from the file, not rewritten
    assert written.stat().st_mtime_ns == before
    unsafe = tmp_path / "shared"
    (unsafe / "rimmp-fm").mkdir(parents=True)
    os.chmod(unsafe / "rimmp-fm", 0o777)
    uncached = _messages(unsafe)              # a directory others can write: no cache
    assert _files(unsafe) == []
    assert built == loaded == uncached
    assert all(v is not None for v in built.values())


def test_the_cache_directory_is_the_users_own_and_private(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    d = grammar_cache.cache_dir()
    assert d == tmp_path / "rimmp-fm"
    assert stat.S_IMODE(d.stat().st_mode) & 0o077 == 0


def test_a_directory_others_can_write_to_is_not_used(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    (tmp_path / "rimmp-fm").mkdir()
    for mode in (0o770, 0o707, 0o777):
        os.chmod(tmp_path / "rimmp-fm", mode)
        assert grammar_cache.cache_dir() is None
        assert grammar_cache.cache_file(b"start: 'a'", "1.0") is None


def test_no_cache_where_the_directory_cannot_be_made(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a directory")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    assert grammar_cache.cache_dir() is None
    env = dict(os.environ, XDG_CACHE_HOME=str(blocker))
    run = subprocess.run([sys.executable, "-m", "rimmp_fm.cli.entry", "parse",
                          "specs/zigzag.rimmp"], cwd=ROOT, env=env, capture_output=True,
                         text=True, timeout=600)
    assert run.returncode == 0 and "spec zigzag" in run.stdout, run.stderr


def test_a_relative_cache_home_is_ignored_for_the_home_directory(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/dir")
    monkeypatch.setenv("HOME", str(tmp_path))
    assert grammar_cache.cache_dir() == tmp_path / ".cache" / "rimmp-fm"


def test_another_grammar_or_lark_or_python_gets_another_file(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    a = grammar_cache.cache_file(b"start: 'a'", "1.3.1")
    assert a is not None and Path(a).parent == tmp_path / "rimmp-fm"
    assert a == grammar_cache.cache_file(b"start: 'a'", "1.3.1")
    assert a != grammar_cache.cache_file(b"start: 'b'", "1.3.1")
    assert a != grammar_cache.cache_file(b"start: 'a'", "1.3.2")
    monkeypatch.setattr(sys, "version_info", (3, 99, 0))
    assert a != grammar_cache.cache_file(b"start: 'a'", "1.3.1")
