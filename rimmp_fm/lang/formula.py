"""``parse_formula``: the formula syntax of the spec language on its own.

It lives in ``lang`` (above ``logic``): parsing text needs the grammar, and
``logic`` holds only the AST, its types and its semantics.
"""
from __future__ import annotations

from typing import Mapping

from ..logic.ast import Node
from ..logic.typecheck import TypeEnv, check_formula, symbols_of
from ..logic.types import Type, as_types
from .parser import parse_formula_text


def parse_formula(text: str, types: Mapping[str, Type | str] | None = None) -> Node:
    """Parse and type check an LTL_K formula.

    Variables are boolean when used as atoms and real when used in
    arithmetic, unless ``types`` maps them to ``bool``/``int``/``real`` (or a
    :class:`~rimmp_fm.logic.types.Type`, e.g. an ``EnumType`` whose values may
    then be written as constants).  Raises :class:`~rimmp_fm.SpecError` with
    line and column on syntax and type errors.
    """
    declared = as_types(types)
    env = TypeEnv(variables=dict(declared), symbols=symbols_of(declared), infer=True)
    f = parse_formula_text(text)
    try:
        return check_formula(f, env)
    except Exception as e:  # attach the text so .context() can show the caret
        if hasattr(e, "located"):
            e.located(None, text)
        raise


def formula_types(formula: Node, types: Mapping[str, Type | str] | None = None
                  ) -> dict[str, Type]:
    """The types of every variable of ``formula`` (declared or inferred)."""
    declared = as_types(types)
    env = TypeEnv(variables=dict(declared), symbols=symbols_of(declared), infer=True)
    check_formula(formula, env)
    return env.variables
