"""Exact numbers and points: coercion, orientation, printing (DESIGN.md "Numbers")."""
from __future__ import annotations

from decimal import Decimal
from fractions import Fraction
from numbers import Rational
from typing import Sequence, Union

from .._exact import decimal_str

Point = tuple[Fraction, Fraction]
Number = Union[int, Fraction, str, Decimal]


def to_fraction(x: object) -> Fraction:
    """``x`` as an exact Fraction; ints, Fractions, Decimals and strings like '19.5'.

    Floats are refused: ``0.1`` is not 1/10, and every number in a spec is
    exact (DESIGN.md "Numbers"), so a float here is a caller's bug.
    """
    if type(x) is Fraction:  # the common case, kept fast
        return x
    if isinstance(x, bool) or isinstance(x, float):
        raise TypeError(f"expected an exact number (int, Fraction, Decimal or str), got {x!r}")
    if isinstance(x, (Rational, Decimal, str)):
        return Fraction(x)
    raise TypeError(f"expected an exact number, got {x!r}")


def to_point(p: Sequence[object]) -> Point:
    """``p`` as a pair of Fractions: ValueError if it is not a pair, TypeError
    for a coordinate that is not exact."""
    if type(p) is tuple and len(p) == 2 and type(p[0]) is Fraction and type(p[1]) is Fraction:
        return p  # type: ignore[return-value]  # already exact: the common case, kept fast
    if isinstance(p, (str, bytes)) or len(p) != 2:
        raise ValueError(f"a point has two coordinates, got {p!r}")
    return (to_fraction(p[0]), to_fraction(p[1]))


def sub(a: Point, b: Point) -> Point:
    return (a[0] - b[0], a[1] - b[1])


def cross(u: Point, v: Point) -> Fraction:
    """The z-component of u × v (> 0: v is counter-clockwise of u)."""
    return u[0] * v[1] - u[1] * v[0]


def orient(a: Point, b: Point, c: Point) -> Fraction:
    """Twice the signed area of triangle abc (> 0: a left turn a→b→c)."""
    return cross(sub(b, a), sub(c, a))


def sign(x: Fraction) -> int:
    return (x > 0) - (x < 0)


def fmt_num(x: Fraction) -> str:
    """``x`` as written in a spec: '3', '19.5', or '1/3' when no finite decimal exists."""
    x = Fraction(x)
    s = decimal_str(x)
    return f"{x.numerator}/{x.denominator}" if s is None else s


def fmt_point(p: Point) -> str:
    return f"({fmt_num(p[0])}, {fmt_num(p[1])})"
