"""The safety supervisor of a safe motion primitive (seed Def. 7, Lemma 3, with
DESIGN.md "Braking invariant": Mitsch et al., IJRR 2017, Thm. 2).

At every control instant (period <= ε, the robot's ``delay``) it measures
d∞, the ∞-norm distance from the robot centre to the sensed obstacle set O,
and lets the local planner's a ∈ [-B, A] pass iff

    safe ≡ d∞(p, O) > S(v),   S(v) = s(v) + (A/B + 1)(A ε²/2 + ε (v + V)),
    s(v) = v²/(2B) + V v/B + D_s;

otherwise it overrides with a = -B (the seed's "a = -A" is a typo: with
A < B it breaks the invariant) and ω = 0 (braking straight keeps the robot
on the segment the local planner checked against its tunnel).

The sensed set O is the union of the moving obstacles' discs, so d∞ is the
minimum over the disc points (:func:`~.shapes.linf_to_disc`) and the
obstacle's radius is already in it; D_s is then the robot's own radius: the
inductive invariant v > 0 → d∞(p, O) > s(v) >= D_s gives, for every disc
point q, ‖p - q‖₂ >= ‖p - q‖∞ > D_s, so the robot's disc does not touch the
obstacle while it moves ("passive safety").
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .shapes import linf_to_disc


@dataclass(frozen=True)
class Intervention:
    """One control instant in override mode: safe was false, so a = -B."""

    t: float
    x: float
    y: float
    v: float
    d_inf: float
    S: float
    proposed: tuple[float, float]   # the local planner's (a, ω)

    def to_json(self) -> dict:
        return {"t": round(self.t, 6), "x": self.x, "y": self.y, "v": self.v,
                "d_inf": self.d_inf, "S": self.S,
                "proposed_a": self.proposed[0], "proposed_omega": self.proposed[1]}


@dataclass(frozen=True)
class Supervisor:
    """Def. 7 for one robot: bounds A, B, delay ε, obstacle speed V, margin D_s.

    ``enabled=False`` lets every proposal pass (for tests that show what the
    supervisor prevents; never for a real run).
    """

    A: float
    B: float
    eps: float
    V: float
    Ds: float
    enabled: bool = True
    #: the robot's own ``supervisor margin`` M(v) (certified or refuted by the lemmas)
    margin: Callable[[float], float] | None = None

    def s(self, v):
        """The braking-distance bound of the invariant: v²/(2B) + V v/B + D_s."""
        v = np.asarray(v, dtype=float)
        return v * v / (2 * self.B) + self.V * v / self.B + self.Ds

    def S(self, v):
        """The safe-mode margin S(v) = s(v) + (A/B + 1)(A ε²/2 + ε (v + V)), or the
        robot's own ``supervisor margin`` M(v) when it declares one."""
        if self.margin is not None:
            v = np.asarray(v, dtype=float)
            if getattr(self.margin, "broadcasts", False):   # :class:`Margin`: all at once
                return np.asarray(self.margin(v), dtype=float) + np.zeros(v.shape)
            return np.vectorize(self.margin, otypes=[float])(v)
        v = np.asarray(v, dtype=float)
        A, B, e = self.A, self.B, self.eps
        return self.s(v) + (A / B + 1) * (A * e * e / 2 + e * (v + self.V))

    def seed_margin(self, v):
        """The seed's Def. 7 margin as printed: v²/(2B) + V(ε + (v + Aε)/B)
        + (A/B + 1)(A ε²/2 + ε v) + D_s (equal to :meth:`S`)."""
        v = np.asarray(v, dtype=float)
        A, B, e, V = self.A, self.B, self.eps, self.V
        return (v * v / (2 * B) + V * (e + (v + A * e) / B)
                + (A / B + 1) * (A * e * e / 2 + e * v) + self.Ds)

    def distance(self, p, centers, radii) -> float:
        """d∞ from p to the sensed discs (inf when nothing is sensed)."""
        if len(radii) == 0:
            return float("inf")
        return float(linf_to_disc(p, centers, radii).min())

    def is_safe(self, p, v: float, centers, radii) -> tuple[bool, float, float]:
        d, S = self.distance(p, centers, radii), float(self.S(v))
        return d > S, d, S

    def decide(self, t: float, x: float, y: float, v: float, proposal: tuple[float, float],
               centers, radii) -> tuple[float, float, Intervention | None]:
        """The control applied for the next period: the proposal (a clipped to
        [-B, A]) when safe, else (-B, 0) with the intervention recorded."""
        a, w = proposal
        a = min(max(a, -self.B), self.A)
        if not self.enabled:
            return a, w, None
        safe, d, S = self.is_safe((x, y), v, centers, radii)
        if safe:
            return a, w, None
        return -self.B, 0.0, Intervention(t, x, y, v, d, S, (a, w))


def custom_margin(robot, lim, V: float) -> Callable[[float], float] | None:
    """The robot's ``supervisor margin`` as a float function of v (None: the default S)."""
    if getattr(robot, "margin", None) is None:
        return None
    env = {"A": lim.A, "B": lim.B, "eps": lim.eps, "V": V, "D_s": lim.radius}
    return Margin(robot.margin, env)


class Margin:
    """A ``supervisor margin`` M(v) evaluated in floats, for one v or an array of them.

    The same arithmetic as :func:`rimmp_fm.lang.margin.value` with v a float:
    numbers of the spec stay exact Fractions among themselves, and a Fraction
    meeting a float (or an array of them) becomes its nearest float first, as
    ``Fraction + float`` does; numpy's elementwise float operations are the
    IEEE ones of Python floats, so every element is the scalar value bit for bit
    (the DWA asks for about 170 speeds per control period).
    """

    broadcasts = True

    def __init__(self, tree, env: dict):
        self.tree, self.env = tree, env

    def __call__(self, v):
        from fractions import Fraction

        from ..lang.margin import fold
        scalar = np.ndim(v) == 0
        env = {**self.env, "v": float(v) if scalar else np.asarray(v, dtype=float)}

        def op(sym, x, y):
            if isinstance(x, Fraction) and not isinstance(y, Fraction):
                x = float(x)
            if isinstance(y, Fraction) and not isinstance(x, Fraction):
                y = float(y)
            return x + y if sym == "+" else x - y if sym == "-" else x * y if sym == "*" \
                else x / y
        out = fold(self.tree, lambda n: n[1] if n[0] == "num" else env[n[1]],
                   lambda n, xs: -xs[0] if n[0] == "neg" else op(n[0], *xs))
        return float(out) if scalar else np.asarray(out, dtype=float) + np.zeros(np.shape(v))
