"""The formula core, the spec language, the trusted core and the audit type check under
``mypy --strict`` (pyproject.toml [tool.mypy])."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# the formula core, the geometry, the exact-number helpers
STRICT = ["rimmp_fm/logic", "rimmp_fm/geometry", "rimmp_fm/status.py", "rimmp_fm/_exact.py",
          "rimmp_fm/errors.py", "rimmp_fm/_values.py",
          # the whole spec language: the model and its sessions, the loader (names, grounding
          # and its limits, geometry of the world, the supervisor margin) and the lark
          # parse-tree builders with their raw syntax
          "rimmp_fm/lang"]
if (ROOT / "rimmp_fm" / "check").is_dir():
    STRICT.append("rimmp_fm/check")
# the audit: its orchestration, its solver re-runs and its command
STRICT += ["rimmp_fm/certify/auditing/auditor.py", "rimmp_fm/certify/auditing/rerun.py", "rimmp_fm/cli/audit.py"]


def test_the_strict_packages_pass_mypy_strict(request):
    pytest.importorskip("mypy", reason="mypy is in the test extras: pip install -e '.[test]'")
    cache = request.config.cache.mkdir("mypy")
    run = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(cache),
                          *STRICT], cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stdout + run.stderr
