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


def _pid_and(x):
    import os
    return os.getpid(), x


def test_the_lemma_work_runs_in_a_child_process_and_hands_back_its_value():
    import os
    if not hasattr(os, "fork"):
        pytest.skip("this platform does not fork: the lemma work runs in a thread")
    pid, value = build._Beside(_pid_and, {"a": [1, 2]}).result()
    assert pid != os.getpid() and value == {"a": [1, 2]}


def _die(x):
    import os
    os._exit(7)


def test_a_lemma_child_that_dies_is_not_trusted_the_work_is_done_again_here(monkeypatch):
    import os
    if not hasattr(os, "fork"):
        pytest.skip("this platform does not fork: the lemma work runs in a thread")
    beside = build._Beside(_die, 1)
    # the child died without a value: the parent does the work itself (here: its own
    # value), never takes a missing answer for one
    beside._fn = _pid_and
    assert beside.result() == (os.getpid(), 1)
