"""Discrete move semantics of missions and tasks, for the strategy checker.

Part of the trusted core (:mod:`rimmp_fm.check`).  A small Kleene
interpreter of state formulas (:func:`holds`: True, False or unknown when a
formula mentions the robot position or a variable the state lacks), the
finite domains of mission variables, the moves of guarded commands under the
frame rule (:class:`Moves`: for each state and command, every value of the
variables the effect primes; the others keep their value), and the
position-free replay of task actions (:func:`replay`, :func:`reachable`).
Independent of the encoder and of the arena builder on purpose.
"""
from __future__ import annotations

import itertools
from fractions import Fraction
from typing import Any, Callable, Iterator, Sequence

from ..logic import ast as A
from ..logic.types import BoolType, EnumType, IntType

State = dict[str, Any]
Key = tuple[tuple[str, Any], ...]


# ------------------------------------------------------------ evaluation
def _val(t: Any, s: State, s2: State | None) -> Any:
    if isinstance(t, A.Num):
        return t.value
    if isinstance(t, A.Sym):
        return t.name
    if isinstance(t, A.Var):
        src = s2 if t.primes else s
        return None if src is None or t.key not in src else src[t.key]
    if isinstance(t, A.Neg):
        v = _val(t.arg, s, s2)
        return None if v is None else -v
    left, right = _val(t.left, s, s2), _val(t.right, s, s2)
    if left is None or right is None:
        return None
    if isinstance(t, A.Add):
        return left + right
    if isinstance(t, A.Sub):
        return left - right
    return left * right


def holds(f: Any, s: State, s2: State | None = None) -> bool | None:
    """Kleene truth value of a non-temporal formula: True, False or None (unknown:
    the formula mentions the robot position or a variable not in the state)."""
    if isinstance(f, A.BoolConst):
        return f.value
    if isinstance(f, (A.Inside, A.Stay)):
        return None
    if isinstance(f, A.Prop):
        src = s2 if f.primes else s
        return None if src is None or f.key not in src else bool(src[f.key])
    if isinstance(f, A.Cmp):
        a, b = _val(f.left, s, s2), _val(f.right, s, s2)
        if a is None or b is None:
            return None
        if isinstance(a, str) or isinstance(b, str):
            return (a == b) if f.op == "=" else (a != b) if f.op == "!=" else None
        if type(a) is not int or type(b) is not int:   # ints compare exactly as they are
            a, b = Fraction(a), Fraction(b)
        return bool({"<": a < b, "<=": a <= b, "=": a == b, "!=": a != b, ">=": a >= b,
                     ">": a > b}[f.op])
    if isinstance(f, A.Not):
        v = holds(f.arg, s, s2)
        return None if v is None else not v
    if isinstance(f, (A.And, A.Or)):
        vals = [holds(a, s, s2) for a in f.args]
        dominant = isinstance(f, A.Or)   # True dominates a disjunction, False a conjunction
        if dominant in vals:
            return dominant
        return None if None in vals else not dominant
    if isinstance(f, A.Implies):
        return holds(A.Or((A.Not(f.left), f.right)), s, s2)
    if isinstance(f, A.Iff):
        a, b = holds(f.left, s, s2), holds(f.right, s, s2)
        return None if a is None or b is None else a == b
    if isinstance(f, A.In):
        return holds(A.Or(tuple(A.Cmp("=", f.term, v) for v in f.values)), s, s2)
    raise ValueError(f"not a state formula: {type(f).__name__}")


_EXACT = (int, Fraction)
_CMP: dict[str, Callable[[Any, Any], bool]] = {"<": lambda a, b: a < b, "<=": lambda a, b: a <= b, "=": lambda a, b: a == b,
        "!=": lambda a, b: a != b, ">=": lambda a, b: a >= b, ">": lambda a, b: a > b}


def _term_fn(t: Any) -> Any:
    """:func:`_val` of ``t`` as a closure over (s, s2), built once."""
    if isinstance(t, (A.Num, A.Sym)):
        c: Any = t.value if isinstance(t, A.Num) else t.name
        if isinstance(c, Fraction) and c.denominator == 1:
            c = int(c)   # the same number (compared exactly below), cheaper to compare
        return lambda s, s2: c
    if isinstance(t, A.Var):
        key, primed = t.key, bool(t.primes)

        def var(s: State, s2: State | None) -> Any:
            src = s2 if primed else s
            return None if src is None or key not in src else src[key]
        return var
    if isinstance(t, A.Neg):
        arg = _term_fn(t.arg)

        def neg(s: State, s2: State | None) -> Any:
            v = arg(s, s2)
            return None if v is None else -v
        return neg
    left, right = _term_fn(t.left), _term_fn(t.right)
    op: Callable[[Any, Any], Any] = (lambda a, b: a + b) if isinstance(t, A.Add) else \
        (lambda a, b: a - b) if isinstance(t, A.Sub) else (lambda a, b: a * b)

    def arith(s: State, s2: State | None) -> Any:
        a, b = left(s, s2), right(s, s2)
        return None if a is None or b is None else op(a, b)
    return arith


def compile_holds(f: Any) -> Callable[..., bool | None]:
    """:func:`holds` of ``f`` as a closure ``(s, s2) -> True | False | None``, built
    once: the same Kleene semantics, node for node (a conjunction stops at its first
    False and a disjunction at its first True, which :func:`holds` returns too;
    ``tests/mission/games`` compares both on random formulas).  Unlike
    :func:`holds`, a node it cannot evaluate raises when compiled."""
    if isinstance(f, A.BoolConst):
        c = f.value
        return lambda s, s2=None: c
    if isinstance(f, (A.Inside, A.Stay)):
        return lambda s, s2=None: None
    if isinstance(f, A.Prop):
        key, primed = f.key, bool(f.primes)

        def prop(s: State, s2: State | None = None) -> bool | None:
            src = s2 if primed else s
            return None if src is None or key not in src else bool(src[key])
        return prop
    if isinstance(f, A.Cmp):
        left, right, name, cmp = _term_fn(f.left), _term_fn(f.right), f.op, _CMP[f.op]

        def compare(s: State, s2: State | None = None) -> bool | None:
            a, b = left(s, s2), right(s, s2)
            if a is None or b is None:
                return None
            if isinstance(a, str) or isinstance(b, str):
                return (a == b) if name == "=" else (a != b) if name == "!=" else None
            if type(a) in _EXACT and type(b) in _EXACT:   # Python compares these exactly
                return cmp(a, b)
            return cmp(Fraction(a), Fraction(b))
        return compare
    if isinstance(f, A.Not):
        arg = compile_holds(f.arg)

        def not_(s: State, s2: State | None = None) -> bool | None:
            v = arg(s, s2)
            return None if v is None else not v
        return not_
    if isinstance(f, (A.And, A.Or, A.Implies, A.In)):
        if isinstance(f, A.Implies):
            parts, dominant = [compile_holds(A.Not(f.left)), compile_holds(f.right)], True
        elif isinstance(f, A.In):
            parts, dominant = [compile_holds(A.Cmp("=", f.term, v)) for v in f.values], True
        else:
            parts, dominant = [compile_holds(a) for a in f.args], isinstance(f, A.Or)

        def junction(s: State, s2: State | None = None) -> bool | None:
            unknown = False
            for p in parts:
                v = p(s, s2)
                if v is dominant:
                    return dominant
                if v is None:
                    unknown = True
            return None if unknown else not dominant
        return junction
    if isinstance(f, A.Iff):
        left, right = compile_holds(f.left), compile_holds(f.right)

        def iff(s: State, s2: State | None = None) -> bool | None:
            a, b = left(s, s2), right(s, s2)
            return None if a is None or b is None else a == b
        return iff
    raise ValueError(f"not a state formula: {type(f).__name__}")


def _domain(t: Any) -> list[Any]:
    if isinstance(t, BoolType):
        return [False, True]
    if isinstance(t, IntType) and t.lo is not None and t.hi is not None:
        return list(range(t.lo, t.hi + 1))
    if isinstance(t, EnumType):
        return list(t.values)
    raise ValueError(f"not a finite type: {t}")


def _in_domain(v: Any, dom: list[Any]) -> bool:
    """``v`` is one of ``dom``'s values *with its type* (``True in [0, 1]`` is no proof)."""
    if type(v) is int and dom and type(dom[0]) is int and type(dom[-1]) is int:
        return dom[0] <= v <= dom[-1]      # an integer domain is the whole range lo..hi
    return any(type(v) is type(d) and v == d for d in dom)


def _primed(f: Any) -> set[str]:
    return {n.key for n in A.walk(f) if isinstance(n, (A.Var, A.Prop)) and n.primes}


class Moves:
    """Brute-force move semantics under the frame rule: from ``s``, a command may
    change only the variables its effect primes, so the successors are ``s``
    with those variables set to every combination of their domains' values for
    which the effect holds (linear in the number of states, not quadratic)."""

    def __init__(self, variables: Sequence[Any]):
        self.names = [v.name for v in variables]
        self.domains = {v.name: _domain(v.type) for v in variables}
        self._primed: dict[int, tuple[Any, list[str]]] = {}
        self._cache: dict[tuple[int, Key], set[Key]] = {}
        self._fns: dict[int, tuple[Any, Any]] = {}
        self._read: dict[int, tuple[Any, tuple[str, ...] | None]] = {}   # keeps cmd alive
        self._allowed: dict[tuple[int, tuple[Any, ...]], list[tuple[Any, ...]]] = {}

    def _holds(self, f: Any) -> Any:
        """:func:`compile_holds` of ``f``, once per formula object."""
        if id(f) not in self._fns:
            self._fns[id(f)] = (f, compile_holds(f))   # keeps f alive: ids stay unique
        return self._fns[id(f)][1]

    @property
    def all(self) -> list[State]:
        """Every valuation of the mission variables (for ``init``)."""
        return [dict(zip(self.names, vals))
                for vals in itertools.product(*(self.domains[n] for n in self.names))]

    def primed(self, cmd: Any) -> list[str]:
        if id(cmd) not in self._primed:
            self._primed[id(cmd)] = (cmd, [n for n in self.names if n in _primed(cmd.effect)])
        return self._primed[id(cmd)][1]

    def legal(self, cmd: Any, s: State, s2: State) -> bool:
        primed = set(self.primed(cmd))
        return (self._holds(cmd.guard)(s) is True and self._holds(cmd.effect)(s, s2) is True
                and all(s[n] == s2[n] for n in self.names if n not in primed))

    def command_successors(self, cmd: Any, s: State) -> Iterator[State]:
        """Every s2 with ``legal(cmd, s, s2)``, enumerating only the primed variables.

        The effect's verdict depends only on the variables it reads unprimed and
        on the primed ones (the frame rule fixes the rest), so the allowed primed
        values are enumerated once per valuation of the variables it reads."""
        if self._holds(cmd.guard)(s) is not True:
            return
        primed = self.primed(cmd)
        reads = self._reads(cmd)
        key = (id(cmd), tuple(s.get(n) for n in reads)) if reads is not None else None
        allowed = self._allowed.get(key) if key is not None else None
        if allowed is None:
            effect = self._holds(cmd.effect)
            allowed = [vals for vals in itertools.product(*(self.domains[n] for n in primed))
                       if effect(s, {**s, **dict(zip(primed, vals))}) is True]
            if key is not None:
                self._allowed[key] = allowed
        for vals in allowed:
            yield {**s, **dict(zip(primed, vals))}

    def _reads(self, cmd: Any) -> tuple[str, ...] | None:
        """The mission variables ``cmd``'s effect reads unprimed (None if it names
        anything else: then nothing is shared between states)."""
        if id(cmd) not in self._read:
            names = {n.key for n in A.walk(cmd.effect)
                     if isinstance(n, (A.Var, A.Prop)) and not n.primes}
            self._read[id(cmd)] = (cmd, tuple(sorted(names))
                                   if names <= set(self.names) else None)
        return self._read[id(cmd)][1]

    def successors(self, cmds: Sequence[Any], s: State) -> set[Key]:
        key = (id(cmds), _key(s))
        if key not in self._cache:
            self._cache[key] = {_key(s2) for c in cmds for s2 in self.command_successors(c, s)}
        return self._cache[key]


def _key(s: State) -> Key:
    return tuple(sorted(s.items()))


def _step(act: Any, layer: set[Key], domains: dict[str, list[Any]], names: Sequence[str]
          ) -> set[Key]:
    """The keys one action leads to from the keys in ``layer`` (discrete semantics,
    position atoms unknown, so only a definite False rules a step out)."""
    primed = sorted(_primed(act.eff) & set(names))
    nxt = set()
    for k in layer:
        cur = dict(k)
        if holds(act.pre, cur) is False:
            continue
        for vals in itertools.product(*(domains[n] for n in primed)):
            s2 = {**cur, **dict(zip(primed, vals))}
            if holds(act.eff, cur, s2) is not False:
                nxt.add(_key(s2))
    return nxt


def replay(task: Any, actions: Sequence[str], s: State, t: State, names: Sequence[str]) -> bool:
    """Can the action sequence lead from s to t in the task's discrete semantics?"""
    by_name = {a.name: a for a in task.actions}
    domains = {v.name: _domain(v.type) for v in task.variables}
    layer = {_key(s)}
    for name in actions:
        act = by_name.get(name)
        if act is None:
            return False
        layer = _step(act, layer, domains, names)
    return _key(t) in layer


def reachable(task: Any, s: State, k_max: int | None, names: Sequence[str]) -> set[Key]:
    """Keys of every valuation some sequence of at most ``k_max`` actions may reach
    from ``s`` in the task's discrete semantics (an over-approximation of ITMP)."""
    domains = {v.name: _domain(v.type) for v in task.variables}
    seen = {_key(s)}
    frontier = set(seen)
    depth = 0
    while frontier and (k_max is None or depth < k_max):
        depth += 1
        frontier = {k for act in task.actions
                    for k in _step(act, frontier, domains, names)} - seen
        seen |= frontier
    return seen


__all__ = ["State", "Key", "holds", "compile_holds", "Moves", "replay", "reachable"]
