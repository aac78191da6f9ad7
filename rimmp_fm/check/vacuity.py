"""Vacuity: a mission that the system wins for no reason of its own.

One rule, in the core, used by ``parse``, ``synth``, the pipeline (through
the CLI's spec warnings and :func:`mission.arena.build_arena`) and the audit:

- **an init with no state** (error): "the system wins from every initial
  state" holds of an empty set, so any strategy, the empty one included,
  would be certified;
- **an assume that no run of the environment satisfies** (error): the
  objective ``assume -> guarantee`` then holds on every run, whatever the
  system does.  Decided by Spot's emptiness check of the assumption over the
  runs that start in an initial state and alternate an environment move with
  *any* system move (the system's moves over-approximated by every state, so
  an empty answer is a proof for the real game too); under the round reading
  (``reads rounds``) such a run reads only the states its system moves enter;
- **an environment with no move from any initial state** (warning): the game
  is well defined (a player with no move loses, DESIGN.md "Mission game"), so
  "realizable" is the right answer, but it says nothing about the guarantee;
  the warning names it and says how to let the environment stand still.

The first two are :class:`~rimmp_fm.SpecError` at the clause (``FILE:LINE:COL``,
exit 2): a vacuous mission is refused, never reported realizable.  Stdlib and
Spot only; the state space is enumerated with :class:`.moves.Moves`, up to
``max_work`` move evaluations, counted before any is made.  Beyond that nothing is
claimed either way: the question is left undecided rather than answered by a sample,
and :func:`findings` says so with a note (kind ``unchecked``, "not checked (over the
limit)"), never with the empty list that means "no vacuity found".
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..errors import SourcePos, SpecError, spec_error_at
from ..lang.limits import product as _product
from ..lang.model import Mission
from ..logic import ast as A
from .moves import Key, Moves, State, _key, compile_holds
from .spot_text import spot_text

ERROR, WARNING, NOTE = "error", "warning", "note"


@dataclass(frozen=True)
class Finding:
    """One vacuity of a mission: ``kind`` is ``init``, ``assume`` or ``environment``; or
    (``unchecked``, a note) the state space was beyond the limit, so it was not checked."""

    kind: str
    severity: str
    message: str
    pos: SourcePos | None


INIT = ("no mission state satisfies init: the game has no initial state (a vacuous "
        "mission is refused, not reported realizable)")
ASSUME = ("no run of the environment satisfies the assume (Spot finds it empty over the "
          "environment's moves from the initial states, with any system move): the "
          "objective assume -> guarantee would hold on every run, so the mission is vacuous")
STUCK = ("the environment has no move from any initial state: it is stuck from the start, "
         "so the system wins whatever the guarantee says (add 'idle: true -> true' to let it "
         "stand still)")


def unchecked(mission: Mission, what: str, max_work: int) -> Finding:
    """The note that the vacuity of ``mission`` was not checked: ``what`` was beyond the
    limit of ``max_work`` move evaluations (nothing is claimed either way)."""
    return Finding("unchecked", NOTE, f"vacuity not checked (over the limit): {what} needs "
                   f"more than {max_work:,} move evaluations, so whether init and the assume "
                   "can hold was not decided", mission.pos)


def findings(mission: Mission | None, max_work: int = 200_000) -> list[Finding]:
    """Every vacuity of ``mission`` (errors first), or [] when there is none.  A state
    space beyond ``max_work`` is one ``unchecked`` note (nothing is claimed), never []."""
    if mission is None:
        return []
    try:
        mv = Moves(mission.variables)
    except ValueError:       # a variable of infinite type: the state space reports it
        return []
    if _product([len(d) for d in mv.domains.values()], max_work) > max_work:
        return [unchecked(mission, "the mission's state space", max_work)]
    # the moves enumerated per state (the product of the domains each command primes),
    # bounded before any is enumerated: a hostile effect may prime every variable
    per_state = sum(_product([len(mv.domains[n]) for n in mv.primed(c)], max_work)
                    for c in mission.environment)
    init_f = mission.init.formula if mission.init is not None else A.TRUE
    init_fn = compile_holds(init_f)
    states = mv.all
    init = [s for s in states if init_fn(s) is True]
    if not init:
        return [Finding("init", ERROR, INIT,
                        mission.init.pos if mission.init is not None else mission.pos)]
    env = tuple(mission.environment)
    if len(init) * max(per_state, 1) > max_work:
        return [unchecked(mission, "the environment's moves from the initial states",
                          max_work)]
    work = 0
    succ: dict[Key, set[Key]] = {}
    for s in init:
        succ[_key(s)] = mv.successors(env, s)
        work += len(succ[_key(s)])
    if not any(succ.values()):
        return [Finding("environment", WARNING, STUCK, mission.pos)]
    if mission.assume is None:
        return []
    if len(states) * max(per_state, 1) > max_work:
        return [unchecked(mission, "the assume over every state's environment moves",
                          max_work)]
    for s in states:
        if _key(s) not in succ:
            succ[_key(s)] = mv.successors(env, s)
            work += len(succ[_key(s)]) + 1
            if work > max_work:
                return [unchecked(mission, "the assume over every state's environment moves",
                                  max_work)]
    rounds = getattr(mission, "reads", "states") == "rounds"
    if _runs_exist(mission.assume.formula, states, init, succ, rounds) is False \
            and _runs_exist(A.TRUE, states, init, succ, rounds) is True:
        return [Finding("assume", ERROR, ASSUME, mission.assume.pos)]
    return []


def _runs_exist(formula: Any, states: list[State], init: list[State],
                succ: dict[Key, set[Key]], rounds: bool = False) -> bool | None:
    """Does some infinite run (an initial state, then environment move, any state,
    environment move, ...) satisfy ``formula``?  Spot's emptiness check of the product
    of the run automaton (edges labelled with the state they enter) with ``formula``;
    None when an atom has no value in some state (a primed or unknown name: the game
    refuses the formula with its own message)."""
    import spot  # untyped: pyproject.toml [tool.mypy] ignores missing imports of spot.*
    import buddy  # type: ignore[import-not-found]  # noqa: I001 (Spot's BDD library, after spot)
    try:
        text, atoms = spot_text(formula)
    except ValueError:
        return None
    if any(isinstance(n, (A.Var, A.Prop)) and n.primes for a in atoms.values()
           for n in A.walk(a)):
        return None
    want = spot.translate(text, "any", "low")
    aut = spot.make_twa_graph(want.get_dict())
    props = {t: aut.register_ap(t) for t in sorted(atoms)}
    fns = {t: compile_holds(atoms[t]) for t in props}
    letters: dict[Key, Any] = {}

    def letter(k: Key) -> Any:
        if k not in letters:
            s = dict(k)
            m = buddy.bddtrue
            for t, v in props.items():
                value = fns[t](s)
                if value is None:
                    raise _Unknown
                m &= buddy.bdd_ithvar(v) if value else buddy.bdd_nithvar(v)
            letters[k] = m
        return letters[k]
    try:
        if rounds:
            return _nonempty_rounds(aut, want, letter, states, init, succ)
        return _nonempty(aut, want, letter, states, init, succ)
    except _Unknown:
        return None


class _Unknown(Exception):
    """An atom without a value in some state."""


def _nonempty(aut: Any, want: Any, letter: Any, states: list[State], init: list[State],
              succ: dict[Key, set[Key]]) -> bool:
    import spot
    import buddy  # noqa: I001 (Spot's BDD library, after spot; untyped, see above)
    env_node = {_key(s): aut.new_state() for s in states}
    any_sys = aut.new_state()          # every system-turn node: it may move anywhere
    start = aut.new_state()
    aut.set_init_state(start)
    aut.set_acceptance(0, spot.acc_code("t"))
    for s in init:
        aut.new_edge(start, env_node[_key(s)], letter(_key(s)))
    for k, nxt in succ.items():
        labels = buddy.bddfalse
        for k2 in nxt:
            labels |= letter(k2)
        if labels != buddy.bddfalse:
            aut.new_edge(env_node[k], any_sys, labels)
    for s in states:
        aut.new_edge(any_sys, env_node[_key(s)], letter(_key(s)))
    return bool(aut.intersects(want))


def _nonempty_rounds(aut: Any, want: Any, letter: Any, states: list[State],
                     init: list[State], succ: dict[Key, set[Key]]) -> bool:
    """:func:`_nonempty` under the round reading: a run reads one letter per round,
    the state the (any) system move enters; the environment must have a move from
    the initial state and from every state a round enters (else the run ends)."""
    import spot
    import buddy  # noqa: I001 (Spot's BDD library, after spot; untyped, see above)
    live = buddy.bddfalse              # the letters of the states the environment leaves
    for s in states:
        if succ[_key(s)]:
            live |= letter(_key(s))
    loop = aut.new_state()             # between rounds, at a state the environment leaves
    start = aut.new_state()
    aut.set_init_state(start)
    aut.set_acceptance(0, spot.acc_code("t"))
    if any(succ[_key(s)] for s in init) and live != buddy.bddfalse:
        aut.new_edge(start, loop, live)
        aut.new_edge(loop, loop, live)
    return bool(aut.intersects(want))


def refuse(mission: Mission | None, max_work: int = 200_000) -> list[Finding]:
    """Raise the first error of :func:`findings` as a :class:`SpecError` at its clause;
    return the warnings and notes."""
    found = findings(mission, max_work)
    for f in found:
        if f.severity == ERROR:
            raise spec_error_at(f.pos, f.message)
    return found


__all__ = ["Finding", "findings", "refuse", "unchecked", "ERROR", "WARNING", "NOTE",
           "SpecError"]
