"""Type checking and name resolution of formulas.

:func:`check_formula` resolves identifiers (a name that is not a variable but
an enumeration constant becomes :class:`~rimmp_fm.logic.ast.Sym`), infers the
types of undeclared variables when asked to (boolean as an atom, real in
arithmetic), and rejects with a positioned :class:`~rimmp_fm.SpecError`:
arithmetic on booleans, a number used as a formula, enumerations compared with
numbers or ordered, values outside a variable's domain, non-linear terms,
primes or temporal operators where they are not allowed.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

from ..errors import spec_error_at
from . import ast as A
from .linear import linearize
from .printer import fmt_number
from .types import BOOL, REAL, BoolType, EnumType, IntType, Type


@dataclass
class TypeEnv:
    """What a formula may refer to and use.

    ``variables`` maps names to types; ``symbols`` maps enumeration constants
    to an enum type containing them (any one: membership is checked against
    the compared variable's own type).  With ``infer`` unknown names become
    variables (recorded in ``variables``); without it they are errors.
    """

    variables: dict[str, Type] = field(default_factory=dict)
    symbols: dict[str, EnumType] = field(default_factory=dict)
    allow_primes: bool = True
    #: the most primes a variable may carry (None: any); an effect relates two states: 1
    max_primes: int | None = None
    allow_temporal: bool = True
    infer: bool = False
    context: str = "formula"  # used in messages: "a precondition", "the goal", ...
    #: other names in scope and what they are ("a region"), for clearer messages
    names: Mapping[str, str] = field(default_factory=dict)


_TEMPORAL = A.UNARY_TEMPORAL + A.BINARY_TEMPORAL + (A.Last,)
_CONNECTIVES = (A.Not, A.And, A.Or, A.Implies, A.Iff) + A.UNARY_TEMPORAL + A.BINARY_TEMPORAL


def _term_kids(t: A.Node) -> tuple[A.Node, ...]:
    """Children for the term checker: a formula inside a term is a leaf (and an error)."""
    return A.children(t) if isinstance(t, A.TERM_TYPES) else ()


def check_formula(f: A.Node, env: TypeEnv) -> A.Node:
    """The resolved formula ``f``; raises SpecError on a type error."""
    return _Checker(env).formula(f)


class _Checker:
    def __init__(self, env: TypeEnv) -> None:
        self.env = env

    # ---------------------------------------------------------- names
    def _primes(self, node: A.Var | A.Prop) -> None:
        if node.primes and not self.env.allow_primes:
            raise spec_error_at(node.pos, f"primed variable {node.key}{chr(39) * node.primes} "
                                          f"is not allowed in {self.env.context}")
        if self.env.max_primes is not None and node.primes > self.env.max_primes:
            raise spec_error_at(node.pos, f"{node.key}{chr(39) * node.primes} looks "
                                          f"{node.primes} steps ahead; {self.env.context} relates "
                                          "a state and the next one only (one prime at most)")

    def _var_type(self, node: A.Var | A.Prop, as_bool: bool) -> Type | None:
        t = self.env.variables.get(node.key)
        if t is None:
            if node.key in self.env.symbols:
                if node.primes:
                    raise spec_error_at(node.pos, f"'{node.key}' is a value, not a variable; "
                                                  "it cannot be primed")
                return None  # an enumeration constant
            if not self.env.infer:
                raise spec_error_at(node.pos, self._undefined(node.key))
            t = BOOL if as_bool else REAL
            self.env.variables[node.key] = t
        return t

    def _undefined(self, name: str) -> str:
        what = self.env.names.get(name)
        if what:
            return f"'{name}' is {what}, not a variable or a value"
        arrays = sorted(k for k in self.env.variables if k.startswith(name + "["))
        if arrays:
            return f"'{name}' is an array variable; index it, e.g. {arrays[0]}"
        known = sorted(self.env.variables)
        import difflib  # only for a name that is not found: not on every command's start
        close = difflib.get_close_matches(name, known + sorted(self.env.symbols), n=1,
                                          cutoff=0.75)
        msg = f"undefined variable '{name}'"
        if close:
            return msg + f" (did you mean '{close[0]}'?)"
        if known and len(known) <= 8:
            return msg + f" (the variables here are {', '.join(known)})"
        return msg

    # ---------------------------------------------------------- formulas
    def formula(self, f: A.Node) -> A.Node:
        """The resolved formula: one fold over the connectives (atoms are its leaves)."""
        return A.fold(f, self._formula_node, kids=self._formula_kids)

    def _formula_kids(self, f: A.Node) -> tuple[A.Node, ...]:
        # called top-down, before the children: the outermost offending operator is named
        if isinstance(f, _TEMPORAL) and not self.env.allow_temporal:
            raise spec_error_at(f.pos, f"temporal operators are not allowed in {self.env.context}")
        return A.children(f) if isinstance(f, _CONNECTIVES) else ()

    def _formula_node(self, f: A.Node, kids: tuple[A.Node, ...]) -> A.Node:
        if isinstance(f, _CONNECTIVES):
            return A.rebuild(f, kids)
        if isinstance(f, (A.BoolConst, A.Last, A.Stay, A.Inside)):
            return f
        if isinstance(f, A.Prop):
            self._primes(f)
            t = self._var_type(f, as_bool=True)
            if t is None:
                raise spec_error_at(f.pos, f"'{f.key}' is a value, not a formula")
            if not isinstance(t, BoolType):
                raise spec_error_at(f.pos, f"'{f.key}' is of type {t}, not a boolean; "
                                           f"compare it with a value (e.g. {f.key} = ...)")
            return f
        if isinstance(f, A.Cmp):
            return self.comparison(f)
        if isinstance(f, A.In):
            return self.formula(A.disj(*(A.Cmp("=", f.term, v, pos=v.pos or f.pos)
                                         for v in f.values)) if f.values else A.FALSE)
        if isinstance(f, A.Quant):
            raise spec_error_at(f.pos, "quantifiers need a spec that declares the set "
                                       f"'{f.set_name}'")
        if isinstance(f, A.TERM_TYPES):
            raise spec_error_at(f.pos, "expected a formula (true/false, a comparison, ...), "
                                       "found an arithmetic term")
        raise TypeError(f"not a formula: {f!r}")

    # ---------------------------------------------------------- terms
    def term(self, t: A.Node) -> tuple[Any, Type | None]:
        """(resolved term, its type) where an enum-valued term has an EnumType."""
        return A.fold(t, self._term_node, kids=_term_kids)

    def _term_node(self, t: A.Node, kids: tuple[tuple[Any, Type | None], ...]
                   ) -> tuple[Any, Type | None]:
        if isinstance(t, A.Num):
            return t, (IntType() if t.value.denominator == 1 else REAL)
        if isinstance(t, A.Sym):
            return t, self.env.symbols.get(t.name)
        if isinstance(t, A.Var):
            self._primes(t)
            ty = self._var_type(t, as_bool=False)
            if ty is None:
                return A.Sym(t.name, pos=t.pos), self.env.symbols[t.name]
            if isinstance(ty, BoolType):
                raise spec_error_at(t.pos, f"arithmetic on boolean variable '{t.key}' (a boolean "
                                           "is a formula, not a number)")
            return t, ty
        if isinstance(t, (A.Add, A.Sub, A.Mul)):
            (l, lt), (r, rt) = kids
            for side, ty in ((l, lt), (r, rt)):
                if isinstance(ty, EnumType):
                    raise spec_error_at(side.pos, f"arithmetic on an enumeration value "
                                                  f"({_show(side)} is of type {ty})")
            node = type(t)(l, r, pos=t.pos)
            if isinstance(t, A.Mul):
                linearize(node, sym_value=lambda s: 0)  # raises on x * y
            both_int = isinstance(lt, IntType) and isinstance(rt, IntType)
            return node, (IntType() if both_int else REAL)
        if isinstance(t, A.Neg):
            ((a, at),) = kids
            if isinstance(at, EnumType):
                raise spec_error_at(t.pos, "arithmetic on an enumeration value")
            return A.Neg(a, pos=t.pos), (IntType() if isinstance(at, IntType) else REAL)
        raise spec_error_at(getattr(t, "pos", None), "expected an arithmetic term (a number or a "
                                                     "variable), found a formula")

    def comparison(self, f: A.Cmp) -> A.Node:
        for side in (f.left, f.right):  # b = ... with b boolean: say how to write it
            if isinstance(side, A.Var) and isinstance(self.env.variables.get(side.key), BoolType):
                self._primes(side)
                raise spec_error_at(side.pos, f"'{side.key}' is a boolean and cannot be compared; "
                                              f"write {side.key} or !{side.key}")
        l, lt = self.term(f.left)
        r, rt = self.term(f.right)
        if isinstance(lt, EnumType) or isinstance(rt, EnumType):
            return self._enum_comparison(f, l, lt, r, rt)
        if f.op in ("=", "!="):  # an inequality with a far constant is just always/never true
            self._domain_check(l, lt, r)
            self._domain_check(r, rt, l)
        return A.Cmp(f.op, l, r, pos=f.pos)

    def _enum_comparison(self, f: A.Cmp, l: Any, lt: Any, r: Any, rt: Any) -> A.Node:
        if f.op not in ("=", "!="):
            raise spec_error_at(f.pos, f"enumeration values can only be compared with = or != "
                                       f"(found {f.op})")
        for side, ty, other_ty in ((l, lt, rt), (r, rt, lt)):
            if not isinstance(ty, EnumType):
                enum_side = r if side is l else l
                raise spec_error_at(side.pos, f"cannot compare an enumeration value with a number "
                                              f"({_show(enum_side)} is of type {other_ty})")
            if not isinstance(side, (A.Var, A.Sym)):
                raise spec_error_at(side.pos, "arithmetic on an enumeration value")
        # a constant must belong to the variable's own domain
        for const, var, vty in ((l, r, rt), (r, l, lt)):
            if isinstance(const, A.Sym) and isinstance(var, A.Var) and const.name not in vty.values:
                raise spec_error_at(const.pos, f"value '{const.name}' is not in the domain of "
                                               f"'{var.key}' ({vty})")
        if isinstance(l, A.Var) and isinstance(r, A.Var) and lt.values != rt.values:
            raise spec_error_at(f.pos, f"'{l.key}' ({lt}) and '{r.key}' ({rt}) have different "
                                       "types")
        return A.Cmp(f.op, l, r, pos=f.pos)

    @staticmethod
    def _domain_check(side: A.Node, ty: Type | None, other: A.Node) -> None:
        # x = 7 with x : 0..3 can never hold: almost certainly a mistake
        if isinstance(side, A.Var) and isinstance(ty, IntType) and isinstance(other, A.Num) \
                and (ty.lo is not None or ty.hi is not None):
            v = other.value
            if v.denominator != 1 or (ty.lo is not None and v < ty.lo) \
                    or (ty.hi is not None and v > ty.hi):
                raise spec_error_at(other.pos, f"value {fmt_number(v)} is outside the domain "
                                               f"{ty} of '{side.key}'")


def _show(t: A.Node) -> str:
    return f"'{t.key}'" if isinstance(t, A.Var) else (f"'{t.name}'" if isinstance(t, A.Sym)
                                                      else "the term")


def symbols_of(types: Mapping[str, Type]) -> dict[str, EnumType]:
    """Every enumeration constant of the enum types in ``types``."""
    out: dict[str, EnumType] = {}
    for t in types.values():
        if isinstance(t, EnumType):
            for v in t.values:
                out.setdefault(v, t)
    return out
