
import pytest
from hypothesis import assume, given, settings, strategies as st

from rimmp_fm.geometry import (GeometryError, HalfPlane, HPolytope, box, from_hrep, polygon,
                               to_hrep)
from geom_cases import (DOCK, closure_vertices_brute, convex_polygons, degenerate_systems,
                        halfplanes, points)

X_LE_1 = HalfPlane((1, 0), 1)
X_LT_1 = HalfPlane((1, 0), 1, True)
X_GE_1 = HalfPlane((-1, 0), -1)
X_GT_1 = HalfPlane((-1, 0), -1, True)


def hpoly(*hps):
    return HPolytope(tuple(hps))


# ------------------------------------------------------------------ emptiness
def test_open_and_closed_halves_of_a_line_do_not_meet():
    p = hpoly(X_LT_1, X_GE_1)
    assert p.is_empty() and not p.has_interior() and p.witness() is None


def test_two_closed_halves_meet_in_a_line_without_interior():
    p = hpoly(X_LE_1, X_GE_1)
    assert not p.is_empty() and not p.has_interior()
    assert p.witness()[0] == 1 and p.contains(p.witness())


def test_open_strip_is_non_empty_with_interior():
    p = hpoly(X_LT_1, HalfPlane((-1, 0), 0, True))
    assert not p.is_empty() and p.has_interior() and not p.is_bounded()


def test_three_halfplanes_meeting_in_one_point():
    closed = [HalfPlane((1, 1), 0), HalfPlane((-1, 0), 0), HalfPlane((0, -1), 0)]
    assert not hpoly(*closed).is_empty()
    assert hpoly(*closed).vertices() == ((0, 0),)
    for i in range(3):
        mixed = list(closed)
        mixed[i] = HalfPlane(mixed[i].h, mixed[i].c, True)
        assert hpoly(*mixed).is_empty()


def test_triangle_with_one_open_edge_keeps_its_interior():
    t = to_hrep(polygon([(0, 0), (4, 0), (0, 4)]))
    hps = list(t.halfplanes)
    hps[0] = HalfPlane(hps[0].h, hps[0].c, True)
    p = HPolytope(tuple(hps))
    assert not p.is_empty() and p.has_interior()
    assert not p.contains((2, 0)) and p.contains((1, 1)) and p.contains((0, 2))
    assert p.vertices() == t.vertices()


def test_degenerate_zero_normals_are_the_plane_or_nothing():
    assert hpoly(HalfPlane((0, 0), 0)).has_interior()
    assert hpoly(HalfPlane((0, 0), 0, True)).is_empty()
    assert hpoly(HalfPlane((0, 0), -1)).is_empty()
    assert not hpoly(HalfPlane((0, 0), 0), *to_hrep(box(0, 0, 1, 1)).halfplanes).is_empty()


def test_the_empty_system_is_the_whole_plane():
    p = HPolytope(())
    assert not p.is_empty() and p.has_interior() and not p.is_bounded()
    with pytest.raises(GeometryError, match="unbounded"):
        p.vertices()


def _emptiness_oracle(hps):
    """Independent of Fourier–Motzkin: the set is non-empty iff its closure
    (brute-force vertices) is, and then the closure's relative interior — which
    contains the average of the closure's vertices — lies in the set."""
    verts = closure_vertices_brute(hps)
    if not verts:
        return True
    c = (sum(v[0] for v in verts) / len(verts), sum(v[1] for v in verts) / len(verts))
    return not all(hp.contains(c) for hp in hps)


@settings(deadline=None, max_examples=300)
@given(st.lists(halfplanes(), max_size=5), st.booleans())
def test_is_empty_agrees_with_a_brute_force_oracle(hps, open_box):
    # A bounding box (open or closed) keeps the closure bounded for the oracle.
    frame = [HalfPlane(h, 5, open_box) for h in ((1, 0), (-1, 0), (0, 1), (0, -1))]
    p = HPolytope(tuple(hps + frame))
    assert p.is_empty() == _emptiness_oracle(list(p.halfplanes))
    w = p.witness()
    assert (w is None) == p.is_empty()
    if w is not None:
        assert p.contains(w)


@settings(deadline=None, max_examples=300)
@given(degenerate_systems(), st.booleans())
def test_is_empty_agrees_with_the_oracle_on_degenerate_systems(hps, open_box):
    frame = [HalfPlane(h, 5, open_box) for h in ((1, 0), (-1, 0), (0, 1), (0, -1))]
    p = HPolytope(tuple(hps + frame))
    assert p.is_empty() == _emptiness_oracle(list(p.halfplanes))
    verts = closure_vertices_brute(list(p.halfplanes))
    if not p.is_empty():
        # a point or a segment closure has no interior, a polygon has one
        assert p.has_interior() == (len(p.vertices()) >= 3)
        assert set(p.vertices()) <= verts


@settings(deadline=None, max_examples=200)
@given(st.lists(halfplanes(), max_size=5))
def test_vertices_match_brute_force_enumeration(hps):
    frame = [HalfPlane(h, 5) for h in ((1, 0), (-1, 0), (0, 1), (0, -1))]
    p = HPolytope(tuple(hps + frame))
    vs = p.vertices()
    if p.is_empty():
        assert vs == ()
        return
    brute = closure_vertices_brute(list(p.closure().halfplanes))
    assert set(vs) <= brute
    assert all(p.closure().contains(v) for v in vs)
    if p.has_interior():  # then the vertices span every brute-force vertex
        poly = p.to_polygon()
        assert set(poly.vertices) == set(vs)
        assert all(poly.contains(b) for b in brute)


# ------------------------------------------------------------------ boundedness
def test_boundedness_of_wedges_strips_and_boxes():
    assert not hpoly(HalfPlane((-1, 0), 0), HalfPlane((0, -1), 0)).is_bounded()
    assert not hpoly(X_LE_1, X_GE_1).is_bounded()
    assert to_hrep(box(0, 0, 1, 1)).is_bounded()
    assert hpoly(X_LT_1, X_GT_1).is_bounded()  # empty


def test_unbounded_polytope_has_no_vertex_list_or_polygon():
    wedge = hpoly(HalfPlane((-1, 0), 0), HalfPlane((0, -1), 0))
    with pytest.raises(GeometryError, match="unbounded"):
        wedge.vertices()
    with pytest.raises(GeometryError):
        wedge.to_polygon()


def test_segment_closure_has_two_vertices_and_no_polygon():
    seg = hpoly(X_LE_1, X_GE_1, HalfPlane((0, 1), 2), HalfPlane((0, -1), 0))
    assert seg.vertices() == ((1, 0), (1, 2))
    with pytest.raises(GeometryError, match="without interior"):
        from_hrep(seg)


# ------------------------------------------------------------------ H/V conversion
def test_dock_round_trips_through_hrep():
    hp = to_hrep(DOCK)
    assert hp.halfplanes == DOCK.halfplanes
    assert from_hrep(hp) == DOCK
    assert hp.vertices() == DOCK.vertices  # (17, 5) is also the smallest (x, y)


@settings(deadline=None)
@given(convex_polygons())
def test_random_polygons_round_trip_through_hrep(p):
    assert from_hrep(to_hrep(p)).vertices == p.vertices


@settings(deadline=None)
@given(convex_polygons(), points)
def test_hrep_contains_the_same_points(p, q):
    assert to_hrep(p).contains(q) == p.contains(q)


def test_redundant_and_shuffled_halfplanes_give_the_same_polygon():
    hps = list(to_hrep(box(0, 0, 2, 1)).halfplanes)
    extra = [HalfPlane((1, 1), 10), hps[2], HalfPlane((1, 0), 2)]
    p = HPolytope(tuple(extra + hps[::-1]))
    assert set(from_hrep(p).vertices) == {(0, 0), (2, 0), (2, 1), (0, 1)}
    assert from_hrep(p).vertices[0] == (2, 1)  # the first supporting facet is y <= 1


def test_intersect_of_two_boxes_is_their_overlap():
    both = to_hrep(box(0, 0, 2, 2)).intersect(to_hrep(box(1, 1, 3, 3)))
    # y >= 0 supports no edge of the overlap, x <= 2 is the first that does
    assert from_hrep(both).vertices == ((2, 1), (2, 2), (1, 2), (1, 1))
    apart = to_hrep(box(0, 0, 1, 1)).intersect(to_hrep(box(2, 2, 3, 3)))
    assert apart.is_empty() and apart.vertices() == ()


def test_hpolytope_rejects_non_halfplanes():
    with pytest.raises(GeometryError, match="item 0"):
        HPolytope(((1, 0, 1),))


@settings(deadline=None, max_examples=50)
@given(convex_polygons(), convex_polygons(), points)
def test_intersect_contains_exactly_the_common_points(a, b, q):
    both = to_hrep(a).intersect(to_hrep(b))
    assert both.contains(q) == (a.contains(q) and b.contains(q))
    assume(not both.is_empty())
    assert a.contains_polygon(both) and b.contains_polygon(both)
