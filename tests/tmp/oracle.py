"""Brute-force oracles for the tmp tests, sharing no code with rimmp_fm.tmp or
rimmp_fm.geometry (only the loaded spec's vertex lists are read).

* :func:`motion_failures`: the robot disc of radius r along every plan segment,
  decided with exact squared Euclidean distances (no norm bound, no tunnels):
  every waypoint keeps the disc inside the workspace (closed: touching the
  boundary is allowed), and every segment stays at distance > r from every
  obstacle (strict: touching an obstacle is a collision).  Both the exact
  segment–polygon distance and many sampled points along the segment are used.
* :func:`shortest_k`: the smallest K <= k_max for which a motion-only plan
  exists under DESIGN.md "Safety" (grown facets, shrunk workspace, both
  endpoints of a step strictly outside one grown facet per obstacle), by a
  direct z3 encoding written here (not the project's LTL_K encoder) and an
  independent rational upper bound of the facet norms.
"""
from __future__ import annotations

from decimal import Decimal, getcontext
from fractions import Fraction as F


# ------------------------------------------------------------ exact distances
def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def dist2_point_segment(p, a, b) -> F:
    ab, ap = _sub(b, a), _sub(p, a)
    L = _dot(ab, ab)
    t = F(0) if L == 0 else min(F(1), max(F(0), _dot(ap, ab) / L))
    q = (a[0] + t * ab[0] - p[0], a[1] + t * ab[1] - p[1])
    return _dot(q, q)


def _ccw(vs):
    area2 = sum(_cross(a, b) for a, b in zip(vs, vs[1:] + vs[:1]))
    return vs if area2 > 0 else vs[::-1]


def point_in_polygon(p, vs) -> bool:
    """Closed convex polygon containment."""
    vs = _ccw(vs)
    return all(_cross(_sub(b, a), _sub(p, a)) >= 0 for a, b in zip(vs, vs[1:] + vs[:1]))


def dist2_point_polygon(p, vs) -> F:
    if point_in_polygon(p, vs):
        return F(0)
    return min(dist2_point_segment(p, a, b) for a, b in zip(vs, vs[1:] + vs[:1]))


def _segments_cross(a, b, c, d) -> bool:
    def o(p, q, r):
        v = _cross(_sub(q, p), _sub(r, p))
        return (v > 0) - (v < 0)
    o1, o2, o3, o4 = o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return (o1 == 0 and dist2_point_segment(c, a, b) == 0) or \
        (o2 == 0 and dist2_point_segment(d, a, b) == 0) or \
        (o3 == 0 and dist2_point_segment(a, c, d) == 0) or \
        (o4 == 0 and dist2_point_segment(b, c, d) == 0)


def dist2_segment_polygon(a, b, vs) -> F:
    if point_in_polygon(a, vs) or point_in_polygon(b, vs):
        return F(0)
    edges = list(zip(vs, vs[1:] + vs[:1]))
    if any(_segments_cross(a, b, c, d) for c, d in edges):
        return F(0)
    return min([dist2_point_polygon(a, vs), dist2_point_polygon(b, vs)]
               + [dist2_point_segment(v, a, b) for v in vs])


def _verts(area):
    return [(F(x), F(y)) for x, y in area.polygon.vertices]


def motion_failures(spec, robot_name, waypoints, samples: int = 64) -> list[str]:
    """Why the disc motion along ``waypoints`` collides or leaves the workspace ([] if ok)."""
    r = F(spec.robot(robot_name).radius or 0)
    pts = [(F(x), F(y)) for x, y in waypoints]
    ws = _ccw(_verts(spec.workspace))
    out = []
    for k, p in enumerate(pts):
        for a, b in zip(ws, ws[1:] + ws[:1]):
            e = _sub(b, a)
            side = _cross(e, _sub(p, a))       # = |e| * signed distance (inside > 0)
            if side < 0 or side * side < r * r * _dot(e, e):
                out.append(f"waypoint {k} {p}: the disc leaves the workspace")
                break
    for o in spec.obstacles:
        vs = _verts(o)
        for k in range(len(pts) - 1):
            a, b = pts[k], pts[k + 1]
            if dist2_segment_polygon(a, b, vs) <= r * r:
                out.append(f"segment {k}: the disc meets obstacle {o.name}")
                continue
            for i in range(samples + 1):
                t = F(i, samples)
                q = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
                if dist2_point_polygon(q, vs) <= r * r:
                    out.append(f"segment {k} sample {t}: the disc meets obstacle {o.name}")
                    break
        if len(pts) == 1 and dist2_point_polygon(pts[0], vs) <= r * r:
            out.append(f"waypoint 0: the disc meets obstacle {o.name}")
    return out


# ------------------------------------------------------------ shortest K (z3)
def _norm_up(hx: F, hy: F) -> F:
    """A rational >= sqrt(hx² + hy²) by decimal square root rounded up (then verified)."""
    q = hx * hx + hy * hy
    from math import isqrt
    a, b = isqrt(q.numerator), isqrt(q.denominator)
    if a * a == q.numerator and b * b == q.denominator:
        return F(a, b)
    getcontext().prec = 40
    s = (Decimal(q.numerator) / Decimal(q.denominator)).sqrt()
    n = F(s) + F(1, 10 ** 30)
    assert n * n >= q
    return n


def _facets(vs):
    """(hx, hy, c) with interior h·p <= c, per edge of the (any orientation) polygon."""
    vs = _ccw(vs)
    return [(b[1] - a[1], a[0] - b[0], (b[1] - a[1]) * a[0] + (a[0] - b[0]) * a[1])
            for a, b in zip(vs, vs[1:] + vs[:1])]


def shortest_k(spec, k_max: int, goal_box, step=None) -> int | None:
    """Smallest K <= k_max with a motion-only plan from the start into the closed
    ``goal_box`` (x0, y0, x1, y1), each step bounded by ``step`` in px and py if given."""
    import z3
    robot = next(r for r in spec.robots if r.controllable)
    r = F(robot.radius or 0)
    ws = [(hx, hy, c - r * _norm_up(hx, hy)) for hx, hy, c in _facets(_verts(spec.workspace))]
    cbs = [[(hx, hy, c + r * _norm_up(hx, hy)) for hx, hy, c in _facets(_verts(o))]
           for o in spec.obstacles]
    Q = z3.RealVal
    def lin(hx, hy, p):
        return Q(str(hx)) * p[0] + Q(str(hy)) * p[1]
    for K in range(k_max + 1):
        s = z3.Solver()
        P = [(z3.Real(f"x{k}"), z3.Real(f"y{k}")) for k in range(K + 1)]
        s.add(P[0][0] == Q(str(F(robot.start[0]))), P[0][1] == Q(str(F(robot.start[1]))))
        for p in P:
            s.add(*[lin(hx, hy, p) <= Q(str(c)) for hx, hy, c in ws])
            for cb in cbs:  # the last clause of Eq. (2) at K: p^K itself outside
                s.add(z3.Or(*[lin(hx, hy, p) > Q(str(c)) for hx, hy, c in cb]))
        for k in range(K):
            for cb in cbs:
                s.add(z3.Or(*[z3.And(lin(hx, hy, P[k]) > Q(str(c)),
                                     lin(hx, hy, P[k + 1]) > Q(str(c))) for hx, hy, c in cb]))
            if step is not None:
                st = Q(str(F(step)))
                s.add(P[k + 1][0] - P[k][0] <= st, P[k][0] - P[k + 1][0] <= st,
                      P[k + 1][1] - P[k][1] <= st, P[k][1] - P[k + 1][1] <= st)
        x0, y0, x1, y1 = (Q(str(F(v))) for v in goal_box)
        s.add(x0 <= P[K][0], P[K][0] <= x1, y0 <= P[K][1], P[K][1] <= y1)
        res = s.check()
        assert res != z3.unknown
        if res == z3.sat:
            return K
    return None


# ------------------------------------------------------------ task plans (z3)
def _z3_formula(f, val, pos, regions):
    """A state formula (no temporal operators) of the spec model as a z3 term:
    ``val(name, primes)`` gives the z3 variable, ``pos(primes)`` the position;
    ``inside`` and ``stay`` are expanded here from the region vertices."""
    import z3
    from rimmp_fm.logic import ast as A

    def term(t):
        if isinstance(t, A.Num):
            return z3.RealVal(str(t.value))
        if isinstance(t, A.Var):
            return val(t.key, t.primes)
        if isinstance(t, A.Add):
            return term(t.left) + term(t.right)
        if isinstance(t, A.Sub):
            return term(t.left) - term(t.right)
        if isinstance(t, A.Neg):
            return -term(t.left if hasattr(t, "left") else t.arg)
        if isinstance(t, A.Mul):
            return term(t.left) * term(t.right)
        raise TypeError(t)

    def enum_side(t):
        return t.name if isinstance(t, A.Sym) else None

    def go(n):
        if isinstance(n, A.BoolConst):
            return z3.BoolVal(n.value)
        if isinstance(n, A.Prop):
            return val(n.key, n.primes)
        if isinstance(n, A.Cmp):
            ls, rs = enum_side(n.left), enum_side(n.right)
            if ls is not None or rs is not None:   # enum = value (enum vars are z3 Strings)
                a = z3.StringVal(ls) if ls is not None else term(n.left)
                b = z3.StringVal(rs) if rs is not None else term(n.right)
                return a == b if n.op == "=" else a != b
            a, b = term(n.left), term(n.right)
            return {"<": a < b, "<=": a <= b, "=": a == b, "!=": a != b, ">=": a >= b,
                    ">": a > b}[n.op]
        if isinstance(n, A.Not):
            return z3.Not(go(n.arg))
        if isinstance(n, A.And):
            return z3.And(*[go(c) for c in n.args])
        if isinstance(n, A.Or):
            return z3.Or(*[go(c) for c in n.args])
        if isinstance(n, A.Implies):
            return z3.Implies(go(n.left), go(n.right))
        if isinstance(n, A.Iff):
            return go(n.left) == go(n.right)
        if isinstance(n, A.Inside):
            x, y = pos(0)
            vs = _ccw([(F(a), F(b)) for a, b in regions[n.region]])
            return z3.And(*[(z3.RealVal(str(b[0] - a[0])) * (y - z3.RealVal(str(a[1])))
                             - z3.RealVal(str(b[1] - a[1])) * (x - z3.RealVal(str(a[0])))) >= 0
                            for a, b in zip(vs, vs[1:] + vs[:1])])
        if isinstance(n, A.Stay):
            (x0, y0), (x1, y1) = pos(0), pos(1)
            return z3.And(x1 == x0, y1 == y0)
        raise TypeError(f"oracle: cannot translate {type(n).__name__}")
    return go(f)


def _primed(f) -> set[str]:
    from rimmp_fm.logic import ast as A
    out = {n.key for n in A.walk(f) if isinstance(n, (A.Var, A.Prop)) and n.primes}
    if any(isinstance(n, A.Stay) for n in A.walk(f)):
        out |= {"px", "py"}
    return out


def task_shortest_k(spec, problem_name: str, k_max: int, source=None, target=None):
    """Smallest K <= k_max with a plan of the problem (or of source/target with the
    return to the start pose) under DESIGN.md "Task language" and "Safety", by a
    direct z3 encoding; None if there is none.  Requires are not supported."""
    import z3
    from rimmp_fm.logic.types import BoolType, EnumType, IntType
    prob = spec.problem(problem_name) if problem_name else None
    task = spec.task(prob.task) if prob else spec.tasks[0]
    assert prob is None or not prob.require, "oracle: no require"
    robot = spec.robot(task.robot)
    r = F(robot.radius or 0)
    regions = {a.name: a.polygon.vertices for a in spec.regions}
    ws = [(hx, hy, c - r * _norm_up(hx, hy)) for hx, hy, c in _facets(_verts(spec.workspace))]
    cbs = [[(hx, hy, c + r * _norm_up(hx, hy)) for hx, hy, c in _facets(_verts(o))]
           for o in spec.obstacles]
    Q = lambda v: z3.RealVal(str(F(v)))
    types = task.var_types()
    for K in range(k_max + 1):
        s = z3.Solver()
        P = [(z3.Real(f"x{k}"), z3.Real(f"y{k}")) for k in range(K + 1)]
        V = []
        for k in range(K + 1):
            st = {}
            for name, ty in types.items():
                if isinstance(ty, BoolType):
                    st[name] = z3.Bool(f"{name}@{k}")
                elif isinstance(ty, EnumType):
                    st[name] = z3.String(f"{name}@{k}")
                    s.add(z3.Or(*[st[name] == z3.StringVal(v) for v in ty.values]))
                else:
                    st[name] = z3.Int(f"{name}@{k}") if isinstance(ty, IntType) else \
                        z3.Real(f"{name}@{k}")
                    if isinstance(ty, IntType) and ty.lo is not None:
                        s.add(st[name] >= ty.lo, st[name] <= ty.hi)
            st["px"], st["py"] = P[k]
            V.append(st)

        def at(k):
            return (lambda name, p: V[min(k + p, K)][name]), (lambda p: P[min(k + p, K)])
        s.add(P[0][0] == Q(robot.start[0]), P[0][1] == Q(robot.start[1]))
        for p in P:
            s.add(*[Q(hx) * p[0] + Q(hy) * p[1] <= Q(c) for hx, hy, c in ws])
            for cb in cbs:
                s.add(z3.Or(*[Q(hx) * p[0] + Q(hy) * p[1] > Q(c) for hx, hy, c in cb]))
        for k in range(K):
            for cb in cbs:
                s.add(z3.Or(*[z3.And(Q(hx) * P[k][0] + Q(hy) * P[k][1] > Q(c),
                                     Q(hx) * P[k + 1][0] + Q(hy) * P[k + 1][1] > Q(c))
                              for hx, hy, c in cb]))
            val, pos = at(k)
            choices = []
            for act in task.actions:
                keep = [V[k + 1][n] == V[k][n] for n in types if n not in _primed(act.eff)]
                choices.append(z3.And(_z3_formula(act.pre, val, pos, regions),
                                      _z3_formula(act.eff, val, pos, regions), *keep))
            s.add(z3.Or(*choices))
        val0, pos0 = at(0)
        valK, posK = at(K)
        if prob is not None and prob.init is not None:
            s.add(_z3_formula(prob.init.formula, val0, pos0, regions))
        if prob is not None and prob.goal is not None:
            s.add(_z3_formula(prob.goal.formula, valK, posK, regions))

        def lit(v):
            return z3.BoolVal(v) if isinstance(v, bool) else z3.StringVal(v) \
                if isinstance(v, str) else Q(v)
        for vals, k in ((source, 0), (target, K)):
            for name, v in (vals or {}).items():
                s.add(V[k][name] == lit(v))
        if source is not None or target is not None:
            s.add(P[K][0] == Q(robot.start[0]), P[K][1] == Q(robot.start[1]))
        res = s.check()
        assert res != z3.unknown
        if res == z3.sat:
            return K
    return None


def task_failures(spec, problem_name, plan) -> list[str]:
    """Why ``plan`` (actions, states) breaks the task semantics of the problem (init,
    goal, pre, eff, frame rule, domains), decided by z3 on constants ([] if valid).
    Motion is :func:`motion_failures`'s; requires are not supported."""
    import z3
    from rimmp_fm.logic.types import BoolType, EnumType, IntType
    prob = spec.problem(problem_name)
    assert not prob.require, "oracle: no require"
    task = spec.task(prob.task)
    regions = {a.name: a.polygon.vertices for a in spec.regions}
    types = task.var_types()
    K = len(plan.actions)
    out = []

    def const(v):
        if isinstance(v, bool):
            return z3.BoolVal(v)
        if isinstance(v, str):
            return z3.StringVal(v)
        return z3.RealVal(str(F(v)))

    def holds(f, k):
        def val(name, p):
            return const(plan.states[min(k + p, K)][name])

        def pos(p):
            s = plan.states[min(k + p, K)]
            return const(s["px"]), const(s["py"])
        return z3.is_true(z3.simplify(_z3_formula(f, val, pos, regions)))
    for k, s in enumerate(plan.states):
        for name, ty in types.items():
            v = s.get(name)
            ok = isinstance(v, bool) if isinstance(ty, BoolType) else \
                (isinstance(v, str) and v in ty.values) if isinstance(ty, EnumType) else \
                (not isinstance(v, (bool, str, float)) and F(v).denominator == 1
                 and (ty.lo is None or ty.lo <= v <= ty.hi)) if isinstance(ty, IntType) else \
                not isinstance(v, (bool, str, float))
            if not ok:
                out.append(f"state {k}: {name} = {v!r} is not in {ty}")
    if out:
        return out
    acts = {a.name: a for a in task.actions}
    for k, name in enumerate(plan.actions):
        act = acts.get(name)
        if act is None:
            out.append(f"step {k}: no action {name}")
            continue
        if not holds(act.pre, k):
            out.append(f"step {k}: pre of {name}")
        if not holds(act.eff, k):
            out.append(f"step {k}: eff of {name}")
        for v in types:
            if v not in _primed(act.eff) and plan.states[k][v] != plan.states[k + 1][v]:
                out.append(f"step {k}: frame of {v}")
    if prob.init is not None and not holds(prob.init.formula, 0):
        out.append("init")
    if prob.goal is not None and not holds(prob.goal.formula, K):
        out.append("goal")
    return out
