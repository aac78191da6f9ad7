"""Shared by the certify tests: the committed bundles and ways to tamper with copies."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"
CERTS = ROOT / "certificates"
BUNDLES = sorted(p.name for p in CERTS.iterdir() if (p / "manifest.json").is_file())
#: the warehouse mission over computed moves with a short horizon: unrealizable, refuted
#: pairs recorded (each with its unsat certificates)
WAREHOUSE_H2 = (SPECS / "warehouse.rimmp").read_text().replace("horizon 12", "horizon 2")


def warehouse_h2(built_bundle, tmp_path: Path):
    """The honest WAREHOUSE_H2 bundle (a private copy under ``tmp_path``), built once per
    session by tests/conftest.py's ``built_bundle``: every test asks it with these
    arguments, so no test builds it again."""
    return built_bundle(WAREHOUSE_H2, tmp_path, jobs=1, lemma_timeout=300.0)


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


def failed_on(res, file, claim=None):
    """The failures of audit ``res`` on ``file`` (and ``claim``, if given)."""
    return [f for f in res.failures if f.file == file and (claim is None or f.claim == claim)]


def rewrite_readme(b: Path) -> None:
    """What a careful forger does after editing claims: regenerate README.txt."""
    from rimmp_fm.certify.bundle.readme import readme_text
    m = json.loads((b / "manifest.json").read_text())
    head = {k: v for k, v in m.items() if k not in ("format", "format_version", "unsigned",
                                                     "files")}
    results = json.loads((b / "lemmas/results.json").read_text())
    (b / "README.txt").write_text(readme_text(head, results))


def strip_unsat(b: Path) -> None:
    """A copy of bundle ``b`` as it was before unsat certificates: no ``unsat/``
    files, claims without them (README regenerated, manifest re-hashed)."""
    from rimmp_fm.certify.bundle.bundle import rehash
    from rimmp_fm.check.claims import claim_from_json
    import dataclasses
    shutil.rmtree(b / "unsat", ignore_errors=True)

    def drop(m):
        m["claims"] = [dataclasses.replace(claim_from_json(c), unsat_certificates=()).to_json()
                       if c.get("unsat_certificates") else c for c in m["claims"]]
    edit_json(b / "manifest.json", drop)
    rewrite_readme(b)
    rehash(b)
