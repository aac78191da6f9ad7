"""Linear forms of arithmetic temporal terms: Σ h_i · x_i^(primes) + c, exact."""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Callable

from ..errors import spec_error_at
from . import ast as A

VarKey = tuple[str, int]  # (variable name, number of primes)


@dataclass(frozen=True)
class LinearForm:
    """``sum(coeffs[v] * v) + const`` with exact rational coefficients."""

    coeffs: tuple[tuple[VarKey, Fraction], ...]
    const: Fraction

    def as_dict(self) -> dict[VarKey, Fraction]:
        return dict(self.coeffs)

    def evaluate(self, value: Callable[[str, int], Fraction]) -> Fraction:
        return sum((c * value(n, p) for (n, p), c in self.coeffs), self.const)


def linearize(term, sym_value: Callable[[str], int] | None = None) -> LinearForm:
    """The linear form of ``term``; a product of two non-constant terms is a
    :class:`~rimmp_fm.SpecError` at the product.  ``sym_value`` maps enumeration
    constants to their integer codes (an error if None and a Sym occurs)."""
    coeffs, const = _lin(term, sym_value)
    items = tuple(sorted((k, v) for k, v in coeffs.items() if v != 0))
    return LinearForm(items, const)


def _lin(t, sym_value) -> tuple[dict[VarKey, Fraction], Fraction]:
    if isinstance(t, A.Num):
        return {}, Fraction(t.value)
    if isinstance(t, A.Sym):
        if sym_value is None:
            raise spec_error_at(t.pos, f"'{t.name}' is not a number")
        return {}, Fraction(sym_value(t.name))
    if isinstance(t, A.Var):
        return {(t.key, t.primes): Fraction(1)}, Fraction(0)
    if isinstance(t, A.Neg):
        c, k = _lin(t.arg, sym_value)
        return {v: -x for v, x in c.items()}, -k
    if isinstance(t, (A.Add, A.Sub)):
        c1, k1 = _lin(t.left, sym_value)
        c2, k2 = _lin(t.right, sym_value)
        s = 1 if isinstance(t, A.Add) else -1
        out = dict(c1)
        for v, x in c2.items():
            out[v] = out.get(v, Fraction(0)) + s * x
        return out, k1 + s * k2
    if isinstance(t, A.Mul):
        c1, k1 = _lin(t.left, sym_value)
        c2, k2 = _lin(t.right, sym_value)
        if c1 and c2:
            raise spec_error_at(t.pos, "non-linear term: one side of '*' must be a constant")
        if not c1:
            return {v: k1 * x for v, x in c2.items()}, k1 * k2
        return {v: k2 * x for v, x in c1.items()}, k1 * k2
    raise TypeError(f"not a term: {t!r}")
