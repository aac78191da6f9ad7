"""The plan checker's failures are CheckFailures whose code names the part of the
check that failed (tests match codes, people read details)."""
from __future__ import annotations

import json
from pathlib import Path

import rimmp_fm
from rimmp_fm.check.decode import plan_from_json
from rimmp_fm.check.plan import check_plan
from rimmp_fm.status import CheckFailure

ROOT = Path(__file__).resolve().parents[2]


def _zigzag():
    spec = rimmp_fm.load_spec(ROOT / "specs/zigzag.rimmp")
    record = json.loads((ROOT / "certificates/zigzag/plans/reach.json").read_text())
    return spec, record


def _check(spec, record):
    return check_plan(spec, plan_from_json(record, spec.task("go").var_types()), problem="reach")


def test_the_committed_plan_passes():
    spec, record = _zigzag()
    assert _check(spec, record).ok


def test_a_waypoint_in_an_obstacle_is_a_motion_failure_at_its_step():
    spec, record = _zigzag()
    record["waypoints"][1] = ["7/2", "3"]
    record["states"][1].update(px="7/2", py="3")
    res = _check(spec, record)
    assert not res.ok and all(isinstance(f, CheckFailure) for f in res.failures)
    assert {f.code for f in res.failures} == {"motion"}
    assert any(f.step in (0, 1) and f.where == f"step {f.step}" for f in res.failures)


def test_an_unknown_action_is_an_action_failure_and_a_short_plan_a_shape_failure():
    spec, record = _zigzag()
    record["actions"][2] = "jump"
    res = _check(spec, record)
    assert [(f.code, f.step) for f in res.failures] == [("action", 2)]
    record["actions"].pop()
    res = _check(spec, record)
    assert [f.code for f in res.failures] == ["shape"] and res.failures[0].where == ""
