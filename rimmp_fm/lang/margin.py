"""The ``supervisor margin`` of a robot: a checked expression tree M(v).

The parser builds tuples ``("num", q, pos)``, ``("name", x, pos)``,
``(op, a, b, pos)`` for ``+ - * /`` and ``("neg", a, pos)``.  A margin may
use the speed ``v`` and the robot's parameters ``A``, ``B``, ``eps``, ``V``
(the moving obstacles' speed) and ``D_s`` (its radius); a divisor must not
contain ``v``, so that M is a polynomial in v once the parameters are
numbers (what the certificate checker needs).
"""
from __future__ import annotations

from fractions import Fraction
from typing import Any, Callable, Iterator, Mapping

from ..errors import spec_error_at

NAMES = ("v", "A", "B", "eps", "V", "D_s")

#: a node of the margin tree: a tagged tuple (tag first, position last) whose
#: middle holds a number, a name or the child nodes, depending on the tag
MarginTree = tuple[Any, ...]


def nodes(tree: MarginTree) -> Iterator[MarginTree]:
    """Every node of ``tree`` (iteratively)."""
    stack = [tree]
    while stack:
        n = stack.pop()
        yield n
        if n[0] not in ("num", "name"):
            stack.extend(n[1:-1])


def check_margin(tree: MarginTree, robot: str) -> None:
    """Unknown names and divisors containing v are errors at their position."""
    for n in nodes(tree):
        if n[0] == "name" and n[1] not in NAMES:
            raise spec_error_at(n[2], f"robot '{robot}': the supervisor margin may use "
                                      f"{', '.join(NAMES)}; '{n[1]}' is none of them")
        if n[0] == "/" and any(m[0] == "name" and m[1] == "v" for m in nodes(n[2])):
            raise spec_error_at(n[-1], f"robot '{robot}': the supervisor margin divides by an "
                                       "expression in v; only the parameters may divide")


def fold(tree: MarginTree, leaf: Callable[[Any], Any],
         node: Callable[[Any, list[Any]], Any]) -> Any:
    """Post-order fold without recursion: ``leaf(n)`` at numbers and names,
    ``node(n, values of the children)`` elsewhere."""
    done: dict[int, object] = {}
    stack = [(tree, False)]
    while stack:
        n, ready = stack.pop()
        kids = [] if n[0] in ("num", "name") else list(n[1:-1])
        if kids and not ready:
            stack.append((n, True))
            stack.extend((k, False) for k in kids)
            continue
        done[id(n)] = node(n, [done[id(k)] for k in kids]) if kids else leaf(n)
    return done[id(tree)]


def value(tree: MarginTree, env: Mapping[str, Any]) -> Any:
    """M at ``env`` (name -> number; Fractions stay exact, floats stay floats)."""
    ops = {"+": lambda x, y: x + y, "-": lambda x, y: x - y, "*": lambda x, y: x * y,
           "/": lambda x, y: x / y}
    return fold(tree, lambda n: n[1] if n[0] == "num" else env[n[1]],
                 lambda n, xs: -xs[0] if n[0] == "neg" else ops[n[0]](*xs))


def _leaf_text(n: MarginTree) -> str:
    if n[0] == "name":
        name: str = n[1]
        return name
    q: Fraction = n[1]
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def text(tree: MarginTree) -> str:
    """The margin as written (fully parenthesised where it nests)."""
    written: str = fold(tree, _leaf_text, lambda n, xs: f"-({xs[0]})" if n[0] == "neg"
                        else f"({xs[0]} {n[0]} {xs[1]})")
    return written


__all__ = ["check_margin", "nodes", "text", "value", "NAMES"]
