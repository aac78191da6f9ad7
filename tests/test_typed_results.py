"""Typed results: enum statuses that are still strings, frozen results, one spelling per concept."""
from __future__ import annotations

import dataclasses
import json
import sys
from pathlib import Path

import pytest

import rimmp_fm
from rimmp_fm.status import GameStatus, SolverStatus

sys.path.insert(0, str(Path(__file__).parent / "mission"))
sys.path.insert(0, str(Path(__file__).parent / "tmp"))
import cases  # noqa: E402
import mission_cases  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def test_bounded_check_answers_with_a_frozen_result_and_a_solver_status():
    r = rimmp_fm.bounded_check("F x", 2, backend="z3")
    assert type(r.status) is SolverStatus and r.status is SolverStatus.SAT
    assert r.status == "sat" and json.dumps({"s": r.status}) == '{"s": "sat"}'
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.status = "unsat"  # type: ignore[misc]


def test_plan_statuses_are_solver_statuses_and_its_json_is_unchanged():
    p = rimmp_fm.plan(cases.SIMPLE, timeout=60)
    assert p.status is SolverStatus.SAT
    assert all(type(h.status) is SolverStatus for h in p.horizons)
    d = json.loads(json.dumps(p.to_json()))
    assert d["status"] == "sat" and {h["status"] for h in d["horizons"]} <= {"sat", "unsat"}


def test_assigning_a_plan_status_text_gives_the_enum():
    p = rimmp_fm.plan(cases.SIMPLE, timeout=60)
    p.status = "unknown"
    assert p.status is SolverStatus.UNKNOWN
    with pytest.raises(ValueError):
        p.status = "maybe"


@pytest.mark.parametrize("name,body,realizable", mission_cases.KNOWN[:2])
def test_synthesis_answers_with_a_frozen_result_and_a_game_status(name, body, realizable):
    s = rimmp_fm.synthesize(rimmp_fm.load_spec(mission_cases.abstract_spec(body)))
    assert type(s.status) is GameStatus
    assert s.status == ("realizable" if realizable else "unrealizable")
    assert s.to_json()["status"] == s.status and json.dumps(s.status) == f'"{s.status.value}"'
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.explanation = ""  # type: ignore[misc]


def test_certify_kmax_is_the_deprecated_spelling_of_k_max(tmp_path):
    with pytest.warns(DeprecationWarning, match="k_max"), pytest.raises(TypeError, match="both"):
        rimmp_fm.certify(cases.SIMPLE, tmp_path / "b", k_max=3, kmax=4)


def test_simulate_strategy_steps_is_the_deprecated_spelling_of_mission_steps():
    with pytest.warns(DeprecationWarning, match="mission_steps"), \
            pytest.raises(TypeError, match="both"):
        rimmp_fm.simulate(cases.SIMPLE, mission_steps=2, strategy_steps=3)


def test_the_package_says_it_is_typed():
    assert (ROOT / "rimmp_fm" / "py.typed").is_file()
    assert '"rimmp_fm" = ["py.typed"]' in (ROOT / "pyproject.toml").read_text()
