"""Polytopes in H-representation, possibly with strict half-planes, and the
conversions between H- and V-representations.

Emptiness, interior and boundedness are decided exactly by Fourier–Motzkin
elimination (:mod:`._fm`); vertices of the closure come from pairwise
intersections of the boundary lines.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from itertools import combinations
from typing import Sequence

from . import _fm
from ._num import Point, to_point
from .errors import GeometryError
from .halfplane import HalfPlane, line_intersection
from .hull import convex_hull
from .polygon import ConvexPolygon

_ZERO = Fraction(0)


@dataclass(frozen=True)
class HPolytope:
    """The intersection of ``halfplanes`` (the whole plane if there are none)."""

    halfplanes: tuple[HalfPlane, ...]

    def __post_init__(self) -> None:
        hps = tuple(self.halfplanes)
        for i, hp in enumerate(hps):
            if not isinstance(hp, HalfPlane):
                raise GeometryError(f"H-polytope: item {i} is not a HalfPlane: {hp!r}")
        object.__setattr__(self, "halfplanes", hps)

    def _rows(self, strict: bool | None = None) -> list[_fm.Row]:
        return [(hp.h[0], hp.h[1], hp.c, hp.strict if strict is None else strict)
                for hp in self.halfplanes]

    def contains(self, p: Sequence[object]) -> bool:
        """Whether p satisfies every half-plane (strict ones strictly)."""
        q = to_point(p)
        return all(hp.contains(q) for hp in self.halfplanes)

    def closure(self) -> "HPolytope":
        """The same half-planes made non-strict: the closure of a non-empty set."""
        return HPolytope(tuple(HalfPlane(hp.h, hp.c) for hp in self.halfplanes))

    def witness(self) -> Point | None:
        """An exact point of the set, or None if it is empty."""
        return _fm.witness(self._rows())

    def is_empty(self) -> bool:
        """Whether the set is empty, strict half-planes taken strictly
        (x < 1 ∧ x >= 1 is empty, x <= 1 ∧ x >= 1 is a line)."""
        return self.witness() is None

    def has_interior(self) -> bool:
        """Whether the set has a non-empty interior (is full-dimensional)."""
        rows = []
        for a, b, c, s in self._rows():
            if a == 0 and b == 0:
                if c < 0 or (s and c == 0):
                    return False
                continue  # the whole plane: no constraint, and no boundary
            rows.append((a, b, c, True))
        return _fm.witness(rows) is not None

    def is_bounded(self) -> bool:
        """Whether the set is bounded (the empty set is).

        A non-empty polyhedron is bounded iff its recession cone
        {d : h·d <= 0 for every h} is {0}; that is four exact feasibility
        checks, one per sign of a coordinate of d.
        """
        if self.is_empty():
            return True
        cone = [(a, b, _ZERO, False) for a, b, _, _ in self._rows()]
        one = Fraction(1)
        for extra in ((-one, _ZERO), (one, _ZERO), (_ZERO, -one), (_ZERO, one)):
            if _fm.witness(cone + [(extra[0], extra[1], _ZERO, True)]) is not None:
                return False
        return True

    def vertices(self) -> tuple[Point, ...]:
        """The vertices of the closure, counter-clockwise from the smallest (x, y).

        ``()`` if the set is empty; one point or two end points if the closure
        is a point or a segment.  A GeometryError if the set is unbounded.
        """
        if self.is_empty():
            return ()
        if not self.is_bounded():
            raise GeometryError("H-polytope: unbounded, so it has no vertex representation")
        closed = self.closure()
        # Every vertex of a bounded polyhedron is where two independent
        # boundary lines meet.
        cands = set()
        for a, b in combinations(closed.halfplanes, 2):
            p = line_intersection(a, b)
            if p is not None and closed.contains(p):
                cands.add(p)
        return convex_hull(cands)

    def intersect(self, other: "HPolytope") -> "HPolytope":
        """The intersection: the half-planes of both, self's first."""
        return HPolytope(self.halfplanes + as_hpolytope(other).halfplanes)

    def to_polygon(self) -> ConvexPolygon:
        """The closure as a ConvexPolygon (bounded, full-dimensional sets only).

        The vertices start where the first half-plane that supports an edge
        has its edge, so ``from_hrep(to_hrep(p))`` gives back ``p.vertices``.
        """
        if not self.has_interior():
            raise GeometryError("H-polytope: empty or without interior, so it is not a polygon")
        vs = self.vertices()
        n = len(vs)
        for hp in self.halfplanes:
            for i in range(n):
                if hp.on_boundary(vs[i]) and hp.on_boundary(vs[(i + 1) % n]):
                    return ConvexPolygon(vs[i:] + vs[:i])
        return ConvexPolygon(vs)  # unreachable for a bounded polygon; harmless


def as_hpolytope(shape: ConvexPolygon | HPolytope) -> HPolytope:
    """``shape`` (ConvexPolygon or HPolytope) as an HPolytope."""
    if isinstance(shape, HPolytope):
        return shape
    if isinstance(shape, ConvexPolygon):
        return HPolytope(shape.halfplanes)
    raise TypeError(f"expected a ConvexPolygon or HPolytope, got {shape!r}")


def to_hrep(poly: ConvexPolygon) -> HPolytope:
    """The H-representation: one closed half-plane per edge, in vertex order."""
    return HPolytope(poly.halfplanes)


def from_hrep(hp: HPolytope) -> ConvexPolygon:
    """The V-representation of a bounded, full-dimensional H-polytope."""
    return hp.to_polygon()
