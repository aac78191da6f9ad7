"""C-obstacles, shrunk workspaces and intersection tests (seed Eq. (2)).

DESIGN.md "Safety": each facet h·p <= c of an obstacle moves out to
h·p <= c + r·n, and each facet of the workspace moves in to h·p <= c - r·n,
with n = :func:`norm_upper` (h) >= ‖h‖.  Using an upper bound keeps both sound.
"""
from __future__ import annotations

from typing import Sequence

from ._num import to_fraction
from .errors import GeometryError
from .halfplane import HalfPlane
from .hpolytope import HPolytope, as_hpolytope
from .norms import norm_upper
from .polygon import ConvexPolygon

Shape = ConvexPolygon | HPolytope


def _offset(shape: Shape, r: object, sign: int, what: str) -> HPolytope:
    r = to_fraction(r)
    if r < 0:
        raise GeometryError(f"{what}: the radius must be >= 0, got {r}")
    return HPolytope(tuple(HalfPlane(hp.h, hp.c + sign * r * norm_upper(hp.h), hp.strict)
                           for hp in as_hpolytope(shape).halfplanes))


def grow(poly: Shape, r: object) -> HPolytope:
    """The C-obstacle of ``poly`` for a disc of radius r (seed Eq. (2)).

    Sound: every point within distance r of ``poly`` is inside, because for
    q in poly and ‖v‖ <= r, h·(q + v) <= c + ‖h‖·r <= c + r·norm_upper(h).
    Facet i of the result is facet i of ``poly`` moved out.
    """
    return _offset(poly, r, +1, "grow")


def shrink(poly: Shape, r: object) -> HPolytope:
    """``poly`` with every facet moved in by r·norm_upper(h).

    Sound: if p is inside, the closed disc of radius r around p is in ``poly``,
    because h·(p + v) <= c - r·n + ‖h‖·r <= c for ‖v‖ <= r.
    """
    return _offset(poly, r, -1, "shrink")


def intersects(a: Shape, b: Shape, strict: bool = False) -> bool:
    """Whether a and b have a common point (with ``strict``: whether their
    interiors do), exactly."""
    both = as_hpolytope(a).intersect(as_hpolytope(b))
    return both.has_interior() if strict else not both.is_empty()


def point_in(p: Sequence[object], shape: Shape) -> bool:
    """Whether p is in ``shape`` (strict half-planes taken strictly)."""
    return as_hpolytope(shape).contains(p)
