"""A small SMT-LIB2 term AST for the braking lemmas (trusted core): build, print, evaluate.

The lemmas of :mod:`.braking` are built as terms (not strings) and printed only
here, at the edge, as the ``.smt2`` text that a solver reads.  Terms are
real-valued polynomials with comparisons and the boolean connectives of
QF_NRA, plus ``ite`` (for |x|).  :func:`evaluate` computes a term exactly with
Fractions; it checks lemma witnesses and backs the sampling tests, never a
solver answer.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Callable, Mapping, TypeVar, Union


Value = Union[Fraction, bool]
T = TypeVar("T")


@dataclass(frozen=True)
class Term:
    """``op`` is "sym" (``name``), "num" (``value``) or an SMT-LIB operator."""

    op: str
    args: tuple["Term", ...] = ()
    name: str | None = None
    value: Fraction | None = None

    # arithmetic sugar: a + b, a * 2, -a …
    def __add__(self, o: "Operand") -> "Term": return Term("+", (self, lift(o)))
    def __radd__(self, o: "Operand") -> "Term": return Term("+", (lift(o), self))
    def __sub__(self, o: "Operand") -> "Term": return Term("-", (self, lift(o)))
    def __rsub__(self, o: "Operand") -> "Term": return Term("-", (lift(o), self))
    def __mul__(self, o: "Operand") -> "Term": return Term("*", (self, lift(o)))
    def __rmul__(self, o: "Operand") -> "Term": return Term("*", (lift(o), self))
    def __neg__(self) -> "Term": return Term("-", (self,))


Operand = Union[Term, int, Fraction]


def sym(name: str) -> Term:
    return Term("sym", name=name)


def num(v: int | Fraction | str) -> Term:
    return Term("num", value=Fraction(v))


def lift(x: Operand) -> Term:
    return x if isinstance(x, Term) else num(x)


def le(a: Operand, b: Operand) -> Term:
    return Term("<=", (lift(a), lift(b)))


def lt(a: Operand, b: Operand) -> Term:
    return Term("<", (lift(a), lift(b)))


def ge(a: Operand, b: Operand) -> Term:
    return Term(">=", (lift(a), lift(b)))


def gt(a: Operand, b: Operand) -> Term:
    return Term(">", (lift(a), lift(b)))


def eq(a: Operand, b: Operand) -> Term:
    return Term("=", (lift(a), lift(b)))


def and_(*xs: Term) -> Term:
    return xs[0] if len(xs) == 1 else Term("and", tuple(xs))


def or_(*xs: Term) -> Term:
    return xs[0] if len(xs) == 1 else Term("or", tuple(xs))


def not_(x: Term) -> Term:
    return Term("not", (x,))


def implies(a: Term, b: Term) -> Term:
    return Term("=>", (a, b))


def ite(c: Term, a: Operand, b: Operand) -> Term:
    return Term("ite", (c, lift(a), lift(b)))


def abs_(x: Term) -> Term:
    """|x| as ``(ite (>= x 0) x (- x))`` (QF_NRA has no abs on reals)."""
    return ite(ge(x, 0), x, -x)


def symbols(t: Term) -> set[str]:
    out: set[str] = set()
    def visit(n: Term, xs: list[None]) -> None:
        if n.op == "sym" and n.name is not None:
            out.add(n.name)
    _fold(t, visit)
    return out


# ------------------------------------------------------------ printing
def num_text(v: Fraction) -> str:
    """An exact SMT-LIB real literal: ``3.0``, ``(/ 3 10)``, ``(- (/ 1 2))``."""
    v = Fraction(v)
    a = abs(v)
    text = f"{a.numerator}.0" if a.denominator == 1 else f"(/ {a.numerator}.0 {a.denominator}.0)"
    return f"(- {text})" if v < 0 else text


def _fold(t: Term, combine: Callable[[Term, list[T]], T]) -> T:
    """Post-order fold: ``combine(node, values of its args)``, iterative, shared
    subterms computed once."""
    done: dict[int, T] = {}
    stack: list[tuple[Term, bool]] = [(t, False)]
    while stack:
        n, ready = stack.pop()
        if id(n) in done:
            continue
        if n.args and not ready:
            stack.append((n, True))
            stack.extend((x, False) for x in n.args if id(x) not in done)
            continue
        done[id(n)] = combine(n, [done[id(x)] for x in n.args])
    return done[id(t)]


def to_smt2(t: Term) -> str:
    """The SMT-LIB2 text of ``t``."""
    def text(n: Term, xs: list[str]) -> str:
        if n.op == "sym":
            return str(n.name)
        if n.op == "num":
            return num_text(n.value or Fraction(0))
        return "(" + " ".join([n.op] + xs) + ")"
    return _fold(t, text)


# ------------------------------------------------------------ exact evaluation
_CMP: dict[str, Callable[[Any, Any], bool]] = {
        "<=": lambda a, b: a <= b, "<": lambda a, b: a < b, ">=": lambda a, b: a >= b,
        ">": lambda a, b: a > b, "=": lambda a, b: a == b}


def evaluate(t: Term, env: Mapping[str, Fraction]) -> Value:
    """The exact value of ``t`` under ``env`` (every symbol must be bound)."""
    def value(n: Term, xs: list[Any]) -> Any:
        op = n.op
        if op == "sym":
            return Fraction(env[str(n.name)])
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
    out: Value = _fold(t, value)
    return out


__all__ = ["Term", "sym", "num", "lift", "le", "lt", "ge", "gt", "eq", "and_", "or_", "not_",
           "implies", "ite", "abs_", "symbols", "to_smt2", "num_text", "evaluate"]
