"""Passive safety in action (seed Lemma 3, DESIGN.md "Braking invariant"): an
obstacle drives the robot's route backwards at the top speed V.  With the
supervisor the robot never touches it while moving, over many seeds; without
it, the same scenario ends in active collisions."""
import numpy as np
import pytest

import rimmp_fm
from rimmp_fm.motion import DWAConfig, SimConfig, head_on, simulate

from motion_cases import CORRIDOR, OPEN, load

V = 0.8
SEEDS = range(20)


def oncoming(lateral):
    return lambda route, rng: [head_on(route, rng, V, radius=0.3, robot_speed=1.0,
                                       lateral=lateral)]


@pytest.fixture(scope="module")
def worlds():
    out = {}
    for name, text in (("open", OPEN), ("corridor", CORRIDOR), ("zigzag", "zigzag.rimmp")):
        spec = load(text)
        out[name] = (spec, rimmp_fm.plan(spec))
    return out


def run(worlds, name, seed, lateral=0.1, **kw):
    spec, plan = worlds[name]
    return simulate(spec, plan=plan, seed=seed, dt=0.05, moving_speed=V,
                    obstacles=oncoming(lateral), **kw)


def assert_passively_safe(r):
    assert not r.active_collisions, r.active_collisions
    assert all(c.max_speed == 0.0 for c in r.contacts)
    assert r.invariant_violations == 0          # v > 0 → d∞ > s(v) at every sample
    assert r.goal_reached and r.ok


@pytest.mark.parametrize("name, lateral", [("open", 0.5), ("corridor", 0.1)])
def test_no_active_collision_over_many_seeds(worlds, name, lateral):
    met = 0
    for seed in SEEDS:
        r = run(worlds, name, seed, lateral)
        assert_passively_safe(r)
        met += bool(r.interventions) or min(r.moving_clearance.values()) < 1.0
    assert met == len(SEEDS)                     # every seed is a real encounter


def test_in_the_corridor_the_robot_stops_and_is_run_into_standing(worlds):
    r = run(worlds, "corridor", 3)
    assert r.contacts and not r.active_collisions
    assert r.interventions and all(iv.proposed is not None for iv in r.interventions)


def test_without_the_supervisor_the_same_scenario_collides(worlds):
    hits = [run(worlds, "corridor", seed, supervise=False) for seed in SEEDS]
    assert all(r.active_collisions for r in hits)
    assert all(not r.ok for r in hits)
    assert min(c.max_speed for r in hits for c in r.active_collisions) > 0.3
    assert all(r.invariant_violations > 0 for r in hits)


@pytest.mark.parametrize("aware", [True, False])
def test_zigzag_head_on(worlds, aware):
    """``aware=False``: a DWA that ignores the supervisor's margin — the supervisor
    alone then brakes the moving robot, and safety still holds."""
    cfg = SimConfig(dwa=DWAConfig(supervisor_aware=aware))
    braked_moving = 0
    for seed in range(6):
        r = run(worlds, "zigzag", seed, config=cfg)
        assert_passively_safe(r)
        braked_moving += any(iv.v > 0 for iv in r.interventions)
    if not aware:
        assert braked_moving > 0


def test_random_obstacles_from_the_spec_count_are_safe(worlds):
    spec, plan = worlds["open"]
    for seed in range(5):
        r = simulate(spec, plan=plan, seed=seed, dt=0.05, obstacles=3)
        assert [o.name for o in r.obstacles] == ["B1", "B2", "B3"]
        assert all(o.speed <= r.V for o in r.obstacles)
        assert_passively_safe(r)
