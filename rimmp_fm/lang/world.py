"""Semantic checks of the physical part of a spec: shapes, workspace, robots.

Each check raises a positioned :class:`~rimmp_fm.SpecError`; regions that
meet an obstacle only give a warning (a region partly blocked can still be
usable).
"""
from __future__ import annotations

from fractions import Fraction

from ..errors import SourcePos, SpecError, spec_error_at
from ..geometry import ConvexPolygon, GeometryError, box, grow, intersects, polygon, shrink
from . import syntax as S
from .model import Area, Robot, Warning_


def shape_polygon(shape: S.RawShape) -> ConvexPolygon:
    """The exact convex polygon of a ``box(...)`` or ``polygon[...]``."""
    try:
        if shape.kind == "box":
            (x0, y0), (x1, y1) = shape.points
            for lo, hi, axis, at in ((x0, x1, "x", 2), (y0, y1, "y", 3)):
                if hi <= lo:  # point at the upper bound, the number to fix
                    raise spec_error_at(shape.point_pos[at] if len(shape.point_pos) > at else
                                        shape.pos, f"box: {axis}1 ({hi}) must be greater than "
                                                   f"{axis}0 ({lo})")
            return box(x0, y0, x1, y1)
        return polygon(shape.points)
    except GeometryError as e:
        pos = shape.pos
        idx = getattr(e, "vertex_index", None)
        if idx is not None and 0 <= idx < len(shape.point_pos) and shape.point_pos[idx]:
            pos = shape.point_pos[idx]
        raise spec_error_at(pos, str(e)) from None


def check_areas(workspace: Area | None, areas: list[tuple[str, Area]]) -> list[Warning_]:
    """Obstacles and regions must lie inside the workspace; warn on region ∩ obstacle."""
    warnings: list[Warning_] = []
    if workspace is None:
        return warnings
    for kind, a in areas:
        if not workspace.polygon.contains_polygon(a.polygon):
            raise spec_error_at(a.pos, f"{kind} '{a.name}' is not inside the workspace")
    obstacles = [a for k, a in areas if k == "obstacle"]
    for kind, r in areas:
        if kind != "region":
            continue
        for o in obstacles:
            if intersects(r.polygon, o.polygon, strict=True):
                warnings.append(Warning_(f"region '{r.name}' intersects obstacle '{o.name}'", r.pos))
    return warnings


_ATTR_ARITY = {"radius": 1, "accel": 2, "speed": 2, "turn": 1, "delay": 1, "start": (2, 3)}


def build_robot(raw: S.RawRobot) -> Robot:
    """A :class:`Robot` with its attributes checked (duplicates, signs, ranges)."""
    seen: dict[str, S.RawAttr] = {}
    for a in raw.attrs:
        if a.name in seen:
            raise spec_error_at(a.pos, f"robot '{raw.name}': '{a.name}' given twice")
        seen[a.name] = a

    def one(name):
        a = seen.get(name)
        return None if a is None else a.values[0]

    def pair(name):
        a = seen.get(name)
        return None if a is None else (a.values[0], a.values[1])

    def must(cond, name, msg):
        if not cond:
            raise spec_error_at(seen[name].pos, f"robot '{raw.name}': {msg}")

    radius, turn, delay = one("radius"), one("turn"), one("delay")
    accel, speed = pair("accel"), pair("speed")
    if radius is not None:
        must(radius > 0, "radius", f"radius must be positive (found {radius})")
    if delay is not None:
        must(delay > 0, "delay", f"delay must be positive (found {delay})")
    if turn is not None:
        must(turn > 0, "turn", f"turn rate bound must be positive (found {turn})")
    if accel is not None:
        must(accel[0] < 0, "accel", "accel lower bound must be negative: it is -B, "
                                    f"the braking deceleration (found {accel[0]})")
        must(accel[1] >= 0, "accel", f"accel upper bound A must be >= 0 (found {accel[1]})")
    if speed is not None:
        must(speed[0] >= 0, "speed", f"speed lower bound must be >= 0: robots do not reverse "
                                     f"(found {speed[0]})")
        must(speed[1] > speed[0], "speed", "speed upper bound must exceed the lower bound")
    start = None
    if "start" in seen:
        v = seen["start"].values
        start = (v[0], v[1], v[2] if len(v) > 2 else Fraction(0))
    if raw.controllable:
        for name in ("radius", "accel", "speed", "delay", "start"):
            if name not in seen:
                raise spec_error_at(raw.pos, f"controllable robot '{raw.name}' needs '{name}'")
    return Robot(raw.name, raw.controllable, radius, accel, speed, turn, delay, start, pos=raw.pos)


def start_pos(raw: S.RawRobot) -> SourcePos | None:
    return next((a.pos for a in raw.attrs if a.name == "start"), raw.pos)


def check_start(robot: Robot, raw: S.RawRobot, workspace: Area | None, obstacles) -> None:
    """The start position lies in the workspace shrunk by the radius and in no C-obstacle."""
    if robot.start is None or robot.radius is None:
        return
    p = robot.start[:2]
    where = start_pos(raw)
    if workspace is not None and not shrink(workspace.polygon, robot.radius).contains(p):
        raise spec_error_at(where, f"robot '{robot.name}' starts outside the workspace "
                                   f"(shrunk by its radius {robot.radius})")
    for o in obstacles:
        if grow(o.polygon, robot.radius).contains(p):
            raise spec_error_at(where, f"robot '{robot.name}' starts inside obstacle '{o.name}' "
                                       f"grown by its radius {robot.radius}")


__all__ = ["shape_polygon", "check_areas", "build_robot", "check_start"]
