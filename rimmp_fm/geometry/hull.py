"""Exact convex hulls of finite point sets (Andrew's monotone chain)."""
from __future__ import annotations

from typing import Iterable, Sequence

from ._num import Point, orient, to_point


def convex_hull(points: Iterable[Sequence[object]]) -> tuple[Point, ...]:
    """The hull's extreme points, counter-clockwise from the lexicographically
    smallest (x, y); collinear and repeated points are dropped.

    A single point gives one vertex, a collinear set its two end points and
    no points ``()``.
    """
    pts = sorted({to_point(p) for p in points})
    if len(pts) <= 2:
        return tuple(pts)

    def chain(seq: list[Point]) -> list[Point]:
        out: list[Point] = []
        for p in seq:
            # Pop on a right turn or straight ahead: keeps only strict left turns.
            while len(out) >= 2 and orient(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = chain(pts), chain(pts[::-1])
    return tuple(lower[:-1] + upper[:-1])
