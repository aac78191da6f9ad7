"""One ITMP session per source (``plan_targets``) gives the answers of one ``plan`` per pair.

The mission graph built with batched calls must be the graph of today's
per-pair construction: the same moves, the same refuted pairs, and for every
computed move a plan of the same shortest K with the same status at every
horizon (the plan itself is a witness and may differ).
"""
import pytest

import rimmp_fm
from rimmp_fm.mission.planners import ItmpPlanner, PlanBatch, Targets, plan_record
from rimmp_fm.mission.synth import mission_arena

from mission_cases import SPECS

pytest.importorskip("rimmp_fm.tmp")
from rimmp_fm.tmp.itmp import plan, plan_targets  # noqa: E402


def _one_object(text: str) -> str:
    return (text.replace("{o1, o2}", "{o1}").replace(" & loc[o2] = away", "")
            .replace("          & G (loc[o2] in {W1, W2} -> F loc[o2] in {W3, W4})\n", ""))


def _horizons(rec: dict) -> list:
    return [(h["k"], h["status"]) for h in rec["horizons"]]


def test_batched_mission_graph_is_the_per_pair_graph():
    spec = rimmp_fm.load_spec(_one_object((SPECS / "warehouse.rimmp").read_text()))
    h = spec.mission.horizon
    batched = mission_arena(spec, planner=ItmpPlanner("z3", h, batches=True, reuse=False))
    pairwise = mission_arena(spec, planner=ItmpPlanner("z3", h, batches=False, reuse=False))
    assert batched == pairwise
    assert sorted(batched.refuted) == sorted(pairwise.refuted)
    assert sorted(batched.plans) == sorted(pairwise.plans)
    for key, rec in pairwise.plans.items():
        assert batched.plans[key]["k"] == rec["k"]
        if rec["k"]:
            assert _horizons(batched.plans[key]) == _horizons(rec)


def test_plan_targets_answers_like_plan_for_each_pair():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    source = {"loc[o1]": "W1", "loc[o2]": "W2", "busy": False}
    targets = [{"loc[o1]": "W3", "loc[o2]": "W3", "busy": False},   # too far for horizon 12
               {"loc[o1]": "held", "loc[o2]": "W2", "busy": True},
               {"loc[o1]": "W4", "loc[o2]": "W2", "busy": False},
               {"loc[o1]": "W1", "loc[o2]": "held", "busy": True}]
    many = plan_targets(spec, source, targets, backend="z3", k_max=12, timeout=120)
    assert len(many) == len(targets)
    for t, got in zip(targets, many):
        want = plan(spec, source=source, target=t, backend="z3", k_max=12, timeout=120)
        assert (got.status, got.k) == (want.status, want.k)
        assert [(x.k, x.status) for x in got.horizons] == [(x.k, x.status) for x in want.horizons]
        if got.status == "sat":
            assert got.shortest and got.check.ok
    assert [r.status for r in many] == ["unsat", "sat", "sat", "sat"]


def test_batched_planner_answers_plain_records_in_target_order():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    source = {"loc[o1]": "away", "loc[o2]": "W1", "busy": False}
    targets = ({"loc[o1]": "away", "loc[o2]": "held", "busy": True},
               {"loc[o1]": "away", "loc[o2]": "W1", "busy": True})
    out = ItmpPlanner("z3", 12)(spec, source, Targets(targets))
    assert isinstance(out, PlanBatch) and len(out) == 2
    rec = plan_record(out)
    assert rec["status"] == "batch"
    assert [r["status"] for r in rec["records"]] == ["sat", "unsat"]
    assert "pick(o2,W1)" in rec["records"][0]["plan"]["actions"]


def test_horizons_below_the_relaxation_distance_are_skipped_with_the_same_answers():
    from rimmp_fm.mission.relax import Relaxation
    from rimmp_fm.mission.states import StateSpace
    from rimmp_fm.tmp.itmp import SKIPPED
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    space = StateSpace.of(spec.mission.variables)
    rel = Relaxation.of(spec.task(spec.mission.task), space, 12)
    source = {"loc[o1]": "W1", "loc[o2]": "W2", "busy": False}
    dist = rel.distances(space.from_dict(source))
    targets = [{"loc[o1]": "W3", "loc[o2]": "W2", "busy": False},
               {"loc[o1]": "W3", "loc[o2]": "W4", "busy": False}]
    lower = [dist[space.from_dict(t)] for t in targets]
    assert lower == [2, 4]
    free = plan_targets(spec, source, targets, backend="z3", k_max=12, timeout=120)
    bounded = plan_targets(spec, source, targets, backend="z3", k_max=12, timeout=120,
                           lower=lower)
    for a, b, low in zip(free, bounded, lower):
        assert (a.status, a.k) == (b.status, b.k) and b.status == "sat" and b.check.ok
        assert [(h.k, h.status) for h in a.horizons] == [(h.k, h.status) for h in b.horizons]
        assert [h.reason for h in b.horizons[:low]] == [SKIPPED] * low
