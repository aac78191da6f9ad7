"""The braking-invariant lemmas of one spec: the files written, and what results.json records.

The universal lemmas (parameters symbolic) are in every bundle; each
controllable robot with ``accel`` and ``delay`` adds its instance (A, B, ε
from the robot, V from ``moving_obstacles speed`` — 0 if the spec declares
none —, D_s its radius).  ``lemmas/results.json`` records every solver's
answers, the verdict per lemma and per scope, and the non-arithmetic proof
steps as "recorded, not machine-checked".  No wall-clock time goes in it.

Next to every ``.smt2`` lies its polynomial certificate ``.cert.json``
(:mod:`.certs`), checked exactly by the trusted core (:mod:`rimmp_fm.check.polycert`)
with no solver involved: a scope whose every lemma's certificate checks is
*certified*, and a two-solver run (:mod:`.confirm`: at release for the universal
lemmas, now with ``--confirm-lemmas``) is a second, independent confirmation.
The seed's typo (braking with a = −A) is refuted in every bundle by an exact
counterexample, :data:`REFUTATION`.
"""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import json

from . import certs
from ...check.braking import RECORDED_STEPS, Lemma, false_brake_with_A
from ...check.brakingmargin import MARGIN_ID
from ...check.brakingaudit import (CHECKER, KYX, REFUTATION, RESULTS_FILE as RESULTS, cert_file,
                                  certificate_verdict, has_certificate_file, identity_failures,
                                  identity_row, lemma_entries, refutation_doc)
from ...check.brakingkyx import archive
from . import confirm
from .discharge import CONFIGS, SOLVERS, verdict

INVARIANT = "v >= 0 & (v > 0 -> |x - xo| > s(v) | |y - yo| > s(v))"
DEFINITIONS = {"s(v)": "v^2/(2B) + V*v/B + D_s",
               "S(v)": "s(v) + (A/B + 1)*(A*eps^2/2 + eps*(v + V))",
               "safe": "d_inf(p, O) > S(v); otherwise the supervisor brakes with a = -B"}
EXPECT = ["sat", "unsat"]
RESULTS_FILE = RESULTS


def lemma_set(spec) -> tuple[list[tuple[str, Lemma]], list[dict]]:
    """(bundle path, lemma) for every lemma, and one row per controllable robot (derived
    by the trusted core, :func:`rimmp_fm.check.brakingaudit.lemma_entries`)."""
    return lemma_entries(spec)


def lemma_texts(entries) -> dict[str, str]:
    """The text of every lemma file by bundle path: each lemma's ``.smt2`` and
    ``.cert.json``, the KeYmaera X archive (when a robot's lemmas are instantiated)
    and the refutation of the −A typo; nothing is written."""
    texts: dict[str, str] = {}
    for rel, lem in entries:
        texts[rel] = lem.smt2()
        if has_certificate_file(lem):
            texts[cert_file(rel)] = _json_text(certs.certificate_for(lem))
    text = archive(None, entries)
    if text:
        texts[KYX] = text
    typo = false_brake_with_A()
    texts[REFUTATION] = _json_text(refutation_doc(typo, certs.brake_with_A_counterexample()))
    return texts


def write_texts(out: Path, texts: dict[str, str]) -> None:
    """The files of :func:`lemma_texts` under ``out``."""
    for rel, text in texts.items():
        path = Path(out) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")


def write_lemmas(out: Path, entries) -> dict[str, str]:
    """Every lemma's ``.smt2`` and ``.cert.json``, and the refutation of the −A typo;
    returns the text of each file written (by bundle path), so that nothing written
    has to be read back or made twice."""
    texts = lemma_texts(entries)
    write_texts(out, texts)
    return texts


def _json_text(doc: dict) -> str:
    return json.dumps(doc, separators=(",", ":"), ensure_ascii=False) + "\n"


def check_certificates(out: Path, entries, written: dict[str, str] | None = None
                       ) -> tuple[dict[str, dict], dict]:
    """The trusted core's verdict on each lemma of the bundle at ``out`` (by lemma
    path: its certificate file, or the identity expanded), and on the −A refutation;
    ``written``: the files' texts as :func:`write_lemmas` wrote them (else read)."""
    rows = {rel: _verdict(Path(out), rel, lem, written=written) for rel, lem in entries}
    return rows, _verdict(Path(out), REFUTATION, false_brake_with_A(), REFUTATION, written)


def _verdict(out: Path, rel: str, lem, file: str | None = None,
             written: dict[str, str] | None = None) -> dict:
    if file is None and not has_certificate_file(lem):
        bad = identity_failures(lem)
        return identity_row() if not bad else {"status": "failed",
                                               "failures": [str(f) for f in bad]}
    file = file or cert_file(rel)
    # the very text in the bundle, parsed (the file's bytes are this text)
    text = (written or {}).get(file)
    doc = json.loads(text if text is not None else (out / file).read_text(encoding="utf-8"))
    if file == REFUTATION:
        from ...check.brakingform import goals
        from ...check.polycert import check_certificate
        v = check_certificate(doc, goals(lem), f"refutation of {lem.id}")
    else:
        v = certificate_verdict(lem, doc, f"certificate of {lem.id} ({lem.scope})")
    row: dict = {"file": file, "status": v.status, "failures": [str(f) for f in v.failures]}
    if v.status == "refuted":
        row["counterexample"] = {**{k: str(x) for k, x in (lem.params or {}).items()},
                                 **doc["refutation"]["values"]}
    return row


def lemma_rows(out: Path, entries, runs=None, checked: dict[str, dict] | None = None,
               written: dict[str, str] | None = None) -> tuple[list[dict], dict, dict]:
    """(rows, solver versions, seconds per file) for every lemma of the bundle at ``out``:
    the core's verdict on each (``checked``, from :func:`check_certificates`, else made
    now), and its confirmation — ``runs`` (the solvers' answers now, one per entry), else
    the release record for a universal lemma whose text it has, else none.  ``written``:
    the texts :func:`write_lemmas` wrote."""
    rows, versions, seconds = [], {}, {}
    if checked is None:
        checked, _ = check_certificates(out, entries, written)
    for i, (rel, lem) in enumerate(entries):
        if runs is not None:
            by_solver = runs[i]
            answers = {s: r.answers for s, r in by_solver.items()}
            status, reason = verdict(EXPECT, by_solver)
            confirmed = confirm.NOW
            for s, r in by_solver.items():
                if r.version:
                    versions[s] = r.version
            seconds[rel] = {s: round(r.seconds, 3) for s, r in by_solver.items()}
        else:
            text = (written or {}).get(rel)
            answers = (confirm.at_release(rel, text if text is not None else lem.smt2())
                       if lem.scope == "universal" else None) or {}
            if answers:
                status, reason = "discharged", ("unsat by " + " and ".join(answers)
                                                + " at release; the hypotheses are satisfiable")
                confirmed = confirm.AT_RELEASE
            else:
                status, reason = "not confirmed", "no solver was run"
                confirmed = confirm.NOT_CONFIRMED
        if checked[rel]["status"] == "refuted":     # an exact counterexample outranks solvers
            from ...check.brakingmargin import describe
            cex = {k: Fraction(x) for k, x in checked[rel]["counterexample"].items()}
            status, reason = "refuted", "exact counterexample: " + describe(cex)
        rows.append({"id": lem.id, "scope": lem.scope, "file": rel, "title": lem.title,
                     "uses": list(lem.uses), "expect": EXPECT, "answers": answers,
                     "confirmed": confirmed, "status": status, "reason": reason,
                     "certificate": checked[rel]})
    if runs is None and any(r["confirmed"] == confirm.AT_RELEASE for r in rows):
        versions = {s: f"{v} (at release)" for s, v in confirm.release_versions().items()}
    return rows, versions, seconds


def scope_status(rows: list[dict]) -> dict[str, str]:
    """Per scope: discharged iff every lemma is; refuted if one is; not confirmed if no
    solver was asked about one; else unknown."""
    out: dict[str, str] = {}
    for row in rows:
        cur, st = out.get(row["scope"], "discharged"), row["status"]
        rank = {"discharged": 0, "not confirmed": 1, "unknown": 2, "vacuous": 3, "refuted": 4}
        out[row["scope"]] = st if rank.get(st, 2) > rank.get(cur, 0) else cur
    return out


def certified_scopes(rows: list[dict]) -> dict[str, str]:
    """Per scope: certified iff the core proves every lemma; refuted iff it proves every
    lemma but a custom margin's, which an exact counterexample refutes; else failed."""
    out: dict[str, str] = {}
    for row in rows:
        st = (row.get("certificate") or {}).get("status")
        cur = out.get(row["scope"], "certified")
        if st == "refuted" and row["id"] == MARGIN_ID and cur == "certified":
            out[row["scope"]] = "refuted"
        elif st != "certified":
            out[row["scope"]] = "failed"
        else:
            out[row["scope"]] = cur
    return out


def results_json(rows, versions, robots, solvers=SOLVERS, refutation: str | None = None
                 ) -> dict:
    """lemmas/results.json; ``refutation``: the core's verdict on the −A refutation
    when :func:`check_certificates` gave it already (else it is checked now)."""
    if refutation is None:
        typo = false_brake_with_A()
        refutation = certs.check(typo, refutation_doc(
            typo, certs.brake_with_A_counterexample())).status
    return {"invariant": INVARIANT, "definitions": DEFINITIONS,
            "form": "each lemma is: for all values, hypotheses -> conclusion; the .smt2 asserts "
                    "the hypotheses, checks them at a witness (expect sat), then asserts the "
                    "negated conclusion (expect unsat); inequalities e > s(u) are multiplied by "
                    "2B > 0",
            "solvers": {s: versions.get(s, "not available") for s in solvers},
            "configurations": {s: [" ".join(f"--{k}={v}" for k, v in c.items()) or "default"
                                   for c in CONFIGS.get(s, [{}])] for s in solvers},
            "robots": robots, "scopes": scope_status(rows), "lemmas": rows,
            "certificates": {"checker": CHECKER, "scopes": certified_scopes(rows),
                             "form": "m·p = Σ c·Π g·q² + Σ r·e over the hypotheses' atoms, "
                                     "clause splits covering the hypotheses (see "
                                     "rimmp_fm/check/polycert.py)"},
            "refutations": [{"id": "F3_brake_with_A", "file": REFUTATION,
                             "title": "FALSE: braking with -A (the seed's typo)",
                             "status": refutation}],
            "recorded_steps": RECORDED_STEPS}


__all__ = ["lemma_set", "write_lemmas", "lemma_texts", "write_texts", "lemma_rows", "scope_status", "results_json",
           "check_certificates", "certified_scopes", "cert_file", "lemma_set", "KYX",
           "INVARIANT", "DEFINITIONS", "EXPECT", "REFUTATION", "CHECKER"]
