from fractions import Fraction as F

import pytest
from hypothesis import given, settings

from rimmp_fm import RimmpError
from rimmp_fm.geometry import ConvexPolygon, GeometryError, HalfPlane, box, polygon
from geom_cases import DOCK, DOCK_POINTS, convex_polygons, points


# ------------------------------------------------------------------ box
def test_box_has_ccw_vertices_from_the_lower_left():
    b = box(0, 0, 3, 2)
    assert b.vertices == ((0, 0), (3, 0), (3, 2), (0, 2))
    assert b.area == 6 and b.centroid == (F(3, 2), 1) and b.bbox == (0, 0, 3, 2)


def test_box_accepts_exact_decimal_strings():
    b = box("0.1", 0, "0.3", 1)
    assert b.vertices[0] == (F(1, 10), 0) and b.area == F(1, 5)


def test_box_rejects_x1_not_greater_than_x0():
    with pytest.raises(GeometryError, match=r"box: x1 \(3\) must be greater than x0 \(5\)") as e:
        box(5, 0, 3, 1)
    assert e.value.vertex_index is None


def test_box_rejects_equal_y_bounds():
    with pytest.raises(GeometryError, match=r"box: y1 \(2.5\) must be greater than y0 \(2.5\)"):
        box(0, F(5, 2), 1, F(5, 2))


def test_box_rejects_floats():
    with pytest.raises(TypeError):
        box(0.0, 0, 1, 1)


def test_geometry_error_is_a_rimmp_error_and_a_value_error():
    with pytest.raises(RimmpError):
        box(1, 0, 0, 1)
    assert issubclass(GeometryError, ValueError)


# ------------------------------------------------------------------ dock
def test_dock_polygon_is_exact():
    assert DOCK.vertices == tuple(DOCK_POINTS)
    assert DOCK.area == F(15, 2)
    assert DOCK.bbox == (17, 4, F(39, 2), 8)
    assert DOCK.centroid == (F(331, 18), 6)
    assert DOCK.float_vertices() == [(17.0, 5.0), (19.5, 4.0), (19.5, 8.0), (17.0, 7.0)]


def test_dock_halfplanes_follow_the_edges_in_vertex_order():
    assert DOCK.halfplanes == (
        HalfPlane((-2, -5), -59), HalfPlane((2, 0), 39), HalfPlane((-2, 5), 1),
        HalfPlane((-1, 0), -17))
    n = len(DOCK.vertices)
    for i, hp in enumerate(DOCK.halfplanes):
        assert hp.value(DOCK.vertices[i]) == 0 == hp.value(DOCK.vertices[(i + 1) % n])
        assert hp.value(DOCK.centroid) < 0


def test_dock_contains_boundary_unless_strict():
    assert DOCK.contains(("19.5", 6)) and not DOCK.contains(("19.5", 6), strict=True)
    assert DOCK.contains((18, 6), strict=True)
    assert not DOCK.contains((17, 4)) and not DOCK.contains((20, 6))


def test_clockwise_input_is_normalized_keeping_the_first_vertex():
    cw = polygon(DOCK_POINTS[::-1])
    assert cw.vertices == (DOCK_POINTS[3], DOCK_POINTS[0], DOCK_POINTS[1], DOCK_POINTS[2])
    assert cw.area == DOCK.area


def test_contains_polygon_checks_vertices_and_strictness():
    outer = box(0, 0, 10, 10)
    assert outer.contains_polygon(box(1, 1, 2, 2), strict=True)
    assert outer.contains_polygon(box(0, 0, 2, 2))
    assert not outer.contains_polygon(box(0, 0, 2, 2), strict=True)
    assert not outer.contains_polygon(box(9, 9, 11, 10))
    assert outer.contains_polygon(outer)


@settings(deadline=None)
@given(convex_polygons())
def test_random_polygon_measures_are_consistent(p):
    assert p.area > 0
    assert p.contains(p.centroid, strict=True)
    x0, y0, x1, y1 = p.bbox
    assert all(x0 <= x <= x1 and y0 <= y <= y1 for x, y in p.vertices)


@settings(deadline=None)
@given(convex_polygons(), points)
def test_contains_agrees_with_the_halfplanes(p, q):
    assert p.contains(q) == all(hp.contains(q) for hp in p.halfplanes)
    assert p.contains(q, strict=True) == all(hp.contains(q, strict=True) for hp in p.halfplanes)


# ------------------------------------------------------------------ errors
def _err(points):
    with pytest.raises(GeometryError) as e:
        polygon(points)
    return e.value


def test_polygon_rejects_fewer_than_three_vertices():
    e = _err([(0, 0), (1, 0)])
    assert "at least 3 vertices, got 2" in str(e) and e.vertex_index is None


def test_polygon_rejects_a_repeated_vertex_at_its_second_occurrence():
    e = _err([(0, 0), (2, 0), (2, 2), (0, 2), (2, 0)])
    assert e.vertex_index == 4 and "vertex 4 (2, 0) repeats vertex 1" in str(e)


def test_polygon_rejects_a_malformed_vertex():
    e = _err([(0, 0), (1, 0, 5), (0, 1)])
    assert e.vertex_index == 1 and "two coordinates" in str(e)


def test_polygon_rejects_all_collinear_vertices_as_zero_area():
    e = _err([(0, 0), (1, 1), (3, 3)])
    assert "zero area" in str(e) and e.vertex_index is None


def test_polygon_rejects_a_redundant_collinear_vertex():
    e = _err([(0, 0), (1, 0), (2, 0), (2, 2), (0, 2)])
    assert e.vertex_index == 1 and "collinear with its neighbours 0 and 2" in str(e)


def test_polygon_rejects_a_spike_that_doubles_back():
    e = _err([(0, 0), (3, 0), (2, 0), (2, 2)])
    assert e.vertex_index == 1 and "degenerate" in str(e)


def test_polygon_rejects_a_bow_tie_as_self_intersecting():
    e = _err([(0, 0), (1, 1), (1, 0), (0, 1)])
    assert e.vertex_index == 2 and "self-intersecting" in str(e)
    assert "edge 2-3 crosses edge 0-1" in str(e)


def test_polygon_rejects_a_pentagram_whose_turns_all_agree():
    star = [(0, 10), (6, -8), (-10, 3), (10, 3), (-6, -8)]
    e = _err(star)
    assert "self-intersecting" in str(e) and e.vertex_index == 2


def test_polygon_rejects_a_vertex_touching_another_edge():
    e = _err([(0, 0), (4, 0), (4, 4), (2, 0), (0, 4)])
    assert "vertex 3 (2, 0) touches edge 0-1" in str(e) and e.vertex_index == 3


def test_polygon_rejects_a_reflex_vertex_in_input_order():
    arrow = [(0, 0), (4, 0), (4, 4), (2, 1), (0, 4)]
    e = _err(arrow)
    assert e.vertex_index == 3 and "reflex" in str(e) and "(2, 1)" in str(e)
    e = _err(arrow[::-1])  # clockwise input: the index is still the user's
    assert e.vertex_index == 1


def test_convex_polygon_constructor_rejects_clockwise_vertices():
    with pytest.raises(GeometryError, match="counter-clockwise") as e:
        ConvexPolygon(((0, 0), (0, 1), (1, 0)))
    assert e.value.vertex_index == 0


def test_convex_polygon_constructor_rejects_a_doubly_winding_star():
    # A convex polygon traversed twice turns left everywhere but winds twice.
    sq = [(0, 0), (1, 0), (1, 1), (0, 1)]
    with pytest.raises(GeometryError, match="winds 2 times"):
        ConvexPolygon(tuple(sq + sq))
    star = ((0, 10), (-6, -8), (10, 3), (-10, 3), (6, -8))  # CCW pentagram
    with pytest.raises(GeometryError, match="winds 2 times"):
        ConvexPolygon(star)


def test_convex_polygon_constructor_rejects_too_few_vertices():
    with pytest.raises(GeometryError, match="at least 3"):
        ConvexPolygon(((0, 0), (1, 0)))
