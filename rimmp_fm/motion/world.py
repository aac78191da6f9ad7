"""The spec's geometry in floats, for clearances and plots."""
from __future__ import annotations

from dataclasses import dataclass

from ..geometry import grow
from .shapes import Polygon


@dataclass(frozen=True)
class World:
    workspace: Polygon | None
    obstacles: tuple[Polygon, ...]
    grown: tuple[Polygon, ...]       # C-obstacles for the robot's radius (seed Eq. (2))
    regions: tuple[Polygon, ...]

    @classmethod
    def of(cls, spec, radius) -> "World":
        ws = (Polygon.of(None, spec.workspace.polygon.float_vertices())
              if spec.workspace is not None else None)
        obs = tuple(Polygon.of(o.name, o.polygon.float_vertices()) for o in spec.obstacles)
        grown = tuple(Polygon.of(o.name, [(float(x), float(y))
                                          for x, y in grow(o.polygon, radius).vertices()])
                      for o in spec.obstacles)
        regs = tuple(Polygon.of(r.name, r.polygon.float_vertices()) for r in spec.regions)
        return cls(ws, obs, grown, regs)

    def to_json(self) -> dict:
        def poly(p):
            return {"name": p.name, "vertices": p.vertices.tolist()}
        return {"workspace": None if self.workspace is None else self.workspace.vertices.tolist(),
                "obstacles": [poly(p) for p in self.obstacles],
                "grown": [poly(p) for p in self.grown],
                "regions": [poly(p) for p in self.regions]}
