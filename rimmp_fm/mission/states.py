"""Mission states and the guarded-command moves between them (DESIGN.md "Mission game").

A mission state is a valuation of the mission variables, kept as a tuple in
the order of :attr:`StateSpace.names`.  Every domain is finite (``bool``,
``lo..hi``, enumerations); a ``real`` or unbounded mission variable is a
:class:`~rimmp_fm.RimmpError`.

A guarded command ``g -> e`` is enabled in ``s`` iff ``g(s)``; its successors
are every ``s'`` with ``e(s, s')`` where the variables primed nowhere in ``e``
keep their value (the frame rule) and a variable primed anywhere in ``e`` is
constrained by ``e`` alone; a disjunctive effect is the mover's choice.  The
successors are enumerated over the primed variables' domains only.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Iterable, Iterator, Sequence

from ..errors import RimmpError, spec_error_at
from ..lang.model import Command, VarDecl
from ..logic import ast as A
from ..logic.types import BoolType, EnumType, IntType, Type
from .stateeval import StatePred, compile_formula

#: refuse to enumerate more valuations than this (a spec error, not a hang)
MAX_VALUATIONS = 1_000_000


def domain_of(v: VarDecl) -> tuple:
    """The values of a finite-domain variable in canonical order."""
    t = v.type
    if isinstance(t, BoolType):
        return (False, True)
    if isinstance(t, IntType) and t.lo is not None and t.hi is not None:
        return tuple(range(t.lo, t.hi + 1))
    if isinstance(t, EnumType):
        return tuple(t.values)
    raise spec_error_at(v.pos, f"mission variable '{v.name}' has the infinite type {t}; "
                               "mission states need finite domains (bool, lo..hi, a set)")


@dataclass(frozen=True)
class StateSpace:
    """The finite valuations of the mission variables."""

    names: tuple[str, ...]
    types: tuple[Type, ...]
    domains: tuple[tuple, ...]
    index: dict = field(compare=False, hash=False, repr=False)
    _rank: tuple = field(compare=False, hash=False, repr=False)

    @classmethod
    def of(cls, variables: Sequence[VarDecl]) -> "StateSpace":
        doms = tuple(domain_of(v) for v in variables)
        names = tuple(v.name for v in variables)
        return cls(names, tuple(v.type for v in variables), doms,
                   {n: i for i, n in enumerate(names)},
                   tuple({val: k for k, val in enumerate(d)} for d in doms))

    def size(self) -> int:
        n = 1
        for d in self.domains:
            n *= len(d)
        return n

    def key(self, state: tuple) -> tuple[int, ...]:
        """The canonical sort key of a state (domain positions)."""
        return tuple(r[v] for r, v in zip(self._rank, state))

    def all_states(self) -> Iterator[tuple]:
        """Every valuation, in canonical order."""
        if self.size() > MAX_VALUATIONS:
            raise RimmpError(f"the mission has {self.size()} valuations (more than "
                             f"{MAX_VALUATIONS}); reduce the variable domains")
        return itertools.product(*self.domains)

    def as_dict(self, state: tuple) -> dict:
        return dict(zip(self.names, state))

    def from_dict(self, values: dict) -> tuple:
        try:
            return tuple(values[n] for n in self.names)
        except KeyError as e:
            raise RimmpError(f"state lacks the mission variable {e}") from None

    def show(self, state: tuple) -> str:
        """``s=1, busy=true`` — a state as the spec language writes values."""
        def val(v):
            return ("true" if v else "false") if isinstance(v, bool) else str(v)
        return ", ".join(f"{n}={val(v)}" for n, v in zip(self.names, state))

    def compile(self, f, step: bool = False) -> StatePred:
        """``f`` over one state, or over a step (s, s') with ``step`` (an effect)."""
        return compile_formula(f, self.index, step)

    def sort(self, states: Iterable[tuple]) -> list[tuple]:
        return sorted(set(states), key=self.key)


def initial_states(space: StateSpace, init) -> list[tuple]:
    """Every valuation satisfying the ``init`` predicate (all of them if None)."""
    if init is None:
        return list(space.all_states())
    pred = space.compile(init)
    return [s for s in space.all_states() if pred(s, None)]


def primed_variables(effect) -> tuple[str, ...]:
    """Names of the variables primed somewhere in ``effect`` (sorted)."""
    return tuple(sorted({n.key for n in A.walk(effect)
                         if isinstance(n, (A.Var, A.Prop)) and n.primes > 0}))


@dataclass(frozen=True)
class CompiledCommand:
    """A guarded command ready for successor enumeration."""

    name: str
    guard: StatePred
    effect: StatePred
    primed: tuple[int, ...]          # state positions the effect constrains
    domains: tuple[tuple, ...]       # their domains
    #: per primed position, s -> the values the effect may give it (None: any), or None
    pins: tuple | None = None
    #: the state positions the effect reads unprimed (None: unknown, nothing is cached)
    reads: tuple[int, ...] | None = None
    #: values of ``reads`` -> the combinations of primed values the effect allows
    _combos: dict = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def of(cls, cmd: Command, space: StateSpace, pins: bool = True) -> "CompiledCommand":
        primed = tuple(space.index[n] for n in primed_variables(cmd.effect)
                       if n in space.index)
        cands = _candidates(cmd.effect, space) if pins else {}
        read = {n.key for n in A.walk(cmd.effect) if isinstance(n, (A.Var, A.Prop))
                and not n.primes}
        reads = tuple(sorted(space.index[n] for n in read)) if read <= set(space.index) \
            else None
        return cls(cmd.name, space.compile(cmd.guard), space.compile(cmd.effect, True), primed,
                   tuple(space.domains[i] for i in primed),
                   tuple(cands.get(i) for i in primed) if cands else None, reads)

    def enabled(self, s: tuple) -> bool:
        return self.guard(s, None)

    def successors(self, s: tuple) -> list[tuple]:
        """Every s' the command may lead to from ``s`` (empty if disabled).

        The effect's verdict on (s, s') depends only on the positions it reads
        unprimed and on the primed ones, so the allowed combinations of primed
        values are computed once per valuation of ``reads`` (once in all for an
        effect that reads nothing unprimed, such as ``(a' | !a') & (b' | !b')``)."""
        if not self.guard(s, None):
            return []
        key = None if self.reads is None else tuple(s[i] for i in self.reads)
        combos = self._combos.get(key) if key is not None else None
        if combos is None:
            combos = self._allowed(s)
            if key is not None:
                self._combos[key] = combos
        out = []
        base = list(s)
        for combo in combos:
            for i, v in zip(self.primed, combo):
                base[i] = v
            out.append(tuple(base))
        return out

    def _allowed(self, s: tuple) -> list[tuple]:
        """The combinations of primed values the effect allows from ``s``."""
        out = []
        base = list(s)
        domains = self.domains
        if self.pins is not None:   # only the values the effect's equalities allow
            domains = tuple(d if pin is None or (vals := pin(s)) is None
                            else tuple(v for v in d if v in vals)
                            for d, pin in zip(domains, self.pins))
        for combo in itertools.product(*domains):
            for i, v in zip(self.primed, combo):
                base[i] = v
            if self.effect(s, tuple(base)):
                out.append(combo)
        return out


def _candidates(effect, space: StateSpace) -> dict:
    """Position -> (s -> a set holding every value the effect lets that primed variable
    take from s, or None for any): from the equalities ``x' = t`` (t unprimed), ``b'``
    and ``!b'``, intersected over conjunctions, united over disjunctions.  An over-
    approximation (if the effect holds, s'[x] is in the set), so the successors, which
    are still filtered by the whole effect, are exactly those of the full domains;
    it turns ``s' = s + 1`` over ``0..n`` from n + 1 evaluations into one."""
    def unprimed(t) -> bool:
        return not any(isinstance(n, (A.Var, A.Prop)) and n.primes for n in A.walk(t))

    def const(v):
        vals = frozenset((v,))
        return lambda s: vals

    def of(f) -> dict:
        if isinstance(f, A.Prop) and f.primes == 1 and f.key in space.index:
            return {space.index[f.key]: const(True)}
        if isinstance(f, A.Not) and isinstance(f.arg, A.Prop) and f.arg.primes == 1 \
                and f.arg.key in space.index:
            return {space.index[f.arg.key]: const(False)}
        if isinstance(f, A.Cmp) and f.op == "=":
            for x, t in ((f.left, f.right), (f.right, f.left)):
                if isinstance(x, A.Var) and x.primes == 1 and x.key in space.index \
                        and unprimed(t):
                    term = _compile_term(t, space)
                    return {space.index[x.key]: lambda s, term=term: frozenset((term(s),))}
            return {}
        if isinstance(f, A.And):
            out: dict = {}
            for part in map(of, f.args):
                for i, c in part.items():
                    out[i] = c if i not in out else \
                        (lambda s, a=out[i], b=c: a(s) & b(s))
            return out
        if isinstance(f, A.Or):
            parts = [of(a) for a in f.args]
            common = set.intersection(*(set(p) for p in parts)) if parts else set()
            return {i: (lambda s, cs=tuple(p[i] for p in parts): frozenset().union(
                        *(c(s) for c in cs))) for i in common}
        return {}
    return of(effect)


def _compile_term(t, space: StateSpace):
    """An unprimed term as a function of the state."""
    from .stateeval import _Compiler
    fn = _Compiler(space.index, True).term(t)
    return lambda s: fn(s, None)


def compile_commands(cmds: Sequence[Command], space: StateSpace) -> tuple[CompiledCommand, ...]:
    return tuple(CompiledCommand.of(c, space) for c in cmds)


def moves(cmds: Sequence[CompiledCommand], s: tuple, space: StateSpace) -> list[tuple[tuple, str]]:
    """The distinct successors of ``s`` under ``cmds`` with the first command
    (declaration order) that reaches each, sorted canonically."""
    first: dict[tuple, str] = {}
    for c in cmds:
        for s2 in c.successors(s):
            first.setdefault(s2, c.name)
    return [(s2, first[s2]) for s2 in sorted(first, key=space.key)]
