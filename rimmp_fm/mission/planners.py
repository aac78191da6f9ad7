"""Planners for computed system moves: ``planner(spec, source, target) -> PlanResult``.

A computed move m → m′ (DESIGN.md "Mission game") exists iff ITMP finds a task
plan from m to m′ with the robot leaving and returning to its start pose.
A planner is any picklable callable taking the spec and two dicts from task
variable names to values and returning an object with ``.status`` ("sat",
"unsat" or "unknown"), ``.actions`` and ``.to_json()`` — the shape of
``rimmp_fm.tmp.plan``'s ``PlanResult``.

:class:`ItmpPlanner` calls ITMP (imported lazily: the tmp package may be
absent).  :class:`DiscretePlanner` plans in the geometry-free relaxation
(:mod:`.relax`); it is *not* a motion planner — it exists so that the mission
graph machinery can be exercised fast and deterministically.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field

from ..errors import SolverNotAvailable


@dataclass(frozen=True)
class SimplePlan:
    """A plan result with the PlanResult fields the mission graph uses."""

    status: str
    actions: tuple[str, ...] = ()
    k: int | None = None

    def to_json(self) -> dict:
        return {"status": self.status, "k": self.k, "actions": list(self.actions)}


@dataclass(frozen=True)
class Targets:
    """Several targets for one source: a planner with ``batches = True`` takes this
    in place of one target and answers with a :class:`PlanBatch` (plain data)."""

    targets: tuple[dict, ...]
    #: a sound lower bound on K per target (the relaxation's distance), or None
    lower: tuple[int, ...] | None = None


class PlanBatch(list):
    """The answers of a batched planner call, one per target, in target order."""


@dataclass(frozen=True)
class Carry:
    """Answers to carry to other pairs of their problem class (:mod:`.reuse`), given in
    place of a target: ``items`` are (record, source, target, σ source, σ target, σ).
    A planner with ``reuse`` answers with a :class:`PlanBatch`, one record per item;
    an item that cannot be carried (or whose carried plan the independent checker
    rejects) comes back with the status :data:`NOT_CARRIED`."""

    items: tuple


NOT_CARRIED = "not carried"


class CarriedRecord:
    """A record that is already plain data (a carried answer), shaped like a PlanResult
    for :func:`plan_record`."""

    def __init__(self, rec: dict | None):
        self.rec = rec or {"status": "unknown", "plan": {"status": "unknown",
                                                         "reason": NOT_CARRIED}}
        self.status = self.rec["status"]
        self.states = self.rec.get("states")

    def to_json(self) -> dict:
        return self.rec["plan"]


BATCH = "batch"


def plan_record(result) -> dict:
    """A plain, picklable ``{"status", "plan"}`` record of a PlanResult-like object
    (for a :class:`PlanBatch`: ``{"status": "batch", "records": [...]}``)."""
    if isinstance(result, PlanBatch):
        return {"status": BATCH, "records": [plan_record(r) for r in result]}
    status = str(getattr(result, "status", "unknown"))
    if status not in ("sat", "unsat", "unknown"):
        status = "unknown"
    data = result.to_json() if hasattr(result, "to_json") else None
    if isinstance(data, str):
        data = json.loads(data)
    if data is None:
        data = {"status": status, "actions": list(getattr(result, "actions", ()) or ())}
    from ..tmp.result import strip_timings   # lazy, like the tmp import below
    # without wall-clock fields, so the mission graph is reproducible
    rec = {"status": status, "plan": strip_timings(data)}
    states = getattr(result, "states", None)
    if status == "sat" and states:   # what carrying the plan to another pair needs (.reuse)
        rec["states"] = [dict(s) for s in states]
    return rec


@dataclass(frozen=True)
class ItmpPlanner:
    """ITMP (seed Alg. 2) through ``rimmp_fm.tmp.plan``.

    With ``batches`` (the default) the mission graph sends all candidate
    targets of one source at once (:class:`Targets`), planned in one
    incremental session by ``rimmp_fm.tmp.itmp.plan_targets``: the same
    answers as one ``plan`` per pair, for the encoding cost of one.  With
    ``reuse`` (the default) it asks once per class of pairs that are the
    same ITMP problem (frozen variables, symmetric objects: :mod:`.reuse`)
    and carries the answer to the other members, each carried plan
    re-checked by the independent plan checker.  ``reuse`` is only sound for
    a planner whose answer is a function of the ITMP problem; a planner
    without the attribute is asked for every pair.  ``carries``: it also
    re-checks carried plans itself when given a :class:`Carry` (so the checks
    run in the workers with ``--jobs N`` or dask).  ``timeout``: seconds per
    solver call (one K), as for ``rimmp_fm.tmp.plan``.
    """

    backend: str = "z3"
    k_max: int | None = None
    batches: bool = True
    reuse: bool = True
    carries: bool = True
    timeout: float | None = None

    def __call__(self, spec, source: dict, target):
        try:
            from ..tmp import itmp
        except ImportError:
            raise SolverNotAvailable("computed system moves need ITMP (rimmp_fm.tmp.plan), "
                                     "which is not available in this installation") from None
        if isinstance(target, Carry):   # in this process: the checks run in the workers
            from .reuse import carry_all
            return PlanBatch(CarriedRecord(r) for r in carry_all(spec, target.items))
        if isinstance(target, Targets):
            return PlanBatch(itmp.plan_targets(spec, source, target.targets,
                                               backend=self.backend, k_max=self.k_max,
                                               timeout=self.timeout, lower=target.lower))
        return itmp.plan(spec, source=source, target=target, backend=self.backend,
                         k_max=self.k_max, timeout=self.timeout)


@dataclass
class DiscretePlanner:
    """A plan in the discrete relaxation (ignores geometry; for tests and quick looks)."""

    k_max: int | None = None
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __getstate__(self):
        return {"k_max": self.k_max}

    def __setstate__(self, d):
        self.k_max, self._cache = d["k_max"], {}

    def __call__(self, spec, source: dict, target: dict) -> SimplePlan:
        from .relax import Relaxation
        from .states import StateSpace
        key = id(spec)
        if key not in self._cache:
            task = spec.task(spec.mission.task)
            space = StateSpace.of(task.variables)
            self._cache = {key: (space, Relaxation.of(task, space, self.k_max), spec)}
        space, rel, _ = self._cache[key]
        s, t = space.from_dict(source), space.from_dict(target)
        parent: dict = {s: None}
        frontier, depth = [s], 0
        while frontier and t not in parent and (rel.k_max is None or depth < rel.k_max):
            depth += 1
            nxt = []
            for u in frontier:
                for act in rel.actions:
                    for v in act.successors(u):
                        if v not in parent:
                            parent[v] = (u, act.name)
                            nxt.append(v)
            frontier = nxt
        if t not in parent:
            return SimplePlan("unsat")
        acts = []
        u = t
        while parent[u] is not None:
            u, name = parent[u]
            acts.append(name)
        return SimplePlan("sat", tuple(reversed(acts)), len(acts))
