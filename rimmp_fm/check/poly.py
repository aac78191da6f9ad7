"""Exact multivariate polynomials over the rationals (the trusted core's arithmetic).

Own module, not sympy: the polynomial-certificate checker (:mod:`.polycert`)
is part of the trusted core a reviewer reads, so its arithmetic must be
small, dependency-free and exact.  Everything here is ``fractions.Fraction``
and dicts: a polynomial is a map from monomials to non-zero coefficients; a
monomial is a sorted tuple of ``(variable, exponent)`` pairs with exponent
>= 1 (``()`` is the constant monomial).  Equality of two polynomials is
equality of their expanded forms, which is what a certificate identity needs.

JSON form (:meth:`Poly.to_json`, :func:`poly_from_json`): a list of terms
``["p/q", {"x": 2, "y": 1}]``; numbers are integer or ``p/q`` strings, never
floats.  :func:`poly_from_json` returns a :class:`~rimmp_fm.status.CheckFailure`
instead of raising on malformed data.
"""
from __future__ import annotations

import re
from fractions import Fraction
from typing import Mapping

from ..status import CheckFailure

Monomial = tuple[tuple[str, int], ...]
Scalar = int | Fraction     # what arithmetic with a Poly lifts to a constant polynomial
# a polynomial's JSON form: [["p/q", {"x": 2, "y": 1}], ...]
PolyJson = list[list[str | dict[str, int]]]
MAX_DIGITS = 1000         # cap on the digits of one number in a certificate file (reader's)
MAX_EXPONENT = 64
_NUM = re.compile(r"-?[0-9]+(/[0-9]+)?")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _mono_mul(m: Monomial, n: Monomial) -> Monomial:
    if not m:
        return n
    if not n:
        return m
    out = dict(m)
    for x, e in n:
        out[x] = out.get(x, 0) + e
    return tuple(sorted(out.items()))


class Poly:
    """An immutable polynomial with rational coefficients."""

    __slots__ = ("terms",)

    def __init__(self, terms: Mapping[Monomial, Fraction] | None = None):
        self.terms: dict[Monomial, Fraction] = {m: Fraction(c) for m, c in (terms or {}).items()
                                                if c != 0}

    @staticmethod
    def const(c: Scalar) -> "Poly":
        return Poly({(): Fraction(c)})

    @staticmethod
    def var(name: str) -> "Poly":
        return Poly({((name, 1),): Fraction(1)})

    # arithmetic
    def __add__(self, o: Poly | Scalar) -> "Poly":
        o = lift(o)
        out = dict(self.terms)
        for m, c in o.terms.items():
            out[m] = out.get(m, 0) + c
        return Poly(out)

    __radd__ = __add__

    def __neg__(self) -> "Poly":
        return Poly({m: -c for m, c in self.terms.items()})

    def __sub__(self, o: Poly | Scalar) -> "Poly":
        return self + (-lift(o))

    def __rsub__(self, o: Poly | Scalar) -> "Poly":
        return lift(o) - self

    def __mul__(self, o: Poly | Scalar) -> "Poly":
        o = lift(o)
        out: dict[Monomial, Fraction] = {}
        for m, c in self.terms.items():
            for n, d in o.terms.items():
                k = _mono_mul(m, n)
                out[k] = out.get(k, 0) + c * d
        return Poly(out)

    __rmul__ = __mul__

    def __pow__(self, k: int) -> "Poly":
        out = Poly.const(1)
        for _ in range(k):
            out = out * self
        return out

    def __eq__(self, o: object) -> bool:
        return isinstance(o, (Poly, int, Fraction)) and self.terms == lift(o).terms

    def __hash__(self) -> int:
        return hash(frozenset(self.terms.items()))

    # queries
    def is_zero(self) -> bool:
        return not self.terms

    def constant(self) -> Fraction | None:
        """The value if the polynomial is a constant, else None."""
        if not self.terms:
            return Fraction(0)
        if set(self.terms) == {()}:
            return self.terms[()]
        return None

    def degree(self) -> int:
        return max((sum(e for _, e in m) for m in self.terms), default=0)

    def variables(self) -> set[str]:
        return {x for m in self.terms for x, _ in m}

    def evaluate(self, env: Mapping[str, Fraction]) -> Fraction:
        total = Fraction(0)
        for m, c in self.terms.items():
            for x, e in m:
                c = c * Fraction(env[x]) ** e
            total += c
        return total

    def subs(self, values: Mapping[str, Fraction]) -> "Poly":
        """Substitute numbers for some variables."""
        out: dict[Monomial, Fraction] = {}
        for m, c in self.terms.items():
            rest: list[tuple[str, int]] = []
            for x, e in m:
                if x in values:
                    c = c * Fraction(values[x]) ** e
                else:
                    rest.append((x, e))
            k = tuple(rest)
            out[k] = out.get(k, 0) + c
        return Poly(out)

    # text
    def to_json(self) -> PolyJson:
        return [[num_text(c), dict(m)] for m, c in sorted(self.terms.items())]

    def __str__(self) -> str:
        if not self.terms:
            return "0"
        parts = []
        for m, c in sorted(self.terms.items()):
            mono = "*".join(x if e == 1 else f"{x}^{e}" for x, e in m)
            if not mono:
                parts.append(num_text(c))
            elif c == 1:
                parts.append(mono)
            elif c == -1:
                parts.append("-" + mono)
            else:
                parts.append(f"{num_text(c)}*{mono}")
        return " + ".join(parts).replace("+ -", "- ")

    __repr__ = __str__


def add_into(acc: dict[Monomial, Fraction], p: Poly) -> None:
    """``acc += p`` in place (a sum of many polynomials in time linear in their terms)."""
    for m, c in p.terms.items():
        acc[m] = acc.get(m, Fraction(0)) + c


def lift(x: Poly | Scalar) -> Poly:
    return x if isinstance(x, Poly) else Poly.const(x)


def num_text(c: Fraction) -> str:
    c = Fraction(c)
    return str(c.numerator) if c.denominator == 1 else f"{c.numerator}/{c.denominator}"


def num_from_json(x: object, where: str) -> Fraction | CheckFailure:
    """An integer or a ``p/q`` string (q > 0, at most MAX_DIGITS digits)."""
    if isinstance(x, bool) or not isinstance(x, (int, str)):
        return CheckFailure("number", where, f"{x!r} is not an integer or a 'p/q' string")
    text = str(x)
    if len(text) > 2 * MAX_DIGITS + 2 or not _NUM.fullmatch(text):
        return CheckFailure("number", where, f"{text[:40]!r} is not a number 'p' or 'p/q'")
    num, _, den = text.partition("/")
    if den and int(den) == 0:
        return CheckFailure("number", where, f"{text!r} divides by zero")
    return Fraction(int(num), int(den) if den else 1)


def poly_from_json(data: object, where: str) -> Poly | CheckFailure:
    """The polynomial of ``[["p/q", {"x": e, ...}], ...]``."""
    if not isinstance(data, list):
        return CheckFailure("polynomial", where, "a polynomial is a list of [coefficient, "
                                                 "{variable: exponent}] terms")
    acc: dict[Monomial, Fraction] = {}       # accumulated in place: linear in the terms
    for i, term in enumerate(data):
        at = f"{where}[{i}]"
        if not (isinstance(term, list) and len(term) == 2 and isinstance(term[1], dict)):
            return CheckFailure("polynomial", at, "a term is [coefficient, {variable: exponent}]")
        c = num_from_json(term[0], at)
        if isinstance(c, CheckFailure):
            return c
        mono: list[tuple[str, int]] = []
        for x, e in term[1].items():
            if not _NAME.fullmatch(x) or isinstance(e, bool) or not isinstance(e, int) \
                    or not 1 <= e <= MAX_EXPONENT:
                return CheckFailure("polynomial", at, f"bad variable or exponent {x!r}: {e!r}")
            mono.append((x, e))
        key = tuple(sorted(mono))
        acc[key] = acc.get(key, Fraction(0)) + c
    return Poly(acc)


__all__ = ["Poly", "add_into", "Monomial", "Scalar", "PolyJson", "lift", "num_text",
           "num_from_json",
           "poly_from_json"]
