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
import math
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


def edges(vertices: Sequence[Any]) -> list[tuple[Fraction, Fraction, Fraction]]:
    """(nx, ny, c) with interior n·p <= c for each edge, whatever the orientation (the
    plan checker's and the unsat encoder's, :mod:`.unsat_encode`).  A repeated vertex
    gives no half-plane: n = 0 would hold everywhere and "separate" anything."""
    vs = [(Fraction(x), Fraction(y)) for x, y in vertices]
    area2 = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(vs, vs[1:] + vs[:1]))
    sign = 1 if area2 > 0 else -1
    out = []
    for a, b in zip(vs, vs[1:] + vs[:1]):
        nx, ny = sign * (b[1] - a[1]), sign * (a[0] - b[0])
        if nx or ny:
            out.append((nx, ny, nx * a[0] + ny * a[1]))
    return out


def _frac(x: Any) -> Fraction:
    """``Fraction(x)``, and ``x`` itself when it is one (Fractions are immutable)."""
    return x if type(x) is Fraction else Fraction(x)


def _as_hp(x: Any) -> HalfPlane:
    """(hx, hy, c, strict) from a HalfPlane-like object or [hx, hy, c, op]."""
    if hasattr(x, "h"):
        return _frac(x.h[0]), _frac(x.h[1]), _frac(x.c), bool(x.strict)
    hx, hy, c, op = x
    if op not in ("<", "<="):
        raise ValueError(f"half-plane operator must be '<' or '<=', got {op!r}")
    return Fraction(hx), Fraction(hy), Fraction(c), op == "<"


# ------------------------------------------------------------ formulas
def _inside_atoms(vertices: Sequence[Any], pos: SourcePos | None) -> A.Formula:
    return A.And(tuple(A.Cmp("<=", A.Add(A.Mul(A.Num(nx), A.Var(PX)), A.Mul(A.Num(ny), A.Var(PY))),
                             A.Num(c), pos=pos) for nx, ny, c in edges(vertices)))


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


# ------------------------------------------------------------ shared work
#: an action's grounded pre and eff, the variables each reads, the variables eff primes
Grounded = tuple[A.Formula, A.Formula, tuple[str, ...], tuple[str, ...], set[str]]

class CheckCache:
    """What repeated checks of plans over one spec may share, exactly.

    The motion part of the check (Eq. (2): waypoints, segments, tunnels, the
    robot disc against the workspace and every obstacle) is a function of the
    radius, the waypoints and the tunnels alone; many plans of a mission graph
    share them (a plan carried to another pair of its problem class keeps its
    waypoints and tunnels and changes only the discrete states and actions).
    So its failures are kept by that exact key (numerators and denominators) and
    replayed; waypoints and tunnels given as one and the same tuple object are
    parsed once.  The discrete
    part (states, actions, frame rule, conditions) is checked on every call;
    what is shared there is the grounded pre/eff of each action, and the truth
    value of a pre or eff at a step, kept by the values (and their types) of
    exactly the variables that formula reads, which is all it depends on.
    A cache belongs to one spec object (checked on use).
    """

    def __init__(self, spec: Spec):
        self.spec = spec
        self.motion: dict[tuple[Any, ...], tuple[tuple[int | None, str], ...]] = {}
        #: id of an immutable (tuple) waypoint or tunnel list -> (that object, parsed, key)
        self.shared: dict[int, tuple[Any, Any, tuple[Any, ...]]] = {}
        self.grounded: dict[tuple[str, str], Grounded] = {}
        self.truth: dict[tuple[Any, ...], bool] = {}
        self.hits = 0   # motion checks answered from the cache


# ------------------------------------------------------------ the checker
def check_plan(spec: Spec, plan: Any, problem: "Problem | str | None" = None,
               source: Mapping[str, Any] | None = None,
               target: Mapping[str, Any] | None = None,
               task: str | None = None, cache: CheckCache | None = None) -> CheckResult:
    """Re-check ``plan`` (``.actions``, ``.waypoints``, ``.tunnels``, ``.states``;
    ``.task`` names the task if neither ``problem`` nor ``task`` does).
    ``cache``: a :class:`CheckCache` of ``spec`` shared by several checks (the
    verdict is the same with or without it; a cache of another spec is not used)."""
    res = CheckResult()
    if cache is not None and cache.spec is not spec:
        cache = None
    try:
        _Checker(spec, plan, problem, source, target, task, res, cache).run()
    except Exception as e:  # a checker returns: a malformed plan is a failure too
        res.part = "malformed"
        res.fail(None, f"plan could not be checked: {type(e).__name__}: {e}")
    return res


class _Checker:
    def __init__(self, spec: Spec, plan: Any, problem: "Problem | str | None",
                 source: Mapping[str, Any] | None, target: Mapping[str, Any] | None,
                 task: str | None, res: CheckResult, cache: CheckCache | None = None):
        self.cache = cache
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
        self.points, self.points_key = _shared(cache, plan.waypoints, _parse_points)
        self.tunnels, self.tunnels_key = _shared(cache, plan.tunnels, _parse_tunnels)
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
        for part, check in (("state", self.check_states), ("motion", self.cached_motion),
                            ("action", self.check_actions), ("condition", self.check_conditions)):
            self.res.part = part
            check()

    def cached_motion(self) -> None:
        """:meth:`check_motion`, or its failures replayed from the cache (same key: same
        radius, waypoints and tunnels, exactly)."""
        if self.cache is None:
            self.check_motion()
            return
        key = (self.r.numerator, self.r.denominator, self.points_key, self.tunnels_key)
        got = self.cache.motion.get(key)
        if got is None:
            before = len(self.res.failures)
            self.check_motion()
            got = self.cache.motion[key] = tuple((f.step, f.detail)
                                                 for f in self.res.failures[before:])
            return
        self.cache.hits += 1
        for step, reason in got:
            self.fail(step, reason)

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
        """Eq. (2) in integers: every point, facet and half-plane is brought once to a
        common denominator (:func:`_int_point`, :func:`_int_row`), and each test is the
        sign of an integer expression, equivalent to the Fraction one (both sides are
        scaled by the same positive factors).  Each membership of a waypoint in a
        tunnel is decided once and used by both the segment and the witness test."""
        if self.spec.workspace is None:
            self.fail(None, "the spec has no workspace")
            return
        ws = edges(self.spec.workspace.polygon.vertices)
        ws_int = [_int_row(nx, ny, c) for nx, ny, c in ws]
        obstacles = [(o.name, [_int_point(Fraction(x), Fraction(y)) for x, y in o.polygon.vertices])
                     for o in self.spec.obstacles]
        rn, rd = self.r.numerator, self.r.denominator
        pts = [_int_point(x, y) for x, y in self.points]
        for k, (p, q) in enumerate(zip(self.points, pts)):
            for row in ws_int:
                if not _keeps_disc(row, q, rn, rd):
                    self.fail(k, f"waypoint {_pt(p)} is not in the workspace shrunk by the "
                                 f"radius {self.r}")
                    break
        # inside[k] = (p^k in P^k, p^(k+1) in P^k)
        inside: list[tuple[bool, bool]] = []
        for k, tun in enumerate(self.tunnels):
            rows = [_int_row(hx, hy, c) + (strict,) for hx, hy, c, strict in tun]
            here = (all(_in_row(row, pts[k]) for row in rows),
                    all(_in_row(row, pts[k + 1]) for row in rows))
            inside.append(here)
            for i, ok in zip((k, k + 1), here):
                if not ok:
                    self.fail(k, f"segment point {_pt(self.points[i])} is not inside tunnel {k}")
            for (nx, ny, c), facet in zip(ws, ws_int):
                if not any(_implies_row(row, facet, rn, rd) for row in rows):
                    self.fail(k, f"tunnel {k} is not bounded by the shrunk workspace facet "
                                 f"{nx}*px + {ny}*py <= {c} - r*|n|")
            for j, (name, verts) in enumerate(obstacles):
                # any half-plane of the tunnel will do; the one at the place where a
                # tunnel built by ITMP puts the j-th obstacle's side is tried first
                # (the order of the search cannot change its answer)
                first = len(rows) - len(obstacles) + j
                order = [rows[first]] + rows if 0 <= first < len(rows) else rows
                if not any(_separates(row, verts, rn, rd) for row in order):
                    self.fail(k, f"tunnel {k} has no half-plane that keeps the robot disc off "
                                 f"obstacle {name}")
        for k in range(len(self.tunnels) - 1):
            if not (inside[k][1] and inside[k + 1][0]):
                self.fail(k, f"tunnels {k} and {k + 1} do not share the witness p^{k + 1} = "
                             f"{_pt(self.points[k + 1])}")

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
            pre, eff, reads_pre, reads_eff, primed = self.grounded(act)
            if not self.holds(("pre", self.task.name, name), pre, reads_pre, [s0]):
                self.fail(k, f"the precondition of {name} does not hold")
            if not self.holds(("eff", self.task.name, name), eff, reads_eff, [s0, s1]):
                self.fail(k, f"the effect of {name} does not hold")
            for v in frame:
                if v not in primed and s0.get(v) != s1.get(v):
                    self.fail(k, f"frame rule: {name} does not change '{v}' but it goes "
                                 f"from {s0.get(v)!r} to {s1.get(v)!r}")

    def grounded(self, act: Any) -> Grounded:
        """(pre, eff) with inside/stay expanded, the variables each reads, and the
        variables eff primes."""
        key = (self.task.name, act.name)
        got = self.cache.grounded.get(key) if self.cache is not None else None
        if got is None:
            pre, eff = _ground(act.pre, self.regions), _ground(act.eff, self.regions)
            got = (pre, eff, _reads(pre), _reads(eff),
                   {n.key for n in A.walk(eff) if isinstance(n, (A.Var, A.Prop)) and n.primes})
            if self.cache is not None:
                self.cache.grounded[key] = got
        return got

    def holds(self, what: tuple[str, str, str], f: A.Formula, reads: tuple[str, ...],
              trace: list[dict[str, Any]]) -> bool:
        """``trace`` ⊨ ``f`` (finite semantics); with a cache, kept by the exact values
        (with their types: True is not 1) of the variables ``f`` reads."""
        if self.cache is None:
            return evaluate(f, trace, "finite")
        # every state of the trace: the evaluator computes each node at every position
        key = (what,) + tuple((name,) + tuple(_atom(st.get(name, _MISSING)) for st in trace)
                              for name in reads)
        got = self.cache.truth.get(key)
        if got is None:   # a missing variable raises here, as without the cache
            got = self.cache.truth[key] = evaluate(f, trace, "finite")
        return got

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


_MISSING = object()


def _reads(f: A.Formula) -> tuple[str, ...]:
    """The variables whose values the evaluation of ``f`` reads (primed or not)."""
    return tuple(sorted({n.key for n in A.walk(f) if isinstance(n, (A.Var, A.Prop))}))


def _atom(v: Any) -> tuple[Any, ...]:
    """A value as part of a cache key: its type and value (True is not 1), a Fraction
    as its numerator and denominator (hashing those is cheap, a Fraction's is not)."""
    return (Fraction, v.numerator, v.denominator) if type(v) is Fraction else (type(v), v)


def _frac_key(x: Fraction) -> tuple[int, int]:
    return x.numerator, x.denominator


def _parse_points(raw: Sequence[Any]) -> tuple[list[Point], tuple[Any, ...]]:
    pts = [(_frac(x), _frac(y)) for x, y in raw]
    return pts, tuple(_frac_key(x) + _frac_key(y) for x, y in pts)


def _parse_tunnels(raw: Sequence[Any]) -> tuple[list[list[HalfPlane]], tuple[Any, ...]]:
    tuns = [[_as_hp(hp) for hp in (t.halfplanes if hasattr(t, "halfplanes") else t)]
            for t in raw]
    return tuns, tuple(tuple(_frac_key(a) + _frac_key(b) + _frac_key(c) + (strict,)
                             for a, b, c, strict in t) for t in tuns)


def _shared(cache: "CheckCache | None", raw: Any, parse: Any) -> tuple[Any, Any]:
    """``parse(raw)``: the exact values and their key.  With a cache, a raw tuple (which
    cannot change) that is the very object parsed before gives that parse again."""
    if cache is None or type(raw) is not tuple:
        value, key = parse(raw)
        return value, key
    hit = cache.shared.get(id(raw))
    if hit is None or hit[0] is not raw:
        value, key = parse(raw)
        hit = (raw, value, key)
        cache.shared[id(raw)] = hit
    return list(hit[1]), hit[2]


#: a point (X, Y, D) with D > 0: the point (X/D, Y/D)
IntPoint = tuple[int, int, int]
#: a facet or half-plane (Hx, Hy, C) in integers: h·p <= c scaled by a positive factor
IntRow = tuple[int, int, int]


def _int_point(x: Fraction, y: Fraction) -> IntPoint:
    """(x, y) over its least common denominator."""
    d = math.lcm(x.denominator, y.denominator)
    return x.numerator * (d // x.denominator), y.numerator * (d // y.denominator), d


def _int_row(hx: Fraction, hy: Fraction, c: Fraction) -> IntRow:
    """(hx, hy, c) times the least common denominator L > 0 of the three (the set
    h·p <= c, or h·p < c, is the same; distances scale by L on both sides)."""
    m = math.lcm(hx.denominator, hy.denominator, c.denominator)
    return (hx.numerator * (m // hx.denominator), hy.numerator * (m // hy.denominator),
            c.numerator * (m // c.denominator))


def _in_row(row: tuple[int, int, int, bool], p: IntPoint) -> bool:
    """h·p < c (h·p <= c if closed): D·L·(h·p - c) = Hx·X + Hy·Y - C·D, D·L > 0."""
    hx, hy, c, strict = row
    x, y, d = p
    v = hx * x + hy * y - c * d
    return v < 0 if strict else v <= 0


def _keeps_disc(facet: IntRow, p: IntPoint, rn: int, rd: int) -> bool:
    """c - n·p >= r‖n‖ (the disc of radius r = rn/rd at p inside n·p <= c), exactly:
    with e = D·L·(c - n·p), e >= 0 and e²·rd² >= D²·rn²·‖L·n‖²."""
    nx, ny, c = facet
    x, y, d = p
    e = c * d - nx * x - ny * y
    return e >= 0 and e * e * rd * rd >= d * d * rn * rn * (nx * nx + ny * ny)


def _implies_row(row: tuple[int, int, int, bool], facet: IntRow, rn: int, rd: int) -> bool:
    """hp (h·p op c') implies n·p <= c - r‖n‖: h = λn with λ > 0 and c'/λ <= c - r‖n‖.

    In the integer forms (each scaled by its own positive factor, which changes λ by a
    positive factor and both sides of the margin alike): with λ = a/b (a = Hx, b = Nx,
    or the y parts when Nx = 0), the margin C - C'/λ >= r‖N‖ times |a| > 0 is
    e = sign(a)·(C·a - C'·b) >= |a|·r‖N‖, compared by squares."""
    hx, hy, hc, _ = row
    nx, ny, c = facet
    if hx * ny != hy * nx:
        return False
    a, b = (hx, nx) if nx != 0 else (hy, ny)
    if b == 0 or a * b <= 0:   # n = 0 is no facet; λ <= 0 is the other side
        return False
    e = c * a - hc * b
    if a < 0:
        e, a = -e, -a
    return e >= 0 and e * e * rd * rd >= a * a * rn * rn * (nx * nx + ny * ny)


def _separates(row: tuple[int, int, int, bool], vertices: Sequence[IntPoint], rn: int,
               rd: int) -> bool:
    """Every point of hp is farther than r = rn/rd from the obstacle: h·q - c >= r‖h‖
    for every vertex q (strictly if hp is closed).

    In integers: the condition is invariant when h and c are scaled by L > 0 (both
    sides scale by L) and the vertex by its common denominator D > 0 (then compared
    with D r‖h‖); squares compared with r = rn/rd.  Fractions with the solver's long
    denominators spend most of their time in gcds."""
    hx, hy, c, strict = row
    if hx == 0 and hy == 0:
        return False
    norm = rn * rn * (hx * hx + hy * hy)
    rd2 = rd * rd
    for x, y, d in vertices:
        v = hx * x + hy * y - c * d                 # D·L·(h·q - c)
        lhs, rhs = v * v * rd2, d * d * norm        # (D·L·(h·q - c))² vs (D·r‖L·h‖)²
        if not (v >= 0 and lhs >= rhs if strict else v > 0 and lhs > rhs):
            return False
    return True


def _pt(p: Point) -> str:
    return f"({p[0]}, {p[1]})"


__all__ = ["check_plan", "CheckCache", "CheckResult", "Failure"]
