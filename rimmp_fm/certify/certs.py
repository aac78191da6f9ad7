"""The braking lemmas' polynomial certificates: stored, instantiated per robot, checked.

The universal certificates (parameters A, B, eps, V, Ds symbolic) were found
once with :mod:`.certfind` (an LP over products of hypotheses, rationalised,
verified exactly) and are stored as data in ``data/braking_certificates.json``;
``python -m rimmp_fm.certify.certs`` finds them again and rewrites the file.
A robot's lemma is certified by substituting its numbers into the universal
certificate (statement and proof) and re-checking the substituted identity.
The seed's typo (braking with a = −A, :func:`.lemmas.false_brake_with_A`) is
refuted by an exact rational counterexample.  Every check is the trusted
core's :func:`rimmp_fm.check.polycert.check_certificate` against the goals
:func:`.polyform.goals` derives from the lemma.
"""
from __future__ import annotations

import json
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping

from ..check.poly import Poly
from ..status import CheckFailure
from ..check.polycert import (FORMAT, Atom, EqTerm, Leaf, Product, Split, Statement, Sum,
                              Verdict, check_certificate, proof_from_json, proof_to_json,
                              statement_from_json)
from .polyform import goals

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


def generate(path: Path = DATA) -> dict:
    """Find the universal certificates again and write them to ``path``."""
    from .lemmas import braking_lemmas
    docs = {}
    for lem in braking_lemmas():
        doc = find_certificate(lem, **SEARCH.get(lem.id, {}))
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
        from .margin import margin_certificate
        return margin_certificate(lemma)
    doc = universal_certificates()[lemma.id]
    return doc if lemma.params is None else instantiate(doc, lemma.params, lemma.scope)


def check(lemma, doc) -> Verdict:
    """The core checker's verdict on ``doc`` for ``lemma``'s goals."""
    return check_certificate(doc, goals(lemma), f"certificate of {lemma.id} ({lemma.scope})")


# ------------------------------------------------------------ the seed's typo, refuted
def brake_with_A_counterexample() -> dict[str, Fraction]:
    """Exact values where braking with −A breaks the invariant: every hypothesis of
    :func:`.lemmas.false_brake_with_A` holds, its conclusion does not."""
    from .lemmas import UNIVERSAL_POINT
    p = dict(UNIVERSAL_POINT)                      # A = 1/2 < B = 1
    v, t = Fraction(1), Fraction(1, 10)
    s1 = (v * v + 2 * p["V"] * v + 2 * p["B"] * p["Ds"]) / (2 * p["B"])
    d = s1 + Fraction(1, 10 ** 6)                  # just outside s(v)
    d1 = d - (v * t - p["A"] * t * t / 2) - p["V"] * t
    return {**p, "v": v, "t": t, "d": d, "d1": d1}


def refutation_doc(lemma, values: Mapping[str, Fraction]) -> dict:
    """A refutation certificate: the goal that ``values`` falsifies, with the values."""
    gs = goals(lemma)
    k = next((i for i, g in enumerate(gs)
              if all(any(a.holds(values) for a in c) for c in g.hypotheses)
              and not any(a.holds(values) for a in g.conclusion)), 0)
    return {"format": FORMAT, "lemma": lemma.id, "scope": lemma.scope,
            "goals": [{"statement": g.to_json()} for g in gs],
            "refutation": {"goal": k, "values": {x: _text(v) for x, v in values.items()
                                                 if x in lemma.variables}}}


def _text(v: Fraction) -> str:
    v = Fraction(v)
    return str(v.numerator) if v.denominator == 1 else f"{v.numerator}/{v.denominator}"


if __name__ == "__main__":  # pragma: no cover - developer tool
    import time
    t0 = time.perf_counter()
    docs = generate()
    print(f"{len(docs)} universal certificates written to {DATA} "
          f"in {time.perf_counter() - t0:.1f} s")


__all__ = ["find_certificate", "generate", "universal_certificates", "instantiate",
           "certificate_for", "check", "brake_with_A_counterexample", "refutation_doc",
           "SEARCH", "DATA"]
