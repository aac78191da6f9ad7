"""The reference semantics of LTL_K: the trusted evaluator every encoder is tested against.

``evaluate(formula, trace, semantics, position)`` decides ``trace ⊨_position formula``
directly from the definitions (seed Def. 1-3 as made precise in DESIGN.md
"Semantics"), with exact arithmetic.  It shares no code with the bounded
encoder (:mod:`rimmp_fm.logic.encode`).

A trace is s0 … sK (K = len(trace) - 1), each state a mapping from variable
names to ``bool`` (boolean variables), ``int``/``Fraction`` (numeric variables)
or ``str`` (an enumeration value, compared with :class:`~rimmp_fm.logic.ast.Sym`
by name).  Floats are rejected: the semantics is exact.

*finite*: positions 0..K.  ``X φ`` at k < K is φ at k+1 and is true at K
(weak next); ``last`` ≡ ``X false`` holds exactly at K; ``φ U ψ`` at k iff
some i in k..K has ψ and φ holds on k..i-1; ``F φ ≡ true U φ``,
``G φ ≡ ¬F¬φ``, ``φ R ψ ≡ ¬(¬φ U ¬ψ)``, ``φ W ψ ≡ (φ U ψ) ∨ G φ``.

*lasso*: the infinite word s0 … s(K-1) (sK)^ω with standard LTL semantics.
Every suffix from a position ≥ K is the constant word (sK)^ω, so positions
0..K suffice: position K+1 "is" position K.  Hence ``X φ`` at K is φ at K,
``U`` (and with it F, G, R, W) reads exactly as above, and ``last`` is false
everywhere (``X false`` never holds on an infinite word).

In both semantics an arithmetic temporal term ``x'`` (resp. a primed boolean
``b'``) at instant k is x at k+1, clamped to K: at K it is x at K (the seed's
remark I(○r, K) = r^[K]; under *lasso* that is literally the successor state).

Positions are computed bottom-up over the formula DAG and backwards over the
trace, so neither deep formulas nor long traces hit the recursion limit.
"""
from __future__ import annotations

import numbers
import operator
from fractions import Fraction
from typing import Any, Mapping, Sequence

from ..errors import RimmpError
from . import ast as A

SEMANTICS = ("finite", "lasso")


class TraceError(RimmpError, ValueError):
    """A trace that does not fit the formula: missing variable, wrong value type."""


def evaluate(formula: A.Node, trace: Sequence[Mapping[str, Any]], semantics: str = "finite",
             position: int = 0) -> bool:
    """``trace ⊨_position formula`` under ``semantics`` ("finite" or "lasso").

    ``formula`` is an AST (:func:`rimmp_fm.evaluate` also takes a text).  Raises
    :class:`TraceError` on an empty trace, a missing variable or a value of the
    wrong type, and :class:`~rimmp_fm.RimmpError` on a bad semantics name or
    position.
    """
    if semantics not in SEMANTICS:
        raise RimmpError(f"unknown semantics {semantics!r} (expected 'finite' or 'lasso')")
    if not isinstance(formula, A.Node):   # texts are parsed a layer up: rimmp_fm.evaluate
        raise RimmpError(f"expected a formula AST, not {type(formula).__name__} (for a formula "
                         "text use rimmp_fm.evaluate, or parse it with rimmp_fm.parse_formula)")
    root = formula
    if len(trace) == 0:
        raise TraceError("the trace is empty: a trace has at least one state s0")
    last = len(trace) - 1
    if not isinstance(position, int) or not 0 <= position <= last:
        raise RimmpError(f"position {position!r} is outside the trace (0..{last})")
    return _Evaluator(trace, semantics).run(root)[position]


def _formula_kids(node: A.Node) -> tuple[A.Node, ...]:
    """Children for the evaluator: comparisons are leaves (their terms go to ``_term``)."""
    return () if isinstance(node, (A.Cmp, A.In)) else A.children(node)


class _Evaluator:
    def __init__(self, trace: Sequence[Mapping[str, Any]], semantics: str) -> None:
        self.trace = trace
        self.K = len(trace) - 1
        self.lasso = semantics == "lasso"

    def run(self, root: A.Node) -> list[bool]:
        return A.fold(root, self.node, kids=_formula_kids)

    # ------------------------------------------------------------ operators
    def node(self, f: A.Node, kids: tuple[list[bool], ...]) -> list[bool]:
        n = self.K + 1
        if isinstance(f, A.BoolConst):
            return [f.value] * n
        if isinstance(f, A.Prop):
            return [self._bool(f, k) for k in range(n)]
        if isinstance(f, A.Cmp):
            return [self._cmp(f, k) for k in range(n)]
        if isinstance(f, A.In):
            return [any(self._cmp(A.Cmp("=", f.term, v, pos=f.pos), k) for v in f.values)
                    for k in range(n)]
        if isinstance(f, A.Not):
            return _neg(kids[0])
        if isinstance(f, A.And):  # the empty conjunction is true, the empty disjunction false
            return [all(col) for col in zip(*kids)] if kids else [True] * n
        if isinstance(f, A.Or):
            return [any(col) for col in zip(*kids)] if kids else [False] * n
        if isinstance(f, A.Implies):
            return [(not a) or b for a, b in zip(*kids)]
        if isinstance(f, A.Iff):
            return [a == b for a, b in zip(*kids)]
        if isinstance(f, A.Next):
            return self._next(kids[0])
        if isinstance(f, A.Last):  # last ≡ X false
            return self._next([False] * n)
        if isinstance(f, A.Until):
            return _until(*kids)
        if isinstance(f, A.Eventually):  # F φ ≡ true U φ
            return _until([True] * n, kids[0])
        if isinstance(f, A.Always):  # G φ ≡ ¬F¬φ
            return _neg(_until([True] * n, _neg(kids[0])))
        if isinstance(f, A.Release):  # φ R ψ ≡ ¬(¬φ U ¬ψ)
            return _neg(_until(_neg(kids[0]), _neg(kids[1])))
        if isinstance(f, A.WeakUntil):  # φ W ψ ≡ (φ U ψ) ∨ G φ
            u = _until(*kids)
            g = _neg(_until([True] * n, _neg(kids[0])))
            return [a or b for a, b in zip(u, g)]
        raise RimmpError(f"cannot evaluate {type(f).__name__}: ground spec-level sugar "
                         f"(quantifiers, inside, stay) first")

    def _next(self, a: list[bool]) -> list[bool]:
        """X: φ at k+1 for k < K; at K weak (true) or, on the lasso, φ at K."""
        return a[1:] + [a[self.K] if self.lasso else True]

    # ------------------------------------------------------------ atoms
    def _state(self, name: str, k: int, primes: int, pos: object) -> Any:
        if isinstance(primes, bool) or not isinstance(primes, int) or primes < 0:
            raise RimmpError(f"variable '{name}' has primes={primes!r}: the number of primes "
                             "is an integer >= 0")
        i = min(k + primes, self.K)  # x' at K is x at K (both semantics)
        state = self.trace[i]
        try:
            return state[name]
        except KeyError:
            raise TraceError(f"state {i} of the trace has no value for variable "
                             f"'{name}'" + (f" (used at {pos})" if pos else "")) from None
        except TypeError:
            raise TraceError(f"state {i} of the trace is not a mapping: {state!r}") from None

    def _bool(self, f: A.Prop, k: int) -> bool:
        v = self._state(f.key, k, f.primes, f.pos)
        if not isinstance(v, bool):
            raise TraceError(f"variable '{f.key}' is used as a boolean but has value {v!r} "
                             f"({type(v).__name__}) in the trace")
        return v

    def _cmp(self, f: A.Cmp, k: int) -> bool:
        l, r = self._term(f.left, k), self._term(f.right, k)
        if isinstance(l, str) or isinstance(r, str):
            if not (isinstance(l, str) and isinstance(r, str)):
                raise TraceError(f"comparison '{_show(f)}' mixes an enumeration value with a "
                                 f"number (values {l!r} and {r!r})")
            if f.op not in ("=", "!="):
                raise TraceError(f"enumeration values can only be compared with = or != "
                                 f"('{_show(f)}')")
            return (l == r) == (f.op == "=")
        return bool(_CMP[f.op](l, r))   # only the comparison asked for (exact Fractions)

    def _term(self, t: A.Node, k: int) -> Fraction | str:
        """Exact value of term ``t`` at instant k (Fraction, or str for enums)."""
        return A.fold(t, lambda node, kids: self._term_node(node, kids, k))

    def _term_node(self, node: A.Node, kids: tuple[Fraction | str, ...], k: int) -> Fraction | str:
        if isinstance(node, A.Num):
            v = node.value
            return v if type(v) is Fraction else Fraction(v)
        if isinstance(node, A.Sym):
            return node.name
        if isinstance(node, A.Var):
            return self._number(node, k)
        if isinstance(node, A.Neg):
            return -_num(kids[0], node)
        if isinstance(node, (A.Add, A.Sub, A.Mul)):
            b, a = _num(kids[1], node), _num(kids[0], node)
            return a + b if isinstance(node, A.Add) else a - b if isinstance(node, A.Sub) else a * b
        raise RimmpError(f"expected an arithmetic term, found {type(node).__name__}")

    def _number(self, v: A.Var, k: int) -> Fraction | str:
        x = self._state(v.key, k, v.primes, v.pos)
        if isinstance(x, str):
            return x
        if isinstance(x, bool) or not isinstance(x, numbers.Rational):
            hint = " (floats are not exact: use int or fractions.Fraction)" \
                if isinstance(x, float) else ""
            raise TraceError(f"variable '{v.key}' is numeric but has value {x!r} "
                             f"({type(x).__name__}) in the trace{hint}")
        return x if type(x) is Fraction else Fraction(x)


_CMP = {"<": operator.lt, "<=": operator.le, "=": operator.eq, "!=": operator.ne,
        ">=": operator.ge, ">": operator.gt}


def _num(x: Fraction | str, node: A.Node) -> Fraction:
    if isinstance(x, str):
        raise TraceError(f"arithmetic on the enumeration value {x!r}")
    return x


def _neg(a: list[bool]) -> list[bool]:
    return [not x for x in a]


def _until(a: list[bool], b: list[bool]) -> list[bool]:
    """a U b at k iff the first i ≥ k with b@i exists and a holds on k..i-1.

    One backward pass: ``nxt`` is the first position ≥ k where b holds and
    ``fail`` the first position ≥ k where a fails; a U b iff nxt ≤ fail.
    """
    out = [False] * len(a)
    nxt = fail = None
    for k in range(len(a) - 1, -1, -1):
        if b[k]:
            nxt = k
        if not a[k]:
            fail = k
        out[k] = nxt is not None and (fail is None or nxt <= fail)
    return out


def _show(f: A.Node) -> str:
    from .printer import to_str
    return to_str(f)
