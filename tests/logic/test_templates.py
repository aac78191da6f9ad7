"""The encoder's step and boundary templates give exactly the terms of the direct encoding.

A backend with templates converts one generic instant once and instantiates
it per K by native substitution (``Encoder.templates``).  Here the templates
are instantiated by pySMT's own substitution and compared, term for term
(pySMT hash-conses: equal terms are the same node), with what
``Encoder.extend`` / ``Encoder.boundary`` build instant by instant, on the
ground-truth formulas and on random mixed ones (primes, ints, enumerations).
The sessions' answers with and without templates are compared per K too.
"""
from __future__ import annotations

import random

import pytest
from logic_cases import COLOR, EXAMPLES, random_formula
from pysmt.environment import Environment

from rimmp_fm import available_backends, evaluate
from rimmp_fm.lang.text_api import parse_groups
from rimmp_fm.logic.bmc import BMCSession
from rimmp_fm.logic.encode import Encoder, Group, resolve_groups
from rimmp_fm.logic.types import IntType

SOLVERS = [b for b in ("z3", "cvc5", "yices") if b in available_backends()]
_ARITH = ["x' > x", "x' = x + 1", "x <= 2", "n' = n + 1", "n = 3", "x'' <= x", "x + n > 1/2",
          "e = red", "e' != e", "m' = m - 1"]


def _cases():
    for ex in EXAMPLES:
        yield ex.name, [Group("g", ex.formula)], ex.types
    rng = random.Random(12)
    for i in range(25):
        f = random_formula(rng, size=rng.randint(2, 7))
        yield (f"random {i}", [Group("f", f), Group("a", rng.choice(_ARITH)),
                               Group("s", f"G (last | {rng.choice(_ARITH)})")],
               {"n": "int", "e": COLOR, "m": IntType(0, 4), "x": "real"})


CASES = list(_cases())


def _parsed(groups, types):
    return resolve_groups(parse_groups(groups, types), types)


@pytest.mark.parametrize("semantics", ["finite", "lasso"])
@pytest.mark.parametrize("name,formula,types", CASES, ids=[c[0] for c in CASES])
def test_templates_instantiate_to_the_direct_encoding(name, formula, types, semantics):
    groups, types = _parsed(formula, types)
    env = Environment()
    direct = Encoder(env, groups, types, semantics)
    templated = Encoder(env, groups, types, semantics)
    t = templated.templates()
    sub = env.substituter.substitute
    m = env.formula_manager
    K = 5
    direct_out = direct.extend(K)
    for k in range(K):
        real = t.actuals(direct, t.step_keys, k)
        assert sub(t.step, dict(zip(t.step_placeholders, real))) is m.And(direct._step(k)), k
    for k in range(K + 1):
        real = t.actuals(direct, t.boundary_keys, k)
        assert sub(t.boundary, dict(zip(t.boundary_placeholders, real))) \
            is m.And(direct.boundary(k)), k
    # the templated encoder asks for the same symbols and domain constraints
    domains, steps = templated.extend_instances(K)
    # exactly: what extend() returns is the domain constraints plus the steps
    direct_steps = {c for k in range(K) for c in direct._step(k)}
    assert set(domains) == set(direct_out) - direct_steps
    assert [tuple(s) for s in steps] == [t.actuals(direct, t.step_keys, k) for k in range(K)]
    for g in range(len(groups)):
        assert templated.group_literal(g) is direct.group_literal(g)


@pytest.mark.parametrize("backend", SOLVERS)
@pytest.mark.parametrize("incremental", [True, False])
@pytest.mark.parametrize("name,formula,types", CASES[::3], ids=[c[0] for c in CASES[::3]])
def test_sessions_with_and_without_templates_agree(name, formula, types, backend,
                                                   incremental):
    groups, types = _parsed(formula, types)
    with BMCSession(groups, types=types, backend=backend, incremental=incremental,
                    timeout=60) as new, \
            BMCSession(groups, types=types, backend=backend, incremental=incremental,
                       templates=False, timeout=60) as old:
        for k in range(6):
            a, b = new.check(k), old.check(k)
            assert a.status == b.status != "unknown", (name, k)
            if a.status == "sat":
                assert all(evaluate(g.formula, a.trace, "finite", types=types) for g in groups)
        assert new._native and not old._native


@pytest.mark.parametrize("backend", SOLVERS)
def test_any_of_selectors_outlive_the_boundary_scope(backend):
    """A selector made during a check stays defined at later K (cvc5 puts the boundary
    in a push/pop scope: a definition inside it would be popped, leaving the selector
    free and the query spuriously sat)."""
    from rimmp_fm.lang.text_api import BMCSession as TextSession
    groups = [("init", "x = 0"), ("step", "G (last | x' = x + 1)"), ("far", "F x >= 100"),
              ("three", "F x = 3")]
    with TextSession(groups, backend=backend, timeout=60) as s:
        far = [s.check(k, only=[0, 1], any_of=[2]).status for k in range(6)]
        either = [s.check(k, only=[0, 1], any_of=[2, 3]).status for k in range(6)]
    assert far == ["unsat"] * 6
    assert either == ["unsat"] * 3 + ["sat"] * 3
