"""``BMCSession``: incremental = non-incremental, long horizons, groups, bad input."""
from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rimmp_fm import BMCSession, RimmpError, available_backends, bounded_check, evaluate
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.encode import Encoder, Group, resolve_groups
from logic_cases import random_formula

SOLVERS = [b for b in ("z3", "cvc5", "yices") if b in available_backends()]

# arithmetic building blocks for random mixed formulas
_ARITH = ["x' > x", "x' = x + 1", "x <= 2", "x >= 0", "n' = n + 1", "n = 3", "x'' <= x",
          "x + n > 1/2", "n != 1"]


def _mixed(rng: random.Random):
    f = random_formula(rng, size=rng.randint(1, 6))
    atoms = {"a": A.Cmp(">", A.Var("x"), A.Num(1)), "b": A.Prop("b"), "c": None}

    def sub(g):
        if isinstance(g, A.Prop) and g.name == "c":
            from rimmp_fm import parse_formula
            return parse_formula(rng.choice(_ARITH), {"n": "int"})
        if isinstance(g, A.Prop) and g.name == "a":
            return atoms["a"]
        if isinstance(g, (A.Not, A.Next, A.Eventually, A.Always)):
            return type(g)(sub(g.arg))
        if isinstance(g, (A.And, A.Or)):
            return type(g)(tuple(sub(a) for a in g.args))
        if isinstance(g, (A.Implies, A.Iff, A.Until, A.Release, A.WeakUntil)):
            return type(g)(sub(g.left), sub(g.right))
        return g
    return sub(f)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10 ** 9), st.sampled_from(["finite", "lasso"]), st.sampled_from(SOLVERS))
def test_incremental_and_fresh_sessions_agree(seed, semantics, backend):
    rng = random.Random(seed)
    f = _mixed(rng)
    types = {"n": "int"}
    with BMCSession(f, types=types, semantics=semantics, backend=backend) as inc, \
            BMCSession(f, types=types, semantics=semantics, backend=backend,
                       incremental=False) as fresh:
        for k in range(7):
            a, b = inc.check(k), fresh.check(k)
            assert a.status == b.status, (f, k)
            for r in (a, b):
                if r.status == "sat":
                    assert evaluate(f, r.trace, semantics), (f, r.trace)
        assert inc.solver.n_checks == 7  # one solver for the whole deepening


def test_a_smaller_bound_starts_over():
    with BMCSession("F (x > 2) & x = 0 & G (last | x' = x + 1)", backend="z3") as s:
        assert [s.check(k).status for k in (5, 2, 3, 1, 4)] == \
            ["sat", "unsat", "sat", "unsat", "sat"]
        assert s.check(4).status == "sat"  # the same bound again


def test_two_hundred_instants_without_recursion_errors():
    f = "G (a -> F b) & (!b U (b & X a)) & G F c & G (last | x' = x + 1) & x = 0 & F x >= 150"
    r = bounded_check(f, 200)
    assert r.status == "sat" and len(r.trace) == 201 and evaluate(f, r.trace)
    deep = A.Prop("a")  # 800 nested temporal operators
    for _ in range(400):
        deep = A.Until(A.Prop("b"), A.Next(deep))
    r = bounded_check(deep, 20, semantics="lasso")
    assert r.status == "sat" and evaluate(deep, r.trace, "lasso")


def test_encoding_is_linear_in_the_bound():
    groups, types = resolve_groups([Group("g", A.Always(A.Eventually(A.Until(
        A.Prop("a"), A.And((A.Prop("b"), A.Next(A.Prop("a"))))))))])
    from pysmt.environment import Environment
    sizes = []
    for K in (10, 20, 40):
        enc = Encoder(Environment(), groups, types)
        sizes.append(len(enc.extend(K)) + len(enc.boundary(K)))
    assert sizes[2] - sizes[1] == 2 * (sizes[1] - sizes[0])


def test_shared_subformulas_get_one_literal():
    a_u_b = A.Until(A.Prop("a"), A.Prop("b"))
    groups, types = resolve_groups([Group("g", A.And((a_u_b, A.Not(A.Until(A.Prop("a"),
                                                                        A.Prop("b"))))))])
    from pysmt.environment import Environment
    enc = Encoder(Environment(), groups, types)
    assert sum(isinstance(n, A.Until) for n in enc.nodes) == 1
    assert bounded_check(groups[0].formula, 3).status == "unsat"


def test_groups_from_texts_asts_mappings_and_origins():
    r = bounded_check({"init": "x = 0", "goal": A.Cmp(">", A.Var("x"), A.Num(1))}, 0)
    assert r.status == "unsat" and set(r.core) == {"init", "goal"}
    r = bounded_check([("p", "a", "here"), ("q", "!a", "there")], 0)
    assert r.core_origins and set(r.core_origins) == {"here", "there"}


def test_types_are_inferred_across_groups_and_traces_list_every_variable():
    s = BMCSession([("one", "a"), ("two", "x > 1")], types={"unused": "int"})
    assert set(s.types) == {"a", "x", "unused"}
    r = s.check(1)
    assert all(set(st) == {"a", "x", "unused"} for st in r.trace)
    s.close()


@pytest.mark.parametrize("call, message", [
    (lambda: BMCSession("a", backend="nosuch"), "unknown backend 'nosuch'"),
    (lambda: BMCSession("a", semantics="omega"), "unknown semantics"),
    (lambda: bounded_check("a", -1), "k must be an integer"),
    (lambda: bounded_check("a", True), "k must be an integer"),
    (lambda: bounded_check([("g", "a"), ("g", "b")], 0), "two formula groups are named 'g'"),
    (lambda: bounded_check([], 0), "nothing to check"),
    (lambda: bounded_check(A.Stay(), 0), "grounded"),
    (lambda: bounded_check("a", 0, timeout=-1), "timeout must be a positive"),
    (lambda: bounded_check("x > 1 & x", 0), "boolean"),
])
def test_bad_input(call, message):
    with pytest.raises(RimmpError, match=message):
        call()
