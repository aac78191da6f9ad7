"""Hash-consing of formula DAGs for the encoder: equal subformulas, one node.

Iterative (no recursion limit on deep formulas); keys are flat tuples of
child ids, so hashing never walks a whole subtree.
"""
from __future__ import annotations

from fractions import Fraction
from typing import Any, Iterable

from ..errors import RimmpError
from . import ast as A

_LEAVES = (A.BoolConst, A.Prop, A.Cmp)


def _intern(roots: Iterable[A.Node]) -> tuple[list[A.Node], list[tuple[int, ...]], list[int]]:
    """Hash-cons the formula DAG: distinct nodes in post-order, their children, the roots.

    Nodes are identified by flat keys (type, scalar fields, ids of the children),
    terms inside comparisons included, so neither hashing nor comparing a key
    recurses (dataclass ``__hash__``/``__eq__`` would, once per level of a deep term).
    """
    nodes: list[A.Node] = []
    kids: list[tuple[int, ...]] = []
    by_key: dict[tuple[Any, ...], int] = {}
    terms = _TermIds()

    def finish(n: A.Node, ch: tuple[int, ...]) -> int:
        key: tuple[Any, ...]
        if isinstance(n, A.SUGAR):
            raise RimmpError(f"{type(n).__name__} must be grounded before encoding")
        if isinstance(n, A.Cmp):
            key = (A.Cmp, n.op, terms.id(n.left), terms.id(n.right))
        elif isinstance(n, _LEAVES):
            key = (type(n),) + _scalars(n)
        else:
            ch = ch[::-1]  # _formula_kids lists them right to left
            key = (type(n), ch)
        if key not in by_key:
            by_key[key] = len(nodes)
            nodes.append(n)
            kids.append(ch)
        return by_key[key]

    # shared by the roots; it keeps visited nodes alive, so id() stays unique
    memo: dict[int, tuple[Any, Any]] = {}
    ids = [A.fold(root, finish, kids=_formula_kids, memo=memo) for root in roots]
    return nodes, kids, ids


def _formula_kids(n: A.Node) -> tuple[A.Node, ...]:
    """Children for hash-consing formulas: atoms and sugar are leaves (terms have ``_TermIds``).

    Right to left: the post-order numbering of the nodes (and with it the
    encoding the solvers see) stays what it has always been.
    """
    return () if isinstance(n, _LEAVES + A.SUGAR) else A.children(n)[::-1]


def _scalars(n: A.Node) -> tuple[Any, ...]:
    """The non-node fields of a leaf (formula or term) that take part in its identity."""
    if isinstance(n, (A.Prop, A.Var)):
        return (n.name, n.primes, n.index)
    if isinstance(n, A.Num):
        return (Fraction(n.value),)
    if isinstance(n, A.Sym):
        return (n.name,)
    if isinstance(n, A.BoolConst):
        return (bool(n.value),)
    return ()


class _TermIds:
    """Small integer ids of structurally equal terms, computed without recursion."""

    def __init__(self) -> None:
        self._by_key: dict[tuple[Any, ...], int] = {}
        self._memo: dict[int, tuple[Any, Any]] = {}  # id -> (term, its id); keeps the terms alive

    def id(self, term: A.Node) -> int:
        return A.fold(term, self._key, memo=self._memo)

    def _key(self, t: A.Node, ch: tuple[int, ...]) -> int:
        key = (type(t),) + _scalars(t) + ch
        return self._by_key.setdefault(key, len(self._by_key))
