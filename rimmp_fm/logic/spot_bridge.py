"""Convert propositional LTL_K formulas to Spot and back, at this one seam (``convert``/``back``).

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

from typing import Any

from ..errors import RimmpError
from . import ast as A


def to_spot(f: A.Node) -> str:
    """Spot syntax for the propositional LTL formula ``f`` (our AST).

    One :func:`~rimmp_fm.logic.ast.fold`, so a formula thousands of levels deep is fine;
    the empty conjunction is ``1`` and the empty disjunction ``0``.
    """
    return A.fold(f, _spot_node, kids=_spot_kids)


def _spot_kids(f: A.Node) -> tuple[A.Node, ...]:
    _check_spot_node(f)  # refuse before descending, so the outermost bad node is named
    return A.children(f)


_Ops = tuple[tuple[type[A.Node], str], ...]
_UNARY_SPOT: _Ops = ((A.Next, "X"), (A.Eventually, "F"), (A.Always, "G"))
_BINARY_SPOT: _Ops = ((A.Implies, "->"), (A.Iff, "<->"), (A.Until, "U"), (A.Release, "R"),
                (A.WeakUntil, "W"))


def _check_spot_node(f: A.Node) -> None:
    if isinstance(f, A.Prop) and f.primes:
        raise RimmpError(f"primed variable {f.key}' has no Spot counterpart")
    if not isinstance(f, (A.BoolConst, A.Prop, A.Last, A.Not, A.And, A.Or)
                      + tuple(c for c, _ in _UNARY_SPOT + _BINARY_SPOT)):
        raise RimmpError(f"{type(f).__name__} has no Spot counterpart "
                         "(only propositional LTL does)")


def _spot_node(f: A.Node, args: tuple[str, ...]) -> str:
    if isinstance(f, A.BoolConst):
        return "1" if f.value else "0"
    if isinstance(f, A.Prop):
        return '"' + f.key + '"'
    if isinstance(f, A.Last):
        return "(X(0))"
    if isinstance(f, A.Not):
        return f"(! {args[0]})"
    if isinstance(f, (A.And, A.Or)):
        if not args:
            return "1" if isinstance(f, A.And) else "0"
        op = " & " if isinstance(f, A.And) else " | "
        return "(" + op.join(args) + ")"
    for cls, op in _UNARY_SPOT:
        if isinstance(f, cls):
            return f"({op} {args[0]})"  # "X1" would be an atom named X1
    for cls, op in _BINARY_SPOT:
        if isinstance(f, cls):
            return f"({args[0]} {op} {args[1]})"
    raise AssertionError(type(f).__name__)  # _check_spot_node lets nothing else through


def from_spot(g: Any) -> A.Node:
    """Our AST for the ``spot.formula`` ``g`` (one fold over Spot's DAG, like :func:`to_spot`)."""
    import spot
    return A.fold(g, lambda n, kids: _from_spot_node(spot, n, kids), kids=lambda n: tuple(n))


def _from_spot_node(spot: Any, g: Any, kids: tuple[Any, ...]) -> A.Node:
    k = g.kind()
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
    if k == getattr(spot, "op_strong_X", None) or (
            len(kids) == 1 and g.to_str("spot").startswith("X[!]")):
        return A.Not(A.Next(A.Not(kids[0])))
    raise RimmpError(f"Spot operator of {g.to_str('spot')!r} has no LTL_K counterpart")
