"""The braking lemmas' verdicts (trusted core): which lemmas a spec has, and whether the
bundle's certificates prove them.

The lemma set is derived here from the spec's robot constants
(:func:`lemma_entries`): the universal lemmas (parameters symbolic) and, for
each controllable robot with ``accel`` and ``delay``, their instance (A, B,
ε from the robot, V from ``moving_obstacles speed`` — 0 if the spec declares
none —, D_s its radius) and the lemma of its custom margin.  Each lemma's
polynomial goals are derived here too (:func:`.brakingform.goals`), so a
certificate is checked against statements no producing module wrote:

* a polynomial identity (no hypotheses, an equation; L0, L2b, L6c) is
  decided by expanding both sides here — it has no certificate file;
* a custom margin (:mod:`.brakingmargin`) is decided exactly in one
  variable; its certificate records the decision, re-derived and compared;
* every other lemma's ``.cert.json`` is read through :mod:`.reader` (no
  floats, no duplicate keys: else the bundle is malformed), its size counted
  against :class:`.limits.AuditLimits` before any polynomial is built, and
  checked by :func:`.polycert.check_certificate`.

A scope (universal, robot R) is certified iff every lemma of it is; a
refuted margin refutes only its own robot's scope.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any, Iterable, Mapping

from . import reader as R
from .braking import Lemma, braking_lemmas, false_brake_with_A, robot_params
from .brakingform import goals, poly
from .brakingmargin import (MARGIN_ID, coeffs, counterexample, decide, difference,
                            margin_certificate, margin_lemma, margin_term, reduction_failures)
from .limits import LIMITS, AuditLimits
from .poly import num_text
from .polycert import FORMAT, Verdict, check_certificate
from ..status import CheckFailure

REFUTATION = "lemmas/universal-F3_brake_with_A.refutation.json"
RESULTS_FILE = "lemmas/results.json"
KYX = "lemmas/passive-safety.kyx"
CHECKER = "rimmp_fm.check.polycert (exact rational arithmetic, no solver)"
IDENTITY = "a polynomial identity: both sides expanded exactly by rimmp_fm.check.brakingaudit"


def cert_file(rel: str) -> str:
    """The certificate file next to the lemma ``rel`` (``….smt2`` → ``….cert.json``)."""
    return rel.removesuffix(".smt2") + ".cert.json"


def lemma_entries(spec: Any) -> tuple[list[tuple[str, Lemma]], list[dict[str, Any]]]:
    """(bundle path, lemma) for every lemma of ``spec``, and one row per controllable robot."""
    from ..lang.margin import text
    entries = [(f"lemmas/universal-{lem.id}.smt2", lem) for lem in braking_lemmas()]
    robots: list[dict[str, Any]] = []
    for r in spec.robots:
        if not r.controllable:
            continue
        params, why = robot_params(spec, r)
        row: dict[str, Any] = {"robot": r.name}
        if params is None:
            row.update(status="not instantiated", reason=why)
        else:
            row.update(status="instantiated", params={k: str(x) for k, x in params.items()})
            if spec.moving_obstacle_speed is None:
                row["note"] = "the spec declares no moving_obstacles speed: V = 0"
            if r.speed is not None:
                from .braking import stopping_distances
                top = Fraction(r.speed[1])
                dist = stopping_distances(params, top)
                row["at_top_speed"] = {"v": str(top), "s(v)": str(dist["s"]),
                                       "S(v)": str(dist["S"])}
            entries += [(f"lemmas/{r.name}-{lem.id}.smt2", lem)
                        for lem in braking_lemmas(params, f"robot {r.name}")]
            if r.margin is not None:
                lem = margin_lemma(params, margin_term(r.margin, params, r.name),
                                   f"robot {r.name}", text(r.margin))
                entries.append((f"lemmas/{r.name}-{lem.id}.smt2", lem))
                row["margin"] = text(r.margin)
        robots.append(row)
    return entries, robots


def is_identity(lem: Lemma) -> bool:
    """A lemma without hypotheses whose conclusion is one equation."""
    return not lem.hypotheses and lem.conclusion.op == "="


def identity_failures(lem: Lemma) -> list[CheckFailure]:
    lhs, rhs = lem.conclusion.args
    diff = poly(lhs) - poly(rhs)
    if diff.is_zero():
        return []
    return [CheckFailure("identity", lem.id, f"the two sides differ by {str(diff)[:160]}")]


def has_certificate_file(lem: Lemma) -> bool:
    return not is_identity(lem)


# ------------------------------------------------------------ one lemma
def certificate_verdict(lem: Lemma, doc: object, where: str) -> Verdict:
    """The core's verdict on ``doc`` (the lemma's certificate document) for ``lem``."""
    if lem.margin is not None and isinstance(doc, dict) and "margin" in doc:
        want = margin_certificate(lem, FORMAT)
        if doc != want:
            return Verdict("failed", [CheckFailure("cert-margin", where, "the margin's "
                                      "decision is not the one rimmp-fm derives from the spec")])
        if want["margin"]["decision"]["holds"]:
            return Verdict("certified")
        return Verdict("failed", [CheckFailure("cert-margin", where, "the margin is unsound: "
                                  "its certificate must be the exact counterexample")])
    return check_certificate(doc, goals(lem), where)


def margin_document(lem: Lemma) -> dict[str, Any]:
    """A margin lemma's certificate: the decision, or the exact counterexample."""
    dec = decide(coeffs(difference(lem)))
    if dec.holds:
        return margin_certificate(lem, FORMAT, dec)
    assert dec.v is not None
    return refutation_doc(lem, counterexample(lem, dec.v))


def refutation_doc(lemma: Lemma, values: Mapping[str, Fraction]) -> dict[str, Any]:
    """A refutation certificate: the goal that ``values`` falsifies, with the values."""
    gs = goals(lemma)
    k = next((i for i, g in enumerate(gs)
              if all(any(a.holds(values) for a in c) for c in g.hypotheses)
              and not any(a.holds(values) for a in g.conclusion)), 0)
    return {"format": FORMAT, "lemma": lemma.id, "scope": lemma.scope,
            "goals": [{"statement": g.to_json()} for g in gs],
            "refutation": {"goal": k, "values": {x: num_text(v) for x, v in values.items()
                                                 if x in lemma.variables}}}


MAX_FACTORS = 8        # hypotheses multiplied in one product term (honest: at most 4)


def json_size(doc: object) -> int:
    """The work a certificate asks for, counted on its JSON before any polynomial is built:
    every JSON value (objects, lists, numbers, strings: polynomial terms, products, proof
    nodes), plus n² for each multiplier q of n terms (the checker squares it)."""
    n, stack = 0, [doc]
    while stack:
        x = stack.pop()
        n += 1
        if isinstance(x, dict):
            q = x.get("q")
            if isinstance(q, list):
                n += len(q) * len(q)
            stack.extend(x.values())
        elif isinstance(x, list):
            stack.extend(x)
    return n


def _most_factors(doc: object) -> int:
    most, stack = 0, [doc]
    while stack:
        x = stack.pop()
        if isinstance(x, dict):
            h = x.get("hyps")
            if isinstance(h, list):
                most = max(most, len(h))
            stack.extend(x.values())
        elif isinstance(x, list):
            stack.extend(x)
    return most


def read_certificate(root: Path, rel: str, limits: AuditLimits = LIMITS) -> object:
    """A certificate file through the strict reader, its size checked before use
    (BundleFormatError, the bundle is malformed, on a duplicate key, a float or too many
    terms)."""
    doc = R.read_json(root, rel)
    n = json_size(doc)
    if n > limits.certificate_terms:
        raise R.BundleFormatError(rel, f"{n:,} JSON values (polynomial terms, products, proof "
                                       f"nodes, squared multipliers) exceed the audit's limit "
                                       f"of {limits.certificate_terms:,} per certificate")
    k = _most_factors(doc)
    if k > MAX_FACTORS:
        raise R.BundleFormatError(rel, f"a product of {k} hypotheses exceeds the audit's "
                                       f"limit of {MAX_FACTORS}")
    return doc


# ------------------------------------------------------------ the audit's lemma verdicts
@dataclass
class LemmaAudit:
    """What the core found: failures (file, reason, scope or None for every scope), what
    passed, and per scope whether every lemma is certified (refuted: an exact
    counterexample that checks)."""

    failures: list[tuple[str, str, str | None]] = field(default_factory=list)
    passed: list[str] = field(default_factory=list)
    scopes: dict[str, str] = field(default_factory=dict)     # certified | refuted | failed
    counterexamples: dict[str, dict[str, str]] = field(default_factory=dict)


def audit_lemmas(root: Path, entries: Iterable[tuple[str, Lemma]],
                 rows: Mapping[str, Mapping[str, Any]], skip: frozenset[str] = frozenset(),
                 limits: AuditLimits = LIMITS) -> LemmaAudit:
    """Every lemma of ``entries`` checked against the bundle at ``root`` (``rows``:
    results.json's lemma rows by file; ``skip``: files already failed, e.g. on their hash)."""
    out = LemmaAudit()
    good, n = 0, 0
    entries = list(entries)
    by_scope: dict[str, dict[str, Lemma]] = {}
    for _, lem in entries:
        by_scope.setdefault(lem.scope, {})[lem.id] = lem
    for rel, lem in entries:
        n += 1
        scope = lem.scope
        out.scopes.setdefault(scope, "certified")
        recorded = ((rows.get(rel) or {}).get("certificate") or {})
        rec_status = recorded.get("status") if isinstance(recorded, dict) else None
        if is_identity(lem):
            bad = identity_failures(lem)
            status = "failed" if bad else "certified"
            if recorded != identity_row():
                out.failures.append((RESULTS_FILE, f"{rel}: the certificate row of an "
                                     "identity is not what rimmp-fm derives", scope))
        else:
            cf = cert_file(rel)
            if cf in skip:
                out.scopes[scope] = "failed"
                continue
            if not (root / cf).is_file():
                out.failures.append((cf, "missing", scope))
                out.scopes[scope] = "failed"
                continue
            doc = read_certificate(root, cf, limits)
            v = certificate_verdict(lem, doc, f"certificate of {lem.id} ({scope})")
            status, bad = v.status, v.failures
            if status == "certified" and lem.margin is not None:
                # "D >= 0 gives the lemma from L2c": the reduction is checked, not assumed
                why = reduction_failures(lem, by_scope[scope])
                if why:
                    status, bad = "failed", [CheckFailure("cert-margin", cf, "the margin "
                                             "lemma does not reduce to L2c: " + w)
                                             for w in why]
            if status == "refuted" and isinstance(doc, dict):
                values = doc["refutation"]["values"]
                out.counterexamples[scope] = {**{k: str(x) for k, x in
                                                 (lem.params or {}).items()}, **values}
            if status == "refuted" and lem.margin is not None:
                dec = decide(coeffs(difference(lem)))
                if dec.holds:        # cannot happen: a checked refutation of a true lemma
                    status, bad = "failed", [CheckFailure("cert-margin", cf, "refuted, but "
                                                          "the exact decision says it holds")]
            elif status == "refuted":
                status, bad = "failed", [CheckFailure("cert-refuted", cf, "a lemma of the "
                                                      "braking argument is refuted")]
        if status == "failed":
            out.failures.append((cert_file(rel) if has_certificate_file(lem) else rel,
                                 ("the polynomial certificate does not check: "
                                  if has_certificate_file(lem) else "the identity does not "
                                  "hold: ") + "; ".join(str(f) for f in bad[:3]), scope))
            out.scopes[scope] = "failed"
        elif rec_status != status:
            out.failures.append((RESULTS_FILE, f"{rel}: the core says {status}, results.json "
                                               f"records {rec_status!r}", scope))
            out.scopes[scope] = "failed"
        else:
            good += 1
            if status == "refuted" and out.scopes[scope] == "certified":
                out.scopes[scope] = "refuted"
    if good == n:
        out.passed.append(f"{good} lemmas re-checked exactly by the trusted core ({CHECKER}; "
                          "identities expanded; margins decided by Sturm sequences and "
                          "their reduction to L2c checked): as recorded")
    typo = false_brake_with_A()
    if REFUTATION in skip:
        return out
    if not (root / REFUTATION).is_file():
        out.failures.append((REFUTATION, "missing", "universal"))
        return out
    v = check_certificate(read_certificate(root, REFUTATION, limits), goals(typo),
                          f"refutation of {typo.id}")
    if v.status == "refuted":
        out.passed.append("the seed's typo (braking with a = -A) is refuted by its exact "
                          "counterexample")
    else:
        out.failures.append((REFUTATION, "the counterexample does not refute braking with "
                             "a = -A: " + "; ".join(str(f) for f in v.failures[:3]),
                             "universal"))
    return out


def identity_row() -> dict[str, str]:
    """results.json's certificate row of an identity lemma (no file)."""
    return {"status": "certified", "by": IDENTITY}


__all__ = ["lemma_entries", "cert_file", "is_identity", "identity_failures", "identity_row",
           "has_certificate_file", "certificate_verdict", "margin_document", "refutation_doc",
           "read_certificate", "json_size", "audit_lemmas", "LemmaAudit", "MARGIN_ID",
           "REFUTATION", "RESULTS_FILE", "KYX", "CHECKER", "IDENTITY"]
