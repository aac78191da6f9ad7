"""Arithmetic temporal terms under both semantics: every backend against exhaustive enumeration.

The formulas of :mod:`arith_cases` (primes inside X/U/R/W/F/G, bounded ints,
a two-valued enumeration, primed booleans, negative and fractional
coefficients, strict and non-strict comparisons) have finite domains, so a
"sat" answer is checked by evaluating its trace and an "unsat" answer by
enumerating every trace of k+1 states.  One-shot ``bounded_check`` and
incremental sessions with non-monotonic bounds (``check(3), check(1),
check(5), check(5)``) must give the same, exact answers.
"""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, reject, settings
from hypothesis import strategies as st

from rimmp_fm import (BMCSession, SpecError, available_backends, bounded_check, evaluate,
                      parse_formula)
from arith_cases import (SEMANTICS, brute_force, check_trace, formulas, k_max, types_of)

SOLVERS = [b for b in ("z3", "cvc5", "yices") if b in available_backends()]
SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                      HealthCheck.filter_too_much])


def _answer_is_exact(r, f, semantics, k, types):
    assert r.status in ("sat", "unsat"), (f, k, r.reason)
    if r.sat:
        check_trace(r.trace, f, semantics, k, types)
    else:
        assert brute_force(f, semantics, k) is None, (f, semantics, k, "wrongly unsat")


@settings(max_examples=40, **SETTINGS)
@given(formulas, st.sampled_from(SEMANTICS))
def test_one_shot_z3_is_exact(f, semantics):
    types = types_of(f)
    try:
        results = [bounded_check(f, k, semantics=semantics, types=types)
                   for k in range(k_max(f) + 1)]
    except SpecError:  # e.g. x = 5 with x : 0..2
        reject()
    for k, r in enumerate(results):
        _answer_is_exact(r, f, semantics, k, types)


@settings(max_examples=20, **SETTINGS)
@given(formulas, st.sampled_from(SEMANTICS), st.sampled_from(SOLVERS))
def test_every_backend_is_exact(f, semantics, backend):
    types = types_of(f)
    try:
        results = [bounded_check(f, k, semantics=semantics, backend=backend, types=types)
                   for k in range(k_max(f) + 1)]
    except SpecError:
        reject()
    for k, r in enumerate(results):
        _answer_is_exact(r, f, semantics, k, types)


@settings(max_examples=20, **SETTINGS)
@given(formulas, st.sampled_from(SEMANTICS), st.sampled_from(SOLVERS),
       st.lists(st.integers(0, 5), min_size=2, max_size=6))
def test_sessions_with_non_monotonic_bounds_agree_with_one_shot_checks(f, semantics, backend,
                                                                        bounds):
    types = types_of(f)
    try:
        session = BMCSession(f, types=types, semantics=semantics, backend=backend)
    except SpecError:
        reject()
    fresh: dict[int, str] = {}
    with session:
        for k in bounds + [bounds[-1]]:  # the last bound twice
            r = session.check(k)
            if k not in fresh:
                fresh[k] = bounded_check(f, k, semantics=semantics, backend=backend,
                                         types=types).status
            assert r.status == fresh[k], (f, bounds, k, r.reason)
            if r.sat:
                check_trace(r.trace, f, semantics, k, types)
            elif k <= k_max(f):
                assert brute_force(f, semantics, k) is None, (f, semantics, k)


# ------------------------------------------------------------ hand-checked cases
X = {"x": "int"}


HAND_CHECKED = [
    # x' at K is x at K: a strict increase can never hold at the last instant / on the loop
    ("G (x' > x)", X, 3, "unsat", "unsat"),
    ("G (x' >= x) & F (x' > x)", X, 2, "sat", "sat"),
    ("x = 0 & F (x'' = x + 2)", X, 0, "unsat", "unsat"),
    ("x = 0 & F (x'' = x + 2)", X, 1, "sat", "sat"),   # x'' at 0 is x at 1 (clamped)
    # (x' = x) U (y > 3): the until may end at K, where x' = x holds vacuously
    ("(x' = x U y > 3) & G (x' != x | last) & y < 3 & X (y < 3 & X y > 3)", X, 2,
     "unsat", "unsat"),
    ("(x' = x U y > 3) & y < 3 & X y > 3", X, 1, "sat", "sat"),
    # R / W at the boundary K: b holds up to K, the releaser never came
    ("(x > 5 R x' = x + 1) & x = 0", X, 2, "unsat", "unsat"),
    ("(x > 5 W x' = x + 1) & x = 0 & G x < 3", X, 2, "sat", "sat"),
    ("(x < 5 W x' = x + 1) & G x = 0", X, 2, "sat", "sat"),
    # primes inside X under lasso: x' at K is x at K (the loop)
    ("X X (x' = x + 1)", X, 2, "unsat", "unsat"),
    ("X (x' = x + 1)", X, 2, "sat", "sat"),
    ("X X X (x = 4) & X X (x' = 4) & x'' = 3", X, 2, "unsat", "unsat"),
    ("X X X (x = 4) & X X (x' = 4) & x'' = 3", X, 3, "sat", "sat"),
    # weak vs strong next under negation
    ("!X !(x > 0) & G (x <= 0)", X, 1, "unsat", "unsat"),
    ("!X !(x > 0) & x <= 0", X, 0, "unsat", "unsat"),
    ("!X !(x > 0)", X, 0, "unsat", "sat"),
    ("!G !last", {}, 2, "sat", "unsat"),
    ("X last", {}, 1, "sat", "unsat"),
    ("last", {}, 0, "sat", "unsat"),
    ("!(a U b) & F b & !a", {}, 2, "sat", "sat"),
    ("!(a U b) & b", {}, 0, "unsat", "unsat"),
    # negative rationals, strict vs non-strict
    ("r = -1/3 & r' < r & X (r > -1/3 - 1/1000000)", {}, 1, "sat", "sat"),
    ("r <= -1/3 & r >= -1/3 & r != -2/6", {}, 0, "unsat", "unsat"),
    ("n < -1/2 & n > -3/2", X | {"n": "int"}, 0, "sat", "sat"),
    ("n < -1/2 & n > -1", X | {"n": "int"}, 0, "unsat", "unsat"),
]


@pytest.mark.parametrize("backend", SOLVERS)
def test_hand_checked_statuses(backend):
    for formula, types, k, finite, lasso in HAND_CHECKED:
        for semantics, want in (("finite", finite), ("lasso", lasso)):
            r = bounded_check(formula, k, semantics=semantics, backend=backend, types=types)
            assert r.status == want, (formula, semantics, r.reason)
            if r.sat:
                assert evaluate(formula, r.trace, semantics, types=types)


@pytest.mark.parametrize("backend", SOLVERS)
def test_bounded_ints_and_enumerations_in_comparisons(backend):
    from logic_cases import COLOR
    from rimmp_fm.logic.types import IntType
    types = {"c": COLOR, "d": COLOR, "n": IntType(-2, 1)}
    cases = [("G (c' != c | last) & c = red & X X c = red", 2, "sat", "unsat"),
             ("G (c' != c) & c = red", 2, "unsat", "unsat"),
             ("G (n' = n - 1 | last) & n = 1", 3, "sat", "unsat"),
             ("G (n' = n - 1 | last) & n = 1", 4, "unsat", "unsat"),
             ("G (n' < n | n = -2) & n = 1 & F (d = c' & d = blue)", 3, "sat", "sat"),
             ("c != d & c != d' & d != d' & G (d' = d)", 1, "unsat", "unsat")]
    for formula, k, finite, lasso in cases:
        for semantics, want in (("finite", finite), ("lasso", lasso)):
            r = bounded_check(formula, k, semantics=semantics, backend=backend, types=types)
            assert r.status == want, (formula, semantics)
            if r.sat:
                check_trace(r.trace, parse_formula(formula, types), semantics, k, types)
