"""The DWA in the tunnels: zigzag's plan through the four walls, and single decisions."""
import numpy as np
import pytest

import rimmp_fm
from rimmp_fm.motion import DWA, Limits, State, Supervisor, simulate
from rimmp_fm.motion.shapes import Tunnel

from motion_cases import load

LIM = Limits(B=1.0, A=0.5, vmax=1.0, turn=1.5, eps=0.1, radius=0.25)
SUP = Supervisor(A=0.5, B=1.0, eps=0.1, V=0.8, Ds=0.25)
BOX = Tunnel.from_rows([(1, 0, 10), (-1, 0, 0), (0, 1, 5), (0, -1, 0)])   # [0,10]x[0,5]
NONE = (np.zeros((0, 2)), np.zeros(0))


@pytest.fixture(scope="module")
def zigzag():
    spec = load("zigzag.rimmp")
    return spec, rimmp_fm.plan(spec)


@pytest.fixture(scope="module")
def run(zigzag):
    spec, plan = zigzag
    return simulate(spec, plan=plan, obstacles="none", dt=0.05)


def test_zigzag_reaches_the_exit_through_the_four_walls(run, zigzag):
    spec, plan = zigzag
    assert run.ok and run.goal_reached and not run.violations
    assert len(run.reports) == plan.k == 10
    assert all(r.reached and r.distance <= 0.1 for r in run.reports)
    end = np.array([run.traj["x"][-1], run.traj["y"][-1]])
    goal = np.array([float(c) for c in plan.waypoints[-1]])
    assert np.hypot(*(end - goal)) <= 0.1 and run.traj["v"][-1] == 0.0
    # it threads the walls: left of w1, right of w4 at the end, above and below in turn
    x = run.traj["x"]
    assert x[0] < 3 and x[-1] > 16
    assert run.time < 90


def test_zigzag_stays_in_the_tunnel_of_each_step(run):
    assert run.max_tunnel_violation <= run.tunnel_tol
    for seg in run.segments:           # recheck from the samples, independently
        mask = run.traj["segment"] == seg.index
        P = np.stack([run.traj["x"][mask], run.traj["y"][mask]], 1)
        assert np.all(seg.tunnel.values(P) <= 1e-6)
    assert min(run.static_clearance.values()) >= 0
    assert run.workspace_clearance >= -1e-9


def test_speed_stays_in_its_bounds(run):
    v = run.traj["v"]
    assert v.min() >= 0 and v.max() <= LIM.vmax + 1e-12
    assert np.all(np.abs(run.traj["omega"]) <= LIM.turn + 1e-12)
    a = np.diff(v) / np.diff(run.traj["t"])
    assert a.min() >= -LIM.B - 1e-9 and a.max() <= LIM.A + 1e-9


def test_at_rest_facing_away_it_turns_on_the_spot():
    dwa = DWA(LIM, 0.1, SUP)
    p = dwa.propose(State(5, 2.5, np.pi, 0.0), np.array([8.0, 2.5]), BOX, 0.0, 0.1, *NONE)
    assert not p.fallback
    assert abs(p.omega) == pytest.approx(LIM.turn)   # as fast as allowed
    assert p.a * 0.1 <= 0.05 + 1e-12                 # and hardly moves (v_des = 0)


def test_candidates_that_would_leave_the_tunnel_are_rejected():
    dwa = DWA(LIM, 0.1, SUP)
    # 0.6 m from the wall x = 10 at 1 m/s heading into it: only a hard brake keeps the
    # straight stop (v²/2B = 0.5 m after the period) inside
    s = State(9.4, 2.5, 0.0, 1.0)
    p = dwa.propose(s, np.array([12.0, 2.5]), BOX, 0.0, 0.1, *NONE)
    v_next = 1.0 + p.a * 0.1
    assert v_next <= np.sqrt(2 * 1.0 * (10 - 9.4 - 0.1 * 1.0)) + 1e-9
    # and with no room left at all the planner brakes straight
    s = State(9.6, 2.5, 0.0, 1.0)
    p = dwa.propose(s, np.array([12.0, 2.5]), BOX, 0.0, 0.1, *NONE)
    assert p.fallback and (p.a, p.omega) == (-1.0, 0.0)


def test_an_obstacle_ahead_is_avoided_or_braked_for():
    dwa = DWA(LIM, 0.1, SUP)
    s = State(2.0, 2.5, 0.0, 1.0)
    free = dwa.propose(s, np.array([9.0, 2.5]), BOX, 1.0, 0.1, *NONE)
    blocked = dwa.propose(s, np.array([9.0, 2.5]), BOX, 1.0, 0.1,
                          np.array([[3.4, 2.5]]), np.array([0.3]))
    assert blocked.a < free.a
