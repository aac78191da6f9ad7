"""One rule for every output path, checked before any work: the directory must exist
(the default out/SPEC_NAME alone creates its out/), and a refusal, --kyx included,
writes nothing: no bundle, no archive."""
from __future__ import annotations

import os
from pathlib import Path

from rimmp_fm.cli.main import main

SPECS = Path(__file__).resolve().parents[2] / "specs"


def test_out_with_a_missing_parent_is_refused_before_any_work(tmp_path, capsys):
    out = tmp_path / "missing" / "b"
    assert main([str(SPECS / "relay.rimmp"), "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert f"the directory {out.parent} does not exist" in err
    assert not out.parent.exists()


def test_out_is_checked_before_the_spec_is_read(tmp_path, capsys):
    bad = tmp_path / "bad.rimmp"
    bad.write_text("spec broken\nworkspace box(0, 0, 1)\n")
    assert main([str(bad), "--out", str(tmp_path / "no" / "b")]) == 2
    assert "does not exist" in capsys.readouterr().err      # not the spec error


def test_a_kyx_refusal_writes_no_bundle(tmp_path, capsys):
    out, kyx = tmp_path / "b", tmp_path / "r.kyx"
    assert main([str(SPECS / "relay.rimmp"), "--out", str(out), "--kyx", str(kyx),
                 "--quiet"]) == 2
    assert "--kyx: no controllable robot" in capsys.readouterr().err
    assert not out.exists() and not kyx.exists()
    assert sorted(os.listdir(tmp_path)) == []


def test_the_default_out_dir_creates_its_out_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main([str(SPECS / "relay.rimmp"), "--quiet", "--jobs", "1"]) == 0
    assert (tmp_path / "out" / "relay" / "manifest.json").is_file()
