"""Independent check of strategies and counter-strategies (before anything is reported).

Part of the trusted core (:mod:`rimmp_fm.check`; the move semantics is in
:mod:`.moves`).  Shares no code with the arena builder or the game solvers
beyond the formula AST: it reads the outcome graph as JSON-like data
(``OutcomeGraph.to_json``), evaluates formulas with its own small
interpreter, enumerates moves by brute force (for each state and command,
every value of the variables the effect primes; the frame rule fixes the
others), and talks to Spot through its own printer (:mod:`.spot_text`,
propositions named by the atom's text).  Checked, for a strategy of the
system (owner "sys") and dually for a counter-strategy (owner "env"):

1. shape: ids, alternating turns, values in their domains; the initial nodes
   are exactly the initial states (owner sys) or one initial state (env);
2. moves: at the owner's nodes exactly one successor, and it is a real move
   (the named guarded command's guard holds and its effect holds under the
   frame rule; a computed move has a SAT plan record whose actions replay in
   the task's discrete semantics, position atoms being unknown); at the
   opponent's nodes the successors are exactly the enabled moves' results;
   for a counter-strategy over computed moves that includes the system's
   completeness: every state the check's own position-free replay reaches
   within K_max actions needs an ITMP answer, a plan (then it is a successor)
   or UNSAT, so a pair wrongly pruned by the relaxation is caught here;
3. LTL (DESIGN.md: the mission reads all visited states): every infinite path
   of the outcome graph satisfies φ = assume → guarantee — the product of
   the graph with a Büchi automaton of ¬φ is empty; dually, for a
   counter-strategy the product with an automaton of φ is empty.  Finite
   paths end where the opponent has no move, which that opponent loses.
   Under the round reading (``reads rounds``) the word of a path is the
   sequence of the states its system moves enter, one letter per round
   (environment move, then system move): the automaton is padded so that it
   reads only the letters of the system's edges (:func:`_skip_padded`).

Returns a :class:`CheckResult` listing every failure (unified-planning's
``ValidationResult`` habit) instead of raising.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..logic import ast as A
from ..status import CheckFailure
from .automaton import checker_options
from .moves import Key, Moves, State, _key, compile_holds, holds, reachable, replay
from .spot_text import mission_objective, spot_text



@dataclass
class CheckResult:
    ok: bool = True
    failures: list[CheckFailure] = field(default_factory=list)
    checked: dict[str, Any] = field(default_factory=dict)
    refuted_used: set[tuple[Key, Key]] = field(default_factory=set)   # refuted pairs relied on

    def fail(self, code: str, msg: str) -> None:
        """Record a failure; ``code``: shape, move, initial, evidence or objective (the
        part of the check), ``msg`` names the node or edge it concerns."""
        self.ok = False
        if len(self.failures) < 50:
            self.failures.append(CheckFailure(code, "", msg))


# ------------------------------------------------------------ the check
@dataclass(frozen=True)
class Evidence:
    """What the check needs besides the outcome graph.

    ``plans`` maps (source key, target key) to the plan record of every
    computed system move of the arena (computed missions only), ``task`` is
    the task whose actions a plan must replay in, ``refuted`` the (source key,
    target key) pairs ITMP answered UNSAT and ``k_max`` its horizon (both
    needed to check a counter-strategy over computed moves).
    """

    plans: dict[tuple[Key, Key], Any] | None = None
    task: Any = None
    refuted: frozenset[tuple[Key, Key]] | None = None
    k_max: int | None = None


def check_outcome(mission: Any, graph: dict[str, Any], formula: Any = None,
                  evidence: Evidence = Evidence()) -> CheckResult:
    """Check an outcome graph (``OutcomeGraph.to_json``) against the mission
    (``formula``: the objective; by default the core's own ``assume -> guarantee``)."""
    res = CheckResult()
    if formula is None:
        formula = mission_objective(mission)
    owner = graph.get("owner")
    if owner not in ("sys", "env"):
        res.fail("shape", f"owner must be 'sys' or 'env', not {owner!r}")
        return res
    moves = Moves(mission.variables)
    nodes = {n["id"]: n for n in graph["nodes"]}
    if len(nodes) != len(graph["nodes"]):
        res.fail("shape", "duplicate node ids")
    succ: dict[Any, list[tuple[Any, str]]] = {i: [] for i in nodes}
    for a, b, name in graph["edges"]:
        if a not in nodes or b not in nodes:
            res.fail("shape", f"edge {a}->{b} refers to a missing node")
            return res
        succ[a].append((b, name))
    # _in_domain (value and type) as set membership: linear in the nodes, not nodes x domain
    typed = {k: {(type(d), d) for d in dom} for k, dom in moves.domains.items()}

    def in_domain(k: str, v: Any) -> bool:
        try:
            return (type(v), v) in typed[k]
        except TypeError:   # unhashable (a list, a dict): no domain value
            return False
    names = set(moves.names)
    for n in nodes.values():
        st = n["state"]
        if set(st) != names or not all(in_domain(k, st[k]) for k in st):
            res.fail("shape", f"node {n['id']}: {st} is not a valuation of the mission variables")
            return res
        if n.get("turn") not in ("env", "sys"):
            # any other label would escape both the owner's and the opponent's rules
            res.fail("shape", f"node {n['id']}: turn {n.get('turn')!r} is neither 'env' nor 'sys'")
            return res
    _check_initial(mission, graph, nodes, owner, moves, res)
    env_cmds, sys_cmds = tuple(mission.environment), mission.system
    reach: dict[Key, set[Key]] = {}   # cache of the position-free reachable sets
    named: dict[tuple[str, Key], dict[str, set[Key]]] = {}   # the moves of a state, by name
    legal: dict[tuple[str, str, Key, Key], bool] = {}   # one verdict per arena edge
    keys = {i: _key(n["state"]) for i, n in nodes.items()}
    for i, n in nodes.items():
        turn, s = n["turn"], n["state"]
        out = succ[i]
        cmds = env_cmds if turn == "env" else sys_cmds
        # the opponent's moves are enumerated (once per state): an edge there is legal iff
        # its target is among its command's successors (command_successors yields exactly
        # the s2 with legal(c, s, s2), and the shape check put s2 in the domains)
        by_name = (_named_moves(turn, s, cmds, moves, named)
                   if turn != owner and cmds is not None else None)
        for b, name in out:
            if nodes[b]["turn"] == turn:
                res.fail("move", f"edge {i}->{b}: turns must alternate")
                continue
            if by_name is not None:
                ok = keys[b] in by_name.get(name, ())
            elif cmds is not None:   # the owner's choice: one edge, evaluated once
                lk = (turn, name, keys[i], keys[b])
                if lk not in legal:
                    legal[lk] = _legal_move(turn, name, s, nodes[b]["state"], env_cmds,
                                            sys_cmds, moves, evidence)
                ok = legal[lk]
            else:
                ok = _legal_move(turn, name, s, nodes[b]["state"], env_cmds, sys_cmds, moves,
                                 evidence)
            if not ok:
                res.fail("move", f"edge {i}->{b} '{name}': not a {turn} move from {s} to "
                         f"{nodes[b]['state']}")
        if turn == owner:
            if len(out) != 1:
                res.fail("move", f"node {i} ({owner} to move): {len(out)} successors, expected one")
        else:
            want = (set().union(*by_name.values()) if by_name is not None
                    else _sys_moves(s, sys_cmds, moves, evidence))
            have = {keys[b] for b, _ in out}
            if have != want or len(out) != len(have):
                res.fail("move", f"node {i} ({turn} to move): successors {sorted(have)} but the "
                         f"enabled moves lead to {sorted(want)}")
            if turn == "sys" and sys_cmds is None:
                _check_unplanned(i, s, want, moves, evidence, reach, res)
    if res.ok:
        _check_ltl(graph, nodes, formula, owner, res,
                   rounds=getattr(mission, "reads", "states") == "rounds")
    res.checked = {"owner": owner, "nodes": len(nodes), "edges": len(graph["edges"])}
    return res


def _check_initial(mission: Any, graph: dict[str, Any], nodes: dict[Any, Any], owner: str,
                   moves: Moves, res: CheckResult) -> None:
    init = mission.init.formula if mission.init else A.TRUE
    init_fn = compile_holds(init)
    want = {_key(s) for s in moves.all if init_fn(s) is True}
    got = [nodes[i] for i in graph["initial"] if i in nodes]
    if len(got) != len(graph["initial"]) or any(n["turn"] != "env" for n in got):
        res.fail("initial", "initial nodes must exist and be environment-turn nodes")
        return
    have = {_key(n["state"]) for n in got}
    if owner == "sys" and have != want:
        res.fail("initial", f"initial nodes {sorted(have)} are not the initial states {sorted(want)}")
    if owner == "env" and (len(got) != 1 or not have <= want):
        res.fail("initial", "a counter-strategy starts in exactly one initial state")


def _sys_moves(s: State, sys_cmds: Any, moves: Moves, ev: Evidence) -> set[Key]:
    if sys_cmds is not None:
        return moves.successors(sys_cmds, s)
    k = _key(s)
    return {k} | {b for (a, b), rec in (ev.plans or {}).items()
                  if a == k and rec.get("status", "sat") == "sat"}


def _check_unplanned(i: Any, s: State, want: set[Key], moves: Moves, ev: Evidence,
                     reach: dict[Key, set[Key]], res: CheckResult) -> None:
    """A system node of a counter-strategy over computed moves: no move may be
    missing, so every state the position-free replay reaches from ``s`` within
    K_max actions must have an ITMP answer (a plan, then it is in ``want``, or UNSAT)."""
    if ev.task is None or ev.refuted is None:
        res.fail("evidence", f"node {i}: a counter-strategy over computed moves needs the task and "
                 "the ITMP answers (UNSAT pairs) to show that no system move is missing")
        return
    k = _key(s)
    if k not in reach:
        reach[k] = reachable(ev.task, s, ev.k_max, moves.names)
    missing = sorted(t for t in reach[k] - want if (k, t) not in ev.refuted)
    res.refuted_used.update((k, t) for t in reach[k] - want if (k, t) in ev.refuted)
    if missing:
        res.fail("evidence", f"node {i} (sys to move): {len(missing)} state(s) reachable from {s} in the "
                 f"task's discrete semantics have no ITMP answer, e.g. {missing[0]}")


def _named_moves(turn: str, s: State, cmds: Any, moves: Moves,
                 named: dict[tuple[str, Key], dict[str, set[Key]]]) -> dict[str, set[Key]]:
    """Command name -> the keys of its successors from ``s`` (once per (turn, state))."""
    k = (turn, _key(s))
    if k not in named:
        by: dict[str, set[Key]] = {}
        for c in cmds:
            by.setdefault(c.name, set()).update(_key(t) for t in moves.command_successors(c, s))
        named[k] = by
    return named[k]


def _legal_move(turn: str, name: str, s: State, s2: State, env_cmds: Any, sys_cmds: Any,
                moves: Moves, ev: Evidence) -> bool:
    cmds = env_cmds if turn == "env" else sys_cmds
    if cmds is not None:
        return any(c.name == name and moves.legal(c, s, s2) for c in cmds)
    if name == "stay":
        return s == s2
    plan = (ev.plans or {}).get((_key(s), _key(s2)))
    if plan is None or plan.get("status", "sat") != "sat":
        return False
    acts = plan.get("actions")
    if ev.task is None or acts is None:
        return True
    return replay(ev.task, [str(a) for a in acts], s, s2, moves.names)


# ------------------------------------------------------------ LTL via Spot
def _check_ltl(graph: dict[str, Any], nodes: dict[Any, Any], formula: Any, owner: str,
               res: CheckResult, rounds: bool = False) -> None:
    import spot  # untyped: pyproject.toml [tool.mypy] ignores missing imports of spot.*
    import buddy  # type: ignore[import-not-found]  # noqa: I001 (Spot's BDD library, after spot)
    text, atoms = spot_text(formula)
    # any automaton of the language will do for an emptiness check (the options are the
    # ones the audit's limits count the automaton with, check.limits.objective_reason)
    bad = spot.translate(f"!({text})" if owner == "sys" else text,
                         *checker_options(len(graph["edges"])))
    d = bad.get_dict()
    aut = spot.make_twa_graph(d)
    vars_ = {t: aut.register_ap(t) for t in sorted(atoms)}
    state = {i: aut.new_state() for i in sorted(nodes)}
    start = aut.new_state()
    aut.set_init_state(start)
    aut.set_acceptance(0, spot.acc_code("t"))

    atom_fns = {t: compile_holds(atoms[t]) for t in vars_}

    def letter(i: Any) -> Any:
        m = buddy.bddtrue
        for t, v in vars_.items():
            m &= buddy.bdd_ithvar(v) if atom_fns[t](nodes[i]["state"]) else buddy.bdd_nithvar(v)
        return m
    by_state: dict[Key, Any] = {}     # one letter per mission state, not per node
    labels = {}
    for i in nodes:
        k = _key(nodes[i]["state"])
        if k not in by_state:
            by_state[k] = letter(i)
        labels[i] = by_state[k]
    for i in graph["initial"]:
        aut.new_edge(start, state[i], labels[i])
    for a, b, _ in graph["edges"]:
        aut.new_edge(state[a], state[b], labels[b])
    if rounds:
        bad = _skip_padded(spot, buddy, bad)
    if aut.intersects(bad):
        run = aut.intersecting_word(bad)
        what = "violates" if owner == "sys" else "satisfies"
        res.fail("objective", f"an outcome {what} the mission: {run}")


def _skip_padded(spot: Any, buddy: Any, aut: Any) -> Any:
    """``aut`` reading only every other letter after the first, for the round reading.

    The graph's automaton reads one letter per edge: into an initial node, then an
    environment move, a system move, and so on; only the system moves' letters are
    the rounds'.  The padded automaton has two copies of ``aut``'s states: from
    ``skip[q]`` any letter leads to ``read[q]``, from ``read[q]`` ``aut``'s own edges
    (conditions and marks) lead to ``skip[q']``, and a new initial state skips the
    first letter into ``skip[init]``.  The skipped edges carry no mark, so the marks
    seen infinitely often on a run are those of ``aut``'s run on the rounds' letters:
    the same acceptance, whatever ``aut``'s condition."""
    # the synthesis side pads its parity automaton the same way
    # (mission/games/spot_game.round_automaton, colour 0 on the skipped edges); the
    # core keeps its own, unmarked, padding: it imports nothing of the side it checks
    out = spot.make_twa_graph(aut.get_dict())
    out.copy_ap_of(aut)
    out.set_acceptance(aut.num_sets(), aut.get_acceptance())
    n = aut.num_states()
    skip = [out.new_state() for _ in range(n)]
    read = [out.new_state() for _ in range(n)]
    start = out.new_state()
    out.set_init_state(start)
    out.new_edge(start, skip[aut.get_init_state_number()], buddy.bddtrue)
    for q in range(n):
        out.new_edge(skip[q], read[q], buddy.bddtrue)
        for e in aut.out(q):
            out.new_edge(read[q], skip[e.dst], e.cond, e.acc)
    return out


__all__ = ["check_outcome", "CheckResult", "Evidence", "holds", "replay", "reachable"]
