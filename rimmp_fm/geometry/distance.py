"""The ∞-norm distance from a point to a convex polygon (DESIGN.md "Braking
invariant": d∞(p, O) is the minimum of ‖p - q‖∞ over the points q of O)."""
from __future__ import annotations

from fractions import Fraction
from itertools import product
from typing import Sequence

from ._num import to_point
from .polygon import ConvexPolygon


def linf_distance_to_polygon(p: Sequence[object], poly: ConvexPolygon) -> Fraction:
    """min over q in ``poly`` of ‖p - q‖∞, exactly (0 if p is in ``poly``).

    The answer is the smallest s for which the square [p - s, p + s]² meets
    the polygon.  At that s the two convex sets touch with disjoint interiors,
    so an extreme point of their contact set is a polygon vertex v (s is
    ‖p - v‖∞) or a square corner p + s·σ, σ in {±1}², inside an edge h·q = c
    whose outer side holds p (s is (c - h·p) / (h·σ) with h·σ < 0).  Every candidate whose witness point is
    in the polygon is an upper bound, and the least of them is the minimum.
    """
    q = to_point(p)
    if poly.contains(q):
        return Fraction(0)
    best = min(max(abs(q[0] - v[0]), abs(q[1] - v[1])) for v in poly.vertices)
    for hp in poly.halfplanes:
        for sx, sy in product((1, -1), repeat=2):
            slope = hp.h[0] * sx + hp.h[1] * sy
            if slope >= 0:
                continue  # this corner does not move towards the inner side
            # h·(q + s·σ) = c; s >= 0 only if q is on the outer side.
            s = -hp.value(q) / slope
            if 0 <= s < best and poly.contains((q[0] + s * sx, q[1] + s * sy)):
                best = s
    return best
