from fractions import Fraction as F

import pytest
from hypothesis import given, settings, strategies as st

from rimmp_fm.geometry import GeometryError, HalfPlane, norm_upper
from geom_cases import points, rationals


def test_halfplane_coerces_coefficients_to_fractions():
    hp = HalfPlane((1, "0.5"), "19.5")
    assert hp.h == (F(1), F(1, 2)) and hp.c == F(39, 2)
    assert isinstance(hp.h[0], F) and hp.strict is False


def test_halfplane_rejects_floats_and_bad_normals():
    with pytest.raises(TypeError):
        HalfPlane((0.1, 0), 1)
    with pytest.raises(GeometryError):
        HalfPlane((1, 2, 3), 1)


def test_halfplane_contains_boundary_only_when_not_strict():
    closed, open_ = HalfPlane((1, 0), 1), HalfPlane((1, 0), 1, strict=True)
    assert closed.contains((1, 5)) and not open_.contains((1, 5))
    assert open_.contains((F(99, 100), 0))
    assert closed.contains((1, 5), strict=True) is False
    assert open_.contains((1, 5), strict=False) is True


def test_halfplane_value_is_h_dot_p_minus_c():
    assert HalfPlane((3, -2), 1).value((2, 1)) == 3


@settings(deadline=None)
@given(st.tuples(rationals, rationals), rationals, st.booleans(), points)
def test_negate_is_the_exact_complement(h, c, strict, p):
    hp = HalfPlane(h, c, strict)
    assert hp.negate().contains(p) == (not hp.contains(p))
    assert hp.negate().negate() == hp


@settings(deadline=None)
@given(st.tuples(rationals, rationals), rationals, st.booleans(), points)
def test_normalized_preserves_meaning_with_coprime_integers(h, c, strict, p):
    hp = HalfPlane(h, c, strict)
    n = hp.normalized()
    assert n.contains(p) == hp.contains(p)
    coeffs = (*n.h, n.c)
    assert all(x.denominator == 1 for x in coeffs)
    if any(coeffs):
        from math import gcd
        assert gcd(*(int(x) for x in coeffs)) == 1


def test_normalized_identifies_positive_multiples():
    assert HalfPlane((F(1, 2), F(3, 4)), F(1, 4)).normalized() == HalfPlane((2, 3), 1)
    assert HalfPlane((-2, 4), 6, True).normalized() == HalfPlane((-1, 2), 3, True)


def test_norm_upper_is_exact_for_pythagorean_normals():
    assert norm_upper((3, 4)) == 5
    assert norm_upper((F(3, 5), F(-4, 5))) == 1
    assert norm_upper((0, F(-7, 2))) == F(7, 2)
    assert norm_upper((0, 0)) == 0


@settings(deadline=None)
@given(st.tuples(rationals, rationals))
def test_norm_upper_bounds_the_norm_and_is_tight(h):
    n = norm_upper(h)
    sq = h[0] ** 2 + h[1] ** 2
    assert n * n >= sq
    assert n * n <= sq * (1 + F(1, 10 ** 9)) ** 2


@pytest.mark.parametrize("h", [(1, 1), (1, 2), (F(1, 10 ** 9), F(1, 10 ** 9)),
                               (10 ** 20 + 1, 1), (F(1, 3), F(1, 7))])
def test_norm_upper_bounds_irrational_norms_of_any_magnitude(h):
    n = norm_upper(h)
    sq = F(h[0]) ** 2 + F(h[1]) ** 2
    assert sq < n * n <= sq * (1 + F(1, 10 ** 9)) ** 2


def test_halfplane_str_reads_like_a_spec():
    assert str(HalfPlane((F(1, 3), -2), "1.5")) == "1/3*x - 2*y <= 1.5"
    assert str(HalfPlane((-1, 0), 0, True)) == "-x < 0"
