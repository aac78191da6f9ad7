"""The parse tree of a spec file, before names are resolved and schemas grounded.

The parser (:mod:`rimmp_fm.lang.parser`, building with :mod:`.build_spec`)
produces these; the loader (:mod:`rimmp_fm.lang.load`) turns them into the
typed model (:mod:`rimmp_fm.lang.model`).  Every node keeps its source position.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from .._values import Value
from ..errors import SourcePos
from ..logic.ast import Formula, pos_field


Point = tuple[Fraction, Fraction]


@dataclass(frozen=True, eq=False, repr=False)
class RawShape(Value):
    """``box(x0, y0, x1, y1)`` or ``polygon[(x, y), …]``."""

    kind: str  # "box" | "polygon"
    points: tuple[Point, ...]  # box: (x0, y0), (x1, y1); polygon: its vertices
    # positions: box: of x0, y0, x1, y1; polygon: of each vertex
    point_pos: tuple[SourcePos | None, ...] = field(default=(), compare=False, repr=False)
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawNamedShape(Value):
    """``workspace SHAPE``, ``obstacle NAME SHAPE`` or ``region NAME SHAPE``."""

    keyword: str  # "workspace" | "obstacle" | "region"
    name: str | None
    shape: RawShape
    pos: SourcePos | None = pos_field()
    name_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawAttr(Value):
    """A robot attribute: ``radius 0.3``, ``accel -1 .. 0.5``, ``start (x, y, θ)``."""

    name: str
    values: tuple[Fraction, ...]
    value_pos: tuple[SourcePos | None, ...] = field(default=(), compare=False, repr=False)
    pos: SourcePos | None = pos_field()

    def at(self, i: int) -> SourcePos | None:
        """The position of value ``i`` (else of the attribute keyword)."""
        return self.value_pos[i] if i < len(self.value_pos) and self.value_pos[i] else self.pos


@dataclass(frozen=True, eq=False, repr=False)
class RawRobot(Value):
    """``robot NAME controllable|environment { attributes }``."""

    name: str
    controllable: bool
    attrs: tuple[RawAttr, ...]
    pos: SourcePos | None = pos_field()
    name_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawMoving(Value):
    """``moving_obstacles speed V``."""

    speed: Fraction
    pos: SourcePos | None = pos_field()
    value_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawSet(Value):
    """``set NAME = {a, b, c}``."""

    name: str
    elements: tuple[tuple[str, SourcePos | None], ...]
    pos: SourcePos | None = pos_field()
    name_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawDomain(Value):
    """``S`` (a set name) or ``{a, b}`` (inline elements)."""

    set_name: str | None
    elements: tuple[tuple[str, SourcePos | None], ...] = ()
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawType(Value):
    """A variable's type: ``bool``, ``real``, ``lo..hi`` or an enumeration."""

    kind: str  # "bool" | "real" | "int" | "enum"
    lo: Fraction | None = None
    hi: Fraction | None = None
    domain: RawDomain | None = None
    pos: SourcePos | None = pos_field()
    lo_pos: SourcePos | None = pos_field()
    hi_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawParam(Value):
    """A schema parameter ``name in DOMAIN``."""

    name: str
    domain: RawDomain
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawVar(Value):
    """``var name : TYPE`` or the array ``var name[p in S] : TYPE``."""

    name: str
    index: RawParam | None
    type: RawType
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawAction(Value):
    """``action NAME(params) { pre φ  eff φ }``."""

    name: str
    params: tuple[RawParam, ...]
    pre: Formula | None
    eff: Formula | None
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawTask(Value):
    """``task NAME for ROBOT { variables  actions }``."""

    name: str
    robot: str
    variables: tuple[RawVar, ...]
    actions: tuple[RawAction, ...]
    pos: SourcePos | None = pos_field()
    robot_pos: SourcePos | None = pos_field()
    name_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawClause(Value):
    """``init φ``, ``goal φ``, ``require φ``, ``assume φ``, ``guarantee φ``, ``horizon n``,
    ``reads WORD``."""

    keyword: str
    formula: Formula | None = None
    number: Fraction | None = None
    word: str | None = None
    pos: SourcePos | None = pos_field()
    value_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawProblem(Value):
    """``problem NAME for ROBOT using TASK { clauses }``."""

    name: str
    robot: str
    task: str
    clauses: tuple[RawClause, ...]
    pos: SourcePos | None = pos_field()
    robot_pos: SourcePos | None = pos_field()
    task_pos: SourcePos | None = pos_field()
    name_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawCommand(Value):
    """A guarded command ``name(params): guard -> effect``."""

    name: str
    params: tuple[RawParam, ...]
    guard: Formula
    effect: Formula
    pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawBlock(Value):
    """``system { … }`` or ``environment [R] { … }``."""

    player: str  # "system" | "environment"
    robot: str | None
    commands: tuple[RawCommand, ...]
    pos: SourcePos | None = pos_field()
    robot_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawMission(Value):
    """``mission [for ROBOT using TASK] { variables  clauses  blocks }``."""

    robot: str | None
    task: str | None
    variables: tuple[RawVar, ...]
    clauses: tuple[RawClause, ...]
    blocks: tuple[RawBlock, ...]
    pos: SourcePos | None = pos_field()
    robot_pos: SourcePos | None = pos_field()
    task_pos: SourcePos | None = pos_field()


@dataclass(frozen=True, eq=False, repr=False)
class RawSpec(Value):
    """``spec NAME`` and its declarations, in file order."""

    name: str
    items: tuple[Any, ...]
    pos: SourcePos | None = pos_field()
    #: node position -> its second name's (see build_formula.FormulaBuilder)
    aux_pos: dict[SourcePos, SourcePos] = field(default_factory=dict, compare=False, repr=False)
