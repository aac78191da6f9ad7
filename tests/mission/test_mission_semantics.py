"""Semantic corner cases of the mission game (DESIGN.md "Mission game")."""
import pytest

import rimmp_fm
from rimmp_fm import RimmpError, SpecError
from rimmp_fm.cli.main import main
from rimmp_fm.lang.model import Clause, Command, Mission, VarDecl
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.types import BOOL
from rimmp_fm.mission import synthesize

from mission_cases import abstract_spec

EMPTY_INIT = ("var x : 0..2\ninit x > 5\nsystem { up: x < 2 -> x' = x + 1 }\n"
              "environment { idle: true -> true }\nguarantee true")


@pytest.mark.parametrize("game", ["spot", "tulip"])
def test_an_init_that_allows_no_state_is_refused_with_its_position(game):
    # vacuously every initial state is won; a tool that said "realizable" here would
    # certify a mission that says nothing, so it is a spec error (exit 2)
    spec = rimmp_fm.load_spec(abstract_spec(EMPTY_INIT))
    with pytest.raises(SpecError, match="no mission state satisfies init") as e:
        synthesize(spec, game=game)
    assert (e.value.line, e.value.column) == (4, 6)


def test_the_cli_reports_an_empty_init_at_the_spec_file_line(tmp_path, capsys):
    path = tmp_path / "empty.rimmp"
    path.write_text(abstract_spec(EMPTY_INIT))
    assert main(["synth", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{path}:4:6: error: no mission state satisfies init" in err and "^" in err
    assert main([str(path)]) == 2


def test_an_infinite_mission_variable_is_reported_with_the_file(tmp_path, capsys):
    path = tmp_path / "real.rimmp"
    path.write_text(abstract_spec("var x : real\nsystem { s: true -> true }\n"
                                  "environment { e: true -> true }\nguarantee true"))
    assert main(["synth", str(path)]) == 2
    assert f"{path}:3:5: error: mission variable 'x'" in capsys.readouterr().err


def test_an_environment_stuck_at_the_start_is_a_win_that_the_explanation_names():
    spec = rimmp_fm.load_spec(abstract_spec(
        "var x : 0..1\nsystem { s: true -> true }\nguarantee G x = 0"))   # no environment
    res = synthesize(spec)
    assert res.realizable and "environment has no move" in res.explanation
    assert "2 of them" in res.explanation


_b = VarDecl("b", BOOL)


def _mission(init=A.TRUE, guard=A.TRUE, assume=None, guarantee=A.Always(A.Prop("b"))):
    return Mission(None, None, (_b,), Clause(init), None, (Command("s", guard, A.TRUE),),
                   (Command("e", A.TRUE, A.TRUE),), None,
                   None if assume is None else Clause(assume), Clause(guarantee))


PRIMED = A.Prop("b", 1)


@pytest.mark.parametrize("game", ["spot", "tulip"])
@pytest.mark.parametrize("where", ["init", "guard", "assume", "guarantee"])
def test_primed_atoms_in_state_formulas_of_a_model_are_refused(game, where):
    # the loader refuses them in spec text; a Mission built in Python must not crash
    kw = {"init": {"init": PRIMED}, "guard": {"guard": PRIMED},
          "assume": {"assume": A.Always(A.Eventually(PRIMED))},
          "guarantee": {"guarantee": A.Always(PRIMED)}}[where]
    with pytest.raises(RimmpError, match="prime"):
        synthesize(_mission(**kw), game=game)


def test_unreachable_states_do_not_count():
    # x = 2 violates the guarantee but no play reaches it
    spec = rimmp_fm.load_spec(abstract_spec(
        "var x : 0..2\ninit x = 0\nsystem { s: x < 1 -> x' = x + 1\n r: true -> true }\n"
        "environment { e: true -> true }\nguarantee G x != 2"))
    res = synthesize(spec)
    assert res.realizable
    assert all(res.arena.space.as_dict(s)["x"] != 2 for s in res.arena.states)


def test_an_effect_without_a_successor_in_the_domain_is_no_move():
    # bump is enabled at x = 1 but x' = x + 1 leaves 0..1: the environment is stuck
    spec = rimmp_fm.load_spec(abstract_spec(
        "var x : 0..1\ninit x = 1\nsystem { s: true -> true }\n"
        "environment { bump: true -> x' = x + 1 }\nguarantee false"))
    assert synthesize(spec).realizable
