"""The braking lemmas' polynomial certificates: stored, instantiated per robot, checked.

The universal certificates (parameters A, B, eps, V, Ds symbolic) were found
once with :mod:`.certfind` (an LP over products of hypotheses, rationalised,
verified exactly) and are stored as data in ``data/braking_certificates.json``;
``python -m rimmp_fm.certify.braking.certs`` finds them again and rewrites the file.
A robot's lemma is certified by substituting its numbers into the universal
certificate (statement and proof) and re-checking the substituted identity.
The seed's typo (braking with a = −A, :func:`.lemmas.false_brake_with_A`) is
refuted by an exact rational counterexample.  Every check is the trusted
core's (:func:`rimmp_fm.check.brakingaudit.certificate_verdict`) against the
goals the core derives from the lemma; identities have no certificate (the
core expands them) and a custom margin's certificate is the core's exact
decision (:mod:`rimmp_fm.check.brakingmargin`).
"""
from __future__ import annotations

import json
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping

from ...check.poly import Poly
from ...status import CheckFailure
from ...check.polycert import (FORMAT, Atom, EqTerm, Leaf, Product, Split, Statement, Sum,
                              Verdict, check_certificate, proof_from_json, proof_to_json,
                              statement_from_json)
from ...check.brakingform import goals

DATA = Path(__file__).with_name("data") / "braking_certificates.json"


def dump(docs: dict) -> str:
    """Compact, reproducible JSON text: one lemma (or goal) per line."""
    rows = [f"{json.dumps(k)}:{json.dumps(v, separators=(',', ':'), ensure_ascii=False)}"
            for k, v in docs.items()]
    return "{\n" + ",\n".join(rows) + "\n}\n"


def _hints(kind: str) -> list[Poly]:
    B, n, dx, dy = (Poly.var(x) for x in ("B", "n", "dx", "dy"))
    k = B * B if kind == "B2" else B
    return [k * (n + dx), k * (n - dx), k * (n + dy), k * (n - dy)]


#: how the finder searched each lemma (multiplier hints, factors per product, splits)
SEARCH: dict[str, dict[str, Any]] = {
    "L2a_accel_margin": {"factors": 4},
    "L2d_axis": {"max_splits": 8},
    "L4_no_collision": {"hints": "B2", "factors": 4, "max_splits": 8},
    "L5_passive_safety": {"hints": "B", "max_splits": 8}}


def _manual_heading(goal: Statement) -> dict:
    """v ∓ v·u = ½·v·(1 ∓ u)² + ½·v·w² − ½·v·(dx² + dy² − 1), {u, w} = {dx, dy}."""
    target = goal.conclusion[0].poly
    u = next(x for x in ("dx", "dy") if x in target.variables())
    w = "dy" if u == "dx" else "dx"
    sign = target.subs({"v": Fraction(1), u: Fraction(1)}).constant()   # v ∓ v·u at 1: 0 or 2
    one_u = Poly.const(1) + (Poly.var(u) if sign == 2 else -Poly.var(u))
    half = Fraction(1, 2)
    leaf = Leaf(0, Sum((Product(half, ((0, 0),), one_u), Product(half, ((0, 0),), Poly.var(w))),
                       (EqTerm((1, 0), -half * Poly.var("v")),)))
    return proof_to_json(leaf)


def _manual_obstacle(goal: Statement) -> dict:
    """V − x ≥ 0 by a sign split on g = V − x: g ≥ 0 is the goal; −g > 0 contradicts
    V² − dxo² − dyo² ≥ 0: (x − V)² + 2V(x − V) + (V² − dxo² − dyo²) + y² = 0."""
    g = goal.conclusion[0].poly
    x_var = next(x for x in ("dxo", "dyo") if x in g.variables())
    y_var = "dyo" if x_var == "dxo" else "dxo"
    k = len(goal.hypotheses)                       # the sign split's clause
    one = Poly.const(1)
    pos = Leaf(0, Sum((Product(Fraction(1), ((k, 0),), one),)))
    neg = Leaf(None, Sum((Product(Fraction(1), ((k, 1), (k, 1)), one),
                          Product(Fraction(2), ((0, 0), (k, 1)), one),
                          Product(Fraction(1), ((1, 0),), one),
                          Product(Fraction(1), (), Poly.var(y_var)))))
    return proof_to_json(Split(None, (pos, neg), g))


#: lemmas whose certificates are written by hand (the finder's q is 1 or one variable)
MANUAL = {"L6a_dI_heading": _manual_heading, "L6b_dI_obstacle": _manual_obstacle}


def find_certificate(lemma, factors: int = 3, max_splits: int = 4, hints=()) -> dict | None:
    """Search a certificate for every goal of ``lemma`` (None if one is not found)."""
    from .certfind import find_proof
    hint_polys = _hints(hints) if isinstance(hints, str) else list(hints)
    out = []
    for g in goals(lemma):
        proof = find_proof(g, hint_polys, factors=factors, max_splits=max_splits)
        if proof is None:
            return None
        out.append({"statement": g.to_json(), "proof": proof_to_json(proof)})
    return {"format": FORMAT, "lemma": lemma.id, "scope": lemma.scope, "goals": out}


def manual_certificate(lemma) -> dict:
    """The hand-written certificate of a lemma in :data:`MANUAL`."""
    return {"format": FORMAT, "lemma": lemma.id, "scope": lemma.scope,
            "goals": [{"statement": g.to_json(), "proof": MANUAL[lemma.id](g)}
                      for g in goals(lemma)]}


def generate(path: Path = DATA) -> dict:
    """Find the universal certificates again and write them to ``path``."""
    from ...check.braking import braking_lemmas
    from ...check.brakingaudit import is_identity
    docs = {}
    for lem in braking_lemmas():
        if is_identity(lem):          # decided by the core, no certificate
            continue
        doc = (manual_certificate(lem) if lem.id in MANUAL else
               find_certificate(lem, **SEARCH.get(lem.id, {})))
        if doc is None:
            raise RuntimeError(f"no certificate found for {lem.id}")
        if check(lem, doc).status != "certified":
            raise RuntimeError(f"the certificate found for {lem.id} does not check")
        docs[lem.id] = doc
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(dump(docs), encoding="utf-8")
    universal_certificates.cache_clear()
    return docs


@lru_cache(maxsize=1)
def universal_certificates() -> dict[str, dict]:
    return json.loads(DATA.read_text(encoding="utf-8"))


# ------------------------------------------------------------ instantiation
def _subs_sum(s: Sum, vals) -> Sum:
    return Sum(tuple(Product(t.c, t.hyps, t.q.subs(vals)) for t in s.products),
               tuple(EqTerm(e.hyp, e.r.subs(vals)) for e in s.eqs))


def _subs_proof(node, vals):
    if isinstance(node, Split):
        return Split(node.clause, tuple(_subs_proof(c, vals) for c in node.cases),
                     None if node.sign is None else node.sign.subs(vals))
    return Leaf(node.proves, _subs_sum(node.sum, vals),
                None if node.multiplier is None else _subs_sum(node.multiplier, vals))


def _subs_statement(st: Statement, vals) -> Statement:
    return Statement(tuple(tuple(Atom(a.rel, a.poly.subs(vals)) for a in c)
                           for c in st.hypotheses),
                     tuple(Atom(a.rel, a.poly.subs(vals)) for a in st.conclusion))


def instantiate(doc: dict, params: Mapping[str, Fraction], scope: str) -> dict:
    """The universal certificate ``doc`` with the robot's numbers substituted."""
    out = []
    for g in doc["goals"]:
        st, pr = statement_from_json(g["statement"]), proof_from_json(g["proof"])
        if not isinstance(st, Statement) or isinstance(pr, CheckFailure):
            raise ValueError(f"internal: the stored certificate of {doc['lemma']} is malformed")
        out.append({"statement": _subs_statement(st, params).to_json(),
                    "proof": proof_to_json(_subs_proof(pr, params))})
    return {"format": FORMAT, "lemma": doc["lemma"], "scope": scope, "goals": out,
            "note": "the universal certificate with the robot's parameters substituted"}


def certificate_for(lemma) -> dict:
    """The certificate document of one braking lemma (universal or instantiated; a
    custom margin's lemma is certified or refuted at run time)."""
    if lemma.margin is not None:
        from ...check.brakingaudit import margin_document
        return margin_document(lemma)
    doc = universal_certificates()[lemma.id]
    return doc if lemma.params is None else instantiate(doc, lemma.params, lemma.scope)


def check(lemma, doc) -> Verdict:
    """The trusted core's verdict on ``doc`` for ``lemma`` (its goals derived by the core)."""
    from ...check.brakingaudit import certificate_verdict
    return certificate_verdict(lemma, doc, f"certificate of {lemma.id} ({lemma.scope})")


# ------------------------------------------------------------ the seed's typo, refuted
def brake_with_A_counterexample() -> dict[str, Fraction]:
    """Exact values where braking with −A breaks the invariant: every hypothesis of
    :func:`.lemmas.false_brake_with_A` holds, its conclusion does not."""
    from ...check.braking import UNIVERSAL_POINT
    p = dict(UNIVERSAL_POINT)                      # A = 1/2 < B = 1
    v, t = Fraction(1), Fraction(1, 10)
    s1 = (v * v + 2 * p["V"] * v + 2 * p["B"] * p["Ds"]) / (2 * p["B"])
    d = s1 + Fraction(1, 10 ** 6)                  # just outside s(v)
    d1 = d - (v * t - p["A"] * t * t / 2) - p["V"] * t
    return {**p, "v": v, "t": t, "d": d, "d1": d1}


def refutation_doc(lemma, values: Mapping[str, Fraction]) -> dict:
    """A refutation certificate (:func:`rimmp_fm.check.brakingaudit.refutation_doc`)."""
    from ...check.brakingaudit import refutation_doc as doc
    return doc(lemma, values)


if __name__ == "__main__":  # pragma: no cover - developer tool
    import time
    t0 = time.perf_counter()
    docs = generate()
    print(f"{len(docs)} universal certificates written to {DATA} "
          f"in {time.perf_counter() - t0:.1f} s")


__all__ = ["find_certificate", "generate", "universal_certificates", "instantiate",
           "certificate_for", "check", "brake_with_A_counterexample", "refutation_doc",
           "SEARCH", "DATA"]
