"""Semantic checks of the physical part of a spec: shapes, workspace, robots.

Each check raises a positioned :class:`~rimmp_fm.SpecError`; regions that
meet an obstacle only give a warning (a region partly blocked can still be
usable).
"""
from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

from ..errors import SourcePos, spec_error_at
from ..logic.printer import fmt_number
from . import syntax as S
from .model import Area, Robot, Warning_

if TYPE_CHECKING:
    from ..geometry import ConvexPolygon

# the geometry is imported where a shape is built or checked: a mission game without a
# workspace, obstacles or robots (the games family) never loads it


def _pt(p: Sequence[Fraction]) -> str:
    return f"({fmt_number(p[0])}, {fmt_number(p[1])})"


def shape_polygon(shape: S.RawShape) -> ConvexPolygon:
    """The exact convex polygon of a ``box(...)`` or ``polygon[...]``."""
    from ..geometry import GeometryError, box, polygon
    try:
        if shape.kind == "box":
            (x0, y0), (x1, y1) = shape.points
            for lo, hi, axis, at in ((x0, x1, "x", 2), (y0, y1, "y", 3)):
                if hi <= lo:  # point at the upper bound, the number to fix
                    raise spec_error_at(shape.point_pos[at] if len(shape.point_pos) > at else
                                        shape.pos, f"box: {axis}1 ({fmt_number(hi)}) must be "
                                                   f"greater than {axis}0 ({fmt_number(lo)})")
            return box(x0, y0, x1, y1)
        return polygon(shape.points)
    except GeometryError as e:
        pos = shape.pos
        idx = getattr(e, "vertex_index", None)
        if idx is not None and 0 <= idx < len(shape.point_pos) and shape.point_pos[idx]:
            pos = shape.point_pos[idx]
        raise spec_error_at(pos, str(e)) from None


def _corners(shape: S.RawShape) -> list[tuple[Any, Any]]:
    """(corner, position of the number or vertex to blame) of a raw shape, in input order."""
    if shape.kind == "polygon":
        return list(zip(shape.points, shape.point_pos or (None,) * len(shape.points)))
    (x0, y0), (x1, y1) = shape.points
    pp = tuple(shape.point_pos) + (None,) * (4 - len(shape.point_pos))
    return [((x0, y0), (pp[0], pp[1])), ((x1, y0), (pp[2], pp[1])),
            ((x1, y1), (pp[2], pp[3])), ((x0, y1), (pp[0], pp[3]))]


def _outside(workspace: ConvexPolygon, shape: S.RawShape) -> tuple[Any, Any] | None:
    """(corner, position) of the first corner of ``shape`` outside ``workspace``, else None."""
    wx0, wy0, wx1, wy1 = workspace.bbox
    for corner, where in _corners(shape):
        if workspace.contains(corner):
            continue
        if isinstance(where, tuple):  # a box corner: blame the coordinate that is out
            x_out = not wx0 <= corner[0] <= wx1
            y_out = not wy0 <= corner[1] <= wy1
            where = where[1] if y_out and not x_out else where[0]
        return corner, where or shape.pos
    return None


def check_areas(workspace: Area | None, areas: list[tuple[str, Area, S.RawNamedShape]]
                ) -> list[Warning_]:
    """Obstacles and regions must lie inside the workspace; warn on region ∩ obstacle."""
    warnings: list[Warning_] = []
    if workspace is None:
        return warnings
    from ..geometry import intersects
    for kind, a, raw in areas:
        if not workspace.polygon.contains_polygon(a.polygon):
            bad = _outside(workspace.polygon, raw.shape)
            corner, where = bad if bad else (None, a.pos)
            at = f": its corner {_pt(corner)} is outside" if corner else ""
            raise spec_error_at(where, f"{kind} '{a.name}' is not inside the workspace{at}")
    obstacles = [a for k, a, _ in areas if k == "obstacle"]
    for kind, r, raw in areas:
        if kind != "region":
            continue
        for o in obstacles:
            if intersects(r.polygon, o.polygon, strict=True):
                warnings.append(Warning_(f"region '{r.name}' intersects obstacle '{o.name}' "
                                         "(its blocked part is unreachable)",
                                         raw.name_pos or r.pos))
    return warnings


_NEEDED = (("radius", "radius r"), ("accel", "accel -B .. A"), ("speed", "speed lo .. hi"),
           ("delay", "delay eps"), ("start", "start (x, y, theta)"))


def build_robot(raw: S.RawRobot) -> Robot:
    """A :class:`Robot` with its attributes checked (duplicates, signs, ranges)."""
    seen: dict[str, S.RawAttr] = {}
    for a in raw.attrs:
        if a.name in seen:
            raise spec_error_at(a.pos, f"robot '{raw.name}': '{a.name}' given twice")
        seen[a.name] = a

    def one(name: str) -> Any:
        a = seen.get(name)
        return None if a is None else a.values[0]

    def pair(name: str) -> Any:
        a = seen.get(name)
        return None if a is None else (a.values[0], a.values[1])

    def must(cond: bool, name: str, i: int, msg: str) -> None:
        if not cond:
            raise spec_error_at(seen[name].at(i), f"robot '{raw.name}': {msg}")

    n = fmt_number
    radius, turn, delay = one("radius"), one("turn"), one("delay")
    accel, speed = pair("accel"), pair("speed")
    if radius is not None:
        must(radius > 0, "radius", 0, f"radius must be positive (found {n(radius)})")
    if delay is not None:
        must(delay > 0, "delay", 0, f"delay must be positive (found {n(delay)})")
    if turn is not None:
        must(turn > 0, "turn", 0, f"turn rate bound must be positive (found {n(turn)})")
    if accel is not None:
        must(accel[0] < 0, "accel", 0, "accel lower bound must be negative: it is -B, "
                                       f"the braking deceleration (found {n(accel[0])})")
        must(accel[1] >= 0, "accel", 1, f"accel upper bound A must be >= 0 (found {n(accel[1])})")
    if speed is not None:
        must(speed[0] >= 0, "speed", 0, "speed lower bound must be >= 0: robots do not reverse "
                                        f"(found {n(speed[0])})")
        must(speed[1] > speed[0], "speed", 1, f"speed upper bound ({n(speed[1])}) must exceed "
                                              f"the lower bound ({n(speed[0])})")
    start = None
    if "start" in seen:
        v = seen["start"].values
        start = (v[0], v[1], v[2] if len(v) > 2 else Fraction(0))
    if raw.controllable:
        for name, what in _NEEDED:
            if name not in seen:
                raise spec_error_at(raw.name_pos or raw.pos, f"controllable robot '{raw.name}' "
                                                             f"needs '{name}': add '{what}'")
    margin = one("margin")
    if margin is not None:
        from .margin import check_margin
        check_margin(margin, raw.name)
    return Robot(raw.name, raw.controllable, radius, accel, speed, turn, delay, start, pos=raw.pos,
                 margin=margin)


def start_pos(raw: S.RawRobot) -> SourcePos | None:
    """The position of the start pose (its x coordinate)."""
    return next((a.at(0) for a in raw.attrs if a.name == "start"), raw.pos)


def check_moving(robots: Iterable[Robot], raws: Mapping[str, S.RawRobot],
                 moving: Fraction | None) -> None:
    """An environment robot that moves (``speed lo .. hi`` with hi > 0) needs a
    ``moving_obstacles speed V`` line: without one the braking margin would take V = 0
    and certify a supervisor that ignores the robot (refused at its speed, exit 2,
    rather than V taken from the robot behind the user's back)."""
    if moving is not None:
        return
    for r in robots:
        if r.controllable or r.speed is None or r.speed[1] <= 0:
            continue
        a = next(a for a in raws[r.name].attrs if a.name == "speed")
        raise spec_error_at(a.at(1), f"environment robot '{r.name}' moves (speed up to "
                                     f"{fmt_number(r.speed[1])}), but the spec has no "
                                     "moving_obstacles line, so the braking margin would "
                                     "assume V = 0; declare 'moving_obstacles speed V' with "
                                     f"V >= {fmt_number(r.speed[1])}")


def speed_warnings(robots: Iterable[Robot], raws: Mapping[str, S.RawRobot],
                   moving: Fraction | None) -> list[Warning_]:
    """An environment robot faster than ``moving_obstacles speed`` V breaks the
    braking margin's assumption (DESIGN: no obstacle moves faster than V)."""
    out = []
    for r in robots:
        if moving is None or r.controllable or r.speed is None or r.speed[1] <= moving:
            continue
        a = next(a for a in raws[r.name].attrs if a.name == "speed")
        out.append(Warning_(f"robot '{r.name}' may move at {fmt_number(r.speed[1])}, faster than "
                            f"moving_obstacles speed {fmt_number(moving)} (the braking margin "
                            "assumes no obstacle is faster)", a.at(1)))
    return out


def check_start(robot: Robot, raw: S.RawRobot, workspace: Area | None,
                obstacles: Iterable[Area]) -> None:
    """The start position lies in the workspace shrunk by the radius and in no C-obstacle."""
    if robot.start is None:
        return
    from ..geometry import grow, shrink
    radius = robot.radius or Fraction(0)  # an environment robot may leave its radius out
    p = robot.start[:2]
    where = start_pos(raw)
    r = fmt_number(radius)
    if workspace is not None and not shrink(workspace.polygon, radius).contains(p):
        inside = workspace.polygon.contains(p)
        raise spec_error_at(where, f"robot '{robot.name}' starts at {_pt(p)}, "
                                   + (f"closer than its radius {r} to the workspace boundary"
                                      if inside else "outside the workspace"))
    for o in obstacles:
        if grow(o.polygon, radius).contains(p):
            raise spec_error_at(where, f"robot '{robot.name}' starts at {_pt(p)}, inside obstacle "
                                       f"'{o.name}' grown by its radius {r} (a C-obstacle)")


__all__ = ["shape_polygon", "check_areas", "build_robot", "check_start", "speed_warnings"]
