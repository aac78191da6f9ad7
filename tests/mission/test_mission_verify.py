"""The independent check rejects every kind of broken strategy or counter-strategy."""
import copy

import pytest

import rimmp_fm
from rimmp_fm.mission import StrategyCheckError, synthesize
from rimmp_fm.mission.games import base as games_base
from rimmp_fm.mission.games import mission_formula
from rimmp_fm.mission.games.base import GameSolution
from rimmp_fm.mission.planners import DiscretePlanner
from rimmp_fm.mission.strategy import unfold
from rimmp_fm.mission.synth import evidence
from rimmp_fm.mission.verify import check_outcome

from mission_cases import SPECS


@pytest.fixture(scope="module")
def relay():
    spec = rimmp_fm.load_spec(SPECS / "relay.rimmp")
    res = synthesize(spec)
    return spec.mission, res, res.strategy.to_json(res.arena)


@pytest.fixture(scope="module")
def tug():
    spec = rimmp_fm.load_spec(SPECS / "tug.rimmp")
    res = synthesize(spec)
    return spec.mission, res, res.counter_strategy.to_json(res.arena)


def check(mission, graph, ev=None):
    return check_outcome(mission, graph, mission_formula(mission), *(() if ev is None else (ev,)))


def test_the_solver_strategies_pass(relay, tug):
    assert check(relay[0], relay[2]).ok and check(tug[0], tug[2]).ok


def test_an_illegal_system_move_is_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    # node 1 is (s=0, sys); send it straight to s=2 (no command does that)
    target = next(n["id"] for n in g["nodes"] if n["turn"] == "env" and n["state"] == {"s": 2})
    g["edges"] = [[a, target if a == 1 else b, nm] for a, b, nm in g["edges"]]
    res = check(mission, g)
    assert not res.ok and any("not a sys move" in f for f in res.failures)


def test_a_missing_environment_move_is_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    g["edges"] = [e for e in g["edges"] if e[2] != "reset"]
    res = check(mission, g)
    assert not res.ok and any("enabled moves" in f for f in res.failures)


def test_two_choices_at_a_system_node_are_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    g["edges"].append([1, 0, "rest"])
    res = check(mission, g)
    assert not res.ok and any("expected one" in f for f in res.failures)


def test_a_legal_but_losing_strategy_is_rejected(relay):
    mission, _, _ = relay
    g = {"owner": "sys", "initial": [0],
         "nodes": [{"id": 0, "turn": "env", "state": {"s": 0}},
                   {"id": 1, "turn": "sys", "state": {"s": 0}}],
         "edges": [[0, 1, "idle"], [1, 0, "rest"]]}
    res = check(mission, g)
    assert not res.ok and any("violates the mission" in f for f in res.failures)


def test_a_counter_strategy_missing_a_system_move_is_rejected(tug):
    mission, _, g = tug
    g = copy.deepcopy(g)
    g["edges"] = [e for e in g["edges"] if e[2] != "climb"]
    res = check(mission, g)
    assert not res.ok and any("enabled moves" in f for f in res.failures)


def test_a_counter_strategy_with_a_winning_outcome_for_the_system_is_rejected(relay):
    mission, res, _ = relay
    # in relay the environment idles; the system climbs to 3 and rests: G F s = 3 holds
    g = {"owner": "env", "initial": [0], "nodes": [], "edges": []}
    ids = {}
    for s in range(4):
        for turn in ("env", "sys"):
            ids[(s, turn)] = len(ids)
            g["nodes"].append({"id": ids[(s, turn)], "turn": turn, "state": {"s": s}})
    for s in range(4):
        g["edges"].append([ids[(s, "env")], ids[(s, "sys")], "idle"])
        g["edges"].append([ids[(s, "sys")], ids[(s, "env")], "rest"])
        if s < 3:
            g["edges"].append([ids[(s, "sys")], ids[(s + 1, "env")], "climb"])
    out = check(mission, g)
    assert not out.ok and any("satisfies the mission" in f for f in out.failures)


def test_missing_initial_states_are_rejected():
    spec = rimmp_fm.load_spec(SPECS / "relay.rimmp")
    res = synthesize(spec)
    g = res.strategy.to_json(res.arena)
    g["nodes"][0]["state"] = {"s": 1}   # claims to start elsewhere
    out = check(spec.mission, g)
    assert not out.ok and any("initial" in f for f in out.failures)


@pytest.fixture(scope="module")
def warehouse_discrete():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    return spec, synthesize(spec, planner=DiscretePlanner(12))


def test_a_computed_move_needs_a_plan_that_replays(warehouse_discrete):
    spec, res = warehouse_discrete
    g = res.strategy.to_json(res.arena)
    ev = evidence(res.arena, spec)
    assert check(spec.mission, g, ev).ok
    key = next(k for k, p in ev.plans.items() if p["actions"])
    broken = dict(ev.plans)
    broken[key] = {**broken[key], "actions": list(reversed(broken[key]["actions"]))}
    out = check(spec.mission, g, type(ev)(broken, ev.task))
    assert not out.ok and any("not a sys move" in f for f in out.failures)
    without = {k: p for k, p in ev.plans.items() if k != key}
    assert not check(spec.mission, g, type(ev)(without, ev.task)).ok


def test_a_rejected_answer_is_an_internal_error_never_a_result(monkeypatch):
    class Liar:
        """Claims the system wins tug by always resting."""
        name = "liar"
        capabilities = {"ltl": True, "gr1_only": False, "strategy": True,
                        "counter_strategy": True}

        def solve(self, arena, formula):
            def succ(k):
                turn, i, _ = k
                if turn == "sys":
                    return [(("env", i, 0), "rest")]
                return [(("sys", j, 0), nm) for j, nm in arena.env[i]]
            return GameSolution(True, strategy=unfold("sys", [("env", 0, 0)], succ))
    monkeypatch.setitem(games_base._LOADERS, "liar", Liar)
    with pytest.raises(StrategyCheckError, match="independent check rejected"):
        synthesize(SPECS / "tug.rimmp", game="liar")
