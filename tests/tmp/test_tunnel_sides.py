"""ITMP's tunnel decoding picks the same facet side as the exact half-plane arithmetic."""
from __future__ import annotations

from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from rimmp_fm.geometry import HalfPlane
from rimmp_fm.tmp.itmp import _beyond as _beyond_int, _int_point, _int_row


def _beyond(hp: HalfPlane, p: tuple[Fraction, Fraction]) -> bool:
    """The decoder's test on the integer forms it computes once per facet and waypoint."""
    return _beyond_int(_int_row(hp), _int_point(*p))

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


def test_every_tunnel_of_a_plan_is_the_one_of_its_segment_alone():
    """``tunnels`` (shared integer forms and outer sides) gives, segment by segment,
    the tunnel the Fraction definition gives: the first facet with both ends beyond."""
    from rimmp_fm.bench.families import zigzag
    from rimmp_fm.lang.load import load_spec
    from rimmp_fm.tmp.formulas import task_encoding
    from rimmp_fm.tmp.itmp import plan, tunnels
    spec = load_spec(zigzag(3).text)
    enc = task_encoding(spec, spec.tasks[0])
    pts = plan(spec, k_max=30).waypoints
    assert len(pts) > 5
    got = tunnels(enc, pts)
    assert len(got) == len(pts) - 1
    for (p, q), tun in zip(zip(pts, pts[1:]), got):
        want = list(enc.workspace.halfplanes)
        for _, cb in enc.cobstacles:
            want.append(next(hp for hp in cb.halfplanes
                             if hp.negate().contains(p) and hp.negate().contains(q)).negate())
        assert tun.halfplanes == tuple(want)
