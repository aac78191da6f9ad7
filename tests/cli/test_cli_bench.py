"""``rimmp-check bench``: one table comparing backends and variants, and its CSV."""
import csv
from pathlib import Path

import pytest

from rimmp_fm.cli.main import main
from rimmp_fm.solvers import available_backends

ROOT = Path(__file__).resolve().parents[2]
ZIGZAG = str(ROOT / "specs" / "zigzag.rimmp")


def test_bench_prints_one_row_per_backend_and_variant_and_writes_csv(tmp_path, capsys):
    out = tmp_path / "bench.csv"
    backends = [b for b in ("z3", "cvc5") if b in available_backends()]
    code = main(["bench", ZIGZAG, "--backends", ",".join(backends), "--repeat", "1",
                 "--csv", str(out)])
    assert code == 0
    text = capsys.readouterr().out
    assert "incremental" in text and "fresh" in text
    rows = list(csv.DictReader(out.open()))
    assert {(r["backend"], r["variant"]) for r in rows} == \
        {(b, v) for b in backends for v in ("incremental", "fresh")}
    # every backend and variant must agree on the shortest horizon
    assert {r["status"] for r in rows} == {"sat"}
    assert len({r["k"] for r in rows}) == 1


def test_bench_rejects_an_unknown_variant(capsys):
    assert main(["bench", ZIGZAG, "--variants", "turbo", "--repeat", "1"]) == 2
    assert "unknown variant 'turbo'" in capsys.readouterr().err


def test_bench_of_a_spec_with_nothing_to_plan_is_a_usage_error(capsys):
    assert main(["bench", str(ROOT / "specs" / "relay.rimmp"), "--repeat", "1"]) == 2
    assert "no problem and no mission over a task" in capsys.readouterr().err


def test_bench_rejects_an_unknown_backend(capsys):
    code = main(["bench", ZIGZAG, "--backends", "nosuch", "--repeat", "1"])
    assert code == 2
    assert "nosuch" in capsys.readouterr().err


TINY_MISSION = """spec tiny
workspace box(0, 0, 4, 4)
region A box(1, 1, 2, 2)
robot R1 controllable { radius 0.1 accel -1 .. 0.5 speed 0 .. 1 delay 0.1 start (0.5, 0.5, 0) }
task t for R1 {
  var on : bool
  action move { }
  action flip { pre inside(A) eff (on' <-> !on) & stay }
}
mission for R1 using t {
  init !on
  horizon 4
  environment { idle: true -> true }
  guarantee G F on
}
"""


def test_bench_of_a_computed_mission_reports_pruning_per_backend_and_jobs(tmp_path, capsys):
    spec = tmp_path / "tiny.rimmp"
    spec.write_text(TINY_MISSION)
    out = tmp_path / "mission.csv"
    assert main(["bench", str(spec), "--backends", "z3", "--jobs", "1,2", "--repeat", "1",
                 "--csv", str(out)]) == 0
    assert "mission graph of tiny" in capsys.readouterr().out
    rows = list(csv.DictReader(out.open()))
    assert [(r["backend"], r["jobs"]) for r in rows] == [("z3", "1"), ("z3", "2")]
    for r in rows:  # two states (on, !on): 2 pairs, both planned and sat (flip at A)
        assert (r["states"], r["pairs"], r["sat"], r["unknown"]) == ("2", "2", "2", "0")
        assert int(r["pruned"]) + int(r["sent"]) == int(r["pairs"])
