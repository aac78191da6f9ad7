"""One conformance suite, rerun per SMT backend, so every backend meets the same contract
(as dd's ``tests/common.py`` does for its BDD backends).

Arithmetic temporal terms (reals and ints, strict and non-strict, primes,
``x''`` clamping at K), enumerations, bounded integers, booleans: known
statuses from the ground-truth table, witnesses checked with the reference
evaluator; the session interface itself; unsat cores over named groups.
"""
from __future__ import annotations

import pytest

from rimmp_fm import BMCSession, bounded_check, evaluate
from rimmp_fm.solvers import (CAPABILITIES, PROVERS, SolverSession, available_backends,
                              open_session)
from logic_cases import EXAMPLES
from unsat_specs import CORRIDOR

SOLVERS = [b for b in ("z3", "cvc5", "yices") if b in available_backends()]


@pytest.fixture(params=SOLVERS)
def backend(request):
    return request.param


# ------------------------------------------------------------ formulas
@pytest.mark.parametrize("semantics", ["finite", "lasso"])
@pytest.mark.parametrize("ex", EXAMPLES, ids=lambda e: e.name)
def test_ground_truth_statuses(backend, ex, semantics):
    r = bounded_check(ex.formula, ex.k, semantics=semantics, backend=backend, types=ex.types)
    assert r.status == getattr(ex, semantics), r.reason
    if r.status == "sat":
        assert len(r.trace) == ex.k + 1
        assert evaluate(ex.formula, r.trace, semantics, types=ex.types)


def test_trace_values_are_exact_python_values(backend):
    from fractions import Fraction
    from logic_cases import COLOR
    from rimmp_fm.logic.types import IntType
    r = bounded_check("x = 1/3 & n = -2 & c = blue & b & m >= 6", 1, backend=backend,
                      types={"n": "int", "c": COLOR, "m": IntType(5, 9), "unused": "real"})
    assert r.status == "sat"
    s0 = r.trace[0]
    assert s0["x"] == Fraction(1, 3) and type(s0["x"]) is Fraction
    assert s0["n"] == -2 and type(s0["n"]) is int
    assert s0["c"] == "blue" and s0["b"] is True
    assert 6 <= s0["m"] <= 9 and type(s0["m"]) is int
    assert set(r.trace[1]) == {"x", "n", "c", "b", "m", "unused"}
    assert all(type(st["unused"]) is Fraction for st in r.trace)


def test_incremental_deepening_finds_the_first_bound(backend):
    from fractions import Fraction
    with BMCSession([("init", "x = 0"), ("step", "G (last | x' = x + 1/2)"),
                     ("goal", "F x >= 3")], backend=backend) as s:
        statuses = [s.check(k).status for k in range(8)]
        assert statuses == ["unsat"] * 6 + ["sat", "sat"]
        assert [st["x"] for st in s.model_trace()] == [Fraction(i, 2) for i in range(8)]


def test_unsat_cores_name_the_groups(backend):
    groups = [("init", "x = 0", "line 1"), ("free", "G (y > 0)", "line 2"),
              ("slow", "G (last | x' <= x + 1)", "line 3"), ("goal", "F x >= 5", "line 4")]
    r = bounded_check(groups, 3, backend=backend)
    assert r.status == "unsat"
    assert r.core is not None and set(r.core) <= {"init", "slow", "goal"}
    assert r.core_origins == [{"init": "line 1", "slow": "line 3", "goal": "line 4"}[n]
                              for n in r.core]
    core = [g for g in groups if g[0] in r.core]
    assert bounded_check(core, 3, backend=backend).status == "unsat"


# ------------------------------------------------------------ the session interface
def test_session_protocol_and_capabilities(backend):
    from pysmt.environment import Environment
    from pysmt.typing import BOOL, REAL
    env = Environment()
    m = env.formula_manager
    x, a, b = m.Symbol("x", REAL), m.Symbol("a", BOOL), m.Symbol("b", BOOL)
    s = open_session(backend, env, "QF_LRA")
    try:
        assert isinstance(s, SolverSession) and s.capabilities == CAPABILITIES[backend]
        s.add(m.Implies(a, m.GT(x, m.Real(1))))
        s.add(m.Implies(b, m.LT(x, m.Real(0))))
        r = s.check([a, b])
        assert r.status == "unsat" and set(r.core) == {a, b}
        assert r.stats["assertions"] == 2 and r.stats["seconds"] >= 0
        r = s.check([a])
        assert r.status == "sat" and r.core is None
        vals = s.values([x])
        assert vals[x].constant_value() > 1
        s.add(m.LT(x, m.Real(1)))  # incremental: assert after a check
        assert s.check([a]).status == "unsat" and s.check([]).status == "sat"
    finally:
        s.close()
        s.close()  # idempotent


def test_sessions_never_touch_pysmts_global_environment(backend, tmp_path):
    import pysmt.environment as penv
    before = set(penv.get_env().formula_manager.get_all_symbols())
    depth = len(penv.ENVIRONMENTS_STACK)
    with BMCSession([("g", "x = 0 & G (last | x' = x + 1) & F (x >= 2 & b)")], backend=backend,
                    smt2_dir=tmp_path) as s:
        assert [s.check(k).status for k in range(3)] == ["unsat", "unsat", "sat"]
        assert s.env is not penv.get_env()
        assert any(sym.symbol_name() == "x@2" for sym in s.env.formula_manager.get_all_symbols())
    assert set(penv.get_env().formula_manager.get_all_symbols()) == before
    assert len(penv.ENVIRONMENTS_STACK) == depth


def test_z3_statistics_only_when_asked_for():
    from pysmt.environment import Environment
    from pysmt.typing import REAL
    if "z3" not in SOLVERS:
        pytest.skip("z3 is not installed")
    for asked in (False, True):
        env = Environment()
        m = env.formula_manager
        x = m.Symbol("x", REAL)
        with open_session("z3", env, "QF_LRA", statistics=asked) as s:
            s.add(m.GT(x, m.Real(1)))
            r = s.check([])
        assert r.status == "sat"
        assert ("solver" in r.stats) == asked
        if asked:
            assert r.stats["solver"] and all(isinstance(v, (int, float))
                                             for v in r.stats["solver"].values())


# ------------------------------------------------------------ certifying producers


@pytest.fixture(params=[p for p, info in PROVERS.items() if info.capabilities.proves_unsat])
def prover(request):
    return request.param


def test_a_prover_certifies_every_unsat_k_and_never_a_sat_one(prover):
    """A producer that declares proves_unsat: on the core's own query of each K, in
    order in one session, "unsat" with a certificate the core accepts below the
    shortest plan, and no certificate at all from the first satisfiable K on."""
    from rimmp_fm import load_spec, plan
    from rimmp_fm.check.unsat import check_unsat
    from rimmp_fm.check.unsat_encode import encode
    from rimmp_fm.solvers import open_prover
    spec = load_spec(CORRIDOR)
    shortest = plan(spec, problem="reach", backend=SOLVERS[0] if SOLVERS else "z3").k
    assert shortest and shortest > 1
    session = open_prover(prover)
    for k in range(shortest + 2):
        q = encode(spec, k, "reach")
        got = session.prove(q, 120.0)
        if k < shortest:
            assert got.status == "unsat" and check_unsat(got.certificate, q).ok, k
        else:
            assert got.status == "sat" and got.certificate is None, k
