"""Find polynomial certificates: an LP over products of hypotheses, then exact verification.

Untrusted search, trusted result: for one goal (:mod:`rimmp_fm.check.brakingform`) the finder
splits hypothesis clauses lazily (only when no certificate is found with the
atoms at hand) and, at each leaf, asks scipy's HiGHS ``linprog`` for
coefficients c_j ≥ 0 of the products Π g_i · q² (at most ``factors`` atoms,
q = 1 or one variable, total degree bounded by the target's) and free
coefficients of monomial multipliers r_k of the equations, matching the
target's coefficients; a strict target adds Σ (strict-eligible c_j) ≥ 1.
The floating-point solution is rationalised (``limit_denominator``) and the
leaf is accepted only if :func:`rimmp_fm.check.polycert.check_proof` verifies
it exactly.  Multipliers m > 0 tried: 1, each strict hypothesis, and the
caller's ``hints`` (each with its own LP-found strict certificate).
"""
from __future__ import annotations

from fractions import Fraction
from itertools import combinations_with_replacement
from typing import Sequence

from ...check.poly import Poly
from ...check.polycert import Atom, EqTerm, Leaf, Product, Split, Statement, Sum, _check, check_proof

DENOMINATORS = (1000, 10 ** 6)


def _monomials(names: Sequence[str], degree: int) -> list[Poly]:
    out = [Poly.const(1)]
    for d in range(1, degree + 1):
        for combo in combinations_with_replacement(sorted(names), d):
            p = Poly.const(1)
            for x in combo:
                p = p * Poly.var(x)
            out.append(p)
    return out


def lp_sum(atoms: list[tuple[tuple[int, int], Atom]], target: Poly, strict: bool,
           factors: int = 3, names: Sequence[str] | None = None,
           degree: int | None = None) -> Sum | None:
    """A certificate sum equal to ``target`` (with a strict term if ``strict``), or None;
    products up to ``degree`` (default: the target's)."""
    import numpy as np
    try:
        from scipy.optimize import linprog
        from scipy.sparse import lil_matrix
    except ImportError:
        from ...errors import RimmpError
        raise RimmpError("finding a polynomial certificate needs scipy (HiGHS): "
                         "pip install scipy") from None
    deg = target.degree() if degree is None else degree
    names = sorted(names or set().union(target.variables(), *(a.poly.variables()
                                                                for _, a in atoms)))
    signs = [(ij, a) for ij, a in atoms if a.rel != "="]
    eqs = [(ij, a) for ij, a in atoms if a.rel == "="]
    cols: list[tuple] = []          # ("p", hyps, q, poly, strict) | ("e", ij, mono, poly)
    for k in range(0, factors + 1):
        for combo in combinations_with_replacement(range(len(signs)), k):
            prod, st = Poly.const(1), True
            for i in combo:
                prod = prod * signs[i][1].poly
                st = st and signs[i][1].rel == ">"
            if prod.is_zero() or prod.degree() > deg:
                continue
            hyps = tuple(signs[i][0] for i in combo)
            cols.append(("p", hyps, Poly.const(1), prod, st))
            if prod.degree() + 2 <= deg:
                for x in names:
                    q = Poly.var(x)
                    cols.append(("p", hyps, q, prod * q * q, False))
    for ij, a in eqs:
        for mono in _monomials(names, max(0, deg - a.poly.degree())):
            cols.append(("e", ij, mono, mono * a.poly))
    rows: dict = {}
    for col in cols:
        for m in col[3].terms:
            rows.setdefault(m, len(rows))
    for m in target.terms:
        rows.setdefault(m, len(rows))
    A = lil_matrix((len(rows), len(cols)))
    for j, col in enumerate(cols):
        for m, c in col[3].terms.items():
            A[rows[m], j] = float(c)
    b = np.zeros(len(rows))
    for m, c in target.terms.items():
        b[rows[m]] = float(c)
    cost = [1.0 if col[0] == "p" else 0.0 for col in cols]
    bounds = [(0, None) if col[0] == "p" else (None, None) for col in cols]
    A_ub = b_ub = None
    if strict:
        if not any(col[0] == "p" and col[4] for col in cols):
            return None
        A_ub = np.array([[-1.0 if col[0] == "p" and col[4] else 0.0 for col in cols]])
        b_ub = np.array([-1.0])
    res = linprog(cost, A_ub=A_ub, b_ub=b_ub, A_eq=A.tocsr(), b_eq=b, bounds=bounds,
                  method="highs")
    if res.status != 0:
        return None
    for den in DENOMINATORS:
        prods, eqterms = [], []
        for col, x in zip(cols, res.x):
            if abs(x) < 1e-9:
                continue
            c = Fraction(x).limit_denominator(den)
            if c == 0:
                continue
            if col[0] == "p":
                prods.append(Product(c, col[1], col[2]))
            else:
                eqterms.append(EqTerm(col[1], col[2] * c))
        s = Sum(tuple(prods), _merge(eqterms))
        if _value_ok(atoms, s, target, strict):
            return s
    return None


def _merge(eqterms: list[EqTerm]) -> tuple[EqTerm, ...]:
    out: dict = {}
    for e in eqterms:
        out[e.hyp] = out.get(e.hyp, Poly()) + e.r
    return tuple(EqTerm(ij, r) for ij, r in out.items() if not r.is_zero())


def _value_ok(atoms, s: Sum, target: Poly, strict: bool) -> bool:
    """Exact check of one sum via the core checker on a one-leaf statement."""
    stmt, remap = _local(atoms, target, strict)
    leaf = Leaf(0, _remap(s, remap))
    return not check_proof(stmt, leaf)


def _local(atoms, target, strict):
    stmt = Statement(tuple((a,) for _, a in atoms), (Atom(">" if strict else ">=", target),))
    return stmt, {ij: (k, 0) for k, (ij, _) in enumerate(atoms)}


def _remap(s: Sum, remap) -> Sum:
    return Sum(tuple(Product(t.c, tuple(remap[i] for i in t.hyps), t.q) for t in s.products),
               tuple(EqTerm(remap[e.hyp], e.r) for e in s.eqs))


def find_proof(stmt: Statement, hints: Sequence[Poly] = (), factors: int = 3,
               max_splits: int = 4):
    """A proof tree for ``stmt`` verified by the core checker, or None."""
    proof = _search(stmt, {}, frozenset(), hints, factors, max_splits)
    if proof is not None and check_proof(stmt, proof):
        return None
    return proof


def _search(stmt, chosen, negated, hints, factors, splits_left):
    atoms = [((i, 0), c[0]) for i, c in enumerate(stmt.hypotheses) if len(c) == 1]
    atoms += [((i, j), stmt.hypotheses[i][j]) for i, j in chosen.items()]
    leaf = _leaf(stmt, atoms, hints, factors, negated, chosen)
    if leaf is not None:
        return leaf
    if splits_left == 0:
        return None
    open_ = [k for k in range(len(stmt.conclusion)) if k not in negated]
    if len(open_) > 1:      # prove a ∨ b by assuming ¬a: a sign split on a's polynomial
        k = open_[0]
        a = stmt.conclusion[k]
        g = a.poly if a.rel == ">=" else -a.poly
        ext = Statement(stmt.hypotheses + ((Atom(">=", g), Atom(">", -g)),), stmt.conclusion)
        i = len(stmt.hypotheses)
        neg = 1 if a.rel == ">=" else 0         # the case that is ¬a
        cases = [None, None]
        cases[1 - neg] = Leaf(k, Sum((Product(Fraction(1), ((i, 1 - neg),), Poly.const(1)),)))
        sub = _search(ext, {**chosen, i: neg}, negated | {k}, hints, factors, splits_left - 1)
        if sub is None:
            return None
        cases[neg] = sub
        return Split(None, tuple(cases), g)
    have = {a for _, a in atoms}
    todo = [i for i, c in enumerate(stmt.hypotheses)
            if len(c) > 1 and i not in chosen and not (set(c) & have)]
    if not todo:
        return None
    i = todo[0]
    cases = []
    for j in range(len(stmt.hypotheses[i])):
        sub = _search(stmt, {**chosen, i: j}, negated, hints, factors, splits_left - 1)
        if sub is None:
            return None
        cases.append(sub)
    return Split(i, tuple(cases))


def _leaf(stmt, atoms, hints, factors, negated, chosen):
    targets = [(k, a.poly, a.rel == ">") for k, a in enumerate(stmt.conclusion)
               if k not in negated]
    targets.append((None, Poly(), True))
    mults: list[Sum | None] = [None]
    mults += [Sum((Product(Fraction(1), (ij,), Poly.const(1)),)) for ij, a in atoms
              if a.rel == ">" and a.poly.constant() is None]
    for h in hints:
        s = lp_sum(atoms, h, True, factors)
        if s is not None:
            mults.append(s)
    for k, p, strict in targets:
        for m in mults:
            mp = p if m is None else _sum_value(atoms, m) * p
            top = max([a.poly.degree() for _, a in atoms] + [1]) if k is None else None
            s = lp_sum(atoms, mp, strict, factors, degree=top)
            if s is not None:
                leaf = Leaf(k, s, m)
                if not _check(stmt, leaf, chosen, "proof", 0):
                    return leaf
    return None


def _sum_value(atoms, s: Sum) -> Poly:
    look = dict(atoms)
    total = Poly()
    for t in s.products:
        p = Poly.const(t.c) * t.q * t.q
        for ij in t.hyps:
            p = p * look[ij].poly
        total = total + p
    for e in s.eqs:
        total = total + e.r * look[e.hyp].poly
    return total


__all__ = ["lp_sum", "find_proof"]
