"""Convex polygons in V-representation: construction, validation, measures.

A :class:`ConvexPolygon` is counter-clockwise with only strict left turns and
total turning 2π, so it is convex, simple and has positive area.
:func:`polygon` accepts user input in either orientation and says exactly
which vertex is wrong when it is not such a polygon.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from typing import Iterable, Protocol, Sequence

from ._num import Point, cross, fmt_num, fmt_point, orient, sign, sub, to_fraction, to_point
from .errors import GeometryError
from .halfplane import HalfPlane


class Region(Protocol):
    """What :meth:`ConvexPolygon.contains_polygon` needs of an H-polytope (its closure's
    vertices, when bounded); a protocol, so polygon.py need not import hpolytope.py,
    which builds on it."""

    def is_bounded(self) -> bool: ...

    def vertices(self) -> tuple[Point, ...]: ...


def _half(d: Point) -> int:
    """0 for directions with angle in [0, π), 1 for [π, 2π)."""
    return 0 if d[1] > 0 or (d[1] == 0 and d[0] > 0) else 1


def _angle_less(u: Point, v: Point) -> bool:
    """Whether angle(u) < angle(v), angles in [0, 2π), exactly."""
    hu, hv = _half(u), _half(v)
    return hu < hv or (hu == hv and cross(u, v) > 0)


@dataclass(frozen=True)
class ConvexPolygon:
    """A convex polygon by its vertices, counter-clockwise, with no repeated
    or collinear-redundant vertices and positive area.

    Facet i (``halfplanes[i]``) is the edge from vertex i to vertex i+1.
    Construct directly from CCW vertices or, for user input, with :func:`polygon`.
    """

    vertices: tuple[Point, ...]

    def __post_init__(self) -> None:
        try:
            vs = tuple(to_point(v) for v in self.vertices)
        except ValueError as e:
            raise GeometryError(f"convex polygon: bad vertex: {e}") from None
        object.__setattr__(self, "vertices", vs)
        n = len(vs)
        if n < 3:
            raise GeometryError(f"convex polygon: needs at least 3 vertices, got {n}")
        dirs = [sub(vs[(i + 1) % n], vs[i]) for i in range(n)]
        for i in range(n):
            if cross(dirs[i - 1], dirs[i]) <= 0:
                raise GeometryError(
                    f"convex polygon: vertex {i} {fmt_point(vs[i])} is not a strict left turn; "
                    "vertices must be counter-clockwise and convex (polygon() normalizes)", i)
        # All turns are in (0, π); the edge direction wraps past angle 0 once
        # per full turn, so the winding number is the number of wraps.
        wraps = sum(_angle_less(dirs[(i + 1) % n], dirs[i]) for i in range(n))
        if wraps != 1:
            raise GeometryError(f"convex polygon: the boundary winds {wraps} times "
                                "(self-intersecting)")

    @cached_property
    def halfplanes(self) -> tuple[HalfPlane, ...]:
        """One closed half-plane per edge, in vertex order, normalized to coprime integers."""
        vs, n = self.vertices, len(self.vertices)
        out = []
        for i in range(n):
            a, b = vs[i], vs[(i + 1) % n]
            # Interior is on the left of a→b, so the outward normal is the right normal.
            h = (b[1] - a[1], a[0] - b[0])
            out.append(HalfPlane(h, h[0] * a[0] + h[1] * a[1]).normalized())
        return tuple(out)

    def contains(self, p: Sequence[object], strict: bool = False) -> bool:
        """Whether p is in the polygon (in its interior if ``strict``)."""
        q = to_point(p)
        vs, n = self.vertices, len(self.vertices)
        for i in range(n):
            o = orient(vs[i], vs[(i + 1) % n], q)
            if o < 0 or (strict and o == 0):
                return False
        return True

    def contains_polygon(self, other: ConvexPolygon | Region, strict: bool = False) -> bool:
        """Whether ``other`` (a ConvexPolygon or HPolytope) is a subset of this polygon.

        With ``strict``, whether the closure of ``other`` lies in the interior.
        Convexity makes checking the (closure's) vertices enough.
        """
        if isinstance(other, ConvexPolygon):
            pts: Iterable[Point] = other.vertices
        else:
            if not other.is_bounded():
                return False
            pts = other.vertices()
        return all(self.contains(p, strict) for p in pts)

    @cached_property
    def area(self) -> Fraction:
        """The exact area (shoelace formula)."""
        vs, n = self.vertices, len(self.vertices)
        return sum((cross(vs[i], vs[(i + 1) % n]) for i in range(n)), Fraction(0)) / 2

    @cached_property
    def centroid(self) -> Point:
        """The exact centroid of the polygon's area."""
        vs, n = self.vertices, len(self.vertices)
        cx = cy = Fraction(0)
        for i in range(n):
            (x0, y0), (x1, y1) = vs[i], vs[(i + 1) % n]
            w = x0 * y1 - x1 * y0
            cx += (x0 + x1) * w
            cy += (y0 + y1) * w
        return (cx / (6 * self.area), cy / (6 * self.area))

    @property
    def bbox(self) -> tuple[Fraction, Fraction, Fraction, Fraction]:
        """(xmin, ymin, xmax, ymax)."""
        xs = [v[0] for v in self.vertices]
        ys = [v[1] for v in self.vertices]
        return (min(xs), min(ys), max(xs), max(ys))

    def float_vertices(self) -> list[tuple[float, float]]:
        """The vertices as floats, for plotting only."""
        return [(float(x), float(y)) for x, y in self.vertices]


def box(x0: object, y0: object, x1: object, y1: object) -> ConvexPolygon:
    """The axis-aligned rectangle [x0, x1] × [y0, y1] (x1 > x0 and y1 > y0)."""
    x0, y0, x1, y1 = (to_fraction(v) for v in (x0, y0, x1, y1))
    if x1 <= x0:
        raise GeometryError(f"box: x1 ({fmt_num(x1)}) must be greater than x0 ({fmt_num(x0)})")
    if y1 <= y0:
        raise GeometryError(f"box: y1 ({fmt_num(y1)}) must be greater than y0 ({fmt_num(y0)})")
    return ConvexPolygon(((x0, y0), (x1, y0), (x1, y1), (x0, y1)))


def _segments_meet(a: Point, b: Point, c: Point, d: Point) -> bool:
    """Whether the closed segments ab and cd have a common point."""
    o1, o2 = sign(orient(a, b, c)), sign(orient(a, b, d))
    o3, o4 = sign(orient(c, d, a)), sign(orient(c, d, b))
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return (_on_segment(a, b, c) or _on_segment(a, b, d)
            or _on_segment(c, d, a) or _on_segment(c, d, b))


def _on_segment(a: Point, b: Point, r: Point) -> bool:
    return orient(a, b, r) == 0 and min(a[0], b[0]) <= r[0] <= max(a[0], b[0]) \
        and min(a[1], b[1]) <= r[1] <= max(a[1], b[1])


def _crossing(pts: list[Point], i: int, j: int) -> GeometryError:
    """The error for edges i and j (i < j, not adjacent) that meet: a vertex
    lying on the other edge is the culprit, else the start of the later edge."""
    n = len(pts)
    # (vertex, start of the other edge), the later-drawn vertices first
    for k, e in (((j + 1) % n, i), (j, i), (i + 1, j), (i, j)):
        if _on_segment(pts[e], pts[(e + 1) % n], pts[k]):
            return GeometryError(
                f"polygon: vertex {k} {fmt_point(pts[k])} touches edge {e}-{(e + 1) % n} "
                "(the polygon is self-intersecting)", k)
    return GeometryError(
        f"polygon: edge {j}-{(j + 1) % n} crosses edge {i}-{i + 1} "
        "(the polygon is self-intersecting)", j)


def polygon(points: Iterable[Sequence[object]]) -> ConvexPolygon:
    """A convex polygon from user vertices in either orientation.

    Clockwise input is reversed keeping vertex 0 first.  A :class:`GeometryError`
    whose ``vertex_index`` is in the input order reports, in this order: fewer
    than 3 vertices, a malformed or repeated vertex, all vertices collinear
    (zero area), a vertex collinear with its neighbours, crossing edges, and a
    reflex vertex.
    """
    pts: list[Point] = []
    for i, p in enumerate(points):
        try:
            pts.append(to_point(p))
        except ValueError as e:
            raise GeometryError(f"polygon: vertex {i}: {e}", i) from None
    n = len(pts)
    if n < 3:
        raise GeometryError(f"polygon: needs at least 3 vertices, got {n}")
    seen: dict[Point, int] = {}
    for i, p in enumerate(pts):
        if p in seen:
            raise GeometryError(
                f"polygon: vertex {i} {fmt_point(p)} repeats vertex {seen[p]}", i)
        seen[p] = i
    if all(orient(pts[0], pts[1], p) == 0 for p in pts[2:]):
        raise GeometryError("polygon: all vertices are collinear (zero area)")
    turns = [orient(pts[i - 1], pts[i], pts[(i + 1) % n]) for i in range(n)]
    for i, t in enumerate(turns):
        if t == 0:
            raise GeometryError(
                f"polygon: vertex {i} {fmt_point(pts[i])} is collinear with its neighbours "
                f"{(i - 1) % n} and {(i + 1) % n} (a degenerate or redundant vertex)", i)
    # Edge j goes from vertex j to vertex j+1; non-adjacent edges must not meet.
    for j in range(2, n):
        for i in range(0 if j < n - 1 else 1, j - 1):
            if _segments_meet(pts[i], pts[i + 1], pts[j], pts[(j + 1) % n]):
                raise _crossing(pts, i, j)
    # A simple polygon with non-collinear vertices has non-zero area; its sign
    # is the orientation, and a convex one turns that way at every vertex.
    ccw = sign(sum((cross(pts[i], pts[(i + 1) % n]) for i in range(n)), Fraction(0)))
    for i, t in enumerate(turns):
        if sign(t) != ccw:
            raise GeometryError(
                f"polygon: vertex {i} {fmt_point(pts[i])} is a reflex vertex "
                "(the polygon is not convex)", i)
    if ccw < 0:
        pts = [pts[0]] + pts[:0:-1]
    return ConvexPolygon(tuple(pts))
