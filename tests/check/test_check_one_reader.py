"""One reader: every bundle file the audit reads goes through rimmp_fm/check/reader.py.

The committed bundles are audited with ``open``, ``json.load``/``json.loads`` and
``Path.read_text``/``read_bytes`` patched to fail when they touch the bundle (or the
reviewer's spec) from anywhere but the reader.  ``NOT_YET_ROUTED`` names the
modules that still read a bundle file on their own (each a known gap: once it is
routed through the reader, its entry goes)."""
from __future__ import annotations

import builtins
import io
import json
import sys
from pathlib import Path

import pytest

import rimmp_fm

ROOT = Path(__file__).resolve().parents[2]
CERTS = ROOT / "certificates"
READER = (ROOT / "rimmp_fm/check/reader.py").resolve()
# none today: the lemma certificates are read through the reader too (check/brakingaudit)
NOT_YET_ROUTED: set[str] = set()


def _caller() -> str:
    """The rimmp_fm file (repo-relative) that made the call being patched, if any."""
    f = sys._getframe(2)
    while f is not None:
        p = Path(f.f_code.co_filename)
        if p.is_relative_to(ROOT / "rimmp_fm"):
            return p.relative_to(ROOT).as_posix()
        f = f.f_back
    return ""


@pytest.fixture
def guarded(monkeypatch):
    """Patch the file and JSON readers; returns (the bundle roots guarded, the exempted
    modules that did read)."""
    roots: list[Path] = []
    used: set[str] = set()

    def inside(path) -> bool:
        try:
            p = Path(path).resolve()
        except (TypeError, ValueError, OSError):
            return False
        return any(p == r or p.is_relative_to(r) for r in roots)

    def allowed(what: str) -> bool:
        who = _caller()
        if (ROOT / who).resolve() == READER:
            return True
        if who in NOT_YET_ROUTED:
            used.add(who)
            return True
        raise AssertionError(f"{what} read outside check/reader.py by {who or '?'}")

    real_open, real_loads, real_load = builtins.open, json.loads, json.load
    real_text, real_bytes = Path.read_text, Path.read_bytes

    def open_(file, *a, **k):
        if inside(file):
            allowed(f"open({file})")
        return real_open(file, *a, **k)

    def loads(s, *a, **k):
        who = _caller()
        if who and (ROOT / who).resolve() != READER:
            allowed("json.loads")
        return real_loads(s, *a, **k)

    def load(fp, *a, **k):
        if _caller():
            allowed("json.load")
        return real_load(fp, *a, **k)

    def read_text(self, *a, **k):
        if inside(self):
            allowed(f"{self}.read_text()")
        return real_text(self, *a, **k)

    def read_bytes(self):
        if inside(self):
            allowed(f"{self}.read_bytes()")
        return real_bytes(self)
    monkeypatch.setattr(builtins, "open", open_)
    monkeypatch.setattr(io, "open", open_)
    monkeypatch.setattr(json, "loads", loads)
    monkeypatch.setattr(json, "load", load)
    monkeypatch.setattr(Path, "read_text", read_text)
    monkeypatch.setattr(Path, "read_bytes", read_bytes)
    return roots, used


def test_the_audit_reads_every_bundle_file_through_the_reader(guarded, tmp_path):
    roots, used = guarded
    import shutil
    mine = tmp_path / "zigzag.rimmp"
    shutil.copyfile(CERTS / "zigzag" / "spec.rimmp", mine)
    roots += [CERTS.resolve(), mine.resolve()]
    for name in ("relay", "tug", "warehouse", "zigzag"):
        res = rimmp_fm.audit(CERTS / name, use_solvers=False,
                             spec_file=mine if name == "zigzag" else None)
        assert res.ok, res.lines()
    # once a listed module reads through the reader, its entry is to be removed
    assert used <= NOT_YET_ROUTED


def test_the_guard_catches_a_read_outside_the_reader(guarded):
    roots, _ = guarded
    roots.append(CERTS.resolve())
    from rimmp_fm.certify.bundle import serialize
    with pytest.raises(AssertionError, match="outside check/reader.py"):
        serialize.read_json(CERTS / "relay" / "manifest.json")
