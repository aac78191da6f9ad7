"""Random LTL_K formulas with arithmetic temporal terms over small finite domains.

Every variable has a finite domain (bounded ints, booleans, a two-valued
enumeration), so the question "is some trace s0 … sk a model?" can be
answered exactly by enumerating all traces; :func:`brute_force` does that
with the reference evaluator.  The formulas mix primes (``x'``, ``x''``)
with every temporal operator, negative and fractional coefficients, strict
and non-strict comparisons, enumeration comparisons and primed booleans.
"""
from __future__ import annotations

import itertools
from fractions import Fraction as F

from hypothesis import strategies as st

from rimmp_fm import evaluate
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.types import BOOL, EnumType, IntType, RealType

E2 = EnumType("E2", ("p", "q"))

#: name -> (type, every value of the type)
DOMAINS = {
    "x": (IntType(0, 2), (0, 1, 2)),
    "y": (IntType(-1, 0), (-1, 0)),
    "b": (BOOL, (False, True)),
    "e": (E2, ("p", "q")),
}
NUMERIC = ("x", "y")
COEFFS = (F(-2), F(-1), F(-1, 2), F(1, 3), F(1), F(2), F(3, 2))
CONSTS = tuple(F(v) for v in range(-3, 4)) + (F(1, 2), F(-1, 2), F(-5, 3))
SEMANTICS = ("finite", "lasso")


# ------------------------------------------------------------ strategies
def _var(names=NUMERIC, max_primes=2):
    return st.builds(A.Var, st.sampled_from(names), st.integers(0, max_primes))


def _monomial():
    def build(c, v, side):
        if c == 1:
            return v
        return A.Mul(A.Num(c), v) if side else A.Mul(v, A.Num(c))
    return st.builds(build, st.sampled_from(COEFFS), _var(), st.booleans())


@st.composite
def linear_terms(draw):
    t = draw(_monomial())
    for _ in range(draw(st.integers(0, 2))):
        m = draw(_monomial())
        t = draw(st.sampled_from([A.Add(t, m), A.Sub(t, m), A.Add(A.Neg(m), t)]))
    if draw(st.booleans()):
        t = A.Add(t, A.Num(draw(st.sampled_from(CONSTS))))
    return t


@st.composite
def _bare_comparison(draw):
    """``x op c`` with c in the domain of x (= and != to a value outside it are type errors)."""
    v = draw(_var())
    return A.Cmp(draw(st.sampled_from(A.CMP_OPS)), v,
                 A.Num(F(draw(st.sampled_from(DOMAINS[v.name][1])))))


def _enum_comparison():
    other = st.one_of(st.sampled_from([A.Sym("p"), A.Sym("q")]), _var(("e",)))
    return st.builds(A.Cmp, st.sampled_from(["=", "!="]), _var(("e",)), other)


ATOMS = st.one_of(
    st.builds(A.Cmp, st.sampled_from(A.CMP_OPS), linear_terms(),
              st.one_of(linear_terms(), st.builds(A.Num, st.sampled_from(CONSTS)))),
    st.builds(A.Cmp, st.sampled_from(A.CMP_OPS), _var(), _var()),
    _bare_comparison(),
    _enum_comparison(),
    st.builds(A.Prop, st.just("b"), st.integers(0, 2)),
    st.sampled_from([A.TRUE, A.FALSE, A.Last()]),
)


def _extend(sub):
    two = st.tuples(sub, sub)
    return st.one_of(
        st.builds(A.Not, sub), st.builds(A.Next, sub), st.builds(A.Eventually, sub),
        st.builds(A.Always, sub),
        two.map(lambda p: A.And(p)), two.map(lambda p: A.Or(p)),
        *(two.map(lambda p, c=c: c(*p))
          for c in (A.Implies, A.Iff, A.Until, A.Release, A.WeakUntil)))


formulas = st.recursive(ATOMS, _extend, max_leaves=6)


# ------------------------------------------------------------ brute force
def types_of(f) -> dict:
    return {v: DOMAINS[v][0] for v in sorted(A.variables(f))}


def states(names):
    return [dict(zip(names, vals)) for vals in itertools.product(*(DOMAINS[n][1] for n in names))]


def all_traces(n_states: int, names):
    for t in itertools.product(states(names), repeat=n_states):
        yield list(t)


def brute_force(f, semantics: str, k: int):
    """A trace of k+1 states satisfying ``f`` under ``semantics``, or None."""
    names = sorted(A.variables(f))
    return next((t for t in all_traces(k + 1, names) if evaluate(f, t, semantics)), None)


def k_max(f, budget: int = 700, cap: int = 3) -> int:
    """The largest k ≤ cap whose traces (k+1 states) number at most ``budget``."""
    n = len(states(sorted(A.variables(f))))
    k = 0
    while k < cap and n ** (k + 2) <= budget:
        k += 1
    return k


def check_trace(trace, f, semantics: str, k: int, types: dict) -> None:
    """Every variable at every instant, with the Python type of its domain; a model of f."""
    assert trace is not None and len(trace) == k + 1
    for state in trace:
        assert set(state) == set(types), (state, types)
        for name, value in state.items():
            t = types[name]
            if isinstance(t, IntType):
                assert type(value) is int, (name, value)
                assert (t.lo is None or t.lo <= value) and (t.hi is None or value <= t.hi)
            elif isinstance(t, EnumType):
                assert type(value) is str and value in t.values, (name, value)
            elif isinstance(t, RealType):
                assert type(value) is F, (name, value)
            else:
                assert type(value) is bool, (name, value)
    assert evaluate(f, trace, semantics), (f, trace, semantics)
