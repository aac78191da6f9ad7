"""The error raised for bad shapes (a :class:`~rimmp_fm.RimmpError`)."""
from __future__ import annotations

from ..errors import RimmpError


class GeometryError(RimmpError, ValueError):
    """A shape that is not what was asked for: a non-convex polygon, an empty box, ...

    ``vertex_index`` is the index of the offending vertex in the caller's input
    order (``None`` when the fault is the whole shape, e.g. too few vertices).
    The spec-language layer uses it to point at the vertex in the spec file.
    """

    def __init__(self, message: str, vertex_index: int | None = None):
        super().__init__(message)
        self.message = message
        self.vertex_index = vertex_index
