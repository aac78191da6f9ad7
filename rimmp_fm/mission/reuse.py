"""When two ITMP calls of the mission graph are the same problem, and how a plan moves over.

The mission graph asks ITMP (seed Alg. 2) for a plan from every state s to
every candidate t.  The query (:mod:`rimmp_fm.tmp.formulas`) is the geometry
(the same for every pair), the robot's start pose at instant 0 and at K (the
same for every pair), the grounded actions' pre/eff with the frame rule, and
the valuations s at 0 and t at K.  Two facts make many pairs the *same*
problem, so that one ITMP answer decides them all exactly — status, shortest
K and the status of every horizon:

**Frozen variables (residual problem).**  Let W be a set of task variables
with s|W = t|W = w such that every action whose eff primes a variable of W
has a pre that is false once W is replaced by w (Kleene evaluation: false
whatever the other variables and the robot position are).  Then on every
plan of (s, t) the variables of W keep the value w: at instant 0 they do,
and an action that fires at a state where W = w has a satisfiable pre there,
so it primes nothing in W and the frame rule keeps W.  Hence the query is,
at every K, equivalent to the *residual* query over V = X ∖ W: every action's
pre and eff with W := w (a dead action — pre false — is never selected),
from s|V to t|V.  Two pairs with the same V, the same s|V and t|V, the same
dead actions and, for every live action, the same values of the W-variables
it mentions have the same residual query: their plans correspond one to one
(replace the values of W), at every K.  :meth:`ProblemKeys.key` is that
quadruple; W is the greatest such set (a fixpoint from {x : s[x] = t[x]}).

**Symmetric objects.**  A permutation π of the task variables (same types)
that maps the set of grounded actions onto itself — π(pre_i), π(eff_i) is
syntactically the pre and eff of an action j — maps every plan of (s, t) to
a plan of (π s, π t) of the same K (action i becomes j, the frame rule maps
with it, the geometry and start pose do not mention task variables).  The
candidates are the permutations of the elements of a declared set (``set
objects = {o1, o2, o3}``) applied to the indices of the variable names
(``loc[o1]`` ↔ ``loc[o2]``); each one is verified on the grounded actions
before it is used (:meth:`Symmetry.automorphism`).  Only the ITMP problem
has to be invariant: the arena itself is built over every state as before
(the mission formula, which may well tell the objects apart, is not
touched), so the graph is the same graph.  Quotienting the *game* by the
orbits would need the mission formula invariant too; that is not done.

A pair is mapped to its representative ρ = σ(s, t) (σ sorts the symmetric
elements by their values), and the key of ρ is looked up.  A plan found for
one member of a class is carried to every other member (values of W
replaced, σ undone) and re-checked by the independent plan checker
(:func:`rimmp_fm.check.plan.check_plan`) before it is used; an UNSAT answer
(every horizon UNSAT) is carried as it is.  A carried plan the checker
rejects is not used (the pair is asked directly, and the rejection counted).
A carried UNSAT rests on the argument above, as an ITMP UNSAT rests on the
solver: neither is re-checked at production time, and the audit re-runs,
on two solvers, every refuted pair a counter-strategy relies on
(``certify.auditing.auditor``), carried or not.  An "unknown" is never carried.

What the reuse does not assume: that the objects are symmetric for the
mission (only the task's grounded actions are compared), that the robot's
start pose differs between pairs (it does not: every computed move starts
and ends there), or anything about the planner except that its answer is
a function of the ITMP problem (``ItmpPlanner.reuse``).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field
from fractions import Fraction
from types import SimpleNamespace
from typing import Any, Mapping

from ..check.moves import holds
from ..logic import ast as A
from .states import primed_variables

UNKNOWN = None   # the third value of the Kleene evaluation


def _key_parts(key: str) -> tuple[str, tuple[str, ...]]:
    """``loc[o1,W2]`` -> ("loc", ("o1", "W2")); ``busy`` -> ("busy", ())."""
    if key.endswith("]") and "[" in key:
        name, _, idx = key[:-1].partition("[")
        return name, tuple(idx.split(","))
    return key, ()


def _mentioned(f) -> set[str]:
    return {n.key for n in A.walk(f) if isinstance(n, (A.Var, A.Prop))}


# ------------------------------------------------------------ Kleene evaluation
def kleene(f, w: Mapping[str, Any]) -> bool | None:
    """``f`` under the partial valuation ``w`` of unprimed variables: True, False, or
    UNKNOWN when the value depends on anything else (other variables, primed ones,
    the robot position).  False means false under every completion.  It is the
    trusted core's evaluator (:func:`rimmp_fm.check.moves.holds`, with no successor
    state: primed atoms, ``inside`` and ``stay`` are unknown)."""
    try:
        return holds(f, w)
    except ValueError:   # a temporal operator: not a state formula, not decided here
        return UNKNOWN


# ------------------------------------------------------------ frozen variables
@dataclass(frozen=True)
class _Act:
    name: str
    pre: Any
    eff: Any
    primed: frozenset
    mentions: tuple[str, ...]


class ProblemKeys:
    """The residual-problem key of a (source, target) pair over one task."""

    def __init__(self, task):
        self.names = tuple(v.name for v in task.variables)
        self.acts = tuple(_Act(a.name, a.pre, a.eff, frozenset(primed_variables(a.eff)),
                               tuple(sorted(_mentioned(a.pre) | _mentioned(a.eff))))
                          for a in task.actions)
        self._frozen: dict = {}

    def frozen(self, s: Mapping, t: Mapping) -> tuple[frozenset, tuple[bool, ...]]:
        """The greatest W (see the module doc) and, per action, whether it is dead
        (kept per pair: classifying and carrying ask for the same pairs)."""
        memo = (tuple(s[x] for x in self.names), tuple(t[x] for x in self.names))
        got = self._frozen.get(memo)
        if got is None:
            got = self._frozen[memo] = self._fixpoint(s, t)
        return got

    def _fixpoint(self, s: Mapping, t: Mapping) -> tuple[frozenset, tuple[bool, ...]]:
        W = {x for x in self.names if s[x] == t[x]}
        while True:
            w = {x: s[x] for x in W}
            drop = set()
            for a in self.acts:
                if a.primed & W and kleene(a.pre, w) is not False:
                    drop |= a.primed & W
            if not drop:
                break
            W -= drop
        w = {x: s[x] for x in W}
        return frozenset(W), tuple(kleene(a.pre, w) is False for a in self.acts)

    def key(self, s: Mapping, t: Mapping) -> tuple:
        """Equal keys: the same ITMP problem up to the values of the frozen variables."""
        W, dead = self.frozen(s, t)
        V = tuple(x for x in self.names if x not in W)
        per_action = tuple(None if d else tuple((x, s[x]) for x in a.mentions if x in W)
                           for a, d in zip(self.acts, dead))
        return (V, tuple(s[x] for x in V), tuple(t[x] for x in V), per_action)

    def frozen_set(self, s: Mapping, t: Mapping) -> frozenset:
        return self.frozen(s, t)[0]


# ------------------------------------------------------------ symmetry
def _rename_formula(f, ren: Mapping[str, str]):
    """``f`` with every variable named in ``ren`` renamed (the grounded form is kept:
    a name with its index, ``loc[o1]``, or name and index apart)."""
    def node(n):
        if isinstance(n, (A.Var, A.Prop)) and n.key in ren:
            new = ren[n.key]
            if n.index is None:
                return type(n)(new, n.primes, None, pos=n.pos)
            base, idx = _key_parts(new)
            return type(n)(base, n.primes, ",".join(idx) or None, pos=n.pos)
        return n
    return A.transform(f, node)


def _root(parent: dict, e: str) -> str:
    while parent[e] != e:
        e = parent[e]
    return e


@dataclass
class Symmetry:
    """Verified permutations of the task variables that map the grounded actions onto
    themselves (symmetric objects), and the canonical representative of a pair."""

    names: tuple[str, ...]
    types: dict
    actions: tuple                                 # (name, pre, eff) of every action
    #: per set: the elements that are interchangeable (components of verified swaps)
    classes: tuple[tuple[str, ...], ...] = ()
    _auto: dict = field(default_factory=dict, repr=False)
    _by_body: dict = field(default_factory=dict, repr=False)

    @classmethod
    def of(cls, task, sets: Mapping[str, tuple[str, ...]]) -> "Symmetry":
        names = tuple(v.name for v in task.variables)
        sym = cls(names, task.var_types(), tuple((a.name, a.pre, a.eff) for a in task.actions))
        sym._by_body = {}
        for name, pre, eff in sym.actions:
            sym._by_body.setdefault((pre, eff), name)
        classes = []
        for _set, elems in sorted(sets.items()):
            elems = tuple(e for e in elems if sym._single_index(e))
            parent = {e: e for e in elems}   # union-find over the verified swaps
            for i, a in enumerate(elems):
                for b in elems[i + 1:]:
                    ra, rb = _root(parent, a), _root(parent, b)
                    if ra != rb and sym.automorphism({a: b, b: a}) is not None:
                        parent[rb] = ra
            comps: dict = {}
            for e in elems:
                comps.setdefault(_root(parent, e), []).append(e)
            classes.extend(tuple(sorted(c)) for c in comps.values() if len(c) > 1)
        sym.classes = tuple(classes)
        return sym

    def _single_index(self, e: str) -> bool:
        """``e`` is the index of some variable, at most once per variable name."""
        hits = [idx.count(e) for _n, idx in map(_key_parts, self.names)]
        return any(hits) and max(hits) <= 1

    def variable_map(self, elem_map: Mapping[str, str]) -> dict[str, str] | None:
        """The variable renaming of an element permutation, or None if it leaves the
        task variables (a renamed name that is no variable, or of another type)."""
        out = {}
        for x in self.names:
            base, idx = _key_parts(x)
            if not any(i in elem_map for i in idx):
                continue
            y = f"{base}[{','.join(elem_map.get(i, i) for i in idx)}]"
            if y not in self.types or self.types[y] != self.types[x]:
                return None
            out[x] = y
        if len(set(out.values())) != len(out) or set(out.values()) != set(out):
            return None
        return out

    def automorphism(self, elem_map: Mapping[str, str]) -> dict | None:
        """``{"vars": variable -> image, "actions": action -> image}`` of the element
        permutation if it maps the grounded actions onto themselves (every renamed
        pre/eff is syntactically an action's), None otherwise.  Cached."""
        key = tuple(sorted(elem_map.items()))
        if key in self._auto:
            return self._auto[key]
        out = None
        vmap = self.variable_map(elem_map)
        if vmap is not None:
            amap = {}
            for name, pre, eff in self.actions:
                body = (_rename_formula(pre, vmap), _rename_formula(eff, vmap))
                img = self._by_body.get(body)
                if img is None:
                    amap = None
                    break
                amap[name] = img
            if amap is not None and len(set(amap.values())) == len(amap):
                out = {"vars": vmap, "actions": amap}
        self._auto[key] = out
        return out

    def canonical(self, s: Mapping, t: Mapping) -> tuple[dict, dict, dict | None]:
        """(σ s, σ t, σ) with σ the verified automorphism that sorts every class of
        symmetric elements by their (source, target) values; σ None: the identity."""
        if not self.classes:
            return dict(s), dict(t), None
        def column(e: str) -> list:   # what the pair says about element e
            cells = []
            for x in self.names:
                base, idx = _key_parts(x)
                if e in idx:
                    cells.append((base, idx.index(e), repr(s[x]), repr(t[x])))
            return sorted(cells)
        elem_map = {}
        for cls_ in self.classes:
            order = sorted(cls_, key=lambda e: (column(e), e))
            elem_map.update({e: c for e, c in zip(order, cls_) if e != c})
        if not elem_map:
            return dict(s), dict(t), None
        auto = self.automorphism(elem_map)
        if auto is None:
            return dict(s), dict(t), None
        vm = auto["vars"]
        return ({vm.get(x, x): v for x, v in s.items()},
                {vm.get(x, x): v for x, v in t.items()}, auto)


# ------------------------------------------------------------ carrying a plan over
def carry_states(states: list[dict], frozen_values: Mapping[str, Any],
                 auto_inverse: Mapping[str, str] | None) -> list[dict]:
    """The states of a representative's plan as states of another class member:
    the frozen variables take the member's values, then σ⁻¹ renames the variables."""
    out = []
    for st in states:
        u = dict(st)
        u.update(frozen_values)
        if auto_inverse:
            u = {auto_inverse.get(x, x): v for x, v in u.items()}
        out.append(u)
    return out


def inverse(auto: dict | None) -> dict | None:
    if auto is None:
        return None
    return {"vars": {y: x for x, y in auto["vars"].items()},
            "actions": {b: a for a, b in auto["actions"].items()}}


def plan_view(plan: Mapping, states: list[dict], actions: list[str], task: str,
              geometry: tuple | None = None):
    """What :func:`~rimmp_fm.check.plan.check_plan` reads, from a plan record.
    ``geometry``: the record's (waypoints, tunnels) as :func:`plan_geometry` gave them."""
    pts, tuns = geometry if geometry is not None else plan_geometry(plan)
    return SimpleNamespace(actions=list(actions), waypoints=pts, tunnels=tuns,
                           states=states, task=task)


def plan_geometry(plan: Mapping) -> tuple[tuple, tuple]:
    """A record's waypoints (Fractions) and tunnels as tuples: immutable, so the plan
    checker's cache can parse them once for every plan carried from this record."""
    pts = tuple((Fraction(x), Fraction(y)) for x, y in plan.get("waypoints", []))
    return pts, tuple(tuple(map(tuple, t)) for t in plan.get("tunnels", []))


# ------------------------------------------------------------ the mission graph's cache
class PlanReuse:
    """The ITMP answers of the mission graph by problem class (see the module doc).

    :meth:`classify` gives a pair's class key and representative; the mission
    graph asks ITMP once per class (for the representative) and :meth:`carry`
    turns the answer into the answer of every other member.  ``answers`` maps
    a key to (representative source, representative target, record); a SAT
    record must carry the plan's ``states`` (as :func:`~.planners.plan_record`
    keeps them) to be carried.
    """

    def __init__(self, spec, task):
        self.spec, self.task = spec, task
        self.keys = ProblemKeys(task)
        self.answers: dict = {}
        self.workers = 1   # > 1: the mission graph has the planner carry in its workers
        self._geometries: dict = {}

    def _geometry(self, plan: dict) -> tuple:
        """:func:`plan_geometry` of a record, once per record object (kept alive here,
        so its id is not reused)."""
        hit = self._geometries.get(id(plan))
        if hit is None or hit[0] is not plan:
            hit = self._geometries[id(plan)] = (plan, plan_geometry(plan))
        return hit[1]

    @functools.cached_property
    def checks(self):
        """The plan checker's shared work: the carried plans of one class keep their
        waypoints and tunnels, so their exact motion check runs once per class (and
        process); the discrete states are re-checked for every pair."""
        from ..check.plan import CheckCache
        return CheckCache(self.spec)

    @functools.cached_property
    def sym(self) -> Symmetry:
        """The verified symmetries, found on first use: only :meth:`classify` needs
        them, not the workers that only :meth:`carry`."""
        return Symmetry.of(self.task, getattr(self.spec, "sets", {}) or {})

    def classify(self, s: Mapping, t: Mapping) -> tuple:
        """(key, σ s, σ t, σ) of the pair (s, t) (σ None: the identity)."""
        rs, rt, auto = self.sym.canonical(s, t)
        return self.keys.key(rs, rt), rs, rt, auto

    def carry(self, entry: tuple, s: Mapping, t: Mapping, rs: Mapping, rt: Mapping,
              auto: dict | None) -> dict | None:
        """The record of (s, t) from its class's answer ``entry``, or None when it cannot
        be carried (an unknown answer, a plan without states, or a carried plan the
        independent checker rejects: then the pair must be asked itself)."""
        from ..check.plan import check_plan
        _rep_s, _rep_t, rec = entry
        if rec["status"] == "unsat":
            return {"status": "unsat", "plan": rec["plan"]}
        states = rec.get("states")
        if rec["status"] != "sat" or not states:
            return None
        W = self.keys.frozen_set(rs, rt)
        inv = inverse(auto)
        moved = carry_states(states, {x: rs[x] for x in W}, inv["vars"] if inv else None)
        acts = list(rec["plan"].get("actions", []))
        if inv:
            acts = [inv["actions"].get(a, a) for a in acts]
        view = plan_view(rec["plan"], moved, acts, self.task.name, self._geometry(rec["plan"]))
        chk = check_plan(self.spec, view, None, dict(s), dict(t), self.task.name,
                         cache=self.checks)
        if not chk.ok:
            return None
        return {"status": "sat", "plan": dict(rec["plan"], actions=acts), "states": moved}


_REUSE: dict = {}   # per process: id(spec) -> (spec, PlanReuse)


def carry_all(spec, items) -> list[dict | None]:
    """:meth:`PlanReuse.carry` of every (record, s, t, σ s, σ t, σ) item, where the planner
    runs (a worker: the carried plans' checks run in parallel)."""
    got = _REUSE.get(id(spec))
    if got is None or got[0] is not spec:
        task = spec.task(spec.mission.task)
        got = _REUSE[id(spec)] = (spec, PlanReuse(spec, task))
    reuse = got[1]
    return [reuse.carry((None, None, rec), s, t, rs, rt, auto)
            for rec, s, t, rs, rt, auto in items]
