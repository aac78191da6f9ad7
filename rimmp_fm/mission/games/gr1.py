"""The GR(1) fragment of mission formulas, with monitors for F and response.

A mission ``A -> G`` is accepted when A and G are conjunctions of *parts*
over state predicates p, q (no temporal operators):

=====================  ==========================================
``p``                  holds in the initial state
``G p``                safety
``G F p``              recurrence (GR(1) justice)
``F p``                via a latching monitor ``seen``: GF seen
``G (p -> F q)``       via a monitor ``pend`` (a request pending): GF !pend
=====================  ==========================================

(``G`` distributes over ``&``, and a guarantee ``B -> C`` adds B to the
assumptions.)  Everything else (``F G p``, ``U``, ``X``, nested operators) is
refused with a :class:`~rimmp_fm.RimmpError` naming the offending part.

Exactness (not just soundness) matters because both backends must agree on
realizability.  In LTL, ``A -> G`` also holds when the *system* violates a
safety assumption, and a guarantee violation is excused by any later
assumption violation.  So the init/safety parts become two latching monitors:
``ok`` (the assumptions' init and safety parts held so far) and ``bad`` (some
guarantee init/safety part failed so far), and with a_i, b_j the recurrence
predicates (after the monitor reductions)::

    (∧ GF a_i ∧ G ok) -> (G ¬bad ∧ ∧ GF b_j)  ≡  ∧ GF a_i -> ∧ GF (¬ok ∨ (¬bad ∧ b_j))

because ¬ok and bad latch (with no b_j the right side is GF (¬ok ∨ ¬bad)).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ...errors import RimmpError
from ...logic import ast as A
from ...logic.printer import to_str


@dataclass(frozen=True)
class Live:
    """A liveness part: kind "GF" (G F p), "F" (F p) or "resp" (G (p -> F q))."""

    kind: str
    p: A.Formula
    q: A.Formula | None = None


@dataclass
class Side:
    init: list = field(default_factory=list)
    safety: list = field(default_factory=list)
    live: list = field(default_factory=list)


@dataclass
class GR1Objective:
    assume: Side
    guarantee: Side


def _state(f) -> bool:
    return not A.is_temporal(f)


def _refuse(f, why: str):
    raise RimmpError(f"the tulip game backend takes GR(1) missions only; '{to_str(f)}' {why} "
                     "(use --game spot for full LTL)")


def _parts(f, side: Side) -> None:
    if isinstance(f, A.And):
        for a in f.args:
            _parts(a, side)
    elif isinstance(f, A.BoolConst) and f.value:
        return
    elif _state(f):
        side.init.append(f)
    elif isinstance(f, A.Always):
        _always(f.arg, side, f)
    elif isinstance(f, A.Eventually) and _state(f.arg):
        side.live.append(Live("F", f.arg))
    else:
        _refuse(f, "is not of the form p, G p, G F p, F p or G (p -> F q)")


def _always(g, side: Side, whole) -> None:
    if isinstance(g, A.And):
        for a in g.args:
            _always(a, side, whole)
    elif _state(g):
        side.safety.append(g)
    elif isinstance(g, A.Eventually) and _state(g.arg):
        side.live.append(Live("GF", g.arg))
    elif isinstance(g, A.Implies) and _state(g.left) and isinstance(g.right, A.Eventually) \
            and _state(g.right.arg):
        side.live.append(Live("resp", g.left, g.right.arg))
    elif isinstance(g, A.Always):
        _always(g.arg, side, whole)
    else:
        _refuse(whole, "is not of the form G p, G F p or G (p -> F q)")


def gr1_objective(formula: A.Formula) -> GR1Objective:
    """Split the mission ``formula`` into GR(1) parts, or raise RimmpError."""
    assume, guarantee = Side(), Side()
    f = formula
    while isinstance(f, A.Implies):
        _parts(f.left, assume)
        f = f.right
    _parts(f, guarantee)
    return GR1Objective(assume, guarantee)
