"""Attacks on the LTL_K core that once gave a wrong or no answer, kept as regressions.

* a variable whose name is that of an encoder literal (``G$1``) was the same
  pySMT symbol as the literal: a wrong "unsat";
* deep terms and formulas (a sum of 1,000 terms, a 2,000-deep ``X`` chain)
  raised RecursionError (hashing the AST, ``linearize``, the type checker,
  the Spot bridge) and came back "unknown";
* ``evaluate`` crashed on the empty conjunction/disjunction, ``to_spot``
  printed them as ``()``;
* a huge timeout (``inf``, 1e300) made every backend refuse to start:
  "unknown" for a trivially satisfiable query;
* z3 models depended on what the process had asked z3 before (pySMT's z3
  wrapper shares z3's global context), so the same query gave different traces;
* a variable with ``primes=-1`` (an AST built by hand) was the free symbol
  ``x@-1`` in the encoding and the last state in the evaluator.

Plus the properties every answer must have: unsat cores are unsat on their
own and name their origins; failures and timeouts are "unknown", never
"unsat"; the smtlib backend never decides.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from fractions import Fraction as F

import pytest
from hypothesis import HealthCheck, given, reject, settings
from hypothesis import strategies as st

from rimmp_fm import BMCSession, SpecError, available_backends, bounded_check, evaluate
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.linear import linearize
from rimmp_fm.solvers import BackendInfo, register_backend, unregister_backend
from rimmp_fm.solvers.base import CAPABILITIES, BaseSession, SolverResult
from arith_cases import SEMANTICS, formulas, types_of

SOLVERS = [b for b in ("z3", "cvc5", "yices") if b in available_backends()]


@pytest.fixture(params=SOLVERS)
def backend(request):
    return request.param


# ------------------------------------------------------------ names
@pytest.mark.parametrize("name", ["G$1", "G$1$0", "grp$0", "bound$0", "X$0", "a@0", "U$2@1"])
def test_variables_never_share_a_symbol_with_encoder_literals(backend, name):
    # G$1 & !G p: node 1 is the G, whose literal at 0 used to be the symbol "G$1@0",
    # which is also the state variable G$1 at instant 0
    f = A.And((A.Prop(name), A.Not(A.Always(A.Prop("p")))))
    for k in (0, 1):
        r = bounded_check(f, k, backend=backend)
        assert r.status == "sat", (name, k, r.reason)
        assert evaluate(f, r.trace)
    g = A.And((A.Prop(name), A.Not(A.Prop(name))))
    assert bounded_check([("g", g)], 1, backend=backend).core == ["g"]


# ------------------------------------------------------------ deep input
def _sum(n: int, left_deep: bool = True):
    t = A.Var("x0")
    for i in range(1, n):
        v = A.Var(f"x{i % 7}", i % 2)
        t = A.Add(t, v) if left_deep else A.Sub(v, t)
    return t


def test_linearize_is_not_recursive():
    lf = linearize(_sum(20000))
    assert dict(lf.coeffs)[("x0", 0)] == 20000 // 14 + 1 and lf.const == 0
    lf = linearize(_sum(5001, left_deep=False))  # x1' - (x2 - (x3' - …)): alternating signs
    assert sum(abs(c) for _, c in lf.coeffs) == 5001


def test_a_sum_of_a_thousand_terms(backend):
    f = A.Cmp(">", _sum(1000), A.Num(F(5)))
    g = A.And((f, A.Always(A.Cmp("<=", A.Var("x3"), A.Num(F(-1))))))
    r = bounded_check(g, 1, backend=backend)
    assert r.status == "sat", r.reason
    assert evaluate(g, r.trace)
    assert bounded_check(A.And((f, A.Cmp("<", _sum(1000), A.Num(F(5))))), 0,
                         backend=backend).status == "unsat"


def test_a_two_thousand_deep_next_chain():
    deep = A.Prop("a")
    for _ in range(2000):
        deep = A.Next(deep)
    f = A.And((A.Not(deep), A.Always(A.Prop("b"))))
    assert bounded_check(f, 1).status == "unsat"  # weak next: X^2000 a holds
    r = bounded_check(f, 1, semantics="lasso")    # on the loop X^2000 a is a at K
    assert r.status == "sat" and evaluate(f, r.trace, "lasso") and not r.trace[1]["a"]
    limit = sys.getrecursionlimit()
    with BMCSession(f, semantics="lasso") as s:
        assert s.check(2).status == "sat"
    assert sys.getrecursionlimit() == limit


def test_deep_formulas_cross_the_spot_bridge():
    spot = pytest.importorskip("spot")
    from rimmp_fm.logic.spot_bridge import from_spot, to_spot
    deep = A.Prop("a")
    for i in range(3000):
        deep = A.Next(deep) if i % 3 else A.Until(A.Prop("b"), deep)
    back = from_spot(spot.formula(to_spot(deep)))
    n = 0
    while not isinstance(back, A.Prop):
        back = back.arg if isinstance(back, A.Next) else back.right
        n += 1
    assert n == 3000


# ------------------------------------------------------------ empty connectives
def test_empty_conjunction_and_disjunction():
    for f, value in ((A.And(()), True), (A.Or(()), False), (A.Not(A.And(())), False),
                     (A.Always(A.Or(())), False), (A.Eventually(A.And(())), True)):
        for sem in SEMANTICS:
            assert evaluate(f, [{}, {}], sem) is value
            assert bounded_check(f, 1, semantics=sem).status == ("sat" if value else "unsat")


def test_empty_connectives_in_spot():
    spot = pytest.importorskip("spot")
    from rimmp_fm.logic.spot_bridge import to_spot
    assert spot.formula(to_spot(A.And((A.Prop("a"), A.And(()))))) == spot.formula("a")
    assert spot.formula(to_spot(A.Or((A.Prop("a"), A.Or(()))))) == spot.formula("a")


# ------------------------------------------------------------ timeouts and failures
@pytest.mark.parametrize("timeout", [float("inf"), 1e300, 1e9])
def test_a_huge_timeout_means_no_limit(backend, timeout):
    r = bounded_check("a & x > 1", 1, backend=backend, timeout=timeout)
    assert r.status == "sat", r.reason


def _pigeons(n: int) -> str:
    holes = [f"({' | '.join(f'p{p}h{h}' for h in range(n))})" for p in range(n + 1)]
    pairs = [f"!(p{p}h{h} & p{q}h{h})" for h in range(n) for p in range(n + 1)
             for q in range(p + 1, n + 1)]
    return " & ".join(holes + pairs)


@pytest.mark.parametrize("solver", [b for b in ("z3", "cvc5") if b in SOLVERS])
def test_a_timeout_is_unknown_with_its_reason(solver):
    r = bounded_check(_pigeons(12), 0, backend=solver, timeout=0.2)
    assert r.status == "unknown" and r.reason, r  # (it is unsat, but not in 0.2 s)
    assert r.trace is None and r.core is None


class _Flaky(BaseSession):
    """A backend that answers "unsat" unless something goes wrong (it always does)."""

    name = "flaky"
    capabilities = CAPABILITIES["z3"]
    fail_in = "check"

    def __init__(self, env, logic, timeout=None, fail_in="check"):
        super().__init__(env, logic, timeout)
        self.fail_in = fail_in
        if fail_in == "start":
            raise OSError("no such binary")

    def _add(self, formula):
        if self.fail_in == "add":
            raise MemoryError("out of memory")

    def _check(self, assumptions, label):
        if self.fail_in == "check":
            raise RuntimeError("segmentation fault")
        return SolverResult("unsat", core=list(assumptions))

    def _values(self, symbols):
        return {}


@pytest.fixture
def flaky():
    register_backend(BackendInfo("flaky", "test double", CAPABILITIES["z3"], "-",
                                 lambda: _Flaky))
    yield "flaky"
    unregister_backend("flaky")


@pytest.mark.parametrize("fail_in", ["start", "add", "check"])
def test_backend_failures_are_unknown_never_unsat(flaky, fail_in):
    for incremental in (True, False):
        with BMCSession("a", backend=flaky, incremental=incremental,
                        backend_options={"fail_in": fail_in}) as s:
            for k in (0, 2, 1):
                r = s.check(k)
                assert r.status == "unknown" and r.reason and r.core is None, (fail_in, r)


def test_a_killed_solver_process_is_unknown_and_the_session_recovers():
    if "yices" not in SOLVERS:
        pytest.skip("yices is not installed")
    with BMCSession("x = 0 & G (last | x' = x + 1) & F x >= 2", backend="yices") as s:
        assert s.check(1).status == "unsat"
        s.solver.solver.solver.kill()
        s.solver.solver.solver.wait()
        r = s.check(2)
        assert r.status == "unknown" and "yices" in r.reason
        r = s.check(2)  # a fresh solver
        assert r.status == "sat" and [st["x"] for st in r.trace] == [0, 1, 2]


def test_the_smtlib_backend_never_decides(tmp_path):
    for f, k in (("a & !a", 0), ("a", 0), ("x > 1 & G (x' > x)", 2)):
        for sem in SEMANTICS:
            r = bounded_check(f, k, semantics=sem, backend="smtlib", smt2_dir=tmp_path)
            assert r.status == "unknown" and r.trace is None and r.core is None
            assert r.reason.startswith("not solved")


# ------------------------------------------------------------ unsat cores
@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.filter_too_much])
@given(st.lists(formulas, min_size=2, max_size=4), st.sampled_from(SEMANTICS),
       st.sampled_from(SOLVERS), st.integers(0, 3), st.booleans())
def test_unsat_cores_are_unsat_alone_and_name_their_origins(fs, semantics, backend, k,
                                                             incremental):
    groups = [(f"g{i}", f, ("line", i)) for i, f in enumerate(fs)]
    types = types_of(A.And(tuple(fs)))
    try:
        with BMCSession(groups, types=types, semantics=semantics, backend=backend,
                        incremental=incremental) as s:
            if incremental:
                s.check(3 - k)  # some history before the bound that counts
            r = s.check(k)
    except SpecError:
        reject()
    if not r.unsat:
        return
    assert r.core is not None
    chosen = [g for g in groups if g[0] in r.core]
    assert r.core == [g[0] for g in chosen]
    assert r.core_origins == [g[2] for g in chosen]
    alone = bounded_check(chosen or [("true", A.TRUE)], k, semantics=semantics,
                          backend=backend, types=types)
    assert alone.status == "unsat", (r.core, groups)


# ------------------------------------------------------------ determinism
QUERY = ("G (a | b | c) & G (a -> X !a) & F (b & c) & G (x' >= x) & x = 0 "
         "& G (a -> x' = x + 1) & F x > 2 & G (y < x | b)")
TYPES = {"y": "int"}


def _noise(backend):
    for i in range(6):
        bounded_check(f"q > {i} & x < q & G (x' != x) & F (y = x + q)", 3, backend=backend,
                      types={"x": "int"})
        bounded_check("G F a & F !b & G (c | X a)", i % 4, backend=backend)


def _traces(backend):
    one = bounded_check(QUERY, 5, backend=backend, types=TYPES).trace
    with BMCSession(QUERY, types=TYPES, backend=backend) as s:
        inc = [s.check(k).trace for k in (5, 2, 6, 6)]
    return one, inc


def test_the_same_query_gives_the_same_trace_whatever_came_before(backend):
    first = _traces(backend)
    _noise(backend)
    assert _traces(backend) == first
    assert first[0] is not None and evaluate(QUERY, first[0], types=TYPES)


_CHILD = """
import json, sys
from rimmp_fm import bounded_check
out = {}
for backend in sys.argv[2:]:
    r = bounded_check(sys.argv[1], 5, types={"y": "int"}, backend=backend)
    out[backend] = [{k: str(v) for k, v in s.items()} for s in r.trace]
print(json.dumps(out))
"""


def test_the_same_query_gives_the_same_trace_in_a_fresh_process():
    here = {}
    for backend in SOLVERS:
        _noise(backend)
        trace = bounded_check(QUERY, 5, backend=backend, types=TYPES).trace
        here[backend] = [{k: str(v) for k, v in s.items()} for s in trace]
    out = subprocess.run([sys.executable, "-c", _CHILD, QUERY, *SOLVERS], capture_output=True,
                         text=True, check=True,
                         env=dict(os.environ, PYTHONHASHSEED="17")).stdout
    assert json.loads(out) == here


# ------------------------------------------------------------ malformed ASTs
@pytest.mark.parametrize("node", [A.Cmp("=", A.Var("x", -1), A.Num(F(5))), A.Prop("b", -1)])
def test_negative_primes_are_rejected_not_read_as_free_symbols(node):
    # x with primes=-1 used to be the unconstrained symbol x@-1 (bounded_check: "sat")
    # and trace[-1], the last state, in the evaluator
    from rimmp_fm import RimmpError
    with pytest.raises(RimmpError, match="primes=-1"):
        bounded_check(node, 1)
    with pytest.raises(RimmpError, match="primes=-1"):
        evaluate(node, [{"x": 0, "b": True}, {"x": 5, "b": False}])


def test_an_encoder_failure_is_an_error_not_a_solver_unknown(monkeypatch):
    from rimmp_fm.logic import bmc

    def broken(*args, **kwargs):
        raise TypeError("bug in the encoder")
    monkeypatch.setattr(bmc, "Encoder", broken)
    with pytest.raises(TypeError, match="bug in the encoder"):
        bounded_check("a", 0)


def test_an_int_with_one_bound_is_checked_against_that_bound_only():
    from rimmp_fm import SpecError, bounded_check
    from rimmp_fm.logic.types import IntType
    assert bounded_check("n = 2", 0, types={"n": IntType(lo=0)}).status == "sat"
    assert str(IntType(hi=3)) == "..3"
    with pytest.raises(SpecError, match="outside the domain"):
        bounded_check("n = -1", 0, types={"n": IntType(lo=0)})
