"""``synthesize``: mission graph, game, strategy, independent check (seed Sec. V).

1. The arena (:mod:`.arena`): declared system moves, or computed ones — ITMP
   calls pruned by the discrete relaxation and run serially, in ``jobs``
   processes or on a dask scheduler (:mod:`.computed`, :mod:`.parallel`).
2. The game (:mod:`.games`): ``spot`` (any LTL) or ``tulip`` (GR(1)).
3. The (counter-)strategy's outcome graph is re-checked by :mod:`.verify`;
   a failed check is an internal error (:class:`StrategyCheckError`), never
   an answer.

Soundness with undecided ITMP calls (``unknown``): the arena then lacks those
system moves.  A strategy winning with fewer moves still wins, so
"realizable" stands; "unrealizable" does not, and is reported as
``unknown``.  For the same reason the check of a counter-strategy over
computed moves replays the task itself and asks for an ITMP answer (a plan
or UNSAT) for every pair it cannot rule out: a pair wrongly pruned by the
relaxation cannot make a realizable mission "unrealizable".

Vacuity: an ``init`` that allows no state is refused (a
:class:`~rimmp_fm.SpecError` at the init clause, exit 2), not answered
"realizable" with an empty strategy.  An environment without a move in an
initial state loses there (DESIGN.md), whatever the guarantee; the
explanation of a realizable answer says in how many initial states.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

from ..errors import RimmpError, SpecError
from ..lang.model import Mission, Spec
from ..lang.session import Session, as_spec
from ..status import GameStatus
from .arena import Arena, build_arena
from .games import GameUnknown, get_game, mission_formula, refuse_reading
from .strategy import OutcomeGraph, describe_lasso
from ..check.strategy import CheckResult, Evidence, check_outcome


class StrategyCheckError(RuntimeError):
    """The independent check rejected a solver's answer (an internal error)."""


@dataclass(frozen=True)
class SynthesisResult:
    """The answer of :func:`synthesize` (``status`` a :class:`~rimmp_fm.status.GameStatus`).

    ``realizable`` is True / False, or None when ``status`` is "unknown".
    ``graph`` is the checked outcome graph: the system's strategy, or the
    environment's counter-strategy (computed by ``counter_strategy_game``
    when the chosen backend cannot produce one, e.g. TuLiP).  ``to_json()``
    is the output of ``rimmp-check synth --json``.
    """

    status: GameStatus                       # realizable | unrealizable | unknown
    game: str
    arena: Arena
    strategy: OutcomeGraph | None = None
    counter_strategy: OutcomeGraph | None = None
    counter_strategy_game: str | None = None  # who computed it, if not ``game``
    check: CheckResult | None = None
    explanation: str = ""
    info: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", GameStatus(self.status))

    @property
    def realizable(self) -> bool | None:
        return {"realizable": True, "unrealizable": False}.get(self.status)

    @property
    def graph(self) -> OutcomeGraph | None:
        return self.strategy or self.counter_strategy

    def to_json(self) -> dict:
        out = {"realizable": self.realizable, "status": self.status, "game": self.game}
        g = self.graph
        if g is not None:
            out["strategy" if g.owner == "sys" else "counter_strategy"] = g.to_json(self.arena)
            out["plans"] = g.plans(self.arena)
        if self.counter_strategy_game:
            out["counter_strategy_game"] = self.counter_strategy_game
        out["mission_graph"] = self.arena.summary()
        space = self.arena.space
        pair = lambda ab: [space.as_dict(ab[0]), space.as_dict(ab[1])]  # noqa: E731
        out["unknown_pairs"] = [pair(ab) for ab in self.arena.unknown]
        # the ITMP UNSAT answers: the check of a counter-strategy relies on them
        out["unsat_pairs"] = [pair(ab) for ab in self.arena.refuted]
        out["check"] = None if self.check is None else {"ok": self.check.ok,
                                                          **self.check.checked}
        out["explanation"] = self.explanation
        return out

    def to_dot(self) -> str:
        from .export import to_dot
        return to_dot(self.graph, self.arena) if self.graph else ""

    def to_hoa(self) -> str:
        from .export import to_hoa
        return to_hoa(self.graph, self.arena) if self.graph else ""


def mission_arena(spec: Spec, backend: str = "z3", jobs: int | None = 1, scheduler=None,
                  planner=None, progress: bool = False) -> Arena:
    """The arena of the spec's mission (declared or computed system moves)."""
    mission = spec.mission
    if mission is None:
        raise RimmpError(f"spec '{spec.name}' has no mission")
    if mission.system is not None:
        return build_arena(mission)
    from .computed import ComputedMoves
    from .parallel import make_runner
    from .planners import ItmpPlanner
    from .progress import PairProgress
    from .relax import Relaxation
    from .states import StateSpace
    space = StateSpace.of(mission.variables)
    task = spec.task(mission.task)
    relax = Relaxation.of(task, space, mission.horizon)
    planner = planner or ItmpPlanner(backend, mission.horizon)
    reuse = None
    # only a planner that says its answers allow it, and only when a mission state
    # fixes every task variable (the source of an ITMP call is then the whole state)
    if getattr(planner, "reuse", False) and set(space.names) == set(task.var_types()):
        from .reuse import PlanReuse
        reuse = PlanReuse(spec, task)
        if getattr(planner, "carries", False) and (scheduler is not None or (jobs or 1) > 1):
            reuse.workers = 2 if scheduler is not None else int(jobs)  # carry in the workers
    with make_runner(spec, planner, jobs or 1, scheduler) as runner, \
            PairProgress(progress) as bar:
        return build_arena(mission, space, ComputedMoves(space, relax, runner, bar,
                                                         getattr(planner, "batches", False),
                                                         reuse))


def evidence(arena: Arena, spec: Spec) -> Evidence:
    """The plan records of the computed moves, for the independent check."""
    if not arena.computed:
        return Evidence()
    def key(s):
        return tuple(sorted(arena.space.as_dict(s).items()))
    plans = {(key(arena.states[a]), key(arena.states[b])): p for (a, b), p in arena.plans.items()}
    refuted = frozenset((key(a), key(b)) for a, b in arena.refuted)
    return Evidence(plans, spec.task(spec.mission.task), refuted, spec.mission.horizon)


def synthesize(spec: Spec | Mission | str | os.PathLike[str], game: str = "spot",
               backend: str = "z3", jobs: int | None = 1,
               scheduler=None, planner=None, progress: bool = False,
               session: Session | None = None) -> SynthesisResult:
    """Synthesize a mission strategy (or an environment counter-strategy), checked.

    ``spec`` is a :class:`~rimmp_fm.lang.model.Spec`, a bare
    :class:`~rimmp_fm.lang.model.Mission` (abstract games) or a path.
    ``planner(spec, source, target)`` replaces ITMP for computed moves (it
    must pickle when ``jobs > 1`` or with ``scheduler``).  ``session``: whose
    spec cache to use (:class:`~rimmp_fm.lang.session.Session`).
    """
    spec = as_spec(spec, session)
    try:
        return _synthesize(spec, game, backend, jobs, scheduler, planner, progress)
    except SpecError as e:   # e.g. an infinite mission variable, an empty init: say where
        raise e.located(spec.file, spec.text) from None


def _synthesize(spec: Spec, game, backend, jobs, scheduler, planner, progress):
    solver = get_game(game)
    if spec.mission is None:
        raise RimmpError(f"spec '{spec.name}' has no mission")
    formula = mission_formula(spec.mission)
    refuse_reading(solver, spec.mission.reads_rounds)   # before any ITMP call
    if solver.capabilities.get("gr1_only"):
        from .games.gr1 import gr1_objective
        gr1_objective(formula)  # refuse before any ITMP call
    t0 = time.process_time()
    arena = mission_arena(spec, backend, jobs, scheduler, planner, progress)
    seconds = {"arena": time.process_time() - t0}   # CPU seconds of this process, per phase
    try:
        sol = solver.solve(arena, formula)
    except GameUnknown as e:   # a limit of the game solver: no answer, and say why
        return SynthesisResult(GameStatus.UNKNOWN, game, arena, info={"game": {}},
                               explanation=f"the {game} backend cannot decide the game: {e}")
    if not sol.realizable and arena.unknown:
        return SynthesisResult(
            GameStatus.UNKNOWN, game, arena, info={"game": sol.info},
            explanation=(f"{len(arena.unknown)} ITMP call(s) answered unknown, so the mission "
                         "graph may lack system moves; without them the system cannot win, "
                         "which proves nothing"))
    strategy = counter = counter_game = None
    if sol.realizable:
        strategy = sol.strategy
    else:
        counter = sol.counter_strategy
        if counter is None:  # e.g. tulip: a backend that has the capability
            other = get_game("spot")
            dual = other.solve(arena, formula)
            if dual.realizable:
                raise StrategyCheckError(f"game backends disagree: {game} says unrealizable, "
                                         "spot says realizable")
            counter, counter_game = dual.counter_strategy, "spot"
    graph = strategy or counter
    t0 = time.process_time()
    try:
        check = check_outcome(spec.mission, graph.to_json(arena), formula, evidence(arena, spec))
    except RuntimeError as e:   # Spot's limit of 32 acceptance sets, in the checker's automaton
        if "acceptance sets" not in str(e):
            raise
        return SynthesisResult(GameStatus.UNKNOWN, game, arena, info={"game": sol.info},
                               explanation=("the independent check cannot run (Spot: "
                                            f"{e}), so no answer"))
    seconds["check"] = time.process_time() - t0
    if not check.ok:
        raise StrategyCheckError("the independent check rejected the "
                                 f"{'strategy' if graph.owner == 'sys' else 'counter-strategy'}"
                                 f" of the {game} backend: "
                                 + "; ".join(map(str, check.failures[:5])))
    if sol.realizable:
        explanation = (f"the system wins from all {len(arena.initial)} initial state(s); "
                       f"strategy with {len(graph.nodes)} nodes")
        stuck = sum(1 for i in arena.initial if not arena.env.get(i))
        if stuck:  # worth saying: the guarantee is not even looked at there
            explanation += (f"; in {stuck} of them the environment has no move, a win "
                            "for the system whatever the guarantee (DESIGN.md)")
        if arena.unknown:
            explanation += (f" (sound although {len(arena.unknown)} ITMP call(s) were "
                            "unknown: the strategy does not use those moves)")
    else:
        explanation = "a losing play for the system: " + describe_lasso(graph, arena)
    return SynthesisResult(GameStatus.REALIZABLE if sol.realizable else GameStatus.UNREALIZABLE,
                           game, arena, strategy=strategy, counter_strategy=counter,
                           counter_strategy_game=counter_game, check=check,
                           explanation=explanation, info={"game": sol.info, "seconds": seconds})
