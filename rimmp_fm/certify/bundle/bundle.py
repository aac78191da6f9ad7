"""The certificate bundle on disk: its layout and its manifest.

::

    manifest.json          tool and solver versions, spec name, claims, sha256 of every file
    spec.rimmp             the spec text, byte for byte
    plans/NAME.json        one per ``problem``: the plan (with states) or the per-K answers
    strategy.json          the system's strategy (or counter_strategy.json), with the plan
                           of every computed move it uses
    refuted.json           unrealizable over computed moves: the pairs ITMP refuted
                           (source, target, K_max, each K's answer), re-run by the audit
    lemmas/SCOPE-ID.smt2   the braking-invariant lemmas (SCOPE: universal or a robot)
    lemmas/results.json    every lemma's answers from two solvers, the recorded proof steps
    README.txt             what is certified, what is only claimed, how to re-check
    timings.json           wall-clock times: NOT signed (bundles stay reproducible)

The manifest is the root of trust: ``files`` maps every other file (except
``timings.json``) to its sha256.  Reading is the trusted core's job
(:mod:`rimmp_fm.check.reader`, which also holds :data:`FORMAT_VERSION`);
this module writes.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from ...check.reader import FORMAT, FORMAT_VERSION, MANIFEST, UNSIGNED
from ...errors import RimmpError
from .serialize import sha256, write_json
SPEC_FILE = "spec.rimmp"
README = "README.txt"
RESULTS = "lemmas/results.json"


def prepare(out: Path) -> Path:
    """An empty bundle directory: a previous bundle there is replaced; any other
    non-empty directory is refused (never delete what we did not write)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise RimmpError(f"{out} exists and is not a directory")
    if out.is_dir() and any(out.iterdir()):
        if not (out / MANIFEST).is_file():
            raise RimmpError(f"{out} is not empty and holds no certificate bundle "
                             f"({MANIFEST}): refusing to overwrite it")
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    return out


def bundle_files(out: Path) -> list[str]:
    """Every file of the bundle (relative, '/'-separated, sorted), manifest and
    unsigned files excluded."""
    out = Path(out)
    names = [p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()]
    return sorted(n for n in names if n != MANIFEST and n not in UNSIGNED)


def write_manifest(out: Path, head: dict, digests: dict[str, str] | None = None) -> dict:
    """Hash every file and write ``manifest.json`` (``head`` first, then ``files``);
    ``digests``: every file's sha256 when the caller has just hashed them."""
    files = digests if digests is not None else {
        name: sha256(Path(out) / name) for name in bundle_files(out)}
    manifest = {"format": FORMAT, "format_version": FORMAT_VERSION, **head,
                "unsigned": list(UNSIGNED), "files": dict(sorted(files.items()))}
    write_json(Path(out) / MANIFEST, manifest)
    return manifest


def rehash(out: Path) -> dict:
    """Re-hash the files of an existing bundle into its manifest (for tests that
    tamper with content and want only the semantic checks to catch it)."""
    from .serialize import read_json
    manifest = read_json(Path(out) / MANIFEST)
    head = {k: v for k, v in manifest.items()
            if k not in ("format", "format_version", "unsigned", "files")}
    return write_manifest(out, head)


__all__ = ["FORMAT", "FORMAT_VERSION", "MANIFEST", "UNSIGNED", "SPEC_FILE", "README", "RESULTS",
           "prepare", "bundle_files", "write_manifest", "rehash"]
