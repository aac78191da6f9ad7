"""Names of a spec, variable types, and the checking of formulas in their context.

:class:`Scope` holds the global names (obstacles, regions, robots, sets, tasks,
problems) with where each was declared, the set elements, and turns raw types
and formulas into checked ones.  Every error is a positioned
:class:`~rimmp_fm.SpecError` whose message says what is wrong in the
spec's own terms.
"""
from __future__ import annotations

import itertools
from typing import Any, Iterable, Iterator, Sequence

from ..errors import SourcePos, spec_error_at
from ..logic import ast as A
from ..logic.printer import fmt_number
from ..logic.typecheck import TypeEnv, check_formula
from ..logic.types import BOOL, REAL, EnumType, IntType, Type
from . import syntax as S
from .limits import GROUNDING, GroundingLimits, GroundingMeter, product
from .model import VarDecl
from .substitute import bind

KIND_NAMES = {"obstacle": "an obstacle", "region": "a region", "robot": "a robot",
              "set": "a set", "task": "a task", "problem": "a problem"}


def did_you_mean(name: str, candidates: Iterable[str]) -> str:
    import difflib  # only for a name that is not found: not on every command's start
    close = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.75)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _where(pos: SourcePos | None) -> str:
    return f" at line {pos.line}" if pos is not None else ""


class Scope:
    def __init__(self, aux_pos: dict[Any, SourcePos] | None = None,
                 limits: GroundingLimits = GROUNDING) -> None:
        self.meter = GroundingMeter(limits)  # grounding is counted before it is done
        self.kinds: dict[str, str] = {}  # global name -> kind
        self.decl_pos: dict[str, SourcePos | None] = {}
        self.sets: dict[str, tuple[str, ...]] = {}
        self.symbols: dict[str, EnumType] = {}  # set element -> an enum type holding it
        self.aux_pos = aux_pos or {}

    # --------------------------------------------------------------- names
    def declare(self, name: str, kind: str, pos: SourcePos | None) -> None:
        if name in self.kinds:
            k, where = self.kinds[name], _where(self.decl_pos[name])
            if k == kind:
                raise spec_error_at(pos, f"duplicate {kind} '{name}' (already declared{where})")
            raise spec_error_at(pos, f"duplicate name '{name}': it is already "
                                     f"{KIND_NAMES[k]} (declared{where})")
        self.kinds[name] = kind
        self.decl_pos[name] = pos

    def kind_of(self, name: str) -> str | None:
        k = self.kinds.get(name)
        return KIND_NAMES.get(k) if k else None

    def names_of(self, kind: str) -> list[str]:
        return [n for n, k in self.kinds.items() if k == kind]

    def want(self, name: str, kind: str, pos: SourcePos | None) -> None:
        k = self.kinds.get(name)
        if k is None:
            raise spec_error_at(pos, f"undefined {kind} '{name}'"
                                     + did_you_mean(name, self.names_of(kind)))
        if k != kind:
            raise spec_error_at(pos, f"'{name}' is {KIND_NAMES[k]}, not {KIND_NAMES[kind]}")

    # --------------------------------------------------------------- sets and types
    def declare_set(self, s: S.RawSet) -> None:
        self.declare(s.name, "set", s.name_pos or s.pos)
        seen = set()
        for e, pos in s.elements:
            if e in seen:
                raise spec_error_at(pos, f"duplicate element '{e}' in set '{s.name}'")
            k = self.kinds.get(e)
            if k is not None and k != "region":
                raise spec_error_at(pos, f"set element '{e}' clashes with {KIND_NAMES[k]} "
                                         "of that name")
            seen.add(e)
        self.sets[s.name] = tuple(e for e, _ in s.elements)
        t = EnumType(s.name, self.sets[s.name])
        for e in self.sets[s.name]:
            self.symbols.setdefault(e, t)

    def domain(self, d: S.RawDomain) -> tuple[str, tuple[str, ...]]:
        """(set name or '', its elements) of a parameter or enum domain."""
        if d.set_name is not None:
            self.want(d.set_name, "set", d.pos)
            return d.set_name, self.sets[d.set_name]
        seen: list[str] = []
        for e, pos in d.elements:
            if e in seen:
                raise spec_error_at(pos, f"duplicate element '{e}' in {{...}}")
            if e not in self.symbols:
                if self.kinds.get(e) not in (None, "region"):
                    raise spec_error_at(pos, f"'{e}' is {self.kind_of(e)}, not a set element")
                self.symbols[e] = EnumType("", tuple(x for x, _ in d.elements))
            seen.append(e)
        return "", tuple(seen)

    def vtype(self, t: S.RawType) -> Type:
        if t.kind == "bool":
            return BOOL
        if t.kind == "real":
            return REAL
        if t.kind == "int":
            assert t.lo is not None and t.hi is not None   # the grammar gives both
            for v, p in ((t.lo, t.lo_pos), (t.hi, t.hi_pos)):
                if v.denominator != 1:
                    raise spec_error_at(p or t.pos, "integer range bounds must be integers "
                                                    f"(found {fmt_number(v)})")
            if t.hi < t.lo:
                raise spec_error_at(t.pos, f"empty integer range {t.lo}..{t.hi}: the upper "
                                           "bound is below the lower bound")
            return IntType(int(t.lo), int(t.hi))
        assert t.domain is not None        # the grammar's only other kind: an enum
        name, elems = self.domain(t.domain)
        return EnumType(name, elems)

    def variables(self, raws: Iterable[S.RawVar],
                  reserved: tuple[str, ...] = ()) -> tuple[VarDecl, ...]:
        out: dict[str, VarDecl] = {}
        first: dict[str, SourcePos | None] = {}
        for v in raws:
            if v.name in reserved:
                raise spec_error_at(v.pos, f"'{v.name}' is the robot position, always a variable")
            if v.name in self.kinds or v.name in self.symbols:
                what = self.kind_of(v.name) or "a set element"
                raise spec_error_at(v.pos, f"variable '{v.name}' clashes with {what} of that name")
            if v.name in first:
                raise spec_error_at(v.pos, f"duplicate variable '{v.name}' (already declared"
                                           f"{_where(first[v.name])})")
            first[v.name] = v.pos
            ty = self.vtype(v.type)
            if v.index is None:
                out[v.name] = VarDecl(v.name, ty, pos=v.pos)
            else:
                _, elems = self.domain(v.index.domain)
                for e in elems:
                    out[f"{v.name}[{e}]"] = VarDecl(f"{v.name}[{e}]", ty, pos=v.pos)
        return tuple(out.values())

    def bindings(self, params: Sequence[S.RawParam], variables: Iterable[str] = (), *,
                 pos: SourcePos | None = None, what: str = "a schema"
                 ) -> Iterator[tuple[dict[str, str], tuple[str, ...]]]:
        """Every (binding, argument tuple) of a schema's parameters, counted against the
        grounding limit (at ``pos``, naming ``what``) before the first is built."""
        names = set()
        doms = []
        for p in params:
            if p.name in names:
                raise spec_error_at(p.pos, f"duplicate parameter '{p.name}'")
            if p.name in variables or any(v.startswith(p.name + "[") for v in variables):
                raise spec_error_at(p.pos, f"parameter '{p.name}' has the name of a variable")
            names.add(p.name)
            doms.append(self.domain(p.domain)[1])
        sizes = [len(d) for d in doms]
        self.meter.bindings(product(sizes, self.meter.limits.actions), pos, what, sizes)
        for combo in itertools.product(*doms):
            yield {p.name: e for p, e in zip(params, combo)}, tuple(combo)

    # --------------------------------------------------------------- formulas
    def check(self, f: Any, variables: dict[str, Type], *, primes: bool, temporal: bool,
              context: str, binding: dict[str, str] | None = None, motion: bool = False,
              max_primes: int | None = None) -> Any:
        """Bind parameters, expand sugar, resolve and type check ``f``."""
        for n in A.walk(f):
            if isinstance(n, A.Quant) and (n.var in variables or n.var in self.kinds):
                what = self.kind_of(n.var) or "a variable"
                raise spec_error_at(self.aux_pos.get(n.pos, n.pos), f"the quantified name "
                                    f"'{n.var}' is already {what}; pick another")
        self.meter.formula(f, self.sets, getattr(f, "pos", None), context)
        f = bind(f, binding or {}, self.sets, {n: self.kind_of(n) for n in self.kinds})
        for n in A.walk(f):
            if isinstance(n, A.Inside):
                if not motion:
                    raise spec_error_at(n.pos, f"inside({n.region}) needs a robot position; "
                                               f"it is not allowed in {context}")
                if self.kinds.get(n.region) != "region":
                    k = self.kind_of(n.region)
                    raise spec_error_at(n.pos, f"'{n.region}' is {k}, not a region" if k else
                                        f"undefined region '{n.region}'"
                                        + did_you_mean(n.region, self.names_of("region")))
            elif isinstance(n, A.Stay) and not (motion and primes):
                raise spec_error_at(n.pos, f"'stay' is not allowed in {context}: it says the "
                                           "next position equals this one (px' = px & py' = py)")
            elif isinstance(n, (A.Var, A.Prop)) and n.key not in variables and "[" in n.key:
                self._bad_index(n, variables)
        env = TypeEnv(variables=variables, symbols=self.symbols, allow_primes=primes,
                      max_primes=max_primes, allow_temporal=temporal, infer=False, context=context,
                      names={k: KIND_NAMES.get(v, v) for k, v in self.kinds.items()})
        return check_formula(f, env)

    def _bad_index(self, n: Any, variables: dict[str, Type]) -> None:
        base, index = n.key[:-1].split("[", 1)
        where = self.aux_pos.get(n.pos, n.pos)
        elems = [v[len(base) + 1:-1] for v in variables if v.startswith(base + "[")]
        if elems:
            raise spec_error_at(where, f"undefined index '{index}' of '{base}' (its indices are "
                                       f"{', '.join(elems)}, or a parameter)")
        if base in variables:
            raise spec_error_at(n.pos, f"'{base}' is not an array; it cannot be indexed")
        raise spec_error_at(n.pos, f"undefined variable '{base}'"
                                   + did_you_mean(base, {v.split("[")[0] for v in variables}))
