"""ITMP's tunnel decoding picks the same facet side as the exact half-plane arithmetic."""
from __future__ import annotations

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from rimmp_fm.geometry import HalfPlane
from rimmp_fm.tmp.itmp import _beyond

fractions = st.fractions(min_value=-50, max_value=50, max_denominator=10**6)


@settings(max_examples=300, deadline=None)
@given(fractions, fractions, fractions, st.booleans(), fractions, fractions)
def test_beyond_is_the_complement_of_the_half_plane(hx, hy, c, strict, x, y):
    hp = HalfPlane((hx, hy), c, strict)
    p = (Fraction(x), Fraction(y))
    assert _beyond(hp, p) == hp.negate().contains(p)


def test_a_point_on_the_line_is_beyond_a_strict_half_plane_only():
    on = (Fraction(1), Fraction(2))
    closed = HalfPlane((Fraction(1), Fraction(0)), Fraction(1))
    strict = HalfPlane((Fraction(1), Fraction(0)), Fraction(1), True)
    assert not _beyond(closed, on) and _beyond(strict, on)
    assert _beyond(closed, (Fraction(3, 2), Fraction(0)))
    assert not _beyond(strict, (Fraction(1, 3), Fraction(0)))
