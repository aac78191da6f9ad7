"""Float geometry for the simulation (DESIGN.md "Numbers": floats appear only
in simulation and plots).

Tunnels and polygons come from the exact geometry (:mod:`rimmp_fm.geometry`)
or from plan JSON records and are converted here once.  Half-planes are
normalised (‖h‖ = 1), so a half-plane value is a signed distance to its line.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Iterable, Sequence

import numpy as np


@dataclass(frozen=True)
class Tunnel:
    """A convex polytope {p : A p <= b} with unit-norm rows (a tunnel P^[k]).

    Strict half-planes of the exact tunnel are kept as closed ones: a sample
    on the boundary is "inside within tolerance 0" — the checks that matter
    use a tolerance anyway.
    """

    A: np.ndarray   # (n, 2)
    b: np.ndarray   # (n,)

    @classmethod
    def from_rows(cls, rows: Iterable[Sequence[object]]) -> "Tunnel":
        """From (h0, h1, c[, op]) rows: HalfPlanes' numbers or the plan JSON strings."""
        A, b = [], []
        for row in rows:
            h0, h1, c = (float(Fraction(str(x))) for x in row[:3])
            n = float(np.hypot(h0, h1))
            if n == 0.0:      # 0·p <= c: the whole plane (or empty: not in a plan)
                continue
            A.append((h0 / n, h1 / n))
            b.append(c / n)
        return cls(np.array(A, dtype=float).reshape(-1, 2), np.array(b, dtype=float))

    def values(self, pts) -> np.ndarray:
        """Signed distances (..., n) of points (..., 2) to each line (<= 0 inside)."""
        p = np.asarray(pts, dtype=float)
        return p @ self.A.T - self.b

    def violation(self, pts) -> np.ndarray:
        """How far (>= 0) each point (..., 2) is outside the polytope."""
        v = self.values(pts)
        if v.shape[-1] == 0:
            return np.zeros(v.shape[:-1])
        return np.maximum(v.max(axis=-1), 0.0)

    def contains(self, pts, tol: float = 0.0) -> np.ndarray:
        return self.violation(pts) <= tol

    def vertices(self) -> np.ndarray:
        """Vertices of the (bounded) polytope, counter-clockwise (for plots)."""
        n = len(self.b)
        pts = []
        for i in range(n):
            for j in range(i + 1, n):
                M = np.array([self.A[i], self.A[j]])
                if abs(np.linalg.det(M)) < 1e-12:
                    continue
                p = np.linalg.solve(M, np.array([self.b[i], self.b[j]]))
                if np.all(self.values(p) <= 1e-9):
                    pts.append(p)
        if not pts:
            return np.zeros((0, 2))
        P = np.unique(np.round(np.array(pts), 12), axis=0)
        c = P.mean(axis=0)
        order = np.argsort(np.arctan2(P[:, 1] - c[1], P[:, 0] - c[0]))
        return P[order]

    def to_json(self) -> list[list[float]]:
        return [[float(a0), float(a1), float(c)] for (a0, a1), c in zip(self.A, self.b)]


@dataclass(frozen=True)
class Polygon:
    """A convex polygon with float vertices (counter-clockwise)."""

    name: str | None
    vertices: np.ndarray   # (m, 2)

    @classmethod
    def of(cls, name, vertices) -> "Polygon":
        return cls(name, np.array([(float(x), float(y)) for x, y in vertices], dtype=float))

    def signed_distance(self, pts) -> np.ndarray:
        """Euclidean distance of points (..., 2) to the polygon; negative inside
        (minus the depth to the nearest edge line)."""
        p = np.asarray(pts, dtype=float)
        V = self.vertices
        W = np.roll(V, -1, axis=0)
        E = W - V                                        # (m, 2)
        L2 = np.maximum((E ** 2).sum(axis=1), 1e-300)
        d = p[..., None, :] - V                          # (..., m, 2)
        t = np.clip((d * E).sum(axis=-1) / L2, 0.0, 1.0)
        closest = V + t[..., None] * E
        dist = np.sqrt(((p[..., None, :] - closest) ** 2).sum(axis=-1)).min(axis=-1)
        # inside iff on the left of every edge (counter-clockwise)
        cross = E[:, 0] * d[..., 1] - E[:, 1] * d[..., 0]
        inside = np.all(cross >= 0, axis=-1)
        return np.where(inside, -dist, dist)


def linf_to_disc(p, centers, radii) -> np.ndarray:
    """min over the points q of each disc of ‖p - q‖∞ (0 if p is in the disc).

    DESIGN.md "Braking invariant": d∞ is the minimum over the obstacle's
    points, not the ∞-norm to the Euclidean-closest point.  It is the least s
    for which the square [p - s, p + s]² meets the disc.  With u = |p - c|
    sorted so that ux >= uy: if ux - r >= uy the square first touches the
    disc with its side (s = ux - r); otherwise with its corner, where
    (ux - s)² + (uy - s)² = r², s = ((ux + uy) - sqrt(2r² - (ux - uy)²)) / 2.
    Broadcasts p (..., 2) against discs (m, 2), (m,) to (..., m).
    """
    p = np.asarray(p, dtype=float)
    c = np.asarray(centers, dtype=float).reshape(-1, 2)
    r = np.asarray(radii, dtype=float).reshape(-1)
    return _linf(np.abs(p[..., None, :] - c), r)


def linf_pairs(p, centers, radii) -> np.ndarray:
    """d∞ of points p (n, 2) to discs (n, 2), (n,), pairwise: (n,)."""
    p = np.asarray(p, dtype=float)
    return _linf(np.abs(p - np.asarray(centers, dtype=float)), np.asarray(radii, dtype=float))


def _linf(u, r):
    hi, lo = u.max(axis=-1), u.min(axis=-1)
    side = hi - r
    corner = 0.5 * ((hi + lo) - np.sqrt(np.maximum(2 * r * r - (hi - lo) ** 2, 0.0)))
    return np.maximum(np.where(side >= lo, side, corner), 0.0)


def euclid_to_discs(p, centers, radii) -> np.ndarray:
    """Euclidean distance of points (..., 2) to the discs (m,): (..., m), 0 inside."""
    p = np.asarray(p, dtype=float)
    c = np.asarray(centers, dtype=float).reshape(-1, 2)
    d = np.sqrt(((p[..., None, :] - c) ** 2).sum(axis=-1))
    return np.maximum(d - np.asarray(radii, dtype=float).reshape(-1), 0.0)
