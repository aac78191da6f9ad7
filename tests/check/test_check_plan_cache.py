"""A CheckCache shares the exact motion check of (radius, waypoints, tunnels) between
plans, and only that: the verdict of every check is the one without the cache, a plan
that moves a waypoint is checked afresh, and the discrete states are re-checked each time."""
from __future__ import annotations

import json
from pathlib import Path

import rimmp_fm
from rimmp_fm.check.decode import plan_from_json
from rimmp_fm.check.plan import CheckCache, check_plan

ROOT = Path(__file__).resolve().parents[2]


def _zigzag():
    spec = rimmp_fm.load_spec(ROOT / "specs/zigzag.rimmp")
    record = json.loads((ROOT / "certificates/zigzag/plans/reach.json").read_text())
    return spec, record


def _check(spec, record, cache=None):
    return check_plan(spec, plan_from_json(record, spec.task("go").var_types()),
                      problem="reach", cache=cache)


def _verdict(res):
    return [(f.code, f.step, f.detail) for f in res.failures]


def test_a_cached_motion_check_gives_the_verdict_of_a_fresh_one():
    spec, record = _zigzag()
    cache = CheckCache(spec)
    assert _check(spec, record, cache).ok and _check(spec, record, cache).ok
    assert cache.hits == 1 and len(cache.motion) == 1


def test_a_motion_failure_is_replayed_from_the_cache_exactly():
    spec, record = _zigzag()
    record["waypoints"][1] = ["7/2", "3"]
    record["states"][1].update(px="7/2", py="3")
    cache = CheckCache(spec)
    fresh = _verdict(_check(spec, record))
    assert fresh and {c for c, _, _ in fresh} == {"motion"}
    assert _verdict(_check(spec, record, cache)) == fresh
    assert _verdict(_check(spec, record, cache)) == fresh and cache.hits == 1


def test_a_moved_waypoint_is_not_answered_by_the_cached_verdict_of_the_good_plan():
    spec, record = _zigzag()
    cache = CheckCache(spec)
    assert _check(spec, record, cache).ok
    record["waypoints"][1] = ["7/2", "3"]
    record["states"][1].update(px="7/2", py="3")
    res = _check(spec, record, cache)
    assert not res.ok and "motion" in {f.code for f in res.failures} and cache.hits == 0


def test_the_discrete_states_are_checked_again_when_the_motion_is_cached():
    spec, record = _zigzag()
    cache = CheckCache(spec)
    assert _check(spec, record, cache).ok
    record["actions"][2] = "jump"
    res = _check(spec, record, cache)
    assert [(f.code, f.step) for f in res.failures] == [("action", 2)] and cache.hits == 1


def test_a_cache_of_another_spec_object_is_not_used():
    spec, record = _zigzag()
    other = rimmp_fm.load_spec(ROOT / "specs/zigzag.rimmp")
    cache = CheckCache(other)
    assert _check(spec, record, cache).ok and not cache.motion and cache.hits == 0


def test_an_immutable_geometry_is_parsed_once_and_another_object_is_checked_afresh():
    from types import SimpleNamespace
    spec, record = _zigzag()
    plan = plan_from_json(record, spec.task("go").var_types())
    shared = SimpleNamespace(actions=plan.actions, states=plan.states, task="go",
                             waypoints=tuple(plan.waypoints),
                             tunnels=tuple(tuple(map(tuple, t)) for t in record["tunnels"]))
    cache = CheckCache(spec)
    assert check_plan(spec, shared, problem="reach", cache=cache).ok
    assert check_plan(spec, shared, problem="reach", cache=cache).ok
    assert len(cache.shared) == 2 and cache.hits == 1
    moved = list(shared.waypoints)
    moved[1] = (moved[1][0] + 100, moved[1][1])
    bad = SimpleNamespace(**{**vars(shared), "waypoints": tuple(moved)})
    assert "motion" in {f.code for f in check_plan(spec, bad, problem="reach",
                                                   cache=cache).failures}
