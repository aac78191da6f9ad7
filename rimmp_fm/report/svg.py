"""A plan drawn as inline SVG: workspace, obstacles, regions, the C-space margin,
waypoints, tunnels, numbered steps and the action of each step.

Drawing only (floats are fine here; every number the audit checks is exact):
one ``<path class="segment">`` per segment and one ``<polygon class="tunnel">``
per tunnel, so a test can count them.  A tunnel is the intersection of its
half-planes ``hx·x + hy·y ≤ c``, clipped here against the workspace's bounding
box.  The C-space margin is the robot's radius: obstacles grown by it (a
round-joined stroke of width 2r is exactly the Minkowski sum's boundary band)
and the workspace shrunk by it.
"""
from __future__ import annotations

from html import escape
from typing import Any, Iterable, Sequence

Pt = tuple[float, float]


def _f(x: Any) -> float:
    return float(x)


def clip(poly: list[Pt], hx: float, hy: float, c: float) -> list[Pt]:
    """Sutherland–Hodgman: the part of ``poly`` with hx·x + hy·y <= c."""
    out: list[Pt] = []
    n = len(poly)
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        fp, fq = hx * p[0] + hy * p[1] - c, hx * q[0] + hy * q[1] - c
        if fp <= 0:
            out.append(p)
        if (fp < 0 < fq) or (fq < 0 < fp):
            t = fp / (fp - fq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def tunnel_polygon(rows: Sequence[Sequence[Any]], box: tuple[float, float, float, float]
                   ) -> list[Pt]:
    x0, y0, x1, y1 = box
    poly: list[Pt] = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    for hx, hy, c, *_ in rows:
        poly = clip(poly, _f(hx), _f(hy), _f(c))
        if not poly:
            break
    return poly


class Frame:
    """World coordinates (y up) to SVG pixels (y down)."""

    def __init__(self, box: tuple[float, float, float, float], width: float = 640):
        self.x0, self.y0, self.x1, self.y1 = box
        w, h = max(self.x1 - self.x0, 1e-9), max(self.y1 - self.y0, 1e-9)
        self.s = width / w
        self.pad = 24
        self.w, self.h = width + 2 * self.pad, h * self.s + 2 * self.pad

    def p(self, x: float, y: float) -> str:
        return f"{self.X(x):.1f},{self.Y(y):.1f}"

    def X(self, x: float) -> float:
        return self.pad + (x - self.x0) * self.s

    def Y(self, y: float) -> float:
        return self.pad + (self.y1 - y) * self.s

    def pts(self, poly: Iterable[Sequence[Any]]) -> str:
        return " ".join(self.p(_f(v[0]), _f(v[1])) for v in poly)


def _bbox(spec, plan) -> tuple[float, float, float, float]:
    if spec.workspace is not None:
        vs = [(float(x), float(y)) for x, y in spec.workspace.polygon.vertices]
    else:
        vs = [(float(x), float(y)) for x, y in plan.waypoints] or [(0.0, 0.0), (1.0, 1.0)]
        for a in (*spec.obstacles, *spec.regions):
            vs += [(float(x), float(y)) for x, y in a.polygon.vertices]
    xs, ys = [v[0] for v in vs], [v[1] for v in vs]
    return min(xs), min(ys), max(xs), max(ys)


def plan_svg(spec, plan, robot, title: str, anchor: str) -> str:
    """One plan as an ``<svg>`` element (``robot``: the spec's robot, for its radius)."""
    box = _bbox(spec, plan)
    fr = Frame(box)
    r = float(robot.radius) if robot is not None and robot.radius is not None else 0.0
    rs = r * fr.s
    out = [f'<svg class="plan" id="{escape(anchor)}" role="img" viewBox="0 0 {fr.w:.0f} '
           f'{fr.h:.0f}" width="{fr.w:.0f}" height="{fr.h:.0f}" '
           f'xmlns="http://www.w3.org/2000/svg"><title>{escape(title)}</title>']
    if spec.workspace is not None:
        ws = fr.pts(spec.workspace.polygon.vertices)
        cid = f"{anchor}-ws"
        out.append(f'<clipPath id="{escape(cid)}"><polygon points="{ws}"/></clipPath>')
        out.append(f'<polygon class="workspace" points="{ws}"/>')
        if rs > 0:
            out.append(f'<polygon class="margin" points="{ws}" clip-path="url(#{escape(cid)})" '
                       f'stroke-width="{2 * rs:.1f}"/>')
    for i, t in enumerate(plan.tunnels):
        poly = tunnel_polygon(t, box)
        out.append(f'<polygon class="tunnel" data-step="{i + 1}" points="{fr.pts(poly)}">'
                   f'<title>tunnel of step {i + 1}</title></polygon>')
    for a in spec.regions:
        out.append(f'<polygon class="region" points="{fr.pts(a.polygon.vertices)}"/>')
    clip_ws = f' clip-path="url(#{escape(anchor)}-ws)"' if spec.workspace is not None else ""
    for a in spec.obstacles:
        pts = fr.pts(a.polygon.vertices)
        if rs > 0:
            out.append(f'<polygon class="cobstacle" points="{pts}" stroke-width="{2 * rs:.1f}"'
                       f'{clip_ws}/>')
        out.append(f'<polygon class="obstacle" points="{pts}"/>')
    for kind, a in [("region", a) for a in spec.regions] + [("obstacle", a)
                                                             for a in spec.obstacles]:
        cx, cy = a.polygon.centroid
        out.append(f'<text class="label {kind}-label" x="{fr.X(float(cx)):.1f}" '
                   f'y="{fr.Y(float(cy)):.1f}">{escape(a.name or "")}</text>')
    w = [(float(x), float(y)) for x, y in plan.waypoints]
    for i in range(len(w) - 1):
        (ax, ay), (bx, by) = w[i], w[i + 1]
        act = plan.actions[i] if i < len(plan.actions) else ""
        out.append(f'<path class="segment" data-step="{i + 1}" d="M{fr.p(ax, ay)} '
                   f'L{fr.p(bx, by)}"><title>step {i + 1}: {escape(act)}</title></path>')
    if w and rs > 0:
        out.append(f'<circle class="robot" cx="{fr.X(w[0][0]):.1f}" cy="{fr.Y(w[0][1]):.1f}" '
                   f'r="{rs:.1f}"><title>the robot (radius {r:g}) at its start</title></circle>')
    seen: dict[tuple[int, int], int] = {}
    for i, (x, y) in enumerate(w):
        key = (round(fr.X(x)), round(fr.Y(y)))
        k = seen.get(key, 0)          # repeated waypoints: stack their numbers
        seen[key] = k + 1
        act = plan.actions[i - 1] if 0 < i <= len(plan.actions) else "start"
        out.append(f'<circle class="waypoint" cx="{fr.X(x):.1f}" cy="{fr.Y(y):.1f}" r="3.5">'
                   f'<title>waypoint {i}: ({x:g}, {y:g}) — {escape(act)}</title></circle>')
        label = str(i) if act in ("move", "start") else f"{i} {act}"
        out.append(f'<text class="step" x="{fr.X(x) + 6:.1f}" y="{fr.Y(y) - 6 + 12 * k:.1f}">'
                   f'{escape(label)}</text>')
    out.append("</svg>")
    return "".join(out)


def _key(shape: str, text: str) -> str:
    return (f'<span class="k"><svg width="24" height="14" viewBox="0 0 24 14" aria-hidden="true">'
            f'{shape}</svg> {text}</span>')


LEGEND = ('<p class="legend">Drawn: '
          + _key('<rect x="1" y="1" width="22" height="12" fill="#fff" stroke="#000" '
                 'stroke-width="2"/>', "workspace")
          + _key('<rect x="1" y="1" width="22" height="12" fill="none" stroke="#bbb" '
                 'stroke-width="5"/>', "C-space margin (the robot's radius: its centre "
                                       "stays out)")
          + _key('<rect x="1" y="1" width="22" height="12" fill="#555" stroke="#000"/>',
                 "obstacle (labelled)")
          + _key('<rect x="1" y="1" width="22" height="12" fill="none" stroke="#000" '
                 'stroke-width="1.5" stroke-dasharray="6 3"/>', "region (labelled)")
          + _key('<rect x="1" y="1" width="22" height="12" fill="#4a7fd6" fill-opacity=".15" '
                 'stroke="#2a5fb6" stroke-dasharray="1 3"/>', "tunnel of a step")
          + _key('<line x1="1" y1="7" x2="23" y2="7" stroke="#000" stroke-width="2.2"/>',
                 "segment of a step")
          + _key('<circle cx="12" cy="7" r="4" fill="#fff" stroke="#000" stroke-width="1.5"/>',
                 "waypoint n, with the action of step n")
          + _key('<circle cx="12" cy="7" r="5.5" fill="none" stroke="#000" '
                 'stroke-dasharray="2 2"/>', "the robot's disc at its start")
          + "</p>")

__all__ = ["plan_svg", "tunnel_polygon", "clip", "LEGEND"]
