"""The README's table of the trusted core lists every file of rimmp_fm/check/
with its current line count (what `wc -l` says)."""
from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_readme_counts_the_lines_of_every_trusted_core_file():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    rows = dict(re.findall(r"^\| `(rimmp_fm/check/[\w.]+\.py)` \| (\d+) \|", readme, re.M))
    files = {p.relative_to(ROOT).as_posix(): p for p in (ROOT / "rimmp_fm/check").glob("*.py")}
    assert set(rows) == set(files), "README's trusted-core table and rimmp_fm/check/ differ"
    for name, path in files.items():
        lines = path.read_bytes().count(b"\n")          # wc -l
        assert int(rows[name]) == lines, f"{name}: README says {rows[name]}, wc -l {lines}"
