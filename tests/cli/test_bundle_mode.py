"""A bundle directory gets the mode the umask gives, not mkdtemp's 0700."""
from __future__ import annotations

import os
import stat

import pytest

from rimmp_fm.cli.output import BundleWriter


@pytest.mark.parametrize("mask", [0o022, 0o077, 0o002])
def test_a_written_bundle_has_the_umask_mode(tmp_path, mask):
    old = os.umask(mask)
    try:
        out = tmp_path / "bundle"
        with BundleWriter(out) as w:
            (w.tmp / "manifest.json").write_text("{}")
            w.commit()
    finally:
        os.umask(old)
    assert stat.S_IMODE(out.stat().st_mode) == 0o777 & ~mask
