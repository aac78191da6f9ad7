from fractions import Fraction as F

import pytest
from hypothesis import given, settings, strategies as st

from rimmp_fm.geometry import (GeometryError, HalfPlane, HPolytope, box, from_hrep, grow,
                               intersects, norm_upper, point_in, shrink, to_hrep)
from geom_cases import DOCK, UNIT_VECTORS, convex_polygons, segment_points

radii = st.fractions(min_value=0, max_value=3, max_denominator=10)


def boundary_points(poly, k=2):
    n = len(poly.vertices)
    for i in range(n):
        yield from segment_points(poly.vertices[i], poly.vertices[(i + 1) % n], k)


def disc_samples(center, r):
    """Rational points at distance exactly r from center (the hardest ones)."""
    for u in UNIT_VECTORS:
        yield (center[0] + r * u[0], center[1] + r * u[1])


# ------------------------------------------------------------------ grow
def test_grow_box_by_pythagorean_normals_is_exact():
    g = grow(box(0, 0, 2, 1), F(1, 2))
    assert g.halfplanes == (HalfPlane((0, -1), F(1, 2)), HalfPlane((1, 0), F(5, 2)),
                            HalfPlane((0, 1), F(3, 2)), HalfPlane((-1, 0), F(1, 2)))
    assert from_hrep(g) == box(F(-1, 2), F(-1, 2), F(5, 2), F(3, 2))


def test_grow_dock_moves_each_facet_by_r_times_norm_upper():
    r = F(3, 10)
    g = grow(DOCK, r)
    for old, new in zip(DOCK.halfplanes, g.halfplanes):
        assert new.h == old.h and new.c == old.c + r * norm_upper(old.h)
    assert g.contains((F(167, 10), 6)) and not g.contains((F(166, 10), 6))


def test_grow_by_zero_is_the_polygon():
    assert from_hrep(grow(DOCK, 0)) == DOCK


@settings(deadline=None, max_examples=60)
@given(convex_polygons(max_points=6), radii)
def test_grow_contains_every_point_within_r_of_the_polygon(p, r):
    g = grow(p, r)
    for q in boundary_points(p):
        for x in disc_samples(q, r):
            assert g.contains(x)
    assert g.contains(p.centroid)


@settings(deadline=None, max_examples=40)
@given(convex_polygons(max_points=6), radii)
def test_grow_contains_the_polygon_and_its_offset_facets(p, r):
    g = grow(p, r)
    assert from_hrep(g).contains_polygon(p)
    # Along each outward unit normal from an edge midpoint, the point at
    # distance r is inside the closed grown facet.
    for i, hp in enumerate(p.halfplanes):
        a, b = p.vertices[i], p.vertices[(i + 1) % len(p.vertices)]
        m = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        n = norm_upper(hp.h)
        if n * n == hp.h[0] ** 2 + hp.h[1] ** 2:  # rational unit normal
            x = (m[0] + r * hp.h[0] / n, m[1] + r * hp.h[1] / n)
            assert g.halfplanes[i].value(x) == 0


def test_grow_keeps_strict_halfplanes_strict():
    hp = HPolytope((HalfPlane((1, 0), 1, True),))
    assert grow(hp, 1).halfplanes == (HalfPlane((1, 0), 2, True),)


def test_grow_rejects_a_negative_radius():
    with pytest.raises(GeometryError, match="radius must be >= 0"):
        grow(DOCK, -1)
    with pytest.raises(GeometryError, match="shrink"):
        shrink(DOCK, F(-1, 2))


# ------------------------------------------------------------------ shrink
def test_shrink_box_is_the_inner_box():
    assert from_hrep(shrink(box(0, 0, 4, 2), F(1, 2))) == box(F(1, 2), F(1, 2), F(7, 2), F(3, 2))


def test_shrink_too_far_is_empty():
    assert shrink(box(0, 0, 4, 2), 1).vertices() == ((1, 1), (3, 1))  # a segment
    assert shrink(box(0, 0, 4, 2), 2).is_empty()


@settings(deadline=None, max_examples=60)
@given(convex_polygons(max_points=6), radii)
def test_shrink_keeps_the_whole_disc_inside(p, r):
    s = shrink(p, r)
    if s.is_empty():
        return
    verts = s.vertices()
    c = (sum(v[0] for v in verts) / len(verts), sum(v[1] for v in verts) / len(verts))
    for v in list(verts) + [c]:
        for x in disc_samples(v, r):
            assert p.contains(x)


@settings(deadline=None)
@given(convex_polygons(max_points=6), radii)
def test_shrink_then_grow_stays_inside_the_polygon(p, r):
    s = shrink(p, r)
    if not s.has_interior():
        return
    assert p.contains_polygon(grow(from_hrep(s), r).intersect(to_hrep(p)))
    assert p.contains_polygon(s)


def test_shrink_accepts_hpolytopes():
    assert shrink(to_hrep(box(0, 0, 2, 2)), F(1, 2)).contains((F(1, 2), F(3, 2)))


# ------------------------------------------------------------------ intersects
def test_boxes_sharing_an_edge_meet_but_not_their_interiors():
    a, b = box(0, 0, 1, 1), box(1, 0, 2, 1)
    assert intersects(a, b) and not intersects(a, b, strict=True)


def test_boxes_sharing_a_corner_meet_in_one_point():
    a, b = box(0, 0, 1, 1), box(1, 1, 2, 2)
    assert intersects(a, b) and not intersects(a, b, strict=True)
    assert to_hrep(a).intersect(to_hrep(b)).vertices() == ((1, 1),)


def test_overlapping_and_disjoint_shapes():
    assert intersects(DOCK, box(19, 7, 21, 9), strict=True)
    assert not intersects(DOCK, box(17, 8, 18, 9))  # above the slanted top edge
    corner = box(0, 0, 17, 5)  # touches the dock's vertex (17, 5) only
    assert intersects(DOCK, corner) and not intersects(DOCK, corner, strict=True)


def test_intersects_respects_strict_halfplanes():
    open_right = HPolytope((HalfPlane((-1, 0), -1, True),))  # x > 1
    assert not intersects(box(0, 0, 1, 1), open_right)
    assert intersects(box(0, 0, F(101, 100), 1), open_right)


def test_grown_obstacle_meets_a_box_at_distance_r():
    obstacle, other = box(0, 0, 1, 1), box(2, 0, 3, 1)
    assert not intersects(grow(obstacle, F(99, 100)), other)
    assert intersects(grow(obstacle, 1), other)
    assert not intersects(grow(obstacle, 1), other, strict=True)


@settings(deadline=None)
@given(convex_polygons(max_points=5), convex_polygons(max_points=5))
def test_intersects_is_symmetric_and_agrees_with_containment(a, b):
    assert intersects(a, b) == intersects(b, a)
    assert intersects(a, b, strict=True) <= intersects(a, b)
    if any(a.contains(v) for v in b.vertices):
        assert intersects(a, b)
    if a.contains(b.centroid, strict=True):
        assert intersects(a, b, strict=True)


def test_point_in_accepts_both_representations():
    assert point_in((18, 6), DOCK) and point_in((18, 6), to_hrep(DOCK))
    assert not point_in((1, 5), HPolytope((HalfPlane((1, 0), 1, True),)))
