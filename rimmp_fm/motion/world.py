"""The spec's geometry in floats, for clearances and plots."""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ..geometry import grow
from .shapes import Polygon, clip
from .statics import Statics


@dataclass(frozen=True)
class World:
    workspace: Polygon | None
    obstacles: tuple[Polygon, ...]
    regions: tuple[Polygon, ...]
    #: the exact C-obstacles (seed Eq. (2)) as (name, HPolytope): their float
    #: vertices (:attr:`grown`) are computed only when a plot or JSON asks
    cobstacles: tuple = field(default=(), repr=False, compare=False)

    @classmethod
    def of(cls, spec, radius) -> "World":
        ws = (Polygon.of(None, spec.workspace.polygon.float_vertices())
              if spec.workspace is not None else None)
        obs = tuple(Polygon.of(o.name, o.polygon.float_vertices()) for o in spec.obstacles)
        cobs = tuple((o.name, grow(o.polygon, radius)) for o in spec.obstacles)
        regs = tuple(Polygon.of(r.name, r.polygon.float_vertices()) for r in spec.regions)
        return cls(ws, obs, regs, cobs)

    @cached_property
    def grown(self) -> tuple[Polygon, ...]:
        """The C-obstacles for the robot's radius, float vertices: the exact facets
        (moved out by r·norm_upper(h)) rounded to floats and intersected by
        :func:`~.shapes.clip`, linear in the facets (the exact vertex enumeration
        is cubic: 2,000 obstacles took seconds)."""
        out = []
        for (name, hp), o in zip(self.cobstacles, self.obstacles):
            A = np.array([(float(h.h[0]), float(h.h[1])) for h in hp.halfplanes])
            b = np.array([float(h.c) for h in hp.halfplanes])
            out.append(Polygon(name, _bounded_clip(A, b, o.vertices)))
        return tuple(out)

    @cached_property
    def statics(self) -> Statics:
        """The static obstacles packed for batch distances (:mod:`.statics`)."""
        return Statics(self.obstacles)

    def to_json(self) -> dict:
        def poly(p):
            return {"name": p.name, "vertices": p.vertices.tolist()}
        return {"workspace": None if self.workspace is None else self.workspace.vertices.tolist(),
                "obstacles": [poly(p) for p in self.obstacles],
                "grown": [poly(p) for p in self.grown],
                "regions": [poly(p) for p in self.regions]}


def _bounded_clip(A: np.ndarray, b: np.ndarray, inner: np.ndarray) -> np.ndarray:
    """The bounded polygon {A p <= b} that contains the points ``inner``: clipped from a
    box around them, doubled until no vertex lies on the box."""
    lo, hi = inner.min(axis=0), inner.max(axis=0)
    pad = 1.0
    for _ in range(60):
        box = np.array([[lo[0] - pad, lo[1] - pad], [hi[0] + pad, lo[1] - pad],
                        [hi[0] + pad, hi[1] + pad], [lo[0] - pad, hi[1] + pad]])
        P = clip(A, b, box)
        if len(P) and np.all((P > box[0] + 1e-9) & (P < box[2] - 1e-9)):
            return P
        pad *= 2
    return P
