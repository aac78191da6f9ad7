"""``rimmp-check plan``: JSON, table, exit codes, blame notes."""
from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import pytest

import rimmp_fm
from rimmp_fm.cli.main import main
from rimmp_fm.check.plan import check_plan

import cases


def _run(capsys, *argv):
    try:
        code = main(["plan", *map(str, argv)])
    except SystemExit as e:  # a usage error found by argparse
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("backend", ("z3", "cvc5", "yices"))
def test_zigzag_json_every_backend(capsys, backend):
    code, out, _ = _run(capsys, cases.ZIGZAG, "--backend", backend, "--json")
    assert code == 0
    d = json.loads(out)
    assert d["status"] == "sat" and d["backend"] == backend and d["k"] == 10
    K = d["k"]
    assert len(d["actions"]) == K and len(d["waypoints"]) == K + 1 and len(d["tunnels"]) == K
    assert [h["k"] for h in d["horizons"]] == list(range(K + 1))
    for t in d["tunnels"]:
        for hx, hy, c, op in t:
            Fraction(hx), Fraction(hy), Fraction(c)
            assert op in ("<", "<=")
    # a reviewer can re-check the JSON plan with the independent checker alone
    pts = [(Fraction(x), Fraction(y)) for x, y in d["waypoints"]]

    @dataclass
    class P:
        actions: list
        waypoints: list
        tunnels: list
        states: list
        task: str = "go"
    plan = P(d["actions"], pts, d["tunnels"], [{"px": x, "py": y} for x, y in pts])
    assert check_plan(rimmp_fm.load_spec(cases.ZIGZAG), plan, "reach").ok


def test_table_output(capsys):
    code, out, _ = _run(capsys, cases.ZIGZAG, "--kmax", "12", "--no-incremental")
    assert code == 0
    assert "plan with K = 10 (shortest)" in out and "horizons" in out


def test_unsat_exit_1_with_blame_notes(capsys, tmp_path):
    path = tmp_path / "buried.rimmp"
    path.write_text(cases.GOAL_IN_OBSTACLE)
    code, out, err = _run(capsys, path, "--json")
    assert code == 1
    d = json.loads(out)
    assert d["status"] == "unsat" and d["k"] is None
    rock = cases.line_of(cases.GOAL_IN_OBSTACLE, "obstacle rock")
    goal = cases.line_of(cases.GOAL_IN_OBSTACLE, "goal inside")
    assert {b["line"] for b in d["blame"]} == {rock, goal}
    assert f"{path}:{rock}:" in err and ": note: 'obstacle rock'" in err
    assert "warning: region 'dest' intersects obstacle 'rock'" in err
    code, out, err = _run(capsys, path)
    assert code == 1 and "no plan within K ≤ 3" in out


def test_bad_input_exit_2(capsys, tmp_path):
    assert _run(capsys, cases.ZIGZAG, "--problem", "nope")[0] == 2
    assert _run(capsys, cases.ZIGZAG, "--kmax", "-1")[0] == 2
    assert _run(capsys, tmp_path / "missing.rimmp")[0] == 2
    code, _, err = _run(capsys, cases.WAREHOUSE)
    assert code == 2 and "no problem" in err
    with pytest.raises(SystemExit) as e:
        main(["plan", str(cases.ZIGZAG), "--backend", "nosuch"])
    assert e.value.code == 2


def test_unknown_exit_3(capsys, monkeypatch):
    from rimmp_fm.tmp import itmp
    from rimmp_fm.tmp.result import HorizonResult, PlanResult

    def fake(spec, **kw):
        return PlanResult("unknown", None, 20, "z3", "go", "reach", str(cases.ZIGZAG),
                          horizons=[HorizonResult(0, "unknown", 0.1, "timeout")],
                          reason="K = 0: timeout")
    monkeypatch.setattr(itmp, "plan", fake)
    code, out, _ = _run(capsys, cases.ZIGZAG)
    assert code == 3 and "unknown (K = 0: timeout)" in out


def test_smt2_dir(capsys, tmp_path):
    code, _, _ = _run(capsys, cases.ZIGZAG, "--kmax", "10", "--smt2", tmp_path, "--json")
    assert code == 0
    assert len(list(Path(tmp_path).glob("*.smt2"))) >= 1


def test_console_script():
    exe = Path(sys.executable).with_name("rimmp-check")
    r = subprocess.run([str(exe), "plan", str(cases.ZIGZAG), "--json"], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["k"] == 10
