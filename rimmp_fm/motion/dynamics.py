"""The unicycle of the seed, Eq. (1) "rdm1": x = (px, py, θ, v, ω),
ṗx = v cos θ, ṗy = v sin θ, θ̇ = ω, v̇ = a.

The seed's input is (a, α) with ω a state; the spec bounds |ω| but gives no
angular-acceleration bound, so here ω is commanded directly (a dynamic
window over ω is then the whole [-turn, turn]).  Translational acceleration
a ∈ [-B, A], speed v ∈ [0, v_max]: the robot never reverses — braking that
would make v negative stops it at v = 0 exactly, when it reaches 0 (the ODE's
domain v >= 0 of the KeYmaera X model, Mitsch et al. IJRR 2017).

For constant (a, ω) the motion has a closed form (:func:`arc`), so a step of
any length is exact up to float rounding; the step size only decides how
often the trajectory is sampled.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import RimmpError

#: the |ω| bound when the spec gives none (rad/s): the warehouse robot's
DEFAULT_TURN = 1.5
_SMALL = 1e-2     # |ω·t| below this: the series form (no cancellation by ω²)


@dataclass(frozen=True)
class Limits:
    """The robot's bounds: a ∈ [-B, A], v ∈ [0, vmax], |ω| <= turn, delay ε, radius."""

    B: float
    A: float
    vmax: float
    turn: float
    eps: float
    radius: float

    @classmethod
    def of(cls, robot, default_turn: float = DEFAULT_TURN) -> "Limits":
        missing = [n for n in ("radius", "accel", "speed", "delay") if getattr(robot, n) is None]
        if missing:
            raise RimmpError(f"robot '{robot.name}' needs {', '.join(missing)} to be simulated")
        return cls(B=float(robot.braking), A=float(robot.max_accel),
                   vmax=float(robot.speed[1]),
                   turn=float(robot.turn) if robot.turn is not None else float(default_turn),
                   eps=float(robot.delay), radius=float(robot.radius))


@dataclass(frozen=True)
class State:
    x: float
    y: float
    theta: float
    v: float = 0.0
    omega: float = 0.0

    @property
    def pos(self) -> np.ndarray:
        return np.array((self.x, self.y))


def arc(x, y, th, v, a, w, t):
    """Closed-form unicycle motion for time t under constant (a, ω) (numpy-broadcast).

    Valid while v + a·s >= 0 on [0, t] (the caller clamps otherwise):
    px(t) = px + [(v + a s) sin(θ + ω s)/ω + a cos(θ + ω s)/ω²]_0^t, and
    py(t) = py + [-(v + a s) cos(θ + ω s)/ω + a sin(θ + ω s)/ω²]_0^t;
    for |ω t| < 10⁻² the Taylor series to third order in ω (relative error
    below (ω t)⁴/24 < 10⁻⁹, where the closed form would lose digits to the
    cancellation in a (cos θ(t) - cos θ)/ω²).
    Returns (px, py, θ, v) at t.
    """
    x, y, th, v, a, w, t = (np.asarray(q, dtype=float) for q in (x, y, th, v, a, w, t))
    th1 = th + w * t
    v1 = v + a * t
    small = np.abs(w * t) < _SMALL
    any_small = bool(np.any(small))
    all_small = any_small and bool(np.all(small))
    s0, c0 = np.sin(th), np.cos(th)
    if not all_small:
        ws = np.where(small, 1.0, w) if any_small else w
        s1, c1 = np.sin(th1), np.cos(th1)
        dx = (v1 * s1 - v * s0) / ws + a * (c1 - c0) / ws ** 2
        dy = -(v1 * c1 - v * c0) / ws + a * (s1 - s0) / ws ** 2
    if any_small:
        # series: ∫ (v + a s)(cos θ - ω s sin θ - ω² s² cos θ/2 + ω³ s³ sin θ/6) ds, and for sin
        t2, t3, t4 = t * t, t ** 3, t ** 4
        ix0 = v * t + a * t2 / 2           # ∫ (v + a s) ds
        ix1 = v * t2 / 2 + a * t3 / 3      # ∫ (v + a s) s ds
        ix2 = v * t3 / 3 + a * t4 / 4      # ∫ (v + a s) s² ds
        ix3 = v * t4 / 4 + a * t4 * t / 5  # ∫ (v + a s) s³ ds
        w2, w3 = w * w, w ** 3
        sx = ix0 * c0 - w * ix1 * s0 - w2 * ix2 * c0 / 2 + w3 * ix3 * s0 / 6
        sy = ix0 * s0 + w * ix1 * c0 - w2 * ix2 * s0 / 2 - w3 * ix3 * c0 / 6
        dx, dy = (sx, sy) if all_small else (np.where(small, sx, dx), np.where(small, sy, dy))
    return x + dx, y + dy, th1, v1


def _arc1(x, y, th, v, a, w, t):
    """:func:`arc` for one state, in plain floats (the simulation's inner loop)."""
    th1, v1 = th + w * t, v + a * t
    if abs(w * t) >= _SMALL:
        s0, c0, s1, c1 = math.sin(th), math.cos(th), math.sin(th1), math.cos(th1)
        dx = (v1 * s1 - v * s0) / w + a * (c1 - c0) / (w * w)
        dy = -(v1 * c1 - v * c0) / w + a * (s1 - s0) / (w * w)
        return x + dx, y + dy, th1, v1
    # the series of :func:`arc`, term for term, in floats (numpy on scalars is slow)
    s0, c0 = math.sin(th), math.cos(th)
    t2, t3, t4 = t * t, t ** 3, t ** 4
    ix0 = v * t + a * t2 / 2
    ix1 = v * t2 / 2 + a * t3 / 3
    ix2 = v * t3 / 3 + a * t4 / 4
    ix3 = v * t4 / 4 + a * t4 * t / 5
    w2, w3 = w * w, w ** 3
    sx = ix0 * c0 - w * ix1 * s0 - w2 * ix2 * c0 / 2 + w3 * ix3 * s0 / 6
    sy = ix0 * s0 + w * ix1 * c0 - w2 * ix2 * s0 / 2 - w3 * ix3 * c0 / 6
    return x + sx, y + sy, th1, v1


def step(s: State, a: float, w: float, h: float) -> State:
    """Exact motion for time h under constant (a, ω), stopping at v = 0.

    When a < 0 would take v below 0 at t* = -v/a < h, the robot moves to t*
    under (a, ω) and then stands (v = 0) while ω turns it for the rest.
    """
    if h <= 0:
        return s
    if a < 0 and s.v + a * h < 0:
        ts = -s.v / a
        x, y, th, _ = _arc1(s.x, s.y, s.theta, s.v, a, w, ts)
        return State(x, y, th + w * (h - ts), 0.0, w)
    x, y, th, v = _arc1(s.x, s.y, s.theta, s.v, a, w, h)
    return State(x, y, th, max(v, 0.0), w)


def wrap(angle):
    """The angle in (-π, π]."""
    return np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2 * np.pi)
