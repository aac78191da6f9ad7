"""The round reading (``reads rounds``): the objective reads one letter per round, the
state the system's move enters (DESIGN.md "Mission game").  The Spot backend, the
trusted strategy checker and the vacuity rule read it so; TuLiP refuses it."""
import pytest

import rimmp_fm
from rimmp_fm import RimmpError
from rimmp_fm.check.strategy import check_outcome
from rimmp_fm.cli.main import main
from rimmp_fm.mission import synthesize
from rimmp_fm.mission.games import get_game

from mission_cases import abstract_spec

pytest.importorskip("spot")

#: the environment sets a, then the system sets b, each freely (the TLSF shape)
FREE = ("var a : bool\nvar b : bool\ninit !a & !b\n"
        "system { out: true -> b' | !b' }\nenvironment { inp: true -> a' | !a' }\n")


def mission(guarantee: str, reads: str | None = "rounds", assume: str | None = None):
    body = FREE + (f"reads {reads}\n" if reads else "") + \
        (f"assume {assume}\n" if assume else "") + f"guarantee {guarantee}"
    return rimmp_fm.load_spec(abstract_spec(body, "r"))


def test_the_default_reading_is_every_state_and_reads_states_says_so():
    assert mission("G (a <-> b)", reads=None).mission.reads == "states"
    assert mission("G (a <-> b)", reads="states").mission == mission("G (a <-> b)", None).mission
    assert mission("G (a <-> b)").mission.reads_rounds


def test_a_same_round_echo_is_realizable_read_by_rounds_and_not_read_by_states():
    # by rounds the system answers the input of its own round (Mealy); read state by
    # state, the state after the environment's move already shows a without b
    by_rounds = synthesize(mission("G (a <-> b)"))
    assert by_rounds.status == "realizable" and by_rounds.check.ok
    by_states = synthesize(mission("G (a <-> b)", reads="states"))
    assert by_states.status == "unrealizable" and by_states.check.ok


def test_an_objective_that_needs_the_next_rounds_input_is_unrealizable():
    res = synthesize(mission("G (b <-> X a)"))
    assert res.status == "unrealizable" and res.check.ok
    assert res.counter_strategy.owner == "env"


def test_one_x_is_one_round():
    # b echoes the previous round's a: realizable with one X, not with b two rounds late
    assert synthesize(mission("G (X b <-> a)")).realizable
    assert not synthesize(mission("G (X X b <-> a) & G (X b <-> !a)")).realizable


def test_the_initial_state_is_no_letter_of_a_round():
    # init has !b, but the first letter is the state the system's first move enters
    assert synthesize(mission("b")).realizable
    assert not synthesize(mission("b", reads="states")).realizable


def test_the_checker_rejects_a_round_strategy_checked_against_the_state_reading():
    res = synthesize(mission("G (a <-> b)"))
    graph = res.strategy.to_json(res.arena)
    assert check_outcome(mission("G (a <-> b)").mission, graph).ok
    wrong = check_outcome(mission("G (a <-> b)", reads="states").mission, graph)
    assert not wrong.ok and [f.code for f in wrong.failures] == ["objective"]


def _constant_b_strategy() -> dict:
    """A hand-made outcome graph: every move legal, but the system always sets b false."""
    st = lambda a, b: {"a": a, "b": b}  # noqa: E731
    return {"owner": "sys",
            "nodes": [{"id": 0, "turn": "env", "state": st(False, False)},
                      {"id": 1, "turn": "sys", "state": st(False, False)},
                      {"id": 2, "turn": "sys", "state": st(True, False)},
                      {"id": 3, "turn": "env", "state": st(True, False)}],
            "initial": [0],
            "edges": [[0, 1, "inp"], [0, 2, "inp"], [1, 0, "out"], [2, 3, "out"],
                      [3, 1, "inp"], [3, 2, "inp"]]}


def test_a_legal_strategy_that_loses_a_round_is_rejected_by_the_checker():
    graph = _constant_b_strategy()
    assert check_outcome(mission("G !b").mission, graph).ok          # it does keep b false
    bad = check_outcome(mission("G (a <-> b)").mission, graph)
    assert not bad.ok and [f.code for f in bad.failures] == ["objective"]
    # a tampered copy of a real strategy: the system's first answer redirected
    res = synthesize(mission("G (a <-> b)"))
    real = res.strategy.to_json(res.arena)
    nodes = {n["id"]: n for n in real["nodes"]}
    for e in real["edges"]:
        if nodes[e[0]]["turn"] == "sys":
            flip = next(n["id"] for n in real["nodes"] if n["turn"] == "env"
                        and n["state"]["b"] != nodes[e[1]]["state"]["b"])
            e[1] = flip
            break
    assert not check_outcome(mission("G (a <-> b)").mission, real).ok


def test_tulip_declares_and_refuses_the_round_reading_before_any_work():
    assert get_game("tulip").capabilities["rounds"] is False
    assert get_game("spot").capabilities["rounds"] is True
    with pytest.raises(RimmpError, match="round reading.*spot"):
        synthesize(mission("G (a -> F b)"), game="tulip")


def test_the_vacuity_rule_reads_the_assume_by_rounds():
    # the initial state has !a, so "assume a" holds of no run read by states (refused as
    # vacuous); read by rounds its first letter is after the environment's move
    from rimmp_fm.check.vacuity import findings
    assert [f.kind for f in findings(mission("b", reads="states", assume="a").mission)] == \
        ["assume"]
    assert findings(mission("b", assume="a").mission) == []
    assert synthesize(mission("b", assume="a")).realizable


def test_a_mission_reads_states_or_rounds_and_nothing_else(tmp_path, capsys):
    f = tmp_path / "bad.rimmp"
    f.write_text(abstract_spec(FREE + "reads letters\nguarantee G b", "bad"))
    assert main(["parse", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:8:7:" in err and "'states'" in err and "'rounds'" in err


ROUND_SEEDS = range(120)


@pytest.mark.parametrize("seed", ROUND_SEEDS)
def test_spot_agrees_with_the_reference_solver_under_the_round_reading(seed):
    # the same random games as tests/mission/test_mission_reference.py, read by rounds;
    # the reference (tests/mission/reference_game.py) shares no code with the backend
    import dataclasses

    from reference_game import RandomMission, solve
    m = dataclasses.replace(RandomMission(seed).mission(), reads="rounds")
    expected = solve(m)
    res = synthesize(m, game="spot")    # raises if the checker rejects its answer
    assert res.realizable is expected and res.check.ok


def test_the_round_reading_changes_answers_of_random_games():
    # not a renamed copy of the state reading: on some games the answers differ
    import dataclasses

    from reference_game import RandomMission, solve
    pairs = [(solve(m), solve(dataclasses.replace(m, reads="rounds")))
             for m in (RandomMission(s).mission() for s in ROUND_SEEDS)]
    assert sum(a != b for a, b in pairs) >= 3
    assert 20 <= sum(b for _, b in pairs) <= len(pairs) - 20


def test_a_bundle_of_a_round_mission_says_so_and_a_claim_without_the_reading_is_rejected(
        tmp_path, capsys):
    import json
    spec = tmp_path / "r.rimmp"
    spec.write_text(abstract_spec(FREE + "reads rounds\nguarantee G (a <-> b)", "r"))
    out = tmp_path / "bundle"
    assert main(["check", str(spec), "--out", str(out), "--jobs", "1", "--quiet"]) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    claim = next(c for c in manifest["claims"] if c["id"] == "mission")
    assert claim["reads"] == "rounds" and "read by rounds" in claim["how"]
    assert main(["audit", str(out), "--quiet"]) == 0
    del claim["reads"]          # the claim now says the objective reads every state
    from rimmp_fm.check.claims import ROUNDS_CHECK
    claim["how"] = claim["how"].replace(ROUNDS_CHECK, "")
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2))
    capsys.readouterr()
    assert main(["audit", str(out), "--quiet"]) == 1
    said = capsys.readouterr()
    assert "the claim's reading ('reads') is not the spec's mission's" in said.out + said.err


def test_a_mission_over_a_task_does_not_take_the_round_reading():
    from pathlib import Path

    from rimmp_fm import SpecError
    text = (Path(__file__).resolve().parents[2] / "specs" / "warehouse.rimmp").read_text()
    head = "mission for R1 using carry {"
    assert head in text
    bad = text.replace(head, head + "\n  reads rounds", 1)
    line = bad[:bad.index("reads rounds")].count("\n") + 1
    with pytest.raises(SpecError, match="'reads rounds' is for missions that declare") as e:
        rimmp_fm.load_spec(bad)
    assert f":{line}:3:" in str(e.value)
