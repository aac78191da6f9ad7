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

from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any, Callable, Iterator, MutableMapping, Sequence, TypeVar, Union

from .._values import Value
from ..errors import SourcePos



def pos_field() -> Any:
    """The ``pos`` field of a node: optional, and no part of equality, hashing or repr."""
    return field(default=None, compare=False, repr=False)


class Node(Value):
    """The base of every AST node (terms and formulas).

    Nodes are ``@dataclass(frozen=True, eq=False, repr=False)``: equality, hashing
    and repr are :class:`~rimmp_fm._values.Value`'s, those a generated dataclass
    method would give, written once instead of compiled for each class at import.

    Traverse with :func:`children`, :func:`walk`, :func:`fold` and
    :func:`transform`; they are iterative and visit a shared subformula once.
    """

    __slots__ = ()


# --------------------------------------------------------------------- terms
@dataclass(frozen=True, eq=False, repr=False)
class Num(Node):
    """An exact rational constant."""

    value: Fraction
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Sym(Node):
    """An enumeration constant (an element of a declared set)."""

    name: str
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Var(Node):
    """A numeric or enum variable; ``primes`` = number of next operators (x')."""

    name: str
    primes: int = 0
    index: str | None = None  # array index before grounding: loc[o]
    pos: SourcePos | None = pos_field()

    @property
    def key(self) -> str:
        return self.name if self.index is None else f"{self.name}[{self.index}]"


@dataclass(frozen=True, eq=False, repr=False)
class Add(Node):
    """``left + right``."""

    left: "Term"
    right: "Term"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Sub(Node):
    """``left - right``."""

    left: "Term"
    right: "Term"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Neg(Node):
    """``-arg``."""

    arg: "Term"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Mul(Node):
    """A product; linearity (one side constant) is checked by the type checker."""

    left: "Term"
    right: "Term"
    pos: SourcePos | None = pos_field()


Term = Union[Num, Sym, Var, Add, Sub, Neg, Mul]
TERM_TYPES = (Num, Sym, Var, Add, Sub, Neg, Mul)


# ------------------------------------------------------------------ formulas
@dataclass(frozen=True, eq=False, repr=False)
class BoolConst(Node):
    """``true`` or ``false``."""

    value: bool
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Prop(Node):
    """A boolean variable used as an atom; ``busy'`` has primes=1."""

    name: str
    primes: int = 0
    index: str | None = None
    pos: SourcePos | None = pos_field()

    @property
    def key(self) -> str:
        return self.name if self.index is None else f"{self.name}[{self.index}]"


CMP_OPS = ("<", "<=", "=", "!=", ">=", ">")


@dataclass(frozen=True, eq=False, repr=False)
class Cmp(Node):
    """``left op right`` with op in :data:`CMP_OPS`."""

    op: str
    left: Term
    right: Term
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Not(Node):
    """``!arg``."""

    arg: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class And(Node):
    """n-ary conjunction (a parsed chain ``a & b & c`` is one node)."""

    args: tuple["Formula", ...]
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Or(Node):
    """n-ary disjunction (a parsed chain ``a | b | c`` is one node)."""

    args: tuple["Formula", ...]
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Implies(Node):
    """``left -> right``."""

    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Iff(Node):
    """``left <-> right``."""

    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Next(Node):
    """X φ (weak at the last instant under the finite semantics)."""

    arg: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Until(Node):
    """``left U right`` (strong until)."""

    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Release(Node):
    """``left R right``."""

    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class WeakUntil(Node):
    """``left W right`` (until, or ``left`` forever)."""

    left: "Formula"
    right: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Eventually(Node):
    """``F arg``."""

    arg: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Always(Node):
    """``G arg``."""

    arg: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Last(Node):
    """Holds exactly at the last instant K (≡ X false, finite semantics)."""

    pos: SourcePos | None = pos_field()


# ------------------------------------------------------- spec-level sugar
@dataclass(frozen=True, eq=False, repr=False)
class In(Node):
    """``term in {v1, ..., vn}``."""

    term: Term
    values: tuple[Term, ...]
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Quant(Node):
    """``all x in S: body`` (kind 'all') or ``some x in S: body`` (kind 'some')."""

    kind: str
    var: str
    set_name: str
    body: "Formula"
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Inside(Node):
    """The robot position is inside the named region (or parameter)."""

    region: str
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Stay(Node):
    """px' = px & py' = py."""

    pos: SourcePos | None = pos_field()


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


_CHILD_FIELDS: dict[type, tuple[str, ...]] = {
    Add: ("left", "right"), Sub: ("left", "right"), Mul: ("left", "right"), Neg: ("arg",),
    Cmp: ("left", "right"), Not: ("arg",), And: ("args",), Or: ("args",),
    Implies: ("left", "right"), Iff: ("left", "right"), Next: ("arg",),
    Until: ("left", "right"), Release: ("left", "right"), WeakUntil: ("left", "right"),
    Eventually: ("arg",), Always: ("arg",), In: ("term", "values"), Quant: ("body",),
}
_TUPLE_FIELDS = frozenset({"args", "values"})


def children(node: object) -> tuple[Any, ...]:
    """The direct sub-nodes (terms and formulas) of ``node``, left to right."""
    if type(node) is And or type(node) is Or:
        return node.args
    names = _CHILD_FIELDS.get(type(node))
    if names is None:
        return ()
    if len(names) == 2 and names[1] not in _TUPLE_FIELDS:
        return (getattr(node, names[0]), getattr(node, names[1]))
    out: tuple[Any, ...] = ()
    for n in names:
        v = getattr(node, n)
        out += v if n in _TUPLE_FIELDS else (v,)
    return out


def rebuild(node: Node, kids: Sequence[Any]) -> Node:
    """``node`` with its children (as :func:`children` lists them) replaced by ``kids``.

    The source position and every other field are kept; ``node`` itself is
    returned when no child changed.
    """
    old = children(node)
    if len(kids) != len(old):
        raise ValueError(f"{type(node).__name__} has {len(old)} children, got {len(kids)}")
    if all(a is b for a, b in zip(kids, old)):
        return node
    names = _CHILD_FIELDS[type(node)]
    changes: dict[str, Any] = {}
    i = 0
    for n in names:
        if n in _TUPLE_FIELDS:
            m = len(getattr(node, n))
            changes[n] = tuple(kids[i:i + m])
            i += m
        else:
            changes[n] = kids[i]
            i += 1
    return replace(node, **changes)  # type: ignore[type-var]


R = TypeVar("R")


def fold(root: Any, fn: Callable[[Any, tuple[Any, ...]], R], *,
         kids: Callable[[Any], Sequence[Any]] = children,
         memo: MutableMapping[int, tuple[Any, Any]] | None = None) -> R:
    """``fn(node, results of its children)`` bottom-up over the DAG below ``root``.

    The one traversal of formulas (pySMT's memoised DAG walker): iterative, so
    any depth works; memoised by node identity, so a subformula shared ``n``
    times is visited once; children are finished left to right before their
    parent.  ``kids`` says what the children are (e.g. stop at comparisons,
    or walk another library's formula objects); ``memo`` (id -> (node,
    result)) can be shared by several folds with the same ``fn`` and keeps
    every visited node alive, so identities stay unique.
    """
    done: MutableMapping[int, tuple[Any, Any]] = {} if memo is None else memo
    if id(root) in done:
        return done[id(root)][1]  # type: ignore[no-any-return]
    stack: list[tuple[Any, Sequence[Any] | None]] = [(root, None)]
    while stack:
        node, ks = stack.pop()
        if ks is None:
            if id(node) in done:
                continue
            ks = kids(node)
            if ks:
                stack.append((node, ks))
                stack.extend((k, None) for k in reversed(ks) if id(k) not in done)
                continue
        done[id(node)] = (node, fn(node, tuple(done[id(k)][1] for k in ks)))
    return done[id(root)][1]  # type: ignore[no-any-return]


def transform(root: Any, fn: Callable[[Any], Any], *,
              memo: MutableMapping[int, tuple[Any, Any]] | None = None) -> Any:
    """Rebuild the DAG below ``root`` bottom-up: every node, its children already
    transformed, is replaced by ``fn(node)`` (return it unchanged to keep it).

    Sharing is kept: a subformula shared ``n`` times is transformed once.
    """
    return fold(root, lambda n, ks: fn(rebuild(n, ks) if ks else n), memo=memo)


def walk(node: Any) -> Iterator[Any]:
    """Every node below and including ``node``, pre-order, iteratively."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(reversed(children(n)))


def variables(node: Any) -> set[str]:
    """Names of the variables (boolean and numeric) that occur in ``node``."""
    return {n.key for n in walk(node) if isinstance(n, (Var, Prop))}


def max_primes(node: Any) -> int:
    """The largest number of primes on any variable in ``node``."""
    return max((n.primes for n in walk(node) if isinstance(n, (Var, Prop))), default=0)


def is_temporal(node: Any) -> bool:
    """True iff ``node`` contains a temporal operator (X F G U R W last)."""
    return any(isinstance(n, UNARY_TEMPORAL + BINARY_TEMPORAL + (Last,)) for n in walk(node))

