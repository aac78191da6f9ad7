"""The reference evaluator on arithmetic temporal terms, against a literal second reading.

Every brute-force test trusts :func:`rimmp_fm.evaluate`; here it is checked on
the formulas of :mod:`arith_cases` (primes under every temporal operator,
enumerations, primed booleans) against Def. 3 read literally, with the
clamp ``x^(p)`` at k = x at min(k + p, K) written out, at every position
and under both semantics.
"""
from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from rimmp_fm import evaluate
from arith_cases import DOMAINS, SEMANTICS, formulas, states
from literal_semantics import sat as _sat


@settings(max_examples=200, deadline=None)
@given(formulas, st.integers(1, 5), st.integers(0, 2 ** 32), st.sampled_from(SEMANTICS))
def test_evaluator_reads_arithmetic_temporal_terms_literally(f, n, seed, semantics):
    rng = random.Random(seed)
    pool = states(sorted(DOMAINS))
    tr = [rng.choice(pool) for _ in range(n)]
    want = [_sat(f, tr, k, semantics == "lasso") for k in range(n)]
    assert [evaluate(f, tr, semantics, position=k) for k in range(n)] == want, (f, tr)
