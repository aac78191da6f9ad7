"""A sound discrete relaxation of the task language, to prune ITMP calls.

ITMP (seed Alg. 2) finds a plan a^[1] … a^[K], K <= K_max, whose every step
satisfies the action's ``pre`` at v^[k] and its ``eff`` between v^[k] and
v^[k+1] (seed Def. 4, Eq. (3)).  Forgetting the robot position gives an
over-approximation: each ``pre``/``eff`` is put in negation normal form and
every literal that mentions the position (``inside(r)``, ``stay``, an atom
over ``px``/``py``) is replaced by ``true`` — the existential abstraction
∃p. φ is implied by the result, so every concrete step is an abstract step.
The frame rule is kept for the non-motion variables.  Hence: m′ not reachable
from m in at most K_max abstract steps ⇒ no plan ⇒ m → m′ is not a move.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..lang.model import PX, PY, Task
from ..logic import ast as A
from .states import CompiledCommand, StateSpace, primed_variables

_POSITION = {PX, PY}


def _mentions_position(f) -> bool:
    return any(isinstance(n, (A.Inside, A.Stay)) or
               (isinstance(n, (A.Var, A.Prop)) and n.key in _POSITION) for n in A.walk(f))


def abstract(f, positive: bool = True):
    """``f`` with every position literal replaced by true (NNF, sound ∃-abstraction).

    ``positive`` is the polarity of ``f`` in the formula being abstracted.
    """
    if isinstance(f, (A.Inside, A.Stay)) or (
            isinstance(f, (A.Cmp, A.Prop)) and _mentions_position(f)):
        return A.TRUE
    if isinstance(f, (A.BoolConst, A.Prop, A.Cmp)):
        return f if positive else A.Not(f)
    if isinstance(f, A.Not):
        return abstract(f.arg, not positive)
    if isinstance(f, (A.And, A.Or)):
        parts = [abstract(a, positive) for a in f.args]
        is_and = isinstance(f, A.And) == positive
        return A.conj(*parts) if is_and else A.disj(*parts)
    if isinstance(f, A.Implies):
        return abstract(A.Or((A.Not(f.left), f.right)), positive)
    if isinstance(f, A.Iff):
        both = A.Or((A.And((f.left, f.right)), A.And((A.Not(f.left), A.Not(f.right)))))
        return abstract(both, positive)
    if isinstance(f, A.In):
        return abstract(A.disj(*(A.Cmp("=", f.term, v) for v in f.values)), positive)
    raise TypeError(f"cannot abstract {type(f).__name__} (pre/eff are non-temporal)")


@dataclass(frozen=True)
class Relaxation:
    """The abstract actions of a task over its non-motion variables."""

    space: StateSpace
    actions: tuple[CompiledCommand, ...]
    k_max: int | None

    @classmethod
    def of(cls, task: Task, space: StateSpace, k_max: int | None) -> "Relaxation":
        acts = []
        for a in task.actions:
            pre, eff = abstract(a.pre), abstract(a.eff)
            primed = tuple(space.index[n] for n in primed_variables(a.eff) if n in space.index)
            acts.append(CompiledCommand(a.name, space.compile(pre), space.compile(eff, True),
                                        primed, tuple(space.domains[i] for i in primed)))
        return cls(space, tuple(acts), k_max)

    def reachable(self, source: tuple) -> set[tuple]:
        """Every valuation reachable from ``source`` in at most K_max abstract steps."""
        return set(self.distances(source))

    def distances(self, source: tuple) -> dict[tuple, int]:
        """The fewest abstract steps from ``source`` to every valuation reachable in at
        most K_max of them (breadth-first).  Every concrete plan is an abstract path, so
        a plan from ``source`` to ``t`` has K >= ``distances(source)[t]``: ITMP may skip
        the horizons below it (they are UNSAT)."""
        dist = {source: 0}
        frontier = [source]
        depth = 0
        while frontier and (self.k_max is None or depth < self.k_max):
            depth += 1
            nxt = []
            for s in frontier:
                for act in self.actions:
                    for s2 in act.successors(s):
                        if s2 not in dist:
                            dist[s2] = depth
                            nxt.append(s2)
            frontier = nxt
        return dist
