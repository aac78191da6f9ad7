"""The braking-invariant lemmas of one spec: which files, discharged how, with what result.

The universal lemmas (parameters symbolic) are in every bundle; each
controllable robot with ``accel`` and ``delay`` adds its instance (A, B, ε
from the robot, V from ``moving_obstacles speed`` — 0 if the spec declares
none —, D_s its radius).  ``lemmas/results.json`` records every solver's
answers, the verdict per lemma and per scope, and the non-arithmetic proof
steps as "recorded, not machine-checked".  No wall-clock time goes in it.

Next to every ``.smt2`` lies its polynomial certificate ``.cert.json``
(:mod:`.certs`), checked exactly by the trusted core (:mod:`rimmp_fm.check.polycert`)
with no solver involved: a scope whose every lemma's certificate checks is
*certified*, and the two-solver run is a second, independent confirmation.
The seed's typo (braking with a = −A) is refuted in every bundle by an exact
counterexample, :data:`REFUTATION`.
"""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import json

from . import certs
from .discharge import CONFIGS, SOLVERS, discharge, verdict
from .lemmas import (RECORDED_STEPS, Lemma, braking_lemmas, false_brake_with_A, robot_params,
                     stopping_distances)

INVARIANT = "v >= 0 & (v > 0 -> |x - xo| > s(v) | |y - yo| > s(v))"
DEFINITIONS = {"s(v)": "v^2/(2B) + V*v/B + D_s",
               "S(v)": "s(v) + (A/B + 1)*(A*eps^2/2 + eps*(v + V))",
               "safe": "d_inf(p, O) > S(v); otherwise the supervisor brakes with a = -B"}
EXPECT = ["sat", "unsat"]
REFUTATION = "lemmas/universal-F3_brake_with_A.refutation.json"
RESULTS_FILE = "lemmas/results.json"
KYX = "lemmas/passive-safety.kyx"     # KeYmaera X archive: every instantiated robot
CHECKER = "rimmp_fm.check.polycert (exact rational arithmetic, no solver)"


def cert_file(rel: str) -> str:
    """The certificate file next to the lemma ``rel`` (``….smt2`` → ``….cert.json``)."""
    return rel.removesuffix(".smt2") + ".cert.json"


def lemma_set(spec) -> tuple[list[tuple[str, Lemma]], list[dict]]:
    """(bundle path, lemma) for every lemma, and one row per controllable robot."""
    entries = [(f"lemmas/universal-{lem.id}.smt2", lem) for lem in braking_lemmas()]
    robots = []
    for r in spec.robots:
        if not r.controllable:
            continue
        params, why = robot_params(spec, r)
        row: dict = {"robot": r.name}
        if params is None:
            row.update(status="not instantiated", reason=why)
        else:
            row.update(status="instantiated", params={k: str(x) for k, x in params.items()})
            if spec.moving_obstacle_speed is None:
                row["note"] = "the spec declares no moving_obstacles speed: V = 0"
            if r.speed is not None:
                top = Fraction(r.speed[1])
                dist = stopping_distances(params, top)
                row["at_top_speed"] = {"v": str(top), "s(v)": str(dist["s"]),
                                       "S(v)": str(dist["S"])}
            entries += [(f"lemmas/{r.name}-{lem.id}.smt2", lem)
                        for lem in braking_lemmas(params, f"robot {r.name}")]
            if r.margin is not None:
                from ..lang.margin import text
                from .margin import margin_lemma, margin_term
                lem = margin_lemma(params, margin_term(r.margin, params, r.name),
                                   f"robot {r.name}", text(r.margin))
                entries.append((f"lemmas/{r.name}-{lem.id}.smt2", lem))
                row["margin"] = text(r.margin)
        robots.append(row)
    return entries, robots


def write_lemmas(out: Path, entries) -> None:
    """Every lemma's ``.smt2`` and ``.cert.json``, and the refutation of the −A typo."""
    for rel, lem in entries:
        path = Path(out) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(lem.smt2(), encoding="utf-8")
        _write(Path(out) / cert_file(rel), certs.certificate_for(lem))
    from .kyx import archive
    text = archive(None, entries)
    if text:
        (Path(out) / KYX).write_text(text, encoding="utf-8")
    typo = false_brake_with_A()
    _write(Path(out) / REFUTATION, certs.refutation_doc(typo, certs.brake_with_A_counterexample()))


def _write(path: Path, doc: dict) -> None:
    path.write_text(json.dumps(doc, separators=(",", ":"), ensure_ascii=False) + "\n",
                    encoding="utf-8")


def check_certificates(out: Path, entries) -> tuple[dict[str, dict], dict]:
    """The core checker's verdict on each lemma's certificate file in the bundle at
    ``out`` (by lemma path), and on the −A refutation; unreadable files fail."""
    rows = {}
    for rel, lem in entries:
        rows[rel] = _verdict(Path(out), cert_file(rel), lem)
    return rows, _verdict(Path(out), REFUTATION, false_brake_with_A())


def _verdict(out: Path, rel: str, lem) -> dict:
    try:
        doc = json.loads((out / rel).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as e:
        return {"file": rel, "status": "failed", "failures": [f"unreadable: {e}"]}
    v = certs.check(lem, doc)
    row: dict = {"file": rel, "status": v.status, "failures": [str(f) for f in v.failures]}
    if v.status == "refuted":
        row["counterexample"] = {**{k: str(x) for k, x in (lem.params or {}).items()},
                                 **doc["refutation"]["values"]}
    return row


def run_lemmas(out: Path, entries, solvers=SOLVERS, timeout: float | None = 60.0,
               jobs: int = 1) -> tuple[list[dict], dict, dict]:
    """(rows, solver versions, seconds per file) for every lemma of the bundle at ``out``."""
    runs = discharge([Path(out) / rel for rel, _ in entries], [EXPECT] * len(entries),
                     solvers, timeout, jobs)
    rows, versions, seconds = [], {}, {}
    checked, _ = check_certificates(out, entries)
    for (rel, lem), by_solver in zip(entries, runs):
        status, reason = verdict(EXPECT, by_solver)
        if checked[rel]["status"] == "refuted":     # an exact counterexample outranks solvers
            from .margin import describe
            cex = {k: Fraction(x) for k, x in checked[rel]["counterexample"].items()}
            status, reason = "refuted", "exact counterexample: " + describe(cex)
        rows.append({"id": lem.id, "scope": lem.scope, "file": rel, "title": lem.title,
                     "uses": list(lem.uses), "expect": EXPECT,
                     "answers": {s: r.answers for s, r in by_solver.items()},
                     "status": status, "reason": reason, "certificate": checked[rel]})
        for s, r in by_solver.items():
            if r.version:
                versions[s] = r.version
        seconds[rel] = {s: round(r.seconds, 3) for s, r in by_solver.items()}
    return rows, versions, seconds


def scope_status(rows: list[dict]) -> dict[str, str]:
    """Per scope: discharged iff every lemma is; refuted if one is; else unknown."""
    out: dict[str, str] = {}
    for row in rows:
        cur, st = out.get(row["scope"], "discharged"), row["status"]
        rank = {"discharged": 0, "unknown": 1, "vacuous": 2, "refuted": 3}
        out[row["scope"]] = st if rank.get(st, 1) > rank.get(cur, 0) else cur
    return out


def certified_scopes(rows: list[dict]) -> dict[str, str]:
    """Per scope: certified iff every lemma's certificate checks, else failed."""
    out: dict[str, str] = {}
    for row in rows:
        ok = (row.get("certificate") or {}).get("status") == "certified"
        out[row["scope"]] = "certified" if ok and out.get(row["scope"], "certified") == \
            "certified" else "failed"
    return out


def audit_certificates(a, entries, rows: dict, claims) -> dict[str, bool]:
    """The audit's exact re-check of every certificate and of the −A refutation
    (``a``: the running audit; ``rows``: results.json's lemma rows by file;
    ``claims``: the typed lemma claims).  Returns, per scope, whether every
    certificate of its lemmas checks."""
    verdicts, typo = check_certificates(a.dir, entries)
    good, scope_ok = 0, {}
    for rel, lem in entries:
        v = verdicts[rel]
        ok = v["status"] == "certified"
        scope_ok[lem.scope] = scope_ok.get(lem.scope, True) and ok
        recorded = ((rows.get(rel) or {}).get("certificate") or {}).get("status")
        if v["status"] == "refuted" and recorded == "refuted":
            good += 1                               # a refuted margin, re-refuted exactly
        elif not ok:
            a.fail(v["file"], "the polynomial certificate does not check: "
                   + "; ".join(v["failures"][:3]))
        elif recorded != "certified":
            a.fail(RESULTS_FILE, f"{rel}: the certificate checks, but results.json records "
                                 f"{recorded!r}")
        else:
            good += 1
    for c in claims:
        if c.certified and not scope_ok.get(c.scope, False):
            a.fail("manifest.json", f"claim '{c.id}' is certified, but not every "
                                    "certificate of its lemmas checks", c.id)
    if good == len(entries):
        a.ok(f"{good} lemma certificates re-checked exactly by {CHECKER}: as recorded")
    if typo["status"] == "refuted":
        a.ok("the seed's typo (braking with a = -A) is refuted by its exact counterexample")
    else:
        a.fail(REFUTATION, "the counterexample does not refute braking with a = -A: "
                           + "; ".join(typo["failures"][:3]))
    return scope_ok


def results_json(rows, versions, robots, solvers=SOLVERS) -> dict:
    typo = false_brake_with_A()
    refuted = certs.check(typo, certs.refutation_doc(typo, certs.brake_with_A_counterexample()))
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
                             "status": refuted.status}],
            "recorded_steps": RECORDED_STEPS}


__all__ = ["lemma_set", "write_lemmas", "run_lemmas", "scope_status", "results_json",
           "check_certificates", "certified_scopes", "audit_certificates", "cert_file",
           "INVARIANT", "DEFINITIONS", "EXPECT", "REFUTATION", "CHECKER"]
