"""The formula AST shared by the spec language, the logic core and every encoder.

One place for LTL_K formulas and arithmetic temporal terms (seed Def. 1-2).
Nodes are frozen dataclasses; the source position of a node is kept in
``pos`` but takes no part in equality or hashing, so two formulas are equal
iff they have the same structure.

Terms (arithmetic): :class:`Num`, :class:`Sym` (an enumeration constant),
:class:`Var` (a numeric or enum variable with ``primes`` next-operators),
:class:`Add`, :class:`Sub`, :class:`Neg`, :class:`Mul`.

Formulas: :class:`BoolConst`, :class:`Prop` (a boolean variable, possibly
primed), :class:`Cmp`, :class:`Not`, :class:`And`, :class:`Or`,
:class:`Implies`, :class:`Iff`, :class:`Next`, :class:`Until`,
:class:`Release`, :class:`WeakUntil`, :class:`Eventually`, :class:`Always`,
:class:`Last`.

Spec-level sugar, removed when a spec is grounded (``rimmp_fm.lang``):
:class:`In`, :class:`Quant`, :class:`Inside`, :class:`Stay`; and ``index`` on
:class:`Var`/:class:`Prop` (``loc[o]`` before the parameter ``o`` is bound).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Iterator, Union

from ..errors import SourcePos

_POS = dict(default=None, compare=False, repr=False)


# --------------------------------------------------------------------- terms
@dataclass(frozen=True)
class Num:
    """An exact rational constant."""

    value: Fraction
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Sym:
    """An enumeration constant (an element of a declared set)."""

    name: str
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Var:
    """A numeric or enum variable; ``primes`` = number of next operators (x')."""

    name: str
    primes: int = 0
    index: str | None = None  # array index before grounding: loc[o]
    pos: SourcePos | None = field(**_POS)

    @property
    def key(self) -> str:
        return self.name if self.index is None else f"{self.name}[{self.index}]"


@dataclass(frozen=True)
class Add:
    left: "Term"
    right: "Term"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Sub:
    left: "Term"
    right: "Term"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Neg:
    arg: "Term"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Mul:
    """A product; linearity (one side constant) is checked by the type checker."""

    left: "Term"
    right: "Term"
    pos: SourcePos | None = field(**_POS)


Term = Union[Num, Sym, Var, Add, Sub, Neg, Mul]
TERM_TYPES = (Num, Sym, Var, Add, Sub, Neg, Mul)


# ------------------------------------------------------------------ formulas
@dataclass(frozen=True)
class BoolConst:
    value: bool
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Prop:
    """A boolean variable used as an atom; ``busy'`` has primes=1."""

    name: str
    primes: int = 0
    index: str | None = None
    pos: SourcePos | None = field(**_POS)

    @property
    def key(self) -> str:
        return self.name if self.index is None else f"{self.name}[{self.index}]"


CMP_OPS = ("<", "<=", "=", "!=", ">=", ">")


@dataclass(frozen=True)
class Cmp:
    """``left op right`` with op in :data:`CMP_OPS`."""

    op: str
    left: Term
    right: Term
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Not:
    arg: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class And:
    """n-ary conjunction (a parsed chain ``a & b & c`` is one node)."""

    args: tuple["Formula", ...]
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Or:
    args: tuple["Formula", ...]
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Implies:
    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Iff:
    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Next:
    """X φ (weak at the last instant under the finite semantics)."""

    arg: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Until:
    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Release:
    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class WeakUntil:
    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Eventually:
    arg: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Always:
    arg: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Last:
    """Holds exactly at the last instant K (≡ X false, finite semantics)."""

    pos: SourcePos | None = field(**_POS)


# ------------------------------------------------------- spec-level sugar
@dataclass(frozen=True)
class In:
    """``term in {v1, ..., vn}``."""

    term: Term
    values: tuple[Term, ...]
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Quant:
    """``all x in S: body`` (kind 'all') or ``some x in S: body`` (kind 'some')."""

    kind: str
    var: str
    set_name: str
    body: "Formula"
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Inside:
    """The robot position is inside the named region (or parameter)."""

    region: str
    pos: SourcePos | None = field(**_POS)


@dataclass(frozen=True)
class Stay:
    """px' = px & py' = py."""

    pos: SourcePos | None = field(**_POS)


Formula = Union[BoolConst, Prop, Cmp, Not, And, Or, Implies, Iff, Next, Until,
                Release, WeakUntil, Eventually, Always, Last, In, Quant, Inside, Stay]

TRUE = BoolConst(True)
FALSE = BoolConst(False)

UNARY_TEMPORAL = (Next, Eventually, Always)
BINARY_TEMPORAL = (Until, Release, WeakUntil)
SUGAR = (In, Quant, Inside, Stay)


# ------------------------------------------------------------- helpers
def conj(*fs: Formula) -> Formula:
    """Conjunction that drops ``true`` and flattens nested conjunctions."""
    out: list[Formula] = []
    for f in fs:
        if isinstance(f, BoolConst) and f.value:
            continue
        if isinstance(f, BoolConst):
            return FALSE
        out.extend(f.args if isinstance(f, And) else (f,))
    if not out:
        return TRUE
    return out[0] if len(out) == 1 else And(tuple(out))


def disj(*fs: Formula) -> Formula:
    """Disjunction that drops ``false`` and flattens nested disjunctions."""
    out: list[Formula] = []
    for f in fs:
        if isinstance(f, BoolConst) and not f.value:
            continue
        if isinstance(f, BoolConst):
            return TRUE
        out.extend(f.args if isinstance(f, Or) else (f,))
    if not out:
        return FALSE
    return out[0] if len(out) == 1 else Or(tuple(out))


def children(node) -> tuple:
    """The direct sub-nodes (terms and formulas) of ``node``."""
    if isinstance(node, (Add, Sub, Mul, Implies, Iff, Until, Release, WeakUntil)):
        return (node.left, node.right)
    if isinstance(node, Cmp):
        return (node.left, node.right)
    if isinstance(node, (Neg, Not, Next, Eventually, Always)):
        return (node.arg,)
    if isinstance(node, (And, Or)):
        return node.args
    if isinstance(node, In):
        return (node.term,) + node.values
    if isinstance(node, Quant):
        return (node.body,)
    return ()


def walk(node) -> Iterator:
    """Every node below and including ``node``, pre-order, iteratively."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(reversed(children(n)))


def variables(node) -> set[str]:
    """Names of the variables (boolean and numeric) that occur in ``node``."""
    return {n.key for n in walk(node) if isinstance(n, (Var, Prop))}


def max_primes(node) -> int:
    """The largest number of primes on any variable in ``node``."""
    return max((n.primes for n in walk(node) if isinstance(n, (Var, Prop))), default=0)


def is_temporal(node) -> bool:
    """True iff ``node`` contains a temporal operator (X F G U R W last)."""
    return any(isinstance(n, UNARY_TEMPORAL + BINARY_TEMPORAL + (Last,)) for n in walk(node))

