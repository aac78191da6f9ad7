"""Grounding of formulas: bind schema parameters, expand quantifiers.

``bind(f, binding, sets)`` replaces every parameter ``o`` bound to element
``o1``: ``o`` as a value becomes the constant ``o1``, ``loc[o]`` becomes the
variable ``loc[o1]``, ``inside(w)`` becomes ``inside(W1)``; and every
``all x in S: φ`` / ``some x in S: φ`` becomes the conjunction / disjunction
of φ over the elements of S.

Not a :func:`~rimmp_fm.logic.ast.fold`: a binding flows top-down and a
quantifier's body is rebuilt once per element, each time under another
binding.  It recurses, which is safe because spec formulas are at most
:data:`~rimmp_fm.lang.build_formula.MAX_NESTING` deep (``check_nesting``).
"""
from __future__ import annotations

from typing import Any, Mapping

from ..errors import spec_error_at
from ..logic import ast as A


def bind(f: Any, binding: Mapping[str, str], sets: Mapping[str, tuple[str, ...]],
         set_kinds: Mapping[str, str | None] | None = None) -> Any:
    """``f`` with parameters bound and quantifiers expanded (see module doc)."""
    return _Binder(sets, set_kinds or {}).run(f, dict(binding))


class _Binder:
    def __init__(self, sets: Mapping[str, tuple[str, ...]],
                 set_kinds: Mapping[str, str | None]) -> None:
        self.sets = sets
        self.kinds = set_kinds  # name -> what it is, for "is a region, not a set"

    def run(self, f: Any, b: dict[str, str]) -> Any:
        if isinstance(f, A.Var):
            if f.index is not None:
                return A.Var(f"{f.name}[{b.get(f.index, f.index)}]", f.primes, None, pos=f.pos)
            if f.name in b:
                if f.primes:
                    raise spec_error_at(f.pos, f"parameter '{f.name}' cannot be primed")
                return A.Sym(b[f.name], pos=f.pos)
            return f
        if isinstance(f, A.Prop):
            if f.index is None and f.name in b:
                if f.primes:
                    raise spec_error_at(f.pos, f"parameter '{f.name}' cannot be primed")
                raise spec_error_at(f.pos, f"parameter '{f.name}' is a value, not a formula")
            if f.index is None:
                return f
            return A.Prop(f"{f.name}[{b.get(f.index, f.index)}]", f.primes, None, pos=f.pos)
        if isinstance(f, A.Inside):
            if f.region in b and self.kinds.get(b[f.region]) != "a region":
                raise spec_error_at(f.pos, f"inside({f.region}): '{f.region}' takes the value "
                                           f"'{b[f.region]}', which is not a region")
            return A.Inside(b.get(f.region, f.region), pos=f.pos)
        if isinstance(f, A.Quant):
            elems = self.sets.get(f.set_name)
            if elems is None:
                what = self.kinds.get(f.set_name)
                if what:
                    raise spec_error_at(f.pos, f"'{f.set_name}' is {what}, not a set")
                raise spec_error_at(f.pos, f"undefined set '{f.set_name}'")
            parts = [self.run(f.body, {**b, f.var: e}) for e in elems]
            return A.conj(*parts) if f.kind == "all" else A.disj(*parts)
        if isinstance(f, (A.Num, A.Sym, A.BoolConst, A.Last, A.Stay)):
            return f
        if isinstance(f, (A.Add, A.Sub, A.Mul, A.Implies, A.Iff, A.Until, A.Release, A.WeakUntil)):
            return type(f)(self.run(f.left, b), self.run(f.right, b), pos=f.pos)
        if isinstance(f, A.Cmp):
            return A.Cmp(f.op, self.run(f.left, b), self.run(f.right, b), pos=f.pos)
        if isinstance(f, (A.Neg, A.Not, A.Next, A.Eventually, A.Always)):
            return type(f)(self.run(f.arg, b), pos=f.pos)
        if isinstance(f, (A.And, A.Or)):
            return type(f)(tuple(self.run(a, b) for a in f.args), pos=f.pos)
        if isinstance(f, A.In):
            return A.In(self.run(f.term, b), tuple(self.run(v, b) for v in f.values), pos=f.pos)
        raise TypeError(f"cannot bind in {f!r}")
