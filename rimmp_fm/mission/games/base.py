"""The game-backend interface: a ``typing.Protocol``, capabilities as data, a registry.

A backend solves the mission game on an explicit :class:`~..arena.Arena`
for the LTL mission ``assume -> guarantee`` (DESIGN.md "Mission game"; read
over the sequence of all visited states, environment first; the system must
win from every initial state; a player without a move loses).  It answers
with a :class:`GameSolution`.  Capabilities are data (pySMT ``LOGICS``,
unified-planning ``supported_kind``): ``ltl`` (any LTL mission), ``gr1_only``
(only the GR(1) fragment, others are refused with a RimmpError),
``strategy`` and ``counter_strategy`` (which outcome graphs it produces),
``rounds`` (the round reading, ``reads rounds``: the objective reads one letter
per round; a backend without it refuses such a mission, :func:`refuse_reading`).

Backends load lazily: a missing package raises
:class:`~rimmp_fm.SolverNotAvailable` saying what to install, and the
registry catches only that.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Callable, Mapping, Protocol, runtime_checkable

from ...errors import RimmpError, SolverNotAvailable

if TYPE_CHECKING:   # annotations only: the registry (game_names, for --help) stays light
    from ...logic import ast as A
    from ..arena import Arena
    from ..strategy import OutcomeGraph


@dataclass(frozen=True)
class GameSolution:
    """Realizability, and the outcome graph of a winning (counter-)strategy."""

    realizable: bool
    strategy: OutcomeGraph | None = None
    counter_strategy: OutcomeGraph | None = None
    info: dict = field(default_factory=dict)


class GameUnknown(RimmpError):
    """The backend cannot decide this game (a limit of the solver, not of the input):
    synthesis answers "unknown" (exit 3) with this reason, never a crash."""


@runtime_checkable
class GameBackend(Protocol):
    name: str
    capabilities: Mapping[str, bool]

    def solve(self, arena: Arena, formula: A.Formula) -> GameSolution:
        """Solve the game; RimmpError if the mission is outside the backend's fragment."""
        ...


def mission_formula(mission) -> A.Formula:
    """The mission objective: :meth:`rimmp_fm.lang.model.Mission.objective`."""
    return mission.objective()


def refuse_reading(backend: GameBackend, rounds: bool) -> None:
    """RimmpError if the mission reads rounds and ``backend`` cannot (its ``rounds``
    capability): a backend never solves a game under a reading it does not implement."""
    if rounds and not backend.capabilities.get("rounds", False):
        raise RimmpError(f"the {backend.name} game backend reads every visited state, and "
                         "this mission needs the round reading ('reads rounds'): use the "
                         "spot backend")


_LOADERS: dict[str, Callable[[], GameBackend]] = {}


def register_game(name: str, loader: Callable[[], GameBackend]) -> None:
    _LOADERS[name] = loader


def game_names() -> tuple[str, ...]:
    return tuple(sorted(_LOADERS))


def get_game(name: str) -> GameBackend:
    """The backend called ``name`` (RimmpError for an unknown name)."""
    if name not in _LOADERS:
        raise RimmpError(f"unknown game backend '{name}' (available: {', '.join(game_names())})")
    return _LOADERS[name]()


def available_games() -> dict[str, str | None]:
    """Each backend's name -> None if it loads, else why not (for messages and tests)."""
    out: dict[str, str | None] = {}
    for n in game_names():
        try:
            _LOADERS[n]()
            out[n] = None
        except SolverNotAvailable as e:
            out[n] = str(e)
    return out
