"""The yardstick of figure (e): a mission game solved by Spot alone, on the same arena.

Kept apart from :mod:`.suite` so that the figures the suite runs (``game_figure``)
can use it without importing the suite back."""
from __future__ import annotations


def direct_spot(arena, formula) -> bool:
    """Realizability by Spot alone: the arena as a Spot automaton (an edge reads the
    letter of the state it enters; under the round reading the automaton skips the
    environment's edges), ``spot.product`` with the mission's parity
    automaton, and ``solve_parity_game`` on that product.  Arenas with dead ends
    are refused (ValueError): the product would need explicit sinks."""
    import spot
    import buddy  # spottl ships buddy inside spot/ and puts it on the path

    from ..mission.arena import ENV, SYS
    from ..mission.games.spot_game import parity_automaton, round_automaton
    dpa, table = parity_automaton(formula)
    if arena.rounds:   # the round reading: the automaton reads what system moves enter
        dpa = round_automaton(dpa)
    d = dpa.get_dict()
    a = spot.make_twa_graph(d)
    names = [f"p{i}" for i in range(len(table.atoms))]
    var = {n: a.register_ap(n) for n in names}

    def letter(vals):
        m = buddy.bddtrue
        for n, v in zip(names, vals):
            m &= buddy.bdd_ithvar(var[n]) if v else buddy.bdd_nithvar(var[n])
        return m
    letters = [letter(v) for v in table.letters(arena)]
    node = {}
    owner = []
    root = a.new_state()
    owner.append(False)
    for turn, table_ in ((ENV, arena.env), (SYS, arena.sys)):
        for i in table_:
            node[(turn, i)] = a.new_state()
            owner.append(turn == SYS)
    a.set_init_state(root)
    a.set_acceptance(0, spot.acc_code("t"))
    for i in arena.initial:
        a.new_edge(root, node[(ENV, i)], letters[i])
    for (turn, i), v in node.items():
        ms = arena.moves(turn, i)
        if not ms:
            raise ValueError("arena with a dead end")
        other = SYS if turn == ENV else ENV
        for j, _ in ms:
            a.new_edge(v, node[(other, j)], letters[j])
    prod = spot.product(a, dpa)
    pairs = [(left, right) for left, right in prod.get_product_states()]
    is_par, is_max, is_odd = prod.acc().is_parity(True)
    if not (is_par and is_max and is_odd):
        prod = spot.change_parity(prod, spot.parity_kind_max, spot.parity_style_odd)
    prod = spot.colorize_parity(prod, True)
    spot.set_state_players(prod, [owner[left] for left, _ in pairs])
    spot.solve_parity_game(prod)
    return bool(spot.get_state_winners(prod)[prod.get_init_state_number()])


__all__ = ["direct_spot"]
