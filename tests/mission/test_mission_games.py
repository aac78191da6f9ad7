"""The game backends on games with known answers (relay, tug and small hand-made ones)."""
import pytest

import rimmp_fm
from rimmp_fm import RimmpError
from rimmp_fm.mission import synthesize
from rimmp_fm.mission.arena import build_arena
from rimmp_fm.mission.games import available_games, get_game, mission_formula
from rimmp_fm.mission.games.base import GameBackend

from mission_cases import KNOWN, SPECS, abstract_spec

GAMES = ("spot", "tulip")


@pytest.mark.parametrize("game", GAMES)
def test_relay_is_realizable(game):
    res = synthesize(SPECS / "relay.rimmp", game=game)
    assert res.status == "realizable" and res.check.ok
    assert res.strategy.owner == "sys" and res.counter_strategy is None


@pytest.mark.parametrize("game", GAMES)
def test_tug_is_unrealizable_with_a_checked_counter_strategy(game):
    res = synthesize(SPECS / "tug.rimmp", game=game)
    assert res.status == "unrealizable" and res.check.ok
    cs = res.counter_strategy
    assert cs.owner == "env" and len(cs.initial) == 1
    # the environment never lets the token reach 3
    assert all(res.arena.states[n.state] != (3,) for n in cs.nodes)
    assert "losing play" in res.explanation and ")^ω" in res.explanation
    assert res.counter_strategy_game == (None if game == "spot" else "spot")


@pytest.mark.parametrize("game", GAMES)
@pytest.mark.parametrize("name,body,realizable", KNOWN, ids=[k[0] for k in KNOWN])
def test_known_games_have_their_known_answer(game, name, body, realizable):
    res = synthesize(rimmp_fm.load_spec(abstract_spec(body, name.replace("-", "_"))), game=game)
    assert res.realizable is realizable
    assert res.check.ok


def test_tulip_reduces_eventually_with_a_latching_monitor():
    spec = rimmp_fm.load_spec(SPECS / "tug.rimmp")
    gr = get_game("tulip").spec(build_arena(spec.mission), mission_formula(spec.mission))
    assert "seen_g0" in gr.sys_vars and any("seen_g0" in p for p in gr.sys_prog)


def test_tulip_refuses_missions_outside_gr1_before_building_the_graph():
    text = abstract_spec("var s : 0..1\nsystem { a: true -> s' = 1 }\n"
                         "environment { b: true -> true }\nguarantee F G s = 1")
    with pytest.raises(RimmpError, match=r"GR\(1\).*F G s = 1"):
        synthesize(rimmp_fm.load_spec(text), game="tulip")
    assert synthesize(rimmp_fm.load_spec(text), game="spot").realizable


def test_an_unknown_game_name_is_a_clear_error():
    with pytest.raises(RimmpError, match="unknown game backend 'nope'.*spot.*tulip"):
        synthesize(SPECS / "relay.rimmp", game="nope")


@pytest.mark.parametrize("game", GAMES)
def test_backends_conform_to_the_protocol_and_declare_capabilities(game):
    assert available_games()[game] is None
    b = get_game(game)
    assert isinstance(b, GameBackend) and b.name == game
    assert {"ltl", "gr1_only", "strategy", "counter_strategy", "rounds"} <= set(b.capabilities)
    assert b.capabilities["ltl"] != b.capabilities["gr1_only"]


def test_last_has_no_meaning_over_infinite_plays():
    text = abstract_spec("var s : 0..1\nsystem { a: true -> true }\n"
                         "environment { b: true -> true }\nguarantee F last")
    with pytest.raises(RimmpError, match="last"):
        synthesize(rimmp_fm.load_spec(text))
