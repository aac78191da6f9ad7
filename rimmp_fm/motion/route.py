"""Plans (ξ^K = ⟨T, Y, P⟩) as a sequence of segments the robot drives.

Step k of a plan takes the robot from waypoint p^[k] to p^[k+1] inside the
tunnel P^[k] (the plan's waypoints and tunnels are for the robot's centre:
the C-obstacles and the shrunk workspace already account for its radius, so
nothing is shrunk here).  A step whose waypoints coincide (a ``stay``
action: pick, drop) is a *dwell*: the robot stands for a fixed time.  A
drive segment ends with a full stop when the next one is a dwell or there is
no next one; otherwise the robot passes the waypoint at a speed that suits
the turn ahead.  The *switch set* of a drive segment lists the tunnels the
robot is in while it stands at (or passes) its target: those of the dwells
after it and of the next drive segment; the robot moves on only once its
state is inside all of them, so every sample lies in the tunnel of its step.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from .shapes import Tunnel


@dataclass
class Segment:
    index: int
    plan: int                 # which plan of the run (mission step), 0 for a problem
    step: int                 # k: the plan's step
    action: str
    start: np.ndarray         # p^[k]
    target: np.ndarray        # p^[k+1]
    tunnel: Tunnel            # P^[k]
    kind: str                 # "drive" | "dwell"
    dwell: float = 0.0
    stop: bool = True         # a drive segment ends standing still
    v_pass: float = 0.0       # the speed to pass the target at (0 if stop)
    switch: list[Tunnel] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"index": self.index, "plan": self.plan, "step": self.step,
                "action": self.action, "kind": self.kind,
                "start": self.start.tolist(), "target": self.target.tolist()}


def _f(x) -> float:
    return float(Fraction(str(x)))


def plan_record(plan) -> dict:
    """A plan as its JSON record (PlanResult, or a record of a mission's plan)."""
    return plan.to_json() if hasattr(plan, "to_json") else plan


def segments_of(plan, plan_index: int = 0, dwell: float = 1.0,
                first_index: int = 0) -> list[Segment]:
    """The segments of one plan (a PlanResult or its JSON record)."""
    rec = plan_record(plan)
    wps = [np.array((_f(x), _f(y))) for x, y in rec.get("waypoints", [])]
    tunnels = [Tunnel.from_rows(rows) for rows in rec.get("tunnels", [])]
    out = []
    for k, action in enumerate(rec.get("actions", [])):
        a, b = wps[k], wps[k + 1]
        same = bool(np.all(a == b))
        out.append(Segment(first_index + len(out), plan_index, k, action, a, b, tunnels[k],
                           "dwell" if same else "drive", dwell=dwell if same else 0.0))
    return out


def link(segments: list[Segment], vmax: float) -> list[Segment]:
    """Set stop flags, pass speeds and switch sets along the whole run."""
    for i, seg in enumerate(segments):
        if seg.kind != "drive":
            continue
        j = i + 1
        seg.switch = []
        while j < len(segments) and segments[j].kind == "dwell":
            seg.switch.append(segments[j].tunnel)
            j += 1
        nxt = segments[j] if j < len(segments) else None
        if nxt is not None:
            seg.switch.append(nxt.tunnel)
        # between two plans (mission tasks) the robot stands at its start pose
        seg.stop = nxt is None or j > i + 1 or nxt.plan != seg.plan
        if seg.stop:
            seg.v_pass = 0.0
        else:
            d0 = seg.target - seg.start
            d1 = nxt.target - nxt.start
            c = float(d0 @ d1) / max(np.linalg.norm(d0) * np.linalg.norm(d1), 1e-12)
            seg.v_pass = vmax * max(0.0, c) ** 2
    return segments


def route_points(segments: list[Segment]) -> np.ndarray:
    """The polyline of the waypoints (for obstacles that cross the route)."""
    pts = []
    for s in segments:
        for p in (s.start, s.target):
            if not pts or np.any(pts[-1] != p):
                pts.append(p)
    return np.array(pts).reshape(-1, 2)
