"""An untrusted unsat core of the trusted core's query, from z3: which of its
clauses the certifying producer (:mod:`.unsatcert`) needs to search.

A refutation of a subset of a query's clauses refutes the query, and the core
(:mod:`rimmp_fm.check.unsat`) accepts every input clause that is one of the
query's own, so the producer may search z3's unsat core instead of the whole
query: on zigzag with 16 walls that is one clause in ten (most walls are far
from where the robot can be at a given instant).  Nothing here is trusted: a
core that is wrong (too small, or z3 mistaken) makes the producer answer
"sat" on it, and it then searches the whole query (:class:`.unsatcert.Certifier`).

:class:`Z3Cores` is one claim's session, incremental across its queries (K = 0,
1, …): every clause goes to z3 once, behind a guard literal, and each query is
checked under the guards of its own clauses.  A clause is keyed by its
literals as they are (the DIMACS variables of one query), so the guarded
clauses of the query checked are exactly its clauses whatever another query
meant by the same numbers: a Boolean variable is a z3 Boolean of that number,
and an atom variable v is one too, tied to its constraint by a guarded
definition ``b_v = (Σ a_i·x_i ⋈ c)`` assumed only where v is that atom.  The
clauses go to z3 as SMT-LIB text (one parse per query, not thousands of API
calls: building z3 terms from Python would cost more than z3's search).
"""
from __future__ import annotations

from fractions import Fraction
from operator import itemgetter
from typing import Any

from ..check.unsat_cnf import Query


def _num(c: Fraction) -> str:
    n = f"{abs(c.numerator)}" if c.denominator == 1 else f"(/ {abs(c.numerator)} {c.denominator})"
    return n if c >= 0 else f"(- {n})"


NO_TIMEOUT = 4294967295     # z3's "timeout" (milliseconds, unsigned) that never runs out


class _Def(tuple):
    """The key (variable, atom text) of an atom's definition (not a clause's literals)."""


class Z3Cores:
    """z3's unsat cores of one claim's queries (see the module docstring)."""

    def __init__(self) -> None:
        import z3
        self.z3 = z3
        # a context of its own: the guards' references are freed with it, and no other
        # z3 user of this process shares its state
        self.ctx = z3.Context()
        self.solver = z3.Solver(ctx=self.ctx)
        # measured on zigzag16's 34 queries: z3's search a third faster and its cores a
        # tenth smaller with relevancy off and the older arithmetic solver
        self.solver.set("smt.relevancy", 0)
        self.solver.set("smt.arith.solver", 2)
        self.guards: dict[tuple[int, ...], int] = {}     # clause -> its guard's number
        self.defs: dict[tuple[int, str], int] = {}       # (variable, atom text) -> guard
        self.refs: list[Any] = []                        # guard number -> its z3 constant
        self.ids: dict[int, int] = {}                    # a guard's z3 address -> its number
        self.kept: list[Any] = []                        # the vectors referencing the guards
        self.keys: list[Any] = []                        # guard number -> its clause or atom
        self.active: set[int] = set()                    # the guards of the query before
        self.bools: set[int] = set()                     # b_v declared
        self.texts: dict[int, str] = {}                  # literal -> its SMT-LIB text
        self.reals: set[str] = set()

    def _guard(self, key: Any, out: list[str]) -> int:
        g = len(self.refs)
        out.append(f"(declare-const g{g} Bool)")
        self.refs.append(None)
        self.keys.append(key)
        return g

    def _bool(self, v: int, out: list[str]) -> str:
        if v not in self.bools:
            self.bools.add(v)
            out.append(f"(declare-const b{v} Bool)")
        return f"b{v}"

    def _define(self, key: tuple[int, str], atom: Any, out: list[str]) -> int:
        """The guard of ``b_v = atom`` (declared, and asserted behind it, in ``out``)."""
        g = self.defs[key] = self._guard(_Def(key), out)
        for name, _ in atom.coefs:
            if name not in self.reals:
                self.reals.add(name)
                out.append(f"(declare-const |{name}| Real)")
        terms = " ".join(f"(* {_num(c)} |{name}|)" for name, c in atom.coefs)
        lhs = f"(+ {terms})" if len(atom.coefs) > 1 else terms
        out.append(f"(assert (=> g{g} (= {self._bool(key[0], out)} "
                   f"({'<' if atom.strict else '<='} {lhs} {_num(atom.const)}))))")
        return g

    def _clause(self, cl: tuple[int, ...], out: list[str]) -> int:
        """The guard of the clause ``cl`` (declared, and asserted behind it, in ``out``)."""
        g = self.guards[cl] = self._guard(cl, out)
        texts = self.texts
        for x in cl:
            if x not in texts:
                b = self._bool(abs(x), out)
                texts[x] = b if x > 0 else f"(not {b})"
        lits = " ".join(map(texts.__getitem__, cl))
        out.append(f"(assert (=> g{g} (or {lits})))" if cl else f"(assert (not g{g}))")
        return g

    def core(self, q: Query, timeout: float | None = None) -> list[int] | None:
        """The positions in ``q.clauses`` of an unsat core z3 finds, or None when z3
        does not answer unsat (within ``timeout`` seconds)."""
        z3 = self.z3
        out: list[str] = []
        first = len(self.refs)
        # (map and zip, not loops: the queries have thousands of clauses, nearly all
        # of them met before)
        avars = list(q.atoms)
        akeys = list(zip(avars, itemgetter(*avars)(q.names))) if len(avars) > 1 else \
            [(v, q.names[v]) for v in avars]
        dl = list(map(self.defs.get, akeys))
        for j in [j for j, g in enumerate(dl) if g is None]:
            dl[j] = self._define(akeys[j], q.atoms[avars[j]], out)
        gl = list(map(self.guards.get, q.clauses))
        for i in [i for i, g in enumerate(gl) if g is None]:
            g = self.guards.get(q.clauses[i])      # (a clause twice in q)
            gl[i] = g if g is not None else self._clause(q.clauses[i], out)
        mine = set(gl)
        mine.update(dl)
        # a guard of the query before that this one has not is retired for good (its
        # clause false-guarded, so z3 drops it); should its clause come back it gets a
        # guard anew
        for g in self.active - mine:
            key = self.keys[g]
            (self.defs if type(key) is _Def else self.guards).pop(key, None)
            out.append(f"(assert (not g{g}))")
        self.active = mine
        if out:
            self.solver.from_string("\n".join(out))
        # z3's C API directly: z3.Bool, Solver.check (it casts and re-checks every
        # assumption in Python) and printing the core to read the guards' names cost
        # more than z3's search here.  The new guards' constants come from one parse
        # ("(assert g)" gives g itself; a name and sort are one constant in a context),
        # referenced by the vector kept
        s, ctx = self.solver, self.ctx.ref()
        if first < len(self.refs):
            text = "".join(f"(declare-const g{g} Bool)(assert g{g})"
                           for g in range(first, len(self.refs)))
            vec = z3.AstVector(z3.Z3_parse_smtlib2_string(
                ctx, text, 0, (z3.Symbol * 0)(), (z3.Sort * 0)(), 0, (z3.Symbol * 0)(),
                (z3.FuncDecl * 0)()), self.ctx)
            self.kept.append(vec)
            for j, g in enumerate(range(first, len(self.refs))):
                ref = z3.Z3_ast_vector_get(ctx, vec.vector, j)
                self.refs[g] = ref
                self.ids[ref.value] = g
        s.set("timeout", NO_TIMEOUT if timeout is None else max(1, int(timeout * 1000)))
        hit = self._check(mine)
        if hit is None:
            return None
        return [i for i, g in enumerate(gl) if g in hit]

    def _check(self, guards: set[int]) -> set[int] | None:
        """The guards of z3's unsat core under the assumptions ``guards``, or None."""
        z3, s, ctx = self.z3, self.solver, self.ctx.ref()
        arr = (z3.Ast * len(guards))(*map(self.refs.__getitem__, guards))
        if z3.Z3_solver_check_assumptions(ctx, s.solver, len(guards), arr) != z3.Z3_L_FALSE:
            return None
        core = z3.AstVector(z3.Z3_solver_get_unsat_core(ctx, s.solver), s.ctx)
        ids, vec = self.ids, core.vector
        return {ids.get(z3.Z3_ast_vector_get(ctx, vec, j).value) for j in range(len(core))}


def subquery(q: Query, keep: list[int]) -> Query:
    """The clauses of ``q`` at the positions ``keep`` (each once, in order), with the
    atoms they mention: its refutation is one of ``q`` (the same digest, so the
    certificate names ``q``)."""
    at = sorted({i for i in keep if 0 <= i < len(q.clauses)})
    clauses = [q.clauses[i] for i in at]
    used = {abs(x) for cl in clauses for x in cl}
    return Query(q.nvars, clauses, {v: a for v, a in q.atoms.items() if v in used}, q.names,
                 [q.groups[i] for i in at], q.origins, q.digest)


__all__ = ["Z3Cores", "subquery"]
