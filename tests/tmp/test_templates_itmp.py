"""ITMP with the encoder's native templates answers as the direct encoding does.

The real queries of the generated families (zigzag corridors, a random
polygonal world, a carry task): the per-K statuses of a session that
instantiates templates by native substitution equal those of a session that
builds and converts every instant's pySMT terms, up to the first sat K; the
plan ITMP returns (templates by default) is accepted by the independent
checker.
"""
from __future__ import annotations

import pytest

from rimmp_fm import available_backends
from rimmp_fm.bench import families
from rimmp_fm.lang.load import load_spec
from rimmp_fm.logic.bmc import BMCSession
from rimmp_fm.tmp import plan
from rimmp_fm.tmp.formulas import condition_groups, task_encoding
from rimmp_fm.tmp.itmp import resolve

SOLVERS = [b for b in ("z3", "cvc5", "yices") if b in available_backends()]
INSTANCES = [families.zigzag(3), families.random_world(6), families.carry(1)]


@pytest.mark.parametrize("backend", SOLVERS)
@pytest.mark.parametrize("inst", INSTANCES, ids=lambda i: i.name)
def test_templated_and_direct_sessions_agree_at_every_k(inst, backend):
    spec = load_spec(inst.text)
    prob, task = resolve(spec, None, None, None)
    enc = task_encoding(spec, task)
    groups = list(enc.groups) + condition_groups(enc, prob, None, None)
    with BMCSession(groups, types=enc.types, backend=backend, timeout=120) as new, \
            BMCSession(groups, types=enc.types, backend=backend, templates=False,
                       timeout=120) as old:
        for k in range(prob.horizon + 1):
            a, b = new.check(k), old.check(k)
            assert a.status == b.status != "unknown", k
            if a.status == "sat":
                break
        assert new._native and not old._native
    res = plan(spec, backend=backend, timeout=120)
    assert res.status == a.status
    if res.status == "sat":
        assert res.k == k and res.shortest and res.check.ok
