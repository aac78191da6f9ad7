"""Bounded encoding of LTL_K into pySMT terms (linear BMC).

The standard linear encoding of bounded LTL model checking (Biere, Cimatti,
Clarke, Zhu, "Symbolic model checking without BDDs", TACAS 1999; Latvala,
Biere, Heljanko, Junttila, "Simple bounded LTL model checking", FMCAD 2004):
one fresh boolean ``[[ψ]]_k`` per temporal subformula ψ and instant k, defined
by its fixpoint equation, so the encoding grows linearly in |φ|·K.  Equal
subformulas share one literal (the AST is hash-consed here, iteratively).

Definitions, for k < K (they do not depend on K, so an incremental session
asserts them once):

    [[X a]]_k   ↔ [[a]]_{k+1}                 [[last]]_k ↔ false
    [[a U b]]_k ↔ b_k ∨ (a_k ∧ [[a U b]]_{k+1})   (W: the same equation)
    [[a R b]]_k ↔ b_k ∧ (a_k ∨ [[a R b]]_{k+1})
    [[F a]]_k   ↔ a_k ∨ [[F a]]_{k+1}           [[G a]]_k ↔ a_k ∧ [[G a]]_{k+1}

The boundary at K (DESIGN.md "Semantics"), the only K-dependent part:

* *finite*: ``X a`` and ``last`` are true at K (weak next), ``a U b`` and
  ``a R b`` are b_K, ``F a`` and ``G a`` are a_K, ``a W b`` is a_K ∨ b_K;
* *lasso* (the loop from K to itself): the suffix from K is the constant
  word (sK)^ω, on which every formula has the value of its operands at K:
  ``X a`` is a_K, ``last`` is false, the rest as for *finite*.  Each value at
  K is defined without reference to itself, so U is its least fixpoint and
  no auxiliary eventuality encoding is needed for a one-state loop.

Terms: the value of ``x`` with p primes at instant k is the state variable
``x@(k+p)``; the boundary sets ``x@(K+j) = x@K`` for j ≥ 1, which is the
finite clamp and the lasso successor at once.  Types: bool → BOOL, int →
INT (bounds asserted at every instant), real → REAL, an enumeration → INT in
0..n-1 (constants by their index).  Linear comparisons are kept exact
(integer ones scaled to integer coefficients; mixed ones through ToReal).
"""
from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Mapping

from ..errors import RimmpError
from . import ast as A
from .linear import linearize
from .groups import Group, logic_of, resolve_groups  # noqa: F401 (re-exported)
from .intern import _intern
from .types import BoolType, EnumType, IntType, RealType, Type

SEMANTICS = ("finite", "lasso")
_TEMPORAL = {A.Next: "X", A.Until: "U", A.Release: "R", A.WeakUntil: "W",
             A.Eventually: "F", A.Always: "G", A.Last: "L"}
_LEAVES = (A.BoolConst, A.Prop, A.Cmp)


class Encoder:
    """Literals, state variables and constraints of one group list over one environment."""

    def __init__(self, env, groups: list[Group], types: Mapping[str, Type],
                 semantics: str = "finite"):
        if semantics not in SEMANTICS:
            raise RimmpError(f"unknown semantics {semantics!r} (expected 'finite' or 'lasso')")
        self.env, self.mgr = env, env.formula_manager
        self.semantics = semantics
        self.groups = groups
        self.types = dict(types)
        self.nodes, self.kids, self.roots = _intern([g.formula for g in groups])
        for n in self.nodes:
            if isinstance(n, (A.Stay, A.Inside, A.In, A.Quant)):
                raise RimmpError(f"{type(n).__name__} must be grounded before encoding")
        self.primes = {v: 0 for v in self.types}
        for n in self.nodes:
            if isinstance(n, (A.Cmp, A.Prop)):
                for v in A.walk(n):
                    if isinstance(v, (A.Var, A.Prop)):
                        _check_primes(v)
                        self.primes[v.key] = max(self.primes.get(v.key, 0), v.primes)
        self.logic = logic_of(self.types)
        self.K = -1              # instants 0..K have literals; steps exist for k < K
        self._lit: dict[tuple[int, int], Any] = {}
        self._var: dict[tuple[str, int], Any] = {}
        self._pending: list = []
        self._linear: dict[int, Any] = {}
        self._templates: Templates | None = None

    # ------------------------------------------------------------ variables
    def var(self, name: str, i: int):
        """The state variable ``name@i`` (created with its domain constraint)."""
        s = self._var.get((name, i))
        if s is None:
            s = self._var[(name, i)] = self.mgr.Symbol(f"{name}@{i}", _sort(self.types, name))
            t = self.types[name]
            lo, hi = ((0, len(t.values) - 1) if isinstance(t, EnumType) else
                      (t.lo, t.hi) if isinstance(t, IntType) else (None, None))
            if lo is not None:
                self._pending.append(self.mgr.LE(self.mgr.Int(lo), s))
            if hi is not None:
                self._pending.append(self.mgr.LE(s, self.mgr.Int(hi)))
        return s

    def state_symbols(self, K: int) -> dict[tuple[str, int], Any]:
        return {(v, i): self.var(v, i) for i in range(K + 1) for v in sorted(self.types)}

    # ------------------------------------------------------------ literals
    def lit(self, idx: int, k: int):
        return self._lit[(idx, k)]

    def group_literal(self, g: int):
        """``[[φ_g]]_0`` (its meaning depends on the boundary asserted with it)."""
        return self.lit(self.roots[g], 0)

    def _lit_symbol(self, idx: int, k: int):
        """The boolean ``[[ψ]]_k`` of the temporal node ``idx`` (kept in ``_lit``)."""
        val = self._lit.get((idx, k))
        if val is None:
            val = self._lit[(idx, k)] = self.mgr.Symbol(
                _literal_name(_TEMPORAL[type(self.nodes[idx])], idx, k))
        return val

    def _instant(self, k: int) -> None:
        m = self.mgr
        for v in self.types:
            for j in range(self.primes.get(v, 0) + 1):
                self.var(v, k + j)
        for idx, n in enumerate(self.nodes):
            ch = [self._lit[(c, k)] for c in self.kids[idx]]
            if type(n) in _TEMPORAL:
                val = self._lit_symbol(idx, k)
            elif isinstance(n, A.BoolConst):
                val = m.Bool(n.value)
            elif isinstance(n, A.Prop):
                val = self.var(n.key, k + n.primes)
            elif isinstance(n, A.Cmp):
                val = self._cmp(idx, n, k)
            elif isinstance(n, A.Not):
                val = m.Not(ch[0])
            elif isinstance(n, A.And):
                val = m.And(ch)
            elif isinstance(n, A.Or):
                val = m.Or(ch)
            elif isinstance(n, A.Implies):
                val = m.Implies(*ch)
            elif isinstance(n, A.Iff):
                val = m.Iff(*ch)
            else:
                raise RimmpError(f"cannot encode {type(n).__name__}")
            self._lit[(idx, k)] = val

    def _step(self, k: int) -> list:
        """The K-independent definitions of the temporal literals at instant k < K."""
        m, out = self.mgr, []
        for idx, n in enumerate(self.nodes):
            tag = _TEMPORAL.get(type(n))
            if tag is None:
                continue
            me, nxt = self._lit[(idx, k)], self._lit[(idx, k + 1)]
            a = [self._lit[(c, k)] for c in self.kids[idx]]
            if tag == "X":
                rhs = self._lit[(self.kids[idx][0], k + 1)]
            elif tag == "L":
                rhs = m.FALSE()
            elif tag in ("U", "W"):
                rhs = m.Or(a[1], m.And(a[0], nxt))
            elif tag == "R":
                rhs = m.And(a[1], m.Or(a[0], nxt))
            elif tag == "F":
                rhs = m.Or(a[0], nxt)
            else:  # G
                rhs = m.And(a[0], nxt)
            out.append(m.Iff(me, rhs))
        return out

    def boundary(self, K: int) -> list:
        """The constraints that make K the last instant (finite) or the loop state (lasso)."""
        if K > self.K:
            raise RimmpError(f"extend the encoding to {K} before asking for its boundary")
        m, out, lasso = self.mgr, [], self.semantics == "lasso"
        for idx, n in enumerate(self.nodes):
            tag = _TEMPORAL.get(type(n))
            if tag is None:
                continue
            a = [self._lit[(c, K)] for c in self.kids[idx]]
            rhs = {"X": lambda: a[0] if lasso else m.TRUE(),
                   "L": lambda: m.FALSE() if lasso else m.TRUE(),
                   "U": lambda: a[1], "R": lambda: a[1], "W": lambda: m.Or(a[0], a[1]),
                   "F": lambda: a[0], "G": lambda: a[0]}[tag]()
            out.append(m.Iff(self._lit[(idx, K)], rhs))
        for v, p in sorted(self.primes.items()):
            here = self.var(v, K)
            for j in range(1, p + 1):
                there = self.var(v, K + j)
                eq = m.Iff if isinstance(self.types[v], BoolType) else m.Equals
                out.append(eq(there, here))
        return out

    def extend(self, K: int) -> list:
        """Permanent constraints that take the encoding from ``self.K`` to ``K`` instants."""
        if K < self.K:
            raise RimmpError(f"the encoding is already at {self.K} > {K}; start a new one")
        for k in range(self.K + 1, K + 1):
            self._instant(k)
        for v in self.types:  # every variable at every instant, for complete traces
            for i in range(K + 1):
                self.var(v, i)
        steps = [c for k in range(max(self.K, 0), K) for c in self._step(k)]
        self.K = K
        out, self._pending = self._pending + steps, []
        return out

    # ------------------------------------------------------------ templates
    def templates(self) -> Templates:
        """The step and boundary constraints of a generic instant, over placeholders."""
        if self._templates is None:
            self._templates = Templates(self)
        return self._templates

    def extend_instances(self, K: int) -> tuple[list, list[tuple]]:
        """:meth:`extend` for a solver with templates: (the variables' domain
        constraints, one tuple of actual symbols per new step k, in the order of
        ``templates().step_placeholders``).  Instantiating the step template with
        each tuple gives exactly the steps :meth:`extend` returns; instants after
        0 get no pySMT terms, only their symbols."""
        if K < self.K:
            raise RimmpError(f"the encoding is already at {self.K} > {K}; start a new one")
        t = self.templates()
        if self.K < 0:
            self._instant(0)  # the groups' literals at 0 (and what a core names)
        for v in self.types:   # every variable at every instant, its primes past K too
            for i in range(K + self.primes.get(v, 0) + 1):
                self.var(v, i)
        steps = [t.actuals(self, t.step_keys, k) for k in range(max(self.K, 0), K)]
        self.K = K
        out, self._pending = self._pending, []
        return out, steps

    def boundary_instance(self, K: int) -> tuple:
        """The actual symbols that make ``templates().boundary`` :meth:`boundary` (K)."""
        if K > self.K:
            raise RimmpError(f"extend the encoding to {K} before asking for its boundary")
        t = self.templates()
        return t.actuals(self, t.boundary_keys, K)

    # ------------------------------------------------------------ comparisons
    def _cmp(self, idx: int, f: A.Cmp, k: int):
        m = self.mgr
        enum = [isinstance(s, A.Sym) or (isinstance(s, A.Var)
                                         and isinstance(self.types.get(s.key), EnumType))
                for s in (f.left, f.right)]
        if any(enum):
            if f.op not in ("=", "!="):
                raise RimmpError(f"enumeration values can only be compared with = or != "
                                 f"(found {f.op})")
            eq = self._enum_eq(f.left, f.right, k)
            return eq if f.op == "=" else m.Not(eq)
        lin = self._linear.get(idx)
        if lin is None:
            coeffs, const, integral = _scaled(linearize(A.Sub(f.left, f.right)), self.types)
            num = m.Int if integral else m.Real
            # the constants' terms once per atom, not once per instant (pySMT hashes
            # every Fraction it is given: a fifth of the encoding with many obstacles)
            lin = self._linear[idx] = (coeffs, const, integral,
                                       [None if c == 1 else num(c) for _, c in coeffs],
                                       num(-const) if coeffs else None)
        coeffs, const, integral, cterms, rhs = lin
        if not coeffs:
            return m.Bool(_OPS[f.op](const, 0))
        terms = []
        for ((name, p), c), ct in zip(coeffs, cterms):
            x = self.var(name, k + p)
            if not integral and isinstance(self.types[name], IntType):
                x = m.ToReal(x)
            terms.append(x if ct is None else m.Times(ct, x))
        lhs = terms[0] if len(terms) == 1 else m.Plus(terms)
        return {"<": m.LT, "<=": m.LE, "=": m.Equals, ">=": m.GE, ">": m.GT}[f.op](lhs, rhs) \
            if f.op != "!=" else m.Not(m.Equals(lhs, rhs))

    def _enum_eq(self, l, r, k: int):
        m = self.mgr
        if isinstance(l, A.Sym) and isinstance(r, A.Sym):
            return m.Bool(l.name == r.name)
        if isinstance(l, A.Sym):
            l, r = r, l
        if not isinstance(l, A.Var):
            raise RimmpError("arithmetic on an enumeration value")
        lt, x = self.types[l.key], self.var(l.key, k + l.primes)
        if isinstance(r, A.Sym):
            return m.Equals(x, m.Int(lt.index(r.name))) if r.name in lt.values else m.FALSE()
        rt = self.types.get(r.key)
        if not isinstance(r, A.Var) or not isinstance(rt, EnumType):
            raise RimmpError(f"cannot compare enumeration variable '{l.key}' with a number")
        y = self.var(r.key, k + r.primes)
        if lt.values == rt.values:
            return m.Equals(x, y)
        return m.Or([m.And(m.Equals(x, m.Int(i)), m.Equals(y, m.Int(rt.index(v))))
                     for i, v in enumerate(lt.values) if v in rt.values])

    # ------------------------------------------------------------ models
    def trace(self, values: Mapping, K: int) -> list[dict[str, Any]]:
        """States 0..K from solver ``values`` (symbol -> constant or None)."""
        out = []
        for i in range(K + 1):
            state = {}
            for v in sorted(self.types):
                state[v] = _python_value(values.get(self.var(v, i)), self.types[v])
            out.append(state)
        return out


class Templates:
    """The K-independent step and the boundary of a generic instant, over placeholders.

    Built by a :class:`_Shadow` encoder (the same code as the real one) whose
    state variables and temporal literals are placeholder symbols
    ``tpl$v$<name>$<j>`` and ``tpl$l$<idx>$<j>``, j the offset from the instant
    (never the name of a state variable, which ends in ``@`` and digits, nor of
    a literal, which starts with its one-letter tag).  ``step`` (a conjunction) is
    :meth:`Encoder._step` (0) and ``boundary`` :meth:`Encoder.boundary` (0); the
    instance at k replaces each placeholder by the real symbol at k + offset.  A
    backend converts a template once and instantiates it by native substitution
    (``z3.substitute``, ``cvc5.Term.substitute``), which is what makes a long
    deepening cheap to encode: no pySMT terms and no conversion per instant.
    """

    def __init__(self, enc: Encoder):
        sh = _Shadow(enc)
        sh._instant(0)
        sh._instant(1)
        sh.K = 1
        step, bound = sh._step(0), sh.boundary(0)
        m = enc.mgr
        self.step, self.n_step = m.And(step), len(step)
        self.boundary, self.n_boundary = m.And(bound), len(bound)
        self.step_keys = _keys(sh, self.step)
        self.boundary_keys = _keys(sh, self.boundary)
        self.step_placeholders = [sh.placeholder[k] for k in self.step_keys]
        self.boundary_placeholders = [sh.placeholder[k] for k in self.boundary_keys]

    @staticmethod
    def actuals(enc: Encoder, keys, k: int) -> tuple:
        """The real symbols for ``keys`` at instant k."""
        return tuple(enc.var(key, k + off) if kind == "v" else enc._lit_symbol(key, k + off)
                     for kind, key, off in keys)


class _Shadow(Encoder):
    """An encoder over placeholders (for :class:`Templates`); it adds no constraints."""

    def __init__(self, enc: Encoder):  # noqa: super().__init__ would re-intern the formulas
        self.env, self.mgr, self.semantics = enc.env, enc.mgr, enc.semantics
        self.groups, self.types = enc.groups, enc.types
        self.nodes, self.kids, self.roots = enc.nodes, enc.kids, enc.roots
        self.primes, self.logic = enc.primes, enc.logic
        self.K = -1
        self._lit, self._var, self._pending, self._linear = {}, {}, [], enc._linear
        self._templates = None
        self.placeholder: dict[tuple[str, Any, int], Any] = {}
        self.key_of: dict[Any, tuple[str, Any, int]] = {}

    def var(self, name: str, i: int):
        s = self._var.get((name, i))
        if s is None:
            s = self.mgr.Symbol(f"tpl$v${name}${i}", _sort(self.types, name))
            self._var[(name, i)] = s
            self._remember(s, ("v", name, i))
        return s

    def _lit_symbol(self, idx: int, k: int):
        val = self._lit.get((idx, k))
        if val is None:
            val = self._lit[(idx, k)] = self.mgr.Symbol(f"tpl$l${idx}${k}")
            self._remember(val, ("l", idx, k))
        return val

    def _remember(self, s, key) -> None:
        self.placeholder[key] = s
        self.key_of[s] = key


def _keys(sh: _Shadow, formula) -> list[tuple[str, Any, int]]:
    """The placeholders ``formula`` mentions, as (kind, variable or node, offset), sorted."""
    return sorted((sh.key_of[s] for s in _symbols_in(formula)),
                  key=lambda t: (t[0], str(t[1]), t[2]))


def _symbols_in(formula) -> set:
    """The symbols of a quantifier-free pySMT term (its free variables), by one
    iterative walk with a visited set: pySMT's free-variable oracle builds and
    unites a frozenset at every node of the template (a third of its cost)."""
    out: set = set()
    seen: set[int] = set()
    stack = [formula]
    while stack:
        n = stack.pop()
        if id(n) in seen:
            continue
        seen.add(id(n))
        if n.is_symbol():
            out.add(n)
        else:
            stack.extend(n.args())
    return out


def _sort(types: Mapping[str, Type], name: str):
    """The pySMT type of variable ``name``: BOOL, REAL, or INT (ints and enumerations)."""
    from pysmt.typing import BOOL, INT, REAL
    t = types.get(name)
    if t is None:
        raise RimmpError(f"variable '{name}' has no type")
    return BOOL if isinstance(t, BoolType) else REAL if isinstance(t, RealType) else INT


def _check_primes(v) -> None:
    """``x'`` looks ahead, nothing looks back: ``primes=-1`` would be ``x@-1``, a free symbol."""
    if isinstance(v.primes, bool) or not isinstance(v.primes, int) or v.primes < 0:
        raise RimmpError(f"variable '{v.key}' has primes={v.primes!r}: the number of primes "
                         "is an integer >= 0")


def _literal_name(tag: str, idx: int, k: int) -> str:
    """The name of ``[[ψ]]_k`` (ψ the node ``idx``): ``G$3$k``.

    A state variable is always ``name@i``, so it ends in ``@`` and digits,
    whatever the variable's name; the encoder's own symbols (``G$3$k``,
    ``grp$i``, ``bound$k``) never do, so the two can never be the same pySMT
    symbol (a variable named ``G$3`` would otherwise *be* the literal ``G$3@k``).
    """
    return f"{tag}${idx}${k}"


_OPS = {"<": lambda a, b: a < b, "<=": lambda a, b: a <= b, "=": lambda a, b: a == b,
        "!=": lambda a, b: a != b, ">=": lambda a, b: a >= b, ">": lambda a, b: a > b}


def _scaled(lf, types) -> tuple[tuple, Fraction, bool]:
    """(coefficients, constant, integral): an all-integer form scaled to integer coefficients."""
    for (name, _), _c in lf.coeffs:
        t = types.get(name)
        if not isinstance(t, (IntType, RealType)):
            raise RimmpError(f"variable '{name}' of type {t} used in arithmetic")
    integral = all(isinstance(types[n], IntType) for (n, _), _c in lf.coeffs)
    coeffs, const = lf.coeffs, lf.const
    if integral:
        scale = math.lcm(const.denominator, *(c.denominator for _, c in coeffs))
        coeffs = tuple((v, int(c * scale)) for v, c in coeffs)
        const = int(const * scale)
    return coeffs, const, integral


def _python_value(c, t: Type):
    """An exact Python value of a solver constant (a default when the solver has none)."""
    if isinstance(t, BoolType):
        return False if c is None else bool(c.constant_value())
    if c is None:
        if isinstance(t, EnumType):
            return t.values[0]
        if isinstance(t, IntType):
            return t.lo if t.lo is not None else t.hi if t.hi is not None else 0
        return Fraction(0)
    v = Fraction(c.constant_value())
    if isinstance(t, EnumType):
        return t.values[int(v)]
    if isinstance(t, IntType):
        return int(v)
    return v
