"""``bounded_check`` / ``BMCSession`` against brute force with the reference evaluator.

For random propositional formulas and k = 0..3, the encoding is sat exactly
when some boolean trace of k+1 states satisfies the formula under
:func:`rimmp_fm.evaluate`, for both semantics and every installed backend,
and every returned trace satisfies the formula.
"""
from __future__ import annotations

import random

import pytest

from rimmp_fm import BMCSession, available_backends, bounded_check, evaluate
from logic_cases import all_traces, random_formula

SOLVERS = [b for b in ("z3", "cvc5", "yices") if b in available_backends()]
K_MAX = 3


def _formulas(seed: int, n: int, atoms):
    rng = random.Random(seed)
    return [random_formula(rng, atoms=atoms, size=rng.randint(1, 6)) for _ in range(n)]


def _brute(f, semantics, atoms, k_max=K_MAX):
    """For each k: is there a satisfying trace of k+1 states?"""
    return [any(evaluate(f, t, semantics) for t in all_traces(k + 1, atoms))
            for k in range(k_max + 1)]


CASES = [(f, ("a", "b")) for f in _formulas(21, 50, ("a", "b"))] + \
        [(f, ("a", "b", "c")) for f in _formulas(22, 10, ("a", "b", "c"))]


@pytest.fixture(scope="module")
def expected():
    return {(i, sem): _brute(f, sem, atoms, 2 if len(atoms) == 3 else K_MAX)
            for i, (f, atoms) in enumerate(CASES) for sem in ("finite", "lasso")}


@pytest.mark.parametrize("backend", SOLVERS)
@pytest.mark.parametrize("semantics", ["finite", "lasso"])
def test_incremental_session_matches_brute_force(backend, semantics, expected):
    for i, (f, atoms) in enumerate(CASES):
        want = expected[(i, semantics)]
        with BMCSession([("phi", f)], types={a: "bool" for a in atoms},
                        semantics=semantics, backend=backend) as s:
            for k, w in enumerate(want):
                r = s.check(k)
                assert r.status == ("sat" if w else "unsat"), (f, k, r.reason)
                if w:
                    assert len(r.trace) == k + 1
                    assert all(set(st) == set(atoms) for st in r.trace)
                    assert evaluate(f, r.trace, semantics), (f, r.trace)
                else:
                    assert r.core == ["phi"]


@pytest.mark.parametrize("backend", SOLVERS)
def test_bounded_check_one_shot_matches_brute_force(backend, expected):
    rng = random.Random(5)
    for i, (f, atoms) in enumerate(CASES[:12]):
        sem = rng.choice(["finite", "lasso"])
        want = expected[(i, sem)]
        k = rng.randrange(len(want))
        r = bounded_check(f, k, semantics=sem, backend=backend,
                          types={a: "bool" for a in atoms})
        assert r.status == ("sat" if want[k] else "unsat")
        if want[k]:
            assert evaluate(f, r.trace, sem)
