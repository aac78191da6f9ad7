"""The strategy checker enumerates successors through the primed variables only
(the frame rule fixes the rest): the same successor sets as trying every
valuation, and it still rejects a move that breaks the frame rule."""
from __future__ import annotations

import itertools

import pytest

import rimmp_fm
from rimmp_fm.check import moves as M
from rimmp_fm.check import strategy as S

SPEC = """
spec frames
mission {
  var s : 0..6
  var b : bool
  var c : {red, green}
  init s = 0 & !b & c = red
  system {
    up: s < 6 -> s' = s + 1
    clear: b -> !b'
    raise: !b -> b'
    either: s > 1 -> (s' = 0 & c' = green) | b'
    rest: true -> true
  }
  environment {
    knock: s = 6 -> s' = 0 | s' = 3
    paint(k in {red, green}): true -> c' = k
    idle: true -> true
  }
  guarantee G F s = 6
}
"""


@pytest.fixture(scope="module")
def mission():
    return rimmp_fm.load_spec(SPEC).mission


def _quadratic(moves, cmds, s):
    """The definition: every valuation s2 with guard, effect and frame rule."""
    return {M._key(s2) for c in cmds for s2 in moves.all if moves.legal(c, s, s2)}


def test_primed_enumeration_gives_the_same_successors_as_every_valuation(mission):
    moves = M.Moves(mission.variables)
    assert len(moves.all) == 7 * 2 * 2
    for cmds in (tuple(mission.system), tuple(mission.environment)):
        for s in moves.all:
            assert moves.successors(cmds, s) == _quadratic(moves, cmds, s), s


def test_a_disjunctive_effect_lets_every_primed_variable_change(mission):
    moves = M.Moves(mission.variables)
    either = next(c for c in mission.system if c.name == "either")
    got = {M._key(s2) for s2 in moves.command_successors(either, {"s": 2, "b": False,
                                                                   "c": "red"})}
    # s' = 0 & c' = green (b free), or b' (s and c free): the frame rule fixes nothing here
    assert M._key({"s": 0, "b": True, "c": "green"}) in got
    assert M._key({"s": 5, "b": True, "c": "red"}) in got
    assert M._key({"s": 2, "b": False, "c": "red"}) not in got


def test_a_move_that_changes_an_unprimed_variable_is_rejected(mission):
    moves = M.Moves(mission.variables)
    up = next(c for c in mission.system if c.name == "up")
    s = {"s": 1, "b": False, "c": "red"}
    assert moves.legal(up, s, {**s, "s": 2})
    assert not moves.legal(up, s, {**s, "s": 2, "b": True})        # b is not primed by 'up'
    assert {M._key({**s, "s": 2})} == {M._key(x) for x in moves.command_successors(up, s)}


def test_a_strategy_edge_breaking_the_frame_rule_fails_the_check():
    spec = rimmp_fm.load_spec(SPEC)
    res = rimmp_fm.synthesize(spec)
    assert res.status == "realizable"
    g = res.strategy.to_json(res.arena)
    ok = S.check_outcome(spec.mission, g)
    assert ok.ok, ok.failures
    nodes = {n["id"]: n for n in g["nodes"]}
    # redirect a system 'up' edge to the state that also flips b
    i, (a, b, name) = next((i, e) for i, e in enumerate(g["edges"]) if e[2] == "up")
    want = {**nodes[b]["state"], "b": not nodes[b]["state"]["b"]}
    other = next((n["id"] for n in g["nodes"] if n["turn"] == "env" and n["state"] == want),
                 None)
    if other is None:                      # add the node: the checker must still refuse
        other = max(nodes) + 1
        g["nodes"].append({"id": other, "turn": "env", "state": want})
        g["edges"] += [[other, x, n] for x, _, n in
                       (e for e in g["edges"] if e[0] == b)]
    g["edges"][i] = [a, other, name]
    bad = S.check_outcome(spec.mission, g)
    assert not bad.ok
    assert any(f"edge {a}->{other} 'up': not a sys move" in str(f) for f in bad.failures)


def test_relay_with_a_large_counter_checks_with_linearly_many_guard_evaluations(monkeypatch):
    """Relay over s : 0..300: the checker evaluates each command's effect once per
    candidate value of the primed variable, not once per state pair."""
    text = """
spec relay_big
mission {
  var s : 0..300
  init s = 0
  system { climb: s < 300 -> s' = s + 1
           rest: true -> true }
  environment { reset: s = 300 -> s' = 0 | s' = 1
                idle: true -> true }
  guarantee G F s = 300
}
"""
    spec = rimmp_fm.load_spec(text)
    res = rimmp_fm.synthesize(spec)
    g = res.strategy.to_json(res.arena)
    calls = itertools.count()
    real, compiled = M.holds, M.compile_holds

    def counting(f, s, s2=None):
        next(calls)
        return real(f, s, s2)

    def counting_compiled(f):   # the checker evaluates guards and effects compiled
        fn = compiled(f)

        def run(s, s2=None):
            next(calls)
            return fn(s, s2)
        return run
    monkeypatch.setattr(M, "holds", counting)
    monkeypatch.setattr(M, "compile_holds", counting_compiled)
    out = S.check_outcome(spec.mission, g)
    assert out.ok, out.failures
    n = next(calls)
    states = 301
    # quadratic enumeration would need > states**2 = 90,601 effect evaluations alone
    assert 0 < n < 40 * states, n
