"""φ_safe(W, CB) (seed Eq. (2)) and φ_T(v0, vf) (seed Eq. (3)) as LTL_K formulas.

Both are built as AST formulas (:mod:`rimmp_fm.logic.ast`) and kept as *named
groups* ``(name, formula, origin)`` whose conjunction is the ITMP query (seed
Alg. 2); ``origin`` is the spec :class:`~rimmp_fm.errors.SourcePos` a group
comes from, so an unsat core names spec lines.

The task-level groups (workspace, C-obstacles, action range, every action's
pre and eff) do not depend on the source and target valuations; they are built
once per (spec, task) by :func:`task_encoding` and cached.  The
per-query groups (start, init, source, goal, target, return, require) come
from :func:`condition_groups`.

Step semantics (DESIGN.md "Task language", "Safety"): step k → k+1 executes the
action selected by the integer variable ``a`` (1..|A|); the final instant K
executes none (``!last``); a non-motion variable not primed anywhere in an
action's eff keeps its value (frame rule); ``stay`` is px' = px ∧ py' = py and
``inside(r)`` is the robot centre in the closed region r.  Under the finite
semantics ``px'`` at K is px at K, so the obstacle clause at K asks p^[K]
itself to be strictly outside.
"""
from __future__ import annotations

import numbers
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from typing import Any, Mapping

from ..errors import RimmpError, SourcePos
from ..geometry import HalfPlane, HPolytope, grow, shrink
from ..lang.model import PX, PY, Area, Robot, Spec, Task
from ..lang.session import Session, default_session
from ..logic import ast as A
from ..logic.types import REAL, BoolType, EnumType, IntType, Type

Group = tuple[str, A.Formula, Any]  # (name, formula, origin)


# ------------------------------------------------------------------ atoms
def lin_term(h: tuple[Fraction, Fraction], primes: int = 0) -> A.Term:
    """The term hx·px + hy·py (``primes`` next operators on both)."""
    parts: list[A.Term] = []
    for coef, name in zip(h, (PX, PY)):
        if coef == 0:
            continue
        v = A.Var(name, primes)
        parts.append(v if coef == 1 else A.Neg(v) if coef == -1 else
                     A.Mul(A.Num(Fraction(coef)), v))
    if not parts:
        return A.Num(Fraction(0))
    out = parts[0]
    for p in parts[1:]:
        out = A.Add(out, p)
    return out


def halfplane_atom(hp: HalfPlane, primes: int = 0, pos: SourcePos | None = None) -> A.Cmp:
    """h·p <= c (h·p < c if strict) as a comparison atom."""
    return A.Cmp("<" if hp.strict else "<=", lin_term(hp.h, primes), A.Num(hp.c), pos=pos)


def outside_atom(hp: HalfPlane, primes: int = 0, pos: SourcePos | None = None) -> A.Cmp:
    """The strict outer side of the closed facet h·p <= c: h·p > c."""
    return A.Cmp(">=" if hp.strict else ">", lin_term(hp.h, primes), A.Num(hp.c), pos=pos)


def point_eq(p: tuple[Fraction, Fraction], primes: int = 0,
             pos: SourcePos | None = None) -> A.Formula:
    return A.conj(A.Cmp("=", A.Var(PX, primes), A.Num(Fraction(p[0])), pos=pos),
                  A.Cmp("=", A.Var(PY, primes), A.Num(Fraction(p[1])), pos=pos))


def stay_formula(pos: SourcePos | None = None) -> A.Formula:
    """stay ≡ px' = px ∧ py' = py."""
    return A.conj(A.Cmp("=", A.Var(PX, 1), A.Var(PX), pos=pos),
                  A.Cmp("=", A.Var(PY, 1), A.Var(PY), pos=pos))


# ------------------------------------------------------------- expansion
_UNARY = (A.Not, A.Next, A.Eventually, A.Always)
_BINARY = (A.Implies, A.Iff, A.Until, A.Release, A.WeakUntil)


def _fkids(n) -> tuple:
    """Children for :func:`expand`: the connectives' operands (atoms and terms are leaves)."""
    return A.children(n) if isinstance(n, (A.And, A.Or) + _UNARY + _BINARY) else ()


def expand(f: A.Formula, regions: Mapping[str, Area]) -> A.Formula:
    """``f`` with ``inside(r)`` replaced by the closed half-planes of region r
    (the robot centre inside) and ``stay`` by px' = px ∧ py' = py.

    One :func:`~rimmp_fm.logic.ast.fold` (no recursion limit on deep formulas,
    a shared subformula expanded once)."""
    return A.fold(f, lambda n, kids: _rebuild(n, kids, regions), kids=_fkids)


def _rebuild(n, kids, regions) -> A.Formula:
    if isinstance(n, A.Inside):
        area = regions.get(n.region)
        if area is None:
            raise RimmpError(f"inside({n.region}): no region of that name")
        return A.conj(*(halfplane_atom(hp, pos=n.pos) for hp in area.polygon.halfplanes))
    if isinstance(n, A.Stay):
        return stay_formula(n.pos)
    if isinstance(n, (A.In, A.Quant)):
        raise RimmpError("internal: spec-level sugar left in a grounded formula")
    return A.rebuild(n, kids) if kids else n


def primed_vars(f: A.Formula) -> set[str]:
    """Variables that occur primed in ``f`` (after ``stay`` is expanded)."""
    return {n.key for n in A.walk(f) if isinstance(n, (A.Var, A.Prop)) and n.primes > 0}


def keep(name: str, ty: Type) -> A.Formula:
    """x' = x for the frame rule."""
    if isinstance(ty, BoolType):
        return A.Iff(A.Prop(name, 1), A.Prop(name))
    return A.Cmp("=", A.Var(name, 1), A.Var(name))


def value_atom(name: str, ty: Type, value, pos: SourcePos | None = None) -> A.Formula:
    """``name = value`` for a task variable (enum values as str)."""
    if isinstance(ty, BoolType):
        if not isinstance(value, bool):
            raise RimmpError(f"variable '{name}' is boolean; got {value!r}")
        return A.Prop(name, pos=pos) if value else A.Not(A.Prop(name), pos=pos)
    if isinstance(ty, EnumType):
        if value not in ty.values:
            raise RimmpError(f"'{value}' is not a value of '{name}' ({', '.join(ty.values)})")
        return A.Cmp("=", A.Var(name), A.Sym(value), pos=pos)
    if not isinstance(value, (numbers.Rational, Decimal)) or isinstance(value, bool) \
            or (isinstance(value, Decimal) and not value.is_finite()):
        raise RimmpError(f"variable '{name}' is numeric: give an int or Fraction, not {value!r}")
    v = Fraction(value)
    out_of_range = ty.lo is not None and not ty.lo <= v <= ty.hi \
        if isinstance(ty, IntType) else False
    if isinstance(ty, IntType) and (v.denominator != 1 or out_of_range):
        raise RimmpError(f"{value} is not a value of '{name}' ({ty})")
    return A.Cmp("=", A.Var(name), A.Num(v), pos=pos)


def valuation(vals: Mapping[str, Any], types: Mapping[str, Type]) -> A.Formula:
    """The conjunction of ``name = value`` over a partial assignment."""
    if not isinstance(vals, Mapping):
        raise RimmpError(f"a valuation maps task variable names to values, not {vals!r}")
    out = []
    for name, value in vals.items():
        if name not in types:
            raise RimmpError(f"unknown task variable '{name}' (known: {', '.join(types)})")
        out.append(value_atom(name, types[name], value))
    return A.conj(*out)


# ----------------------------------------------------------- task level
@dataclass(frozen=True)
class TaskEncoding:
    """The (source, target)-independent part of φ_safe ∧ φ_T for one task."""

    task: Task
    robot: Robot
    start: tuple[Fraction, Fraction]
    action_var: str                      # the variable a of Eq. (3)
    actions: tuple[str, ...]             # action i + 1 is actions[i]
    types: dict[str, Type]               # px, py, a and the task variables
    workspace: HPolytope                 # W shrunk by the radius
    cobstacles: tuple[tuple[str, HPolytope], ...]   # CB_i = B_i grown by the radius
    regions: dict[str, Area]
    groups: tuple[Group, ...]


def _action_var(task: Task) -> str:
    taken = {v.name for v in task.variables}
    name = "a"
    while name in taken:
        name += "_"
    return name


def phi_safe(workspace: HPolytope, cobstacles, origins) -> list[Group]:
    """Seed Eq. (2): G(∧ w_i) and, per C-obstacle, G(∨_j (b_j ∧ b_j')), where
    w_i are the shrunk workspace facets and b_j the strict outer side of facet j."""
    out: list[Group] = [("workspace", A.Always(A.conj(*(halfplane_atom(hp) for hp in
                                                         workspace.halfplanes))), origins[0])]
    for (name, cb), origin in zip(cobstacles, origins[1:]):
        out.append((f"obstacle {name}", A.Always(A.disj(*(
            A.conj(outside_atom(hp), outside_atom(hp, 1)) for hp in cb.halfplanes))), origin))
    return out


def phi_actions(task: Task, av: str, types: Mapping[str, Type], regions) -> list[Group]:
    """The action part of seed Eq. (3): G(1 <= a <= |A|) and, per action i,
    G((a = i ∧ !last) → pre_i) and G((a = i ∧ !last) → eff_i ∧ frame_i).
    With no action, G last: no step can be taken (only K = 0)."""
    n = len(task.actions)
    rng = A.Always(A.conj(A.Cmp("<=", A.Num(Fraction(1)), A.Var(av)),
                          A.Cmp("<=", A.Var(av), A.Num(Fraction(n))))) if n else \
        A.Always(A.Last())  # no action: no step, but the empty plan (K = 0) stands
    out: list[Group] = [("actions", rng, task.pos)]
    frame_vars = [(v.name, v.type) for v in task.variables]  # px, py are not in the frame
    for i, act in enumerate(task.actions, start=1):
        sel = A.conj(A.Cmp("=", A.Var(av), A.Num(Fraction(i))), A.Not(A.Last()))
        pre = expand(act.pre, regions)
        eff = expand(act.eff, regions)
        primed = primed_vars(eff)
        frame = [keep(name, ty) for name, ty in frame_vars if name not in primed]
        out.append((f"pre {act.name}", A.Always(A.Implies(sel, pre)),
                    act.pre.pos or act.pos))
        out.append((f"eff {act.name}", A.Always(A.Implies(sel, A.conj(eff, *frame))),
                    act.eff.pos or act.pos))
    return out


def build_task_encoding(spec: Spec, task: Task) -> TaskEncoding:
    """φ_safe and the action part of φ_T for ``task`` (seed Eq. (2), (3))."""
    robot = spec.robot(task.robot)
    if spec.workspace is None:
        raise RimmpError("the spec has no workspace: nothing to plan in")
    if robot.start is None:
        raise RimmpError(f"robot '{robot.name}' has no start pose")
    r = robot.radius or Fraction(0)
    ws = shrink(spec.workspace.polygon, r)
    cbs = tuple((o.name, grow(o.polygon, r)) for o in spec.obstacles)
    regions = {a.name: a for a in spec.regions}
    av = _action_var(task)
    # a task without actions still has a (never selected) a in 1..1: an empty
    # domain would make even the empty plan at K = 0 unsat
    types: dict[str, Type] = {PX: REAL, PY: REAL, av: IntType(1, max(1, len(task.actions))),
                              **task.var_types()}
    groups = phi_safe(ws, cbs, [spec.workspace.pos] + [o.pos for o in spec.obstacles])
    groups += phi_actions(task, av, types, regions)
    return TaskEncoding(task, robot, (robot.start[0], robot.start[1]), av,
                        tuple(a.name for a in task.actions), types, ws, cbs, regions,
                        tuple(groups))


def task_encoding(spec: Spec, task: Task, session: Session | None = None) -> TaskEncoding:
    """:func:`build_task_encoding`, cached per (spec object, task name) by ``session``
    (:class:`~rimmp_fm.lang.session.Session`; default: the shared one)."""
    return (session or default_session()).derived(
        spec, ("task_encoding", task.name), lambda: build_task_encoding(spec, task))


# ---------------------------------------------------------- per query
def condition_groups(enc: TaskEncoding, problem=None, source: Mapping | None = None,
                     target: Mapping | None = None) -> list[Group]:
    """v0 and vf of seed Eq. (3), plus the problem's ``require`` constraints.

    start: p^[0] = robot start; init / source at instant 0; goal / target as
    G(last → …); with ``source`` or ``target`` given the robot also returns to
    its start pose (the mission layer's task plans, DESIGN.md "Mission game")."""
    types = {k: t for k, t in enc.types.items() if k != enc.action_var}
    rpos = enc.robot.pos
    out: list[Group] = [("start", point_eq(enc.start), rpos)]
    if problem is not None and problem.init is not None:
        out.append(("init", expand(problem.init.formula, enc.regions), problem.init.pos))
    if source:
        out.append(("source", valuation(source, types), None))
    if problem is not None and problem.goal is not None:
        out.append(("goal", A.Always(A.Implies(A.Last(), expand(problem.goal.formula,
                                                                  enc.regions))),
                    problem.goal.pos))
    if target:
        out.append(("target", A.Always(A.Implies(A.Last(), valuation(target, types))), None))
    if source is not None or target is not None:
        out.append(("return", A.Always(A.Implies(A.Last(), point_eq(enc.start))), rpos))
    if problem is not None:
        for i, c in enumerate(problem.require, start=1):
            out.append((f"require {i}", expand(c.formula, enc.regions), c.pos))
    return out


__all__ = ["Group", "TaskEncoding", "task_encoding", "build_task_encoding", "condition_groups",
           "phi_safe", "phi_actions", "expand", "halfplane_atom", "outside_atom", "lin_term",
           "valuation", "primed_vars"]
