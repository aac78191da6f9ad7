"""Strategies as outcome graphs (seed Sec. V-B: a finite-state transducer).

A strategy of one player with finite memory is given by its *outcome graph*:
nodes are (mission state, memory, turn); at a node of the player who follows
the strategy there is exactly one successor (its choice), at the opponent's
nodes one successor per enabled move; a node without successors is a dead
end (its owner has no move and loses).  Every play consistent with the
strategy is a path from an initial node, so the outcome graph is what the
independent check (:mod:`.verify`) examines.

``owner`` is "sys" for a winning strategy of the system and "env" for a
counter-strategy of the environment.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Hashable, Iterable

from .arena import ENV, SYS, Arena


@dataclass(frozen=True)
class OutcomeNode:
    id: int
    state: int          # index into Arena.states
    turn: str           # "env" | "sys"
    memory: Hashable    # the strategy's memory (automaton state, transducer node…)


@dataclass(frozen=True)
class OutcomeGraph:
    owner: str
    nodes: tuple[OutcomeNode, ...]
    initial: tuple[int, ...]
    edges: tuple[tuple[int, int, str], ...]

    def successors(self) -> dict[int, list[tuple[int, str]]]:
        out: dict[int, list[tuple[int, str]]] = {n.id: [] for n in self.nodes}
        for a, b, name in self.edges:
            out[a].append((b, name))
        return out

    def to_json(self, arena: Arena) -> dict:
        """The ``strategy``/``counter_strategy`` object of ``rimmp-check synth --json``."""
        return {"owner": self.owner,
                "nodes": [{"id": n.id, "turn": n.turn,
                           "state": arena.space.as_dict(arena.states[n.state])}
                          for n in self.nodes],
                "initial": list(self.initial),
                "edges": [[a, b, name] for a, b, name in self.edges]}

    def plans(self, arena: Arena) -> dict[str, dict]:
        """Plan records of the computed system moves on the edges, keyed ``"from->to"``."""
        if not arena.computed:
            return {}
        by_id = {n.id: n for n in self.nodes}
        out = {}
        for a, b, _ in self.edges:
            na, nb = by_id[a], by_id[b]
            if na.turn == SYS:
                plan = arena.plans.get((na.state, nb.state))
                if plan is not None:
                    out[f"{a}->{b}"] = plan
        return out


Key = tuple  # (turn, state index, memory)


def unfold(owner: str, initial: Iterable[Key],
           successors: Callable[[Key], list[tuple[Key, str]]]) -> OutcomeGraph:
    """The outcome graph reachable from ``initial`` keys, numbered breadth-first.

    ``successors(key)`` gives the (key, move name) successors of a node: the
    single strategy choice at the owner's nodes, every move elsewhere.
    """
    ids: dict[Key, int] = {}
    order: list[Key] = []

    def node(k: Key) -> int:
        if k not in ids:
            ids[k] = len(order)
            order.append(k)
        return ids[k]
    init = tuple(node(k) for k in initial)
    edges = []
    i = 0
    while i < len(order):
        k = order[i]
        for k2, name in successors(k):
            edges.append((ids[k], node(k2), name))
        i += 1
    nodes = tuple(OutcomeNode(ids[k], k[1], k[0], k[2]) for k in order)
    return OutcomeGraph(owner, nodes, init, tuple(edges))


def lasso(graph: OutcomeGraph) -> tuple[list[int], int | None]:
    """A path from an initial node following first successors until it repeats.

    Returns (path, loop start index) or (path, None) when it ends in a dead end.
    """
    succ = graph.successors()
    path: list[int] = []
    pos: dict[int, int] = {}
    cur = graph.initial[0]
    while cur not in pos:
        pos[cur] = len(path)
        path.append(cur)
        if not succ[cur]:
            return path, None
        cur = succ[cur][0][0]
    return path, pos[cur]


def describe_lasso(graph: OutcomeGraph, arena: Arena) -> str:
    """A short text of a play consistent with ``graph`` (a losing play for a counter-strategy)."""
    by_id = {n.id: n for n in graph.nodes}
    succ = graph.successors()
    path, loop = lasso(graph)

    def show(i):
        n = by_id[i]
        return f"[{arena.space.show(arena.states[n.state])}]{'e' if n.turn == ENV else 's'}"
    parts = []
    for k, i in enumerate(path):
        if loop is not None and k == loop:
            parts.append("(")
        parts.append(show(i))
        nxt = succ[i][0] if succ[i] else None
        if nxt is not None:
            parts.append(f"-{nxt[1]}->")
    if loop is None:
        last = by_id[path[-1]]
        who = "the system" if last.turn == SYS else "the environment"
        parts.append(f"and {who} has no move")
    else:
        parts.append(")^ω")
    return " ".join(parts)
