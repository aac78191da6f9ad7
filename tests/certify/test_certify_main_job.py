"""The main job's own work around the plans and the mission: the lemma work beside
the mission (its failure is the run's), no audit imported to write a bundle."""
from __future__ import annotations

import subprocess
import sys

import pytest

import rimmp_fm
from rimmp_fm.certify.bundle import build

from bundle_cases import SPECS


def test_writing_a_bundle_imports_no_audit():
    code = ("import sys; from rimmp_fm.certify import certify; "
            "print(sorted(m for m in sys.modules if m.startswith('rimmp_fm.certify.auditing')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"


def test_a_failure_of_the_lemma_work_beside_the_mission_is_the_runs(tmp_path, monkeypatch):
    def broken(*args):
        raise RuntimeError("the core's lemma check broke")
    monkeypatch.setattr(build, "check_certificates", broken)
    with pytest.raises(RuntimeError, match="lemma check broke"):
        rimmp_fm.certify(SPECS / "relay.rimmp", tmp_path / "relay", jobs=1)
    assert not (tmp_path / "relay" / "manifest.json").exists()


def test_the_lemma_files_are_the_texts_the_core_checked(tmp_path):
    from rimmp_fm.certify.braking.obligations import lemma_set, lemma_texts
    res = rimmp_fm.certify(SPECS / "relay.rimmp", tmp_path / "relay", jobs=1)
    texts = lemma_texts(lemma_set(rimmp_fm.load_spec(res.path / "spec.rimmp"))[0])
    for rel, text in texts.items():
        assert (res.path / rel).read_text(encoding="utf-8") == text, rel
        assert rel in res.manifest["files"]
    assert all(c["certified"] for c in res.claims if c["kind"] == "lemmas")
