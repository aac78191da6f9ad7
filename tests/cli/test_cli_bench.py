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


def test_bench_of_a_spec_without_problems_is_a_usage_error(capsys):
    assert main(["bench", str(ROOT / "specs" / "relay.rimmp"), "--repeat", "1"]) == 2
    assert "no problem to benchmark" in capsys.readouterr().err


def test_bench_rejects_an_unknown_backend(capsys):
    code = main(["bench", ZIGZAG, "--backends", "nosuch", "--repeat", "1"])
    assert code == 2
    assert "nosuch" in capsys.readouterr().err
