"""The independent plan checker: good plans pass, tampered plans MUST fail."""
from __future__ import annotations

from dataclasses import replace
from fractions import Fraction as F

import pytest

from rimmp_fm.geometry import HPolytope
from rimmp_fm.check.plan import check_plan

import cases


@pytest.fixture(scope="module")
def spec():
    return cases.load(cases.SIMPLE)


def _reasons(res):
    return [(f.step, f.reason) for f in res.failures]


def test_good_plan_passes(spec):
    res = check_plan(spec, cases.simple_good_plan(), "reach")
    assert res.ok, res.failures


def test_json_form_of_tunnels_is_accepted(spec):
    plan = cases.simple_good_plan()
    js = [[[str(h.h[0]), str(h.h[1]), str(h.c), "<" if h.strict else "<="] for h in t.halfplanes]
          for t in plan.tunnels]
    assert check_plan(spec, replace(plan, tunnels=js), "reach").ok


def test_waypoint_moved_into_the_obstacle_fails(spec):
    bad = cases.with_point(cases.simple_good_plan(), 2, (F(5), F(3)))
    res = check_plan(spec, bad, "reach")
    assert not res.ok
    steps = {s for s, r in _reasons(res) if "not inside tunnel" in r}
    assert steps == {1, 2}


def test_waypoint_moved_to_touch_the_c_obstacle_fails(spec):
    # (3.5, 3): the disc of radius 1/2 touches the wall at x = 4; tunnel recomputed to match
    plan = cases.with_point(cases.simple_good_plan(), 2, (F("3.5"), F(7)))
    bad = cases.with_point(plan, 1, (F("3.5"), F(1)))
    res = check_plan(spec, bad, "reach")
    assert any("not inside tunnel 0" in r for _, r in _reasons(res))


def test_tunnel_through_the_obstacle_fails(spec):
    plan = cases.simple_good_plan()
    ws = plan.tunnels[0].halfplanes[:4]
    # a half-plane that does not clear the grown wall: x < 3.6 (margin 0.4 < r)
    tunnels = [HPolytope(ws + (cases.hp(1, 0, "3.6", True),))] + plan.tunnels[1:]
    res = check_plan(spec, replace(plan, tunnels=tunnels), "reach")
    assert (0, "tunnel 0 has no half-plane that keeps the robot disc off obstacle wall") \
        in _reasons(res)


def test_tunnel_without_workspace_bound_fails(spec):
    plan = cases.simple_good_plan()
    hps = plan.tunnels[2].halfplanes
    t = HPolytope(hps[:2] + hps[3:])   # drops y <= 9.5: unbounded upwards
    res = check_plan(spec, replace(plan, tunnels=plan.tunnels[:2] + [t] + plan.tunnels[3:]),
                     "reach")
    assert [s for s, r in _reasons(res)] == [2]
    assert "shrunk workspace facet" in _reasons(res)[0][1]


def test_tunnels_not_intersecting_fails(spec):
    plan = cases.simple_good_plan()
    ws = plan.tunnels[0].halfplanes[:4]
    # tunnel 2 replaced by the region right of the wall: it misses p^2 = (1, 7)
    tunnels = list(plan.tunnels)
    tunnels[2] = HPolytope(ws + (cases.hp(-1, 0, "-6.5", True),))
    res = check_plan(spec, replace(plan, tunnels=tunnels), "reach")
    assert (1, "tunnels 1 and 2 do not share the witness p^2 = (1, 7)") in _reasons(res)


def test_wrong_action_fails(spec):
    plan = cases.simple_good_plan()
    res = check_plan(spec, replace(plan, actions=["move", "move", "move", "move"]), "reach")
    # the flag changes under move (frame rule) -- and the goal still holds
    assert any(s == 0 and "frame rule" in r for s, r in _reasons(res))
    res = check_plan(spec, replace(plan, actions=["mark", "mark", "move", "move"]), "reach")
    assert (1, "the precondition of mark does not hold") in _reasons(res)
    assert any(s == 1 and "effect of mark" in r for s, r in _reasons(res))
    res = check_plan(spec, replace(plan, actions=["fly", "move", "move", "move"]), "reach")
    assert (0, "'fly' is not an action of task 't'") in _reasons(res)


def test_broken_frame_rule_fails(spec):
    plan = cases.simple_good_plan()
    states = [dict(s) for s in plan.states]
    states[3]["n"] = 2                       # n jumps during a move
    states[4]["n"] = 2
    res = check_plan(spec, replace(plan, states=states), "reach")
    assert (2, "frame rule: move does not change 'n' but it goes from 0 to 2") in _reasons(res)


def test_goal_and_start_and_domains(spec):
    plan = cases.simple_good_plan()
    short = replace(plan, actions=plan.actions[:3], waypoints=plan.waypoints[:4],
                    tunnels=plan.tunnels[:3], states=plan.states[:4])
    assert (3, "the problem's goal does not hold at the last instant") in \
        _reasons(check_plan(spec, short, "reach"))
    states = [dict(s) for s in plan.states]
    states[0]["n"] = 7
    assert (0, "value 7 of 'n' is not in its domain 0..3") in \
        _reasons(check_plan(spec, replace(plan, states=states), "reach"))
    moved = cases.with_point(plan, 0, (F(1), F("1.5")))
    assert any("not at the start" in r for _, r in _reasons(check_plan(spec, moved, "reach")))


def test_source_target_and_return_to_start(spec):
    plan = cases.simple_good_plan()
    res = check_plan(spec, plan, None, source={"flag": False}, target={"flag": True}, task="t")
    assert (4, "the plan ends at (9, 1), not back at the start (1, 1)") in _reasons(res)
    res = check_plan(spec, plan, None, source={"flag": True}, task="t")
    assert (0, "source: 'flag' is False, not True") in _reasons(res)


def test_malformed_plan_is_a_failure_not_an_exception(spec):
    plan = cases.simple_good_plan()
    res = check_plan(spec, replace(plan, waypoints=plan.waypoints[:2]), "reach")
    assert not res.ok and res.failures[0].step is None
    res = check_plan(spec, replace(plan, tunnels=[[[1, 0, 3, "=="]]] * 4), "reach")
    assert not res.ok and "could not be checked" in res.failures[0].reason


def test_require_is_evaluated(spec):
    text = cases.SIMPLE.replace("  horizon 6\n", "  horizon 6\n  require G (px' - px <= 4)\n")
    s = cases.load(text)
    res = check_plan(s, cases.simple_good_plan(), "reach")   # (1,7) -> (9,7) jumps 8
    line = cases.line_of(text, "require")
    assert (None, f"require 1 (line {line}) does not hold on the plan") in _reasons(res)
