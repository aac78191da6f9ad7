"""Shared by the certify tests: the committed bundles and ways to tamper with copies."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
CERTS = ROOT / "certificates"
BUNDLES = sorted(p.name for p in CERTS.iterdir() if (p / "manifest.json").is_file())


def copy_bundle(name: str, tmp_path: Path) -> Path:
    dst = tmp_path / name
    shutil.copytree(CERTS / name, dst)
    return dst


def edit_json(path: Path, edit) -> None:
    """Load, ``edit(data)`` in place, write back (the manifest is NOT re-hashed)."""
    data = json.loads(path.read_text())
    edit(data)
    path.write_text(json.dumps(data, indent=1) + "\n")


def reasons(res, file: str | None = None) -> list[str]:
    return [f.reason for f in res.failures if file is None or f.file == file]
