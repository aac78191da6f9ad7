"""Exact feasibility of small systems of strict and non-strict linear
inequalities in two variables, by Fourier–Motzkin elimination.

A row ``(a, b, c, strict)`` means a·x + b·y <= c (< c if strict).  Eliminating
x combines every upper bound on x with every lower bound by positive
multipliers; the result is strict iff one of the two is.  This projection is
exact over the rationals with strictness (Fourier 1827; Motzkin 1936), so the
1-D system left over decides feasibility, and back-substitution gives an
exact witness.
"""
from __future__ import annotations

from fractions import Fraction
from typing import Iterable

Row = tuple[Fraction, Fraction, Fraction, bool]


def solve_1d(rows: Iterable[tuple[Fraction, Fraction, bool]]) -> Fraction | None:
    """A t with a·t <= c (< c) for every ``(a, c, strict)``, or None if none exists.

    Picks the midpoint of a bounded interval, else a bound (or a bound ± 1).
    """
    lo: tuple[Fraction, bool] | None = None  # (bound, strict)
    hi: tuple[Fraction, bool] | None = None
    for a, c, strict in rows:
        if a == 0:
            if c < 0 or (strict and c == 0):
                return None
            continue
        bound = c / a
        if a > 0:  # t <= bound
            if hi is None or bound < hi[0] or (bound == hi[0] and strict):
                hi = (bound, strict)
        elif lo is None or bound > lo[0] or (bound == lo[0] and strict):
            lo = (bound, strict)
    if lo is None and hi is None:
        return Fraction(0)
    if lo is None:
        assert hi is not None
        return hi[0] - 1 if hi[1] else hi[0]
    if hi is None:
        return lo[0] + 1 if lo[1] else lo[0]
    if lo[0] < hi[0]:
        return (lo[0] + hi[0]) / 2
    if lo[0] == hi[0] and not lo[1] and not hi[1]:
        return lo[0]
    return None


def eliminate_x(rows: list[Row]) -> list[Row]:
    """The rows (with a = 0) of the projection of the system onto y."""
    upper = [r for r in rows if r[0] > 0]
    lower = [r for r in rows if r[0] < 0]
    out = [r for r in rows if r[0] == 0]
    for a1, b1, c1, s1 in upper:
        for a2, b2, c2, s2 in lower:
            lam, mu = -a2, a1  # lam*row1 + mu*row2 cancels x
            out.append((Fraction(0), lam * b1 + mu * b2, lam * c1 + mu * c2, s1 or s2))
    return out


def witness(rows: list[Row]) -> tuple[Fraction, Fraction] | None:
    """An exact point satisfying every row, or None if the system is infeasible."""
    y = solve_1d((b, c, s) for _, b, c, s in eliminate_x(rows))
    if y is None:
        return None
    x = solve_1d((a, c - b * y, s) for a, b, c, s in rows)
    if x is None:  # unreachable if the projection is exact; kept as a guard
        raise AssertionError("Fourier-Motzkin back-substitution failed")
    return (x, y)
