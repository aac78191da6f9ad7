"""An independent reference solver for small abstract mission games (tests only).

It shares no code with ``rimmp_fm.mission``: it reads the model objects
(``Mission``, ``Command``, ``VarDecl`` and the formula AST) with its own
evaluator, enumerates moves by brute force over all valuations with its own
frame rule, prints formulas for Spot itself, builds the product with a
deterministic parity automaton of *any* parity kind Spot chooses, and solves
the parity game with its own Zielonka algorithm.

Semantics (DESIGN.md "Mission game"): turn-based, environment first, from
every state allowed by ``init``; a player with no enabled move loses; the word
is the sequence of all visited states, starting with the initial env-turn
state; a command ``g -> e`` leads from s to every s' with e(s, s') where the
variables primed nowhere in e keep their value.  Under the round reading
(``reads rounds``) the word is the sequence of the states the system's moves
enter: the initial vertices and the system-turn vertices read no letter.

Also: :class:`RandomMission`, a generator of random small games (random
formula trees over G, F, X, U, R, W, GF, FG, assume -> guarantee, disjunctive
effects, deadlocks, several initial states, enum variables).
"""
from __future__ import annotations

import itertools
import random
from fractions import Fraction

from rimmp_fm.lang.model import Clause, Command, Mission, VarDecl
from rimmp_fm.logic import ast as A
from rimmp_fm.logic.types import BOOL, BoolType, EnumType, IntType


# ------------------------------------------------------------ evaluation
def _term(t, s, s2):
    if isinstance(t, A.Num):
        return t.value
    if isinstance(t, A.Sym):
        return t.name
    if isinstance(t, A.Var):
        return (s2 if t.primes else s)[t.name]
    if isinstance(t, A.Neg):
        return -_term(t.arg, s, s2)
    a, b = _term(t.left, s, s2), _term(t.right, s, s2)
    return {A.Add: lambda: a + b, A.Sub: lambda: a - b, A.Mul: lambda: a * b}[type(t)]()


def ev(f, s, s2=None) -> bool:
    if isinstance(f, A.BoolConst):
        return f.value
    if isinstance(f, A.Prop):
        return bool((s2 if f.primes else s)[f.name])
    if isinstance(f, A.Cmp):
        a, b = _term(f.left, s, s2), _term(f.right, s, s2)
        if isinstance(a, str) or isinstance(b, str):
            assert f.op in ("=", "!=")
            return (a == b) == (f.op == "=")
        a, b = Fraction(a), Fraction(b)
        return {"<": a < b, "<=": a <= b, "=": a == b, "!=": a != b, ">=": a >= b,
                ">": a > b}[f.op]
    if isinstance(f, A.Not):
        return not ev(f.arg, s, s2)
    if isinstance(f, A.And):
        return all(ev(a, s, s2) for a in f.args)
    if isinstance(f, A.Or):
        return any(ev(a, s, s2) for a in f.args)
    if isinstance(f, A.Implies):
        return (not ev(f.left, s, s2)) or ev(f.right, s, s2)
    if isinstance(f, A.Iff):
        return ev(f.left, s, s2) == ev(f.right, s, s2)
    raise TypeError(type(f).__name__)


def _nodes(f):
    yield f
    for name in ("arg", "left", "right"):
        if hasattr(f, name):
            yield from _nodes(getattr(f, name))
    for a in getattr(f, "args", ()):
        yield from _nodes(a)


def _primed(f) -> set:
    return {n.name for n in _nodes(f) if isinstance(n, (A.Var, A.Prop)) and n.primes}


def _dom(t):
    if isinstance(t, BoolType):
        return [False, True]
    if isinstance(t, IntType):
        return list(range(t.lo, t.hi + 1))
    if isinstance(t, EnumType):
        return list(t.values)
    raise TypeError(t)


# ------------------------------------------------------------ the explicit game
class ExplicitGame:
    """All valuations; ``env[s]`` / ``sys[s]`` the successors of s for each player.

    With ``task`` (a mission over a task whose pre/eff have no position literal)
    the system's moves are the computed ones of DESIGN.md as the discrete
    planner sees them: every valuation some sequence of at most ``k_max``
    actions reaches (s itself included: the empty plan)."""

    def __init__(self, mission: Mission, task=None, k_max=None):
        self.names = [v.name for v in mission.variables]
        doms = [_dom(v.type) for v in mission.variables]
        self.states = [tuple(vals) for vals in itertools.product(*doms)]
        init = mission.init.formula if mission.init else A.TRUE
        self.initial = [s for s in self.states if ev(init, self.d(s))]
        self.env = {s: self._succ(mission.environment, s) for s in self.states}
        if task is None:
            self.sys = {s: self._succ(mission.system, s) for s in self.states}
        else:
            acts = [Command(a.name, a.pre, a.eff) for a in task.actions]
            self.sys = {s: self._reach(acts, s, k_max) for s in self.states}

    def _reach(self, acts, s, k_max) -> list:
        seen, frontier = {s}, [s]
        for _ in range(k_max):
            frontier = [t for u in frontier for t in self._succ(acts, u) if t not in seen]
            seen.update(frontier)
        return sorted(seen, key=self.states.index)

    def d(self, s) -> dict:
        return dict(zip(self.names, s))

    def _succ(self, cmds, s) -> list:
        out = set()
        ds = self.d(s)
        for c in cmds:
            if not ev(c.guard, ds):
                continue
            primed = _primed(c.effect)
            for s2 in self.states:
                ds2 = self.d(s2)
                if all(ds[n] == ds2[n] for n in self.names if n not in primed) \
                        and ev(c.effect, ds, ds2):
                    out.add(s2)
        return sorted(out, key=self.states.index)


# ------------------------------------------------------------ Spot text
def spot_text(f, atoms: dict) -> str:
    """Spot syntax; atoms become a0, a1, … (``atoms``: printed atom -> (name, atom))."""
    if isinstance(f, A.BoolConst):
        return "true" if f.value else "false"
    if isinstance(f, (A.Prop, A.Cmp)):
        key = repr(f)
        if key not in atoms:
            atoms[key] = (f"a{len(atoms)}", f)
        return atoms[key][0]
    if isinstance(f, A.Not):
        return f"(! {spot_text(f.arg, atoms)})"
    un = {A.Next: "X", A.Eventually: "F", A.Always: "G"}
    if type(f) in un:
        return f"({un[type(f)]} {spot_text(f.arg, atoms)})"
    bi = {A.Until: "U", A.Release: "R", A.WeakUntil: "W", A.Implies: "->", A.Iff: "<->"}
    if type(f) in bi:
        return f"({spot_text(f.left, atoms)} {bi[type(f)]} {spot_text(f.right, atoms)})"
    if isinstance(f, (A.And, A.Or)):
        op = " & " if isinstance(f, A.And) else " | "
        return "(" + op.join(spot_text(a, atoms) for a in f.args) + ")"
    raise TypeError(type(f).__name__)


class DPA:
    """A deterministic complete coloured parity automaton; ``step(q, state)`` ->
    (q', priority) with priorities normalised to *max even* (accepting iff the
    largest priority seen infinitely often is even)."""

    def __init__(self, formula, game: ExplicitGame):
        import spot
        import buddy  # noqa: E402  (spot puts buddy on the path)
        atoms: dict = {}
        text = spot_text(formula, atoms)
        aut = spot.translate(text, "parity", "deterministic", "complete", "colored")
        ok, is_max, is_odd = aut.acc().is_parity(True)
        if aut.num_sets() == 0 or aut.acc().is_t() or aut.acc().is_f():
            ok, is_max, is_odd = True, True, None
        assert ok and spot.is_deterministic(aut) and spot.is_complete(aut)
        self.aut, self.q0 = aut, aut.get_init_state_number()
        self.scc = spot.scc_info(aut)
        n = aut.num_sets()
        big = 2 * (n + 2)

        def prio(c):
            if is_odd is None:   # t (every run accepting) or f
                return 0 if aut.acc().is_t() else 1
            if is_max:
                return c + 1 if is_odd else c
            return big + 1 - c if is_odd else big - c
        self.prio = prio
        letters = {}
        for s in game.states:
            m = buddy.bddtrue
            for name, atom in atoms.values():
                v = aut.register_ap(name)
                m &= buddy.bdd_ithvar(v) if ev(atom, game.d(s)) else buddy.bdd_nithvar(v)
            letters[s] = m
        self.letters = letters
        self._bddfalse = buddy.bddfalse
        self._cache: dict = {}

    def step(self, q, s):
        key = (q, s)
        if key not in self._cache:
            hits = [(e.dst, list(e.acc.sets())) for e in self.aut.out(q)
                    if (e.cond & self.letters[s]) != self._bddfalse]
            assert len(hits) == 1, hits
            dst, cols = hits[0]
            if self.aut.num_sets() == 0 or self.aut.acc().is_t() or self.aut.acc().is_f():
                self._cache[key] = (dst, self.prio(None))
            elif not cols:   # Spot leaves edges between SCCs uncoloured: taken at most once
                assert self.scc.scc_of(q) != self.scc.scc_of(dst)
                self._cache[key] = (dst, 0)
            else:
                assert len(cols) == 1
                self._cache[key] = (dst, self.prio(cols[0]))
        return self._cache[key]


# ------------------------------------------------------------ Zielonka
def _attractor(V, succ, owner, player, target):
    """Vertices of the subgame V from which ``player`` forces a visit to ``target``."""
    attr = set(target)
    changed = True
    while changed:
        changed = False
        for v in V:
            if v in attr:
                continue
            out = [w for w in succ[v] if w in V]
            if (owner[v] == player and any(w in attr for w in out)) or \
                    (owner[v] != player and all(w in attr for w in out)):
                attr.add(v)
                changed = True
    return attr


def zielonka(V, succ, owner, prio):
    """(W0, W1): winning regions of max-parity (player 0 wins iff the largest
    priority seen infinitely often is even).  Every vertex of V has a successor in V."""
    if not V:
        return set(), set()
    d = max(prio[v] for v in V)
    p = d % 2
    U = {v for v in V if prio[v] == d}
    Ap = _attractor(V, succ, owner, p, U)
    W = zielonka(V - Ap, succ, owner, prio)
    if not W[1 - p]:
        res = [set(), set()]
        res[p] = set(V)
        return tuple(res)
    B = _attractor(V, succ, owner, 1 - p, W[1 - p])
    W2 = zielonka(V - B, succ, owner, prio)
    res = [set(), set()]
    res[p] = set(W2[p])
    res[1 - p] = set(W2[1 - p]) | B
    return tuple(res)


SYS_PLAYER, ENV_PLAYER = 0, 1


def product(mission: Mission, formula=None, task=None):
    """The parity game (succ, owner, prio, initial vertices) of the mission, or None
    if init allows no state.  Vertex (state, turn, q): q is the automaton state before
    reading the state's letter; a dead end leads to the sink its owner loses."""
    if formula is None:
        g = mission.guarantee.formula
        formula = g if mission.assume is None else A.Implies(mission.assume.formula, g)
    game = ExplicitGame(mission, task, mission.horizon)
    if not game.initial:
        return None
    dpa = DPA(formula, game)
    succ: dict = {}
    owner: dict = {}
    prio: dict = {}
    WIN, LOSE = ("sink", "sys wins"), ("sink", "env wins")
    succ[WIN], owner[WIN], prio[WIN] = [WIN], SYS_PLAYER, 0
    succ[LOSE], owner[LOSE], prio[LOSE] = [LOSE], SYS_PLAYER, 1
    rounds = mission.reads == "rounds"
    # "start": the environment's turn at an initial state (a vertex of its own: under the
    # round reading it reads no letter, while a later visit of the same state does)
    init = [(s, "start" if rounds else "env", dpa.q0) for s in game.initial]
    todo = list(init)
    seen = set(todo)
    while todo:
        v = todo.pop()
        s, turn, q = v
        if rounds and turn != "env":   # priority 0: the least, decides no infinite play
            q2, pr = q, 0
        else:
            q2, pr = dpa.step(q, s)
        prio[v] = pr
        owner[v] = SYS_PLAYER if turn == "sys" else ENV_PLAYER
        nxt = game.sys[s] if turn == "sys" else game.env[s]
        other = "env" if turn == "sys" else "sys"
        if not nxt:   # the mover has no move: it loses
            succ[v] = [LOSE if turn == "sys" else WIN]
            continue
        succ[v] = [(s2, other, q2) for s2 in nxt]
        for w in succ[v]:
            if w not in seen:
                seen.add(w)
                todo.append(w)
    return succ, owner, prio, init


def solve(mission: Mission, formula=None, task=None):
    """True iff the system wins from every initial state (None: no initial state).
    ``task``: the mission's moves are computed from it (see :class:`ExplicitGame`)."""
    game = product(mission, formula, task)
    if game is None:
        return None
    succ, owner, prio, init = game
    W0, _ = zielonka(set(succ), succ, owner, prio)
    return all(v in W0 for v in init)


def env_finds_odd_cycle(succ, prio, init) -> bool:
    """One-player check (the system's choices fixed): is a cycle whose largest
    priority is odd reachable from ``init``?"""
    reach, stack = set(init), list(init)
    while stack:
        for w in succ[stack.pop()]:
            if w not in reach:
                reach.add(w)
                stack.append(w)
    for p in {prio[v] for v in reach if prio[v] % 2}:
        sub = {v for v in reach if prio[v] <= p}
        for v in (v for v in sub if prio[v] == p):   # a cycle through v inside sub?
            seen, stack = set(), [w for w in succ[v] if w in sub]
            while stack:
                u = stack.pop()
                if u == v:
                    return True
                if u not in seen:
                    seen.add(u)
                    stack.extend(w for w in succ[u] if w in sub)
    return False


def solve_brute_force(mission: Mission, limit: int = 4096):
    """Like :func:`solve`, by trying every positional strategy of the system on the
    product (parity games are positionally determined); None if there are more
    than ``limit`` strategies or no initial state."""
    game = product(mission)
    if game is None:
        return None
    succ, owner, prio, init = game
    choice_vs = sorted((v for v in succ if owner[v] == SYS_PLAYER and len(succ[v]) > 1), key=repr)
    n = 1
    for v in choice_vs:
        n *= len(succ[v])
    if n > limit:
        return None
    for picks in itertools.product(*(succ[v] for v in choice_vs)):
        fixed = dict(succ)
        fixed.update({v: [w] for v, w in zip(choice_vs, picks)})
        if not env_finds_odd_cycle(fixed, prio, init):
            return True
    return False


# ------------------------------------------------------------ random missions
DEPTHS = (1, 2, 3)


def _n(v) -> A.Num:
    return A.Num(Fraction(v))


class RandomMission:
    """A random small abstract game, more varied than ``mission_cases.RandomGame``:
    enum variables, false guards (deadlocks), negated and disjunctive effects,
    out-of-domain effects, random temporal formula trees for assume and guarantee."""

    def __init__(self, seed: int):
        self.r = r = random.Random(seed)
        self.vars = []
        for k in range(r.choice((1, 1, 2))):
            kind = r.random()
            if kind < 0.45:
                self.vars.append(VarDecl(f"x{k}", IntType(0, r.choice((1, 2, 3)))))
            elif kind < 0.8:
                self.vars.append(VarDecl(f"b{k}", BOOL))
            else:
                self.vars.append(VarDecl(f"e{k}", EnumType("S", ("red", "green", "blue"))))

    def atom(self, primed: bool = False):
        r = self.r
        v = r.choice(self.vars)
        p = 1 if primed else 0
        if v.type == BOOL:
            a = A.Prop(v.name, p)
            return a if r.random() < 0.5 else A.Not(a)
        if isinstance(v.type, EnumType):
            return A.Cmp(r.choice(("=", "!=")), A.Var(v.name, p), A.Sym(r.choice(v.type.values)))
        x = A.Var(v.name, p)
        hi = v.type.hi
        if primed:
            c = r.random()
            if c < 0.45:
                return A.Cmp("=", x, _n(r.randint(0, hi)))
            if c < 0.85:   # may leave the domain: then no successor
                return A.Cmp("=", x, (A.Add if c < 0.65 else A.Sub)(A.Var(v.name), _n(1)))
            return A.Cmp(r.choice(("<", ">=", "!=")), x, _n(r.randint(0, hi)))
        return A.Cmp(r.choice(("=", "!=", "<", ">=", "<=", ">")), x, _n(r.randint(0, hi)))

    def guard(self):
        c = self.r.random()
        if c < 0.3:
            return A.TRUE
        if c < 0.37:
            return A.FALSE
        if c < 0.8:
            return self.atom()
        return A.And((self.atom(), self.atom()))

    def effect(self):
        c = self.r.random()
        if c < 0.12:
            return A.TRUE
        if c < 0.5:
            return self.atom(True)
        if c < 0.75:   # the mover's choice
            return A.Or((self.atom(True), self.atom(True)))
        if c < 0.9:
            return A.And((self.atom(True), self.atom(True)))
        return A.Not(self.atom(True))

    def commands(self, prefix):
        return tuple(Command(f"{prefix}{k}", self.guard(), self.effect())
                     for k in range(self.r.randint(1, 3)))

    def ltl(self, depth: int):
        r = self.r
        if depth == 0 or r.random() < 0.25:
            return self.atom()
        c = r.random()
        sub = lambda: self.ltl(depth - 1)  # noqa: E731
        if c < 0.12:
            return A.Next(sub())
        if c < 0.26:
            return A.Eventually(sub())
        if c < 0.40:
            return A.Always(sub())
        if c < 0.50:
            return A.Always(A.Eventually(sub()))
        if c < 0.58:
            return A.Eventually(A.Always(sub()))
        if c < 0.66:
            return A.Until(sub(), sub())
        if c < 0.70:
            return A.Release(sub(), sub())
        if c < 0.74:
            return A.WeakUntil(sub(), sub())
        if c < 0.80:
            return A.Not(sub())
        if c < 0.88:
            return A.And((sub(), sub()))
        if c < 0.95:
            return A.Or((sub(), sub()))
        return A.Implies(sub(), sub())

    def mission(self) -> Mission:
        r = self.r
        guarantee = self.ltl(r.choice(DEPTHS))
        assume = None
        if r.random() < 0.4:
            assume = r.choice((lambda: A.Always(A.Eventually(self.atom())),
                               lambda: A.Always(self.atom()),
                               lambda: A.Eventually(A.Always(self.atom())),
                               lambda: self.ltl(2)))()
        c = r.random()
        init = (A.TRUE if c < 0.3 else self.atom() if c < 0.75 else
                A.Or((self.atom(), self.atom())))
        m = Mission(None, None, tuple(self.vars), Clause(init), None, self.commands("s"),
                    self.commands("e"), None, None if assume is None else Clause(assume),
                    Clause(guarantee))
        if not ExplicitGame(m).initial:
            m = Mission(None, None, tuple(self.vars), Clause(A.TRUE), None, m.system,
                        m.environment, None, m.assume, m.guarantee)
        return m
