"""Moving obstacles: the unknown obstacles B' of the seed (speed <= V).

Each is a disc moving at constant speed along a piecewise-linear path; it is
not constrained by the tunnels and does not react to the robot.  Paths are
scripted (:func:`head_on`, or a :class:`MovingObstacle` built by hand) or
random with a seeded generator (:func:`random_obstacles`): random waypoints
in the free workspace, every other one drawn near the robot's route so that
the obstacle crosses it.  Everything is deterministic given the generator.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from .shapes import Polygon
from .statics import Statics


@dataclass(frozen=True)
class MovingObstacle:
    """A disc of ``radius`` moving along ``points`` at ``speed``, starting at ``t0``.

    Before ``t0`` it waits at the first point; after the last point it stays
    there (``after="hold"``) or leaves the scene (``"vanish"``).
    """

    name: str
    radius: float
    points: tuple[tuple[float, float], ...]
    speed: float
    t0: float = 0.0
    after: str = "hold"
    _P: np.ndarray = field(init=False, repr=False, compare=False)
    _T: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        pts = tuple((float(x), float(y)) for x, y in self.points)
        if not pts:
            raise ValueError("a moving obstacle needs at least one point")
        if self.after not in ("hold", "vanish"):
            raise ValueError(f"after must be 'hold' or 'vanish', not {self.after!r}")
        object.__setattr__(self, "points", pts)
        P = np.array(pts)
        seg = np.sqrt((np.diff(P, axis=0) ** 2).sum(axis=1)) if len(P) > 1 else np.zeros(0)
        dt = seg / self.speed if self.speed > 0 else np.zeros_like(seg)
        object.__setattr__(self, "_P", P)
        object.__setattr__(self, "_T", self.t0 + np.concatenate([[0.0], np.cumsum(dt)]))

    @property
    def t_end(self) -> float:
        return float(self._T[-1])

    def positions(self, ts) -> tuple[np.ndarray, np.ndarray]:
        """Centres (n, 2) at times ts (n,) and whether the obstacle is present."""
        ts = np.atleast_1d(np.asarray(ts, dtype=float))
        P, T = self._P, self._T
        if len(P) == 1:
            xy = np.repeat(P, len(ts), axis=0)
        else:
            xy = np.stack([np.interp(ts, T, P[:, 0]), np.interp(ts, T, P[:, 1])], axis=1)
        present = np.ones(len(ts), bool) if self.after == "hold" else ts <= T[-1]
        return xy, present

    def to_json(self) -> dict:
        return {"name": self.name, "radius": self.radius, "speed": self.speed, "t0": self.t0,
                "after": self.after, "points": [list(p) for p in self.points]}


def sense(obstacles: Sequence[MovingObstacle], t: float) -> tuple[np.ndarray, np.ndarray]:
    """The sensed discs at time t: centres (m, 2) and radii (m,) of those present."""
    cs, rs = [], []
    for o in obstacles:
        xy, present = o.positions([t])
        if present[0]:
            cs.append(xy[0])
            rs.append(o.radius)
    return np.array(cs, dtype=float).reshape(-1, 2), np.array(rs, dtype=float)


def _route_point(route: np.ndarray, s: float) -> tuple[np.ndarray, np.ndarray]:
    """The point at arc length s along the polyline ``route`` and the unit tangent."""
    seg = np.diff(route, axis=0)
    L = np.sqrt((seg ** 2).sum(axis=1))
    keep = L > 1e-12
    seg, L, starts = seg[keep], L[keep], route[:-1][keep]
    if len(L) == 0:
        return route[0].copy(), np.array([1.0, 0.0])
    cum = np.concatenate([[0.0], np.cumsum(L)])
    s = min(max(s, 0.0), cum[-1])
    i = min(int(np.searchsorted(cum, s, side="right")) - 1, len(L) - 1)
    u = seg[i] / L[i]
    return starts[i] + u * (s - cum[i]), u


def route_length(route) -> float:
    r = np.asarray(route, dtype=float)
    return float(np.sqrt((np.diff(r, axis=0) ** 2).sum(axis=1)).sum()) if len(r) > 1 else 0.0


def head_on(route, rng: np.random.Generator, speed: float, radius: float = 0.3,
            robot_speed: float = 1.0, lateral: float = 0.1, name: str = "B1",
            meet: tuple[float, float] = (0.2, 0.8)) -> MovingObstacle:
    """An obstacle that drives the robot's ``route`` backwards at ``speed``.

    It meets the robot (driving at about ``robot_speed``) at a random fraction
    ``meet`` of the route's length, with a random lateral offset up to
    ``lateral``; it follows the route back past the robot's start, then leaves.
    (It is in the scene from t = 0: where the meeting point is far, it waits
    at the route's end before it starts.)
    """
    route = np.asarray(route, dtype=float)
    L = route_length(route)
    s_meet = float(rng.uniform(*meet)) * L
    t_meet = s_meet / max(robot_speed, 1e-9)
    s0 = s_meet + speed * t_meet
    off = float(rng.uniform(-lateral, lateral))
    cum = np.concatenate([[0.0], np.cumsum(np.sqrt((np.diff(route, axis=0) ** 2).sum(axis=1)))])
    # beyond the route's end it waits at the end and sets off in time to meet the robot
    t0 = max(0.0, s0 - L) / speed if speed > 0 else 0.0
    pts = [_route_point(route, min(s0, L))[0]]
    for s in cum[::-1]:
        if s < min(s0, L) - 1e-9:
            p, _ = _route_point(route, s)
            pts.append(p)
    p0, u0 = _route_point(route, 0.0)
    pts.append(p0 - u0 * 3.0)          # on past the robot's start, then gone
    pts = np.array(pts)
    # the lateral offset, perpendicular to each leg's direction
    d = np.gradient(pts, axis=0)
    nrm = np.stack([-d[:, 1], d[:, 0]], axis=1)
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
    pts = pts + off * nrm
    return MovingObstacle(name, radius, tuple(map(tuple, pts)), speed, t0, "vanish")


def _packed(statics) -> Statics:
    return statics if isinstance(statics, Statics) else Statics(statics)


def _free(p: np.ndarray, workspace: Polygon | None, statics: Statics, r: float) -> bool:
    if workspace is not None and workspace.signed_distance(p) > -r:
        return False
    return statics.clear(p, r)


def _segment_free(a, b, workspace, statics: Statics, r, step=0.1) -> bool:
    n = max(2, int(np.ceil(np.linalg.norm(b - a) / step)) + 1)
    pts = a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)
    if workspace is not None and np.any(workspace.signed_distance(pts) > -r):
        return False
    return statics.clear(pts, r)


def random_path(rng: np.random.Generator, workspace: Polygon,
                statics: Sequence[Polygon] | Statics, radius: float, length: float,
                route=None, tries: int = 200, keep_away: float = 3.0) -> list:
    """A random collision-free (w.r.t. the static obstacles) polyline of about
    ``length`` metres; every other waypoint is near ``route`` (if given), and
    the first is at least ``keep_away`` from the route's start (the robot
    does not start in contact)."""
    statics = _packed(statics)
    lo, hi = workspace.vertices.min(axis=0), workspace.vertices.max(axis=0)
    route = None if route is None or len(route) == 0 else np.asarray(route, dtype=float)
    L = route_length(route) if route is not None else 0.0

    def draw(near: bool, first: bool = False):
        for _ in range(tries):
            if near and route is not None:
                p, _ = _route_point(route, float(rng.uniform(0, L)))
                p = p + rng.normal(0.0, 0.5, 2)
            else:
                p = rng.uniform(lo, hi)
            if first and route is not None and np.hypot(*(p - route[0])) < keep_away:
                continue
            if _free(p, workspace, statics, radius):
                return p
        return None
    pts = [draw(False, first=True)]
    if pts[0] is None:
        return []
    total, k = 0.0, 0
    while total < length and k < 400:
        k += 1
        q = draw(len(pts) % 2 == 1)
        if q is None or not _segment_free(pts[-1], q, workspace, statics, radius):
            continue
        total += float(np.linalg.norm(q - pts[-1]))
        pts.append(q)
    return pts


def random_obstacles(rng: np.random.Generator, workspace: Polygon,
                     statics: Sequence[Polygon] | Statics,
                     specs: Sequence[tuple[str, float, float]], duration: float,
                     route=None) -> list[MovingObstacle]:
    """One random obstacle per (name, radius, speed), moving for ``duration`` s."""
    out = []
    statics = _packed(statics)
    for name, radius, speed in specs:
        pts = random_path(rng, workspace, statics, radius, speed * duration + 1.0, route)
        if pts:
            out.append(MovingObstacle(name, radius, tuple(map(tuple, pts)), speed))
    return out
