"""Named formula groups: the unit of an encoding and of its unsat cores.

A group is ``(name, formula, origin)``; the conjunction of the groups is what
a :class:`~rimmp_fm.logic.encode.Encoder` checks, and a core names groups.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable, Mapping

from ..errors import RimmpError
from .typecheck import TypeEnv, check_formula, symbols_of
from .types import EnumType, IntType, RealType, Type, as_types


@dataclass(frozen=True)
class Group:
    """A named conjunct of the checked formula; ``origin`` comes back with unsat cores."""

    name: str
    formula: Any
    origin: Any = None


def resolve_groups(groups: Iterable[Group], types: Mapping[str, Type | str] | None = None
                   ) -> tuple[list[Group], dict[str, Type]]:
    """Type check every group (ASTs) and infer the types of all variables.

    Variables are typed by ``types`` where given, else inferred (bool as an
    atom, real in arithmetic) consistently across the groups.
    """
    declared = as_types(types)
    env = TypeEnv(variables=dict(declared), symbols=symbols_of(declared), infer=True)
    out: list[Group] = []
    names: set[str] = set()
    for g in groups:
        if g.name in names:
            raise RimmpError(f"two formula groups are named {g.name!r}")
        names.add(g.name)
        f = g.formula
        if isinstance(f, str):   # texts are parsed a layer up: rimmp_fm.lang.text_api
            raise RimmpError(f"group {g.name!r} is a formula text: use rimmp_fm.BMCSession or "
                             "rimmp_fm.bounded_check, or parse it with rimmp_fm.parse_formula")
        # the type checker is one fold: no recursion limit on deep formulas
        out.append(Group(g.name, check_formula(f, env), g.origin))
    return out, dict(env.variables)


def logic_of(types: Mapping[str, Type]) -> str:
    ints = any(isinstance(t, (IntType, EnumType)) for t in types.values())
    reals = any(isinstance(t, RealType) for t in types.values())
    return "QF_LIRA" if ints and reals else "QF_LIA" if ints else "QF_LRA"
