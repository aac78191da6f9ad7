"""Sound rational upper bounds of Euclidean norms (seed Eq. (2), DESIGN.md "Safety").

Growing a facet h·p <= c by a radius r needs r·‖h‖, which is irrational in
general; the C-obstacle stays sound (and exact) if we use a rational n >= ‖h‖.
"""
from __future__ import annotations

from fractions import Fraction
from math import isqrt
from typing import Sequence

from ._num import to_fraction

# n / ‖h‖ - 1 < 10**-_DIGITS whenever ‖h‖ is irrational.
_DIGITS = 12


def norm_upper(h: Sequence[object]) -> Fraction:
    """A rational n >= ‖h‖₂: exact when ‖h‖² is the square of a rational,
    otherwise a decimal within a relative 1e-12 above it.

    Provable: n = m / 10**k with m the integer ceiling of sqrt(‖h‖²·10**2k),
    checked with integer arithmetic (m²·b >= a·10**2k for ‖h‖² = a/b).
    """
    q = sum((to_fraction(x) ** 2 for x in h), Fraction(0))
    a, b = q.numerator, q.denominator
    ra, rb = isqrt(a), isqrt(b)
    if ra * ra == a and rb * rb == b:
        return Fraction(ra, rb)
    # Pick the number of decimals so that m has at least _DIGITS + 1 digits;
    # the estimate from the digit counts is refined by the loop.
    k = max(0, _DIGITS + 1 - (len(str(a)) - len(str(b))) // 2)
    while True:
        big = a * 10 ** (2 * k)
        m = isqrt(big // b)  # floor(sqrt(floor(big/b))) <= sqrt(big/b) < m + 2
        while m * m * b < big:
            m += 1
        if m >= 10 ** _DIGITS:
            return Fraction(m, 10 ** k)
        k += 1
