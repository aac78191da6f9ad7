"""The closed loop: segments → DWA → supervisor → exact unicycle steps.

Every control period T (the robot's delay ε: sensing, deciding and acting
take at most ε) the engine updates the segment it is driving, asks the DWA
for (a, ω), lets the supervisor pass or override it, and integrates the
unicycle exactly over the period in steps of about ``dt`` (the sampling of
the recorded trajectory).

Segment progress (see :mod:`.route`): a drive segment's target is reached
when the robot is within ``tol`` of it; the robot moves on once its state is
inside every tunnel of the switch set (position and straight stop), braking
to a halt first where the segment must end standing or the moving state does
not fit yet; a halt outside the switch set halves ``tol`` and drives on.
A dwell segment holds the robot (a = -B) for its dwell time.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .dwa import DWA
from .dynamics import Limits, State, step
from .obstacles import MovingObstacle, sense
from .route import Segment
from .shapes import Tunnel
from .supervisor import Intervention, Supervisor


@dataclass
class Trace:
    """The raw run: samples (t, state, applied a, segment, override) and events."""

    rows: list[tuple] = field(default_factory=list)
    interventions: list[Intervention] = field(default_factory=list)
    seg_start: dict[int, float] = field(default_factory=dict)
    seg_end: dict[int, float] = field(default_factory=dict)
    seg_dist: dict[int, float] = field(default_factory=dict)
    fallbacks: int = 0
    finished: bool = False

    def arrays(self) -> dict[str, np.ndarray]:
        R = np.array(self.rows, dtype=float).reshape(-1, 9)
        names = ("t", "x", "y", "theta", "v", "omega", "a", "segment", "override")
        return {n: R[:, i] for i, n in enumerate(names)}


def _state_fits(s: State, tunnels: list[Tunnel], B: float, tol: float) -> bool:
    """Position and straight stop inside every tunnel (within tol)."""
    stop = s.v * s.v / (2 * B)
    end = (s.x + stop * math.cos(s.theta), s.y + stop * math.sin(s.theta))
    return all(t.violation((s.x, s.y)) <= tol and t.violation(end) <= tol for t in tunnels)


def run(segments: list[Segment], start: State, lim: Limits, sup: Supervisor, dwa: DWA,
        obstacles: list[MovingObstacle], dt: float, max_time: float,
        reach_tol: float, tunnel_tol: float) -> Trace:
    T = dwa.T
    n_sub = max(1, math.ceil(T / dt - 1e-9))
    h = T / n_sub
    tr = Trace()
    s, t, i = start, 0.0, 0
    phase, dwell_end = "drive", 0.0
    tol = [reach_tol] * len(segments)
    tr.rows.append((t, s.x, s.y, s.theta, s.v, s.omega, 0.0, 0, 0))
    if segments:
        tr.seg_start[0] = 0.0

    def advance():
        nonlocal i, phase, dwell_end
        tr.seg_end[i] = t
        if segments[i].kind == "drive":
            tr.seg_dist[i] = float(np.hypot(*(segments[i].target - s.pos)))
        i += 1
        phase = "drive"
        if i < len(segments):
            tr.seg_start[i] = t
            dwell_end = t + segments[i].dwell
    brake = (-lim.B, 0.0)
    while i < len(segments) and t < max_time - 1e-9:
        seg = segments[i]
        proposal = None
        if seg.kind == "dwell":
            if s.v == 0.0 and t >= dwell_end - 1e-9:
                advance()
                continue
            proposal = brake
        else:
            d = float(np.hypot(*(seg.target - s.pos)))
            if phase == "drive" and d <= tol[i]:
                if not seg.stop and _state_fits(s, seg.switch, lim.B, tunnel_tol):
                    advance()
                    continue
                phase = "stop"
            if phase == "stop":
                if s.v == 0.0:
                    if _state_fits(s, seg.switch, lim.B, tunnel_tol):
                        advance()
                        continue
                    tol[i] /= 2
                    phase = "drive"
                else:
                    proposal = brake
        centers, radii = sense(obstacles, t)
        if proposal is None:
            p = dwa.propose(s, seg.target, seg.tunnel, seg.v_pass, tol[i], centers, radii)
            tr.fallbacks += p.fallback
            proposal = (p.a, p.omega)
        a, w, iv = sup.decide(t, s.x, s.y, s.v, proposal, centers, radii)
        if iv is not None:
            tr.interventions.append(iv)
        for _ in range(n_sub):
            s = step(s, a, w, h)
            t += h
            tr.rows.append((t, s.x, s.y, s.theta, s.v, s.omega, a, i, iv is not None))
    tr.finished = i >= len(segments)
    return tr
