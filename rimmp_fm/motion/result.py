"""``SimResult``: the trajectory and what was measured on it.

Measured on every sample of the trajectory:

* tunnel membership: how far the centre is outside the tunnel of the step it
  is driving (0 inside; allowed up to ``tunnel_tol``);
* static clearance: Euclidean distance from the centre to each obstacle
  polygon minus the radius (>= 0: no contact) and to the workspace boundary;
* moving clearance: distance between the robot's and each obstacle's discs;
* contacts with moving obstacles, each with the robot's speed: passive safety
  (seed Lemma 3) allows contact only while the robot stands (v = 0) — a
  contact with v > 0 is an *active collision*, a violation;
* the braking invariant v > 0 → d∞(p, O) > s(v) (DESIGN.md), a diagnostic.
"""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field

import numpy as np

from .dynamics import Limits
from .mission_run import MissionStep
from .obstacles import MovingObstacle
from .route import Segment
from .shapes import linf_pairs
from .supervisor import Intervention
from .world import World


@dataclass(frozen=True)
class SegmentReport:
    index: int
    plan: int
    step: int
    action: str
    kind: str
    target: tuple[float, float]
    t_start: float | None
    t_end: float | None
    reached: bool
    distance: float | None       # to the target when the robot moved on
    tunnel_violation: float      # max over its samples (m)
    in_tunnel: bool = True       # tunnel_violation <= the tolerance

    def to_json(self) -> dict:
        r = lambda x: None if x is None else round(float(x), 6)  # noqa: E731
        return {"index": self.index, "plan": self.plan, "step": self.step,
                "action": self.action, "kind": self.kind, "target": list(self.target),
                "t_start": r(self.t_start), "t_end": r(self.t_end), "reached": self.reached,
                "distance": r(self.distance), "tunnel_violation": float(self.tunnel_violation),
                "in_tunnel": self.in_tunnel}


@dataclass(frozen=True)
class Contact:
    """A maximal run of samples in which the robot's disc meets obstacle ``obstacle``."""

    obstacle: str
    t_start: float
    t_end: float
    max_speed: float

    @property
    def active(self) -> bool:
        return self.max_speed > 0.0

    def to_json(self) -> dict:
        return {"obstacle": self.obstacle, "t_start": round(self.t_start, 6),
                "t_end": round(self.t_end, 6), "max_speed": self.max_speed,
                "active": self.active}


@dataclass
class SimResult:
    spec: str
    mode: str                      # "problem" | "mission"
    problem: str | None
    seed: int
    dt: float
    period: float
    limits: Limits
    V: float
    Ds: float
    supervised: bool
    traj: dict[str, np.ndarray]
    segments: list[Segment]
    reports: list[SegmentReport]
    obstacles: list[MovingObstacle]
    obstacle_xy: list[np.ndarray]          # centres at the samples
    obstacle_present: list[np.ndarray]
    static_clearance: dict[str, float]
    workspace_clearance: float | None
    moving_clearance: dict[str, float]
    interventions: list[Intervention]
    contacts: list[Contact]
    invariant_violations: int
    finished: bool
    fallbacks: int
    world: World
    tunnel_tol: float
    mission: list[MissionStep] = field(default_factory=list)
    wall_seconds: float = 0.0
    #: wall seconds of simulate()'s stages: load, plan (ITMP or synthesis), geometry
    #: (segments, world, moving obstacles), loop (the closed loop), report (measuring)
    timings: dict[str, float] = field(default_factory=dict)
    #: the same stages in CPU seconds of this process (worker processes not counted)
    cpu_timings: dict[str, float] = field(default_factory=dict)

    # ------------------------------------------------------------ verdicts
    @property
    def time(self) -> float:
        return float(self.traj["t"][-1]) if len(self.traj["t"]) else 0.0

    @property
    def real_time_factor(self) -> float | None:
        """Simulated seconds per wall second of the whole :func:`simulate` call."""
        return self.time / self.wall_seconds if self.wall_seconds > 0 else None

    @property
    def loop_factor(self) -> float | None:
        """Simulated seconds per wall second of the closed loop alone."""
        s = self.timings.get("loop")
        return self.time / s if s else None

    @property
    def active_collisions(self) -> list[Contact]:
        return [c for c in self.contacts if c.active]

    @property
    def goal_reached(self) -> bool:
        return self.finished and all(r.reached for r in self.reports if r.kind == "drive")

    @property
    def max_tunnel_violation(self) -> float:
        return max((r.tunnel_violation for r in self.reports), default=0.0)

    @property
    def violations(self) -> list[str]:
        """Safety violations: active collisions, static contact, leaving a tunnel."""
        out = [f"active collision with {c.obstacle} at t={c.t_start:.2f}s "
               f"(robot speed {c.max_speed:.3f} m/s)" for c in self.active_collisions]
        out += [f"touches static obstacle {n} (clearance {d:.4f} m)"
                for n, d in self.static_clearance.items() if d < 0]
        if self.workspace_clearance is not None and self.workspace_clearance < -self.tunnel_tol:
            out.append(f"leaves the workspace (clearance {self.workspace_clearance:.4f} m)")
        out += [f"segment {r.index} ({r.action}) leaves its tunnel by {r.tunnel_violation:.2e} m"
                for r in self.reports if not r.in_tunnel]
        return out

    @property
    def ok(self) -> bool:
        """Safe and complete: no violation, and every waypoint reached."""
        return not self.violations and self.goal_reached

    def summary(self) -> dict:
        mc = min(self.moving_clearance.values(), default=None)
        sc = min(self.static_clearance.values(), default=None)
        return {"ok": self.ok, "goal_reached": self.goal_reached, "time": round(self.time, 3),
                "segments": len(self.reports), "interventions": len(self.interventions),
                "contacts": len(self.contacts), "active_collisions": len(self.active_collisions),
                "min_static_clearance": sc, "min_moving_clearance": mc,
                "max_tunnel_violation": self.max_tunnel_violation,
                "invariant_violations": self.invariant_violations,
                "planner_fallbacks": self.fallbacks}

    def to_json(self, trajectory: bool = False) -> dict:
        d = {"spec": self.spec, "mode": self.mode, "problem": self.problem, "seed": self.seed,
             "dt": self.dt, "control_period": self.period, "supervised": self.supervised,
             "robot": {"B": self.limits.B, "A": self.limits.A, "vmax": self.limits.vmax,
                       "turn": self.limits.turn, "eps": self.limits.eps,
                       "radius": self.limits.radius},
             "V": self.V, "D_s": self.Ds, **self.summary(),
             "violations": self.violations,
             "waypoints_reached": [r.reached for r in self.reports if r.kind == "drive"],
             "segments_report": [r.to_json() for r in self.reports],
             "static_clearance": self.static_clearance,
             "workspace_clearance": self.workspace_clearance,
             "moving_clearance": self.moving_clearance,
             "interventions_list": [iv.to_json() for iv in self.interventions],
             "contacts_list": [c.to_json() for c in self.contacts],
             "obstacles": [o.to_json() for o in self.obstacles],
             "mission": [m.to_json() for m in self.mission],
             "wall_seconds": round(self.wall_seconds, 3),
             "real_time_factor": _round(self.real_time_factor, 2),
             "loop_real_time_factor": _round(self.loop_factor, 2),
             "timings": {k: round(v, 4) for k, v in self.timings.items()},
             "cpu_timings": {k: round(v, 4) for k, v in self.cpu_timings.items()}}
        if trajectory:
            d["trajectory"] = {k: v.tolist() for k, v in self.traj.items()}
        return d

    COLUMNS = ("t", "x", "y", "theta", "v", "omega", "a", "segment", "override")

    def csv_text(self) -> str:
        """The trajectory as CSV: one row per sample, plus each obstacle's centre."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        names = [o.name for o in self.obstacles]
        w.writerow(list(self.COLUMNS) + ["d_moving"] + [f"{n}_{c}" for n in names for c in "xy"])
        dmov = self._moving_gap().min(axis=0) if self.obstacles else None
        for k in range(len(self.traj["t"])):
            row = [f"{self.traj[c][k]:.6g}" if c not in ("segment", "override")
                   else int(self.traj[c][k]) for c in self.COLUMNS]
            row.append("" if dmov is None or not np.isfinite(dmov[k]) else f"{dmov[k]:.6g}")
            for xy, pr in zip(self.obstacle_xy, self.obstacle_present):
                row += ([f"{xy[k, 0]:.6g}", f"{xy[k, 1]:.6g}"] if pr[k] else ["", ""])
            w.writerow(row)
        return buf.getvalue()

    def write_csv(self, path) -> None:
        with open(path, "w", newline="") as f:
            f.write(self.csv_text())

    def _moving_gap(self) -> np.ndarray:
        """(obstacles, samples): distance between the discs, inf where absent."""
        P = np.stack([self.traj["x"], self.traj["y"]], axis=1)
        rows = []
        for o, xy, pr in zip(self.obstacles, self.obstacle_xy, self.obstacle_present):
            g = np.sqrt(((P - xy) ** 2).sum(axis=1)) - o.radius - self.limits.radius
            rows.append(np.where(pr, g, np.inf))
        return np.array(rows).reshape(len(self.obstacles), len(P))


def _round(x, n):
    return None if x is None else round(x, n)


def evaluate(base: dict, traj: dict, segments: list[Segment], obstacles: list[MovingObstacle],
             world: World, limits: Limits, sup, trace, tunnel_tol: float) -> SimResult:
    """Measure a raw run (:class:`~.engine.Trace`) and make the result."""
    P = np.stack([traj["x"], traj["y"]], axis=1)
    seg_ix = traj["segment"].astype(int)
    reports = []
    for s in segments:
        mask = seg_ix == s.index
        viol = float(s.tunnel.violation(P[mask]).max()) if mask.any() else 0.0
        reports.append(SegmentReport(s.index, s.plan, s.step, s.action, s.kind,
                                     tuple(map(float, s.target)),
                                     trace.seg_start.get(s.index), trace.seg_end.get(s.index),
                                     s.index in trace.seg_end, trace.seg_dist.get(s.index),
                                     viol, viol <= tunnel_tol))
    r = limits.radius
    static = dict(zip(world.statics.names, (world.statics.clearance(P) - r).tolist()))
    ws = (float((-world.workspace.signed_distance(P)).min() - r)
          if world.workspace is not None else None)
    oxy, opr = [], []
    for o in obstacles:
        xy, pr = o.positions(traj["t"])
        oxy.append(xy)
        opr.append(pr)
    res = SimResult(**base, limits=limits, V=sup.V, Ds=sup.Ds, supervised=sup.enabled,
                    traj=traj, segments=segments, reports=reports, obstacles=obstacles,
                    obstacle_xy=oxy, obstacle_present=opr, static_clearance=static,
                    workspace_clearance=ws, moving_clearance={}, interventions=trace.interventions,
                    contacts=[], invariant_violations=0, finished=trace.finished,
                    fallbacks=trace.fallbacks, world=world, tunnel_tol=tunnel_tol)
    if obstacles:
        gap = res._moving_gap()
        res.moving_clearance = {o.name: float(g.min()) for o, g in zip(obstacles, gap)}
        res.contacts = _contacts(obstacles, gap, traj)
        res.invariant_violations = _invariant(res, P, sup)
    return res


def _contacts(obstacles, gap, traj) -> list[Contact]:
    out = []
    for o, g in zip(obstacles, gap):
        touch = g <= 0
        k = 0
        n = len(touch)
        while k < n:
            if not touch[k]:
                k += 1
                continue
            j = k
            while j + 1 < n and touch[j + 1]:
                j += 1
            out.append(Contact(o.name, float(traj["t"][k]), float(traj["t"][j]),
                               float(traj["v"][k:j + 1].max())))
            k = j + 1
    return sorted(out, key=lambda c: c.t_start)


def _invariant(res: SimResult, P, sup) -> int:
    """Samples that break v > 0 → d∞(p, O) > s(v) (O: the obstacles present)."""
    v = res.traj["v"]
    moving = v > 0
    if not moving.any():
        return 0
    d = np.full(len(v), np.inf)
    for o, xy, pr in zip(res.obstacles, res.obstacle_xy, res.obstacle_present):
        di = linf_pairs(P, xy, np.full(len(v), o.radius))
        d = np.minimum(d, np.where(pr, di, np.inf))
    return int(np.sum(moving & ~(d > sup.s(v))))
