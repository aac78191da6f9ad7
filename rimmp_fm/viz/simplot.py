"""The picture of a simulation run: the map and the speed over time.

Map: workspace, static obstacles (grey), C-obstacles grown by the robot's
radius (dashed), labelled regions, the tunnels P^[k] (translucent), the
waypoints, the trajectory coloured by speed, the moving obstacles' traces
(with their disc at the end) and the supervisor's interventions (red ×).
Speed plot: v(t) with the override periods shaded and the limit v_max.
Obstacles are labelled (up to :data:`MAX_LABELS`), a mission's non-motion
actions are labelled with their mission step, each legend entry appears once,
and the map's legend sits below the map, off the waypoints.  "safe" with
contacts means passive safety: a moving obstacle touched the robot only while
it stood (the gap is then negative).
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")   # no display: files only

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.patches import Circle, Patch, Polygon as MplPolygon  # noqa: E402

MAX_LABELS = 60     # obstacles labelled by name; more would only be ink


def _legend(ax, extra=(), **kw) -> None:
    """The legend of ``ax`` with every label once (first handle wins), ``extra``
    (handle, label) pairs appended."""
    handles, labels = ax.get_legend_handles_labels()
    seen: dict[str, object] = {}
    for h, lab in [*zip(handles, labels), *extra]:
        if lab and not lab.startswith("_") and lab not in seen:
            seen[lab] = h
    if seen:
        ax.legend(list(seen.values()), list(seen), **kw)


def _poly(ax, vs, **kw):
    ax.add_patch(MplPolygon(np.asarray(vs), closed=True, **kw))


def plot_map(ax, res) -> None:
    """Draw the map panel of ``res`` (a :class:`~rimmp_fm.motion.SimResult`) on ``ax``."""
    w = res.world
    if w.workspace is not None:
        _poly(ax, w.workspace.vertices, fill=False, ec="black", lw=1.5)
    cmap = plt.get_cmap("tab10")
    extra = []
    for k, seg in enumerate(res.segments):
        vs = seg.tunnel.vertices()
        if len(vs) >= 3 and seg.kind == "drive":
            _poly(ax, vs, fc=cmap(k % 10), ec=cmap(k % 10), alpha=0.08, lw=0.6)
            if not extra:
                extra.append((Patch(fc=cmap(0), ec=cmap(0), alpha=0.25),
                              "tunnels P^[k] (one per step)"))
    for r in w.regions:
        _poly(ax, r.vertices, fc="#9ecae1", ec="#3182bd", alpha=0.5, lw=0.8)
        c = r.vertices.mean(axis=0)
        ax.text(c[0], c[1], r.name, ha="center", va="center", fontsize=7, color="#08306b")
    # one collection per layer: thousands of patches one by one take seconds
    if w.obstacles:
        ax.add_collection(PolyCollection([o.vertices for o in w.obstacles], closed=True,
                                         facecolors="0.55", edgecolors="0.3", linewidths=0.8))
        extra.append((Patch(fc="0.55", ec="0.3"), "static obstacles"))
        if len(w.obstacles) <= MAX_LABELS:
            for o in w.obstacles:
                c = np.asarray(o.vertices).mean(axis=0)
                ax.text(c[0], c[1], o.name, ha="center", va="center", fontsize=7,
                        color="white", fontweight="bold", zorder=3.5)
    grown = [g.vertices for g in w.grown if len(g.vertices) >= 3]
    if grown:
        ax.add_collection(PolyCollection(grown, closed=True, facecolors="none",
                                         edgecolors="0.3", linestyles="--", linewidths=0.8))
        extra.append((Patch(fc="none", ec="0.3", ls="--"), "C-obstacles (grown by the radius)"))
    pts = [s.start for s in res.segments] + [s.target for s in res.segments[-1:]]
    if pts:
        P = np.array(pts)
        ax.plot(P[:, 0], P[:, 1], ":", color="0.4", lw=0.8, zorder=3)
        ax.plot(P[:, 0], P[:, 1], "o", ms=3.5, mfc="white", mec="black", zorder=5,
                label="waypoints")
    if res.mode == "mission":       # the mission step (1, 2, …) of every non-motion action
        with_plan = [m.index for m in res.mission if m.plan is not None]
        stacked: dict[tuple, int] = {}
        for seg in res.segments:
            if seg.action == "move":
                continue
            key = (round(float(seg.start[0]), 2), round(float(seg.start[1]), 2))
            n = stacked.get(key, 0)
            stacked[key] = n + 1
            step = with_plan[seg.plan] + 1 if seg.plan < len(with_plan) else seg.plan + 1
            ax.annotate(f"step {step}: {seg.action}", seg.start, xytext=(5, 5 + 9 * n),
                        textcoords="offset points", fontsize=6, zorder=6,
                        bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "0.6",
                              "alpha": 0.8})
    for k, (o, xy, pr) in enumerate(zip(res.obstacles, res.obstacle_xy, res.obstacle_present)):
        if pr.any():
            q = xy[pr]
            ax.plot(q[:, 0], q[:, 1], "--", color="#2ca02c", lw=1.0, alpha=0.9, zorder=4.5,
                    label="moving obstacles" if k == 0 else None)
            ax.add_patch(Circle(q[-1], o.radius, fc="#2ca02c", ec="#196619", alpha=0.5,
                                zorder=4.6))
            ax.text(q[-1][0], q[-1][1], o.name, fontsize=6, ha="center", va="center",
                    zorder=4.7)
    x, y, v = res.traj["x"], res.traj["y"], res.traj["v"]
    if len(x) > 1:
        seg = np.stack([np.stack([x[:-1], y[:-1]], 1), np.stack([x[1:], y[1:]], 1)], 1)
        lc = LineCollection(seg, cmap="viridis", norm=plt.Normalize(0, res.limits.vmax),
                            lw=2.2, zorder=4)
        lc.set_array(0.5 * (v[:-1] + v[1:]))
        ax.add_collection(lc)
        ax.figure.colorbar(lc, ax=ax, fraction=0.03, pad=0.01, label="speed v (m/s)")
    if res.interventions:
        iv = np.array([(i.x, i.y) for i in res.interventions])
        ax.plot(iv[:, 0], iv[:, 1], "x", color="red", ms=5, mew=1.2, zorder=6,
                label=f"supervisor override ({len(res.interventions)})")
    for c in res.contacts:
        k = int(np.searchsorted(res.traj["t"], c.t_start))
        ax.plot(x[k], y[k], "s", ms=7, mfc="none", mec="red" if c.active else "orange",
                zorder=7)
    ax.set_aspect("equal")
    if w.workspace is not None:      # obstacles may roam outside: keep the workspace in view
        lo, hi = w.workspace.vertices.min(axis=0), w.workspace.vertices.max(axis=0)
        pad = 0.03 * float((hi - lo).max())
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
    else:
        ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    title = f"{res.spec}: {res.mode}" + (f" {res.problem}" if res.problem else "")
    ax.set_title(f"{title} — t = {res.time:.1f} s, {_verdict(res)}"
                 f"{'' if res.goal_reached else ', goal not reached'}", fontsize=9)
    # below the map, never over a waypoint
    _legend(ax, extra, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=4, fontsize=7,
            framealpha=0.9)


def _verdict(res) -> str:
    if res.violations:
        return "VIOLATION"
    passive = [c for c in res.contacts if not c.active]
    if passive:
        return (f"safe (passive safety: {len(passive)} contact(s), gap <= 0, all while the "
                "robot stood still)")
    return "safe"


def plot_speed(ax, res) -> None:
    """v(t), the speed limit, and the override periods (shaded)."""
    t, v = res.traj["t"], res.traj["v"]
    ax.plot(t, v, color="#1f77b4", lw=1.2, label="v")
    ax.axhline(res.limits.vmax, color="0.5", ls="--", lw=0.8, label="v_max")
    first = True
    for iv in res.interventions:
        ax.axvspan(iv.t, iv.t + res.period, color="red", alpha=0.25, lw=0,
                   label="override: a = -B" if first else None)
        first = False
    for c in res.contacts:
        ax.axvline(c.t_start, color="red" if c.active else "orange", lw=1,
                   label="active collision" if c.active else
                   "contact at v = 0 (passive safety: the robot stands)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("v (m/s)")
    ax.set_ylim(0, res.limits.vmax * 1.15)
    ax.set_xlim(0, max(res.time, 1e-3))
    _legend(ax, loc="upper right", fontsize=7, ncol=4)


def plot_simulation(res, path) -> str:
    """Write the map and the speed plot of ``res`` to the PNG ``path``; returns the path."""
    W = res.world.workspace
    aspect = 0.5
    if W is not None:
        span = W.vertices.max(axis=0) - W.vertices.min(axis=0)
        aspect = float(span[1] / max(span[0], 1e-9))
    fig = plt.figure(figsize=(11, 11 * aspect * 0.85 + 2.6))
    gs = fig.add_gridspec(2, 1, height_ratios=[max(aspect * 4, 1.5), 1.2])
    plot_map(fig.add_subplot(gs[0]), res)
    plot_speed(fig.add_subplot(gs[1]), res)
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")   # the legends below the map included
    plt.close(fig)
    return str(path)
