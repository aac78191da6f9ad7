"""The reference evaluator: the ground-truth table, a second reading of the definitions, errors."""
from __future__ import annotations

import random
from fractions import Fraction as F

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rimmp_fm import RimmpError, evaluate, parse_formula
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.semantics import TraceError
from logic_cases import EXAMPLES, random_formula, random_trace
from literal_semantics import sat as _sat


# ------------------------------------------------------------ ground truth
@pytest.mark.parametrize("ex", [e for e in EXAMPLES if e.good or e.bad], ids=lambda e: e.name)
def test_examples_good_and_bad_witnesses(ex):
    f = parse_formula(ex.formula, ex.types)
    for sem_choice, trace in ex.good:
        for sem in ("finite", "lasso") if sem_choice == "both" else (sem_choice,):
            assert evaluate(f, trace, sem), (sem, trace)
    for sem_choice, trace in ex.bad:
        for sem in ("finite", "lasso") if sem_choice == "both" else (sem_choice,):
            assert not evaluate(f, trace, sem), (sem, trace)


def test_weak_next_last_and_strong_next():
    t = [{"a": True}, {"a": False}]
    assert evaluate("X a", t, position=1) and not evaluate("X a", t)
    assert evaluate("last", t, position=1) and not evaluate("last", t, position=0)
    assert not evaluate("!X !a", t, position=1)  # strong next fails at K
    assert evaluate("!X !a", t, "lasso", position=1) is False  # a is false on the loop
    assert not any(evaluate("last", t, "lasso", position=k) for k in range(2))
    assert evaluate("X X X a", [{"a": True}], "lasso")


def test_primes_clamp_at_the_last_instant():
    t = [{"x": 1}, {"x": 2}, {"x": F(7, 2)}]
    assert evaluate("x' = 2 & x'' = 7/2", t)
    assert evaluate("X X (x' = x & x'' = x)", t)
    assert evaluate("X (x'' = 7/2)", t, "lasso")


def test_enumeration_values_compare_by_name():
    from logic_cases import COLOR
    t = [{"c": "red", "d": "red"}, {"c": "blue", "d": "red"}]
    types = {"c": COLOR, "d": COLOR}
    assert evaluate("c = red & c = d & X (c != d & c = blue)", t, types=types)


# ------------------------------------------------------------ a second reading
def test_evaluator_matches_the_definitions_read_literally():
    rng = random.Random(7)
    for _ in range(1500):
        f = random_formula(rng, size=rng.randint(0, 7))
        tr = random_trace(rng, rng.randint(1, 5))
        for sem in ("finite", "lasso"):
            want = [_sat(f, tr, k, sem == "lasso") for k in range(len(tr))]
            got = [evaluate(f, tr, sem, position=k) for k in range(len(tr))]
            assert got == want, (f, tr, sem)


formulas = st.builds(lambda seed, size: random_formula(random.Random(seed), size=size),
                     st.integers(0, 10 ** 9), st.integers(0, 6))
traces = st.builds(lambda seed, n: random_trace(random.Random(seed), n),
                   st.integers(0, 10 ** 9), st.integers(1, 6))


@settings(max_examples=150, deadline=None)
@given(formulas, traces, st.sampled_from(["finite", "lasso"]))
def test_position_is_the_suffix(f, tr, sem):
    for k in range(len(tr)):
        assert evaluate(f, tr, sem, position=k) == evaluate(f, tr[k:], sem)


@settings(max_examples=150, deadline=None)
@given(formulas, formulas, traces, st.sampled_from(["finite", "lasso"]))
def test_dualities(f, g, tr, sem):
    ev = lambda h: evaluate(h, tr, sem)  # noqa: E731
    assert ev(A.Always(f)) == ev(A.Not(A.Eventually(A.Not(f))))
    assert ev(A.Release(f, g)) == ev(A.Not(A.Until(A.Not(f), A.Not(g))))
    assert ev(A.WeakUntil(f, g)) == ev(A.Or((A.Until(f, g), A.Always(f))))
    assert ev(A.Eventually(f)) == ev(A.Until(A.TRUE, f))
    assert ev(A.Last()) == ev(A.Next(A.FALSE))
    strong = ev(A.Not(A.Next(A.Not(f))))
    if sem == "lasso":  # on infinite words X is self-dual
        assert strong == ev(A.Next(f))
    elif len(tr) == 1:  # no successor: weak next true, strong next false
        assert ev(A.Next(f)) and not strong


# ------------------------------------------------------------ long and deep
def test_long_traces_and_deep_formulas_do_not_recurse():
    n = 20000
    tr = [{"a": i % 3 == 0, "b": i == n - 1, "x": i} for i in range(n)]
    assert evaluate("G (a -> F b) & (!b U b) & G (last | x' = x + 1)", tr)
    deep = A.Prop("b")
    for _ in range(5000):
        deep = A.Next(deep)
    assert evaluate(deep, tr[:10]) and evaluate(deep, tr[:10], "lasso") is False


# ------------------------------------------------------------ bad input
@pytest.mark.parametrize("formula, trace, message", [
    ("a", [{"b": True}], "no value for variable 'a'"),
    ("x > 1", [{"x": 1.5}], "floats are not exact"),
    ("x > 1", [{"x": True}], "is numeric"),
    ("a", [{"a": 1}], "used as a boolean"),
    ("a", [], "empty"),
    ("x > 1", [{"x": "red"}], "mixes an enumeration value"),
    ("a", [["a"]], "not a mapping"),
])
def test_bad_traces_raise_trace_errors(formula, trace, message):
    with pytest.raises(TraceError, match=message) as e:
        evaluate(formula, trace)
    assert isinstance(e.value, RimmpError) and isinstance(e.value, ValueError)


def test_bad_semantics_and_positions():
    with pytest.raises(RimmpError, match="unknown semantics"):
        evaluate("a", [{"a": True}], "infinite")
    with pytest.raises(RimmpError, match="outside the trace"):
        evaluate("a", [{"a": True}], position=1)
    with pytest.raises(RimmpError, match="ground"):
        evaluate(A.Stay(), [{"px": 0, "py": 0}])
