"""Named formula groups: the unit of an encoding and of its unsat cores.

A group is ``(name, formula, origin)``; the conjunction of the groups is what
a :class:`~rimmp_fm.logic.encode.Encoder` checks, and a core names groups.
"""
from __future__ import annotations

import sys
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Mapping

from ..errors import RimmpError
from . import ast as A
from .typecheck import TypeEnv, check_formula, symbols_of
from .types import EnumType, IntType, RealType, Type, as_types


@dataclass(frozen=True)
class Group:
    """A named conjunct of the checked formula; ``origin`` comes back with unsat cores."""

    name: str
    formula: Any
    origin: Any = None


def resolve_groups(groups, types=None) -> tuple[list[Group], dict[str, Type]]:
    """Type check every group (parsing texts) and infer the types of all variables.

    Variables are typed by ``types`` where given, else inferred (bool as an
    atom, real in arithmetic) consistently across the groups.
    """
    declared = as_types(types)
    env = TypeEnv(variables=dict(declared), symbols=symbols_of(declared), infer=True)
    out, names = [], set()
    for g in groups:
        if g.name in names:
            raise RimmpError(f"two formula groups are named {g.name!r}")
        names.add(g.name)
        f = g.formula
        if isinstance(f, str):
            from ..lang.formula import parse_formula  # text groups: see tests/test_layers.py
            f = parse_formula(f, env.variables)
        with _recursion_room(_depth(f)):
            out.append(Group(g.name, check_formula(f, env), g.origin))
    return out, dict(env.variables)


def _depth(root) -> int:
    """The height of the AST ``root`` (formulas and terms), one fold."""
    return A.fold(root, lambda n, ks: 1 + max(ks, default=0))


@contextmanager
def _recursion_room(depth: int):
    """Room for a recursive walk of an AST of height ``depth`` (the type checker's).

    ``check_formula`` recurses about once per AST level, so a 2,000-deep ``X``
    chain or a sum of 1,000 terms built programmatically would raise
    RecursionError although the encoder and the evaluator are iterative (the
    type checker is the place to fix this; until then, this guard).  Since
    Python 3.11, calls between Python functions do not use the C stack, so a
    higher limit is safe; it is raised only when needed and restored afterwards.
    """
    old = sys.getrecursionlimit()
    need = 4 * depth + 200 + _stack_height()
    if need > old:
        sys.setrecursionlimit(need)
    try:
        yield
    finally:
        if need > old:
            sys.setrecursionlimit(old)


def _stack_height() -> int:
    f, n = sys._getframe(), 0
    while f is not None:
        f, n = f.f_back, n + 1
    return n


def logic_of(types: Mapping[str, Type]) -> str:
    ints = any(isinstance(t, (IntType, EnumType)) for t in types.values())
    reals = any(isinstance(t, RealType) for t in types.values())
    return "QF_LIRA" if ints and reals else "QF_LIA" if ints else "QF_LRA"
