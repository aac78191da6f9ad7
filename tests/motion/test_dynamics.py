"""The unicycle of seed Eq. (1): exact steps, no reversing."""
import numpy as np
import pytest

from rimmp_fm.motion import Limits, State, arc, step
from rimmp_fm.motion.dynamics import wrap


def euler(x, y, th, v, a, w, t, n=100_000):
    h = t / n
    for _ in range(n):
        x, y = x + h * v * np.cos(th), y + h * v * np.sin(th)
        th, v = th + h * w, v + h * a
    return x, y, th, v


@pytest.mark.parametrize("v, a, w", [(0.8, 0.5, 1.2), (1.0, -0.4, -1.5), (0.3, 0.0, 0.0),
                                     (0.5, 0.5, 1e-3), (0.6, -0.2, 0.0099), (0.0, 0.5, 0.7)])
def test_closed_form_matches_fine_euler(v, a, w):
    t = 1.0
    exact = arc(0.5, -1.0, 0.3, v, a, w, t)
    approx = euler(0.5, -1.0, 0.3, v, a, w, t)
    assert np.allclose([float(q) for q in exact], approx, atol=2e-5)


def test_series_and_closed_form_agree_at_the_switch():
    below = arc(0, 0, 0.2, 0.7, 0.3, 0.00999, 1.0)
    above = arc(0, 0, 0.2, 0.7, 0.3, 0.01001, 1.0)
    assert np.allclose(below[:2], above[:2], atol=1e-4)   # a continuous family


def test_arc_broadcasts_over_candidates():
    w = np.linspace(-1.5, 1.5, 7)
    x, y, th, v = arc(0, 0, 0, 1.0, 0.0, w[:, None], np.array([0.05, 0.1])[None, :])
    assert x.shape == (7, 2)
    assert np.allclose(th[:, 1], 0.1 * w)


def test_braking_stops_exactly_at_zero_and_does_not_reverse():
    s = State(0.0, 0.0, 0.0, 0.3, 0.0)
    s2 = step(s, -1.0, 0.5, 1.0)             # would reach v = -0.7 without the clamp
    assert s2.v == 0.0
    assert s2.x == pytest.approx(0.3 ** 2 / 2, abs=2e-3)   # ≈ v²/(2B), bent by ω
    assert s2.theta == pytest.approx(0.5)    # the robot still turns, standing
    assert np.hypot(s2.x, s2.y) <= 0.3 ** 2 / 2 + 1e-12


def test_speed_never_negative_under_random_inputs():
    rng = np.random.default_rng(7)
    s = State(0, 0, 0, 0.5, 0)
    for _ in range(2000):
        s = step(s, float(rng.uniform(-1.0, 0.5)), float(rng.uniform(-1.5, 1.5)),
                 float(rng.uniform(0.01, 0.3)))
        assert s.v >= 0.0


def test_limits_from_the_spec_robot():
    from motion_cases import load
    lim = Limits.of(load("warehouse.rimmp").robot("R1"))
    assert (lim.B, lim.A, lim.vmax, lim.turn, lim.eps, lim.radius) == (1.0, 0.5, 0.75, 1.5,
                                                                       0.1, 0.3)
    assert Limits.of(load("zigzag.rimmp").robot("R1")).turn == 1.5   # the default


def test_wrap():
    assert wrap(3 * np.pi / 2) == pytest.approx(-np.pi / 2)
    assert wrap(np.pi) == pytest.approx(np.pi)


def test_the_scalar_step_matches_the_broadcast_arc_on_both_branches():
    from rimmp_fm.motion.dynamics import _arc1
    rng = np.random.default_rng(7)
    for _ in range(2000):
        x, y, th = rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-np.pi, np.pi)
        v, a, t = rng.uniform(0, 1), rng.uniform(-1, 0.5), rng.uniform(0, 0.1)
        w = rng.choice([0.0, rng.uniform(-0.1, 0.1), rng.uniform(-1.5, 1.5)])
        got = _arc1(x, y, th, v, a, w, t)
        want = tuple(float(q) for q in arc(x, y, th, v, a, w, t))
        assert np.allclose(got, want, rtol=0, atol=1e-12), (x, y, th, v, a, w, t)
