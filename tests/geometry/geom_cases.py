"""Shared ground truth and hypothesis strategies for the geometry tests."""
from __future__ import annotations

from fractions import Fraction as F
from itertools import combinations

from hypothesis import assume, strategies as st

from rimmp_fm.geometry import HalfPlane, convex_hull, polygon

# The warehouse dock of the examples, exactly.
DOCK_POINTS = [(F(17), F(5)), (F("19.5"), F(4)), (F("19.5"), F(8)), (F(17), F(7))]
DOCK = polygon(DOCK_POINTS)

# Rational points on the unit circle from Pythagorean triples, all four signs.
_TRIPLES = [(3, 4, 5), (5, 12, 13), (8, 15, 17), (7, 24, 25), (20, 21, 29), (1, 0, 1)]
UNIT_VECTORS = sorted({(sx * F(a, c), sy * F(b, c)) for a, b, c in _TRIPLES
                       for a, b in ((a, b), (b, a)) for sx in (1, -1) for sy in (1, -1)})

# n / d with |n / d| <= 20: cheaper to draw than st.fractions, and exact.
rationals = st.builds(lambda n, d: F(n, d), st.integers(-40, 40), st.sampled_from((1, 2, 3, 4)))
points = st.tuples(rationals, rationals)


@st.composite
def convex_polygons(draw, min_points: int = 3, max_points: int = 9):
    """A random convex polygon: the hull of random rational points."""
    pts = draw(st.lists(points, min_size=min_points, max_size=max_points))
    hull = convex_hull(pts)
    assume(len(hull) >= 3)
    return polygon(hull)


small_ints = st.integers(min_value=-4, max_value=4)


@st.composite
def halfplanes(draw):
    """A half-plane with small integer coefficients, strict or not."""
    return HalfPlane((F(draw(small_ints)), F(draw(small_ints))), F(draw(small_ints)),
                     draw(st.booleans()))


def closure_vertices_brute(hps):
    """Vertices of the closed polytope by brute force (independent of the
    library's vertex enumeration): pairwise intersections that satisfy all."""
    pts = set()
    for a, b in combinations(hps, 2):
        det = a.h[0] * b.h[1] - a.h[1] * b.h[0]
        if det == 0:
            continue
        x = (a.c * b.h[1] - a.h[1] * b.c) / det
        y = (a.h[0] * b.c - a.c * b.h[0]) / det
        if all(h.h[0] * x + h.h[1] * y <= h.c for h in hps):
            pts.add((x, y))
    return pts


def segment_points(a, b, k: int = 4):
    """k+1 evenly spaced rational points on segment ab, end points included."""
    return [(a[0] + (b[0] - a[0]) * F(i, k), a[1] + (b[1] - a[1]) * F(i, k))
            for i in range(k + 1)]


@st.composite
def degenerate_systems(draw):
    """Half-planes where some come with their mirror image -h·p <= -c, strict
    or not, so lines, points and strictness-only emptiness are common."""
    hps = draw(st.lists(halfplanes(), min_size=1, max_size=4))
    out = list(hps)
    for hp in hps:
        if draw(st.booleans()):
            out.append(HalfPlane((-hp.h[0], -hp.h[1]), -hp.c, draw(st.booleans())))
    return out
