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

from lark import Token, Transformer_NonRecursive, v_args

from ..errors import SourcePos, spec_error_at
from ..logic import ast as A


def pos_of(x) -> SourcePos | None:
    """The position of a token, a tree (its first token) or a node (its ``pos``)."""
    if isinstance(x, Token):
        return SourcePos(x.line, x.column) if x.line is not None else None
    meta = getattr(x, "meta", None)
    if meta is not None and not getattr(meta, "empty", True):
        return SourcePos(meta.line, meta.column)
    return getattr(x, "pos", None)


def at(meta) -> SourcePos | None:
    """The position of a rule's first token (None for an empty rule)."""
    return None if getattr(meta, "empty", True) else SourcePos(meta.line, meta.column)


def fraction(tok: Token) -> Fraction:
    return Fraction(str(tok))  # exact: Fraction("0.3") == 3/10


def as_formula(x):
    """A node in formula position: a bare variable reference becomes a Prop."""
    if isinstance(x, A.Var):
        return A.Prop(x.name, x.primes, x.index, pos=x.pos)
    if isinstance(x, A.TERM_TYPES):
        raise spec_error_at(x.pos, "expected a formula (true/false, a comparison, ...), "
                                   "found an arithmetic term")
    return x


def as_term(x):
    if isinstance(x, A.TERM_TYPES):
        return x
    raise spec_error_at(x.pos, "expected an arithmetic term (a number or a variable), "
                               "found a formula")


@v_args(meta=True, inline=True)
class FormulaBuilder(Transformer_NonRecursive):
    """Formula and number rules; :class:`~.build_spec.SpecBuilder` adds the rest.

    Non-recursive, so deeply nested input cannot exhaust the Python stack.
    ``aux_pos`` maps the position of a node to that of its second name (the AST
    has room for one position per node): the index ``o`` of a reference
    ``loc[o]``, the bound name ``o`` of a quantifier ``all o in S``.
    """

    def __init__(self):
        super().__init__()
        self.aux_pos: dict[SourcePos, SourcePos] = {}

    # ---- atoms
    def number_lit(self, meta, tok):
        return A.Num(fraction(tok), pos=pos_of(tok))

    def true(self, meta):
        return A.BoolConst(True, pos=at(meta))

    def false(self, meta):
        return A.BoolConst(False, pos=at(meta))

    def last(self, meta):
        return A.Last(pos=at(meta))

    def stay(self, meta):
        return A.Stay(pos=at(meta))

    def inside(self, meta, name):
        return A.Inside(str(name), pos=pos_of(name))

    def ref(self, meta, name, *rest):
        index = None
        primes = 0
        for t in rest:
            if t.type == "PRIME":
                primes += 1
            else:
                index = str(t)
                self.aux_pos[pos_of(name)] = pos_of(t)
        return A.Var(str(name), primes, index, pos=pos_of(name))

    def paren(self, meta, x):
        return x  # a parenthesised chain is its own node: (a & b) & c nests

    # ---- terms
    def neg(self, meta, x):
        x = as_term(x)
        if isinstance(x, A.Num):
            return A.Num(-x.value, pos=at(meta))
        return A.Neg(x, pos=at(meta))

    def add(self, meta, a, b):
        return A.Add(as_term(a), as_term(b), pos=pos_of(a) or at(meta))

    def sub(self, meta, a, b):
        return A.Sub(as_term(a), as_term(b), pos=pos_of(a) or at(meta))

    def mul(self, meta, a, op, b):
        return A.Mul(as_term(a), as_term(b), pos=pos_of(op))

    def div(self, meta, a, b):
        a, b = as_term(a), as_term(b)
        if not isinstance(b, A.Num):
            raise spec_error_at(pos_of(b), "non-linear term: can only divide by a constant number")
        if b.value == 0:
            raise spec_error_at(pos_of(b), "division by zero")
        if isinstance(a, A.Num):
            return A.Num(a.value / b.value, pos=pos_of(a))
        return A.Mul(a, A.Num(1 / b.value, pos=pos_of(b)), pos=pos_of(a))

    # ---- atomic formulas
    def cmp(self, meta, a, op, b):
        for side in (a, b):
            if isinstance(side, A.BoolConst):
                raise spec_error_at(side.pos, f"cannot compare with {str(side.value).lower()}: "
                                              "write φ or !φ instead of φ = true or φ = false")
        return A.Cmp(str(op), as_term(a), as_term(b), pos=pos_of(op))

    def member(self, meta, a, *values):
        return A.In(as_term(a), tuple(as_term(v) for v in values), pos=pos_of(a))

    # ---- connectives
    def not_(self, meta, x):
        return A.Not(as_formula(x), pos=at(meta))

    def next_(self, meta, x):
        return A.Next(as_formula(x), pos=at(meta))

    def eventually(self, meta, x):
        return A.Eventually(as_formula(x), pos=at(meta))

    def always(self, meta, x):
        return A.Always(as_formula(x), pos=at(meta))

    def until(self, meta, a, op, b):
        return A.Until(as_formula(a), as_formula(b), pos=pos_of(op))

    def release(self, meta, a, op, b):
        return A.Release(as_formula(a), as_formula(b), pos=pos_of(op))

    def weak_until(self, meta, a, op, b):
        return A.WeakUntil(as_formula(a), as_formula(b), pos=pos_of(op))

    def implies(self, meta, a, b):
        return A.Implies(as_formula(a), as_formula(b), pos=at(meta))

    def iff(self, meta, a, b):
        return A.Iff(as_formula(a), as_formula(b), pos=at(meta))

    def and_(self, meta, *args):
        return A.And(tuple(as_formula(a) for a in args), pos=at(meta))

    def or_(self, meta, *args):
        return A.Or(tuple(as_formula(a) for a in args), pos=at(meta))

    def _quant(self, kind, var, set_name, body):
        self.aux_pos[pos_of(set_name)] = pos_of(var)
        return A.Quant(kind, str(var), str(set_name), as_formula(body), pos=pos_of(set_name))

    def forall(self, meta, var, set_name, body):
        return self._quant("all", var, set_name, body)

    def exists(self, meta, var, set_name, body):
        return self._quant("some", var, set_name, body)

    # ---- numbers: (value, position) pairs
    def pos_number(self, meta, tok):
        return (fraction(tok), pos_of(tok))

    def neg_number(self, meta, tok):
        return (-fraction(tok), at(meta))


def formula_start(f) -> SourcePos | None:
    """The position of the first token of ``f`` (the least position of its nodes)."""
    best = None
    for n in A.walk(f):
        p = getattr(n, "pos", None)
        if p is not None and (best is None or (p.line, p.column) < (best.line, best.column)):
            best = p
    return best


#: formulas nested deeper than this are rejected (the checkers recurse on nesting)
MAX_NESTING = 200


def check_nesting(f) -> None:
    """Reject a formula nested more than :data:`MAX_NESTING` levels deep.

    The error points at the first node too deep in a depth-first search that
    visits the last operand first: one fold gives every node's height, and the
    descent takes the last operand deep enough at each level.
    """
    memo: dict = {}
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
