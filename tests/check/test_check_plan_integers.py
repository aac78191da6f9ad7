"""The plan checker's integer tests decide exactly what the Fraction statements of Eq. (2) say.

``check_motion`` brings every point, facet and half-plane to a common denominator once
and compares signs and squares of integers.  Here each integer test is compared, on
seeded random Fractions with long and mixed denominators (and on the boundary cases
where the Fraction quantity is exactly zero or exactly the radius), with the
Fraction statement written out directly.
"""
from __future__ import annotations

import random
from fractions import Fraction as F

from rimmp_fm.check.plan import _implies_row, _in_row, _int_point, _int_row, _keeps_disc, \
    _separates


def _frac(rng: random.Random) -> F:
    den = rng.choice([1, 2, 3, 4, 7, 10, 97, 1024, 99991, 10 ** 12 + 39])
    return F(rng.randint(-20 * den, 20 * den), den)


def _radius(rng: random.Random) -> F:
    return rng.choice([F(0), F(1, 4), F(1, 3), F(5, 2), F(7, 1000)])


def _norm_at_least(d: F, r: F, hx: F, hy: F, strict: bool) -> bool:
    """d >= r‖h‖ (> if strict), by squares of Fractions."""
    rhs = r * r * (hx * hx + hy * hy)
    return d > 0 and d * d > rhs if strict else d >= 0 and d * d >= rhs


def _cases(seed: int, n: int = 400):
    rng = random.Random(seed)
    for _ in range(n):
        yield rng, _frac(rng), _frac(rng), _frac(rng), (_frac(rng), _frac(rng)), _radius(rng)


def test_membership_is_the_sign_of_h_dot_p_minus_c():
    for rng, hx, hy, c, p, _ in _cases(1):
        if rng.random() < 0.3:   # p exactly on the line: the strict and closed cases differ
            c = hx * p[0] + hy * p[1]
        for strict in (False, True):
            v = hx * p[0] + hy * p[1] - c
            assert _in_row(_int_row(hx, hy, c) + (strict,), _int_point(*p)) == \
                (v < 0 if strict else v <= 0)


def test_a_waypoint_keeps_the_disc_inside_a_facet_exactly():
    hits = 0
    for rng, nx, ny, c, p, r in _cases(2):
        if nx == ny == 0:
            continue
        if rng.random() < 0.3:   # c - n·p exactly r‖n‖ for a rational norm
            nx, ny = F(3) * nx / abs(nx) if nx else F(3), F(4)
            c = nx * p[0] + ny * p[1] + r * 5
        want = _norm_at_least(c - nx * p[0] - ny * p[1], r, nx, ny, False)
        hits += want
        assert _keeps_disc(_int_row(nx, ny, c), _int_point(*p), r.numerator, r.denominator) == want
    assert 0 < hits


def test_a_half_plane_implies_a_shrunk_facet_exactly():
    seen = set()
    for rng, nx, ny, c, _, r in _cases(3):
        if nx == ny == 0:
            continue
        lam = rng.choice([F(1), F(2, 3), F(-1), F(10 ** 9, 7), F(0)])
        hx, hy = lam * nx, lam * ny
        if rng.random() < 0.2:   # not parallel
            hx += 1
        hc = rng.choice([_frac(rng), lam * (c - r * 5) if (nx, ny) == (3, 4) else lam * c])
        if hx * ny != hy * nx:
            want = False
        else:
            lam0 = hx / nx if nx != 0 else hy / ny
            want = lam0 > 0 and _norm_at_least(c - hc / lam0, r, nx, ny, False)
        seen.add(want)
        for strict in (False, True):
            assert _implies_row(_int_row(hx, hy, hc) + (strict,), _int_row(nx, ny, c),
                                r.numerator, r.denominator) == want
    assert seen == {False, True}


def test_a_half_plane_keeps_the_disc_off_an_obstacle_exactly():
    seen = set()
    for rng, hx, hy, c, _, r in _cases(4):
        verts = [(_frac(rng), _frac(rng)) for _ in range(rng.randint(1, 4))]
        if rng.random() < 0.5:   # push the line away so that some separate
            c = min(hx * x + hy * y for x, y in verts) - rng.choice([F(0), r, F(3)]) * \
                (abs(hx) + abs(hy))
        for strict in (False, True):
            want = not (hx == 0 and hy == 0) and all(
                _norm_at_least(hx * x + hy * y - c, r, hx, hy, not strict) for x, y in verts)
            seen.add(want)
            assert _separates(_int_row(hx, hy, c) + (strict,), [_int_point(*v) for v in verts],
                              r.numerator, r.denominator) == want
    assert seen == {False, True}
