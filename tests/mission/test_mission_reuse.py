"""Pairs that are the same ITMP problem are asked once; the graph is the per-pair graph.

The mission graph asks ITMP once per class of pairs (frozen variables,
symmetric objects: ``rimmp_fm.mission.reuse``) and carries the answer to the
other members, every carried plan re-checked by the independent plan
checker.  On real input (the warehouse with two objects, and a spec whose
objects are symmetric in the task but told apart by the mission) the graph
must be the one of one ``plan`` per pair: the same moves, refuted pairs,
shortest K and status of every horizon.
"""
import pytest

import rimmp_fm
from rimmp_fm.logic import ast as A
from rimmp_fm.mission.planners import ItmpPlanner
from rimmp_fm.mission.reuse import PlanReuse, ProblemKeys, Symmetry, kleene
from rimmp_fm.mission.synth import mission_arena

from mission_cases import LAMPS, SPECS

pytest.importorskip("rimmp_fm.tmp")


def _horizons(rec: dict) -> list:
    return [(h["k"], h["status"]) for h in rec["horizons"]]


def _same_graph(new, ref) -> None:
    assert new == ref                                   # states, moves, initial, stats
    assert sorted(new.refuted) == sorted(ref.refuted)
    assert sorted(new.unknown) == sorted(ref.unknown) == []
    assert sorted(new.plans) == sorted(ref.plans)
    for key, rec in ref.plans.items():
        assert new.plans[key]["k"] == rec["k"]
        if rec["k"]:
            assert _horizons(new.plans[key]) == _horizons(rec)


def _per_pair(spec):
    return mission_arena(spec, planner=ItmpPlanner("z3", spec.mission.horizon, batches=False,
                                                   reuse=False))


def test_reused_warehouse_graph_is_the_per_pair_plan_graph():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    new = mission_arena(spec)              # the default: batched, answers reused
    ref = _per_pair(spec)
    _same_graph(new, ref)
    w = new.work
    assert w["reused"] > 0 and w["by_symmetry"] > 0 and w["rejected"] == 0
    assert w["asked"] + w["reused"] == new.stats["sent"] == ref.work["asked"]
    assert w["asked"] < ref.work["asked"] and w["calls"] < ref.work["calls"]
    # carried plans carry no states into the arena (the bundle's plan records)
    assert all("states" not in p for p in new.plans.values())


def test_symmetric_objects_the_mission_tells_apart_give_the_per_pair_graph():
    spec = rimmp_fm.load_spec(LAMPS)
    sym = Symmetry.of(spec.task("lamp"), spec.sets)
    assert sym.classes == (("l1", "l2", "l3"),)
    new = mission_arena(spec)
    ref = _per_pair(spec)
    _same_graph(new, ref)
    assert new.stats["unsat"] > 0          # refutations are carried too
    assert new.work["by_symmetry"] > 0 and new.work["rejected"] == 0


def test_an_action_only_one_object_has_breaks_the_symmetry():
    text = LAMPS.replace("  action cool {", "  action flick { pre inside(A) & !lit[l2]  "
                                            "eff lit[l2]' & stay }\n  action cool {")
    spec = rimmp_fm.load_spec(text)
    sym = Symmetry.of(spec.task("lamp"), spec.sets)
    assert sym.classes == (("l1", "l3"),)   # l2 is not interchangeable any more
    assert sym.automorphism({"l1": "l2", "l2": "l1"}) is None
    assert sym.automorphism({"l1": "l3", "l3": "l1"}) is not None


def test_kleene_false_only_when_false_whatever_the_rest():
    pre = A.And((A.Inside("W1"), A.Cmp("=", A.Var("loc[o2]"), A.Sym("W1")),
                 A.Not(A.Prop("busy"))))
    assert kleene(pre, {"loc[o2]": "away"}) is False
    assert kleene(pre, {"loc[o2]": "W1"}) is None          # inside(W1), busy unknown
    assert kleene(pre, {"loc[o2]": "W1", "busy": True}) is False
    assert kleene(A.Or((A.Inside("W1"), A.Prop("busy"))), {"busy": True}) is True


def test_frozen_variables_are_those_no_live_action_can_change():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    keys = ProblemKeys(spec.task("carry"))
    move_o1 = ({"loc[o1]": "W1", "busy": False}, {"loc[o1]": "W3", "busy": False})

    def pair(o2):
        s, t = move_o1
        return dict(s, **{"loc[o2]": o2}), dict(t, **{"loc[o2]": o2})
    # o2 away or already shipped: nothing can touch it, the same problem
    assert keys.frozen_set(*pair("away")) == {"loc[o2]"}
    assert keys.key(*pair("away")) == keys.key(*pair("W4"))
    # o2 on a scanning area could be picked on the way (and must be put back): not frozen
    assert keys.frozen_set(*pair("W2")) == frozenset()
    assert keys.key(*pair("W2")) != keys.key(*pair("away"))


def test_a_carried_plan_the_checker_rejects_is_not_used():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    reuse = PlanReuse(spec, spec.task("carry"))
    s = {"loc[o1]": "W1", "loc[o2]": "away", "busy": False}
    t = {"loc[o1]": "held", "loc[o2]": "away", "busy": True}
    rec = rimmp_fm.plan(spec, source=s, target=t, backend="z3", k_max=12, timeout=120)
    from rimmp_fm.mission.planners import plan_record
    entry = (None, None, plan_record(rec))
    s2, t2 = dict(s, **{"loc[o2]": "W3"}), dict(t, **{"loc[o2]": "W3"})
    key, rs, rt, auto = reuse.classify(s2, t2)
    assert key == reuse.classify(s, t)[0]
    good = reuse.carry(entry, s2, t2, rs, rt, auto)
    assert good is not None and good["status"] == "sat"
    assert all(st["loc[o2]"] == "W3" for st in good["states"])
    bad = (None, None, dict(entry[2], states=[dict(st, busy=not st["busy"])
                                              for st in entry[2]["states"]]))
    assert reuse.carry(bad, s2, t2, rs, rt, auto) is None
    assert reuse.carry((None, None, {"status": "unknown", "plan": {}}), s2, t2, rs, rt,
                       auto) is None


def test_answers_carried_in_two_workers_give_the_serial_graph():
    spec = rimmp_fm.load_spec(LAMPS)
    serial = mission_arena(spec)
    two = mission_arena(spec, jobs=2)        # the carried plans are checked in the workers
    _same_graph(two, serial)
    assert two.work == serial.work and two.work["reused"] > 0


def test_progress_counts_every_sent_pair_once_when_answers_are_reused():
    spec = rimmp_fm.load_spec(LAMPS)
    seen = []
    arena = mission_arena(spec, progress=lambda c: seen.append(None if c is None else dict(c)))
    last = [c for c in seen if c is not None][-1]
    s = arena.summary()
    assert arena.work["reused"] > 0
    assert {k: last.get(k, 0) for k in ("sat", "unsat", "unknown")} == \
        {k: s[k] for k in ("sat", "unsat", "unknown")}
