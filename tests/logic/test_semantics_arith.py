"""The reference evaluator on arithmetic temporal terms, against a literal second reading.

Every brute-force test trusts :func:`rimmp_fm.evaluate`; here it is checked on
the formulas of :mod:`arith_cases` (primes under every temporal operator,
enumerations, primed booleans) against Def. 3 read literally, with the
clamp ``x^(p)`` at k = x at min(k + p, K) written out, at every position
and under both semantics.
"""
from __future__ import annotations

import random
from fractions import Fraction as F

from hypothesis import given, settings
from hypothesis import strategies as st

from rimmp_fm import evaluate
from rimmp_fm.logic import ast as A
from arith_cases import DOMAINS, SEMANTICS, formulas, states


def _value(t, tr, k):
    K = len(tr) - 1
    if isinstance(t, A.Num):
        return F(t.value)
    if isinstance(t, A.Sym):
        return t.name
    if isinstance(t, A.Var):
        v = tr[min(k + t.primes, K)][t.name]
        return v if isinstance(v, str) else F(v)
    if isinstance(t, A.Neg):
        return -_value(t.arg, tr, k)
    a, b = _value(t.left, tr, k), _value(t.right, tr, k)
    return a + b if isinstance(t, A.Add) else a - b if isinstance(t, A.Sub) else a * b


_CMP = {"<": F.__lt__, "<=": F.__le__, ">": F.__gt__, ">=": F.__ge__}


def _sat(f, tr, k, lasso):
    K = len(tr) - 1
    if isinstance(f, A.BoolConst):
        return f.value
    if isinstance(f, A.Prop):
        return tr[min(k + f.primes, K)][f.name]
    if isinstance(f, A.Cmp):
        a, b = _value(f.left, tr, k), _value(f.right, tr, k)
        return a == b if f.op == "=" else a != b if f.op == "!=" else _CMP[f.op](a, b)
    if isinstance(f, A.Last):
        return not lasso and k == K
    if isinstance(f, A.Not):
        return not _sat(f.arg, tr, k, lasso)
    if isinstance(f, A.And):
        return all(_sat(a, tr, k, lasso) for a in f.args)
    if isinstance(f, A.Or):
        return any(_sat(a, tr, k, lasso) for a in f.args)
    if isinstance(f, A.Implies):
        return not _sat(f.left, tr, k, lasso) or _sat(f.right, tr, k, lasso)
    if isinstance(f, A.Iff):
        return _sat(f.left, tr, k, lasso) == _sat(f.right, tr, k, lasso)
    if isinstance(f, A.Next):  # weak at K (finite); the loop K -> K (lasso)
        return _sat(f.arg, tr, min(k + 1, K), lasso) if k < K or lasso else True
    if isinstance(f, A.Eventually):
        return any(_sat(f.arg, tr, i, lasso) for i in range(k, K + 1))
    if isinstance(f, A.Always):
        return all(_sat(f.arg, tr, i, lasso) for i in range(k, K + 1))
    if isinstance(f, A.Until):
        return any(_sat(f.right, tr, i, lasso)
                   and all(_sat(f.left, tr, j, lasso) for j in range(k, i))
                   for i in range(k, K + 1))
    if isinstance(f, A.Release):
        return all(_sat(f.right, tr, i, lasso)
                   or any(_sat(f.left, tr, j, lasso) for j in range(k, i))
                   for i in range(k, K + 1))
    if isinstance(f, A.WeakUntil):
        return _sat(A.Until(f.left, f.right), tr, k, lasso) or \
            all(_sat(f.left, tr, i, lasso) for i in range(k, K + 1))
    raise TypeError(f)


@settings(max_examples=200, deadline=None)
@given(formulas, st.integers(1, 5), st.integers(0, 2 ** 32), st.sampled_from(SEMANTICS))
def test_evaluator_reads_arithmetic_temporal_terms_literally(f, n, seed, semantics):
    rng = random.Random(seed)
    pool = states(sorted(DOMAINS))
    tr = [rng.choice(pool) for _ in range(n)]
    want = [_sat(f, tr, k, semantics == "lasso") for k in range(n)]
    assert [evaluate(f, tr, semantics, position=k) for k in range(n)] == want, (f, tr)
