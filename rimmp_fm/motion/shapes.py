"""Float geometry for the simulation (DESIGN.md "Numbers": floats appear only
in simulation and plots).

Tunnels and polygons come from the exact geometry (:mod:`rimmp_fm.geometry`)
or from plan JSON records and are converted here once.  Half-planes are
normalised (‖h‖ = 1), so a half-plane value is a signed distance to its line.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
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
        R = np.array([[_float(x) for x in row[:3]] for row in rows], dtype=float).reshape(-1, 3)
        n = np.hypot(R[:, 0], R[:, 1])
        keep = n != 0.0       # 0·p <= c: the whole plane (or empty: not in a plan)
        R, n = R[keep], n[keep]
        return cls(R[:, :2] / n[:, None], R[:, 2] / n)

    def values(self, pts) -> np.ndarray:
        """Signed distances (..., n) of points (..., 2) to each line (<= 0 inside)."""
        p = np.asarray(pts, dtype=float)
        return p @ self.A.T - self.b

    def violation(self, pts) -> np.ndarray:
        """How far (>= 0) each point (..., 2) is outside the polytope.

        Points inside by the :meth:`core` rows are inside (the core bounds the
        polytope): only the others are measured against every row."""
        p = np.asarray(pts, dtype=float)
        core = self.core(_CORE_SLACK) if p.size > 2 * 64 else None
        if core is None:
            v = self.values(p)
            if v.shape[-1] == 0:
                return np.zeros(v.shape[:-1])
            return np.maximum(v.max(axis=-1), 0.0)
        flat = p.reshape(-1, 2)
        out = np.zeros(len(flat))
        vc = flat @ self.A[core].T - self.b[core]
        out_idx = np.flatnonzero(vc.max(axis=-1, initial=-np.inf) > 0)
        if len(out_idx):
            out[out_idx] = np.maximum(self.values(flat[out_idx]).max(axis=-1), 0.0)
        return out.reshape(p.shape[:-1])

    def contains(self, pts, tol: float = 0.0) -> np.ndarray:
        return self.violation(pts) <= tol

    def vertices(self) -> np.ndarray:
        """Vertices of the (bounded) polytope, counter-clockwise (empty if it is
        empty; for an unbounded one, only its finite vertices)."""
        return self._vertices

    @cached_property
    def _clipped(self) -> np.ndarray:
        return clip(self.A, self.b)

    @cached_property
    def _vertices(self) -> np.ndarray:
        P = self._clipped
        return P[np.all(np.abs(P) < _FAR / 2, axis=1)] if len(P) else P

    @property
    def bounded(self) -> bool:
        """Bounded with an interior (the polygon has at least three vertices)."""
        P = self._clipped
        return len(P) >= 3 and bool(np.all(np.abs(P) < _FAR / 2))

    def core(self, slack: float) -> np.ndarray | None:
        """The rows whose line comes within ``slack`` of the polytope (values >= -slack
        at some vertex), or None if the polytope is unbounded or empty.

        Every row that bounds the polytope is among them, so the polytope is the
        intersection of the core rows alone; a row left out is below -slack on
        the whole polytope.  That is checked, not assumed (the controller and the
        report's verdict both rest on it): the core rows are clipped on their own,
        and unless every row left out is <= 0 at each of that polygon's vertices
        (so on all of it), there is no core (None: use every row).
        (Precomputed once per tunnel: with thousands of C-obstacles only a few of
        their sides touch a tunnel.)
        """
        key = float(slack)
        got = self._cores.get(key)
        if got is None and key not in self._cores:
            if self.bounded:
                vals = self.values(self._vertices)                  # (vertices, rows)
                got = np.flatnonzero(vals.max(axis=0) >= -key)
                if not self._core_is_the_polytope(got):
                    got = None
            self._cores[key] = got
        return got

    def _core_is_the_polytope(self, core: np.ndarray) -> bool:
        P = clip(self.A[core], self.b[core])
        if len(P) < 3 or not np.all(np.abs(P) < _FAR / 2):
            return False
        rest = np.setdiff1d(np.arange(len(self.b)), core)
        return not len(rest) or bool((P @ self.A[rest].T - self.b[rest]).max() <= 0.0)

    @cached_property
    def _cores(self) -> dict:
        return {}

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


def _float(x) -> float:
    """The nearest float to an exact number or its string ("-87/4", "21.75", "3")."""
    if isinstance(x, str) and "/" not in x:
        return float(x)       # a decimal string: correctly rounded, like float(Fraction(x))
    return float(Fraction(str(x)))


_CORE_SLACK = 1e-6   # rows further than this below the whole polytope cannot bind
_FAR = 1e7     # the box that :func:`clip` starts from (beyond any workspace here)


def clip(A, b, start=None) -> np.ndarray:
    """The polygon {p : A p <= b} (rows (n, 2), (n,)) clipped from ``start`` (a convex
    polygon, counter-clockwise; default the square of half-side 10⁷) one half-plane
    at a time (Sutherland-Hodgman): its vertices counter-clockwise, (0, 2) if empty.
    Linear in the rows; points closer than 10⁻⁹ are merged."""
    A, b = np.asarray(A, dtype=float).reshape(-1, 2), np.asarray(b, dtype=float).reshape(-1)
    P = (np.array([[-_FAR, -_FAR], [_FAR, -_FAR], [_FAR, _FAR], [-_FAR, _FAR]])
         if start is None else np.asarray(start, dtype=float).reshape(-1, 2))
    for h, c in zip(A, b):
        if len(P) == 0:
            break
        v = P @ h - c
        if np.all(v <= 0):
            continue
        if np.all(v > 0):
            return np.zeros((0, 2))
        Q = np.roll(P, -1, axis=0)
        w = np.roll(v, -1)
        out = []
        for p, q, vp, vq in zip(P, Q, v, w):
            if vp <= 0:
                out.append(p)
            if (vp <= 0) != (vq <= 0):
                out.append(p + (vp / (vp - vq)) * (q - p))
        P = np.array(out).reshape(-1, 2)
        if len(P):
            keep = np.ones(len(P), bool)
            keep[1:] = np.hypot(*(P[1:] - P[:-1]).T) > 1e-9
            if len(P) > 1 and np.hypot(*(P[-1] - P[0])) <= 1e-9:
                keep[-1] = False
            P = P[keep]
    return P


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
