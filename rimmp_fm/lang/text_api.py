"""The logic API with formulas given as text: ``evaluate``, ``bounded_check``, ``BMCSession``.

``rimmp_fm.logic`` works on ASTs only (it sits below the spec language and
has no grammar).  These are the same functions one layer up: each formula
text is parsed here (:func:`~rimmp_fm.lang.formula.parse_formula`) and the
ASTs go down.  Texts in a list of groups share one typing, as if they were
one formula: a variable used in arithmetic in one group is real in all.
"""
from __future__ import annotations

import os
from typing import Any, Mapping, Sequence

from ..errors import RimmpError
from ..logic import bmc as _bmc
from ..logic import semantics as _semantics
from ..logic.ast import Node
from ..logic.groups import Group
from ..logic.typecheck import TypeEnv, check_formula, symbols_of
from ..logic.types import Type, as_types
from .formula import parse_formula

Types = Mapping[str, "Type | str"]


def parse_groups(groups: Any, types: Types | None = None) -> list[Group]:
    """:func:`rimmp_fm.logic.bmc.as_groups` of ``groups`` with every text parsed.

    The types of undeclared variables are inferred across the groups in
    order (what :func:`~rimmp_fm.logic.groups.resolve_groups` does with the
    ASTs afterwards), so a text is read with what the groups before it say.
    """
    gs = _bmc.as_groups(groups)
    if not any(isinstance(g.formula, str) for g in gs):
        return gs
    declared = as_types(types)
    env = TypeEnv(variables=dict(declared), symbols=symbols_of(declared), infer=True)
    out: list[Group] = []
    names: set[str] = set()
    for g in gs:
        if g.name in names:
            raise RimmpError(f"two formula groups are named {g.name!r}")
        names.add(g.name)
        f = parse_formula(g.formula, env.variables) if isinstance(g.formula, str) else g.formula
        check_formula(f, env)   # what this group says about the types of the next ones
        out.append(Group(g.name, f, g.origin))
    return out


def evaluate(formula: Node | str, trace: Sequence[Mapping[str, Any]], semantics: str = "finite",
             position: int = 0, types: Types | None = None) -> bool:
    """:func:`rimmp_fm.logic.semantics.evaluate`, ``formula`` an AST or a text
    (parsed with ``types``)."""
    if semantics not in _semantics.SEMANTICS:   # before parsing, as it always was
        raise RimmpError(f"unknown semantics {semantics!r} (expected 'finite' or 'lasso')")
    f = parse_formula(formula, types) if isinstance(formula, str) else formula
    return _semantics.evaluate(f, trace, semantics, position)


class BMCSession(_bmc.BMCSession):
    """:class:`rimmp_fm.logic.bmc.BMCSession` whose groups may be formula texts."""

    def __init__(self, groups: Any, types: Types | None = None, semantics: str = "finite",
                 backend: str = "z3", incremental: bool = True, timeout: float | None = None,
                 smt2_dir: str | os.PathLike[str] | None = None,
                 backend_options: Mapping[str, Any] | None = None) -> None:
        if semantics not in _semantics.SEMANTICS:   # before parsing, as it always was
            raise RimmpError(f"unknown semantics {semantics!r} (expected 'finite' or 'lasso')")
        super().__init__(parse_groups(groups, types), types, semantics, backend, incremental,
                         timeout, smt2_dir, backend_options)


def bounded_check(formula: Any, k: int, semantics: str = "finite", backend: str = "z3",
                  types: Types | None = None, timeout: float | None = None,
                  **options: Any) -> _bmc.BMCResult:
    """Is there a trace s0 … sk that satisfies ``formula`` (text, AST or groups) at 0?

    One non-incremental query (a fresh solver and encoding); ``options`` go to
    :class:`BMCSession` (``smt2_dir``, ``backend_options``).
    """
    with BMCSession(formula, types=types, semantics=semantics, backend=backend,
                    incremental=False, timeout=timeout, **options) as session:
        result: _bmc.BMCResult = session.check(k)
        return result


__all__ = ["BMCSession", "bounded_check", "evaluate", "parse_groups"]
