from fractions import Fraction as F

from hypothesis import given, settings

from rimmp_fm.geometry import (HalfPlane, HPolytope, box, intersects, linf_distance_to_polygon,
                               to_hrep)
from geom_cases import DOCK, convex_polygons, points


def linf(p, q):
    return max(abs(p[0] - q[0]), abs(p[1] - q[1]))


def linf_to_segment(p, a, b):
    """Independent oracle: max(|u(t)|, |w(t)|) is convex and piecewise linear
    in t, so its minimum over [0, 1] is at an end, a zero of u or w, or where
    |u| = |w|."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    ux, uy = p[0] - a[0], p[1] - a[1]  # p - (a + t d) = (ux - t dx, uy - t dy)
    ts = {F(0), F(1)}
    for num, den in ((ux, dx), (uy, dy), (ux - uy, dx - dy), (ux + uy, dx + dy)):
        if den != 0 and 0 <= num / den <= 1:
            ts.add(num / den)
    return min(linf(p, (a[0] + t * dx, a[1] + t * dy)) for t in ts)


def oracle(p, poly):
    if poly.contains(p):
        return F(0)
    vs = poly.vertices
    return min(linf_to_segment(p, vs[i], vs[(i + 1) % len(vs)]) for i in range(len(vs)))


def square(p, s, strict):
    return HPolytope(tuple(HalfPlane(h, c, strict) for h, c in (
        ((1, 0), p[0] + s), ((-1, 0), s - p[0]), ((0, 1), p[1] + s), ((0, -1), s - p[1]))))


def test_linf_distance_is_zero_inside_and_on_the_boundary():
    assert linf_distance_to_polygon((18, 6), DOCK) == 0
    assert linf_distance_to_polygon(("19.5", 6), DOCK) == 0


def test_linf_distance_to_a_box_is_the_larger_axis_gap():
    b = box(0, 0, 2, 1)
    assert linf_distance_to_polygon((5, 0), b) == 3
    assert linf_distance_to_polygon((3, 3), b) == 2
    assert linf_distance_to_polygon((1, F(-1, 3)), b) == F(1, 3)


def test_linf_distance_to_a_slanted_edge_is_reached_by_a_square_corner():
    # Below the dock's bottom edge 2x + 5y = 59: the square's top corner
    # (18 + s, 3 + s) touches it at 2(18 + s) + 5(3 + s) = 59, s = 8/7.
    assert linf_distance_to_polygon((18, 3), DOCK) == F(8, 7)
    assert linf_distance_to_polygon((18, 3), DOCK) == oracle((F(18), F(3)), DOCK)


def test_linf_distance_to_the_dock_vertex():
    assert linf_distance_to_polygon((21, 3), DOCK) == F(3, 2)


def test_linf_distance_matches_a_rational_grid_brute_force():
    # Brute force over the polygon's points on a 1/20 grid (an upper bound
    # that the exact answer may only beat by at most the grid step).
    grid = [(F(i, 20), F(j, 20)) for i in range(340, 391) for j in range(80, 161)]
    inside = [q for q in grid if DOCK.contains(q)]
    for p in [(F(15), F(6)), (F(18), F(10)), (F(22), F(2)), (F(16), F(3)), (F(20), F(9))]:
        d = linf_distance_to_polygon(p, DOCK)
        brute = min(linf(p, q) for q in inside)
        assert d <= brute <= d + F(1, 20)


@settings(deadline=None, max_examples=150)
@given(convex_polygons(max_points=7), points)
def test_linf_distance_agrees_with_the_segment_oracle(poly, p):
    assert linf_distance_to_polygon(p, poly) == oracle(p, poly)


@settings(deadline=None, max_examples=100)
@given(convex_polygons(max_points=7), points)
def test_linf_distance_is_the_least_square_that_meets_the_polygon(poly, p):
    d = linf_distance_to_polygon(p, poly)
    assert intersects(square(p, d, strict=False), poly)
    if d > 0:  # the open square of the same size misses the polygon
        assert square(p, d, strict=True).intersect(to_hrep(poly)).is_empty()
