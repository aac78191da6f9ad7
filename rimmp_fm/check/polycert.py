"""Exact checker of polynomial (Positivstellensatz-style) certificates.

A *goal* is ``∀x. H₁ ∧ … ∧ H_m → C`` where every hypothesis H_i is a clause
(a disjunction of atoms) and the conclusion C is one clause; an atom is
``g ≥ 0``, ``g > 0`` or ``g = 0`` with g a polynomial (:mod:`.poly`), and a
conclusion atom is ``p ≥ 0`` or ``p > 0``.  A proof is a tree:

* a **split** on a hypothesis clause H_i = a₁ ∨ … ∨ a_n has one case per
  atom, and case j may use a_j: the cases cover the hypotheses because H_i
  is one of them (the checker verifies that the clause split on is a
  hypothesis and that there is exactly one case per atom);
* a **sign split** on a polynomial g has two cases, ``g ≥ 0`` and ``−g > 0``
  (excluded middle); they become the atoms of a new clause numbered
  ``len(hypotheses) + k`` for the k-th sign split above the leaf;
* a **leaf** proves one atom ``p ⋈ 0`` of C (or ``false``: the hypotheses of
  the branch are contradictory, proved as ``0 > 0``) by the identity

      m · p = Σ_j c_j · Π_{a ∈ S_j} g_a · q_j²  +  Σ_k r_k · e_k

  with rational c_j ≥ 0, products S_j of usable ``≥``/``>`` atoms (unit
  clauses and the atoms chosen by the splits above the leaf), polynomials
  q_j and r_k, and usable equations e_k = 0.  Under the hypotheses every
  product term is ≥ 0 and every e_k is 0, so the right side is ≥ 0.  For a
  strict atom (p > 0, or ``false``) the checker requires a term that is
  strictly positive under the hypotheses — c_j > 0, every atom of S_j
  strict, q_j a non-zero constant — and verifies it rather than assuming it.
  ``m`` is 1, or the value of a *multiplier* certificate of the same form
  with such a strict term (so m > 0, and m·p ⋈ 0 gives p ⋈ 0).

This is the classical Positivstellensatz / Handelman form (Parrilo, "Semidefinite
programming relaxations for semialgebraic problems", Math. Prog. 2003) with
products of hypotheses as multipliers.  Both sides are expanded exactly over
``Fraction`` and compared.  A *refutation* is a rational point where every
hypothesis clause has a true atom and no conclusion atom holds, evaluated
exactly.  Every function returns ``CheckFailure`` records and never raises
on bad data.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Mapping

from ..status import CheckFailure
from .poly import Monomial, Poly, PolyJson, add_into, num_from_json, poly_from_json

FORMAT = "rimmp-fm polynomial certificate"
RELS = (">=", ">", "=")
MAX_DEPTH = 64
AtomJson = dict[str, str | PolyJson]         # {"rel": ">=", "poly": [...]}


@dataclass(frozen=True)
class Atom:
    rel: str        # ">=", ">" or "=": poly rel 0
    poly: Poly

    def holds(self, env: Mapping[str, Fraction]) -> bool:
        x = self.poly.evaluate(env)
        return x >= 0 if self.rel == ">=" else x > 0 if self.rel == ">" else x == 0

    def to_json(self) -> AtomJson:
        return {"rel": self.rel, "poly": self.poly.to_json()}


@dataclass(frozen=True)
class Statement:
    hypotheses: tuple[tuple[Atom, ...], ...]
    conclusion: tuple[Atom, ...]

    def to_json(self) -> dict[str, list[list[AtomJson]] | list[AtomJson]]:
        return {"hypotheses": [[a.to_json() for a in c] for c in self.hypotheses],
                "conclusion": [a.to_json() for a in self.conclusion]}

    def variables(self) -> set[str]:
        out: set[str] = set()
        for a in [*(a for c in self.hypotheses for a in c), *self.conclusion]:
            out |= a.poly.variables()
        return out


@dataclass(frozen=True)
class Product:
    c: Fraction
    hyps: tuple[tuple[int, int], ...]    # (clause, atom) of each factor
    q: Poly


@dataclass(frozen=True)
class EqTerm:
    hyp: tuple[int, int]
    r: Poly


@dataclass(frozen=True)
class Sum:
    products: tuple[Product, ...] = ()
    eqs: tuple[EqTerm, ...] = ()


@dataclass(frozen=True)
class Leaf:
    proves: int | None                   # conclusion atom index; None = "false"
    sum: Sum
    multiplier: Sum | None = None


@dataclass(frozen=True)
class Split:
    clause: int | None                   # a hypothesis clause, or None: a sign split
    cases: tuple[Leaf | Split, ...]      # one per atom of the clause
    sign: Poly | None = None             # sign split on g: cases g >= 0 and -g > 0


Node = Leaf | Split                      # a proof tree


# ------------------------------------------------------------ checking
def check_proof(stmt: Statement, proof: Node, where: str = "proof") -> list[CheckFailure]:
    """Every failure of ``proof`` (a Leaf or Split tree) for ``stmt``; [] if it proves it."""
    return _check(stmt, proof, {}, where, 0)


def _check(stmt: Statement, node: Node, chosen: dict[int, int], where: str,
           depth: int) -> list[CheckFailure]:
    if depth > MAX_DEPTH:
        return [CheckFailure("cert-depth", where, "the proof tree is too deep")]
    if isinstance(node, Split) and node.clause is None:
        if node.sign is None or len(node.cases) != 2:
            return [CheckFailure("cert-cover", where, "a sign split has a polynomial and "
                                                      "exactly two cases, g >= 0 and -g > 0")]
        g = node.sign
        stmt = Statement(stmt.hypotheses + ((Atom(">=", g), Atom(">", -g)),), stmt.conclusion)
        k = len(stmt.hypotheses) - 1
        return [f for j, case in enumerate(node.cases)
                for f in _check(stmt, case, {**chosen, k: j}, f"{where}/sign {j}", depth + 1)]
    if isinstance(node, Split):
        i = node.clause
        if i is None or not 0 <= i < len(stmt.hypotheses):
            return [CheckFailure("cert-split", where, f"hypothesis clause {i} does not exist")]
        if i in chosen:
            return [CheckFailure("cert-split", where, f"clause {i} is split twice")]
        if len(node.cases) != len(stmt.hypotheses[i]):
            return [CheckFailure("cert-cover", where,
                                 f"clause {i} has {len(stmt.hypotheses[i])} atoms but the split "
                                 f"has {len(node.cases)} cases: they do not cover it")]
        return [f for j, case in enumerate(node.cases)
                for f in _check(stmt, case, {**chosen, i: j}, f"{where}/case {i}.{j}", depth + 1)]
    if not isinstance(node, Leaf):
        return [CheckFailure("cert-node", where, "not a split or a leaf")]
    if node.proves is None:
        target, strict = Poly(), True
    elif 0 <= node.proves < len(stmt.conclusion) and stmt.conclusion[node.proves].rel != "=":
        atom = stmt.conclusion[node.proves]
        target, strict = atom.poly, atom.rel == ">"
    else:
        return [CheckFailure("cert-goal", where, f"conclusion atom {node.proves} does not "
                                                 "exist or is an equation")]
    m = Poly.const(1)
    out: list[CheckFailure] = []
    if node.multiplier is not None:
        m, pos, bad = _value(stmt, node.multiplier, chosen, where + "/multiplier")
        out += bad
        if not pos:
            out.append(CheckFailure("cert-strict", where + "/multiplier",
                                    "the multiplier has no strictly positive term: m > 0 is "
                                    "not established"))
    value, pos, bad = _value(stmt, node.sum, chosen, where)
    out += bad
    if out:
        return out
    if strict and not pos:
        out.append(CheckFailure("cert-strict", where, "the conclusion is strict but no term is "
                                "strictly positive (c > 0, strict hypotheses only, constant "
                                "q != 0)"))
    diff = m * target - value
    if not diff.is_zero():
        out.append(CheckFailure("cert-identity", where,
                                f"m·p minus the certificate is {_short(diff)}, not 0"))
    return out


def _value(stmt: Statement, s: Sum, chosen: dict[int, int],
           where: str) -> tuple[Poly, bool, list[CheckFailure]]:
    """(Σ value, has a strictly positive term, failures) of one certificate sum."""
    acc: dict[Monomial, Fraction] = {}      # Σ accumulated in place (linear, not quadratic)
    pos = False
    bad: list[CheckFailure] = []

    def usable(ij: tuple[int, int], k: str) -> Atom | None:
        i, j = ij
        if not (0 <= i < len(stmt.hypotheses) and 0 <= j < len(stmt.hypotheses[i])):
            bad.append(CheckFailure("cert-hyp", k, f"hypothesis {i}.{j} does not exist"))
            return None
        if len(stmt.hypotheses[i]) > 1 and chosen.get(i) != j:
            bad.append(CheckFailure("cert-hyp", k, f"hypothesis {i}.{j} is an atom of a "
                                                   "clause not split on in this branch"))
            return None
        return stmt.hypotheses[i][j]

    for n, t in enumerate(s.products):
        k = f"{where}/term {n}"
        if t.c < 0:
            bad.append(CheckFailure("cert-sign", k, f"coefficient {t.c} is negative"))
            continue
        prod, strict = Poly.const(t.c), t.c > 0
        for ij in t.hyps:
            atom = usable(ij, k)
            if atom is None:
                break
            if atom.rel == "=":
                bad.append(CheckFailure("cert-hyp", k, f"hypothesis {ij[0]}.{ij[1]} is an "
                                                       "equation, not a sign condition"))
                break
            strict = strict and atom.rel == ">"
            prod = prod * atom.poly
        else:
            qc = t.q.constant()
            pos = pos or (strict and qc is not None and qc != 0)
            add_into(acc, prod * t.q * t.q)
    for n, e in enumerate(s.eqs):
        k = f"{where}/equation {n}"
        atom = usable(e.hyp, k)
        if atom is None:
            continue
        if atom.rel != "=":
            bad.append(CheckFailure("cert-hyp", k, f"hypothesis {e.hyp[0]}.{e.hyp[1]} is not "
                                                   "an equation"))
            continue
        add_into(acc, e.r * atom.poly)
    return Poly(acc), pos, bad


def _short(p: Poly) -> str:
    text = str(p)
    return text if len(text) < 160 else text[:157] + "..."


def check_refutation(stmt: Statement, values: dict[str, Fraction],
                     where: str = "refutation") -> list[CheckFailure]:
    """Failures unless ``values`` satisfies every hypothesis and falsifies the conclusion."""
    missing = sorted(stmt.variables() - set(values))
    if missing:
        return [CheckFailure("cex-vars", where, f"no value for {', '.join(missing)}")]
    out: list[CheckFailure] = []
    for i, clause in enumerate(stmt.hypotheses):
        if not any(a.holds(values) for a in clause):
            out.append(CheckFailure("cex-hyp", where, f"hypothesis {i} does not hold"))
    for k, a in enumerate(stmt.conclusion):
        if a.holds(values):
            out.append(CheckFailure("cex-concl", where, f"conclusion atom {k} holds"))
    return out


# ------------------------------------------------------------ JSON
class _Bad(Exception):
    """Internal: carries the first failure out of the recursive readers."""

    def __init__(self, failure: CheckFailure):
        self.failure = failure


def _poly(x: object, where: str) -> Poly:
    p = poly_from_json(x, where)
    if isinstance(p, CheckFailure):
        raise _Bad(p)
    return p


def _num(x: object, where: str) -> Fraction:
    v = num_from_json(x, where)
    if isinstance(v, CheckFailure):
        raise _Bad(v)
    return v


# The readers take untrusted JSON (``object``) and check its shape; the containers
# _obj and _list hand back hold JSON values not yet checked (hence ``Any``), each
# of which the next reader checks in turn.
def _obj(x: object, keys: tuple[str, ...], where: str,
         optional: tuple[str, ...] = ()) -> dict[str, Any]:
    if not isinstance(x, dict) or not set(keys) <= set(x) or set(x) - set(keys) - set(optional):
        raise _Bad(CheckFailure("cert-format", where, "expected an object with keys "
                                + ", ".join([*keys, *(f"[{k}]" for k in optional)])))
    return x


def _list(x: object, where: str) -> list[Any]:
    if not isinstance(x, list):
        raise _Bad(CheckFailure("cert-format", where, "expected a list"))
    return x


def _index(x: object, where: str) -> tuple[int, int]:
    if not (isinstance(x, list) and len(x) == 2
            and all(isinstance(i, int) and not isinstance(i, bool) for i in x)):
        raise _Bad(CheckFailure("cert-format", where, "a hypothesis is [clause, atom]"))
    return x[0], x[1]


def _atom(x: object, where: str, rels: tuple[str, ...] = RELS) -> Atom:
    x = _obj(x, ("rel", "poly"), where)
    if x["rel"] not in rels:
        raise _Bad(CheckFailure("cert-format", where, f"relation {x['rel']!r} is not one of "
                                                      f"{', '.join(rels)}"))
    return Atom(x["rel"], _poly(x["poly"], where))


def _statement(x: object, where: str) -> Statement:
    x = _obj(x, ("hypotheses", "conclusion"), where)
    hyps = tuple(tuple(_atom(a, f"{where}/hypothesis {i}") for a in _list(c, where))
                 for i, c in enumerate(_list(x["hypotheses"], where)))
    if any(not c for c in hyps):
        raise _Bad(CheckFailure("cert-format", where, "an empty hypothesis clause"))
    concl = tuple(_atom(a, f"{where}/conclusion", (">=", ">"))
                  for a in _list(x["conclusion"], where))
    return Statement(hyps, concl)


def _sum(x: object, where: str) -> Sum:
    x = _obj(x, (), where, ("terms", "eqs"))
    prods: list[Product] = []
    for n, t in enumerate(_list(x.get("terms", []), where)):
        k = f"{where}/term {n}"
        t = _obj(t, ("c", "hyps"), k, ("q",))
        prods.append(Product(_num(t["c"], k), tuple(_index(i, k) for i in _list(t["hyps"], k)),
                             _poly(t["q"], k) if "q" in t else Poly.const(1)))
    eqs: list[EqTerm] = []
    for n, e in enumerate(_list(x.get("eqs", []), where)):
        k = f"{where}/equation {n}"
        e = _obj(e, ("hyp", "r"), k)
        eqs.append(EqTerm(_index(e["hyp"], k), _poly(e["r"], k)))
    return Sum(tuple(prods), tuple(eqs))


def _proof(x: object, where: str, depth: int = 0) -> Node:
    if depth > MAX_DEPTH:
        raise _Bad(CheckFailure("cert-depth", where, "the proof tree is too deep"))
    if isinstance(x, dict) and "split_sign" in x:
        _obj(x, ("split_sign", "cases"), where)
        return Split(None, tuple(_proof(c, f"{where}/sign {j}", depth + 1)
                                 for j, c in enumerate(_list(x["cases"], where))),
                     _poly(x["split_sign"], where))
    if isinstance(x, dict) and "split" in x:
        _obj(x, ("split", "cases"), where)
        if not isinstance(x["split"], int) or isinstance(x["split"], bool):
            raise _Bad(CheckFailure("cert-format", where, "split names a clause index"))
        return Split(x["split"], tuple(_proof(c, f"{where}/case {j}", depth + 1)
                                       for j, c in enumerate(_list(x["cases"], where))))
    x = _obj(x, ("proves",), where, ("terms", "eqs", "multiplier"))
    k = x["proves"]
    if k != "false" and (not isinstance(k, int) or isinstance(k, bool)):
        raise _Bad(CheckFailure("cert-format", where, "proves is a conclusion index or 'false'"))
    mult = _sum(x["multiplier"], where + "/multiplier") if "multiplier" in x else None
    return Leaf(None if k == "false" else k,
                _sum({key: x[key] for key in ("terms", "eqs") if key in x}, where), mult)


def statement_from_json(x: object, where: str = "statement") -> Statement | CheckFailure:
    try:
        return _statement(x, where)
    except _Bad as e:
        return e.failure


def proof_from_json(x: object, where: str = "proof") -> Node | CheckFailure:
    try:
        return _proof(x, where)
    except _Bad as e:
        return e.failure


def sum_to_json(s: Sum) -> dict[str, object]:
    out: dict[str, object] = {}
    if s.products:
        out["terms"] = [{"c": _ntext(t.c), "hyps": [list(i) for i in t.hyps],
                         **({} if t.q == Poly.const(1) else {"q": t.q.to_json()})}
                        for t in s.products]
    if s.eqs:
        out["eqs"] = [{"hyp": list(e.hyp), "r": e.r.to_json()} for e in s.eqs]
    return out


def proof_to_json(node: Node) -> dict[str, object]:
    if isinstance(node, Split) and node.clause is None and node.sign is not None:
        return {"split_sign": node.sign.to_json(), "cases": [proof_to_json(c) for c in node.cases]}
    if isinstance(node, Split):
        return {"split": node.clause, "cases": [proof_to_json(c) for c in node.cases]}
    out: dict[str, object] = {"proves": "false" if node.proves is None else node.proves,
                              **sum_to_json(node.sum)}
    if node.multiplier is not None:
        out["multiplier"] = sum_to_json(node.multiplier)
    return out


def _ntext(c: Fraction) -> str:
    return str(c.numerator) if c.denominator == 1 else f"{c.numerator}/{c.denominator}"


# ------------------------------------------------------------ comparing goals
def _normal_atom(a: Atom) -> tuple[str, Poly]:
    """``a`` with its polynomial scaled to leading coefficient ±1 (1 for an equation):
    g ⋈ 0 and c·g ⋈ 0 are the same atom for c > 0 (any c ≠ 0 for g = 0)."""
    if a.poly.is_zero():
        return a.rel, a.poly
    lead = a.poly.terms[max(a.poly.terms)]
    scale = 1 / (lead if a.rel == "=" else abs(lead))
    return a.rel, a.poly * scale


def _normal(stmts: list[Statement]) -> frozenset[tuple[frozenset[frozenset[tuple[str, Poly]]],
                                                      frozenset[tuple[str, Poly]]]]:
    """The goals as a set of (set of hypothesis clauses, set of conclusion atoms), each
    clause a set of normalised atoms: the same logical statement whatever the order of
    clauses and atoms, repeated ones and positive scalings.  Substituted numbers can
    make two atoms equal (A = V makes ``A >= 0`` and ``V >= 0`` one atom), and the
    lemma's derivation and the certificate's substitution may merge them differently,
    so goals are compared as statements, never as lists."""
    return frozenset((frozenset(frozenset(_normal_atom(a) for a in c) for c in s.hypotheses),
                      frozenset(_normal_atom(a) for a in s.conclusion)) for s in stmts)


# ------------------------------------------------------------ lemma certificates
@dataclass
class Verdict:
    """``status``: certified | refuted | failed; ``failures`` say why it is not certified."""

    status: str
    failures: list[CheckFailure] = field(default_factory=list)


def check_certificate(doc: object, expected: list[Statement] | None = None,
                      where: str = "certificate") -> Verdict:
    """Check one lemma's certificate document.

    ``{"format", "lemma", "goals": [{"statement", "proof"}...]}``: certified iff
    every goal's proof checks.  ``{"format", "lemma", "goals": [{"statement"}...],
    "refutation": {"goal": k, "values": {x: "p/q"}}}``: refuted iff the point
    satisfies the hypotheses and falsifies goal k.  ``expected``: the goals the
    lemma must have (compared as polynomials), so no goal is swapped or left out.
    """
    try:
        doc = _obj(doc, ("format", "lemma", "goals"), where, ("scope", "refutation", "note"))
        if doc["format"] != FORMAT:
            raise _Bad(CheckFailure("cert-format", where, f"format is not {FORMAT!r}"))
        goals = _list(doc["goals"], where)
        stmts = [_statement(_obj(g, ("statement",), f"{where}/goal {i}", ("proof",))["statement"],
                            f"{where}/goal {i}") for i, g in enumerate(goals)]
        if expected is not None and _normal(stmts) != _normal(expected):
            raise _Bad(CheckFailure("cert-statement", where,
                                    "the goals are not the polynomial form of the lemma "
                                    "rimmp-fm derives"))
        if "refutation" in doc:
            r = _obj(doc["refutation"], ("goal", "values"), where + "/refutation")
            k = r["goal"]
            if not isinstance(k, int) or isinstance(k, bool) or not 0 <= k < len(stmts):
                raise _Bad(CheckFailure("cert-format", where, f"goal {k!r} does not exist"))
            vals = {str(x): _num(v, f"{where}/refutation/{x}")
                    for x, v in _obj(r["values"], (), where, tuple(r["values"]) if
                                     isinstance(r["values"], dict) else ()).items()}
            bad = check_refutation(stmts[k], vals, f"{where}/refutation")
            return Verdict("failed" if bad else "refuted", bad)
        out: list[CheckFailure] = []
        for i, g in enumerate(goals):
            if "proof" not in g:
                out.append(CheckFailure("cert-missing", f"{where}/goal {i}", "no proof"))
                continue
            out += check_proof(stmts[i], _proof(g["proof"], f"{where}/goal {i}"),
                               f"{where}/goal {i}")
        if not goals:
            out.append(CheckFailure("cert-missing", where, "no goals"))
        return Verdict("failed" if out else "certified", out)
    except _Bad as e:
        return Verdict("failed", [e.failure])


__all__ = ["Atom", "Statement", "Product", "EqTerm", "Sum", "Leaf", "Split", "Node", "Verdict",
           "FORMAT", "check_proof", "check_refutation", "check_certificate",
           "statement_from_json", "proof_from_json", "proof_to_json", "sum_to_json"]
