"""Independent re-check of a task-and-motion plan ξ^K = ⟨T, Y, P⟩ (seed Theorem 1,
Def. "Valid Task Plan", Eq. (2), Eq. (3)).  Part of the trusted core
(:mod:`rimmp_fm.check`).

Shares no code with the encoder or the formula builders of
:mod:`rimmp_fm.tmp.formulas`: the geometry is recomputed here from the model's
polygon vertices with exact Fractions, and the robot disc is checked against
the *true* Euclidean offset (no norm bound): a facet n·p <= c keeps the disc of
radius r inside iff c - n·p >= r‖n‖, decided exactly by comparing squares.
Only the task formulas (pre, eff, init, goal, require) are evaluated with the
reference semantics :func:`rimmp_fm.logic.semantics.evaluate`, after this module's own
expansion of ``inside(r)`` and ``stay``.

What is checked (every failure is listed, with its step):
waypoints in the workspace shrunk by the radius; each segment p^k → p^(k+1)
inside its tunnel P^k; each tunnel inside the shrunk workspace and separated
from every obstacle by one of its half-planes with a margin >= r; consecutive
tunnels share p^(k+1); each step's action exists, its pre and eff hold and the
frame rule holds; init, goal, source, target (with the return to the start
pose) and every ``require`` hold under the finite semantics; values are in
their variables' domains.  A checker returns, it never raises, so every failure
of a plan is reported, not only the first.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Mapping, Sequence

from ..errors import SourcePos
from ..status import CheckFailure

from ..lang.model import PX, PY, Problem, Spec
from ..logic import ast as A
from ..logic.semantics import evaluate
from ..logic.types import BoolType, EnumType, IntType


@dataclass(frozen=True)
class Failure(CheckFailure):
    """A :class:`~rimmp_fm.status.CheckFailure` of the plan checker: ``code`` is the
    part of the check (shape, state, motion, action, condition, malformed),
    ``where`` "step k" (or empty for the plan as a whole), ``step`` that k."""

    step: int | None = None

    @property
    def reason(self) -> str:
        return self.detail


@dataclass
class CheckResult:
    failures: list[Failure] = field(default_factory=list)
    part: str = field(default="plan", repr=False)      # the code of the next failures

    @property
    def ok(self) -> bool:
        return not self.failures

    def fail(self, step: int | None, reason: str) -> None:
        where = f"step {step}" if step is not None else ""
        self.failures.append(Failure(self.part, where, reason, step))

    def __str__(self) -> str:
        return "plan ok" if self.ok else "; ".join(map(str, self.failures))


# ------------------------------------------------------------ geometry
Point = tuple[Fraction, Fraction]
HalfPlane = tuple[Fraction, Fraction, Fraction, bool]   # (hx, hy, c, strict)


def _edges(vertices: Sequence[Any]) -> list[tuple[Fraction, Fraction, Fraction]]:
    """(nx, ny, c) with interior n·p <= c for each edge, whatever the orientation."""
    vs = [(Fraction(x), Fraction(y)) for x, y in vertices]
    area2 = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(vs, vs[1:] + vs[:1]))
    sign = 1 if area2 > 0 else -1
    out = []
    for a, b in zip(vs, vs[1:] + vs[:1]):
        nx, ny = sign * (b[1] - a[1]), sign * (a[0] - b[0])
        out.append((nx, ny, nx * a[0] + ny * a[1]))
    return out


def _margin_at_least(d: Fraction, r: Fraction, nx: Fraction, ny: Fraction, strict: bool) -> bool:
    """d >= r‖n‖ (d > r‖n‖ if strict), exactly."""
    rhs = r * r * (nx * nx + ny * ny)
    if strict:
        return d > 0 and d * d > rhs
    return d >= 0 and d * d >= rhs


def _as_hp(x: Any) -> HalfPlane:
    """(hx, hy, c, strict) from a HalfPlane-like object or [hx, hy, c, op]."""
    if hasattr(x, "h"):
        return Fraction(x.h[0]), Fraction(x.h[1]), Fraction(x.c), bool(x.strict)
    hx, hy, c, op = x
    if op not in ("<", "<="):
        raise ValueError(f"half-plane operator must be '<' or '<=', got {op!r}")
    return Fraction(hx), Fraction(hy), Fraction(c), op == "<"


def _in_hp(hp: HalfPlane, p: Point) -> bool:
    v = hp[0] * p[0] + hp[1] * p[1]
    return bool(v < hp[2]) if hp[3] else bool(v <= hp[2])


# ------------------------------------------------------------ formulas
def _inside_atoms(vertices: Sequence[Any], pos: SourcePos | None) -> A.Formula:
    return A.And(tuple(A.Cmp("<=", A.Add(A.Mul(A.Num(nx), A.Var(PX)), A.Mul(A.Num(ny), A.Var(PY))),
                             A.Num(c), pos=pos) for nx, ny, c in _edges(vertices)))


def _ground(f: A.Formula, regions: Mapping[str, Sequence[Any]]) -> A.Formula:
    """``f`` with inside(r) and stay expanded (iterative, post-order, memoised by node).

    Its own walk on purpose, not :func:`rimmp_fm.logic.ast.transform`: the encoder
    expands the same atoms through that fold (``tmp.formulas``), and the checker
    must not share the code whose result it re-checks."""
    done: dict[int, Any] = {}
    stack: list[tuple[Any, bool]] = [(f, False)]
    while stack:
        n, ready = stack.pop()
        kids = [getattr(n, k) for k in ("arg", "left", "right") if hasattr(n, k)] \
            if not isinstance(n, A.Cmp) else []
        if isinstance(n, (A.And, A.Or)):
            kids = list(n.args)
        if kids and not ready:
            stack.append((n, True))
            stack.extend((c, False) for c in kids)
            continue
        if isinstance(n, A.Inside):
            out = _inside_atoms(regions[n.region], n.pos)
        elif isinstance(n, A.Stay):
            out = A.And((A.Cmp("=", A.Var(PX, 1), A.Var(PX)), A.Cmp("=", A.Var(PY, 1), A.Var(PY))))
        elif isinstance(n, (A.And, A.Or)):
            out = dataclasses.replace(n, args=tuple(done[id(c)] for c in n.args))
        elif kids:
            out = dataclasses.replace(n, **{k: done[id(getattr(n, k))] for k in
                                            ("arg", "left", "right") if hasattr(n, k)})
        else:
            out = n
        done[id(n)] = out
    out_f: A.Formula = done[id(f)]
    return out_f


def _in_domain(ty: Any, v: Any) -> bool:
    if isinstance(ty, BoolType):
        return isinstance(v, bool)
    if isinstance(ty, EnumType):
        return isinstance(v, str) and v in ty.values
    if isinstance(v, (bool, str, float)):
        return False
    if isinstance(ty, IntType):
        return Fraction(v).denominator == 1 and (ty.lo is None or ty.lo <= v <= ty.hi)
    return True


# ------------------------------------------------------------ the checker
def check_plan(spec: Spec, plan: Any, problem: "Problem | str | None" = None,
               source: Mapping[str, Any] | None = None,
               target: Mapping[str, Any] | None = None,
               task: str | None = None) -> CheckResult:
    """Re-check ``plan`` (``.actions``, ``.waypoints``, ``.tunnels``, ``.states``;
    ``.task`` names the task if neither ``problem`` nor ``task`` does)."""
    res = CheckResult()
    try:
        _Checker(spec, plan, problem, source, target, task, res).run()
    except Exception as e:  # a checker returns: a malformed plan is a failure too
        res.part = "malformed"
        res.fail(None, f"plan could not be checked: {type(e).__name__}: {e}")
    return res


class _Checker:
    def __init__(self, spec: Spec, plan: Any, problem: "Problem | str | None",
                 source: Mapping[str, Any] | None, target: Mapping[str, Any] | None,
                 task: str | None, res: CheckResult):
        if isinstance(problem, str):
            problem = spec.problem(problem)
        self.spec, self.problem, self.res = spec, problem, res
        self.source, self.target = source, target
        tname = problem.task if problem is not None else (task or plan.task)
        self.task = spec.task(tname)
        self.robot = spec.robot(self.task.robot)
        self.r = Fraction(self.robot.radius or 0)
        self.regions: dict[str, Any] = {str(a.name): a.polygon.vertices for a in spec.regions}
        self.actions = list(plan.actions)
        self.points = [(Fraction(x), Fraction(y)) for x, y in plan.waypoints]
        self.tunnels = [[_as_hp(hp) for hp in (t.halfplanes if hasattr(t, "halfplanes") else t)]
                        for t in plan.tunnels]
        self.states = [dict(s) for s in plan.states]

    def fail(self, step: int | None, reason: str) -> None:
        self.res.fail(step, reason)

    def run(self) -> None:
        K = len(self.actions)
        self.res.part = "shape"
        if len(self.points) != K + 1 or len(self.states) != K + 1 or len(self.tunnels) != K:
            self.fail(None, f"{K} actions need {K + 1} waypoints, {K + 1} states and {K} tunnels "
                            f"(got {len(self.points)}, {len(self.states)}, {len(self.tunnels)})")
            return
        for part, check in (("state", self.check_states), ("motion", self.check_motion),
                            ("action", self.check_actions), ("condition", self.check_conditions)):
            self.res.part = part
            check()

    # ---------------------------------------------------------- states
    def check_states(self) -> None:
        types = self.task.var_types()
        for k, (s, p) in enumerate(zip(self.states, self.points)):
            if (s.get(PX), s.get(PY)) != p:
                self.fail(k, f"state has position ({s.get(PX)}, {s.get(PY)}) but waypoint {p}")
            for name, ty in types.items():
                if name not in s:
                    self.fail(k, f"state has no value for '{name}'")
                elif not _in_domain(ty, s[name]):
                    self.fail(k, f"value {s[name]!r} of '{name}' is not in its domain {ty}")

    # ---------------------------------------------------------- motion, Eq. (2)
    def check_motion(self) -> None:
        if self.spec.workspace is None:
            self.fail(None, "the spec has no workspace")
            return
        ws = _edges(self.spec.workspace.polygon.vertices)
        obstacles = [(o.name, o.polygon.vertices) for o in self.spec.obstacles]
        for k, p in enumerate(self.points):
            for nx, ny, c in ws:
                if not _margin_at_least(c - nx * p[0] - ny * p[1], self.r, nx, ny, False):
                    self.fail(k, f"waypoint {_pt(p)} is not in the workspace shrunk by the "
                                 f"radius {self.r}")
                    break
        for k, tun in enumerate(self.tunnels):
            seg = (self.points[k], self.points[k + 1])
            for q in seg:
                if not all(_in_hp(hp, q) for hp in tun):
                    self.fail(k, f"segment point {_pt(q)} is not inside tunnel {k}")
            for nx, ny, c in ws:
                if not any(_implies_facet(hp, nx, ny, c, self.r) for hp in tun):
                    self.fail(k, f"tunnel {k} is not bounded by the shrunk workspace facet "
                                 f"{nx}*px + {ny}*py <= {c} - r*|n|")
            for name, verts in obstacles:
                if not any(_separates(hp, verts, self.r) for hp in tun):
                    self.fail(k, f"tunnel {k} has no half-plane that keeps the robot disc off "
                                 f"obstacle {name}")
        for k in range(len(self.tunnels) - 1):
            w = self.points[k + 1]
            if not (all(_in_hp(hp, w) for hp in self.tunnels[k])
                    and all(_in_hp(hp, w) for hp in self.tunnels[k + 1])):
                self.fail(k, f"tunnels {k} and {k + 1} do not share the witness p^{k + 1} = "
                             f"{_pt(w)}")

    # ---------------------------------------------------------- actions, Eq. (3)
    def check_actions(self) -> None:
        by_name = {a.name: a for a in self.task.actions}
        frame = [v.name for v in self.task.variables]
        for k, name in enumerate(self.actions):
            act = by_name.get(name)
            if act is None:
                self.fail(k, f"'{name}' is not an action of task '{self.task.name}'")
                continue
            s0, s1 = self.states[k], self.states[k + 1]
            pre, eff = _ground(act.pre, self.regions), _ground(act.eff, self.regions)
            if not evaluate(pre, [s0], "finite"):
                self.fail(k, f"the precondition of {name} does not hold")
            if not evaluate(eff, [s0, s1], "finite"):
                self.fail(k, f"the effect of {name} does not hold")
            primed = {n.key for n in A.walk(eff) if isinstance(n, (A.Var, A.Prop)) and n.primes}
            for v in frame:
                if v not in primed and s0.get(v) != s1.get(v):
                    self.fail(k, f"frame rule: {name} does not change '{v}' but it goes "
                                 f"from {s0.get(v)!r} to {s1.get(v)!r}")

    # ---------------------------------------------------------- v0, vf, require
    def check_conditions(self) -> None:
        K = len(self.actions)
        if self.robot.start is None:
            self.fail(0, f"robot {self.robot.name} has no start pose")
            return
        start = (Fraction(self.robot.start[0]), Fraction(self.robot.start[1]))
        if self.points[0] != start:
            self.fail(0, f"the plan starts at {_pt(self.points[0])}, not at the start {_pt(start)}")
        if (self.source is not None or self.target is not None) and self.points[K] != start:
            self.fail(K, f"the plan ends at {_pt(self.points[K])}, not back at the start "
                         f"{_pt(start)}")
        for what, vals, k in (("source", self.source, 0), ("target", self.target, K)):
            for name, v in (vals or {}).items():
                if self.states[k].get(name) != v:
                    self.fail(k, f"{what}: '{name}' is {self.states[k].get(name)!r}, not {v!r}")
        p = self.problem
        if p is None:
            return
        if p.init is not None and not evaluate(_ground(p.init.formula, self.regions),
                                               self.states[:1], "finite"):
            self.fail(0, "the problem's init does not hold")
        if p.goal is not None and not evaluate(_ground(p.goal.formula, self.regions),
                                               self.states[K:], "finite"):
            self.fail(K, "the problem's goal does not hold at the last instant")
        for i, c in enumerate(p.require, start=1):
            if not evaluate(_ground(c.formula, self.regions), self.states, "finite"):
                where = f" (line {c.pos.line})" if c.pos else ""
                self.fail(None, f"require {i}{where} does not hold on the plan")


def _implies_facet(hp: HalfPlane, nx: Fraction, ny: Fraction, c: Fraction, r: Fraction
                   ) -> bool:
    """hp (h·p op c') implies n·p <= c - r‖n‖: h = λn with λ > 0 and c'/λ <= c - r‖n‖."""
    hx, hy, hc, _ = hp
    if hx * ny != hy * nx:
        return False
    lam = hx / nx if nx != 0 else hy / ny
    return lam > 0 and _margin_at_least(c - hc / lam, r, nx, ny, False)


def _separates(hp: HalfPlane, vertices: Sequence[Any], r: Fraction) -> bool:
    """Every point of hp is farther than r from the obstacle: h·q - c >= r‖h‖ for
    every vertex q (strictly if hp is closed)."""
    hx, hy, c, strict = hp
    if hx == 0 and hy == 0:
        return False
    return all(_margin_at_least(hx * Fraction(q[0]) + hy * Fraction(q[1]) - c, r, hx, hy,
                                not strict) for q in vertices)


def _pt(p: Point) -> str:
    return f"({p[0]}, {p[1]})"


__all__ = ["check_plan", "CheckResult", "Failure"]
