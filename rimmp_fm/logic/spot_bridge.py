"""Convert propositional LTL_K formulas to Spot and back (STYLE item 6: ``convert``/``back``).

:func:`to_spot` prints our AST in Spot's syntax (fully parenthesised, atomic
propositions double-quoted); :func:`from_spot` walks a ``spot.formula`` and
builds our AST.  Only the propositional fragment crosses: boolean variables
without primes, constants, the boolean connectives and X F G U R W.
``last`` is printed as ``X(0)``, which is right for Spot's LTLf reading
(``spot.from_ltlf``: ``X`` is the *weak* next there, ``X[!]`` the strong one)
and for Spot's LTL on infinite words (where ``X 0`` never holds, as our lasso
``last``).  Spot's ``M`` (strong release) comes back as ``b U (a & b)``,
``xor`` as ``!(a <-> b)`` and the strong next ``X[!] φ`` (LTLf only) as
``!X!φ``.
"""
from __future__ import annotations

from ..errors import RimmpError
from . import ast as A


def to_spot(f) -> str:
    """Spot syntax for the propositional LTL formula ``f`` (our AST)."""
    if isinstance(f, A.BoolConst):
        return "1" if f.value else "0"
    if isinstance(f, A.Prop):
        if f.primes:
            raise RimmpError(f"primed variable {f.key}' has no Spot counterpart")
        return '"' + f.key + '"'
    if isinstance(f, A.Last):
        return "(X(0))"
    if isinstance(f, A.Not):
        return f"(! {to_spot(f.arg)})"
    if isinstance(f, (A.And, A.Or)):
        op = " & " if isinstance(f, A.And) else " | "
        return "(" + op.join(to_spot(a) for a in f.args) + ")"
    for cls, op in ((A.Next, "X"), (A.Eventually, "F"), (A.Always, "G")):
        if isinstance(f, cls):
            return f"({op} {to_spot(f.arg)})"  # "X1" would be an atom named X1
    for cls, op in ((A.Implies, "->"), (A.Iff, "<->"), (A.Until, "U"),
                    (A.Release, "R"), (A.WeakUntil, "W")):
        if isinstance(f, cls):
            return f"({to_spot(f.left)} {op} {to_spot(f.right)})"
    raise RimmpError(f"{type(f).__name__} has no Spot counterpart (only propositional LTL does)")


def from_spot(g):
    """Our AST for the ``spot.formula`` ``g``."""
    import spot
    k = g.kind()
    kids = [from_spot(c) for c in g]
    if k == spot.op_tt:
        return A.TRUE
    if k == spot.op_ff:
        return A.FALSE
    if k == spot.op_ap:
        return A.Prop(g.ap_name())
    simple = {spot.op_Not: A.Not, spot.op_X: A.Next, spot.op_F: A.Eventually,
              spot.op_G: A.Always}
    binary = {spot.op_Implies: A.Implies, spot.op_Equiv: A.Iff, spot.op_U: A.Until,
              spot.op_R: A.Release, spot.op_W: A.WeakUntil}
    if k in simple:
        return simple[k](kids[0])
    if k in binary:
        return binary[k](kids[0], kids[1])
    if k == spot.op_And:
        return A.And(tuple(kids))
    if k == spot.op_Or:
        return A.Or(tuple(kids))
    if k == spot.op_Xor:
        return A.Not(A.Iff(kids[0], kids[1]))
    if k == spot.op_M:  # a M b ≡ b U (a & b)
        return A.Until(kids[1], A.And((kids[0], kids[1])))
    if len(kids) == 1 and g.to_str("spot").startswith("X[!]"):  # no op_ constant in Python
        return A.Not(A.Next(A.Not(kids[0])))
    raise RimmpError(f"Spot operator of {g.to_str('spot')!r} has no LTL_K counterpart")
