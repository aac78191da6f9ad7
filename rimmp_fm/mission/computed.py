"""Computed system moves (seed Sec. V-A, Alg. 1): m → m′ iff ITMP plans it.

For a system-turn state m the candidates are every other valuation m′ of the
task variables.  A candidate not reachable from m in the discrete relaxation
(:mod:`.relax`) is *pruned* (soundly: no plan exists); the rest are *sent*
to the planner.  m → m is always a move (the empty plan, named ``stay``).
A SAT answer adds the move named ``plan`` with its plan record (the witness,
kept apart from the name so that the graph does not depend on which plan
ITMP found); UNSAT adds nothing and is recorded in ``refuted`` (the
independent check of a counter-strategy asks for an ITMP answer for every
pair its own relaxation cannot rule out); ``unknown`` adds nothing and is
recorded, so the arena is then an under-approximation of the system's moves.

With a :class:`~.reuse.PlanReuse` the pairs that are the same ITMP problem
(frozen variables, symmetric objects) are asked once per class and the
answer carried to the others (each carried plan re-checked by the
independent plan checker): the same moves, refuted pairs and shortest K.
``work`` counts what was done: planner calls (``sessions`` when batched),
pairs ``asked`` to ITMP, pairs ``reused`` (of which ``by_symmetry`` through
a permutation of symmetric objects), problem ``classes``, ``rejected``
carried plans (asked again; none expected).
"""
from __future__ import annotations

from collections import Counter
from typing import Sequence

from .planners import BATCH, Targets
from .progress import PairProgress
from .relax import Relaxation
from .states import StateSpace

STAY = "stay"
EMPTY_PLAN = {"status": "sat", "k": 0, "actions": []}


PLAN = "plan"


class ComputedMoves:
    """The system-move oracle for :func:`~.arena.build_arena` over a task."""

    def __init__(self, space: StateSpace, relaxation: Relaxation, runner,
                 progress: PairProgress | None = None, batches: bool = False,
                 reuse=None):
        self.space, self.relaxation, self.runner = space, relaxation, runner
        self.batches = batches  # one planner call per source (planner.batches)
        self.reuse = reuse      # a .reuse.PlanReuse, or None: ask every pair
        self.progress = progress or PairProgress(False)
        self.plans: dict[tuple[tuple, tuple], dict] = {}
        #: the states of every plan found or carried (what a certificate bundle re-checks)
        self.witnesses: dict[tuple[tuple, tuple], list[dict]] = {}
        self.unknown: list[tuple[tuple, tuple]] = []
        self.refuted: list[tuple[tuple, tuple]] = []
        self.stats: Counter = Counter()

    def __call__(self, batch: Sequence[tuple]) -> dict[tuple, list[tuple[tuple, str]]]:
        space = self.space
        pairs: list[tuple[tuple, tuple]] = []
        layer_total = layer_pruned = 0
        for s in batch:
            reach = self.relaxation.reachable(s)
            cands = [t for t in space.sort(reach) if t != s]
            layer_total += space.size() - 1
            layer_pruned += space.size() - 1 - len(cands)
            pairs.extend((s, t) for t in cands)
        self.stats["pairs"] += layer_total
        self.stats["pruned"] += layer_pruned
        self.stats["sent"] += len(pairs)
        self.progress.add_pairs(layer_total, layer_pruned)
        records = self._reused(pairs) if self.reuse is not None else self._ask(pairs)
        out: dict[tuple, list[tuple[tuple, str]]] = {s: [(s, STAY)] for s in batch}
        for s in batch:
            self.plans[(s, s)] = dict(EMPTY_PLAN)
        for (s, t), rec in zip(pairs, records):
            self.stats[rec["status"]] += 1
            if rec["status"] == "sat":
                out[s].append((t, PLAN))
                self.plans[(s, t)] = rec["plan"]   # the record's states stay out of the plan
                if rec.get("states"):
                    self.witnesses[(s, t)] = rec["states"]
            elif rec["status"] == "unknown":
                self.unknown.append((s, t))
            else:
                self.refuted.append((s, t))
        return {s: sorted(ms, key=lambda m: space.key(m[0])) for s, ms in out.items()}

    def _ask(self, pairs: list[tuple[tuple, tuple]], ticks: bool = True) -> list[dict]:
        """The planner's records of ``pairs`` (in order): one call per source or per pair.
        ``ticks``: advance the progress bar per answer (not for pairs outside the layer)."""
        space = self.space
        self.stats["asked"] += len(pairs)
        tick = self.progress.done if ticks else (lambda status: None)
        if self.batches:
            return self._batched(pairs, tick)
        self.stats["calls"] += len(pairs)
        return self.runner.run([(space.as_dict(s), space.as_dict(t)) for s, t in pairs],
                               lambda rec: tick(rec["status"]))

    def _reused(self, pairs: list[tuple[tuple, tuple]]) -> list[dict]:
        """The records of ``pairs``, asking ITMP once per problem class (:mod:`.reuse`)."""
        space, reuse = self.space, self.reuse
        cls = [reuse.classify(space.as_dict(s), space.as_dict(t)) for s, t in pairs]
        ask: dict = {}
        for key, rs, rt, _auto in cls:
            if key not in reuse.answers and key not in ask:
                ask[key] = (space.from_dict(rs), space.from_dict(rt))
        keys = sorted(ask, key=lambda k: (space.key(ask[k][0]), space.key(ask[k][1])))
        asked = [ask[k] for k in keys]
        for k, (a, b), rec in zip(keys, asked, self._ask(asked, ticks=False)):
            reuse.answers[k] = (a, b, rec)
        self.stats["classes"] = len(reuse.answers)
        out: list = [None] * len(pairs)
        todo = []
        for i, ((s, t), (key, rs, rt, auto)) in enumerate(zip(pairs, cls)):
            entry = reuse.answers[key]
            if entry[0] == s and entry[1] == t:   # the pair itself was asked
                out[i] = entry[2]
                self.progress.done(entry[2]["status"])
            else:
                todo.append((i, (entry[2], space.as_dict(s), space.as_dict(t), rs, rt, auto)))
        again = []
        for (i, item), rec in zip(todo, self._carry([it for _, it in todo])):
            if rec is None:
                self.stats["rejected"] += item[0]["status"] == "sat" and "states" in item[0]
                again.append(i)
                continue
            out[i] = rec
            self.stats["reused"] += 1
            self.stats["by_symmetry"] += item[5] is not None
        if again:   # an unknown answer, or a plan that did not carry over: ask the pair
            for i, rec in zip(again, self._ask([pairs[i] for i in again])):
                out[i] = rec
        return out

    def _carry(self, items: list[tuple]) -> list[dict | None]:
        """:meth:`~.reuse.PlanReuse.carry` of every item (None: not carried), here or, with
        ``reuse.workers`` > 1, by the planner in the runner's workers (the independent
        checks of the carried plans are most of the work)."""
        from .planners import NOT_CARRIED, Carry
        reuse, workers = self.reuse, getattr(self.reuse, "workers", 1)
        if workers <= 1 or len(items) < 2 * workers:
            out = [reuse.carry((None, None, it[0]), *it[1:]) for it in items]
            for rec in out:
                if rec is not None:
                    self.progress.done(rec["status"])
            return out
        n = 2 * workers
        chunks = [tuple(items[j::n]) for j in range(n)]   # interleaved: even loads

        def done(rec: dict) -> None:
            for r in rec.get("records", []) if rec.get("status") == BATCH else ():
                if r["plan"].get("reason") != NOT_CARRIED:
                    self.progress.done(r["status"])
        recs = self.runner.run([(None, Carry(c)) for c in chunks], done)
        out: list = [None] * len(items)
        for j, rec in enumerate(recs):
            got = rec.get("records") if rec.get("status") == BATCH else None
            for m, r in enumerate(got or []):
                if r["plan"].get("reason") != NOT_CARRIED:
                    out[j + m * n] = r
        return out

    def _batched(self, pairs: list[tuple[tuple, tuple]], tick) -> list[dict]:
        """The records of ``pairs``, asked one source at a time (:class:`~.planners.Targets`)."""
        space, by_source = self.space, {}
        for s, t in pairs:
            by_source.setdefault(s, []).append(t)
        sources = list(by_source)
        jobs = []
        for s in sources:   # the relaxation's distance: a sound lower bound on K (0: none)
            dist = self.relaxation.distances(s)
            jobs.append((space.as_dict(s), Targets(tuple(space.as_dict(t) for t in by_source[s]),
                                                   tuple(dist.get(t, 0) for t in by_source[s]))))

        def done(rec: dict) -> None:  # a non-batch answer is re-asked per pair (ticks then)
            for r in rec.get("records", []) if rec.get("status") == BATCH else ():
                tick(r["status"])

        answers, again = {}, []
        for s, rec in zip(sources, self.runner.run(jobs, done)):
            recs = rec.get("records") if rec.get("status") == BATCH else None
            if recs is None or len(recs) != len(by_source[s]):
                again.extend((s, t) for t in by_source[s])  # not a batch answer: ask per pair
                continue
            answers.update(((s, t), r) for t, r in zip(by_source[s], recs))
        self.stats["calls"] += len(jobs)
        if again:
            recs = self.runner.run([(space.as_dict(s), space.as_dict(t)) for s, t in again],
                                   lambda rec: tick(rec["status"]))
            answers.update(zip(again, recs))
            self.stats["calls"] += len(again)
        return [answers[p] for p in pairs]

    def summary(self) -> dict:
        return {k: self.stats[k] for k in ("pairs", "pruned", "sent", "sat", "unsat", "unknown")}

    #: the counters of :meth:`work` (how the answers were obtained, not what they are)
    WORK = ("calls", "asked", "reused", "by_symmetry", "classes", "rejected")

    def work(self) -> dict:
        return {k: self.stats[k] for k in self.WORK}
