"""The game benchmark set: SYNTCOMP TLSF specs as alternating mission games.

``synthesize`` (with its independent check) answers as the direct Spot game
on the same arena and as Spot's own LTL synthesis on the untranslated TLSF
formula; the two formulas that used to exceed Spot's 32 acceptance sets are
solved, and a mission whose parity automaton still exceeds them is "unknown"
(exit 3) with the reason, never a crash."""
from __future__ import annotations

from pathlib import Path

import pytest

import rimmp_fm
from rimmp_fm.bench import game_figure as GF
from rimmp_fm.bench import tlsf
from rimmp_fm.cli.main import main
from rimmp_fm.mission import synthesize
from rimmp_fm.mission.games import mission_formula
from rimmp_fm.mission.synth import mission_arena

spot = pytest.importorskip("spot")
GAMES = Path(GF.GAMES_DIR)

# quick ones from every family, every unrealizable one, the two formerly crashing ones
SUBSET = ["lilydemo01", "lilydemo02", "lilydemo04", "lilydemo04_modified", "lilydemo07",
          "lilydemo11", "lilydemo15", "lilydemo19", "lilydemo23", "ltl2dba01", "ltl2dba04",
          "ltl2dba13", "ltl2dba15", "ltl2dba16", "ltl2dba21", "ltl2dba22", "ltl2dba27",
          "ltl2dpa02", "ltl2dpa05", "ltl2dpa08", "ltl2dpa15", "ltl2dpa24", "simple_arbiter2"]


def test_the_set_has_at_least_fifty_specs_every_one_loads_as_a_game():
    files = sorted(GAMES.glob("*.rimmp"))
    assert len(files) >= 50
    fams = {GF.family(f.stem) for f in files}
    assert {"ltl2dba", "ltl2dpa", "lilydemo", "simple_arbiter"} <= fams
    for f in files:
        spec = rimmp_fm.load_spec(f)
        assert spec.mission is not None and spec.mission.system is not None, f
        assert GF.tlsf_reference(f.read_text()) is not None, f


@pytest.mark.parametrize("name", SUBSET)
def test_synthesis_agrees_with_the_direct_game_and_with_spots_own_synthesis(name):
    from rimmp_fm.bench.suite import direct_spot
    text = (GAMES / f"{name}.rimmp").read_text()
    spec = rimmp_fm.load_spec(text)
    res = synthesize(spec)
    assert res.status in ("realizable", "unrealizable") and res.check.ok
    direct = direct_spot(mission_arena(spec), mission_formula(spec.mission))
    reference = GF.spot_synthesis(*GF.tlsf_reference(text))
    assert res.realizable == direct == reference, name


def test_both_sides_of_the_set_are_covered():
    answers = {}
    for name in ("lilydemo01", "ltl2dba27", "ltl2dba01"):
        answers[name] = synthesize(rimmp_fm.load_spec(GAMES / f"{name}.rimmp")).status
    assert answers == {"lilydemo01": "unrealizable", "ltl2dba27": "unrealizable",
                       "ltl2dba01": "realizable"}


@pytest.mark.parametrize("name", ["ltl2dba15", "ltl2dba21"])
def test_the_formulas_that_exceeded_spots_acceptance_sets_are_solved(name, capsys):
    # (G F (p -> X X X q)) <-> G F acc and (G F (p <-> X X X q)) <-> G F acc
    code = main(["synth", str(GAMES / f"{name}.rimmp"), "--quiet"])
    assert code == 0, capsys.readouterr()


OVER_LIMIT = """
spec over_the_limit
mission {
  var p : bool
  var q : bool
  var acc : bool
  var mv : bool
  init !p & !q & !acc & !mv
  system { outputs: true -> !mv' & (acc' | !acc') }
  environment { inputs: true -> mv' & (p' | !p') & (q' | !q') }
  guarantee X X (G (mv | F (!mv & (p -> X X X X X X q))) <-> G (mv | F (!mv & acc)))
}
"""


def test_a_mission_whose_automaton_exceeds_the_limit_is_unknown_with_the_reason(tmp_path, capsys):
    # the same game as ltl2dba15, its G F written without the shortcut: Spot cannot
    # determinise it within 32 acceptance sets, through any of the translations
    f = tmp_path / "over.rimmp"
    f.write_text(OVER_LIMIT)
    code = main(["synth", str(f), "--quiet"])
    out = capsys.readouterr()
    assert code == 3 and "acceptance sets" in out.out + out.err


def test_tlsf_precedence_and_the_mission_translation():
    f = tlsf.parse_formula("a && X b -> c U d || !e")
    assert f == ("->", ("&&", ("ap", "a"), ("X", ("ap", "b"))),
                 ("||", ("U", ("ap", "c"), ("ap", "d")), ("!", ("ap", "e"))))
    # read by rounds, the formula needs no translation: one X is one X, no turn marker
    assert tlsf.mission_text(("G", ("F", ("ap", "p")))) == "G (F (p))"
    assert tlsf.mission_text(("X", ("ap", "p"))) == "X (p)"
    assert tlsf.mission_text(("U", ("ap", "a"), ("ap", "b"))) == "((a) U (b))"


def test_a_translated_game_reads_rounds_with_no_turn_marker_and_one_x_per_x():
    text = tlsf.to_rimmp(tlsf.read_tlsf(
        "INFO { TITLE: \"t\" STATUS: realizable } MAIN { INPUTS { r; } OUTPUTS { g; } "
        "GUARANTEES { G (r -> X g); } }", "t"))
    spec = rimmp_fm.load_spec(text)
    assert spec.mission.reads_rounds
    assert [v.name for v in spec.mission.variables] == ["r", "g"]
    assert "X (g)" in text and "X X" not in text
    assert synthesize(spec).status == "realizable"


def test_the_shipped_set_is_the_translation_of_its_header_formula():
    # every shipped game reads rounds and its guarantee is its header's formula, so the
    # set cannot drift from the translation (regenerated by tlsf.write_set)
    from rimmp_fm.check.spot_text import mission_objective, spot_text
    for f in sorted(GAMES.glob("*.rimmp")):
        text = f.read_text()
        spec = rimmp_fm.load_spec(text)
        assert spec.mission.reads_rounds, f
        mine, _ = spot_text(mission_objective(spec.mission))
        theirs, _ = GF.tlsf_reference(text)
        assert spot.formula(mine) == spot.formula(theirs), f
