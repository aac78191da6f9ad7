"""The README's trusted-core tables are the import closure of the audit's verdicts:
every module rimmp_fm/check/ imports inside rimmp_fm (lazy imports included), each
with its current line count (what `wc -l` says), and the total."""
from __future__ import annotations

import re
from pathlib import Path

from test_check_imports import CORE, ROOT, _closure, _source


def _closure_files() -> dict[str, int]:
    out = {}
    for mod in _closure(sorted(CORE.glob("*.py"))):
        src = _source(mod)
        if src is not None:
            out[src.relative_to(ROOT).as_posix()] = src.read_bytes().count(b"\n")   # wc -l
    return out


def _section() -> str:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    start = readme.index("### Trusted core")
    return readme[start:readme.index("Bundle files are strict:", start)]


def test_the_readme_lists_the_cores_import_closure_with_its_line_counts():
    rows = {f: int(n) for f, n in re.findall(r"^\| `(rimmp_fm/[\w/.]+\.py)` \| (\d+) \|",
                                             _section(), re.M)}
    files = _closure_files()
    assert set(rows) == set(files), (
        f"README lists but the core does not import: {sorted(set(rows) - set(files))}; "
        f"the core imports but README does not list: {sorted(set(files) - set(rows))}")
    for name, lines in files.items():
        assert rows[name] == lines, f"{name}: README says {rows[name]}, wc -l {lines}"


def test_the_readme_gives_the_cores_total():
    files = _closure_files()
    core = sum(n for f, n in files.items() if f.startswith("rimmp_fm/check/"))
    m = re.search(r"In all: ([\d,]+) lines in (\d+) files \(([\d,]+) in `rimmp_fm/check/`, "
                  r"([\d,]+) imported", _section())
    assert m, "README's trusted-core section needs its 'In all: N lines in M files' line"
    total, n, in_core, rest = (int(x.replace(",", "")) for x in m.groups())
    assert (total, n, in_core, rest) == (sum(files.values()), len(files), core,
                                         sum(files.values()) - core)


def test_every_file_of_the_core_is_in_the_closure():
    files = _closure_files()
    assert all(p.relative_to(ROOT).as_posix() in files for p in CORE.glob("*.py"))
    assert Path(ROOT / "rimmp_fm/lang/load.py").relative_to(ROOT).as_posix() in files
