"""ITMP (seed Alg. 2): shortest plans on every backend, infeasible tasks with
blame, the warehouse's carry language, unknown answers, worker processes."""
from __future__ import annotations

import pickle
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

import pytest

import rimmp_fm
from rimmp_fm.logic.bmc import BMCResult, BMCSession, bounded_check
from rimmp_fm.tmp import itmp
from rimmp_fm.check.plan import CheckResult, check_plan
from rimmp_fm.tmp.formulas import condition_groups, task_encoding

import cases

BACKENDS = ("z3", "cvc5", "yices")


@pytest.fixture(scope="module")
def zigzag():
    return rimmp_fm.load_spec(cases.ZIGZAG)


@pytest.fixture(scope="module")
def warehouse():
    return rimmp_fm.load_spec(cases.WAREHOUSE)


@pytest.fixture(scope="module")
def zigzag_plans(zigzag):
    return {b: rimmp_fm.plan(zigzag, backend=b) for b in BACKENDS}


def _groups(spec, problem=None, source=None, target=None, task=None):
    task = spec.task(problem.task if problem else task)
    enc = task_encoding(spec, task)
    return list(enc.groups) + condition_groups(enc, problem, source, target), enc.types


@pytest.mark.parametrize("backend", BACKENDS)
def test_zigzag_shortest_plan(zigzag, zigzag_plans, backend):
    res = zigzag_plans[backend]
    assert res.status == "sat" and res.shortest
    K = res.k
    assert len(res.actions) == K and len(res.waypoints) == K + 1 and len(res.tunnels) == K
    assert set(res.actions) == {"move"}
    assert check_plan(zigzag, res, "reach").ok
    assert [h.k for h in res.horizons] == list(range(K + 1))
    assert [h.status for h in res.horizons] == ["unsat"] * K + ["sat"]
    # K - 1 is unsat by an explicit, non-incremental bounded check
    groups, types = _groups(zigzag, zigzag.problem("reach"))
    assert bounded_check(groups, K - 1, backend=backend, types=types).status == "unsat"
    assert bounded_check(groups, K, backend=backend, types=types).status == "sat"


def test_backends_agree_on_the_shortest_k(zigzag_plans):
    assert len({r.k for r in zigzag_plans.values()}) == 1


def test_non_incremental_and_timeout_give_the_same_k(zigzag, zigzag_plans):
    res = rimmp_fm.plan(zigzag, backend="z3", incremental=False, timeout=30)
    assert res.status == "sat" and res.k == zigzag_plans["z3"].k
    assert check_plan(zigzag, res, "reach").ok


def test_tunnels_are_the_shrunk_workspace_cut_by_outer_sides(zigzag, zigzag_plans):
    res = zigzag_plans["z3"]
    for k, t in enumerate(res.tunnels):
        closed = [hp for hp in t.halfplanes if not hp.strict]
        outer = [hp for hp in t.halfplanes if hp.strict]
        assert len(closed) == 4 and len(outer) == len(zigzag.obstacles)
        assert t.contains(res.waypoints[k]) and t.contains(res.waypoints[k + 1])


def test_simple_task_with_a_flag(tmp_path):
    res = rimmp_fm.plan(cases.SIMPLE)
    spec = cases.load(cases.SIMPLE)
    assert res.status == "sat" and res.shortest
    # 'either' (eff n' = 0 | flag') may set the flag while moving: 3 moves, no mark
    assert res.k == 3 and res.actions.count("either") >= 1
    assert res.states[-1]["flag"] is True
    assert check_plan(spec, res, "reach").ok
    # the same from a path: the spec is loaded once and cached
    path = tmp_path / "simple.rimmp"
    path.write_text(cases.SIMPLE)
    assert itmp.as_spec(str(path)) is itmp.as_spec(path)
    assert rimmp_fm.plan(str(path)).k == 3


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("text, needles", [
    (cases.WALLED, ["obstacle wall", "goal inside(dest)"]),
    (cases.GOAL_IN_OBSTACLE, ["obstacle rock", "goal inside(dest)"]),
    (cases.CONTRADICTION, ["require G", "require F"]),
], ids=["walled-off", "goal-in-obstacle", "contradictory-require"])
def test_infeasible_tasks_blame_spec_lines(text, needles, backend):
    res = rimmp_fm.plan(text, backend=backend, minimize=True)
    assert res.status == "unsat" and res.k is None
    assert [h.status for h in res.horizons] == ["unsat"] * (res.k_max + 1)
    lines = {p.line for _, p in res.blame if p is not None}
    assert {cases.line_of(text, n) for n in needles} <= lines
    if text is not cases.WALLED:   # a minimal core is exactly the culprits
        assert lines == {cases.line_of(text, n) for n in needles}
    assert all(": note: " in l for l in res.blame_lines())


def test_core_without_minimising_still_names_the_culprits():
    res = rimmp_fm.plan(cases.CONTRADICTION)
    names = [n for n, _ in res.blame]
    assert "require 1" in names and "require 2" in names


SRC = {"loc[o1]": "W1", "loc[o2]": "away", "busy": False}


@pytest.mark.parametrize("backend", BACKENDS)
def test_warehouse_pick_at_w1_drop_at_w3(warehouse, backend):
    tgt = {"loc[o1]": "W3", "loc[o2]": "away", "busy": False}
    res = rimmp_fm.plan(warehouse, source=SRC, target=tgt, backend=backend)
    assert res.status == "sat" and res.shortest and res.k_max == 12
    acts = res.actions
    assert acts.count("pick(o1,W1)") == 1 and acts.count("drop(o1,W3)") == 1
    assert acts.index("pick(o1,W1)") < acts.index("drop(o1,W3)")
    assert res.waypoints[0] == res.waypoints[-1] == (warehouse.robots[0].start[:2])
    assert check_plan(warehouse, res, None, SRC, tgt, task="carry").ok
    groups, types = _groups(warehouse, None, SRC, tgt, task="carry")
    assert bounded_check(groups, res.k - 1, backend=backend, types=types).status == "unsat"


def test_warehouse_two_objects(warehouse):
    src = {"loc[o1]": "W3", "loc[o2]": "W2", "busy": False}
    tgt = {"loc[o1]": "W3", "loc[o2]": "W4", "busy": False}
    res = rimmp_fm.plan(warehouse, source=src, target=tgt)
    assert res.status == "sat"
    assert "pick(o2,W2)" in res.actions and "drop(o2,W4)" in res.actions
    assert all(s["loc[o1]"] == "W3" for s in res.states)        # the frame rule
    assert check_plan(warehouse, res, None, src, tgt, task="carry").ok


def test_warehouse_same_state_is_the_empty_plan(warehouse):
    res = rimmp_fm.plan(warehouse, source=SRC, target=SRC)
    assert res.status == "sat" and res.k == 0 and res.actions == [] and res.tunnels == []


def test_warehouse_unreachable_target_blames_the_target(warehouse):
    # nothing ever puts an object back on a scanning area
    res = rimmp_fm.plan(warehouse, source={"loc[o1]": "W3"}, target={"loc[o1]": "W1"},
                        k_max=3, minimize=True)
    assert res.status == "unsat"
    assert "target" in [n for n, _ in res.blame]


class _FakeSession:
    """A BMCSession that answers from a script (k -> status), delegating sat."""

    script: dict = {}

    def __init__(self, groups, **kw):
        self.real = BMCSession(groups, **kw)

    def check(self, k, **kw):   # only=, any_of=: the relaxed and the per-target queries
        status = self.script.get(k)
        if status == "unknown":
            return BMCResult("unknown", k, "finite", "z3", reason="timeout (scripted)")
        return self.real.check(k, **kw)

    def close(self):
        self.real.close()


def test_unknown_is_never_unsat(monkeypatch):
    import rimmp_fm.logic.bmc as bmc
    monkeypatch.setattr(bmc, "BMCSession", _FakeSession)
    _FakeSession.script = {1: "unknown"}
    res = rimmp_fm.plan(cases.WALLED)
    assert res.status == "unknown" and res.blame is None and "K = 1" in res.reason
    assert [h.status for h in res.horizons] == ["unsat", "unknown", "unsat", "unsat", "unsat"]
    # a plan found after an unknown K is returned, but not claimed shortest
    res = rimmp_fm.plan(cases.SIMPLE)
    assert res.status == "sat" and res.k == 3 and not res.shortest


def test_a_plan_the_checker_rejects_is_an_internal_error(monkeypatch):
    bad = CheckResult()
    bad.fail(0, "scripted failure")
    monkeypatch.setattr(itmp, "check_plan", lambda *a, **k: bad)
    with pytest.raises(itmp.PlanCheckError, match="scripted failure"):
        rimmp_fm.plan(cases.SIMPLE)


def test_bad_requests(warehouse, zigzag):
    two = cases.SIMPLE + cases.SIMPLE[cases.SIMPLE.index("problem"):].replace("reach", "again")
    with pytest.raises(rimmp_fm.RimmpError, match="several problems"):
        rimmp_fm.plan(two)
    with pytest.raises(rimmp_fm.RimmpError, match="no problem named"):
        rimmp_fm.plan(zigzag, problem="nope")
    with pytest.raises(rimmp_fm.RimmpError, match="k_max"):
        rimmp_fm.plan(zigzag, k_max=-1)
    with pytest.raises(rimmp_fm.RimmpError, match="no problem"):
        rimmp_fm.plan(warehouse)
    with pytest.raises(rimmp_fm.RimmpError):
        rimmp_fm.plan(warehouse, source={"loc[o1]": "nowhere"})


def _plan_in_worker(args):
    spec, source, target = args
    return rimmp_fm.plan(spec, source=source, target=target)


def test_plan_in_worker_processes(warehouse):
    tgt = {"loc[o1]": "W3", "loc[o2]": "away", "busy": False}
    assert pickle.loads(pickle.dumps(warehouse)) == warehouse
    jobs = [(warehouse, SRC, tgt), (str(cases.WAREHOUSE), SRC, SRC)]
    with ProcessPoolExecutor(2, mp_context=get_context("spawn")) as pool:
        out = list(pool.map(_plan_in_worker, jobs))
    assert [r.status for r in out] == ["sat", "sat"] and out[1].k == 0
    assert check_plan(warehouse, out[0], None, SRC, tgt, task="carry").ok
