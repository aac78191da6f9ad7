"""The Dynamic Window Approach (Fox, Burgard, Thrun 1997) inside a tunnel.

Each control period T the planner searches the *dynamic window*: the
speeds v_c reachable within T (v ± T·[-B, A], within [0, v_max]) times the
turn rates ω_c ∈ [-turn, turn] (ω is commanded directly, :mod:`.dynamics`).
A candidate holds a = (v_c - v)/T and ω_c for one period.  It is
*admissible* iff

* its arc (sampled, closed form) stays in the tunnel P^[k], and so does the
  straight stop from its end (v_c²/(2B) along the final heading) — the
  tunnel is convex, so the end point of that stop suffices; a state from
  which the straight stop stays inside is kept by every admissible choice
  and by the supervisor's override (a = -B, ω = 0);
* Fox's admissible-velocity rule holds for the moving obstacles as sensed
  now: v_c <= sqrt(2 B dist(v_c, ω_c)), dist the arc length to the first
  contact on the look-ahead arc;
* the supervisor would find the next state safe even if every obstacle came
  V·T closer (``supervisor_aware``; d∞ is 1-Lipschitz, so this is exact
  worst-case reasoning and keeps overrides for when nothing else is left).

The objective is Fox's weighted sum — heading to the target, clearance to
the moving obstacles, velocity — plus progress towards the target; the
velocity term prefers the approach speed v_des(d) = sqrt(v_pass² + 2 b d)
(b a comfortable fraction of B) so the robot arrives slow where it must stop
or turn.  With no admissible candidate the planner brakes straight (-B, 0).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .dynamics import Limits, State, arc, wrap
from .shapes import Tunnel, euclid_to_discs, linf_to_disc
from .supervisor import Supervisor


@dataclass(frozen=True)
class DWAConfig:
    nv: int = 7                 # speeds in the window
    nw: int = 21                # turn rates in [-turn, turn]
    samples: int = 6            # arc samples per period checked against the tunnel
    look: float = 2.0           # s: look-ahead for the obstacle terms
    look_samples: int = 16
    w_heading: float = 1.0
    w_clearance: float = 0.3
    w_velocity: float = 0.8
    w_progress: float = 0.6
    clear_cap: float = 2.0      # m: clearance counted up to this
    margin: float = 1e-3        # m: predicted samples keep this far inside the tunnel
    comfort: float = 0.5        # fraction of B for the planned approach speed
    supervisor_aware: bool = True


@dataclass(frozen=True)
class Proposal:
    a: float
    omega: float
    admissible: int             # how many candidates were admissible
    fallback: bool              # no admissible candidate: brake straight


class DWA:
    def __init__(self, limits: Limits, period: float, supervisor: Supervisor,
                 config: DWAConfig = DWAConfig()):
        self.lim, self.T, self.sup, self.cfg = limits, period, supervisor, config

    def v_des(self, s: State, target: np.ndarray, v_pass: float, tol: float) -> float:
        d = float(np.hypot(*(target - s.pos)))
        b = self.cfg.comfort * self.lim.B
        v = min(self.lim.vmax, np.sqrt(v_pass ** 2 + 2 * b * max(0.0, d - tol / 2)))
        err = float(wrap(np.arctan2(target[1] - s.y, target[0] - s.x) - s.theta))
        return v * max(0.0, np.cos(err)) if d > 1e-9 else 0.0

    def propose(self, s: State, target: np.ndarray, tunnel: Tunnel, v_pass: float,
                tol: float, centers: np.ndarray, radii: np.ndarray) -> Proposal:
        lim, cfg, T = self.lim, self.cfg, self.T
        vdes = self.v_des(s, target, v_pass, tol)
        v_lo, v_hi = max(0.0, s.v - lim.B * T), min(lim.vmax, s.v + lim.A * T)
        vs = np.unique(np.concatenate([np.linspace(v_lo, v_hi, cfg.nv),
                                       [min(max(vdes, v_lo), v_hi)]]))
        bearing = np.arctan2(target[1] - s.y, target[0] - s.x)
        w_align = float(np.clip(wrap(bearing - s.theta) / T, -lim.turn, lim.turn))
        ws = np.unique(np.concatenate([np.linspace(-lim.turn, lim.turn, cfg.nw), [w_align]]))
        V, W = (g.ravel() for g in np.meshgrid(vs, ws, indexing="ij"))
        Acc = (V - s.v) / T
        tj = T * np.arange(1, cfg.samples + 1) / cfg.samples
        X, Y, TH, _ = arc(s.x, s.y, s.theta, s.v, Acc[:, None], W[:, None], tj[None, :])
        xe, ye, the = X[:, -1], Y[:, -1], TH[:, -1]
        stop = V * V / (2 * lim.B)
        brake = np.stack([xe + stop * np.cos(the), ye + stop * np.sin(the)], axis=1)
        # the tunnel: no predicted sample further out than margin (or than now)
        A, b = self._rows(tunnel, s.pos)
        here = s.pos @ A.T - b
        limit = np.maximum(here, -cfg.margin)
        pts = np.stack([X, Y], axis=-1)
        # Rows are unit-norm, so a row's value moves by at most the distance
        # travelled: a row with here + reach <= limit holds at every predicted
        # sample and need not be evaluated (exactly the same verdicts; with
        # thousands of obstacles almost every facet of the tunnel is far away).
        reach = max(float(np.sqrt(((pts - s.pos) ** 2).sum(axis=-1)).max()),
                    float(np.sqrt(((brake - s.pos) ** 2).sum(axis=-1)).max()))
        rows = here + reach + 1e-9 > limit
        A, b, lim_rows = A[rows], b[rows], limit[rows]
        ok = (np.all(pts @ A.T - b <= lim_rows, axis=(1, 2))
              & np.all(brake @ A.T - b <= lim_rows, axis=1))
        end = np.stack([xe, ye], axis=1)
        clear = np.ones_like(V)
        near = self._near(s, centers, radii)
        if near.any():
            ok &= self._obstacles_ok(V, W, end, the, pts, centers[near], radii[near], clear)
        if not ok.any():
            return Proposal(-lim.B, 0.0, 0, True)
        d_now = float(np.hypot(*(target - s.pos)))
        d_end = np.hypot(target[0] - xe, target[1] - ye)
        heading = 1.0 - np.abs(wrap(np.arctan2(target[1] - ye, target[0] - xe) - the)) / np.pi
        heading = np.where(d_end < 1e-6, 1.0, heading)
        velocity = 1.0 - np.abs(V - vdes) / lim.vmax
        progress = np.clip((d_now - d_end) / (lim.vmax * T), -1.0, 1.0)
        score = (cfg.w_heading * heading + cfg.w_clearance * clear
                 + cfg.w_velocity * velocity + cfg.w_progress * progress)
        score = np.where(ok, score, -np.inf)
        i = int(np.argmax(score))
        return Proposal(float(Acc[i]), float(W[i]), int(ok.sum()), False)

    def _rows(self, tunnel: Tunnel, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The tunnel's rows that can decide a candidate while the robot is inside.

        :meth:`Tunnel.core` (precomputed per tunnel) keeps every row within
        margin + 10⁻⁶ of the polytope.  With the robot inside (every core row <= 0
        here) each core row's limit is <= 0, so a sample that passes them lies in
        the polytope, where every other row is below -margin <= its limit: the
        verdicts are the same as with all rows.  Outside (float error, or a
        start off the tunnel) all rows are used."""
        core = tunnel.core(self.cfg.margin + 1e-6)
        if core is not None:
            A, b = tunnel.A[core], tunnel.b[core]
            if np.all(pos @ A.T - b <= 0):
                return A, b
        return tunnel.A, tunnel.b

    def _near(self, s: State, centers, radii) -> np.ndarray:
        """The discs that can matter to some candidate this period: within the
        look-ahead travel plus the clearance cap, or the supervisor's reach."""
        if len(radii) == 0:
            return np.zeros(0, bool)
        lim, cfg, T, sup = self.lim, self.cfg, self.T, self.sup
        reach = max(lim.vmax * (T + cfg.look) + cfg.clear_cap + lim.radius,
                    float(sup.S(lim.vmax)) + (lim.vmax + sup.V) * T)
        gap = np.hypot(centers[:, 0] - s.x, centers[:, 1] - s.y) - radii
        return gap <= reach + sup.V * (T + cfg.look)

    def _obstacles_ok(self, V, W, end, the, pts, centers, radii, clear) -> np.ndarray:
        """Fox's admissible velocities and the supervisor's check; fills ``clear``."""
        lim, cfg, T, sup = self.lim, self.cfg, self.T, self.sup
        ok = np.ones(len(V), bool)
        if sup.enabled and cfg.supervisor_aware:
            d_next = linf_to_disc(end, centers, radii).min(axis=1) - sup.V * T
            ok &= d_next > sup.S(V)
        tl = cfg.look * np.arange(1, cfg.look_samples + 1) / cfg.look_samples
        LX, LY, _, _ = arc(end[:, 0:1], end[:, 1:2], the[:, None], V[:, None], 0.0,
                           W[:, None], tl[None, :])
        look = np.concatenate([pts, np.stack([LX, LY], axis=-1)], axis=1)   # (N, k, 2)
        gap = euclid_to_discs(look, centers, radii).min(axis=-1) - lim.radius  # (N, k)
        hit = gap <= 0
        first = np.where(hit.any(axis=1), hit.argmax(axis=1), -1)
        k_commit = pts.shape[1]
        t_hit = np.where(first < k_commit, 0.0, tl[np.clip(first - k_commit, 0, None)])
        dist = np.where(first < 0, np.inf, V * t_hit)
        ok &= V <= np.sqrt(2 * lim.B * dist) + 1e-12
        clear[:] = np.clip(gap.min(axis=1), 0.0, cfg.clear_cap) / cfg.clear_cap
        return ok
