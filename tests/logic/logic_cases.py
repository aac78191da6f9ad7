"""Shared material of the logic and solver tests: random formulas and traces, a ground-truth table.

``EXAMPLES`` (one table the tests share, so they agree on the ground truth) lists
formulas with their status at a bound under each semantics and, where useful, traces that must (good) or must not
(bad) satisfy them; the evaluator tests and the backend conformance suite
both read it.
"""
from __future__ import annotations

import itertools
import random
from dataclasses import dataclass, field
from fractions import Fraction as F

from rimmp_fm.logic import ast as A
from rimmp_fm.logic.types import EnumType, IntType

ATOMS = ("a", "b", "c")


# ------------------------------------------------------------ random formulas
def random_formula(rng: random.Random, atoms=ATOMS, size: int = 6, last: bool = True):
    """A random propositional LTL_K formula (our AST) with about ``size`` operators."""
    if size <= 0:
        r = rng.random()
        if r < 0.08:
            return A.BoolConst(rng.random() < 0.5)
        if last and r < 0.16:
            return A.Last()
        return A.Prop(rng.choice(atoms))
    op = rng.choice(["not", "and", "or", "imp", "iff", "X", "F", "G", "U", "R", "W",
                     "U", "X"])
    if op in ("not", "X", "F", "G"):
        arg = random_formula(rng, atoms, size - 1, last)
        return {"not": A.Not, "X": A.Next, "F": A.Eventually, "G": A.Always}[op](arg)
    left = rng.randint(0, size - 1)
    l = random_formula(rng, atoms, left, last)
    r = random_formula(rng, atoms, size - 1 - left, last)
    if op == "and":
        return A.And((l, r))
    if op == "or":
        return A.Or((l, r))
    return {"imp": A.Implies, "iff": A.Iff, "U": A.Until, "R": A.Release,
            "W": A.WeakUntil}[op](l, r)


def random_trace(rng: random.Random, n_states: int, atoms=ATOMS) -> list[dict]:
    return [{a: rng.random() < 0.5 for a in atoms} for _ in range(n_states)]


def all_traces(n_states: int, atoms=ATOMS):
    """Every boolean trace of ``n_states`` states over ``atoms``."""
    for bits in itertools.product((False, True), repeat=n_states * len(atoms)):
        it = iter(bits)
        yield [{a: next(it) for a in atoms} for _ in range(n_states)]


# ------------------------------------------------------------ Spot words
def state_str(state: dict, atoms=ATOMS) -> str:
    return " & ".join(a if state[a] else "!" + a for a in atoms)


def lasso_word(trace, atoms=ATOMS) -> str:
    """Spot's word for s0 … s(K-1) (sK)^ω."""
    prefix = "".join(state_str(s, atoms) + "; " for s in trace[:-1])
    return f"{prefix}cycle{{{state_str(trace[-1], atoms)}}}"


def ltlf_word(trace, atoms=ATOMS, alive: str = "alive") -> str:
    """Spot's encoding of a finite word for ``spot.from_ltlf``: alive on 0..K, then dead."""
    prefix = "".join(f"{alive} & {state_str(s, atoms)}; " for s in trace)
    return prefix + "cycle{!" + alive + " & " + " & ".join("!" + a for a in atoms) + "}"


# ------------------------------------------------------------ ground truth
COLOR = EnumType("Color", ("red", "green", "blue"))


@dataclass(frozen=True)
class Example:
    """``formula`` at bound ``k``: status per semantics, good and bad traces (length k+1)."""

    name: str
    formula: str
    k: int
    finite: str
    lasso: str
    types: dict = field(default_factory=dict)
    good: tuple = ()   # (semantics or "both", trace)
    bad: tuple = ()


EXAMPLES = [
    Example("weak next at the end", "X false", 0, "sat", "unsat"),
    Example("last only at K", "X last", 1, "sat", "unsat"),
    Example("last not before K", "last", 1, "unsat", "unsat"),
    Example("strong next needs a successor", "!X !a", 0, "unsat", "sat",
            good=(("lasso", [{"a": True}]),), bad=(("finite", [{"a": True}]),)),
    Example("G F on the loop", "G F a & G F !a", 2, "unsat", "unsat"),
    Example("until needs its goal", "a U b", 2, "sat", "sat",
            good=(("both", [{"a": True, "b": False}, {"a": False, "b": True},
                            {"a": False, "b": False}]),),
            bad=(("both", [{"a": True, "b": False}] * 3),)),
    Example("release holds without a releaser", "a R b", 1, "sat", "sat",
            good=(("both", [{"a": False, "b": True}] * 2),)),
    Example("weak until holds forever", "G a & (a W false)", 1, "sat", "sat"),
    Example("strict increase is impossible at K (finite clamp)", "G (x' > x)", 2,
            "unsat", "unsat"),
    Example("increase until the last instant", "G (last | x' > x) & x = 0 & F x >= 3", 2,
            "sat", "unsat"),
    Example("reals are dense", "x = 0 & x' > x & x' < 1/1000 & X x > 0", 1, "sat", "sat",
            good=(("both", [{"x": F(0)}, {"x": F(1, 2000)}]),),
            bad=(("both", [{"x": F(0)}, {"x": F(1, 1000)}]),)),
    Example("integers are not dense", "n = 0 & n' > n & n' < 1", 1, "unsat", "unsat",
            types={"n": "int"}),
    Example("integer steps", "n = 0 & G (n' = n + 2 | last) & F n = 4", 2, "sat", "unsat",
            types={"n": "int"},
            good=(("finite", [{"n": 0}, {"n": 2}, {"n": 4}]),)),
    Example("x'' clamps at K", "x = 1 & x'' = 2", 0, "unsat", "unsat"),
    Example("x'' reaches K", "x = 1 & x'' = 2 & X x = 7", 2, "sat", "sat",
            good=(("both", [{"x": F(1)}, {"x": F(7)}, {"x": F(2)}]),),
            bad=(("both", [{"x": F(1)}, {"x": F(7)}, {"x": F(7)}]),)),
    Example("x'' at K-1 is x at K", "x'' = 2 & X x = 7", 1, "unsat", "unsat"),
    Example("x'' at K is x at K", "X (x'' = x + 1)", 1, "unsat", "unsat"),
    Example("strict vs non-strict", "x <= 1 & x >= 1 & !(x = 1)", 0, "unsat", "unsat"),
    Example("strict bound", "x < 1 & x > 0", 0, "sat", "sat"),
    Example("disequality", "x != y & x <= y & y <= x", 0, "unsat", "unsat"),
    Example("mixed int and real", "n = 1 & x > n & 2 * x < 3 & G (x' = x & n' = n)", 1,
            "sat", "sat", types={"n": "int"}),
    Example("fractional coefficients on ints", "n / 2 + m / 3 = 1 & n >= 0 & m > 0", 0,
            "sat", "sat", types={"n": "int", "m": "int"},
            good=(("both", [{"n": 0, "m": 3}]),), bad=(("both", [{"n": 2, "m": 0}]),)),
    Example("no positive solution", "n / 2 + m / 3 = 1 & n > 0 & m > 0", 0,
            "unsat", "unsat", types={"n": "int", "m": "int"}),
    Example("bounded int domain", "G (n' = n + 1 | last) & n = 2", 2, "unsat", "unsat",
            types={"n": IntType(0, 3)}),
    Example("bounded int domain fits", "G (n' = n + 1 | last) & n = 1", 2, "sat", "unsat",
            types={"n": IntType(0, 3)}),
    Example("enumerations", "c = red & X c = blue & G (c != green)", 1, "sat", "sat",
            types={"c": COLOR},
            good=(("both", [{"c": "red"}, {"c": "blue"}]),),
            bad=(("both", [{"c": "red"}, {"c": "green"}]),)),
    Example("enumeration variables compared", "c = red & X (d = c & d != blue)", 1,
            "sat", "sat", types={"c": COLOR, "d": COLOR}),
    Example("enumeration primes", "G (c' = c) & c = red & F c = blue", 2, "unsat", "unsat",
            types={"c": COLOR}),
    Example("primed boolean", "b & G (last | (b' <-> !b)) & F (!b & last)", 1, "sat", "unsat",
            good=(("finite", [{"b": True}, {"b": False}]),)),
    Example("counting on the loop", "x = 0 & G (x' = x + 1 | x' = x) & F x = 2", 2,
            "sat", "sat"),
    Example("primed boolean clamps", "b & (b' <-> !b)", 0, "unsat", "unsat"),
]


def holds_somewhere(formula, k: int, semantics: str, evaluate, atoms=ATOMS) -> bool:
    """Brute force: does some boolean trace of k+1 states satisfy ``formula``?"""
    return any(evaluate(formula, t, semantics) for t in all_traces(k + 1, atoms))
