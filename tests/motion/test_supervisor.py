"""Seed Def. 7 with DESIGN.md's corrections: S(v), d∞ to a disc, a = -B on override."""
import numpy as np
import pytest

from rimmp_fm.motion import Supervisor
from rimmp_fm.motion.shapes import linf_pairs, linf_to_disc

WAREHOUSE = Supervisor(A=0.5, B=1.0, eps=0.1, V=0.8, Ds=0.3)


def test_S_is_the_design_formula_and_equals_the_seeds_margin():
    rng = np.random.default_rng(1)
    for _ in range(200):
        A, B, e, V, D = rng.uniform(0, 2), rng.uniform(0.1, 3), rng.uniform(0.01, 0.5), \
            rng.uniform(0, 2), rng.uniform(0, 1)
        sup = Supervisor(A=A, B=B, eps=e, V=V, Ds=D)
        v = rng.uniform(0, 3)
        design = v * v / (2 * B) + V * v / B + D + (A / B + 1) * (A * e * e / 2 + e * (v + V))
        assert sup.S(v) == pytest.approx(design)
        assert sup.seed_margin(v) == pytest.approx(design)
        assert sup.s(v) == pytest.approx(v * v / (2 * B) + V * v / B + D)


def test_S_numbers_of_the_warehouse_robot():
    assert WAREHOUSE.S(0.0) == pytest.approx(0.3 + 1.5 * (0.0025 + 0.08))      # 0.42375
    assert WAREHOUSE.S(0.75) == pytest.approx(0.28125 + 0.6 + 0.3 + 1.5 * (0.0025 + 0.155))


def test_linf_distance_to_a_disc_is_the_minimum_over_its_points():
    rng = np.random.default_rng(2)
    ang = np.linspace(0, 2 * np.pi, 20001)
    for _ in range(200):
        p, c, r = rng.uniform(-3, 3, 2), rng.uniform(-3, 3, 2), rng.uniform(0.05, 1.5)
        # the minimum of the ∞-norm over a disc is attained on its boundary (or is 0 inside)
        ring = c + r * np.stack([np.cos(ang), np.sin(ang)], 1)
        brute = 0.0 if np.hypot(*(p - c)) <= r else np.abs(ring - p).max(axis=1).min()
        d = linf_to_disc(p, [c], [r])[0]
        assert brute - 1e-3 <= d <= brute + 1e-12       # sampling only over-estimates
        assert linf_pairs(p[None], c[None], np.array([r]))[0] == d
        # exactly: the square [p ± d]² touches the disc, and a smaller one misses it
        def gap(s):
            return np.hypot(*np.maximum(np.abs(p - c) - s, 0.0)) - r
        assert gap(d) <= 1e-9
        if d > 1e-6:
            assert gap(d - 1e-6) > 0


def test_linf_is_not_the_norm_to_the_euclidean_closest_point():
    # p = (3, 1), unit disc at 0: the Euclidean-closest point (3, 1)/√10 is 2.05 away in
    # the ∞-norm, but the disc point (1, 0.x) is only 2 away (DESIGN.md "Braking invariant")
    p, c, r = np.array([3.0, 1.0]), np.array([0.0, 0.0]), 1.0
    closest = c + r * p / np.hypot(*p)
    assert linf_to_disc(p, [c], [r])[0] == pytest.approx(2.0)
    assert np.abs(p - closest).max() > 2.05


def test_safe_proposals_pass_with_a_clipped_to_the_bounds():
    a, w, iv = WAREHOUSE.decide(0.0, 0, 0, 0.5, (0.9, 0.4), np.array([[10.0, 0.0]]), [0.3])
    assert (a, w, iv) == (0.5, 0.4, None)
    a, w, iv = WAREHOUSE.decide(0.0, 0, 0, 0.5, (-3.0, 0.4), np.zeros((0, 2)), [])
    assert (a, iv) == (-1.0, None)


def test_unsafe_brakes_with_minus_B_not_the_seeds_minus_A():
    v = 0.6
    d = float(WAREHOUSE.S(v)) - 0.01          # just inside the margin
    c = np.array([[d + 0.3, 0.0]])            # disc of radius 0.3: d∞ = d
    a, w, iv = WAREHOUSE.decide(2.0, 0, 0, v, (0.5, 1.0), c, [0.3])
    assert a == -WAREHOUSE.B and a != -WAREHOUSE.A and w == 0.0
    assert iv is not None and iv.d_inf == pytest.approx(d) and iv.proposed == (0.5, 1.0)
    assert iv.S == pytest.approx(float(WAREHOUSE.S(v)))
    # at exactly d∞ = S(v) it is not safe (safe is strict)
    c = np.array([[float(WAREHOUSE.S(v)) + 0.3, 0.0]])
    assert WAREHOUSE.decide(0.0, 0, 0, v, (0.5, 0.0), c, [0.3])[2] is not None


def test_a_disabled_supervisor_passes_everything():
    off = Supervisor(A=0.5, B=1.0, eps=0.1, V=0.8, Ds=0.3, enabled=False)
    assert off.decide(0.0, 0, 0, 1.0, (0.5, 0.2), np.array([[0.1, 0.0]]), [0.3]) == \
        (0.5, 0.2, None)
