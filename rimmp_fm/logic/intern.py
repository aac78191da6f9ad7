"""Hash-consing of formula DAGs for the encoder: equal subformulas, one node.

Iterative (no recursion limit on deep formulas); keys are flat tuples of
child ids, so hashing never walks a whole subtree.
"""
from __future__ import annotations

from fractions import Fraction

from ..errors import RimmpError
from . import ast as A

_LEAVES = (A.BoolConst, A.Prop, A.Cmp)


def _intern(roots) -> tuple[list, list[tuple[int, ...]], list[int]]:
    """Hash-cons the formula DAG: distinct nodes in post-order, their children, the roots.

    Nodes are identified by flat keys (type, scalar fields, ids of the children),
    terms inside comparisons included, so neither hashing nor comparing a key
    recurses (dataclass ``__hash__``/``__eq__`` would, once per level of a deep term).
    """
    nodes: list = []
    kids: list[tuple[int, ...]] = []
    by_key: dict = {}
    by_id: dict[int, int] = {}
    terms = _TermIds()
    keep: list = []  # keeps visited nodes alive so that id() stays unique

    def finish(n) -> int:
        if isinstance(n, A.Cmp):
            ch, key = (), (A.Cmp, n.op, terms.id(n.left), terms.id(n.right))
        elif isinstance(n, _LEAVES):
            ch, key = (), (type(n),) + _scalars(n)
        else:
            ch = tuple(by_id[id(c)] for c in A.children(n))
            key = (type(n), ch)
        if key not in by_key:
            by_key[key] = len(nodes)
            nodes.append(n)
            kids.append(ch)
        return by_key[key]

    for root in roots:
        stack = [(root, False)]
        while stack:
            n, expanded = stack.pop()
            if id(n) in by_id:
                continue
            if isinstance(n, A.SUGAR):
                raise RimmpError(f"{type(n).__name__} must be grounded before encoding")
            if expanded or isinstance(n, _LEAVES) or not A.children(n):
                by_id[id(n)] = finish(n)
                keep.append(n)
                continue
            stack.append((n, True))
            stack.extend((c, False) for c in A.children(n) if id(c) not in by_id)
    return nodes, kids, [by_id[id(r)] for r in roots]


def _scalars(n) -> tuple:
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

    def __init__(self):
        self._by_key: dict[tuple, int] = {}
        self._by_obj: dict[int, int] = {}
        self._keep: list = []

    def id(self, term) -> int:
        stack = [(term, False)]
        while stack:
            t, expanded = stack.pop()
            if id(t) in self._by_obj:
                continue
            ch = A.children(t)
            if ch and not expanded:
                stack.append((t, True))
                stack.extend((c, False) for c in ch if id(c) not in self._by_obj)
                continue
            key = (type(t),) + _scalars(t) + tuple(self._by_obj[id(c)] for c in ch)
            self._by_obj[id(t)] = self._by_key.setdefault(key, len(self._by_key))
            self._keep.append(t)
        return self._by_obj[id(term)]
