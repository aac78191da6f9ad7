"""The certifying producer: CDCL(T) on the trusted core's own query, writing an
unsat certificate (:mod:`rimmp_fm.check.unsat`) as it goes.

It solves the *core's* clauses (:func:`rimmp_fm.check.unsat_encode.encode`),
not production's formula, so what it proves is about the spec.  A CDCL solver
(two watched literals, first-UIP learning, VSIDS-like activities, restarts)
whose every learned clause is a step with LRAT-style hints — the reasons of
the literals it resolved away, in trail order, then the conflict — and an
exact simplex (:mod:`.simplex`), checked at every propagation fixpoint, whose
conflicts are theory lemmas with Farkas multipliers; a bound on a variable
implies its weaker atoms at once (theory propagation, each implication a
two-literal lemma).  :class:`Certifier` is one claim's session (K = 0, 1, …),
reusing the theory lemmas of each K at the next.  Only the clauses the
empty clause depends on are written.  Nothing here is trusted: the core
re-checks the certificate.
"""
from __future__ import annotations

import heapq
import time
from itertools import takewhile
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..check.unsat import FORMAT, VERSION
from ..check.unsat_encode import Query
from .simplex import Delta, Simplex


@dataclass
class Proved:
    """The producer's answer: "unsat" with its certificate, "sat", or "unknown" (budget)."""

    status: str
    certificate: dict[str, Any] | None = None
    seconds: float = 0.0
    conflicts: int = 0
    lemmas: int = 0
    searched: int = 0            # clauses searched: the query's, or fewer (an unsat core's)
    fell_back: bool = False      # fewer clauses were not refuted: the whole query was searched


def _q(x: Fraction) -> str | int:
    return x.numerator if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


class _Solver:
    def __init__(self, q: Query, deadline: float | None, max_conflicts: int,
                 ranks: "Ranks | None" = None):
        self.q, self.deadline, self.max_conflicts = q, deadline, max_conflicts
        n = q.nvars
        # the value of every *literal*, indexed by the literal itself: 1..n positive,
        # and -v wraps to 2n+1-v (no clash), so no abs() and sign flip per look-up
        self.val: list[int] = [0] * (2 * n + 1)   # 1 true, -1 false, 0 open
        self.level = [0] * (n + 1)
        self.reason = [0] * (n + 1)
        self.pos = [0] * (n + 1)
        self.trail: list[int] = []
        self.lim: list[int] = []                # trail length at each decision
        self.marks: list[int] = []              # simplex trail mark at each decision
        self.clauses: dict[int, list[int]] = {}
        self.kind: dict[int, str] = {}          # input / lemma / step
        self.hints: dict[int, list[int]] = {}
        # a lemma's multiplier per literal: watching reorders a clause in place, and the
        # certificate pairs literals with multipliers by position
        self.mult: dict[int, dict[int, Fraction]] = {}
        self.watch: dict[int, list[int]] = {}
        self.next_id = len(q.clauses) + 1
        self.act = [0.0] * (n + 1)
        self.inc = 1.0
        self.phase = [False] * (n + 1)
        # decisions only on the variables of some clause (a query searched on its unsat
        # core has the numbering of the whole query, and most variables in none)
        occurs = bytearray(n + 1)
        for cl in q.clauses:
            for x in cl:
                occurs[x if x > 0 else -x] = 1
        self.heap = [(0.0, v) for v in range(1, n + 1) if occurs[v]]
        self.simplex = Simplex()
        # per atom variable: its slack and the δ-bounds of the literal's two
        # polarities (made once: Fractions are dear to build on every assignment)
        self.bounds: list[tuple[int, Delta, Delta] | None] = [None] * (n + 1)
        for v, atom in q.atoms.items():
            c = atom.const
            self.bounds[v] = (self.simplex.slack(atom.coefs),
                              (c, Fraction(-1 if atom.strict else 0)),
                              (c, Fraction(0 if atom.strict else 1)))
        # the atoms x <= c / x < c of each variable x: a bound on x implies the weaker
        # ones (theory propagation; each implication a two-literal Farkas lemma)
        self.peers: dict[int, list[int]] = {}
        self.rank: dict[int, tuple[int, int]] = {}    # atom -> ranks of its two bounds on x
        for v, atom in q.atoms.items():
            if len(atom.coefs) == 1:
                self.peers.setdefault(self.bounds[v][0], []).append(v)  # type: ignore[index]
        for x, mine in self.peers.items():
            # every bound on x is one of its atoms' bounds: rank them once, so that
            # an implication is an int comparison (Fractions compare slowly); the
            # ranks depend only on the bounds' texts ("<= 7/2"), so px@3 and px@4
            # (and the next K's query) share them through ``ranks``
            texts = [q.names[w].rsplit(" ", 2) for w in mine]
            key = tuple(sorted(t[1] + " " + t[2] for t in texts))
            got = ranks.get(key) if ranks is not None else None
            if got is None:
                got = self._ranks(mine)
                if ranks is not None:
                    ranks[key] = got
            for w, t in zip(mine, texts):
                self.rank[w] = got[t[1] + " " + t[2]]
            mine.sort(key=lambda w: self.rank[w][0])
        self.implied: dict[tuple[int, int], int] = {}    # (cause, implied literal) -> lemma
        self.implied_ids: set[int] = set()
        self.synced = 0
        self.conflicts = 0
        self.units: list[int] = []
        self.empty: int | None = None
        for i, cl in enumerate(q.clauses, start=1):
            self.clauses[i] = list(cl)
            self.kind[i] = "input"
            if not cl:
                self.empty = self.empty or i
            elif len(cl) == 1:
                self.units.append(i)
            else:
                self._watch(i)

    def _ranks(self, mine: list[int]) -> dict[str, tuple[int, int]]:
        """The ranks of the two bounds (x ⋈ c, its negation) of each atom of ``mine`` among
        all of theirs, by the atom's bound text (sorted and compared with the
        neighbour: hashing a Fraction is dear)."""
        rows = sorted((self.bounds[w][1 + j], w, j)  # type: ignore[index]
                      for w in mine for j in (0, 1))
        got: dict[int, list[int]] = {w: [0, 0] for w in mine}
        r, last = -1, None
        for b, w, j in rows:
            if last is None or b != last:
                r, last = r + 1, b
            got[w][j] = r
        out = {}
        for w in mine:
            t = self.q.names[w].rsplit(" ", 2)
            out[t[1] + " " + t[2]] = (got[w][0], got[w][1])
        return out

    # ------------------------------------------------------------ clauses
    def _watch(self, cid: int) -> None:
        cl = self.clauses[cid]
        self.watch.setdefault(cl[0], []).append(cid)
        self.watch.setdefault(cl[1], []).append(cid)

    def _value(self, lit: int) -> int:
        return self.val[lit]

    def _assign(self, lit: int, reason: int) -> None:
        v = abs(lit)
        self.val[lit] = 1
        self.val[-lit] = -1
        self.level[v] = len(self.lim)
        self.reason[v] = reason
        self.pos[v] = len(self.trail)
        self.trail.append(lit)

    def _propagate(self, head: int) -> tuple[int, int | None]:
        """Unit propagation from trail index ``head``: (new head, conflict clause or None)."""
        trail, val, clauses, watch = self.trail, self.val, self.clauses, self.watch
        while head < len(trail):
            false = -trail[head]
            head += 1
            ws = watch.get(false)
            if not ws:
                continue
            keep: list[int] = []
            i, n = 0, len(ws)
            while i < n:
                cid = ws[i]
                i += 1
                cl = clauses[cid]
                if cl[0] == false:
                    cl[0], cl[1] = cl[1], cl[0]
                first = cl[0]
                if val[first] == 1:
                    keep.append(cid)
                    continue
                for j in range(2, len(cl)):
                    if val[cl[j]] != -1:
                        cl[1], cl[j] = cl[j], cl[1]
                        watch.setdefault(cl[1], []).append(cid)
                        break
                else:
                    keep.append(cid)
                    if val[first] == -1:
                        keep.extend(ws[i:])
                        watch[false] = keep
                        return head, cid
                    self._assign(first, cid)
            watch[false] = keep
        return head, None

    # ------------------------------------------------------------ theory
    def _theory(self) -> int | None:
        """The trail's new atom literals as simplex bounds, then a simplex check: a
        conflicting lemma's id, or None (literals the bounds imply are assigned)."""
        sx, trail, bounds, peers = self.simplex, self.trail, self.bounds, self.peers
        while self.synced < len(trail):
            lit = trail[self.synced]
            self.synced += 1
            v = lit if lit > 0 else -lit
            b = bounds[v]
            if b is None:
                continue
            # e <= c / e < c (positive literal); e > c / e >= c (negative)
            got = sx.bound(b[0], True, b[1], lit) if lit > 0 else sx.bound(b[0], False, b[2], lit)
            if got is not None:
                return self._lemma(got)
            mine = peers.get(b[0])
            if mine and self.reason[v] not in self.implied_ids:
                confl = self._imply(lit, mine)
                if confl is not None:
                    return confl
        expl = sx.check() if sx.dirty else None
        return None if expl is None else self._lemma(expl)

    def _imply(self, lit: int, mine: list[int]) -> int | None:
        """Assign every literal of the atoms ``mine`` on x (sorted by bound) that the
        bound ``lit`` implies: x <= U implies x <= c_w for every c_w >= U, x >= L
        implies ¬(x <= c_w) for every c_w < L; a conflicting implication's lemma if
        one is false already."""
        val, rank = self.val, self.rank
        if lit > 0:
            r = rank[lit][0]
            got = [w for w in takewhile(lambda w: rank[w][0] >= r, reversed(mine))]
        else:
            r = rank[-lit][1]
            got = [-w for w in takewhile(lambda w: rank[w][1] <= r, mine)]
        for m in got:
            if m == lit or val[m] == 1:
                continue
            key = (lit, m)
            cid = self.implied.get(key)
            if cid is None:
                cid = self.implied[key] = self._new([m, -lit], "lemma")
                self.mult[cid] = {m: Fraction(1), -lit: Fraction(1)}
                self.implied_ids.add(cid)
            if val[m] == -1:
                return cid
            self._assign(m, cid)
        return None

    def _lemma(self, expl: list[tuple[int, Fraction]]) -> int:
        merged: dict[int, Fraction] = {}
        for lit, m in expl:
            merged[lit] = merged.get(lit, Fraction(0)) + m
        lits = [-lit for lit in merged]
        cid = self._new(lits, "lemma")
        self.mult[cid] = {-lit: m for lit, m in merged.items()}
        return cid

    def _new(self, lits: list[int], kind: str) -> int:
        cid = self.next_id
        self.next_id += 1
        self.clauses[cid] = lits
        self.kind[cid] = kind
        return cid

    # ------------------------------------------------------------ search
    def _backtrack(self, level: int) -> None:
        if len(self.lim) <= level:
            return
        cut = self.lim[level]
        for lit in self.trail[cut:]:
            v = abs(lit)
            self.phase[v] = lit > 0
            self.val[lit] = self.val[-lit] = 0
            heapq.heappush(self.heap, (-self.act[v], v))
        del self.trail[cut:]
        self.simplex.undo(self.marks[level])
        del self.lim[level:]
        del self.marks[level:]
        self.synced = min(self.synced, len(self.trail))

    def _bump(self, v: int) -> None:
        self.act[v] += self.inc
        if self.act[v] > 1e100:
            self.act = [a * 1e-100 for a in self.act]
            self.inc *= 1e-100
        heapq.heappush(self.heap, (-self.act[v], v))

    def _closure0(self, vars0: set[int]) -> set[int]:
        todo = list(vars0)
        while todo:
            v = todo.pop()
            for lit in self.clauses[self.reason[v]]:
                u = abs(lit)
                if u != v and u not in vars0:
                    vars0.add(u)
                    todo.append(u)
        return vars0

    def _analyze(self, confl: int) -> tuple[list[int], list[int]]:
        """First-UIP clause of the conflict (UIP first) and its hints."""
        dl = len(self.lim)
        seen: set[int] = set()
        zero: set[int] = set()
        learnt: list[int] = []
        resolved: list[int] = []
        counter = 0

        def take(cl: list[int]) -> None:
            nonlocal counter
            for lit in cl:
                v = abs(lit)
                if v in seen:
                    continue
                seen.add(v)
                self._bump(v)
                if self.level[v] == 0:
                    zero.add(v)
                elif self.level[v] == dl:
                    counter += 1
                else:
                    learnt.append(lit)

        take(self.clauses[confl])
        i = len(self.trail) - 1
        while True:
            while abs(self.trail[i]) not in seen or self.level[abs(self.trail[i])] != dl:
                i -= 1
            lit = self.trail[i]
            i -= 1
            counter -= 1
            if counter == 0:
                uip = -lit
                break
            resolved.append(abs(lit))
            take(self.clauses[self.reason[abs(lit)]])
        self._closure0(zero)
        used = sorted(resolved + list(zero), key=lambda v: self.pos[v])
        return [uip] + learnt, [self.reason[v] for v in used] + [confl]

    def _final(self, confl: int) -> int:
        """The empty clause from a conflict at level 0."""
        zero = self._closure0({abs(x) for x in self.clauses[confl]})
        used = sorted(zero, key=lambda v: self.pos[v])
        cid = self._new([], "step")
        self.hints[cid] = [self.reason[v] for v in used] + [confl]
        return cid

    def _decide(self) -> int | None:
        while self.heap:
            _, v = heapq.heappop(self.heap)
            if self.val[v] == 0:
                return v if self.phase[v] else -v
        return None

    def seed(self, lemmas: "list[Lemma]") -> "list[Lemma]":
        """Add theory lemmas found on another query (valid in every model: each is
        re-checked by Farkas in the certificate) whose atoms this query has; the
        others are returned (a later query may have their atoms)."""
        # by the atom's text, its variable's name (a string hashes fast, an Atom not)
        var = {self.q.names[v]: v for v in self.q.atoms}
        left: list[Lemma] = []
        for lemma in lemmas:
            atoms, mult = lemma
            lits = []
            for atom, positive in atoms:
                v = var.get(atom)
                if v is None:
                    left.append(lemma)
                    break
                lits.append(v if positive else -v)
            else:
                cid = self._new(lits, "lemma")
                self.mult[cid] = dict(zip(lits, mult))
                if len(lits) == 1:
                    self.units.append(cid)
                elif lits:
                    self._watch(cid)
        return left

    def lemmas(self) -> "list[Lemma]":
        """Every theory lemma of this run, by atoms (to seed the next query's run)."""
        return [([(self.q.names[abs(x)], x > 0) for x in self.clauses[c]],
                 self._multipliers(c))
                for c, k in self.kind.items() if k == "lemma" and c not in self.implied_ids]

    def run(self) -> tuple[str, int | None]:
        if self.empty is not None:
            cid = self._new([], "step")
            self.hints[cid] = [self.empty]
            return "unsat", cid
        for cid in self.units:
            lit = self.clauses[cid][0]
            if self._value(lit) == -1:
                return "unsat", self._final(cid)
            if self._value(lit) == 0:
                self._assign(lit, cid)
        head = 0
        restart, budget, decisions = 0, 64, 0
        while True:
            head, confl = self._propagate(head)
            if confl is None:
                grown = len(self.trail)
                confl = self._theory()
                if confl is None and len(self.trail) > grown:
                    continue          # the theory implied literals: propagate them first
            if confl is not None:
                self.conflicts += 1
                top = max((self.level[abs(x)] for x in self.clauses[confl]), default=0)
                if top == 0:
                    return "unsat", self._final(confl)
                self._backtrack(top)
                learnt, hints = self._analyze(confl)
                back = max((self.level[abs(x)] for x in learnt[1:]), default=0)
                self._backtrack(back)
                if learnt[1:]:
                    j = max(range(1, len(learnt)), key=lambda j: self.level[abs(learnt[j])])
                    learnt[1], learnt[j] = learnt[j], learnt[1]
                cid = self._new(learnt, "step")
                self.hints[cid] = hints
                if len(learnt) > 1:
                    self._watch(cid)
                self._assign(learnt[0], cid)
                head = min(head, len(self.trail) - 1)
                self.inc *= 1.05
                restart += 1
                if self.conflicts >= self.max_conflicts or (
                        self.deadline is not None and time.monotonic() > self.deadline):
                    return "unknown", None
                continue
            if restart >= budget:
                restart, budget = 0, int(budget * 1.5)
                self._backtrack(0)
                head = len(self.trail)
            lit = self._decide()
            if lit is None:
                return "sat", None
            decisions += 1
            # the budget also between conflicts: a long stretch of decisions and theory
            # checks without a conflict must not outrun it (checked every 64: cheap)
            if not decisions & 63 and self.deadline is not None and \
                    time.monotonic() > self.deadline:
                return "unknown", None
            self.lim.append(len(self.trail))
            self.marks.append(self.simplex.mark())
            self._assign(lit, 0)

    def _multipliers(self, cid: int) -> list[Fraction]:
        """Lemma ``cid``'s multipliers in its clause's current literal order."""
        return [self.mult[cid][x] for x in self.clauses[cid]]

    def certificate(self, final: int) -> dict[str, Any]:
        need, todo = {final}, [final]
        while todo:
            for h in self.hints.get(todo.pop(), ()):
                if h not in need:
                    need.add(h)
                    todo.append(h)
        order = sorted(need)
        atoms = sorted({abs(x) for c in order if self.kind[c] == "lemma" for x in self.clauses[c]})
        return {
            "format": FORMAT, "version": VERSION, "query": self.q.digest,
            "atoms": [[v, [[n, _q(c)] for n, c in self.q.atoms[v].coefs],
                       "<" if self.q.atoms[v].strict else "<=", _q(self.q.atoms[v].const)]
                      for v in atoms],
            "inputs": [[c, sorted(self.clauses[c])] for c in order if self.kind[c] == "input"],
            "lemmas": [[c, self.clauses[c], [_q(m) for m in self._multipliers(c)]]
                       for c in order if self.kind[c] == "lemma"],
            "steps": [[c, self.clauses[c], self.hints[c]] for c in order
                      if self.kind[c] == "step"],
        }


Lemma = tuple[list[tuple[str, bool]], list[Fraction]]   # (atom text, positive), multipliers
Ranks = dict[tuple[str, ...], dict[str, tuple[int, int]]]  # bound texts of x -> their ranks

RELAXED = ("obstacle ",)   # the groups the first attempt leaves out


def prove_unsat(q: Query, timeout: float | None = None,
                max_conflicts: int = 1_000_000,
                pool: list[Lemma] | None = None, ranks: Ranks | None = None) -> Proved:
    """Solve the core's query ``q`` on all its clauses; with "unsat", the certificate
    that refutes it.  ``pool``: theory lemmas to start from (by atoms), replaced by
    every lemma of this run (:class:`Certifier`, which also searches fewer clauses
    first)."""
    t0 = time.monotonic()
    deadline = None if timeout is None else t0 + timeout
    return _run(q, deadline, max_conflicts, t0, pool, ranks)


def _run(q: Query, deadline: float | None, max_conflicts: int, t0: float,
         pool: list[Lemma] | None, ranks: Ranks | None = None) -> Proved:
    s = _Solver(q, deadline, max_conflicts, ranks=ranks)
    left = s.seed(pool) if pool else []
    status, final = s.run()
    if pool is not None:
        # (a query searched on its unsat core lacks atoms that the next core may have)
        pool[:] = s.lemmas() + left
    cert = s.certificate(final) if status == "unsat" and final is not None else None
    lemmas = len(cert["lemmas"]) if cert else 0
    return Proved(status, cert, time.monotonic() - t0, s.conflicts, lemmas,
                  searched=len(q.clauses))


class Certifier:
    """The certifying producer of the backend registry (capability ``proves_unsat``,
    :data:`rimmp_fm.solvers.registry.PROVERS`): :meth:`prove` one query after
    another of one claim (K = 0, 1, …), each seeded with the theory lemmas of the
    ones before.  A lemma is valid in every model, whatever the query (the core
    re-checks its Farkas multipliers), so it may be reused wherever its atoms
    occur: the walls' conflicts found at K need not be found again at K + 1.

    Each query is searched on fewer of its clauses first: a refutation of some of
    a query's clauses refutes the query, so the certificate is one of the query
    as it is.  With ``relax``, without the obstacles' clauses (as
    ITMP's free-space pre-pass: "too far for K steps" needs no wall), until that
    relaxation is satisfiable once; it is not tried again after that.  With
    ``shrink`` (the default), then on z3's unsat core of the query
    (:class:`.unsatcore.Z3Cores`, one z3 session for the claim).  When neither is
    refuted (z3 is not trusted), or z3 gives no core, the whole query is searched."""

    def __init__(self, relax: bool = False, max_conflicts: int = 1_000_000,
                 shrink: bool = True):
        self.relax, self.max_conflicts = relax, max_conflicts
        self.pool: list[Lemma] = []
        self.ranks: Ranks = {}
        self.cores = None
        if shrink:
            try:
                from .unsatcore import Z3Cores
                self.cores = Z3Cores()
            except ImportError:      # (z3 is a dependency; without it: the whole query)
                self.cores = None

    def prove(self, q: Query, timeout: float | None = None) -> Proved:
        """:func:`prove_unsat` of ``q`` (on fewer of its clauses first, see the class)
        with the lemmas of the queries before."""
        t0 = time.monotonic()
        deadline = None if timeout is None else t0 + timeout
        tried = False
        if self.relax:
            free = [i for i, g in enumerate(q.groups) if not g.startswith(RELAXED)]
            if len(free) < len(q.clauses):
                got = self._on(q, free, deadline, t0)
                if got.status == "unsat":
                    return got
                tried = True
                if got.status == "sat":
                    self.relax = False
        # z3 gets half of what is left at most: should it not answer, the whole query
        # still has the other half
        keep = self.core(q, None if deadline is None else
                         max(0.0, (deadline - time.monotonic()) / 2))
        if keep is not None:
            got = self._on(q, keep, deadline, t0)
            if got.status == "unsat":
                return got
            tried = True
        got = _run(q, deadline, self.max_conflicts, t0, self.pool, self.ranks)
        got.fell_back = tried
        return got

    def _on(self, q: Query, keep: list[int], deadline: float | None, t0: float) -> Proved:
        from .unsatcore import subquery
        return _run(subquery(q, keep), deadline, self.max_conflicts, t0, self.pool, self.ranks)

    def core(self, q: Query, timeout: float | None) -> list[int] | None:
        """The positions of z3's unsat core of ``q``, or None (no shrinking, or none found
        within ``timeout`` seconds)."""
        if self.cores is None:
            return None
        return self.cores.core(q, timeout)


__all__ = ["Certifier", "Proved", "prove_unsat"]
