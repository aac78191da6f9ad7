"""Exact rationals as the spec language writes them (a leaf: imports nothing of rimmp-fm).

Shared by ``logic`` (the formula printer) and ``geometry`` (messages, ``str``
of polygons and half-planes), which sit on different floors and must not
import each other for it.
"""
from __future__ import annotations

from fractions import Fraction


def decimal_str(v: Fraction) -> str | None:
    """``v`` as a finite decimal ('3', '-0.25', '19.5'), or None when there is none (1/3)."""
    v = Fraction(v)
    if v.denominator == 1:
        return str(v.numerator)
    d = v.denominator
    # a finite decimal iff the denominator has no prime factors but 2 and 5
    while d % 2 == 0:
        d //= 2
    while d % 5 == 0:
        d //= 5
    if d != 1:
        return None
    sign = "-" if v < 0 else ""
    a = abs(v)
    digits = 0
    while (a * 10 ** digits).denominator != 1:
        digits += 1
    whole = int(a * 10 ** digits)
    s = str(whole).rjust(digits + 1, "0")
    return f"{sign}{s[:-digits]}.{s[-digits:]}"


__all__ = ["decimal_str"]
