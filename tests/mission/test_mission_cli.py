"""``rimmp-check synth``: exit codes, JSON, DOT and HOA outputs."""
import json

import pytest

from rimmp_fm.cli.main import main
from rimmp_fm.mission.planners import ItmpPlanner, SimplePlan

from mission_cases import SHUTTLE, SPECS


def run(capsys, *argv):
    code = main(["synth", *map(str, argv)])
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize("game", ["spot", "tulip"])
def test_relay_exits_0_and_prints_its_strategy(capsys, game):
    code, out, _ = run(capsys, SPECS / "relay.rimmp", "--game", game, "--json")
    assert code == 0
    data = json.loads(out)
    assert data["realizable"] is True and data["game"] == game
    s = data["strategy"]
    assert {"nodes", "initial", "edges"} <= set(s)
    assert all({"id", "turn", "state"} <= set(n) for n in s["nodes"])
    assert all(len(e) == 3 for e in s["edges"]) and data["plans"] == {}


def test_tug_exits_1_with_a_counter_strategy_and_a_losing_play(capsys):
    code, out, err = run(capsys, SPECS / "tug.rimmp", "--json")
    assert code == 1
    data = json.loads(out)
    assert data["realizable"] is False and "strategy" not in data
    assert data["counter_strategy"]["initial"] == [0]
    assert "losing play" in err
    code, out, _ = run(capsys, SPECS / "tug.rimmp")
    assert code == 1 and "unrealizable" in out and ")^ω" in out


def test_bad_input_exits_2(capsys, tmp_path):
    assert run(capsys, tmp_path / "missing.rimmp")[0] == 2
    bad = tmp_path / "fg.rimmp"
    bad.write_text("spec fg\nmission {\nvar s : 0..1\nsystem { a: true -> true }\n"
                   "environment { b: true -> true }\nguarantee F G s = 1\n}\n")
    code, _, err = run(capsys, bad, "--game", "tulip")
    assert code == 2 and "GR(1)" in err


def test_unknown_itmp_answers_exit_3(capsys, tmp_path, monkeypatch):
    monkeypatch.setattr(ItmpPlanner, "__call__", lambda self, spec, s, t: SimplePlan("unknown"))
    f = tmp_path / "shuttle.rimmp"
    f.write_text(SHUTTLE)
    code, out, _ = run(capsys, f, "--quiet")
    assert code == 3 and "unknown" in out


def test_dot_and_hoa_files_are_written(capsys, tmp_path):
    spot = pytest.importorskip("spot")
    dot, hoa = tmp_path / "s.dot", tmp_path / "s.hoa"
    assert run(capsys, SPECS / "relay.rimmp", "--dot", dot, "--hoa", hoa, "--quiet")[0] == 0
    assert dot.read_text().startswith("digraph strategy {")
    aut = spot.automaton(str(hoa))
    outputs = set(spot.get_synthesis_output_aps(aut))
    assert outputs == {f"sys:s={v}" for v in range(4)}
    assert spot.is_deterministic(aut)
