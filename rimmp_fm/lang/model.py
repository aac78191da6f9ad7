"""The typed, grounded model of a spec (frozen dataclasses with source positions).

A :class:`Spec` is what :func:`rimmp_fm.load_spec` returns.  Schemas are
already grounded: array variables are concrete variables named ``loc[o1]``,
action schemas concrete actions named ``pick(o1,W1)``, quantifiers and
``in {…}`` expanded.  ``inside(r)`` and ``stay`` stay symbolic in the model
(they need geometry; :mod:`rimmp_fm.tmp` expands them).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING

from .._values import Value
from ..errors import SourcePos
from ..logic.ast import Formula, Implies, pos_field
from ..logic.types import Type, domain_size

if TYPE_CHECKING:   # an annotation only: the model of a game without shapes needs no geometry
    from ..geometry import ConvexPolygon


#: the robot position variables every task language has
PX, PY = "px", "py"


@dataclass(frozen=True, eq=False, repr=False)
class Area(Value):
    """A named convex area: an obstacle or a region (or the workspace, name None)."""

    name: str | None
    polygon: ConvexPolygon
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Robot(Value):
    """A robot.  Environment robots may leave every attribute out."""

    name: str
    controllable: bool
    radius: Fraction | None = None           # D_s
    accel: tuple[Fraction, Fraction] | None = None   # (-B, A)
    speed: tuple[Fraction, Fraction] | None = None
    turn: Fraction | None = None             # |omega| bound
    delay: Fraction | None = None            # epsilon
    start: tuple[Fraction, Fraction, Fraction] | None = None  # (x, y, theta)
    pos: SourcePos | None = pos_field()
    margin: tuple[object, ...] | None = field(default=None, compare=False)  # supervisor margin M(v)

    @property
    def braking(self) -> Fraction | None:
        """B: the braking deceleration (minus the accel lower bound)."""
        return None if self.accel is None else -self.accel[0]

    @property
    def max_accel(self) -> Fraction | None:
        """A: the largest acceleration."""
        return None if self.accel is None else self.accel[1]


@dataclass(frozen=True, eq=False, repr=False)
class VarDecl(Value):
    """A grounded variable and its type."""

    name: str            # grounded name: busy, loc[o1]
    type: Type
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Action(Value):
    """A grounded action: ``pick(o1,W1)`` with its pre and eff (no temporal operators)."""

    name: str
    schema: str
    args: tuple[str, ...]
    pre: Formula
    eff: Formula
    pos: SourcePos | None = pos_field()

    @property
    def is_motion(self) -> bool:
        """True iff the action may change the robot's position (no ``stay``)."""
        from ..logic.ast import Stay, walk
        return not any(isinstance(n, Stay) for n in walk(self.eff))


@dataclass(frozen=True, eq=False, repr=False)
class Task(Value):
    """A task language (seed Def. 4) of one robot: variables and grounded actions."""

    name: str
    robot: str
    variables: tuple[VarDecl, ...]
    actions: tuple[Action, ...]
    pos: SourcePos | None = pos_field()

    def var_types(self) -> dict[str, Type]:
        return {v.name: v.type for v in self.variables}

    def schema_counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for a in self.actions:
            out[a.schema] = out.get(a.schema, 0) + 1
        return out


@dataclass(frozen=True, eq=False, repr=False)
class Clause(Value):
    """A formula with the position of the clause it came from (for blame)."""

    formula: Formula
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Problem(Value):
    """A bounded-time task: reach ``goal`` from ``init`` within ``horizon`` steps."""

    name: str
    robot: str
    task: str
    init: Clause | None
    goal: Clause | None
    horizon: int | None
    require: tuple[Clause, ...]
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Command(Value):
    """A grounded guarded command ``name: guard -> effect`` of a player."""

    name: str
    guard: Formula
    effect: Formula
    pos: SourcePos | None = pos_field()


#: the mission readings (``reads WORD``): every visited state, or one letter per round
READS_STATES, READS_ROUNDS = "states", "rounds"


@dataclass(frozen=True, eq=False, repr=False)
class Mission(Value):
    """The reactive mission (seed Sec. V): a two-player game over mission variables.

    With ``task`` set, system moves are computed by ITMP over that task
    language; with ``system`` commands, the game is abstract.  ``reads``: which
    states the objective reads (DESIGN.md "Mission game"): ``"states"`` (the
    default) every visited state; ``"rounds"`` (``reads rounds``) one letter per
    round, the state the system's move of the round enters.
    """

    robot: str | None
    task: str | None
    variables: tuple[VarDecl, ...]
    init: Clause | None
    horizon: int | None
    system: tuple[Command, ...] | None
    environment: tuple[Command, ...]
    environment_robot: str | None
    assume: Clause | None
    guarantee: Clause
    reads: str = "states"
    pos: SourcePos | None = pos_field()

    def var_types(self) -> dict[str, Type]:
        return {v.name: v.type for v in self.variables}

    def objective(self) -> Formula:
        """The mission objective ``assume -> guarantee`` (just ``guarantee`` without assume)."""
        g = self.guarantee.formula
        return g if self.assume is None else Implies(self.assume.formula, g)

    @property
    def reads_rounds(self) -> bool:
        """Whether the objective reads one letter per round (``reads rounds``)."""
        return self.reads == READS_ROUNDS

    def valuation_count(self) -> int | None:
        """Number of valuations of the mission variables (None if infinite)."""
        n = 1
        for v in self.variables:
            d = domain_size(v.type)
            if d is None:
                return None
            n *= d
        return n


@dataclass(frozen=True, eq=False, repr=False)
class Warning_(Value):
    """A non-fatal remark about the spec (e.g. a region that meets an obstacle)."""

    message: str
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class Spec(Value):
    """A loaded spec file."""

    name: str
    file: str | None
    workspace: Area | None
    obstacles: tuple[Area, ...]
    regions: tuple[Area, ...]
    robots: tuple[Robot, ...]
    moving_obstacle_speed: Fraction | None
    sets: dict[str, tuple[str, ...]]
    tasks: tuple[Task, ...]
    problems: tuple[Problem, ...]
    mission: Mission | None
    warnings: tuple[Warning_, ...] = ()
    text: str | None = field(default=None, compare=False, repr=False)

    @classmethod
    def of_mission(cls, mission: Mission, name: str = "mission") -> "Spec":
        """A spec holding only ``mission`` (an abstract game given without a spec file)."""
        return cls(name=name, file=None, workspace=None, obstacles=(), regions=(), robots=(),
                   moving_obstacle_speed=None, sets={}, tasks=(), problems=(), mission=mission)

    def robot(self, name: str) -> Robot:
        return next(r for r in self.robots if r.name == name)

    def task(self, name: str) -> Task:
        return next(t for t in self.tasks if t.name == name)

    def problem(self, name: str) -> Problem:
        return next(p for p in self.problems if p.name == name)

    def region(self, name: str) -> Area:
        return next(r for r in self.regions if r.name == name)
