"""ITMP, the iterative task and motion planner (seed Alg. 2, Theorem 1).

For K = 0, 1, …, K_max the query φ_safe(W, CB) ∧ φ_T(v0, vf) (seed Eq. (2),
(3); :mod:`.formulas`) is checked by the project's one bounded encoder
(:class:`rimmp_fm.logic.bmc.BMCSession`), incrementally by default.  The first
SAT K gives the plan ξ^K = ⟨T, Y, P⟩: the grounded action per step (decoded
from the variable a), the exact waypoints, and the tunnel polytopes recomputed
exactly from the waypoints.  Every plan is re-checked by the independent
checker (:mod:`.check`) before it is returned.  UNSAT at every K <= K_max is
"no plan within K_max", explained by the union of the unsat cores of every K
(over the named groups: they alone admit no plan at any K <= K_max);
an unknown or timeout at some K makes the answer "unknown", never "unsat".
"""
from __future__ import annotations

import os
import time
from fractions import Fraction
from math import lcm
from typing import Any, Mapping

from ..errors import RimmpError
from ..geometry import HalfPlane, HPolytope
from ..lang.model import PX, PY, Problem, Spec, Task
from ..lang.session import Session, as_spec
from ..logic.types import BoolType, EnumType, IntType
from ..check.plan import check_plan
from .formulas import TaskEncoding, condition_groups, task_encoding
from .result import HorizonResult, PlanResult


class PlanCheckError(RuntimeError):
    """The independent checker rejected a plan the solver returned: an internal error."""


def resolve(spec: Spec, problem, source, target) -> tuple[Problem | None, Task]:
    """The problem (if any) and the task to plan over."""
    if isinstance(problem, str):
        if problem not in {p.name for p in spec.problems}:
            names = ", ".join(p.name for p in spec.problems) or "none"
            raise RimmpError(f"no problem named '{problem}' (problems: {names})")
        problem = spec.problem(problem)
    if problem is None and source is None and target is None:
        if len(spec.problems) != 1:
            names = ", ".join(p.name for p in spec.problems)
            raise RimmpError("the spec has no problem: give source/target valuations"
                             if not spec.problems else
                             f"the spec has several problems ({names}): choose one")
        problem = spec.problems[0]
    if problem is not None:
        return problem, spec.task(problem.task)
    if spec.mission is not None and spec.mission.task is not None:
        return None, spec.task(spec.mission.task)
    if len(spec.tasks) == 1:
        return None, spec.tasks[0]
    raise RimmpError("cannot tell which task to plan over: give a problem")


def horizon(spec: Spec, problem, k_max) -> int:
    """K_max: the given one, else the problem's horizon, else the mission's."""
    if k_max is None and problem is not None:
        k_max = problem.horizon
    if k_max is None and spec.mission is not None:
        k_max = spec.mission.horizon
    if k_max is None:
        raise RimmpError("no horizon: the problem and the mission give none; give --kmax N "
                         "(k_max= in the API)")
    if isinstance(k_max, bool) or not isinstance(k_max, int) or k_max < 0:
        raise RimmpError(f"k_max must be a non-negative integer, not {k_max!r}")
    return k_max


# ------------------------------------------------------------ the planner
def plan(spec: Spec | str | os.PathLike[str], problem=None, source: Mapping | None = None,
         target: Mapping | None = None,
         backend: str = "z3", k_max: int | None = None, incremental: bool = True,
         timeout: float | None = None, smt2_dir=None, minimize: bool = False,
         session: Session | None = None, progress=None) -> PlanResult:
    """ITMP (seed Alg. 2): the shortest plan with K <= k_max, or why there is none.

    ``spec``: a Spec, a path or spec text (all picklable).  ``problem``: a
    Problem or its name; with no problem, source or target the spec's only
    problem.  ``source``/``target``: partial assignments of task variables
    (enum values as str); with either one the robot also returns to its start
    pose.  ``timeout``: seconds per solver call (one K).  The blame of an "unsat"
    answer is the union of the unsat cores of every K; ``minimize`` shrinks it
    by deletion (one extra K = 0..k_max deepening per blamed group).
    ``session``: whose caches (loaded specs, task encodings) to use
    (:class:`~rimmp_fm.lang.session.Session`; default: the shared one).
    ``progress``: ``progress(k, k_max)`` is called before each horizon is solved.
    """
    from ..logic.bmc import BMCSession
    t0 = time.perf_counter()
    spec = as_spec(spec, session)
    prob, task = resolve(spec, problem, source, target)
    k_max = horizon(spec, prob, k_max)
    enc = task_encoding(spec, task, session)
    groups = list(enc.groups) + condition_groups(enc, prob, source, target)
    res = PlanResult("unsat", None, k_max, backend, task.name,
                     prob.name if prob else None, spec.file)
    res.build_seconds = time.perf_counter() - t0
    cores: list[list[str] | None] = []   # the unsat core of every K (None: no core)
    # the relaxed pre-pass answers K < k_min itself: not with a backend that only
    # writes scripts, nor when the user asked for the script of every K (--smt2)
    k_min = _free_space_bound(res, cores, groups, enc, k_max, backend, timeout, progress) \
        if incremental and smt2_dir is None and _decides(backend) else 0
    bmc = BMCSession(groups, types=enc.types, semantics="finite", backend=backend,
                     incremental=incremental, timeout=timeout, smt2_dir=smt2_dir)
    try:
        for k in range(k_min, k_max + 1):
            if progress is not None:
                progress(k, k_max)
            t1 = time.perf_counter()
            last = bmc.check(k)
            cores.append(last.core if last.status == "unsat" else None)
            status, reason = last.status, last.reason
            if status == "sat" and last.trace is None:   # a backend without models
                status, reason = "unknown", f"{backend} answered sat but gave no model"
            res.horizons.append(HorizonResult(k, status, time.perf_counter() - t1, reason,
                                              float(last.stats.get("seconds", 0.0))))
            if status == "sat":
                _fill(res, enc, k, last.trace)
                res.shortest = all(h.status == "unsat" for h in res.horizons[:-1])
                res.check = check_plan(spec, res, prob, source, target, task.name)
                if not res.check.ok:
                    raise PlanCheckError(f"the independent checker rejects the {backend} plan "
                                         f"at K = {k}: {res.check}")
                break
    finally:
        _close(bmc)
    if res.status != "sat":
        unknown = [h for h in res.horizons if h.status == "unknown"]
        if unknown:
            res.status = "unknown"
            res.reason = f"K = {unknown[0].k}: {unknown[0].reason or 'unknown'}"
        else:
            names = {g[0]: g[2] for g in groups}
            core = union_core(cores, groups)
            if core and minimize:
                core = minimal_core(core, groups, enc.types, k_max, backend, timeout)
            res.blame = None if core is None else [(n, names.get(n)) for n in core]
    res.seconds = time.perf_counter() - t0
    return res


SKIPPED = "below the lower bound of the discrete relaxation"


def _decides(backend: str) -> bool:
    from ..solvers.registry import backend_info
    return backend_info(backend).capabilities.decides


RELAXED = "UNSAT without the obstacles (a relaxation of the query)"


def _free_space_bound(res: PlanResult, cores: list, groups, enc, k_max: int, backend: str,
                      timeout, progress=None) -> int:
    """The first K at which the query *without the obstacle groups* is not UNSAT.

    Dropping constraints relaxes the query, so UNSAT without the obstacles is UNSAT
    with them (and its core, a set of the remaining groups, explains it): those
    horizons need no full query.  The free-space query is much smaller (no
    separating facets), so its deepening is cheap; the full session then starts at
    this K.  Horizons below it are recorded UNSAT with the reason and core.

    Its own session on purpose: asked in the planner's session instead (the obstacle
    groups left out of the assumptions), z3 still carries the obstacles' constraints
    and the relaxed checks cost several times more (zigzag 24: 0.02 -> 0.1-0.2 s),
    which the second session's set-up (a few ms) does not.  Only the status of each
    answer is used, so no model is read.
    """
    from ..logic.bmc import BMCSession
    free = [g for g in groups if not g[0].startswith("obstacle ")]
    if len(free) == len(groups) or k_max < 1:
        return 0
    session = BMCSession(free, types=enc.types, semantics="finite", backend=backend,
                         timeout=timeout)
    try:
        for k in range(k_max + 1):
            if progress is not None:
                progress(k, k_max)
            t1 = time.perf_counter()
            r = session.check(k, model=False)
            if r.status != "unsat":
                return k
            res.horizons.append(HorizonResult(k, "unsat", time.perf_counter() - t1, RELAXED,
                                              float(r.stats.get("seconds", 0.0))))
            cores.append(r.core)
    finally:
        _close(session)
    return k_max + 1


def plan_targets(spec, source: Mapping, targets, backend: str = "z3",
                 k_max: int | None = None, timeout: float | None = None,
                 lower=None) -> list[PlanResult]:
    """``plan(spec, source=source, target=t)`` for every ``t`` of ``targets``, in one session.

    The mission graph asks ITMP for every candidate successor of a state
    (seed Alg. 1).  Those queries differ only in the target, so one
    incremental session per source holds the task encoding, the source and
    the return to the start pose, with every target as a named group, and
    deepens once: at each K one query asks for *some* remaining target
    (``any_of``).  UNSAT there is UNSAT at K for every remaining target; SAT
    gives a plan for the target the last state reaches, which is then removed
    and the query repeated.  An "unknown" is resolved by asking the remaining
    targets one by one at that K.  So each answer (status, shortest K, every
    horizon's status) is the one ``plan`` gives for the pair; only the plan a
    solver picks among several may differ.  Every plan is re-checked by the
    independent checker.  The blame of an UNSAT answer is not computed (the
    mission graph keeps only the status); ``blame`` is None.

    ``lower``: per target, a *sound* lower bound on K (the caller's proof that
    no shorter plan exists, e.g. the number of discrete actions the task
    relaxation needs, :meth:`rimmp_fm.mission.relax.Relaxation.distances`).
    Horizons below it are not asked and recorded UNSAT with that reason.
    """
    from ..logic.bmc import BMCSession
    t0 = time.perf_counter()
    spec = as_spec(spec)
    targets = [dict(t) for t in targets]
    prob, task = resolve(spec, None, source, targets[0] if targets else {})
    k_max = horizon(spec, prob, k_max)
    results = [PlanResult("unsat", None, k_max, backend, task.name, None, spec.file)
               for _ in targets]
    if not targets:
        return results
    enc = task_encoding(spec, task)
    base = list(enc.groups) + [g for g in condition_groups(enc, None, source, None)]
    mine = []  # the index of each target's group
    groups = list(base)
    for i, t in enumerate(targets):
        tg = [g for g in condition_groups(enc, None, None, t) if g[0] == "target"]
        mine.append(len(groups))
        groups.append((f"target {i}",) + tuple(tg[0][1:]))
    base_idx = list(range(len(base)))
    floor = [0] * len(targets) if lower is None else [max(0, int(x)) for x in lower]
    if len(floor) != len(targets):
        raise RimmpError(f"{len(floor)} lower bounds for {len(targets)} targets")
    open_ = set(range(len(targets)))
    session = BMCSession(groups, types=enc.types, semantics="finite", backend=backend,
                         incremental=True, timeout=timeout)

    def record(i: int, k: int, r, seconds: float) -> None:
        status, reason = r.status, r.reason
        if status == "sat" and r.trace is None:
            status, reason = "unknown", f"{backend} answered sat but gave no model"
        results[i].horizons.append(HorizonResult(k, status, seconds, reason,
                                                 float(r.stats.get("seconds", 0.0))))
        if status == "sat":
            res = results[i]
            _fill(res, enc, k, r.trace)
            res.shortest = all(h.status == "unsat" for h in res.horizons[:-1])
            res.check = check_plan(spec, res, None, source, targets[i], task.name)
            if not res.check.ok:
                raise PlanCheckError(f"the independent checker rejects the {backend} plan "
                                     f"at K = {k}: {res.check}")
            open_.discard(i)

    def reached(trace, k: int) -> int | None:
        last = trace[-1]
        hits = [i for i in sorted(open_) if k >= floor[i]
                and all(last.get(v) == x for v, x in targets[i].items())]
        return hits[0] if len(hits) == 1 else None

    try:
        for k in range(k_max + 1):
            for i in sorted(open_):
                if k < floor[i]:
                    results[i].horizons.append(HorizonResult(k, "unsat", 0.0, SKIPPED, 0.0))
            while open_:
                ready = [i for i in sorted(open_) if k >= floor[i]]
                if not ready:
                    break
                t1 = time.perf_counter()
                r = session.check(k, only=base_idx, any_of=[mine[i] for i in ready])
                if r.status == "unsat":
                    for i in ready:
                        record(i, k, r, time.perf_counter() - t1)
                    break
                i = reached(r.trace, k) if r.status == "sat" and r.trace is not None else None
                if i is not None:
                    record(i, k, r, time.perf_counter() - t1)
                    continue
                for i in ready:  # unknown, or a model we cannot attribute: one by one
                    t2 = time.perf_counter()
                    record(i, k, session.check(k, only=base_idx + [mine[i]]),
                           time.perf_counter() - t2)
                break
            if not open_:
                break
    finally:
        _close(session)
    for res in results:
        if res.status != "sat":
            unknown = [h for h in res.horizons if h.status == "unknown"]
            if unknown:
                res.status = "unknown"
                res.reason = f"K = {unknown[0].k}: {unknown[0].reason or 'unknown'}"
        res.seconds = time.perf_counter() - t0
    return results


def union_core(cores: list, groups) -> list[str] | None:
    """The groups (in group order) that are in the unsat core of some K.

    "No plan within K_max" is unsat at *every* K <= K_max, and the core of one
    K need not be unsat at another (``require X X false`` alone is unsat from
    K = 2 on, while K <= 1 may fail for a wall): the union of the per-K cores
    is unsat at every K, so it explains the answer.  None if some K has no core.
    """
    if not cores or any(c is None for c in cores):
        return None
    seen = {n for c in cores for n in c}
    return [g[0] for g in groups if g[0] in seen]


def unsat_upto(groups, types, k: int, backend: str, timeout) -> tuple[bool, set[str] | None]:
    """Whether ``groups`` are unsat at every bound 0..k, and then the union of the
    cores (None if a core is missing).  An unknown counts as not unsat."""
    from ..logic.bmc import BMCSession
    union: set[str] | None = set()
    with BMCSession(groups, types=types, semantics="finite", backend=backend,
                    timeout=timeout) as session:
        for j in range(k + 1):
            r = session.check(j)
            if r.status != "unsat":
                return False, None
            union = None if union is None or r.core is None else union | set(r.core)
    return True, union


def minimal_core(core: list[str], groups, types, k: int, backend: str, timeout) -> list[str]:
    """Deletion-based minimisation of a set of groups that is unsat at every bound
    0..k: drop every group whose removal keeps the rest unsat at every bound
    (an unknown keeps the group)."""
    keep = list(core)
    for name in list(core):
        if name not in keep or len(keep) == 1:
            continue
        trial = [g for g in groups if g[0] in keep and g[0] != name]
        unsat, smaller = unsat_upto(trial, types, k, backend, timeout)
        if unsat:
            smaller = smaller if smaller is not None else {g[0] for g in trial}
            keep = [n for n in keep if n != name and n in smaller]
    return keep


def _close(session) -> None:
    close = getattr(session, "close", None)
    if close is not None:
        close()


# ------------------------------------------------------------ decoding
def _fill(res: PlanResult, enc: TaskEncoding, k: int, trace) -> None:
    res.status, res.k = "sat", k
    res.states = [_state(enc, s) for s in trace]
    res.waypoints = [(s[PX], s[PY]) for s in res.states]
    av = enc.action_var
    res.actions = [enc.actions[int(trace[i][av]) - 1] for i in range(k)]
    res.tunnels = tunnels(enc, res.waypoints)


def _state(enc: TaskEncoding, s: Mapping[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {PX: Fraction(s[PX]), PY: Fraction(s[PY])}
    for v in enc.task.variables:
        out[v.name] = s[v.name] if v.name in s else _default(v.type)
    return out


def _default(ty):
    """A value for a variable the solver left out (no constraint mentions it)."""
    if isinstance(ty, BoolType):
        return False
    if isinstance(ty, EnumType):
        return ty.values[0]
    if isinstance(ty, IntType):
        return ty.lo if ty.lo is not None else 0
    return Fraction(0)


def tunnel(enc: TaskEncoding, p, q) -> HPolytope:
    """P^[k] (seed Eq. (2)): the shrunk workspace cut, for every C-obstacle, by the
    strict outer side of the first facet that has p and q strictly outside."""
    return tunnels(enc, [p, q])[0]


def tunnels(enc: TaskEncoding, waypoints) -> list[HPolytope]:
    """:func:`tunnel` of every segment p^k → p^(k+1) of ``waypoints``.

    Decided in integers: each facet (h, c) of a C-obstacle and each waypoint are
    brought to a common denominator once (the waypoints' long denominators make
    Fraction arithmetic, with a gcd per operation, the bulk of decoding a plan), and
    "p strictly outside the facet" is the sign of an integer.  A facet's outer side
    is made once per call and shared by the tunnels that use it (half-planes are
    immutable)."""
    ws = tuple(enc.workspace.halfplanes)
    sides = [(name, [(_int_row(hp), hp) for hp in cb.halfplanes]) for name, cb in enc.cobstacles]
    pts = [_int_point(Fraction(x), Fraction(y)) for x, y in waypoints]
    outer: dict[tuple[int, int], HalfPlane] = {}
    out = []
    for k in range(len(waypoints) - 1):
        p, q = pts[k], pts[k + 1]
        hps = list(ws)
        for j, (name, facets) in enumerate(sides):
            for i, (row, hp) in enumerate(facets):
                if _beyond(row, p) and _beyond(row, q):
                    side = outer.get((j, i))
                    if side is None:
                        side = outer[(j, i)] = hp.negate()
                    hps.append(side)
                    break
            else:
                a, b = (tuple(Fraction(c) for c in w) for w in waypoints[k:k + 2])
                raise PlanCheckError(f"no facet of C-obstacle {name} has {a} and {b} outside")
        out.append(HPolytope(tuple(hps)))
    return out


def _int_point(x: Fraction, y: Fraction) -> tuple[int, int, int]:
    """(X, Y, D) with D > 0 the least common denominator: the point (X/D, Y/D)."""
    d = lcm(x.denominator, y.denominator)
    return x.numerator * (d // x.denominator), y.numerator * (d // y.denominator), d


def _int_row(hp: HalfPlane) -> tuple[int, int, int, bool]:
    """(Hx, Hy, C, strict): h and c times their least common denominator (> 0)."""
    (hx, hy), c = hp.h, hp.c
    m = lcm(hx.denominator, hy.denominator, c.denominator)
    return (hx.numerator * (m // hx.denominator), hy.numerator * (m // hy.denominator),
            c.numerator * (m // c.denominator), hp.strict)


def _beyond(row: tuple[int, int, int, bool], p: tuple[int, int, int]) -> bool:
    """Whether p is in the complement of the half-plane (``hp.negate().contains(p)``):
    h·p > c, or h·p >= c when hp is strict; D·L·(h·p - c) = Hx·X + Hy·Y - C·D."""
    hx, hy, c, strict = row
    x, y, d = p
    v = hx * x + hy * y - c * d
    return v >= 0 if strict else v > 0


__all__ = ["plan", "plan_targets", "PlanResult", "PlanCheckError", "as_spec", "resolve", "horizon",
           "tunnel", "tunnels"]
