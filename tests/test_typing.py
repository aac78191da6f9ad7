"""The formula core type checks under ``mypy --strict`` (pyproject.toml [tool.mypy])."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
STRICT = ["rimmp_fm/logic"] + (["rimmp_fm/check"] if (ROOT / "rimmp_fm" / "check").is_dir() else [])


def test_the_strict_packages_pass_mypy_strict(request):
    pytest.importorskip("mypy", reason="mypy is in the test extras: pip install -e '.[test]'")
    cache = request.config.cache.mkdir("mypy")
    run = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(cache),
                          *STRICT], cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stdout + run.stderr
