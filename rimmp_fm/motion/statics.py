"""The static obstacles packed into arrays: one computation for all of them.

:meth:`~.shapes.Polygon.signed_distance` of one polygon is a handful of numpy
calls; a Python loop over thousands of polygons made the moving obstacles'
random paths and the clearance report quadratic in practice (2,000 polygons:
most of ``simulate``'s time).  :class:`Statics` stores every polygon's
vertices padded to a common count (the last vertex repeated: a zero-length
edge adds the distance to a vertex the polygon has anyway and never fails the
inside test, so the value is the polygon's own) and each polygon's bounding
box, and evaluates the *same* formula for all of them at once.  Polygons
whose bounding box is further than the threshold from the points are skipped:
a polygon's bounding box has centre c and half-diagonal ρ, so every point q
has |q - c| - ρ <= sd(q) <= |q - c| + ρ (for q inside, the disc of radius
depth around q lies in the polygon, within ρ of c), and a KD-tree over the
centres finds the only pairs that can decide an answer.
"""
from __future__ import annotations

from functools import cached_property
from typing import Sequence

import numpy as np

from .shapes import Polygon

_CHUNK = 1 << 20      # distance-matrix entries per block (memory bound)
_DIRECT = 4096        # up to this many (point, polygon) pairs: no KD-tree
_DIRECT_POLYGONS = 16
_K = 16               # neighbours asked of the KD-tree at once in :meth:`Statics.clear`
_BLOCK = 64           # consecutive points per block in :meth:`Statics.clearance`


class Statics:
    """Convex polygons (counter-clockwise float vertices) as padded arrays."""

    def __init__(self, polygons: Sequence[Polygon]):
        self.polygons = tuple(polygons)
        self.names = [p.name for p in self.polygons]
        n = len(self.polygons)
        m = max((len(p.vertices) for p in self.polygons), default=1)
        V = np.zeros((n, m, 2))
        for i, p in enumerate(self.polygons):
            k = len(p.vertices)
            V[i, :k] = p.vertices
            V[i, k:] = p.vertices[-1]
        self.V = V
        self.E = np.roll(V, -1, axis=1) - V                       # (n, m, 2)
        self.L2 = np.maximum((self.E ** 2).sum(axis=-1), 1e-300)  # (n, m)
        self.lo = V.min(axis=1) if n else np.zeros((0, 2))
        self.hi = V.max(axis=1) if n else np.zeros((0, 2))
        self.center = (self.lo + self.hi) / 2
        self.rho = np.sqrt((((self.hi - self.lo) / 2) ** 2).sum(axis=1))   # bbox half-diagonal

    def __len__(self) -> int:
        return len(self.polygons)

    @cached_property
    def _tree(self):
        from scipy.spatial import cKDTree
        return cKDTree(self.center)

    def clear(self, pts, r: float) -> bool:
        """Whether every point is further than r from every polygon (signed distance > r).

        Only the pairs with |q - c| <= r + ρ are evaluated (c the centre, ρ the
        half-diagonal of a polygon's bounding box): any other pair has
        sd(q) >= |q - c| - ρ > r."""
        P = np.asarray(pts, dtype=float).reshape(-1, 2)
        if not len(P) or not len(self):
            return True
        if len(P) * len(self) <= _DIRECT:      # few pairs: all of them, no tree
            poly = np.tile(np.arange(len(self)), len(P))
            return bool(np.all(self._pairs(poly, np.repeat(P, len(self), axis=0)) > r))
        rad = r + float(self.rho.max()) + 1e-9
        k = min(_K, len(self))
        _, nb = self._tree.query(P, k=k, distance_upper_bound=rad)
        nb = nb.reshape(len(P), k)
        full = nb[:, -1] < len(self)          # k found: there may be more
        pt, poly = np.nonzero(nb < len(self))
        poly = nb[pt, poly]
        if full.any():
            more = self._tree.query_ball_point(P[full], rad)
            rows = np.flatnonzero(full)
            extra_pt = np.repeat(rows, [len(c) for c in more])
            extra = np.fromiter((j for c in more for j in c), int, len(extra_pt))
            pt, poly = np.concatenate([pt, extra_pt]), np.concatenate([poly, extra])
        if not len(pt):
            return True
        gap = np.hypot(*(P[pt] - self.center[poly]).T) - self.rho[poly]
        keep = gap <= r + 1e-9
        return bool(np.all(self._pairs(poly[keep], P[pt[keep]]) > r))

    def clearance(self, pts) -> np.ndarray:
        """Per polygon (len(self),): the least signed distance to any of the points.

        Only the points that can be the closest are evaluated: the points are cut
        into blocks of consecutive points (a trajectory's samples are close to
        each other), every polygon is measured at every block's centre, and only
        the blocks that can hold a smaller value (by the 1-Lipschitz bound) are
        measured point by point.  The result is the minimum over all the points.
        """
        P = np.asarray(pts, dtype=float).reshape(-1, 2)
        n = len(self)
        out = np.full(n, np.inf)
        if not n or not len(P):
            return out
        if n <= _DIRECT_POLYGONS:               # few polygons: every pair, no tree
            for k in range(n):
                out[k] = self._pairs(np.full(len(P), k), P).min()
            return out
        # blocks of consecutive points: centre b (a point of the block), radius s;
        # signed distance is 1-Lipschitz, so every point q of a block has
        # sd(q) >= sd(b) - s, and U = min sd(b) over the centres bounds the least value
        nb = (len(P) + _BLOCK - 1) // _BLOCK
        starts = np.arange(nb) * _BLOCK
        mid = np.minimum(starts + _BLOCK // 2, len(P) - 1)
        B = P[mid]
        owner = np.repeat(np.arange(nb), _BLOCK)[:len(P)]
        s_blk = np.zeros(nb)
        np.maximum.at(s_blk, owner, np.hypot(*(P - B[owner]).T))
        sd_b = np.empty((n, nb))
        step = max(1, _CHUNK // (nb * self.V.shape[1]))
        for k in range(0, n, step):
            idx = np.arange(k, min(n, k + step))
            sd_b[idx] = self._pairs(np.repeat(idx, nb), np.tile(B, (len(idx), 1))).reshape(-1, nb)
        U = sd_b.min(axis=1)
        poly, blk = np.nonzero(sd_b - s_blk[None, :] <= U[:, None] + 1e-9)
        np.minimum.at(out, np.arange(n), U)
        # the points of the candidate blocks, pair by pair (poly is sorted)
        lens = np.minimum(starts[blk] + _BLOCK, len(P)) - starts[blk]
        pi = np.repeat(poly, lens)
        first = np.repeat(starts[blk] - np.cumsum(lens) + lens, lens)
        pj = first + np.arange(len(pi))
        step = max(1, _CHUNK // self.V.shape[1])
        for k in range(0, len(pi), step):
            i, j = pi[k:k + step], pj[k:k + step]
            sd = self._pairs(i, P[j])
            cut = np.flatnonzero(np.r_[True, i[1:] != i[:-1]])
            np.minimum.at(out, i[cut], np.minimum.reduceat(sd, cut))
        return out

    def _pairs(self, idx: np.ndarray, pts: np.ndarray) -> np.ndarray:
        """Signed distance of point k to polygon idx[k], pairwise (k,)."""
        V, E, L2 = self.V[idx], self.E[idx], self.L2[idx]         # (k, m, 2)
        d = pts[:, None, :] - V
        t = np.clip((d * E).sum(axis=-1) / L2, 0.0, 1.0)
        closest = V + t[..., None] * E
        dist = np.sqrt(((pts[:, None, :] - closest) ** 2).sum(axis=-1)).min(axis=-1)
        cross = E[..., 0] * d[..., 1] - E[..., 1] * d[..., 0]
        inside = np.all(cross >= 0, axis=-1)
        return np.where(inside, -dist, dist)
