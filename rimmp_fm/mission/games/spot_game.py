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
   leads to every initial state: the system must win from each.  Under the
   round reading (``reads rounds``) D is padded first (:func:`round_automaton`)
   so that it reads only the letters of the states system moves enter.
3. ``spot.solve_parity_game`` (Zielonka, max odd: player 1 = the system wins
   iff the largest colour seen infinitely often is odd) gives the winning
   regions and positional strategies on the product; D's state is the
   strategy's memory.  For an unrealizable mission the environment's strategy
   from a losing initial state is the counter-strategy.
"""
from __future__ import annotations

import time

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


# ------------------------------------------------------------ the split route
#: above this many acceptance sets a partial product is made parity (ACD) before
#: the next product, so that the sets never reach Spot's limit
_FEW_SETS = 8
#: above this many states a partial product is reduced by simulation
_SMALL = 64


def split_objective(spot, f):
    """``f`` as a Boolean tree over pieces Spot translates alone: ``("and"|"or", kids)``,
    ``("iff", (a, b))``, ``("not", (a,))`` or ``("leaf", formula)``.

    Only language-preserving rewrites: ``a -> b`` = ``!a | b``; ``G (a & b)`` =
    ``G a & G b``; ``G (c | (a & b))`` = ``G (c | a) & G (c | b)``; ``X`` distributes over
    ``&``, ``|``, ``<->`` and ``!`` (every play is infinite).  This is
    the decomposition by which Spot's own synthesis (``ltlsynt``) avoids translating a
    large conjunction of guarantees at once.
    """
    F = spot.formula

    def go(g):
        k = g.kind()
        if k in (spot.op_And, spot.op_Or):
            return ("and" if k == spot.op_And else "or", tuple(go(h) for h in g))
        if k == spot.op_Implies:
            return ("or", (("not", (go(g[0]),)), go(g[1])))
        if k == spot.op_Equiv:
            return ("iff", (go(g[0]), go(g[1])))
        if k == spot.op_Not and g[0].kind() in (spot.op_And, spot.op_Or, spot.op_Implies,
                                                 spot.op_Equiv):
            return ("not", (go(g[0]),))
        if k == spot.op_X:
            inner = go(g[0])
            if inner[0] != "leaf":    # X distributes over every Boolean connective
                return _map_leaves(inner, lambda h: go(F.X(h)))
        if k == spot.op_G and g[0].kind() == spot.op_And:
            return ("and", tuple(go(F.G(h)) for h in g[0]))
        if k == spot.op_G and g[0].kind() == spot.op_Or:
            conj = next((h for h in g[0] if h.kind() == spot.op_And), None)
            if conj is not None:
                rest = [h for h in g[0] if h != conj]
                return ("and", tuple(go(F.G(F.Or(rest + [h]))) for h in conj))
        return ("leaf", g)
    return go(f)


def _map_leaves(tree, fn):
    if tree[0] == "leaf":
        return fn(tree[1])
    return (tree[0], tuple(_map_leaves(t, fn) for t in tree[1]))


def _leaves(tree) -> int:
    return 1 if tree[0] == "leaf" else sum(_leaves(t) for t in tree[1])


def _split_automaton(spot, tree):
    """A deterministic complete automaton (any acceptance) of ``tree``: each leaf
    translated alone, combined by synchronous products (``product``: and,
    ``product_or``: or, ``dualize``: not), each exact on deterministic complete
    automata.  A product with many acceptance sets is made parity by the
    alternating cycle decomposition before it is used again."""
    def det(a):
        if not spot.is_complete(a):
            a = spot.complete(a)
        if a.num_sets() > _FEW_SETS:
            a = spot.acd_transform(a, True)
        if a.num_states() > _SMALL:   # merge simulation-equivalent states (deterministic)
            a = spot.postprocess(a, "generic", "deterministic", "complete", "low")
        return a

    def go(t):
        op, kids = t
        if op == "leaf":
            a = spot.translate(kids, "generic", "deterministic", "complete")
            if not spot.is_deterministic(a):   # Spot determinises LTL when asked to
                raise RimmpError("internal error: Spot gave no deterministic automaton")
            # the minimal automaton of a safety or obligation piece (else a unchanged);
            # on a leaf only: on the products it costs more than it saves
            return det(spot.minimize_obligation(a))
        if op == "not":
            return det(spot.dualize(go(kids[0])))
        if op == "iff":
            a, b = go(kids[0]), go(kids[1])
            return det(spot.product_or(det(spot.product(a, b)),
                                       det(spot.product(spot.dualize(a), spot.dualize(b)))))
        auts = [go(k) for k in kids]
        out = auts[0]
        for b in auts[1:]:
            out = det(spot.product(out, b) if op == "and" else spot.product_or(out, b))
        return out
    return go(tree)


def parity_automaton(formula: A.Formula):
    """(D, atom table): a deterministic complete parity-max-odd automaton of ``formula``.

    The routes of :func:`_translations` first; if each hits Spot's 32 acceptance
    sets, a formula that splits into several pieces (:func:`split_objective`) is
    translated piece by piece and the pieces' automata combined by products, each
    kept below the limit.  (The split route is a fallback, not the default: its
    products are often larger than Spot's translation of the whole formula.)
    :class:`GameUnknown` when every route exceeds the limit.
    """
    spot, _ = _spot()
    table = AtomTable.of(formula)
    text = to_spot(formula, table)
    aut, why = None, None
    def split():        # the fallback's split only once the other routes failed
        tree = split_objective(spot, spot.formula(text))
        return (spot.acd_transform(_split_automaton(spot, tree), True)
                if _leaves(tree) > 1 else None)

    for make in [*_translations(spot, text), split]:
        try:
            aut = make()
            if aut is None:
                continue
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


def round_automaton(aut):
    """D padded for the round reading (``reads rounds``, DESIGN.md "Mission game"):
    D reads only the letter of the state each system move enters.

    The arena automaton of :meth:`SpotGame._product` reads one letter per edge: the
    root's edge into an initial state, then an environment move, a system move, an
    environment move, …  The padded automaton has two copies of D's states: in
    ``(q, skip)`` any letter leads to ``(q, read)`` (an environment move: D does not
    move), in ``(q, read)`` D's own edges lead to ``(q', skip)``; its initial state
    skips the root's edge.  The skipped edges have colour 0, the least colour, which
    never decides the max parity of an infinite play (that play reads infinitely
    many system moves, whose colours are D's, all >= 0).  Deterministic, complete,
    parity max odd like D, and twice D's size."""
    spot, buddy = _spot()
    d = aut.get_dict()
    out = spot.make_twa_graph(d)
    out.copy_ap_of(aut)
    out.set_acceptance(aut.num_sets(), aut.get_acceptance())
    n = aut.num_states()
    skip = [out.new_state() for _ in range(n)]
    read = [out.new_state() for _ in range(n)]
    start = out.new_state()
    out.set_init_state(start)
    out.new_edge(start, skip[aut.get_init_state_number()], buddy.bddtrue, [0])
    for q in range(n):
        out.new_edge(skip[q], read[q], buddy.bddtrue, [0])
        for e in aut.out(q):
            out.new_edge(read[q], skip[e.dst], e.cond, e.acc)
    return out


class SpotGame:
    """Explicit parity game of the arena and the mission's parity automaton."""

    name = "spot"
    capabilities = {"ltl": True, "gr1_only": False, "strategy": True, "counter_strategy": True,
                    "rounds": True}

    def __init__(self):
        self.spot, self.buddy = _spot()

    def solve(self, arena: Arena, formula: A.Formula) -> GameSolution:
        spot = self.spot
        times: dict[str, float] = {}
        t0 = time.process_time()
        aut, table = parity_automaton(formula)
        if arena.rounds:   # one letter per round: D reads only what system moves enter
            aut = round_automaton(aut)
        times["automaton"] = time.process_time() - t0
        t0 = time.process_time()
        game, nodes, names, pairs = self._product(aut, table, arena)
        times["product"] = time.process_time() - t0
        t0 = time.process_time()
        spot.solve_parity_game(game)
        winners = spot.get_state_winners(game)
        strat = spot.get_strategy(game)
        times["solve"] = time.process_time() - t0
        t0 = time.process_time()
        realizable = bool(winners[game.get_init_state_number()])
        graph = self._outcome(game, nodes, names, pairs, strat, realizable)
        times["strategy"] = time.process_time() - t0
        info = {"automaton_states": aut.num_states(), "colours": game.num_sets(),
                "game_vertices": game.num_states(), "seconds": times}
        if realizable:
            return GameSolution(True, strategy=graph, info=info)
        return GameSolution(False, counter_strategy=graph, info=info)

    def _product(self, aut, table: AtomTable, arena: Arena):
        """The parity game: Spot's product of the arena automaton with D, plus sinks.

        The arena automaton has a root (environment) with an edge to every
        initial node and an edge per move; each edge reads the letter of the
        state it enters (a BDD minterm over D's propositions), so D reads the
        sequence of all visited states.  ``spot.product`` keeps the reachable
        pairs (node, q), q being D's state after the node's letter; the colours
        are D's.  A dead end (node without a move) gets an edge to a sink won by
        the other player.  Returns (game, nodes, names): nodes[v] = (turn, state,
        q) of product state v (None for the root and the sinks); names[(a, b)] =
        the move name of the arena edge between arena-automaton states a and b;
        pairs[v] = (arena-automaton state, q) of product state v.
        """
        spot, buddy = self.spot, self.buddy
        d = aut.get_dict()
        arena_aut = spot.make_twa_graph(d)
        arena_aut.copy_ap_of(aut)
        used = [(k, d.varnum(spot.formula.ap(f"p{k}"))) for k in range(len(table.atoms))
                if spot.formula.ap(f"p{k}") in set(aut.ap())]
        letters = []
        for letter in table.letters(arena):
            m = buddy.bddtrue
            for k, var in used:
                m &= buddy.bdd_ithvar(var) if letter[k] else buddy.bdd_nithvar(var)
            letters.append(m)
        turn_of = [None]                     # arena-automaton state -> (turn, state index)
        num: dict[tuple[str, int], int] = {}
        root = arena_aut.new_state()
        for turn, moves in ((ENV, arena.env), (SYS, arena.sys)):
            for i in moves:
                num[(turn, i)] = arena_aut.new_state()
                turn_of.append((turn, i))
        arena_aut.set_init_state(root)
        names: dict[tuple[int, int], str] = {}
        for i in arena.initial:
            arena_aut.new_edge(root, num[(ENV, i)], letters[i])
            names[(root, num[(ENV, i)])] = "init"
        for (turn, i), a in num.items():
            other = SYS if turn == ENV else ENV
            for j, name in arena.moves(turn, i):
                b = num[(other, j)]
                if (a, b) not in names:
                    names[(a, b)] = name
                    arena_aut.new_edge(a, b, letters[j])
        game = spot.product(arena_aut, aut)
        pairs = game.get_product_states()
        # spot.product may drop D's colours where it sees they do not matter (a weak
        # product keeps marks only in accepting components): colour every edge again
        # (the language is the same), and make room for the sinks' colours 0 and 1
        if list(game.acc().is_parity(True)) != [True, True, True]:
            game = spot.change_parity(game, spot.parity_kind_max, spot.parity_style_odd)
        game = spot.colorize_parity(game, True)
        if game.num_sets() < 2:
            game.set_acceptance(2, spot.acc_code.parity_max_odd(2))
        if game.num_sets() > MAX_SETS:
            raise GameUnknown(f"the product game needs {game.num_sets()} colours; "
                              f"Spot's games allow at most {MAX_SETS}")
        nodes: list = []
        owners: list[bool] = []
        dead: list[tuple[int, bool]] = []
        for v, (a, q) in enumerate(pairs):
            t = turn_of[a]
            if t is None:
                nodes.append(None)
                owners.append(False)
                continue
            nodes.append((t[0], t[1], q))
            owners.append(t[0] == SYS)
            if not arena.moves(t[0], t[1]):
                dead.append((v, t[0] == SYS))
        sys_wins, env_wins = game.new_state(), game.new_state()
        nodes += [None, None]
        owners += [False, False]
        game.new_edge(sys_wins, sys_wins, buddy.bddtrue, [1])
        game.new_edge(env_wins, env_wins, buddy.bddtrue, [0])
        for v, sys_turn in dead:   # the player without a move loses
            game.new_edge(v, env_wins if sys_turn else sys_wins, buddy.bddtrue, [0])
        spot.set_state_players(game, owners)
        return game, nodes, names, pairs

    @staticmethod
    def _outcome(game, nodes, names, pairs, strat, realizable: bool):
        """The outcome graph of the winner's positional strategy on the product
        (only the part reachable under the strategy: per-state work for the
        certificate, not per edge of the product)."""
        follower = SYS if realizable else ENV
        root = game.get_init_state_number()
        # arena-automaton state of each product state, as a Python list: indexing Spot's
        # vector of pairs costs a wrapper object per access (twice per edge here)
        where = [a for a, _ in pairs] + [None] * (len(nodes) - len(pairs))

        def edge_key(e):
            dst = e.dst
            if nodes[dst] is None:            # into a sink: a dead end, no outcome edge
                return None
            return nodes[dst], names[(where[e.src], where[dst])]
        keyv = {n: v for v, n in enumerate(nodes) if n is not None}

        def successors(k):
            v = keyv[k]
            if k[0] == follower:
                out = [edge_key(game.edge_storage(strat[v]))]
            else:
                out = [edge_key(e) for e in game.out(v)]
            return [x for x in out if x is not None]
        if realizable:
            init = [nodes[e.dst] for e in game.out(root)]
            return unfold(SYS, sorted(init, key=lambda k: k[1]), successors)
        start = nodes[game.edge_storage(strat[root]).dst]  # a losing initial state
        return unfold(ENV, [start], successors)
