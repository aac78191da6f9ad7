"""A strategy's outcome graph laid out in layers, in Python, drawn as SVG.

No layout binary (Graphviz is not a pip package): nodes are layered by their
breadth-first distance from the initial nodes, ordered within a layer by the
mean position of their predecessors (two sweeps), and edges are drawn as
straight lines forward and as arcs backward.  Environment nodes are circles,
system nodes squares (told apart without colour); a highlighted lasso is drawn
thick and dashed.  Graphs above :data:`MAX_DRAWN` nodes are not drawn: the page
gives a summary and a searchable table instead.
"""
from __future__ import annotations

from collections import deque
from html import escape
from typing import Any

MAX_DRAWN = 200


def layers(nodes: list[int], edges: list[tuple[int, int, str]], initial: list[int]
           ) -> list[list[int]]:
    succ: dict[int, list[int]] = {n: [] for n in nodes}
    for a, b, _ in edges:
        if a in succ and b in succ:
            succ[a].append(b)
    depth: dict[int, int] = {}
    queue: deque[int] = deque()
    for n in initial:
        if n in succ and n not in depth:
            depth[n] = 0
            queue.append(n)
    while True:
        while queue:
            n = queue.popleft()
            for m in succ[n]:
                if m not in depth:
                    depth[m] = depth[n] + 1
                    queue.append(m)
        rest = [n for n in nodes if n not in depth]    # unreachable nodes: their own roots
        if not rest:
            break
        depth[rest[0]] = (max(depth.values()) + 1) if depth else 0
        queue.append(rest[0])
    out: list[list[int]] = [[] for _ in range(max(depth.values(), default=-1) + 1)]
    for n in nodes:
        out[depth[n]].append(n)
    pred: dict[int, list[int]] = {n: [] for n in nodes}
    for a, b, _ in edges:
        if a in pred and b in pred:
            pred[b].append(a)
    pos = {n: i for layer in out for i, n in enumerate(layer)}
    for sweep in (pred, succ):          # barycentre ordering, down then up
        for layer in (out if sweep is pred else reversed(out)):
            def bary(n: int) -> float:
                ns = [pos[m] for m in sweep[n] if m != n]
                return sum(ns) / len(ns) if ns else pos[n]
            layer.sort(key=lambda n: (bary(n), n))
            for i, n in enumerate(layer):
                pos[n] = i
    return out


def graph_svg(doc: dict[str, Any], lasso: frozenset[tuple[int, int]] | set[tuple[int, int]]
              = frozenset(),
              label=lambda n: str(n)) -> str:
    nodes = [n["id"] for n in doc["nodes"]]
    turn = {n["id"]: n.get("turn") for n in doc["nodes"]}
    state = {n["id"]: n.get("state") for n in doc["nodes"]}
    edges = [(int(e[0]), int(e[1]), str(e[2]) if len(e) > 2 else "") for e in doc["edges"]]
    init = [int(i) for i in doc.get("initial") or []]
    lay = layers(nodes, edges, init)
    dx, dy, r = 150, 64, 13
    width = max(1, len(lay)) * dx + 60
    height = max((len(layer) for layer in lay), default=1) * dy + 60
    xy = {n: (40.0 + i * dx, 40.0 + j * dy) for i, layer in enumerate(lay)
          for j, n in enumerate(layer)}
    out = [f'<svg class="graph" role="img" viewBox="0 0 {width} {height}" width="{width}" '
           f'height="{height}" xmlns="http://www.w3.org/2000/svg">'
           '<title>the outcome graph</title><defs><marker id="arrow" viewBox="0 0 10 10" '
           'refX="10" refY="5" markerWidth="9" markerHeight="9" markerUnits="userSpaceOnUse" '
           'orient="auto-start-reverse">'
           '<path d="M0,0 L10,5 L0,10 z"/></marker></defs>']
    for a, b, lab in edges:
        if a not in xy or b not in xy:
            continue
        (x1, y1), (x2, y2) = xy[a], xy[b]
        cls = "edge lasso" if (a, b) in lasso else "edge"
        if a == b:
            d = f"M{x1 - 6},{y1 - r} C{x1 - 26},{y1 - 46} {x1 + 26},{y1 - 46} {x1 + 6},{y1 - r}"
            tx, ty = x1, y1 - 40
        else:
            vx, vy = x2 - x1, y2 - y1
            L = max((vx * vx + vy * vy) ** 0.5, 1e-9)
            sx, sy = x1 + vx / L * r, y1 + vy / L * r
            ex, ey = x2 - vx / L * r, y2 - vy / L * r
            if x2 > x1:
                d = f"M{sx:.1f},{sy:.1f} L{ex:.1f},{ey:.1f}"
                tx, ty = (sx + ex) / 2, (sy + ey) / 2 - 4
            else:           # backward or within a layer: an arc below the line
                bend = 40 + 0.15 * L
                mx, my = (sx + ex) / 2 + vy / L * bend, (sy + ey) / 2 - vx / L * bend
                d = f"M{sx:.1f},{sy:.1f} Q{mx:.1f},{my:.1f} {ex:.1f},{ey:.1f}"
                tx, ty = (sx + 2 * mx + ex) / 4, (sy + 2 * my + ey) / 4
        out.append(f'<path class="{cls}" data-from="{a}" data-to="{b}" d="{d}" '
                   f'marker-end="url(#arrow)"><title>{a} → {b}: {escape(lab)}</title></path>')
        out.append(f'<text class="elabel" x="{tx:.1f}" y="{ty:.1f}">{escape(lab)}</text>')
    for n in nodes:
        x, y = xy[n]
        tip = escape(f"node {n} ({turn[n]} to move): " + ", ".join(
            f"{k}={v}" for k, v in (state[n] or {}).items()))
        ini = " initial" if n in init else ""
        if turn[n] == "sys":
            shape = (f'<rect class="node sys{ini}" x="{x - r}" y="{y - r}" width="{2 * r}" '
                     f'height="{2 * r}"/>')
        else:
            shape = f'<circle class="node env{ini}" cx="{x}" cy="{y}" r="{r}"/>'
        out.append(f'<g class="gnode" id="node-{n}"><title>{tip}</title>{shape}'
                   f'<text class="nlabel" x="{x}" y="{y + 4}">{escape(label(n))}</text></g>')
    out.append("</svg>")
    return "".join(out)


def lasso(doc: dict[str, Any]) -> tuple[list[int], list[int]]:
    """One lasso of the outcome graph from an initial node (prefix, cycle): the first
    successor at each node until a node repeats."""
    succ: dict[int, list[int]] = {}
    for e in doc["edges"]:
        succ.setdefault(int(e[0]), []).append(int(e[1]))
    init = doc.get("initial") or []
    if not init:
        return [], []
    path, seen = [int(init[0])], {int(init[0]): 0}
    while True:
        nxt = succ.get(path[-1])
        if not nxt:
            return path, []
        m = nxt[0]
        if m in seen:
            i = seen[m]
            return path[:i], path[i:]
        seen[m] = len(path)
        path.append(m)


__all__ = ["graph_svg", "layers", "lasso", "MAX_DRAWN"]
