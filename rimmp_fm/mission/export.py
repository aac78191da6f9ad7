"""Strategy exports: Graphviz DOT of the outcome graph, and HOA of a Mealy machine.

DOT draws the outcome graph itself (ellipses: environment turn, boxes:
system turn; edges named by the move).

HOA (Spot's printer) gives the strategy as a Mealy machine in Spot's
synthesis convention (``set_synthesis_outputs``): its states are the
outcome-graph nodes where the *opponent* moves, and each transition reads
the opponent's move as input propositions and emits the strategy's answer
as output propositions.  A mission state is encoded one-hot: ``P:x=v`` for
each value v of a non-boolean variable x and ``P:b`` for a boolean b, with
P the player who chose the state (``env`` / ``sys``).  For a counter-
strategy (the environment moves first) the transition from the start state
has only outputs: the environment's first choice.
"""
from __future__ import annotations

from .arena import Arena
from .strategy import OutcomeGraph


def _dot_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_dot(graph: OutcomeGraph, arena: Arena) -> str:
    kind = "strategy" if graph.owner == "sys" else "counter_strategy"
    lines = [f"digraph {kind} {{", "  rankdir=LR;", "  start [shape=point];"]
    for n in graph.nodes:
        label = f"{n.id}: {arena.space.show(arena.states[n.state])}"
        shape = "ellipse" if n.turn == "env" else "box"
        lines.append(f"  n{n.id} [label={_dot_str(label)}, shape={shape}];")
    for i in graph.initial:
        lines.append(f"  start -> n{i};")
    for a, b, name in graph.edges:
        lines.append(f"  n{a} -> n{b} [label={_dot_str(name)}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _ap_names(arena: Arena, player: str) -> list[tuple[str, int, object]]:
    """(AP name, variable position, value or None for a boolean) for one player."""
    out = []
    for k, (name, dom) in enumerate(zip(arena.space.names, arena.space.domains)):
        if dom == (False, True):
            out.append((f"{player}:{name}", k, None))
        else:
            out.extend((f"{player}:{name}={v}", k, v) for v in dom)
    return out


def to_hoa(graph: OutcomeGraph, arena: Arena) -> str:
    """The strategy as a Mealy machine in HOA (see the module docstring)."""
    import spot
    import buddy
    owner = graph.owner
    opponent = "env" if owner == "sys" else "sys"
    aut = spot.make_twa_graph(spot.make_bdd_dict())
    aps = {p: [(aut.register_ap(n), k, v) for n, k, v in _ap_names(arena, p)]
           for p in (opponent, owner)}
    outputs = buddy.bddtrue
    for var, _, _ in aps[owner]:
        outputs &= buddy.bdd_ithvar(var)

    def enc(player: str, state_index: int):
        st = arena.states[state_index]
        m = buddy.bddtrue
        for var, k, v in aps[player]:
            on = bool(st[k]) if v is None else st[k] == v
            m &= buddy.bdd_ithvar(var) if on else buddy.bdd_nithvar(var)
        return m
    by_id = {n.id: n for n in graph.nodes}
    succ = graph.successors()
    states = {n.id: aut.new_state() for n in graph.nodes if n.turn == opponent}
    start = aut.new_state()
    aut.set_init_state(start)
    aut.set_acceptance(0, spot.acc_code("t"))

    def answer(b):
        """The owner's choice at node b (None at a dead end)."""
        return succ[b][0][0] if succ[b] else None
    for i in graph.initial:
        n = by_id[i]
        if n.turn == opponent:
            aut.new_edge(start, states[i], enc(opponent, n.state))
        elif answer(i) is not None:
            c = answer(i)
            aut.new_edge(start, states[c], enc(owner, by_id[c].state))
    for a, _ in states.items():
        for b, _ in succ[a]:
            c = answer(b)
            if c is not None:
                aut.new_edge(states[a], states[c],
                             enc(opponent, by_id[b].state) & enc(owner, by_id[c].state))
    spot.set_synthesis_outputs(aut, outputs)
    return aut.to_str("hoa") + "\n"
