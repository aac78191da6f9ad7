"""Closed or open half-planes h·p <= c (h·p < c), exact."""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import gcd, lcm
from typing import Sequence

from ._num import Point, fmt_num, to_fraction, to_point
from .errors import GeometryError


@dataclass(frozen=True)
class HalfPlane:
    """The set {p : h·p <= c}, or {p : h·p < c} when ``strict``.

    Coefficients are coerced to Fractions.  ``h = (0, 0)`` is allowed: it is
    the whole plane or the empty set, depending on c and ``strict``.
    """

    h: tuple[Fraction, Fraction]
    c: Fraction
    strict: bool = False

    def __post_init__(self) -> None:
        try:
            h = to_point(self.h)
        except ValueError as e:
            raise GeometryError(f"half-plane: bad normal {self.h!r}: {e}") from None
        # Frozen dataclass: coercion has to go through object.__setattr__.
        object.__setattr__(self, "h", h)
        object.__setattr__(self, "c", to_fraction(self.c))
        object.__setattr__(self, "strict", bool(self.strict))

    def value(self, p: Sequence[object]) -> Fraction:
        """h·p - c (<= 0 on the closed half-plane)."""
        x, y = to_point(p)
        return self.h[0] * x + self.h[1] * y - self.c

    def contains(self, p: Sequence[object], strict: bool | None = None) -> bool:
        """Whether p is in the half-plane; ``strict`` overrides ``self.strict``."""
        v = self.value(p)
        return v < 0 if (self.strict if strict is None else strict) else v <= 0

    def negate(self) -> "HalfPlane":
        """The complement: not(h·p <= c) is -h·p < -c; not(h·p < c) is -h·p <= -c."""
        return HalfPlane((-self.h[0], -self.h[1]), -self.c, not self.strict)

    def normalized(self) -> "HalfPlane":
        """The same set with (h, c) scaled by a positive factor to coprime integers."""
        coeffs = (self.h[0], self.h[1], self.c)
        if all(x == 0 for x in coeffs):
            return self
        den = lcm(*(x.denominator for x in coeffs))
        ints = [int(x * den) for x in coeffs]
        g = gcd(*ints)
        a, b, c = (v // g for v in ints)
        return HalfPlane((Fraction(a), Fraction(b)), Fraction(c), self.strict)

    def on_boundary(self, p: Sequence[object]) -> bool:
        """Whether p is on the line h·p = c."""
        return self.value(p) == 0

    def __str__(self) -> str:
        lhs = ""
        for coef, var in zip(self.h, "xy"):
            if coef == 0:
                continue
            mag = "" if abs(coef) == 1 else f"{fmt_num(abs(coef))}*"
            if lhs:
                lhs += f" {'-' if coef < 0 else '+'} {mag}{var}"
            else:
                lhs = f"{'-' if coef < 0 else ''}{mag}{var}"
        return f"{lhs or '0'} {'<' if self.strict else '<='} {fmt_num(self.c)}"


def line_intersection(a: HalfPlane, b: HalfPlane) -> Point | None:
    """The point where the boundary lines of a and b meet (None if parallel)."""
    (a1, a2), (b1, b2) = a.h, b.h
    det = a1 * b2 - a2 * b1
    if det == 0:
        return None
    # Cramer's rule on a1 x + a2 y = ca, b1 x + b2 y = cb.
    return ((a.c * b2 - a2 * b.c) / det, (a1 * b.c - a.c * b1) / det)
