"""Exact evaluation of non-temporal state formulas over mission states.

Guards, effects, ``init`` and the atoms of a mission are non-temporal
formulas (DESIGN.md "Mission game").  They are evaluated on the 2-state trace
``[s, s']``: an unprimed variable is its value in ``s``, a primed one (``x'``)
its value in ``s'``.  Values are exact: ``bool``, ``int``, ``Fraction`` (only
from arithmetic) and ``str`` for enumeration values.

This module is on the hot path of the mission graph, so a formula is compiled
once (:func:`compile_formula`) into a closure over *state tuples* (values in
the order of :class:`~rimmp_fm.mission.states.StateSpace.names`).  The
trusted reference evaluator (``rimmp_fm.evaluate``) is used only in tests.
"""
from __future__ import annotations

import operator
from fractions import Fraction
from typing import Callable, Mapping

from ..errors import RimmpError, spec_error_at
from ..logic import ast as A

#: a compiled formula: (s, s') -> bool; s' may be None when nothing is primed
StatePred = Callable[[tuple, "tuple | None"], bool]

_CMP = {"<": operator.lt, "<=": operator.le, "=": operator.eq, "!=": operator.ne,
        ">=": operator.ge, ">": operator.gt}


def compile_formula(f, index: Mapping[str, int], step: bool = False) -> StatePred:
    """The closure ``(s, s2) -> bool`` of the non-temporal formula ``f``.

    ``index`` maps variable names to positions in a state tuple.  ``step``:
    ``f`` relates two states (an effect), so ``x'`` is allowed; otherwise ``f``
    reads one state (init, a guard, a mission atom) and is called with s2 None.
    Raises :class:`~rimmp_fm.RimmpError` on temporal operators, a prime where
    none is allowed, ``x''`` (two primes) and geometry atoms
    (``inside``/``stay``), which have no meaning over mission states.
    """
    return _Compiler(index, step).formula(f)


class _Compiler:
    def __init__(self, index: Mapping[str, int], step: bool = False):
        self.index, self.step = index, step

    def _slot(self, node) -> tuple[int, int]:
        if node.primes > 1:
            raise spec_error_at(node.pos, f"'{node.key}' has {node.primes} primes; a guarded "
                                          "command relates one state to the next (x')")
        if node.primes and not self.step:   # (the loader says this with more context)
            raise spec_error_at(node.pos, f"primed variable {node.key}' in a formula over one "
                                          "state (init, a guard, a mission atom)")
        try:
            return self.index[node.key], node.primes
        except KeyError:
            raise spec_error_at(node.pos, f"'{node.key}' is not a mission variable") from None

    # ------------------------------------------------------------ formulas
    def formula(self, f) -> StatePred:
        if isinstance(f, A.BoolConst):
            v = f.value
            return lambda s, s2: v
        if isinstance(f, A.Prop):
            i, p = self._slot(f)
            return (lambda s, s2: bool(s2[i])) if p else (lambda s, s2: bool(s[i]))
        if isinstance(f, A.Cmp):
            return self.comparison(f)
        if isinstance(f, A.Not):
            g = self.formula(f.arg)
            return lambda s, s2: not g(s, s2)
        if isinstance(f, A.And):
            gs = tuple(self.formula(a) for a in f.args)
            return lambda s, s2: all(g(s, s2) for g in gs)
        if isinstance(f, A.Or):
            gs = tuple(self.formula(a) for a in f.args)
            return lambda s, s2: any(g(s, s2) for g in gs)
        if isinstance(f, A.Implies):
            l, r = self.formula(f.left), self.formula(f.right)
            return lambda s, s2: (not l(s, s2)) or r(s, s2)
        if isinstance(f, A.Iff):
            l, r = self.formula(f.left), self.formula(f.right)
            return lambda s, s2: l(s, s2) == r(s, s2)
        if isinstance(f, A.In):  # normally expanded at load time
            return self.formula(A.disj(*(A.Cmp("=", f.term, v) for v in f.values)))
        if isinstance(f, (A.Inside, A.Stay)):
            raise spec_error_at(f.pos, "inside(...) and stay need a robot position; they have no "
                                       "meaning over mission states")
        if isinstance(f, A.UNARY_TEMPORAL + A.BINARY_TEMPORAL + (A.Last,)):
            raise spec_error_at(f.pos, "a state formula has no temporal operators")
        raise RimmpError(f"cannot evaluate {type(f).__name__} over mission states")

    def comparison(self, f: A.Cmp) -> StatePred:
        op = _CMP[f.op]
        l, r = self.term(f.left), self.term(f.right)
        return lambda s, s2: op(l(s, s2), r(s, s2))

    # ------------------------------------------------------------ terms
    def term(self, t) -> Callable[[tuple, "tuple | None"], object]:
        if isinstance(t, A.Num):
            v = t.value if t.value.denominator != 1 else int(t.value)
            return lambda s, s2: v
        if isinstance(t, A.Sym):
            name = t.name
            return lambda s, s2: name
        if isinstance(t, A.Var):
            i, p = self._slot(t)
            return (lambda s, s2: s2[i]) if p else (lambda s, s2: s[i])
        if isinstance(t, (A.Add, A.Sub, A.Mul)):
            op = {A.Add: operator.add, A.Sub: operator.sub, A.Mul: operator.mul}[type(t)]
            l, r = self.term(t.left), self.term(t.right)
            return lambda s, s2: _exact(op(l(s, s2), r(s, s2)))
        if isinstance(t, A.Neg):
            a = self.term(t.arg)
            return lambda s, s2: -a(s, s2)
        raise RimmpError(f"not a term: {t!r}")


def _exact(v):
    """Keep integers integral; anything else stays an exact Fraction."""
    if isinstance(v, Fraction) and v.denominator == 1:
        return int(v)
    return v
