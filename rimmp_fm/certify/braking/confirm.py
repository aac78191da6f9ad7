"""Two-solver confirmation of the braking lemmas: once at release, or now on request.

The lemmas are *certified* by the trusted core (:mod:`rimmp_fm.check.brakingaudit`);
a solver run is a second, independent confirmation.  The universal lemmas are
the same text in every bundle, so their confirmation is a fact of the release:
``data/lemma_confirmation.json`` records, per universal lemma file, the sha256
of its SMT-LIB2 text and each solver's answers, with the solvers' versions.
Produce it (after changing a lemma) with::

    python -m rimmp_fm.certify.braking.confirm

A bundle's universal rows then say "confirmed by z3 and cvc5 at release" when
the text's hash matches the record (a changed lemma is "not confirmed" until
the record is made again).  A robot's lemmas are its substituted certificates;
``rimmp-check SPEC --confirm-lemmas`` runs the two solvers on every lemma of
the bundle now, in parallel with the mission work (:func:`start`).
"""
from __future__ import annotations

import hashlib
import json
import tempfile
import threading
from functools import lru_cache
from pathlib import Path
from typing import Any, Sequence

from ..._version import __version__
from .discharge import SOLVERS, SolverRun, discharge, verdict

DATA = Path(__file__).with_name("data") / "lemma_confirmation.json"
EXPECT = ["sat", "unsat"]
NOW, AT_RELEASE, NOT_CONFIRMED = "now", "at release", "not confirmed"


def text_sha256(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@lru_cache(maxsize=1)
def release_record() -> dict[str, Any]:
    """The recorded confirmation ({} when the package has none), read like a bundle file
    by the strict reader (the audit compares a bundle's rows with it)."""
    from ...check.reader import read_json
    if not DATA.is_file():
        return {}
    data: dict[str, Any] = read_json(DATA.parent, DATA.name)
    return data


def at_release(rel: str, text: str) -> dict[str, list[str]] | None:
    """The answers recorded at release for the universal lemma ``rel`` with this text."""
    row = (release_record().get("lemmas") or {}).get(Path(rel).name)
    if not row or row.get("sha256") != text_sha256(text):
        return None
    answers: dict[str, list[str]] = row["answers"]
    return answers


def release_versions() -> dict[str, str]:
    versions: dict[str, str] = release_record().get("solvers") or {}
    return versions


class Confirmation:
    """A two-solver run of lemma files in a background thread (the solvers are child
    processes, so it runs beside the mission's work); :meth:`result` waits for it."""

    def __init__(self, paths: list[Path], solvers: Sequence[str], timeout: float | None,
                 jobs: int):
        self._runs: list[dict[str, SolverRun]] | None = None
        self._error: BaseException | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, args=(paths, solvers, timeout, jobs),
                                        name="lemma-confirmation", daemon=True)
        self._thread.start()

    def _run(self, paths, solvers, timeout, jobs) -> None:
        try:
            self._runs = discharge(paths, [EXPECT] * len(paths), solvers, timeout, jobs,
                                   stop=self._stop)
        except BaseException as e:        # re-raised in the caller's thread
            self._error = e

    def stop(self) -> None:
        """Give up: kill the solvers (within :data:`.discharge.POLL` s) and wait for the
        thread, so that a run that failed leaves no solver process behind."""
        self._stop.set()
        self._thread.join()

    def result(self) -> list[dict[str, SolverRun]]:
        self._thread.join()
        if self._error is not None:
            raise self._error
        assert self._runs is not None
        return self._runs


def start(out: Path, rels: Sequence[str], solvers: Sequence[str] = SOLVERS,
          timeout: float | None = 60.0, jobs: int = 1) -> Confirmation:
    """Start confirming the lemma files ``rels`` of the bundle being written at ``out``."""
    return Confirmation([Path(out) / rel for rel in rels], solvers, timeout, jobs)


def make_record(solvers: Sequence[str] = SOLVERS, timeout: float | None = 120.0,
                jobs: int = 2, path: Path = DATA) -> dict[str, Any]:
    """Run every universal lemma on ``solvers`` and write the release record; refuses to
    record a lemma that is not discharged by every solver."""
    from ...check.braking import braking_lemmas
    lemmas = braking_lemmas()
    with tempfile.TemporaryDirectory() as tmp:
        files = []
        for lem in lemmas:
            f = Path(tmp) / f"universal-{lem.id}.smt2"
            f.write_text(lem.smt2(), encoding="utf-8")
            files.append(f)
        runs = discharge(files, [EXPECT] * len(files), solvers, timeout, jobs)
    rows, versions = {}, {}
    for lem, f, by_solver in zip(lemmas, files, runs):
        status, reason = verdict(EXPECT, by_solver)
        if status != "discharged":
            raise RuntimeError(f"{lem.id} is not discharged: {reason}")
        rows[f.name] = {"sha256": text_sha256(lem.smt2()),
                        "answers": {s: r.answers for s, r in by_solver.items()}}
        versions.update({s: r.version for s, r in by_solver.items() if r.version})
    doc = {"tool_version": __version__, "solvers": versions, "lemmas": rows}
    path.write_text(json.dumps(doc, indent=1) + "\n", encoding="utf-8")
    release_record.cache_clear()
    return doc


if __name__ == "__main__":  # pragma: no cover - release tool
    doc = make_record()
    print(f"{len(doc['lemmas'])} universal lemmas confirmed by "
          f"{' and '.join(doc['solvers'])}: {DATA}")


__all__ = ["start", "at_release", "release_versions", "release_record", "make_record",
           "Confirmation", "text_sha256", "NOW", "AT_RELEASE", "NOT_CONFIRMED", "DATA"]
