"""The trusted core's own clause-and-atom form of "a plan with exactly K steps exists".

Written from DESIGN.md "Task language" and "Safety" and the parsed spec alone
(no encoder, no pySMT, no solver): an unsat certificate (:mod:`.unsat`) is
checked against *these* clauses, so "certified" means "for this spec", not
"for a formula someone handed over".

The query at K (instants 0..K, step k → k+1 for k < K):

- every numeric variable x (px, py, ``real`` and ``lo..hi`` variables) is a
  real ``x@k``; an integer also has one indicator ``x=v@k`` per value v,
  exactly one true, each forcing x@k = v (a comparison of integers alone
  with at most 64 valuations is the disjunction of the valuations that satisfy
  it); an enumeration is its indicators alone; a boolean b is ``b@k``;
- the action of step k is one of the indicators ``act=i@k`` (exactly one;
  with no action and K > 0 that is the empty clause);
- ``act=i@k`` implies pre_i and eff_i at k, and ``y@k+1 = y@k`` for every
  task variable y that eff_i does not prime (the frame rule); ``stay`` is
  px@k+1 = px@k ∧ py@k+1 = py@k and ``inside(r)`` the closed half-planes of
  region r at the current instant;
- every p@k is in the workspace with each facet h·p <= c moved in by r·n,
  and for every obstacle some facet, moved out by r·n, has p@k and p@k+1
  (p@K alone at K, the finite semantics' x' at K) strictly outside;
- p@0 is the start; init and the source at 0, the goal and the target at K,
  with a source or target the return p@K = start; every ``require`` at 0.

Formulas are unrolled with the finite semantics of DESIGN.md (weak X,
``last`` true at K only, U/F/G/R/W by their definitions), one literal per
(subformula, instant), by Tseitin gates.

The norm n of a facet is ‖h‖ when that is rational (every axis-parallel or
Pythagorean facet), else a rational *lower* bound: the core's query is then a
relaxation of production's (which moves facets by an upper bound), so its
"no plan" holds for every sound choice of n and for the exact disc.

Atoms are canonical: Σ a_i·x_i <= c or < c, variables sorted by name, the
first coefficient 1; a comparison that normalises the other way is the
negated atom (e >= c is ¬(e < c)).  The query's sha256 is taken over its
printed clauses and atom table, so a certificate names exactly one query.

The clauses come step by step (instant k and step k → k+1, the same in every
query with K > k), then the end of K's query: :class:`Unrolling` derives the
queries of one claim K after K without encoding a step twice.
"""
from __future__ import annotations

import itertools
from fractions import Fraction
from math import isqrt
from typing import Any, Mapping, Sequence

from ..lang.model import PX, PY, Problem, Spec, Task
from ..logic import ast as A
from ..logic.types import BoolType, EnumType, IntType
from .plan import edges
from .unsat_cnf import TRUE, Atom, Cnf, Query, atom_id, atom_key, digest

MAX_INT_DOMAIN = 256      # an integer variable with more values is not encoded
MAX_INT_PRODUCT = 64      # a comparison of integers alone over fewer valuations: by cases


class Unsupported(ValueError):
    """The spec uses something the core's encoding does not cover (a non-linear
    term, an unbounded integer): no certificate can be checked for it."""


def norm_lower(hx: Fraction, hy: Fraction) -> Fraction:
    """‖(hx, hy)‖ if rational, else a rational lower bound within 1e-12 relative."""
    q = hx * hx + hy * hy
    a, b = q.numerator, q.denominator
    ra, rb = isqrt(a), isqrt(b)
    if ra * ra == a and rb * rb == b:
        return Fraction(ra, rb)
    k = 14
    # floor(sqrt(a·10^2k / b)) / 10^k <= sqrt(a/b)
    return Fraction(isqrt(a * 10 ** (2 * k) // b), 10 ** k)


Lin = tuple[dict[str, Fraction], Fraction]     # Σ coef·var + const
ZERO, ONE, MINUS_ONE = Fraction(0), Fraction(1), Fraction(-1)   # (made once: Fractions are slow)
ATOMIC = (A.BoolConst, A.Prop, A.Cmp, A.In, A.Inside, A.Stay)   # no subformula
STATE = ATOMIC + (A.Not, A.And, A.Or, A.Implies, A.Iff,           # and their terms
                  A.Num, A.Sym, A.Var, A.Add, A.Sub, A.Neg, A.Mul)


def _state(f: A.Node) -> bool:
    """Whether ``f`` is a state formula: its value at k depends on instants k and k+1
    only, the same in every query with K > k (no temporal operator, no ``last``,
    no double prime)."""
    for n in A.walk(f):
        if not isinstance(n, STATE) or (isinstance(n, (A.Var, A.Prop)) and n.primes > 1):
            return False
    return True


class _Encoder:
    """The unrolled query of one task at one K (see the module docstring)."""

    def __init__(self, spec: Spec, task: Task):
        self.spec, self.task, self.K = spec, task, 0
        self.cnf = Cnf()
        self.types = {PX: None, PY: None, **task.var_types()}
        for name, ty in self.types.items():
            if isinstance(ty, IntType) and (ty.lo is None or ty.hi is None
                                            or ty.hi - ty.lo + 1 > MAX_INT_DOMAIN):
                raise Unsupported(f"integer variable '{name}' has no small finite domain")
        self.regions = {str(a.name): edges(a.polygon.vertices) for a in spec.regions}
        self.robot = spec.robot(task.robot)
        self.r = Fraction(self.robot.radius or 0)
        self.memo: dict[int, tuple[Any, list[int]]] = {}
        self.smemo: dict[tuple[int, int], tuple[Any, int]] = {}   # state formulas per step
        # a facet at an instant (id of its canonical form, i): its atom and atom_id
        self.facets: dict[tuple[int, int], tuple[Atom, tuple[Any, ...]]] = {}
        if spec.workspace is None:
            raise Unsupported("the spec has no workspace")
        self.walls = self.canonical(self.moved(spec.workspace.polygon.vertices, -1))
        self.outside = [(f"obstacle {o.name}", self.canonical(self.moved(o.polygon.vertices, +1)))
                        for o in spec.obstacles]
        # actions whose pre and eff are state formulas (at most one prime, no temporal
        # operator, no `last`) are encoded step by step, the same at every K > k;
        # otherwise they are unrolled with the rest at each K
        self.stepwise = all(_state(a.pre) and _state(a.eff) for a in task.actions)
        # the maximal state subformulas of the problem's formulas: their literal at
        # k < K is the same at every K, so each step makes it (Unrolling)
        self.early: list[A.Node] = []
        self.states: dict[int, tuple[Any, bool]] = {}

    # ------------------------------------------------------------ variables
    def at(self, i: int) -> int:
        return min(max(i, 0), self.K)

    def values(self, name: str) -> list[Any]:
        ty = self.types[name]
        if isinstance(ty, EnumType):
            return list(ty.values)
        if isinstance(ty, IntType) and ty.lo is not None and ty.hi is not None:
            return list(range(int(ty.lo), int(ty.hi) + 1))
        raise Unsupported(f"'{name}' has no finite domain")

    def ind(self, name: str, value: Any, i: int) -> int:
        if value not in self.values(name):
            return -TRUE
        return self.cnf.var(f"{name}={value}@{i}")

    def domains(self, i: int) -> None:
        """Exactly one value per finite variable at instant i; an integer's value is x@i."""
        c = self.cnf
        c.group = "domains"
        for name, ty in self.types.items():
            if isinstance(ty, (EnumType, IntType)):
                inds = [self.ind(name, v, i) for v in self.values(name)]
                c.exactly_one(inds)
            if isinstance(ty, IntType):
                for v, d in zip(self.values(name), inds):
                    c.add((-d, c.linear({f"{name}@{i}": Fraction(1)}, False, Fraction(v))))
                    c.add((-d, -c.linear({f"{name}@{i}": Fraction(1)}, True, Fraction(v))))

    # ------------------------------------------------------------ terms
    def term(self, t: A.Node, k: int) -> tuple[str, Any]:
        """("num", (coefs, const)) or ("enum", value) or ("evar", (name, instant))."""
        if isinstance(t, A.Num):
            return "num", ({}, Fraction(t.value))
        if isinstance(t, A.Sym):
            return "enum", t.name
        if isinstance(t, A.Var):
            i = self.at(k + t.primes)
            if t.key not in self.types:
                raise Unsupported(f"unknown variable '{t.key}'")
            if isinstance(self.types[t.key], EnumType):
                return "evar", (t.key, i)
            if isinstance(self.types[t.key], BoolType):
                raise Unsupported(f"boolean '{t.key}' used as a number")
            return "num", ({f"{t.key}@{i}": ONE}, ZERO)
        if isinstance(t, A.Neg):
            return "num", _scale(self.num(t.arg, k), MINUS_ONE)
        if isinstance(t, (A.Add, A.Sub)):
            a, b = self.num(t.left, k), self.num(t.right, k)
            return "num", _plus(a, b if isinstance(t, A.Add) else _scale(b, MINUS_ONE))
        if isinstance(t, A.Mul):
            a, b = self.num(t.left, k), self.num(t.right, k)
            if not a[0]:
                return "num", _scale(b, a[1])
            if not b[0]:
                return "num", _scale(a, b[1])
            raise Unsupported("a product of two variables is not linear")
        raise Unsupported(f"not a term: {type(t).__name__}")

    def num(self, t: A.Node, k: int) -> Lin:
        kind, v = self.term(t, k)
        if kind != "num":
            raise Unsupported("arithmetic on an enumeration value")
        out: Lin = v
        return out

    def cmp(self, op: str, left: A.Node, right: A.Node, k: int) -> int:
        c = self.cnf
        lk, lv = self.term(left, k)
        rk, rv = self.term(right, k)
        if lk != "num" or rk != "num":
            if "num" in (lk, rk) or op not in ("=", "!="):
                raise Unsupported("an enumeration compared with a number or by an order")
            eq = self.enum_eq(lk, lv, rk, rv)
            return eq if op == "=" else -eq
        coefs, const = _plus(lv, _scale(rv, MINUS_ONE))   # coefs·x + const  op  0
        e, rhs = coefs, -const
        ints = [v.rsplit("@", 1) for v in e]
        if all(isinstance(self.types.get(n), IntType) for n, _ in ints):
            sizes = [len(self.values(n)) for n, _ in ints]
            if _product(sizes) <= MAX_INT_PRODUCT:   # only integers: by their values
                return c.or_([c.and_([self.ind(n, x, int(i)) for (n, i), x in zip(ints, xs)])
                              for xs in itertools.product(*(self.values(n) for n, _ in ints))
                              if _holds(op, sum((e[f"{n}@{i}"] * x for (n, i), x
                                                 in zip(ints, xs)), Fraction(0)), rhs)])
        le = c.linear(e, False, rhs)
        lt = c.linear(e, True, rhs)
        return {"<=": le, "<": lt, ">=": -lt, ">": -le,
                "=": c.and_([le, -lt]), "!=": c.or_([-le, lt])}[op]

    def enum_eq(self, lk: str, lv: Any, rk: str, rv: Any) -> int:
        if lk == "enum" and rk == "enum":
            return TRUE if lv == rv else -TRUE
        if lk == "enum":
            lk, lv, rk, rv = rk, rv, lk, lv
        if rk == "enum":
            return self.ind(lv[0], rv, lv[1])
        common = [v for v in self.values(lv[0]) if v in self.values(rv[0])]
        return self.cnf.or_([self.cnf.and_([self.ind(lv[0], v, lv[1]), self.ind(rv[0], v, rv[1])])
                             for v in common])

    # ------------------------------------------------------------ formulas
    def vec(self, f: A.Node) -> list[int]:
        """The literal of ``f`` at every instant 0..K (finite semantics)."""
        hit = self.memo.get(id(f))
        if hit is not None and hit[0] is f:
            return hit[1]
        out = self._vec(f)
        self.memo[id(f)] = (f, out)
        return out

    def _vec(self, f: A.Node) -> list[int]:
        c, n, K = self.cnf, self.K + 1, self.K
        if self.is_state(f):
            return [self.state(f, k) for k in range(n)]
        if isinstance(f, A.BoolConst):
            return [TRUE if f.value else -TRUE] * n
        if isinstance(f, ATOMIC):
            return [self.atomic(f, k) for k in range(n)]
        if isinstance(f, A.Last):
            return [TRUE if k == K else -TRUE for k in range(n)]
        if isinstance(f, A.Not):
            return [-x for x in self.vec(f.arg)]
        if isinstance(f, (A.And, A.Or)):
            kids = [self.vec(a) for a in f.args]
            gate = c.and_ if isinstance(f, A.And) else c.or_
            return [gate([kid[k] for kid in kids]) for k in range(n)]
        if isinstance(f, A.Implies):
            a, b = self.vec(f.left), self.vec(f.right)
            return [c.or_([-x, y]) for x, y in zip(a, b)]
        if isinstance(f, A.Iff):
            a, b = self.vec(f.left), self.vec(f.right)
            return [c.iff(x, y) for x, y in zip(a, b)]
        if isinstance(f, A.Next):
            a = self.vec(f.arg)
            return a[1:] + [TRUE]
        if isinstance(f, A.Until):
            return self.until(self.vec(f.left), self.vec(f.right))
        if isinstance(f, A.Eventually):
            return self.until([TRUE] * n, self.vec(f.arg))
        if isinstance(f, A.Always):
            return [-x for x in self.until([TRUE] * n, [-y for y in self.vec(f.arg)])]
        if isinstance(f, A.Release):
            return [-x for x in self.until([-y for y in self.vec(f.left)],
                                           [-y for y in self.vec(f.right)])]
        if isinstance(f, A.WeakUntil):
            a = self.vec(f.left)
            u = self.until(a, self.vec(f.right))
            g = [-x for x in self.until([TRUE] * n, [-y for y in a])]
            return [c.or_([x, y]) for x, y in zip(u, g)]
        raise Unsupported(f"cannot encode {type(f).__name__}")

    def is_state(self, f: A.Node) -> bool:
        hit = self.states.get(id(f))
        if hit is None or hit[0] is not f:
            hit = self.states[id(f)] = (f, _state(f))
        return hit[1]

    def maximal_states(self, f: A.Node) -> list[A.Node]:
        """The state subformulas of ``f`` not below another one (pre-order)."""
        if self.is_state(f):
            return [f]
        return [g for a in A.children(f) if isinstance(a, A.Node)
                for g in self.maximal_states(a)]

    def atomic(self, f: A.Node, k: int) -> int:
        """The literal of a constant, a boolean, a comparison, ``in``, ``inside`` or
        ``stay`` at instant k."""
        c = self.cnf
        if isinstance(f, A.BoolConst):
            return TRUE if f.value else -TRUE
        if isinstance(f, A.Prop):
            if not isinstance(self.types.get(f.key), BoolType):
                raise Unsupported(f"'{f.key}' is not a boolean variable")
            return c.var(f"{f.key}@{self.at(k + f.primes)}")
        if isinstance(f, A.Cmp):
            return self.cmp(f.op, f.left, f.right, k)
        if isinstance(f, A.In):
            return c.or_([self.cmp("=", f.term, v, k) for v in f.values])
        if isinstance(f, A.Inside):
            hs = self.regions.get(f.region)
            if hs is None:
                raise Unsupported(f"inside({f.region}): no such region")
            return c.and_([c.linear({f"{PX}@{k}": hx, f"{PY}@{k}": hy}, False, h0)
                           for hx, hy, h0 in hs])
        if isinstance(f, A.Stay):
            return c.and_([self.cmp("=", A.Var(v, 1), A.Var(v), k) for v in (PX, PY)])
        raise Unsupported(f"cannot encode {type(f).__name__} at one instant")

    def until(self, a: list[int], b: list[int]) -> list[int]:
        """a U b at k = b@k ∨ (a@k ∧ (a U b)@k+1); at K it is b@K."""
        out = [0] * len(a)
        out[-1] = b[-1]
        for k in range(len(a) - 2, -1, -1):
            out[k] = self.cnf.or_([b[k], self.cnf.and_([a[k], out[k + 1]])])
        return out

    def require(self, group: str, lit: int) -> None:
        self.cnf.group = group
        self.cnf.add((lit,))

    # ------------------------------------------------------------ the query
    def point(self, p: tuple[Fraction, Fraction], i: int) -> int:
        return self.cnf.and_([self.cmp("=", A.Var(v), A.Num(Fraction(x)), i)
                              for v, x in zip((PX, PY), p)])

    def motion(self, k: int, j: int) -> None:
        """p@k in the shrunk workspace; the segment p@k → p@j (j = k + 1, or j = k at
        K: p@K alone) strictly outside some facet of every obstacle."""
        c = self.cnf
        c.group = "workspace"
        for wall in self.walls:
            c.add((self.facet(wall, k),))
        ends = (k, j) if j != k else (k,)      # (and_ of a literal twice is the literal)
        for group, facets in self.outside:
            c.group = group
            c.add([c.and_([-self.facet(f, i) for i in ends]) for f in facets])

    def step(self, k: int) -> None:
        """What instant k and step k → k+1 add, the same in the query of every K > k."""
        self.K = k + 1          # x' at k is x@k+1: nothing clamps below K
        self.domains(k)
        self.motion(k, k + 1)
        if self.stepwise:
            self.actions_at(k)
        self.cnf.group = "formulas"     # Tseitin definitions only: no spec line of its own
        for f in self.early:
            self.state(f, k)

    def actions_at(self, k: int) -> None:
        c = self.cnf
        c.group = "actions"
        c.exactly_one([c.var(f"act={a.name}@{k}") for a in self.task.actions])
        frame = [v.name for v in self.task.variables]
        for act in self.task.actions:
            primed = {n.key for n in A.walk(act.eff)
                      if isinstance(n, (A.Var, A.Prop)) and n.primes > 0}
            s = c.var(f"act={act.name}@{k}")
            c.group = f"pre {act.name}"
            c.add((-s, self.state(act.pre, k)))
            c.group = f"eff {act.name}"
            c.add((-s, self.state(act.eff, k)))
            for y in frame:
                if y not in primed:
                    c.add((-s, self.keep(y, k)))

    def state(self, f: A.Node, k: int) -> int:
        """The literal of the state formula ``f`` at instant k (primes at k + 1)."""
        hit = self.smemo.get((id(f), k))
        if hit is not None and hit[0] is f:
            return hit[1]
        c = self.cnf
        if isinstance(f, A.Not):
            out = -self.state(f.arg, k)
        elif isinstance(f, (A.And, A.Or)):
            gate = c.and_ if isinstance(f, A.And) else c.or_
            out = gate([self.state(a, k) for a in f.args])
        elif isinstance(f, A.Implies):
            out = c.or_([-self.state(f.left, k), self.state(f.right, k)])
        elif isinstance(f, A.Iff):
            out = c.iff(self.state(f.left, k), self.state(f.right, k))
        else:                   # an atom of the state fragment: as the unrolling does it
            out = self.atomic(f, k)
        self.smemo[(id(f), k)] = (f, out)
        return out

    def canonical(self, facets: list[tuple[Fraction, Fraction, Fraction]]
                  ) -> list[tuple[Atom, bool] | bool]:
        """hx·px + hy·py <= c of each facet canonicalised once, at instant 0 (px@i
        sorts before py@i at every i, so only the names change with i: :meth:`facet`)."""
        return [atom_key({f"{PX}@0": hx, f"{PY}@0": hy}, False, h0) for hx, hy, h0 in facets]

    def facet(self, got: tuple[Atom, bool] | bool, i: int) -> int:
        """The literal of a :meth:`canonical` facet at instant i."""
        if isinstance(got, bool):
            return TRUE if got else -TRUE
        atom, positive = got
        # (made once per instant: each is asked for at k - 1, k and K; got lives in
        # self.walls or self.outside as long as this encoder, so its id is its name)
        hit = self.facets.get((id(got), i))
        if hit is None:
            coefs = tuple((f"{n.rsplit('@', 1)[0]}@{i}", x) for n, x in atom.coefs)
            moved = Atom(coefs, atom.strict, atom.const)
            hit = self.facets[(id(got), i)] = (moved, atom_id(moved))
        return self.cnf.literal(hit[0], positive, hit[1])

    def moved(self, vertices: Sequence[Any], out: int
              ) -> list[tuple[Fraction, Fraction, Fraction]]:
        """The facets h·p <= c + out·r·n of a polygon, each divided by its first
        non-zero coefficient's size (the same half-plane; computed once, not per K)."""
        got = []
        for hx, hy, h0 in edges(vertices):
            lead = abs(hx) if hx else abs(hy)
            got.append((hx / lead, hy / lead, (h0 + out * self.r * norm_lower(hx, hy)) / lead))
        return got

    def actions(self) -> None:
        c = self.cnf
        c.group = "actions"
        frame = [v.name for v in self.task.variables]
        for k in range(self.K):
            sel = [c.var(f"act={a.name}@{k}") for a in self.task.actions]
            c.exactly_one(sel)
        for a, act in enumerate(self.task.actions):
            primed = {n.key for n in A.walk(act.eff)
                      if isinstance(n, (A.Var, A.Prop)) and n.primes > 0}
            pre, eff = self.vec(act.pre), self.vec(act.eff)
            for k in range(self.K):
                s = c.var(f"act={act.name}@{k}")
                c.group = f"pre {act.name}"
                c.add((-s, pre[k]))
                c.group = f"eff {act.name}"
                c.add((-s, eff[k]))
                for y in frame:
                    if y not in primed:
                        c.add((-s, self.keep(y, k)))

    def keep(self, y: str, k: int) -> int:
        c, ty = self.cnf, self.types[y]
        if isinstance(ty, BoolType):
            return c.iff(c.var(f"{y}@{k}"), c.var(f"{y}@{k + 1}"))
        if isinstance(ty, (EnumType, IntType)):
            return c.and_([c.iff(self.ind(y, v, k), self.ind(y, v, k + 1))
                           for v in self.values(y)])
        return self.cmp("=", A.Var(y, 1), A.Var(y), k)

    def valuation(self, vals: Mapping[str, Any], i: int) -> int:
        out = []
        for name, v in vals.items():
            ty = self.types.get(name)
            if ty is None:
                raise Unsupported(f"unknown task variable '{name}'")
            if isinstance(ty, BoolType):
                x = self.cnf.var(f"{name}@{i}")
                out.append(x if v else -x)
            elif isinstance(ty, (EnumType, IntType)):
                out.append(self.ind(name, v, i))
            else:
                out.append(self.cmp("=", A.Var(name), A.Num(Fraction(v)), i))
        return self.cnf.and_(out)


class Unrolling:
    """The core's queries of one problem (or one pair) for K = 0, 1, … : what instant
    k and step k → k+1 add (domains, workspace, the segment's tunnels, the actions)
    is the same in the query of every K > k, so it is encoded once, and each K's
    query is that prefix with its end (instant K, the formulas unrolled to K, init,
    goal, requires, source, target) finished on a copy (:meth:`query`).  The query
    is the same as a fresh :func:`encode` gives: K's query only ever extends the
    steps 0..K-1 in the same order."""

    def __init__(self, spec: Spec, problem: Problem | str | None = None,
                 source: Mapping[str, Any] | None = None,
                 target: Mapping[str, Any] | None = None, task: str | None = None):
        if isinstance(problem, str):
            problem = spec.problem(problem)
        tname = problem.task if problem is not None else task
        if tname is None:
            raise Unsupported("no task to plan over")
        self.spec, self.problem, self.source, self.target = spec, problem, source, target
        self.task = spec.task(tname)
        self.formulas = [] if problem is None else (
            ([problem.init.formula] if problem.init is not None else [])
            + ([problem.goal.formula] if problem.goal is not None else [])
            + [cl.formula for cl in problem.require])
        self._fresh()

    def _fresh(self) -> None:
        self.e = _Encoder(self.spec, self.task)
        robot = self.e.robot
        if robot.start is None:
            raise Unsupported(f"robot '{robot.name}' has no start pose")
        self.start = (Fraction(robot.start[0]), Fraction(robot.start[1]))
        self.steps = 0
        early: dict[int, A.Node] = {}
        for f in self.formulas:
            for g in self.e.maximal_states(f):
                early.setdefault(id(g), g)
        self.e.early = list(early.values())

    def query(self, K: int) -> Query:
        """The query "a plan with exactly K steps exists"."""
        if K < self.steps:
            self._fresh()
        e = self.e
        while self.steps < K:
            e.step(self.steps)
            self.steps += 1
        prefix, early = e.cnf, e.smemo
        e.cnf, e.memo, e.smemo, e.K = prefix.fork(), {}, dict(early), K
        try:
            return self._finish(K)
        finally:
            e.cnf, e.memo, e.smemo = prefix, {}, early

    def _finish(self, K: int) -> Query:
        e, spec, t, problem = self.e, self.spec, self.task, self.problem
        source, target, start = self.source, self.target, self.start
        c = e.cnf
        e.domains(K)
        e.motion(K, K)                  # p@K alone: the finite semantics' x' at K is x@K
        if not e.stepwise:
            e.actions()
        e.require("start", e.point(start, 0))
        origins: dict[str, Any] = {"start": e.robot.pos, "actions": t.pos,
                                   "workspace": spec.workspace.pos if spec.workspace else None}
        origins.update({f"obstacle {o.name}": o.pos for o in spec.obstacles})
        for act in t.actions:
            origins[f"pre {act.name}"] = act.pre.pos or act.pos
            origins[f"eff {act.name}"] = act.eff.pos or act.pos
        if problem is not None:
            if problem.init is not None:
                e.require("init", e.vec(problem.init.formula)[0])
                origins["init"] = problem.init.pos
            if problem.goal is not None:
                e.require("goal", e.vec(problem.goal.formula)[K])
                origins["goal"] = problem.goal.pos
            for i, cl in enumerate(problem.require, start=1):
                e.require(f"require {i}", e.vec(cl.formula)[0])
                origins[f"require {i}"] = cl.pos
        if source:
            e.require("source", e.valuation(source, 0))
        if target:
            e.require("target", e.valuation(target, K))
        if source is not None or target is not None:
            e.require("return", e.point(start, K))
            origins["return"] = e.robot.pos
        q = Query(c.n, c.clauses, c.atoms, c.names, c.groups, origins, c.digest(), c.index)
        return q


def encode(spec: Spec, K: int, problem: Problem | str | None = None,
           source: Mapping[str, Any] | None = None, target: Mapping[str, Any] | None = None,
           task: str | None = None) -> Query:
    """The core's query "a plan with exactly K steps exists" for ``problem`` (a
    problem's init, goal and requires) or for the pair ``source`` → ``target`` of
    ``task`` (a computed mission move: the robot returns to its start); for many K
    of one problem in order, :class:`Unrolling` shares their common steps."""
    return Unrolling(spec, problem, source, target, task).query(K)


def _plus(a: Lin, b: Lin) -> Lin:
    coefs = dict(a[0])
    for v, x in b[0].items():
        coefs[v] = coefs[v] + x if v in coefs else x
    return {v: x for v, x in coefs.items() if x != 0}, a[1] + b[1] if b[1] else a[1]


def _scale(a: Lin, s: Fraction) -> Lin:
    if s == 1:
        return a
    return ({v: y for v, x in a[0].items() if (y := x * s) != 0}, a[1] * s)


def _product(xs: Sequence[int]) -> int:
    # the same product as lang.limits.product, on purpose: this is the trusted core's
    # encoding of the question a certificate answers, and it takes none of its rules
    # from the untrusted loader (here without a cap: the sizes are counted already)
    out = 1
    for x in xs:
        out *= x
    return out


def _holds(op: str, a: Fraction, b: Fraction) -> bool:
    return {"<": a < b, "<=": a <= b, "=": a == b, "!=": a != b, ">=": a >= b, ">": a > b}[op]


__all__ = ["Atom", "Query", "Unsupported", "Unrolling", "encode", "digest", "atom_key", "norm_lower", "edges"]
