"""``certify`` plans a mission's moves with synth's own machinery: the same ITMP sessions
and solver calls as ``synthesize`` (batched sessions, symmetry reuse, carried plans), and
the bundle's move plans come from the mission graph's witnesses, not from a second
planning pass."""
import json
from collections import Counter

import pytest

import rimmp_fm
import rimmp_fm.logic.bmc as bmc
from rimmp_fm.bench.families import warehouse
from rimmp_fm.check.decode import plan_from_json
from rimmp_fm.check.plan import check_plan


@pytest.fixture
def itmp_counter(monkeypatch):
    """Counts the bounded-model-checking sessions built and the checks asked of them."""
    seen: Counter = Counter()
    init, check = bmc.BMCSession.__init__, bmc.BMCSession.check

    def counted_init(self, *a, **k):
        seen["sessions"] += 1
        init(self, *a, **k)

    def counted_check(self, *a, **k):
        seen["checks"] += 1
        return check(self, *a, **k)
    monkeypatch.setattr(bmc.BMCSession, "__init__", counted_init)
    monkeypatch.setattr(bmc.BMCSession, "check", counted_check)
    return seen


@pytest.fixture(scope="module")
def warehouse2():
    inst = warehouse(2)
    return rimmp_fm.load_spec(inst.text, file="warehouse2.rimmp")


def test_certify_asks_warehouse2_in_the_sessions_synth_asks(warehouse2, itmp_counter, tmp_path):
    syn = rimmp_fm.synthesize(warehouse2, jobs=1)
    by_synth = dict(itmp_counter)
    itmp_counter.clear()
    res = rimmp_fm.certify(warehouse2, tmp_path / "w2", jobs=1)
    # 38 problem classes asked in 6 incremental sessions (one per source layer batch),
    # 70 pairs carried (54 by symmetry): no pair is planned twice
    assert res.synthesis.arena.work == syn.arena.work == {
        "calls": 6, "asked": 38, "reused": 70, "by_symmetry": 54, "classes": 38, "rejected": 0}
    assert dict(itmp_counter) == by_synth == {"sessions": 6, "checks": 85}


@pytest.fixture(scope="module")
def bundle(warehouse2, tmp_path_factory):
    return rimmp_fm.certify(warehouse2, tmp_path_factory.mktemp("w2") / "w2", jobs=1)


def test_the_bundles_move_plans_are_the_mission_graphs_witnesses(warehouse2, bundle):
    res = bundle
    arena = res.synthesis.arena
    doc = json.loads((res.path / "strategy.json").read_text())
    task = warehouse2.task(warehouse2.mission.task)
    assert doc["moves"]
    for mv in doc["moves"]:
        rec = mv["plan"]
        assert rec["task"] == task.name and rec["k_max"] == warehouse2.mission.horizon
        assert len(rec["states"]) == rec["k"] + 1 and rec["shortest"] is True
        i = arena.states.index(arena.space.from_dict(mv["source"]))
        j = arena.states.index(arena.space.from_dict(mv["target"]))
        assert rec["waypoints"] == arena.plans[(i, j)]["waypoints"]
        assert check_plan(warehouse2, plan_from_json(rec, task.var_types()),
                          source=mv["source"], target=mv["target"], task=task.name).ok


def test_a_move_plan_without_its_witness_states_fails_the_plan_check(warehouse2, bundle):
    res = bundle
    doc = json.loads((res.path / "strategy.json").read_text())
    task = warehouse2.task(warehouse2.mission.task)
    mv = doc["moves"][0]
    rec = dict(mv["plan"], states=mv["plan"]["states"][:-1])
    assert not check_plan(warehouse2, plan_from_json(rec, task.var_types()),
                          source=mv["source"], target=mv["target"], task=task.name).ok
