"""Def. 3 read literally, shared by the semantics tests.

A second reading of the semantics, independent of :mod:`rimmp_fm.logic.semantics`
(quantifiers over positions, plain recursion, the clamp ``x^(p)`` at k = x at
min(k + p, K) written out): for small inputs only.  It imports only the AST.
"""
from __future__ import annotations

from fractions import Fraction as F

from rimmp_fm.logic import ast as A


def value(t, tr, k):
    K = len(tr) - 1
    if isinstance(t, A.Num):
        return F(t.value)
    if isinstance(t, A.Sym):
        return t.name
    if isinstance(t, A.Var):
        v = tr[min(k + t.primes, K)][t.name]
        return v if isinstance(v, str) else F(v)
    if isinstance(t, A.Neg):
        return -value(t.arg, tr, k)
    a, b = value(t.left, tr, k), value(t.right, tr, k)
    return a + b if isinstance(t, A.Add) else a - b if isinstance(t, A.Sub) else a * b


_CMP = {"<": F.__lt__, "<=": F.__le__, ">": F.__gt__, ">=": F.__ge__}


def sat(f, tr, k, lasso):
    """Whether f holds at position k of tr (finite semantics, or lasso with the loop K -> K)."""
    K = len(tr) - 1
    if isinstance(f, A.BoolConst):
        return f.value
    if isinstance(f, A.Prop):
        return tr[min(k + f.primes, K)][f.name]
    if isinstance(f, A.Cmp):
        a, b = value(f.left, tr, k), value(f.right, tr, k)
        return a == b if f.op == "=" else a != b if f.op == "!=" else _CMP[f.op](a, b)
    if isinstance(f, A.Last):
        return not lasso and k == K
    if isinstance(f, A.Not):
        return not sat(f.arg, tr, k, lasso)
    if isinstance(f, A.And):
        return all(sat(a, tr, k, lasso) for a in f.args)
    if isinstance(f, A.Or):
        return any(sat(a, tr, k, lasso) for a in f.args)
    if isinstance(f, A.Implies):
        return not sat(f.left, tr, k, lasso) or sat(f.right, tr, k, lasso)
    if isinstance(f, A.Iff):
        return sat(f.left, tr, k, lasso) == sat(f.right, tr, k, lasso)
    if isinstance(f, A.Next):  # weak at K (finite); the loop K -> K (lasso)
        return sat(f.arg, tr, min(k + 1, K), lasso) if k < K or lasso else True
    if isinstance(f, A.Eventually):
        return any(sat(f.arg, tr, i, lasso) for i in range(k, K + 1))
    if isinstance(f, A.Always):
        return all(sat(f.arg, tr, i, lasso) for i in range(k, K + 1))
    if isinstance(f, A.Until):
        return any(sat(f.right, tr, i, lasso)
                   and all(sat(f.left, tr, j, lasso) for j in range(k, i))
                   for i in range(k, K + 1))
    if isinstance(f, A.Release):  # b holds up to and including the first a, or forever
        return all(sat(f.right, tr, i, lasso)
                   or any(sat(f.left, tr, j, lasso) for j in range(k, i))
                   for i in range(k, K + 1))
    if isinstance(f, A.WeakUntil):
        return sat(A.Until(f.left, f.right), tr, k, lasso) or \
            all(sat(f.left, tr, i, lasso) for i in range(k, K + 1))
    raise TypeError(f)
