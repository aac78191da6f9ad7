"""A lemma's polynomial form: the goals that :mod:`rimmp_fm.check.polycert` proves.

A :class:`~.lemmas.Lemma` ``∀x. H(x) → C(x)`` is rewritten, by exact
equivalences only, into goals ``clauses(H) → clause``, one per clause of the
conjunctive normal form of C:

* ``x ≤ y`` is ``y − x ≥ 0``, ``x < y`` is ``y − x > 0``, ``x = y`` is
  ``x − y = 0``; a negated atom flips (¬(g ≥ 0) is ``−g > 0``, ¬(g = 0) is
  ``g > 0 ∨ −g > 0``); an equation in the conclusion is ``g ≥ 0 ∧ −g ≥ 0``;
* an ``ite(c, u, w)`` inside an atom φ (``|x|`` is ``ite(x ≥ 0, x, −x)``) is
  eliminated by φ[ite] ≡ (¬c ∨ φ[u]) ∧ (c ∨ φ[w]);
* ``→``, ``∧``, ``∨``, ``¬`` by the usual CNF rules.

The polynomial form is derived from the lemma's terms, the same terms the
``.smt2`` text prints; the audit compares a bundle's goals with this form.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from .brakingterm import Term
from .poly import Poly
from .polycert import Atom, Statement

if TYPE_CHECKING:
    from .braking import Lemma

_FLIP = {">=": ">", ">": ">="}


def poly(t: Term) -> Poly:
    """The polynomial of an arithmetic term without ite (iteratively)."""
    done: dict[int, Poly] = {}
    stack = [(t, False)]
    while stack:
        n, ready = stack.pop()
        if n.args and not ready:
            stack.append((n, True))
            stack.extend((a, False) for a in n.args)
            continue
        xs = [done[id(a)] for a in n.args]
        if n.op == "sym":
            done[id(n)] = Poly.var(str(n.name))
        elif n.op == "num":
            done[id(n)] = Poly.const(n.value or 0)
        elif n.op == "+":
            done[id(n)] = sum(xs, Poly())
        elif n.op == "-":
            done[id(n)] = -xs[0] if len(xs) == 1 else xs[0] - sum(xs[1:], Poly())
        elif n.op == "*":
            out = Poly.const(1)
            for x in xs:
                out = out * x
            done[id(n)] = out
        else:
            raise ValueError(f"not a polynomial operator: {n.op}")
    return done[id(t)]


def _find_ite(t: Term) -> Term | None:
    stack = [t]
    while stack:
        n = stack.pop()
        if n.op == "ite":
            return n
        stack.extend(n.args)
    return None


def _replace(t: Term, old: Term, new: Term) -> Term:
    if t == old:
        return new
    if not t.args:
        return t
    return Term(t.op, tuple(_replace(a, old, new) for a in t.args), t.name, t.value)


Clauses = list[list[Atom]]


def _or(a: Clauses, b: Clauses) -> Clauses:
    return [_dedupe(x + y) for x in a for y in b]


def _dedupe(c: list[Atom]) -> list[Atom]:
    out: list[Atom] = []
    for x in c:
        if x not in out:
            out.append(x)
    return out


def cnf(f: Term, positive: bool = True, conclusion: bool = False) -> Clauses:
    """The clauses of ``f`` (or of ¬f), atoms as :class:`Atom`."""
    op = f.op
    if op == "not":
        return cnf(f.args[0], not positive, conclusion)
    if op == "=>":
        return cnf(Term("or", (Term("not", (f.args[0],)), f.args[1])), positive, conclusion)
    if op in ("and", "or"):
        parts = [cnf(a, positive, conclusion) for a in f.args]
        if (op == "and") == positive:
            return [c for p in parts for c in p]
        out: Clauses = [[]]
        for p in parts:
            out = _or(out, p)
        return out
    ite = _find_ite(f)
    if ite is not None:
        c, u, w = ite.args
        expanded = Term("and", (Term("or", (Term("not", (c,)), _replace(f, ite, u))),
                                Term("or", (c, _replace(f, ite, w)))))
        return cnf(expanded, positive, conclusion)
    x, y = (poly(a) for a in f.args)
    g = {">=": x - y, ">": x - y, "<=": y - x, "<": y - x, "=": x - y}[op]
    rel = {">=": ">=", ">": ">", "<=": ">=", "<": ">", "=": "="}[op]
    if rel == "=":
        if not positive:
            return [[Atom(">", g), Atom(">", -g)]]
        return [[Atom(">=", g)], [Atom(">=", -g)]] if conclusion else [[Atom("=", g)]]
    return [[Atom(rel, g)]] if positive else [[Atom(_FLIP[rel], -g)]]


def goals(lemma: "Lemma") -> list[Statement]:
    """The polynomial goals of ``lemma`` (their conjunction is equivalent to it)."""
    hyps: Clauses = []
    for _, h in lemma.hypotheses:
        hyps += [c for c in cnf(h) if c not in hyps]
    return [Statement(tuple(tuple(c) for c in hyps), tuple(c))
            for c in cnf(lemma.conclusion, conclusion=True)]


__all__ = ["poly", "cnf", "goals"]
