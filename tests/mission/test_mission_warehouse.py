"""The warehouse of the seed paper: realizable with computed moves (real ITMP calls)."""
import pytest

import rimmp_fm
from rimmp_fm.mission import synthesize
from rimmp_fm.mission.games import get_game, mission_formula
from rimmp_fm.mission.planners import DiscretePlanner, SimplePlan

from mission_cases import SPECS

pytest.importorskip("rimmp_fm.tmp")


@pytest.fixture(scope="module")
def spec():
    return rimmp_fm.load_spec(SPECS / "warehouse.rimmp")


@pytest.fixture(scope="module")
def result(spec):
    return synthesize(spec, jobs=2)


def test_the_warehouse_is_realizable_with_itmp_moves(result):
    assert result.status == "realizable" and result.check.ok
    stats = result.arena.summary()
    assert stats["unknown"] == 0 and stats["sat"] > 0
    assert stats["pruned"] > stats["sent"]


def test_every_planned_strategy_edge_carries_its_plan(result):
    out = result.to_json()
    by_id = {n["id"]: n for n in out["strategy"]["nodes"]}
    planned = [(a, b) for a, b, name in out["strategy"]["edges"] if name == "plan"]
    assert planned
    for a, b in planned:
        plan = out["plans"][f"{a}->{b}"]
        assert plan["status"] == "sat" and plan["actions"]
        assert by_id[a]["turn"] == "sys" and by_id[b]["turn"] == "env"
    assert any(a.startswith("drop(") for p in out["plans"].values() for a in p["actions"])


def test_tulip_agrees_on_the_warehouse_graph(result, spec):
    sol = get_game("tulip").solve(result.arena, mission_formula(spec.mission))
    assert sol.realizable


class Flaky:
    """The discrete planner, but 'unknown' for every pair that ends with o1 in W4."""

    def __init__(self):
        self.inner = DiscretePlanner(12)

    def __call__(self, spec, source, target):
        if target["loc[o1]"] == "W4":
            return SimplePlan("unknown")
        return self.inner(spec, source, target)


def test_unknown_moves_leave_a_realizable_answer_sound(spec):
    res = synthesize(spec, planner=Flaky())
    assert res.status == "realizable" and res.arena.unknown
    assert "unknown" in res.explanation


def test_unknown_moves_turn_an_unrealizable_answer_into_unknown(spec):
    def nothing_known(spec_, source, target):
        return SimplePlan("unknown")
    res = synthesize(spec, planner=nothing_known)
    assert res.status == "unknown" and res.realizable is None
    assert res.graph is None and "unknown" in res.explanation
