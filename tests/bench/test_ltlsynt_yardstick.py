"""Spot's own synthesis of the untranslated TLSF formula (bench/ltlsynt.py), the
yardstick of the game benchmarks: its answers, its verify step, its script form,
and its place among the cells of a translated game."""
import subprocess
import sys
from pathlib import Path

import pytest

from rimmp_fm.bench import ltlsynt
from rimmp_fm.bench.families import directory
from rimmp_fm.bench.suite import _cells_of

pytest.importorskip("spot")
GAMES = Path(ltlsynt.__file__).with_name("games")


def test_realizable_and_unrealizable_formulas_are_told_apart():
    assert ltlsynt.spot_synthesis("G (r -> F g)", ["g"]) is True
    assert ltlsynt.spot_synthesis("G (r <-> X g)", ["g"]) is True        # Mealy, with memory
    assert ltlsynt.spot_synthesis("G (g <-> X r)", ["g"]) is False       # would read the future


def test_a_mealy_machine_that_violates_the_formula_fails_the_verify_step(monkeypatch):
    import spot
    real = spot.solved_game_to_mealy

    def wrong(game, info):           # Spot's machine for another formula
        other = spot.ltl_to_game(spot.formula("G !g"), ["g"], info)
        spot.solve_game(other)
        return real(other, info)
    monkeypatch.setattr(spot, "solved_game_to_mealy", wrong)
    with pytest.raises(ltlsynt.VerifyError):
        ltlsynt.spot_synthesis("G (r -> F g) & F g", ["g"])


def test_the_script_is_a_whole_peer_process_without_rimmp_fm():
    run = subprocess.run([sys.executable, "-X", "importtime", ltlsynt.__file__,
                          "G (r -> F g)", "g"], capture_output=True, text=True, check=True)
    assert run.stdout.strip() == "realizable"
    imported = [line.split("|")[-1].strip() for line in run.stderr.splitlines() if "|" in line]
    assert not any(m.startswith("rimmp_fm") for m in imported)


def test_a_translated_game_has_a_cell_of_spots_own_synthesis():
    inst = next(i for i in directory(GAMES) if i.name == "lilydemo01")
    variants = [(c.backend, c.variant) for c in _cells_of(inst, ["z3"])]
    assert ("spot", "own") in variants and ("spot", "direct") in variants
