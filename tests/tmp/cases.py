"""Shared ground truth for the tmp tests: small specs, good and bad plans (one table, so
every test agrees on what a good plan is)."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from fractions import Fraction as F
from pathlib import Path

import rimmp_fm
from rimmp_fm.geometry import HalfPlane, HPolytope

ROOT = Path(__file__).resolve().parents[2]
ZIGZAG = ROOT / "specs" / "zigzag.rimmp"
WAREHOUSE = ROOT / "specs" / "warehouse.rimmp"

# One wall, a flag the robot sets at home; radius 1/2.
SIMPLE = """\
spec simple
workspace box(0, 0, 10, 10)
obstacle wall box(4, 0, 6, 6)
region home box(0, 0, 2, 2)
region dest box(8, 0, 10, 2)
robot Rb controllable {
  radius 0.5  accel -1 .. 0.5  speed 0 .. 1  delay 0.1
  start (1, 1, 0)
}
task t for Rb {
  var flag : bool
  var n : 0..3
  action move { }
  action mark {
    pre  inside(home) & !flag
    eff  flag' & stay
  }
  action count { eff n' = n + 1 & stay }
  action either { eff n' = 0 | flag' }
}
problem reach for Rb using t {
  goal inside(dest) & flag
  horizon 6
}
"""

# Infeasible tasks, each with the spec lines an unsat core must blame.
WALLED = """\
spec walled
workspace box(0, 0, 10, 10)
obstacle wall box(6, 0, 7, 10)
region dest box(8, 4, 9, 5)
robot Rb controllable { radius 0.25  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }
task t for Rb { action move { } }
problem reach for Rb using t {
  goal inside(dest)
  horizon 4
}
"""

GOAL_IN_OBSTACLE = """\
spec buried
workspace box(0, 0, 10, 10)
obstacle other box(1, 7, 2, 8)
obstacle rock box(5, 5, 8, 8)
region dest box(6, 6, 7, 7)
robot Rb controllable { radius 0.25  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }
task t for Rb { action move { } }
problem reach for Rb using t {
  goal inside(dest)
  horizon 3
}
"""

CONTRADICTION = """\
spec contra
workspace box(0, 0, 10, 10)
region dest box(7, 0, 10, 10)
robot Rb controllable { radius 0.25  accel -1 .. 0.5  speed 0 .. 1  delay 0.1  start (1, 1, 0) }
task t for Rb { action move { } }
problem reach for Rb using t {
  goal inside(dest)
  horizon 3
  require G (px <= 8)
  require F (px >= 9)
}
"""


def line_of(text: str, needle: str) -> int:
    """1-based line of the first line of ``text`` containing ``needle``."""
    return next(i for i, l in enumerate(text.splitlines(), 1) if needle in l)


@dataclass
class Plan:
    """A plan as the checker reads it."""

    task: str
    actions: list
    waypoints: list
    tunnels: list
    states: list = field(default_factory=list)


def hp(hx, hy, c, strict=False) -> HalfPlane:
    return HalfPlane((F(hx), F(hy)), F(c), strict)


_WS = [hp(1, 0, "9.5"), hp(-1, 0, "-0.5"), hp(0, 1, "9.5"), hp(0, -1, "-0.5")]


def simple_good_plan() -> Plan:
    """mark at home, then around the wall (grown: 3.5 <= x <= 6.5, y <= 6.5) to the goal."""
    pts = [(F(1), F(1)), (F(1), F(1)), (F(1), F(7)), (F(9), F(7)), (F(9), F(1))]
    flags = [False, True, True, True, True]
    tunnels = [HPolytope(tuple(_WS) + (hp(1, 0, "3.5", True),)),     # left of the wall
               HPolytope(tuple(_WS) + (hp(1, 0, "3.5", True),)),
               HPolytope(tuple(_WS) + (hp(0, -1, "-6.5", True),)),   # above it
               HPolytope(tuple(_WS) + (hp(-1, 0, "-6.5", True),))]   # right of it
    states = [{"px": x, "py": y, "flag": f, "n": 0} for (x, y), f in zip(pts, flags)]
    return Plan("t", ["mark", "move", "move", "move"], pts, tunnels, states)


def with_point(plan: Plan, k: int, p) -> Plan:
    """``plan`` with waypoint k (and its state) moved to p."""
    pts = list(plan.waypoints)
    pts[k] = p
    states = [dict(s) for s in plan.states]
    states[k].update(px=p[0], py=p[1])
    return replace(plan, waypoints=pts, states=states)


def load(text: str):
    return rimmp_fm.load_spec(text)
