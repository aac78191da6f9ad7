"""The Spot backend: explicit arena × deterministic parity automaton, a parity game.

1. The mission ``assume -> guarantee`` goes to Spot over fresh propositions
   (:mod:`.ltl`) and is translated to a deterministic, complete, coloured
   parity automaton D, normalised to "parity max odd".
2. Product game: a vertex (turn, state, q) is an arena node with q the state
   of D *before* reading the node's letter; its edges go to every arena
   successor with D's transition on the letter and that transition's colour.
   So the word read by D is the sequence of all visited states, starting with
   the initial env-turn state (DESIGN.md).  A dead end (no move) gets one
   edge to a sink won by the other player.  A virtual environment vertex
   leads to every initial state: the system must win from each.
3. ``spot.solve_parity_game`` (Zielonka, max odd: player 1 = the system wins
   iff the largest colour seen infinitely often is odd) gives the winning
   regions and positional strategies on the product; D's state is the
   strategy's memory.  For an unrealizable mission the environment's strategy
   from a losing initial state is the counter-strategy.
"""
from __future__ import annotations

from ...errors import RimmpError, SolverNotAvailable
from ...logic import ast as A
from ..arena import ENV, SYS, Arena
from ..strategy import unfold
from .base import GameSolution, GameUnknown
from .ltl import AtomTable, to_spot


def _spot():
    try:
        import spot
        import buddy  # spottl ships buddy inside spot/ and puts it on the path
    except ImportError:
        raise SolverNotAvailable("the spot game backend needs Spot's Python bindings: "
                                 "pip install spottl") from None
    return spot, buddy


#: Spot's compile-time limit on acceptance sets (``SPOT_MAX_ACCSETS``, 32 by default).
MAX_SETS = 32


def _too_many_sets(e: Exception) -> bool:
    return isinstance(e, RuntimeError) and "acceptance sets" in str(e)


def _translations(spot, text: str):
    """Ways to a deterministic parity automaton, cheapest first.

    1. ``translate`` straight to a coloured parity max odd automaton;
    2. ``translate`` to any deterministic automaton, then ``postprocess`` to parity
       (Spot may pick a smaller acceptance on the way);
    3. a generic deterministic automaton made parity by the alternating cycle
       decomposition (``acd_transform``), which keeps the colours few.
    Each step is tried only if the previous one hit Spot's limit on acceptance sets.
    """
    yield lambda: spot.translate(text, "parity max odd", "deterministic", "complete",
                                 "colored")
    yield lambda: spot.postprocess(spot.translate(text, "generic", "deterministic"),
                                   "parity max odd", "deterministic", "complete", "colored")
    yield lambda: spot.acd_transform(spot.translate(text, "generic", "deterministic"), True)


def parity_automaton(formula: A.Formula):
    """(D, atom table): a deterministic complete parity-max-odd automaton of ``formula``.

    :class:`GameUnknown` when every translation exceeds Spot's 32 acceptance sets.
    """
    spot, _ = _spot()
    table = AtomTable.of(formula)
    text = to_spot(formula, table)
    aut, why = None, None
    for make in _translations(spot, text):
        try:
            aut = make()
            if not spot.is_complete(aut):
                aut = spot.complete(aut)
            break
        except RuntimeError as e:
            if not _too_many_sets(e):
                raise
            why = str(e)
    if aut is None:
        raise GameUnknown(f"Spot cannot build a parity automaton of the mission: {why} "
                          "(even through postprocess and the alternating cycle decomposition)")
    is_par, is_max, is_odd = aut.acc().is_parity(True)
    if not (is_par and is_max and is_odd):  # normalise (Spot may pick another kind)
        aut = spot.change_parity(aut, spot.parity_kind_max, spot.parity_style_odd)
    # "colored" still leaves some edges between SCCs without a colour (Spot 2.13,
    # e.g. F G a -> ((G F G a) U X (b -> c))): colour every edge, same language
    aut = spot.colorize_parity(aut, True)
    if not spot.is_deterministic(aut) or not spot.is_complete(aut) or \
            list(aut.acc().is_parity(True)) != [True, True, True]:
        raise RimmpError("internal error: Spot gave no deterministic complete parity automaton")
    return aut, table


class SpotGame:
    """Explicit parity game of the arena and the mission's parity automaton."""

    name = "spot"
    capabilities = {"ltl": True, "gr1_only": False, "strategy": True, "counter_strategy": True}

    def __init__(self):
        self.spot, self.buddy = _spot()

    def solve(self, arena: Arena, formula: A.Formula) -> GameSolution:
        spot, buddy = self.spot, self.buddy
        aut, table = parity_automaton(formula)
        delta = self._transitions(aut, table, arena)
        nsets = max(aut.num_sets(), 2)
        if nsets > MAX_SETS:
            raise GameUnknown(f"the parity automaton of the mission has {nsets} colours; "
                              f"Spot's games allow at most {MAX_SETS}")
        game = spot.make_twa_graph(spot.make_bdd_dict())
        game.set_acceptance(nsets, spot.acc_code.parity_max_odd(nsets))
        vid: dict[tuple, int] = {}
        owners: list[bool] = []
        keys: list[tuple] = []

        def vertex(key, owner: bool) -> int:
            if key not in vid:
                vid[key] = game.new_state()
                owners.append(owner)
                keys.append(key)
            return vid[key]
        root = vertex(("init",), False)
        sys_wins, env_wins = vertex(("sink", SYS), False), vertex(("sink", ENV), False)
        game.set_init_state(root)
        game.new_edge(sys_wins, sys_wins, buddy.bddtrue, [1])
        game.new_edge(env_wins, env_wins, buddy.bddtrue, [0])
        q0 = aut.get_init_state_number()
        edge_move: dict[int, tuple[tuple, str]] = {}
        todo = []
        for i in arena.initial:
            k = (ENV, i, q0)
            new = k not in vid
            v = vertex(k, False)
            if new:
                todo.append(k)
            edge_move[game.new_edge(root, v, buddy.bddtrue, [0])] = (k, "init")
        while todo:
            k = todo.pop()
            turn, i, q = k
            q2, colour = delta(q, i)
            src = vid[k]
            ms = arena.moves(turn, i)
            if not ms:
                game.new_edge(src, env_wins if turn == SYS else sys_wins, buddy.bddtrue, [colour])
            other = SYS if turn == ENV else ENV
            for j, name in ms:
                k2 = (other, j, q2)
                if k2 not in vid:
                    todo.append(k2)
                v2 = vertex(k2, other == SYS)
                edge_move[game.new_edge(src, v2, buddy.bddtrue, [colour])] = (k2, name)
        spot.set_state_players(game, owners)
        spot.solve_parity_game(game, True)
        winners = list(spot.get_state_winners(game))
        strat = list(spot.get_strategy(game))
        out_edges: dict[int, list[int]] = {}
        for e in game.edges():
            out_edges.setdefault(e.src, []).append(game.edge_number(e))
        info = {"automaton_states": aut.num_states(), "colours": nsets,
                "game_vertices": game.num_states()}
        realizable = bool(winners[root])
        follower = SYS if realizable else ENV

        def successors(k):
            v = vid[k]
            if k[0] == follower:
                e = strat[v]
                return [edge_move[e]] if e in edge_move else []
            return [edge_move[e] for e in out_edges.get(v, []) if e in edge_move]
        if realizable:
            graph = unfold(SYS, [(ENV, i, q0) for i in arena.initial], successors)
            return GameSolution(True, strategy=graph, info=info)
        start = edge_move[strat[root]][0]   # the environment picks a losing initial state
        graph = unfold(ENV, [start], successors)
        return GameSolution(False, counter_strategy=graph, info=info)

    def _transitions(self, aut, table: AtomTable, arena: Arena):
        """delta(q, state index) -> (q', colour) of D reading that state's letter."""
        spot, buddy = self.spot, self.buddy
        d = aut.get_dict()
        used = {str(ap) for ap in aut.ap()}
        minterms = []
        for letter in table.letters(arena):
            m = buddy.bddtrue
            for k, val in enumerate(letter):
                name = f"p{k}"
                if name in used:
                    var = d.varnum(spot.formula.ap(name))
                    m &= buddy.bdd_ithvar(var) if val else buddy.bdd_nithvar(var)
            minterms.append(m)
        cache: dict[tuple[int, int], tuple[int, int]] = {}

        def delta(q: int, i: int) -> tuple[int, int]:
            key = (q, i)
            if key not in cache:
                for e in aut.out(q):
                    if (e.cond & minterms[i]) != buddy.bddfalse:
                        cols = list(e.acc.sets())
                        if len(cols) != 1:
                            raise RimmpError("internal error: the parity automaton is not "
                                             "coloured")
                        cache[key] = (e.dst, cols[0])
                        break
                else:
                    raise RimmpError("internal error: the parity automaton is not complete")
            return cache[key]
        return delta
