"""The trusted core's own printer from the formula AST to Spot's LTL syntax.

Independent on purpose: the strategy checker must not share the printer that
the game backends use (:mod:`rimmp_fm.logic.spot_bridge`,
:mod:`rimmp_fm.mission.games`), so that a printing bug there cannot hide a
wrong strategy here.  Every state atom (a boolean variable or a comparison)
becomes one double-quoted Spot proposition whose name is this module's own
text of the atom; :func:`spot_text` returns the formula text and the atoms by
name, and the checker evaluates each atom in each state itself.  Iterative
(an explicit stack), so formulas of any depth print.
"""
from __future__ import annotations

from fractions import Fraction
from typing import Any

from ..lang.model import Mission
from ..logic import ast as A

_UNARY = {A.Not: "!", A.Next: "X", A.Eventually: "F", A.Always: "G"}
_BINARY = {A.Until: "U", A.Release: "R", A.WeakUntil: "W", A.Implies: "->", A.Iff: "<->"}
_TERM_OPS = {A.Add: "+", A.Sub: "-", A.Mul: "*"}


def term_text(t: A.Term) -> str:
    """A term as fully parenthesised text (names carry their primes)."""
    done: dict[int, str] = {}
    stack: list[tuple[Any, bool]] = [(t, False)]
    while stack:
        n, ready = stack.pop()
        if isinstance(n, A.Num):
            done[id(n)] = str(Fraction(n.value))
        elif isinstance(n, A.Sym):
            done[id(n)] = n.name
        elif isinstance(n, A.Var):
            done[id(n)] = n.key + "'" * n.primes
        elif isinstance(n, A.Neg):
            if not ready:
                stack += [(n, True), (n.arg, False)]
            else:
                done[id(n)] = f"-({done[id(n.arg)]})"
        elif type(n) in _TERM_OPS:
            if not ready:
                stack += [(n, True), (n.left, False), (n.right, False)]
            else:
                done[id(n)] = f"({done[id(n.left)]} {_TERM_OPS[type(n)]} {done[id(n.right)]})"
        else:
            raise ValueError(f"not a term: {type(n).__name__}")
    return done[id(t)]


def atom_text(f: A.Prop | A.Cmp) -> str:
    if isinstance(f, A.Prop):
        return f.key + "'" * f.primes
    return f"{term_text(f.left)} {f.op} {term_text(f.right)}"


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def spot_text(f: A.Formula) -> tuple[str, dict[str, A.Formula]]:
    """(Spot formula text, {proposition name: atom}) of an LTL formula over state atoms.

    ``x in {a, b}`` is printed as the disjunction of its equalities; ``last``,
    ``inside`` and ``stay`` have no meaning over mission states and are refused
    (ValueError)."""
    atoms: dict[str, A.Formula] = {}
    done: dict[int, str] = {}
    stack: list[tuple[Any, bool]] = [(f, False)]
    while stack:
        n, ready = stack.pop()
        if id(n) in done:
            continue
        if isinstance(n, A.BoolConst):
            done[id(n)] = "true" if n.value else "false"
        elif isinstance(n, (A.Prop, A.Cmp)):
            name = atom_text(n)
            atoms[name] = n
            done[id(n)] = _quote(name)
        elif isinstance(n, A.In):
            parts = []
            for v in n.values:
                eq = A.Cmp("=", n.term, v)
                name = atom_text(eq)
                atoms[name] = eq
                parts.append(_quote(name))
            done[id(n)] = "(" + " | ".join(parts) + ")" if parts else "false"
        elif type(n) in _UNARY:
            if not ready:
                stack += [(n, True), (n.arg, False)]
            else:
                done[id(n)] = f"{_UNARY[type(n)]}({done[id(n.arg)]})"
        elif type(n) in _BINARY:
            if not ready:
                stack += [(n, True), (n.left, False), (n.right, False)]
            else:
                done[id(n)] = f"({done[id(n.left)]}) {_BINARY[type(n)]} ({done[id(n.right)]})"
        elif isinstance(n, (A.And, A.Or)):
            if not ready:
                stack.append((n, True))
                stack += [(a, False) for a in n.args]
            else:
                op = " & " if isinstance(n, A.And) else " | "
                parts = [f"({done[id(a)]})" for a in n.args]
                done[id(n)] = ("(" + op.join(parts) + ")" if parts
                               else "true" if isinstance(n, A.And) else "false")
        else:
            raise ValueError(f"cannot check {type(n).__name__} with Spot")
    return done[id(f)], atoms


def mission_objective(mission: Mission) -> A.Formula:
    """The mission objective ``assume -> guarantee`` (DESIGN.md "Mission game"),
    built here rather than taken from the game layer."""
    g = mission.guarantee.formula
    return g if mission.assume is None else A.Implies(mission.assume.formula, g)


__all__ = ["spot_text", "atom_text", "term_text", "mission_objective"]
