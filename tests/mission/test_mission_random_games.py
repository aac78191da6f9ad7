"""Random abstract games: checked (counter-)strategies, and Spot and TuLiP agree on GR(1).

Each seed builds a game over 1-2 small int/bool variables with random guarded
commands and a random LTL objective (GR(1) shapes and others: F G p, p U q,
X p, p W q, G F p -> F G q, …).  ``synthesize`` re-checks every answer with the
independent checker (a failure raises); the test also re-runs the check and,
where TuLiP takes the mission, compares the two backends.
"""
import pytest

from rimmp_fm import RimmpError
from rimmp_fm.mission import synthesize
from rimmp_fm.mission.games import get_game, mission_formula
from rimmp_fm.mission.games.gr1 import gr1_objective
from rimmp_fm.mission.synth import evidence
from rimmp_fm.check.strategy import check_outcome

from mission_cases import RandomGame

SEEDS = range(240)
_TALLY = {"realizable": 0, "unrealizable": 0, "gr1": 0}


def _is_gr1(formula) -> bool:
    try:
        gr1_objective(formula)
        return True
    except RimmpError:
        return False


@pytest.mark.parametrize("seed", SEEDS)
def test_random_game_answers_are_checked_and_backends_agree(seed):
    mission = RandomGame(seed).mission()
    res = synthesize(mission, game="spot")
    assert res.status in ("realizable", "unrealizable")
    graph = res.graph
    assert graph.owner == ("sys" if res.realizable else "env")
    again = check_outcome(mission, graph.to_json(res.arena), mission_formula(mission),
                          evidence(res.arena, None))
    assert again.ok, again.failures
    _TALLY[res.status] += 1
    formula = mission_formula(mission)
    if _is_gr1(formula):
        _TALLY["gr1"] += 1
        tulip = get_game("tulip").solve(res.arena, formula)
        assert tulip.realizable == res.realizable
        if tulip.realizable:  # TuLiP's own strategy passes the same check
            chk = check_outcome(mission, tulip.strategy.to_json(res.arena), formula)
            assert chk.ok, chk.failures
    else:
        with pytest.raises(RimmpError, match="GR\\(1\\)"):
            synthesize(mission, game="tulip")


def test_random_games_cover_both_answers_and_both_fragments():
    # runs after the parametrized cases in file order; recompute if run alone
    if sum(_TALLY.values()) == 0:
        for seed in SEEDS:
            m = RandomGame(seed).mission()
            _TALLY[synthesize(m).status] += 1
            _TALLY["gr1"] += _is_gr1(mission_formula(m))
    assert _TALLY["realizable"] >= 30 and _TALLY["unrealizable"] >= 30
    assert 50 <= _TALLY["gr1"] <= len(SEEDS) - 50
