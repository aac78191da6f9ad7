"""The mission graph G_m (seed Sec. V-A, Alg. 1) as an explicit turn-based arena.

Nodes are (mission state, turn).  Play starts at every state allowed by
``init`` with the environment to move (an ``init`` that allows no state is a
:class:`~rimmp_fm.SpecError`: the core's rule, :mod:`rimmp_fm.check.vacuity`; the
commands and the audit also refuse an ``assume`` that no environment run
satisfies, while the game itself answers it as stated); the
environment moves by its guarded commands, the system by its declared
commands or by computed moves (ITMP plans, :mod:`.computed`).  Only nodes
reachable from the initial ones are built.  A node whose owner has no move
is a dead end: its owner loses.

The arena is a pure function of the mission (and the planner's answers):
states are numbered in canonical order and every successor list is sorted,
so it is identical however the ITMP calls were scheduled.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

from ..check.vacuity import INIT as VACUOUS_INIT
from ..check.vacuity import refuse as refuse_vacuous
from ..errors import RimmpError, spec_error_at
from ..lang.model import Mission
from .states import StateSpace, compile_commands, initial_states, moves

ENV, SYS = "env", "sys"

Move = tuple[int, str]   # (destination state index, move name)


@dataclass(frozen=True)
class Arena:
    """An explicit mission game arena.

    ``env[i]`` / ``sys[i]`` are the moves of the environment / system from
    state ``states[i]`` when it is that player's turn (present iff that node
    is reachable).  ``plans[(i, j)]`` is the plan (a witness) of a computed
    move; it takes no part in equality: ITMP may find another plan of the same
    move when its solver has another history (another worker process), while
    the moves themselves do not depend on the scheduling.
    ``unknown`` lists the (state, state) pairs an ITMP call left undecided:
    those moves are missing, so the arena under-approximates the system.
    ``refuted`` lists the pairs ITMP answered UNSAT (the other missing pairs
    were pruned by the relaxation).  ``work`` says how the computed moves were
    obtained (planner calls, pairs asked, answers reused: :meth:`.computed.
    ComputedMoves.work`); like ``plans`` it takes no part in equality.
    ``witnesses[(i, j)]`` are the K+1 states (px, py and the task variables)
    of the plan of ``plans[(i, j)]``, kept so that a certificate bundle can
    store a plan the trusted core re-checks without planning it again.
    ``rounds``: the mission reads one letter per round (``reads rounds``): the
    objective reads the states system moves enter, not every visited state.
    """

    space: StateSpace
    states: tuple[tuple, ...]
    initial: tuple[int, ...]
    env: dict[int, tuple[Move, ...]]
    sys: dict[int, tuple[Move, ...]]
    computed: bool = False
    plans: dict[tuple[int, int], dict] = field(default_factory=dict, compare=False)
    unknown: tuple[tuple[tuple, tuple], ...] = ()
    stats: dict = field(default_factory=dict)
    refuted: tuple[tuple[tuple, tuple], ...] = field(default=(), compare=False)
    work: dict = field(default_factory=dict, compare=False)
    witnesses: dict[tuple[int, int], list[dict]] = field(default_factory=dict, compare=False)
    rounds: bool = False

    def moves(self, turn: str, i: int) -> tuple[Move, ...]:
        return (self.env if turn == ENV else self.sys).get(i, ())

    def nodes(self) -> list[tuple[int, str]]:
        return [(i, ENV) for i in sorted(self.env)] + [(i, SYS) for i in sorted(self.sys)]

    def summary(self) -> dict:
        return {"states": len(self.states), "env_nodes": len(self.env),
                "sys_nodes": len(self.sys),
                "env_moves": sum(len(v) for v in self.env.values()),
                "sys_moves": sum(len(v) for v in self.sys.values()), **self.stats}


#: system move oracle: a batch of sys-turn states -> their (successor, name) moves
SysMoves = Callable[[Sequence[tuple]], dict[tuple, list[tuple[tuple, str]]]]


def declared_moves(mission: Mission, space: StateSpace) -> SysMoves:
    """System moves from the mission's ``system`` block."""
    cmds = compile_commands(mission.system, space)
    return lambda batch: {s: moves(cmds, s, space) for s in batch}


def build_arena(mission: Mission, space: StateSpace | None = None,
                sys_moves: SysMoves | None = None) -> Arena:
    """The reachable arena of ``mission``.

    ``sys_moves`` answers a batch of system-turn states at once (the breadth-
    first layers are the unit of parallelism for computed moves); the default
    is the declared ``system`` block.  An oracle of computed moves
    (:class:`~.computed.ComputedMoves`) also has ``plans`` (plan records by
    (state, state) pair), ``unknown`` (undecided pairs) and ``summary()``,
    read once the construction is done.
    """
    space = space or StateSpace.of(mission.variables)
    if sys_moves is None:
        if mission.system is None:
            raise RimmpError("a mission over a task needs computed moves (use synthesize())")
        sys_moves = declared_moves(mission, space)
    env_cmds = compile_commands(mission.environment, space)
    init = initial_states(space, mission.init.formula if mission.init else None)
    if not init:   # the core's rule (check.vacuity) says why and where: refused
        refuse_vacuous(mission)
        raise spec_error_at(mission.init.pos if mission.init else mission.pos, VACUOUS_INIT)
    env_edges: dict[tuple, list] = {}
    sys_edges: dict[tuple, list] = {}
    frontier = sorted(init, key=space.key)
    while frontier:
        new_sys = []
        for s in frontier:
            env_edges[s] = moves(env_cmds, s, space)
            new_sys.extend(s2 for s2, _ in env_edges[s] if s2 not in sys_edges)
        batch = space.sort(s for s in new_sys if s not in sys_edges)
        answers = sys_moves(batch) if batch else {}
        new_env = []
        for s in batch:
            sys_edges[s] = answers[s]
            new_env.extend(s2 for s2, _ in answers[s] if s2 not in env_edges)
        frontier = space.sort(s for s in new_env if s not in env_edges)
    computed = hasattr(sys_moves, "plans")
    plans = getattr(sys_moves, "plans", {})
    unknown = getattr(sys_moves, "unknown", ())
    refuted = getattr(sys_moves, "refuted", ())
    stats = sys_moves.summary() if computed else {}
    work = sys_moves.work() if hasattr(sys_moves, "work") else {}
    states = tuple(space.sort(list(env_edges) + list(sys_edges)))
    num = {s: i for i, s in enumerate(states)}

    def renum(edges):
        return {num[s]: tuple((num[s2], name) for s2, name in ms) for s, ms in edges.items()}
    plans = {(num[a], num[b]): p for (a, b), p in plans.items() if a in num and b in num}
    witnesses = {(num[a], num[b]): w for (a, b), w in getattr(sys_moves, "witnesses", {}).items()
                 if a in num and b in num}
    def pairs(ps):
        return tuple(sorted(ps, key=lambda ab: (space.key(ab[0]), space.key(ab[1]))))
    return Arena(space, states, tuple(sorted(num[s] for s in init)), renum(env_edges),
                 renum(sys_edges), computed, plans, pairs(unknown), dict(stats),
                 pairs(refuted), dict(work), witnesses, mission.reads_rounds)
