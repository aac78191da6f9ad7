"""ITMP's relaxed pre-pass: horizons UNSAT even without the obstacles are answered by the
obstacle-free query alone, recorded UNSAT with that reason, and change no answer."""
from __future__ import annotations

import rimmp_fm
from rimmp_fm.bench.families import zigzag
from rimmp_fm.tmp.itmp import RELAXED


def test_the_relaxed_horizons_are_unsat_and_the_answer_is_the_full_deepenings():
    text = zigzag(3).text
    fast = rimmp_fm.plan(text)
    full = rimmp_fm.plan(text, incremental=False)   # every K asked in full, no pre-pass
    relaxed = [h for h in fast.horizons if h.reason == RELAXED]
    assert relaxed and [h.k for h in relaxed] == list(range(len(relaxed)))
    assert all(h.status == "unsat" for h in relaxed)
    assert all(h.reason != RELAXED for h in full.horizons)
    assert fast.status == full.status == "sat" and fast.k == full.k and fast.shortest
    assert [(h.k, h.status) for h in fast.horizons] == [(h.k, h.status) for h in full.horizons]
    assert fast.check.ok and full.check.ok


def test_a_spec_without_obstacles_has_no_relaxed_horizons():
    text = "\n".join(line for line in zigzag(3).text.splitlines()
                     if not line.startswith("obstacle "))
    res = rimmp_fm.plan(text)
    assert res.status == "sat" and all(h.reason != RELAXED for h in res.horizons)


def test_no_plan_within_the_horizon_is_blamed_on_groups_of_the_relaxed_cores_too():
    text = zigzag(3).text
    k = rimmp_fm.plan(text).k
    res = rimmp_fm.plan(text, k_max=k - 1)
    assert res.status == "unsat" and res.blame
    assert any(h.reason == RELAXED for h in res.horizons)
    assert len(res.horizons) == k


def test_a_check_without_the_model_answers_the_same_status_with_no_trace():
    with rimmp_fm.BMCSession("x = 0 & G (x' <= x + 1) & F x = 3", types={"x": "int"}) as s:
        bare = s.check(3, model=False)
        full = s.check(3)
    assert bare.status == full.status == "sat"
    assert bare.trace is None
    assert full.trace is not None and [st["x"] for st in full.trace][:1] == [0]
    assert any(st["x"] == 3 for st in full.trace)
