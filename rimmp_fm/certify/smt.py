"""A small SMT-LIB2 term AST for the certificate lemmas: build, print, evaluate.

The lemmas of :mod:`.lemmas` are built as terms (not strings, which cannot be
evaluated, substituted or compared) and printed only here, at the edge, as the ``.smt2``
text that the solvers of :mod:`.discharge` read.  Terms are real-valued
polynomials with comparisons and the boolean connectives of QF_NRA, plus
``ite`` (for |x|).  :func:`evaluate` computes a term exactly with Fractions; it
checks lemma witnesses and backs the sampling tests, never a solver answer.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Mapping, Union

from ..logic import ast as A

Value = Union[Fraction, bool]


@dataclass(frozen=True)
class Term:
    """``op`` is "sym" (``name``), "num" (``value``) or an SMT-LIB operator."""

    op: str
    args: tuple["Term", ...] = ()
    name: str | None = None
    value: Fraction | None = None

    # arithmetic sugar: a + b, a * 2, -a …
    def __add__(self, o): return Term("+", (self, lift(o)))
    def __radd__(self, o): return Term("+", (lift(o), self))
    def __sub__(self, o): return Term("-", (self, lift(o)))
    def __rsub__(self, o): return Term("-", (lift(o), self))
    def __mul__(self, o): return Term("*", (self, lift(o)))
    def __rmul__(self, o): return Term("*", (lift(o), self))
    def __neg__(self): return Term("-", (self,))


def sym(name: str) -> Term:
    return Term("sym", name=name)


def num(v) -> Term:
    return Term("num", value=Fraction(v))


def lift(x) -> Term:
    return x if isinstance(x, Term) else num(x)


def _cmp(op):
    return lambda a, b: Term(op, (lift(a), lift(b)))


le, lt, ge, gt, eq = _cmp("<="), _cmp("<"), _cmp(">="), _cmp(">"), _cmp("=")


def and_(*xs: Term) -> Term:
    return xs[0] if len(xs) == 1 else Term("and", tuple(xs))


def or_(*xs: Term) -> Term:
    return xs[0] if len(xs) == 1 else Term("or", tuple(xs))


def not_(x: Term) -> Term:
    return Term("not", (x,))


def implies(a: Term, b: Term) -> Term:
    return Term("=>", (a, b))


def ite(c: Term, a, b) -> Term:
    return Term("ite", (c, lift(a), lift(b)))


def abs_(x: Term) -> Term:
    """|x| as ``(ite (>= x 0) x (- x))`` (QF_NRA has no abs on reals)."""
    return ite(ge(x, 0), x, -x)


def symbols(t: Term) -> set[str]:
    out: set[str] = set()
    _fold(t, lambda n, xs: out.add(n.name) if n.op == "sym" else None)
    return out


# ------------------------------------------------------------ printing
def num_text(v: Fraction) -> str:
    """An exact SMT-LIB real literal: ``3.0``, ``(/ 3 10)``, ``(- (/ 1 2))``."""
    v = Fraction(v)
    a = abs(v)
    text = f"{a.numerator}.0" if a.denominator == 1 else f"(/ {a.numerator}.0 {a.denominator}.0)"
    return f"(- {text})" if v < 0 else text


def _fold(t: Term, combine):
    """Post-order fold: ``combine(node, values of its args)`` — the formula fold
    (:func:`rimmp_fm.logic.ast.fold`: iterative, shared subterms computed once)."""
    return A.fold(t, lambda n, xs: combine(n, list(xs)), kids=lambda n: n.args)


def to_smt2(t: Term) -> str:
    """The SMT-LIB2 text of ``t``."""
    def text(n, xs):
        if n.op == "sym":
            return n.name
        if n.op == "num":
            return num_text(n.value)
        return "(" + " ".join([n.op] + xs) + ")"
    return _fold(t, text)


# ------------------------------------------------------------ exact evaluation
_CMP = {"<=": lambda a, b: a <= b, "<": lambda a, b: a < b, ">=": lambda a, b: a >= b,
        ">": lambda a, b: a > b, "=": lambda a, b: a == b}


def evaluate(t: Term, env: Mapping[str, Fraction]) -> Value:
    """The exact value of ``t`` under ``env`` (every symbol must be bound)."""
    def value(n, xs):
        op = n.op
        if op == "sym":
            return Fraction(env[n.name])
        if op == "num":
            return n.value
        if op == "+":
            return sum(xs, Fraction(0))
        if op == "-":
            return -xs[0] if len(xs) == 1 else xs[0] - sum(xs[1:], Fraction(0))
        if op == "*":
            out = Fraction(1)
            for x in xs:
                out *= x
            return out
        if op in _CMP:
            return _CMP[op](*xs)
        if op == "and":
            return all(xs)
        if op == "or":
            return any(xs)
        if op == "not":
            return not xs[0]
        if op == "=>":
            return (not xs[0]) or xs[1]
        if op == "ite":
            return xs[1] if xs[0] else xs[2]
        raise ValueError(f"cannot evaluate operator {op!r}")
    return _fold(t, value)


__all__ = ["Term", "sym", "num", "lift", "le", "lt", "ge", "gt", "eq", "and_", "or_", "not_",
           "implies", "ite", "abs_", "symbols", "to_smt2", "num_text", "evaluate"]
