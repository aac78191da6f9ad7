"""The spec language's work bounds: grounding is counted before it is done.

A spec of a few hundred bytes can ask for millions of grounded actions
(``action a(p in S, q in S, ...)`` is the product of its parameters'
domains) or for formulas of millions of nodes (nested ``all x in S:``).
The loader counts both from the raw schemas, before any binding is built,
and refuses a spec beyond :class:`GroundingLimits` with a
:class:`SpecLimitError` at the schema or formula that crosses the limit
(``FILE:LINE:COL``, exit 2).  The audit re-loads its spec copy under the
same limits (:class:`rimmp_fm.check.limits.AuditLimits` takes its fields
from :data:`GROUNDING`), so what production loads, the audit loads.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable, Mapping

from ..errors import SourcePos, SpecError, spec_error_at
from ..logic import ast as A


@dataclass(frozen=True)
class GroundingLimits:
    """The most grounding a spec may ask for (each a count of the thing it names)."""

    actions: int = 10_000            # grounded actions and commands, over every schema
    formula_nodes: int = 200_000     # formula nodes once every quantifier is expanded,
    #                                  over every grounded formula of the spec


GROUNDING = GroundingLimits()


class SpecLimitError(SpecError):
    """A spec beyond a :class:`GroundingLimits` field (malformed, exit 2)."""


def product(sizes: Iterable[int], cap: int) -> int:
    """The product of ``sizes``, stopping once it passes ``cap`` (``cap + 1`` then)."""
    out = 1
    for s in sizes:
        out *= s
        if out > cap:
            return cap + 1
    return out


def expanded_nodes(f: Any, sets: Mapping[str, tuple[str, ...]], cap: int) -> int:
    """The nodes of ``f`` once every ``all``/``some`` is expanded over its set
    (an undefined set counts once: the binder reports it), capped at ``cap + 1``.

    Iterative and memoised by node identity, so it is linear in the raw formula."""
    memo: dict[int, int] = {}
    stack: list[tuple[Any, bool]] = [(f, False)]
    while stack:
        n, done = stack.pop()
        if id(n) in memo:
            continue
        kids = A.children(n)
        if not done:
            stack.append((n, True))
            stack.extend((c, False) for c in kids if id(c) not in memo)
            continue
        size = 1 + sum(memo[id(c)] for c in kids)
        if isinstance(n, A.Quant):
            size = max(1, len(sets.get(n.set_name, ()))) * sum(memo[id(c)] for c in kids)
        memo[id(n)] = min(size, cap + 1)
    return memo[id(f)]


class GroundingMeter:
    """Running totals of one spec's grounding, compared with :class:`GroundingLimits`."""

    def __init__(self, limits: GroundingLimits = GROUNDING):
        self.limits = limits
        self.actions = 0
        self.nodes = 0

    def bindings(self, n: int, pos: SourcePos | None, what: str, sizes: list[int]) -> None:
        """Count the ``n`` groundings of schema ``what`` before they are built (``n`` is
        capped: more than the limit is reported as such)."""
        self.actions += n
        limit = self.limits.actions
        if self.actions > limit:
            shown = " x ".join(str(s) for s in sizes) or "1"
            many = f"more than {limit:,}" if n > limit else f"{n:,}"
            total = "" if n > limit else f" brings the spec's total to {self.actions:,}, which"
            raise _limit(pos, f"grounding {what} ({shown} = {many} groundings){total} exceeds "
                              f"the limit of {limit:,} grounded actions and commands")

    def formula(self, f: Any, sets: Mapping[str, tuple[str, ...]], pos: SourcePos | None,
                context: str) -> None:
        """Count the expanded nodes of ``f`` before its quantifiers are expanded."""
        left = self.limits.formula_nodes - self.nodes
        n = expanded_nodes(f, sets, max(left, 0))
        self.nodes += n
        if self.nodes > self.limits.formula_nodes:
            raise _limit(pos, f"expanding the quantifiers of {context} would make the spec's "
                              "grounded formulas more than the limit of "
                              f"{self.limits.formula_nodes:,} nodes")


def _limit(pos: SourcePos | None, message: str) -> SpecLimitError:
    e = spec_error_at(pos, message)
    return SpecLimitError(e.message, e.line, e.column, e.file, e.text)


__all__ = ["GroundingLimits", "GROUNDING", "SpecLimitError", "GroundingMeter",
           "expanded_nodes", "product"]
