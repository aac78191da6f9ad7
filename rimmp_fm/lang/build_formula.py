"""Lark tree -> formula AST (:mod:`rimmp_fm.logic.ast`): the formula half of the transformer.

The grammar lets formulas and arithmetic terms share one expression syntax;
this builder checks that each operand is of the right kind and gives every
node the position a user wants to see in an error: a comparison, a product
and a binary temporal operator sit at their operator token, ``inside(r)`` at
the region name, everything else at its first token.  Canonical forms (what
``parse_formula(to_str(f)) == f`` relies on): ``a & b & c`` is one n-ary
node, a negated number is a number, ``x / c`` is ``x * (1/c)``.
"""
from __future__ import annotations

from fractions import Fraction
from typing import Any, TypeVar, Union

from lark import Token, Transformer_NonRecursive, Tree, v_args
from lark.tree import Meta

from ..errors import SourcePos, spec_error_at
from ..logic import ast as A

#: what a formula or term rule builds (the grammar shares one expression syntax)
Expr = Union[A.Formula, A.Term]
#: a signed number of the spec with the position of its first token
Number = tuple[Fraction, SourcePos | None]
#: what the builder's start rule builds (``SpecBuilder``: a spec or a formula)
_Result = TypeVar("_Result")


def pos_of(x: Token | Tree[Token] | A.Node) -> SourcePos | None:
    """The position of a token, a tree (its first token) or a node (its ``pos``)."""
    if isinstance(x, Token):
        return (SourcePos(x.line, x.column)
                if x.line is not None and x.column is not None else None)
    meta = getattr(x, "meta", None)
    if meta is not None and not getattr(meta, "empty", True):
        return SourcePos(meta.line, meta.column)
    pos: SourcePos | None = getattr(x, "pos", None)
    return pos


def at(meta: Meta) -> SourcePos | None:
    """The position of a rule's first token (None for an empty rule)."""
    return None if getattr(meta, "empty", True) else SourcePos(meta.line, meta.column)


def fraction(tok: Token) -> Fraction:
    return Fraction(str(tok))  # exact: Fraction("0.3") == 3/10


def as_formula(x: Expr) -> A.Formula:
    """A node in formula position: a bare variable reference becomes a Prop."""
    if isinstance(x, A.Var):
        return A.Prop(x.name, x.primes, x.index, pos=x.pos)
    if isinstance(x, A.TERM_TYPES):
        raise spec_error_at(x.pos, "expected a formula (true/false, a comparison, ...), "
                                   "found an arithmetic term")
    return x


def as_term(x: Expr) -> A.Term:
    if isinstance(x, A.TERM_TYPES):
        return x
    raise spec_error_at(x.pos, "expected an arithmetic term (a number or a variable), "
                               "found a formula")


@v_args(meta=True, inline=True)
class FormulaBuilder(Transformer_NonRecursive[Token, _Result]):
    """Formula and number rules; :class:`~.build_spec.SpecBuilder` adds the rest.

    Non-recursive, so deeply nested input cannot exhaust the Python stack.
    ``aux_pos`` maps the position of a node to that of its second name (the AST
    has room for one position per node): the index ``o`` of a reference
    ``loc[o]``, the bound name ``o`` of a quantifier ``all o in S``.
    """

    def __init__(self) -> None:
        super().__init__()
        self.aux_pos: dict[SourcePos, SourcePos] = {}

    # ---- atoms
    def number_lit(self, meta: Meta, tok: Token) -> A.Num:
        return A.Num(fraction(tok), pos=pos_of(tok))

    def true(self, meta: Meta) -> A.BoolConst:
        return A.BoolConst(True, pos=at(meta))

    def false(self, meta: Meta) -> A.BoolConst:
        return A.BoolConst(False, pos=at(meta))

    def last(self, meta: Meta) -> A.Last:
        return A.Last(pos=at(meta))

    def stay(self, meta: Meta) -> A.Stay:
        return A.Stay(pos=at(meta))

    def inside(self, meta: Meta, name: Token) -> A.Inside:
        return A.Inside(str(name), pos=pos_of(name))

    def ref(self, meta: Meta, name: Token, *rest: Token) -> A.Var:
        index = None
        primes = 0
        for t in rest:
            if t.type == "PRIME":
                primes += 1
            else:
                index = str(t)
                key, aux = pos_of(name), pos_of(t)
                if key is not None and aux is not None:  # lexer tokens always have both
                    self.aux_pos[key] = aux
        return A.Var(str(name), primes, index, pos=pos_of(name))

    def paren(self, meta: Meta, x: Expr) -> Expr:
        return x  # a parenthesised chain is its own node: (a & b) & c nests

    # ---- terms
    def neg(self, meta: Meta, x: Expr) -> A.Term:
        x = as_term(x)
        if isinstance(x, A.Num):
            return A.Num(-x.value, pos=at(meta))
        return A.Neg(x, pos=at(meta))

    def add(self, meta: Meta, a: Expr, b: Expr) -> A.Add:
        return A.Add(as_term(a), as_term(b), pos=pos_of(a) or at(meta))

    def sub(self, meta: Meta, a: Expr, b: Expr) -> A.Sub:
        return A.Sub(as_term(a), as_term(b), pos=pos_of(a) or at(meta))

    def mul(self, meta: Meta, a: Expr, op: Token, b: Expr) -> A.Mul:
        return A.Mul(as_term(a), as_term(b), pos=pos_of(op))

    def div(self, meta: Meta, a: Expr, b: Expr) -> A.Term:
        a, b = as_term(a), as_term(b)
        if not isinstance(b, A.Num):
            raise spec_error_at(pos_of(b), "non-linear term: can only divide by a constant number")
        if b.value == 0:
            raise spec_error_at(pos_of(b), "division by zero")
        if isinstance(a, A.Num):
            return A.Num(a.value / b.value, pos=pos_of(a))
        return A.Mul(a, A.Num(1 / b.value, pos=pos_of(b)), pos=pos_of(a))

    # ---- atomic formulas
    def cmp(self, meta: Meta, a: Expr, op: Token, b: Expr) -> A.Cmp:
        for side in (a, b):
            if isinstance(side, A.BoolConst):
                raise spec_error_at(side.pos, f"cannot compare with {str(side.value).lower()}: "
                                              "write φ or !φ instead of φ = true or φ = false")
        return A.Cmp(str(op), as_term(a), as_term(b), pos=pos_of(op))

    def member(self, meta: Meta, a: Expr, *values: Expr) -> A.In:
        return A.In(as_term(a), tuple(as_term(v) for v in values), pos=pos_of(a))

    # ---- connectives
    def not_(self, meta: Meta, x: Expr) -> A.Not:
        return A.Not(as_formula(x), pos=at(meta))

    def next_(self, meta: Meta, x: Expr) -> A.Next:
        return A.Next(as_formula(x), pos=at(meta))

    def eventually(self, meta: Meta, x: Expr) -> A.Eventually:
        return A.Eventually(as_formula(x), pos=at(meta))

    def always(self, meta: Meta, x: Expr) -> A.Always:
        return A.Always(as_formula(x), pos=at(meta))

    def until(self, meta: Meta, a: Expr, op: Token, b: Expr) -> A.Until:
        return A.Until(as_formula(a), as_formula(b), pos=pos_of(op))

    def release(self, meta: Meta, a: Expr, op: Token, b: Expr) -> A.Release:
        return A.Release(as_formula(a), as_formula(b), pos=pos_of(op))

    def weak_until(self, meta: Meta, a: Expr, op: Token,
                   b: Expr) -> A.WeakUntil:
        return A.WeakUntil(as_formula(a), as_formula(b), pos=pos_of(op))

    def implies(self, meta: Meta, a: Expr, b: Expr) -> A.Implies:
        return A.Implies(as_formula(a), as_formula(b), pos=at(meta))

    def iff(self, meta: Meta, a: Expr, b: Expr) -> A.Iff:
        return A.Iff(as_formula(a), as_formula(b), pos=at(meta))

    def and_(self, meta: Meta, *args: Expr) -> A.And:
        return A.And(tuple(as_formula(a) for a in args), pos=at(meta))

    def or_(self, meta: Meta, *args: Expr) -> A.Or:
        return A.Or(tuple(as_formula(a) for a in args), pos=at(meta))

    def _quant(self, kind: str, var: Token, set_name: Token, body: Expr) -> A.Quant:
        key, aux = pos_of(set_name), pos_of(var)
        if key is not None and aux is not None:  # lexer tokens always have both
            self.aux_pos[key] = aux
        return A.Quant(kind, str(var), str(set_name), as_formula(body), pos=pos_of(set_name))

    def forall(self, meta: Meta, var: Token, set_name: Token, body: Expr) -> A.Quant:
        return self._quant("all", var, set_name, body)

    def exists(self, meta: Meta, var: Token, set_name: Token, body: Expr) -> A.Quant:
        return self._quant("some", var, set_name, body)

    # ---- numbers: (value, position) pairs
    def pos_number(self, meta: Meta, tok: Token) -> Number:
        return (fraction(tok), pos_of(tok))

    def neg_number(self, meta: Meta, tok: Token) -> Number:
        return (-fraction(tok), at(meta))


def formula_start(f: Expr) -> SourcePos | None:
    """The position of the first token of ``f`` (the least position of its nodes)."""
    best: SourcePos | None = None
    for n in A.walk(f):
        p = getattr(n, "pos", None)
        if p is not None and (best is None or (p.line, p.column) < (best.line, best.column)):
            best = p
    return best


#: formulas nested deeper than this are rejected (the checkers recurse on nesting)
MAX_NESTING = 200


def check_nesting(f: Expr) -> None:
    """Reject a formula nested more than :data:`MAX_NESTING` levels deep.

    The error points at the first node too deep in a depth-first search that
    visits the last operand first: one fold gives every node's height, and the
    descent takes the last operand deep enough at each level.
    """
    memo: dict[int, tuple[Any, Any]] = {}
    height = A.fold(f, lambda n, ks: 1 + max(ks, default=0), memo=memo)
    if height <= MAX_NESTING:
        return
    n, d = f, 1
    while d <= MAX_NESTING:
        n = next(c for c in reversed(A.children(n)) if d + memo[id(c)][1] > MAX_NESTING)
        d += 1
    raise spec_error_at(getattr(n, "pos", None) or formula_start(f),
                        f"formula nested too deeply (more than {MAX_NESTING} levels); "
                        "split it into several clauses")
