"""The mission formula as a Spot LTL string over fresh propositions p0, p1, …

Each distinct atom (a boolean variable or a comparison over mission
variables; equal up to source positions) becomes one proposition, in order of
first occurrence.  A mission state's *letter* is the truth value of every
atom in it.  This is the one seam where formulas leave our AST for the Spot
backend, so a printing change is made in one place: :func:`to_spot` converts,
:attr:`AtomTable.atoms` maps back.
"""
from __future__ import annotations

from dataclasses import dataclass

from ...errors import RimmpError, spec_error_at
from ...logic import ast as A
from ..arena import Arena

_UNARY = {A.Next: "X", A.Eventually: "F", A.Always: "G"}
_BINARY = {A.Until: "U", A.Release: "R", A.WeakUntil: "W", A.Implies: "->", A.Iff: "<->"}


@dataclass(frozen=True)
class AtomTable:
    atoms: tuple  # the distinct atoms; atoms[i] is proposition p{i}

    @classmethod
    def of(cls, formula) -> "AtomTable":
        seen: dict = {}
        for n in A.walk(formula):
            if isinstance(n, (A.Prop, A.Cmp)) and n not in seen:
                seen[n] = len(seen)
        return cls(tuple(seen))

    def name(self, atom) -> str:
        return f"p{self.atoms.index(atom)}"

    def letters(self, arena: Arena) -> list[tuple[bool, ...]]:
        """The letter (atom values) of every arena state."""
        preds = [arena.space.compile(a) for a in self.atoms]
        return [tuple(p(s, None) for p in preds) for s in arena.states]


def to_spot(f, table: AtomTable) -> str:
    """Spot's syntax for ``f`` (fully parenthesised; one fold, so deep formulas are fine)."""
    def node(n, k: tuple[str, ...]) -> str:
        if isinstance(n, A.BoolConst):
            return "1" if n.value else "0"
        if isinstance(n, (A.Prop, A.Cmp)):
            if any(isinstance(v, (A.Var, A.Prop)) and v.primes for v in A.walk(n)):
                raise spec_error_at(n.pos, "a mission formula reads states, not steps: "
                                           "primed variables are not allowed")
            return table.name(n)
        if isinstance(n, A.Not):
            return f"!({k[0]})"
        if type(n) in _UNARY:
            return f"{_UNARY[type(n)]}({k[0]})"
        if type(n) in _BINARY:
            return f"(({k[0]}) {_BINARY[type(n)]} ({k[1]}))"
        if isinstance(n, (A.And, A.Or)):
            return "(" + (" & " if isinstance(n, A.And) else " | ").join(k) + ")"
        if isinstance(n, A.Last):
            raise spec_error_at(n.pos, "'last' marks the end of a finite trace; plays of the "
                                       "mission game are infinite")
        raise RimmpError(f"cannot translate {type(n).__name__} to Spot")
    return A.fold(f, node, kids=_connective_kids)


def _connective_kids(n) -> tuple:
    """Children for :func:`to_spot`: atoms (and anything it refuses) are leaves."""
    if isinstance(n, (A.Not, A.And, A.Or)) or type(n) in _UNARY or type(n) in _BINARY:
        return A.children(n)
    return ()
