"""The mission formula as a Spot LTL string over fresh propositions p0, p1, …

Each distinct atom (a boolean variable or a comparison over mission
variables; equal up to source positions) becomes one proposition, in order of
first occurrence.  A mission state's *letter* is the truth value of every
atom in it.  This is the one seam where formulas leave our AST for the Spot
backend (STYLE.md 6): :func:`to_spot` converts, :attr:`AtomTable.atoms` maps
back.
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
    """Spot's syntax for ``f`` (fully parenthesised; iterative over deep formulas)."""
    out: list[str] = []
    stack: list = [f]
    while stack:
        n = stack.pop()
        if isinstance(n, str):
            out.append(n)
        elif isinstance(n, A.BoolConst):
            out.append("1" if n.value else "0")
        elif isinstance(n, (A.Prop, A.Cmp)):
            if any(isinstance(v, (A.Var, A.Prop)) and v.primes for v in A.walk(n)):
                raise spec_error_at(n.pos, "a mission formula reads states, not steps: "
                                           "primed variables are not allowed")
            out.append(table.name(n))
        elif isinstance(n, A.Not):
            stack.extend([")", n.arg, "!("])
        elif type(n) in _UNARY:
            stack.extend([")", n.arg, f"{_UNARY[type(n)]}("])
        elif type(n) in _BINARY:
            stack.extend(["))", n.right, f") {_BINARY[type(n)]} (", n.left, "(("])
        elif isinstance(n, (A.And, A.Or)):
            op = " & " if isinstance(n, A.And) else " | "
            parts: list = [")"]
            for k, a in enumerate(reversed(n.args)):
                parts.append(a)
                if k < len(n.args) - 1:
                    parts.append(op)
            parts.append("(")
            stack.extend(parts)
        elif isinstance(n, A.Last):
            raise spec_error_at(n.pos, "'last' marks the end of a finite trace; plays of the "
                                       "mission game are infinite")
        else:
            raise RimmpError(f"cannot translate {type(n).__name__} to Spot")
    return "".join(out)
