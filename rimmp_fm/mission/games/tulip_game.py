"""The TuLiP backend: the arena and a GR(1) mission as a TuLiP ``GRSpec`` (omega).

Encoding (the paper's symbolic turn-based arena, seed Sec. V, with the turn
variable σ): system variables ``m`` (the index of the current mission state),
``t`` (true iff it is the system's turn) and the monitors of :mod:`.gr1`; one
environment variable ``c`` (the environment's choice).  One GR(1) step is one
move of the player whose turn it is:

- environment turn (``!t``): the environment picks ``c'`` among the
  successors of ``m``; the (Mealy) system must copy it, ``m' = c'``;
- system turn (``t``): ``c' = 0`` and the system picks ``m'`` among its moves;
- ``t' <-> !t`` and every monitor is updated from ``m'``.

So the sequence of ``m`` values is the sequence of visited states.  A player
without a move loses (DESIGN.md): its only move is then to a sink code of
``m`` — ``n`` where the system has won (every system goal holds there and no
environment goal does), ``n + 1`` where the environment has won (the
reverse) — which both players then keep.  (Leaving a player without any move
would rely on GR(1)'s strict ``plus_one`` semantics, which agrees, but
omega's strategy enumeration cannot pass such a node.)  ``qinit = '\\A
\\A'``: every initial state (``env_init``) must be winning.  Monitor initial
values are fixed by ``env_init`` from ``m``.

Capabilities: GR(1) only, system strategies (from TuLiP's Mealy machine, its
node being the memory), no counter-strategies.
"""
from __future__ import annotations

import contextlib
import io

from ...errors import SolverNotAvailable
from ...logic import ast as A
from ..arena import ENV, SYS, Arena
from ..strategy import unfold
from .base import GameSolution, GameUnknown, refuse_reading
from .gr1 import gr1_objective


@contextlib.contextmanager
def _quiet():
    """TuLiP/omega print diagnostics to stdout/stderr; keep our streams clean."""
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        yield


def _tulip():
    try:
        with _quiet():
            from tulip import spec as tspec
            from tulip import synth
            import omega  # noqa: F401  (the solver TuLiP calls)
    except ImportError:
        raise SolverNotAvailable("the tulip game backend needs TuLiP and omega: "
                                 "pip install tulip omega dd") from None
    return tspec, synth


MP, CP = "m'", "c'"   # the primed (next-step) state and choice variables


def _balanced(op: str, parts: list[str]) -> str:
    """``parts`` joined by ``op`` as a balanced tree: omega's parser recurses once per
    operator of a flat chain (a RecursionError from about 300 states), log2(n) here."""
    if not parts:
        raise ValueError("nothing to join")
    while len(parts) > 1:
        parts = [f"({parts[i]} {op} {parts[i + 1]})" if i + 1 < len(parts) else parts[i]
                 for i in range(0, len(parts), 2)]
    return parts[0]


def _runs(idx) -> list[tuple[int, int]]:
    """Maximal runs lo..hi of consecutive integers in ``idx``."""
    out: list[tuple[int, int]] = []
    for i in sorted(idx):
        if out and out[-1][1] == i - 1:
            out[-1] = (out[-1][0], i)
        else:
            out.append((i, i))
    return out


class _Encoder:
    """State predicates as TuLiP formulas over ``m`` / ``m'``."""

    def __init__(self, arena: Arena):
        self.arena = arena
        self.n = len(arena.states)

    def states(self, f) -> frozenset[int]:
        pred = self.arena.space.compile(f)
        return frozenset(i for i, s in enumerate(self.arena.states) if pred(s, None))

    def conj_states(self, fs) -> frozenset[int]:
        out = frozenset(range(self.n))
        for f in fs:
            out &= self.states(f)
        return out

    def of(self, idx, var: str = "m") -> str:
        if not idx:
            return "FALSE"
        if len(idx) == self.n:  # all states, but not the unused codes of m's bits
            return f"({var} <= {self.n - 1})"
        parts = [f"({var} = {lo})" if lo == hi else
                 f"(({var} >= {lo}) & ({var} <= {hi}))" for lo, hi in _runs(idx)]
        return "(" + _balanced("|", parts) + ")"


class TulipGame:
    name = "tulip"
    # rounds: False -- one GR(1) step is one move, its monitors read every visited state
    capabilities = {"ltl": False, "gr1_only": True, "strategy": True, "counter_strategy": False,
                    "rounds": False}

    def __init__(self):
        self.tspec, self.synth = _tulip()

    def spec(self, arena: Arena, formula: A.Formula):
        """The GRSpec of the game (RimmpError if the mission is not GR(1) or reads rounds)."""
        refuse_reading(self, arena.rounds)
        obj = gr1_objective(formula)
        enc = _Encoder(arena)
        n = enc.n
        sw, ew = n, n + 1   # sinks: the system / the environment has won
        sys_vars = {"m": (0, ew), "t": "boolean"}
        init = [enc.of(set(arena.initial)), "!t", "c = 0"]
        safety = ["t' <-> !t", "!t -> (m' = c')"]

        def relation(table, var: str, dead: int) -> str:
            """The moves of one player; from a dead end its only move is to sink ``dead``."""
            out = []
            for i, ms in sorted(table.items()):
                nxt = enc.of({j for j, _ in ms}, var) if ms else f"({var} = {dead})"
                out.append(f"((m = {i}) & {nxt})")
            out.extend(f"((m = {k}) & ({var} = {k}))" for k in (sw, ew))
            return _balanced("|", out)
        safety.append(f"t -> ({relation(arena.sys, MP, ew)})")
        env_safety = [f"!t -> ({relation(arena.env, CP, sw)})", "t -> (c' = 0)"]

        def monitor(name: str, at0: frozenset, update: str) -> None:
            sys_vars[name] = "boolean"
            init.append(f"({name} <-> {enc.of(at0)})")
            safety.append(f"({name}' <-> ({update}))")
        a, g = obj.assume, obj.guarantee
        ok = bad = None
        if a.init or a.safety:
            safe = enc.conj_states(a.safety)
            ok = "ok"
            monitor(ok, enc.conj_states(a.init) & safe, f"ok & {enc.of(safe, MP)}")
        if g.init or g.safety:
            safe = enc.conj_states(g.safety)
            bad = "bad"
            notsafe = frozenset(range(n)) - safe
            at0 = frozenset(range(n)) - (enc.conj_states(g.init) & safe)
            monitor(bad, at0, f"bad | {enc.of(notsafe, MP)}")

        def live_preds(side: str, parts) -> list[str]:
            out = []
            for k, lv in enumerate(parts):
                p = enc.states(lv.p)
                if lv.kind == "GF":
                    out.append(enc.of(p))
                elif lv.kind == "F":
                    v = f"seen_{side}{k}"
                    monitor(v, p, f"{v} | {enc.of(p, MP)}")
                    out.append(v)
                else:
                    q = enc.states(lv.q)
                    v = f"pend_{side}{k}"
                    monitor(v, p - q, f"({v} | {enc.of(p, MP)}) & "
                                      f"!{enc.of(q, MP)}")
                    out.append(f"!{v}")
            return out
        env_prog = [f"((m = {ew}) | ((m != {sw}) & {p}))" for p in live_preds("a", a.live)]
        goals = live_preds("g", g.live) or ["TRUE"]
        sys_prog = []
        for b in goals:
            good = b if bad is None else f"(!{bad} & {b})"
            good = good if ok is None else f"(!{ok} | {good})"
            sys_prog.append(f"((m = {sw}) | ((m != {ew}) & {good}))")
        spec = self.tspec.GRSpec(env_vars={"c": (0, ew)}, sys_vars=sys_vars,
                                 env_init=[" & ".join(init)], env_safety=env_safety,
                                 sys_safety=safety, env_prog=env_prog, sys_prog=sys_prog)
        spec.moore, spec.plus_one, spec.qinit = False, True, r"\A \A"
        return spec

    def solve(self, arena: Arena, formula: A.Formula) -> GameSolution:
        spec = self.spec(arena, formula)
        with _quiet():
            # one game solution: synthesize answers None when unrealizable (calling
            # is_realizable first converted the spec to BDDs and solved it twice)
            try:
                mealy = self.synth.synthesize(spec, solver="omega", rm_deadends=False)
                realizable = mealy is not None
            except AssertionError:  # omega refuses a system safety that is FALSE
                mealy, realizable = None, bool(self.synth.is_realizable(spec, solver="omega"))
        if realizable and mealy is None:
            raise GameUnknown("omega found the game realizable but gave no strategy")
        info = {"sys_vars": sorted(spec.sys_vars), "env_prog": len(spec.env_prog),
                "sys_prog": len(spec.sys_prog)}
        if not realizable:
            return GameSolution(False, info=info)
        return GameSolution(True, strategy=self._outcome(arena, mealy), info=info)

    @staticmethod
    def _outcome(arena: Arena, mealy):
        """The outcome graph of TuLiP's Mealy machine (its node = the memory)."""
        values: dict = {}
        out: dict = {}
        for u, v, label in mealy.transitions.find():
            values[v] = (SYS if label["t"] else ENV, int(label["m"]))
            out.setdefault(u, []).append(v)
        names = {(turn, i): dict(ms) for turn, table in ((ENV, arena.env), (SYS, arena.sys))
                 for i, ms in ((i, [(j, nm) for j, nm in ms]) for i, ms in table.items())}

        def key(v):
            turn, i = values[v]
            return (turn, i, v)

        def successors(k):
            turn, i, u = k   # edges into the sinks (codes >= len(states)) are dead ends
            succ = sorted((v for v in out.get(u, []) if values[v][1] < len(arena.states)),
                          key=lambda v: (values[v][1], str(v)))
            return [(key(v), names.get((turn, i), {}).get(values[v][1], "?")) for v in succ]
        init = sorted(out.get("Sinit", []), key=lambda v: values[v][1])
        return unfold(SYS, [key(v) for v in init], successors)
