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


def linearize(term: A.Node, sym_value: Callable[[str], int] | None = None) -> LinearForm:
    """The linear form of ``term``; a product of two non-constant terms is a
    :class:`~rimmp_fm.SpecError` at the product.  ``sym_value`` maps enumeration
    constants to their integer codes (an error if None and a Sym occurs)."""
    coeffs, const = _lin(term, sym_value)
    items = tuple(sorted((k, v) for k, v in coeffs.items() if v != 0))
    return LinearForm(items, const)


def _lin(term: A.Node, sym_value: Callable[[str], int] | None
         ) -> tuple[dict[VarKey, Fraction], Fraction]:
    """(coefficients, constant) of ``term``, post-order with an explicit stack, so that a
    sum of thousands of terms (built programmatically) does not hit the recursion limit.

    Its own loop rather than :func:`~rimmp_fm.logic.ast.fold` on purpose: a long sum
    extends one coefficient dict in place (linear, not quadratic), and a memoised
    fold would hand the same dict to every parent of a shared subterm."""
    out: list[tuple[dict[VarKey, Fraction], Fraction]] = []
    stack: list[tuple[A.Node, bool]] = [(term, False)]
    while stack:
        t, done = stack.pop()
        if isinstance(t, A.Num):
            out.append(({}, Fraction(t.value)))
        elif isinstance(t, A.Sym):
            if sym_value is None:
                raise spec_error_at(t.pos, f"'{t.name}' is not a number")
            out.append(({}, Fraction(sym_value(t.name))))
        elif isinstance(t, A.Var):
            out.append(({(t.key, t.primes): Fraction(1)}, Fraction(0)))
        elif not isinstance(t, (A.Neg, A.Add, A.Sub, A.Mul)):
            raise TypeError(f"not a term: {t!r}")
        elif not done:
            stack.append((t, True))
            stack.extend((c, False) for c in reversed(A.children(t)))
        elif isinstance(t, A.Neg):
            c, k = out.pop()
            out.append(({v: -x for v, x in c.items()}, -k))
        else:
            (c2, k2), (c1, k1) = out.pop(), out.pop()
            if isinstance(t, A.Mul):
                if c1 and c2:
                    raise spec_error_at(t.pos,
                                        "non-linear term: one side of '*' must be a constant")
                if not c1:
                    out.append(({v: k1 * x for v, x in c2.items()}, k1 * k2))
                else:
                    out.append(({v: k2 * x for v, x in c1.items()}, k1 * k2))
                continue
            s = 1 if isinstance(t, A.Add) else -1
            # sums extend the larger side in place: linear, not quadratic, in a long chain
            if len(c2) > len(c1) and s == 1:
                c1, c2, k1, k2 = c2, c1, k2, k1
            for v, x in c2.items():
                c1[v] = c1.get(v, Fraction(0)) + s * x
            out.append((c1, k1 + s * k2))
    return out[0]
