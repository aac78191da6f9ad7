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
from rimmp_fm.check.strategy import check_outcome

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


def test_strategy_failures_are_check_failures_coded_by_the_part_of_the_check(relay):
    # one failure type for the plan checker, the strategy checker and the audit
    from rimmp_fm.status import CheckFailure
    mission, _, g = relay
    g = copy.deepcopy(g)
    target = next(n["id"] for n in g["nodes"] if n["turn"] == "env" and n["state"] == {"s": 2})
    g["edges"] = [[a, target if a == 1 else b, nm] for a, b, nm in g["edges"]]
    g["initial"] = []
    res = check(mission, g)
    assert not res.ok and all(isinstance(f, CheckFailure) for f in res.failures)
    codes = {f.code for f in res.failures}
    assert {"move", "initial"} <= codes <= {"shape", "move", "initial", "evidence", "objective"}


def test_an_illegal_system_move_is_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    # node 1 is (s=0, sys); send it straight to s=2 (no command does that)
    target = next(n["id"] for n in g["nodes"] if n["turn"] == "env" and n["state"] == {"s": 2})
    g["edges"] = [[a, target if a == 1 else b, nm] for a, b, nm in g["edges"]]
    res = check(mission, g)
    assert not res.ok and any("not a sys move" in str(f) for f in res.failures)


def test_a_missing_environment_move_is_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    g["edges"] = [e for e in g["edges"] if e[2] != "reset"]
    res = check(mission, g)
    assert not res.ok and any("enabled moves" in str(f) for f in res.failures)


def test_two_choices_at_a_system_node_are_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    g["edges"].append([1, 0, "rest"])
    res = check(mission, g)
    assert not res.ok and any("expected one" in str(f) for f in res.failures)


def test_a_legal_but_losing_strategy_is_rejected(relay):
    mission, _, _ = relay
    g = {"owner": "sys", "initial": [0],
         "nodes": [{"id": 0, "turn": "env", "state": {"s": 0}},
                   {"id": 1, "turn": "sys", "state": {"s": 0}}],
         "edges": [[0, 1, "idle"], [1, 0, "rest"]]}
    res = check(mission, g)
    assert not res.ok and any("violates the mission" in str(f) for f in res.failures)


def test_a_counter_strategy_missing_a_system_move_is_rejected(tug):
    mission, _, g = tug
    g = copy.deepcopy(g)
    g["edges"] = [e for e in g["edges"] if e[2] != "climb"]
    res = check(mission, g)
    assert not res.ok and any("enabled moves" in str(f) for f in res.failures)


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
    assert not out.ok and any("satisfies the mission" in str(f) for f in out.failures)


def test_missing_initial_states_are_rejected():
    spec = rimmp_fm.load_spec(SPECS / "relay.rimmp")
    res = synthesize(spec)
    g = res.strategy.to_json(res.arena)
    g["nodes"][0]["state"] = {"s": 1}   # claims to start elsewhere
    out = check(spec.mission, g)
    assert not out.ok and any("initial" in str(f) for f in out.failures)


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
    assert not out.ok and any("not a sys move" in str(f) for f in out.failures)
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


# ------------------------------------------------------------ hand-made wrong answers
def _mission(body):
    from mission_cases import abstract_spec
    return rimmp_fm.load_spec(abstract_spec(body)).mission


def _graph(owner, nodes, edges, initial=(0,)):
    """An outcome graph from [(turn, state)] and [(a, b, name)]."""
    return {"owner": owner, "initial": list(initial),
            "nodes": [{"id": i, "turn": t, "state": dict(s)} for i, (t, s) in enumerate(nodes)],
            "edges": [list(e) for e in edges]}


#: realizable: after one round the environment is stuck (x = 1), a win for the system
STUCK_ENV = ("var x : 0..1\ninit x = 0\nsystem { s: true -> x' = 1 }\n"
             "environment { e: x = 0 -> x' = 0 }\nguarantee false")


def test_a_node_whose_turn_is_neither_player_is_rejected():
    mission = _mission(STUCK_ENV)
    assert synthesize(mission).realizable
    # a "counter-strategy" in which the system moves twice in a row at node 2
    g = _graph("env", [("env", {"x": 0}), ("sys", {"x": 0}), ("both", {"x": 1}),
                       ("sys", {"x": 1})],
               [(0, 1, "e"), (1, 2, "s"), (2, 3, "s"), (3, 2, "s")])
    out = check(mission, g)
    assert not out.ok and any("neither" in str(f) for f in out.failures)


def test_a_value_of_the_wrong_type_is_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    for n in g["nodes"]:   # 1 == True in Python; a certificate must still say 1
        if n["state"]["s"] == 1:
            n["state"]["s"] = True
    out = check(mission, g)
    assert not out.ok and any("not a valuation" in str(f) for f in out.failures)


GUARDED = ("var x : 0..2\nvar b : bool\ninit x = 0 & !b\n"
           "system { up: x < 1 -> x' = x + 1\n flip: true -> (b' <-> !b)\n rest: true -> true }\n"
           "environment { idle: true -> true }\nguarantee G F x = 2")


def test_a_move_whose_guard_is_false_is_rejected():
    mission = _mission(GUARDED)
    assert not synthesize(mission).realizable
    e, s = "env", "sys"
    x = lambda v, b=False: {"x": v, "b": b}  # noqa: E731
    g = _graph("sys", [(e, x(0)), (s, x(0)), (e, x(1)), (s, x(1)), (e, x(2)), (s, x(2))],
               [(0, 1, "idle"), (1, 2, "up"), (2, 3, "idle"), (3, 4, "up"),   # x = 1: guard false
                (4, 5, "idle"), (5, 4, "rest")])
    out = check(mission, g)
    assert not out.ok and any("edge 3->4 'up': not a sys move" in str(f) for f in out.failures)


def test_a_move_that_breaks_the_frame_rule_is_rejected():
    mission = _mission(GUARDED)
    e, s = "env", "sys"
    x = lambda v, b=False: {"x": v, "b": b}  # noqa: E731
    # flip primes only b, so x must keep its value
    g = _graph("sys", [(e, x(0)), (s, x(0)), (e, x(2, True)), (s, x(2, True))],
               [(0, 1, "idle"), (1, 2, "flip"), (2, 3, "idle"), (3, 2, "rest")])
    out = check(mission, g)
    assert not out.ok and any("edge 1->2 'flip': not a sys move" in str(f) for f in out.failures)


def test_swapped_system_edges_are_rejected(relay):
    mission, _, g = relay
    g = copy.deepcopy(g)
    by_id = {n["id"]: n for n in g["nodes"]}
    climbs = [k for k, (a, b, nm) in enumerate(g["edges"]) if nm == "climb"]
    assert len(climbs) >= 2
    i, j = climbs[0], climbs[-1]
    g["edges"][i][1], g["edges"][j][1] = g["edges"][j][1], g["edges"][i][1]
    assert by_id[g["edges"][i][1]]["state"] != by_id[g["edges"][j][1]]["state"]
    out = check(mission, g)
    assert not out.ok and any("not a sys move" in str(f) for f in out.failures)


def test_the_initial_state_is_the_first_letter():
    mission = _mission("var x : 0..1\ninit x = 0\nsystem { go: true -> x' = 1 }\n"
                       "environment { idle: true -> true }\nguarantee x = 1")
    assert not synthesize(mission).realizable
    g = _graph("sys", [("env", {"x": 0}), ("sys", {"x": 0}), ("env", {"x": 1}),
                       ("sys", {"x": 1})],
               [(0, 1, "idle"), (1, 2, "go"), (2, 3, "idle"), (3, 2, "go")])
    out = check(mission, g)
    assert not out.ok and any("violates the mission" in str(f) for f in out.failures)


def test_next_reads_the_system_turn_state_after_the_environment_move():
    body = ("var x : 0..1\ninit x = 0\nsystem { go: true -> x' = 1\n rest: true -> true }\n"
            "environment { %s }\nguarantee X x = 1")
    lazy = _mission(body % "idle: true -> true")
    assert not synthesize(lazy).realizable   # the system moves only at the third letter
    g = _graph("sys", [("env", {"x": 0}), ("sys", {"x": 0}), ("env", {"x": 1}),
                       ("sys", {"x": 1})],
               [(0, 1, "idle"), (1, 2, "go"), (2, 3, "idle"), (3, 2, "rest")])
    assert not check(lazy, g).ok
    helpful = _mission(body % "bump: true -> x' = 1")
    assert synthesize(helpful).realizable
    g = _graph("sys", [("env", {"x": 0}), ("sys", {"x": 1}), ("env", {"x": 1})],
               [(0, 1, "bump"), (1, 2, "rest"), (2, 1, "bump")])
    assert check(helpful, g).ok


def test_a_counter_strategy_must_start_in_an_initial_state(tug):
    mission, _, g = tug
    g = copy.deepcopy(g)
    start = next(n for n in g["nodes"] if n["id"] == g["initial"][0])
    other = next(n for n in g["nodes"] if n["turn"] == "env" and n["state"] != start["state"])
    g["initial"] = [other["id"]]
    out = check(mission, g)
    assert not out.ok and any("initial" in str(f) for f in out.failures)


def test_a_dead_end_of_the_owner_or_a_false_dead_end_of_the_opponent_is_rejected(relay, tug):
    mission, _, g = relay
    sys_node = next(n["id"] for n in g["nodes"] if n["turn"] == "sys")
    g2 = copy.deepcopy(g)
    g2["edges"] = [e for e in g2["edges"] if e[0] != sys_node]
    assert not check(mission, g2).ok   # the strategy gives up where it has moves
    env_node = next(n["id"] for n in g["nodes"] if n["turn"] == "env")
    g3 = copy.deepcopy(g)
    g3["edges"] = [e for e in g3["edges"] if e[0] != env_node]
    out = check(mission, g3)   # the environment is not stuck there
    assert not out.ok and any("enabled moves" in str(f) for f in out.failures)
    mission, _, g = tug
    sys_node = next(n["id"] for n in g["nodes"] if n["turn"] == "sys")
    g4 = copy.deepcopy(g)
    g4["edges"] = [e for e in g4["edges"] if e[0] != sys_node]
    out = check(mission, g4)   # nor is the system in tug
    assert not out.ok and any("enabled moves" in str(f) for f in out.failures)


def test_a_correct_hand_made_counter_strategy_is_accepted():
    mission = _mission("var x : 0..1\ninit x = 0\n"
                       "system { go: true -> x' = 1\n rest: true -> true }\n"
                       "environment { down: true -> x' = 0 }\nguarantee F G x = 1")
    assert not synthesize(mission).realizable
    g = _graph("env", [("env", {"x": 0}), ("sys", {"x": 0}), ("env", {"x": 1})],
               [(0, 1, "down"), (1, 2, "go"), (1, 0, "rest"), (2, 1, "down")])
    assert check(mission, g).ok


# ------------------------------------------------------------ counter-strategies, computed moves
def _shuttle(extra: str = "", guarantee: str = "G F lit"):
    from mission_cases import SHUTTLE
    text = SHUTTLE.replace("region A ", extra + "region A ").replace("guarantee G F lit",
                                                                       f"guarantee {guarantee}")
    return rimmp_fm.load_spec(text)


def test_a_counter_strategy_over_wrongly_pruned_moves_is_rejected(monkeypatch):
    """If the relaxation pruned a pair that has a plan, the arena lacks a system move and
    the environment 'wins'; the check replays the task itself and refuses that answer."""
    from rimmp_fm.mission.relax import Relaxation
    spec = _shuttle()
    assert synthesize(spec, planner=DiscretePlanner(6)).realizable
    monkeypatch.setattr(Relaxation, "distances", lambda self, source: {source: 0})
    with pytest.raises(StrategyCheckError, match="no ITMP answer"):
        synthesize(spec, planner=DiscretePlanner(6))


def test_a_counter_strategy_over_itmp_moves_is_checked_complete():
    # B lies inside an obstacle: the relaxation keeps the pair !lit -> lit, ITMP refutes it
    spec = _shuttle("obstacle block box(7.5, 0, 10, 2.5)\n", "F lit")
    res = synthesize(spec)
    assert res.status == "unrealizable" and res.check.ok
    ev = evidence(res.arena, spec)
    assert ev.refuted and res.arena.refuted
    assert [{"lit": False}, {"lit": True}] in res.to_json()["unsat_pairs"]
    g = res.counter_strategy.to_json(res.arena)
    assert check(spec.mission, g, ev).ok
    for broken in (type(ev)(ev.plans, ev.task, frozenset(), ev.k_max),   # an unasked pair
                   type(ev)(ev.plans, ev.task)):                          # no UNSAT answers
        out = check(spec.mission, g, broken)
        assert not out.ok and any("ITMP answer" in str(f) for f in out.failures)
