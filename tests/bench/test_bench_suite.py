"""The benchmark suite: seeded families, interleaved cells, agreement, limit figures, outputs."""
import csv

import pytest

import rimmp_fm
from rimmp_fm.bench import families
from rimmp_fm.bench.suite import Cell, _disagreements, direct_spot, run_suite
from rimmp_fm.cli.main import main
from rimmp_fm.mission import synthesize
from rimmp_fm.mission.games import mission_formula
from rimmp_fm.mission.synth import mission_arena


def test_families_are_reproducible_and_load():
    for make, n in ((families.zigzag, 3), (families.random_world, 7), (families.carry, 1),
                    (families.warehouse, 1), (families.game, 5)):
        a, b = make(n), make(n)
        assert a == b
        spec = rimmp_fm.load_spec(a.text)
        assert spec.name == a.name
    assert families.random_world(7, seed=1).text != families.random_world(7, seed=2).text


def test_an_unknown_suite_is_a_usage_error(capsys):
    assert main(["bench", "--suite", "nope"]) == 2
    assert "unknown suite 'nope'" in capsys.readouterr().err


def test_disagreeing_backends_are_reported():
    def cell(b, status, k):
        c = Cell("x", "zigzag", 1, "plan", b, "incremental", status, k, [0.1])
        return c
    assert _disagreements([cell("z3", "sat", 5), cell("yices", "sat", 5)]) == []
    out = _disagreements([cell("z3", "sat", 5), cell("yices", "sat", 6)])
    assert len(out) == 1 and "z3/incremental = sat K=5" in out[0]
    assert _disagreements([cell("z3", "sat", 5), cell("cvc5", "unknown", None)]) == []


@pytest.mark.parametrize("n", [3, 40])
def test_direct_spot_game_agrees_with_synthesis(n):
    spec = rimmp_fm.load_spec(families.game(n).text)
    assert direct_spot(mission_arena(spec), mission_formula(spec.mission)) is True
    from pathlib import Path
    tug = rimmp_fm.load_spec(Path(__file__).resolve().parents[2] / "specs" / "tug.rimmp")
    assert direct_spot(mission_arena(tug), mission_formula(tug.mission)) is \
        (synthesize(tug).status == "realizable") is False


def test_a_small_suite_gives_cells_limits_csv_and_plot(tmp_path):
    pytest.importorskip("matplotlib")
    from rimmp_fm.bench.report import plot, write_csv
    insts = [families.zigzag(2), families.game(4), families.warehouse(1)]
    res = run_suite(insts, ["z3"], repeat=2, timeout=120)
    assert res.disagreements == []
    by = {(c.instance, c.backend, c.variant): c for c in res.cells}
    assert by[("zigzag2", "z3", "incremental")].status == "sat"
    assert by[("zigzag2", "z3", "fresh")].k == by[("zigzag2", "z3", "incremental")].k
    assert all(len(c.seconds) == 2 and c.peak_mb for c in res.cells if c.status != "n/a")
    figs = {(lim.instance, k) for lim in res.limits for k in lim.figures}
    assert ("zigzag2", "fresh/incremental z3") in figs
    assert ("warehouse1", "pruned") in figs and ("warehouse1", "speed-up jobs=2") in figs
    assert ("warehouse1", "ITMP sessions") in figs and ("warehouse1", "plans reused") in figs
    assert ("relay4", "synth/direct spot game") in figs
    assert ("zigzag2", "(h) certificates/production") in figs               # figure (h)
    assert ("zigzag2", "(h) processes certificates/production") in figs     # as processes
    write_csv(res, tmp_path / "b.csv")
    rows = list(csv.DictReader((tmp_path / "b.csv").open()))
    assert any(r["kind"] == "limit" for r in rows) and any(r["status"] == "sat" for r in rows)
    plot(res, tmp_path / "b.png")
    assert (tmp_path / "b.png").read_bytes()[:4] == b"\x89PNG"
