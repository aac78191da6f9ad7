"""Exact 2-D convex polytopes over :class:`fractions.Fraction` (DESIGN.md
"Numbers", "Safety").

V-representation: :class:`ConvexPolygon`, built with :func:`polygon` or
:func:`box`.  H-representation: :class:`HPolytope` of :class:`HalfPlane`\\ s,
possibly strict.  C-obstacles and shrunk workspaces (seed Eq. (2)):
:func:`grow`, :func:`shrink` with :func:`norm_upper`.  Bad shapes raise
:class:`GeometryError`, whose ``vertex_index`` points at the offending vertex.
"""
from .distance import linf_distance_to_polygon
from .errors import GeometryError
from .halfplane import HalfPlane, line_intersection
from .hpolytope import HPolytope, as_hpolytope, from_hrep, to_hrep
from .hull import convex_hull
from .norms import norm_upper
from .ops import grow, intersects, point_in, shrink
from .polygon import ConvexPolygon, box, polygon

__all__ = [
    "GeometryError", "HalfPlane", "ConvexPolygon", "HPolytope",
    "box", "polygon", "convex_hull", "to_hrep", "from_hrep", "as_hpolytope",
    "norm_upper", "grow", "shrink", "intersects", "point_in",
    "linf_distance_to_polygon", "line_intersection",
]
