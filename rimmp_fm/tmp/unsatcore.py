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
from typing import Any

from ..check.unsat_cnf import Query


def _num(c: Fraction) -> str:
    n = f"{abs(c.numerator)}" if c.denominator == 1 else f"(/ {abs(c.numerator)} {c.denominator})"
    return n if c >= 0 else f"(- {n})"


class Z3Cores:
    """z3's unsat cores of one claim's queries (see the module docstring)."""

    def __init__(self) -> None:
        import z3
        self.z3 = z3
        self.solver = z3.Solver()
        self.guards: dict[tuple[int, ...], int] = {}     # clause -> its guard's number
        self.defs: dict[tuple[int, str], int] = {}       # (variable, atom text) -> guard
        self.refs: list[Any] = []                        # guard number -> its z3 constant
        self.ids: dict[int, int] = {}                    # z3 id of a guard -> its number
        self.bools: set[int] = set()                     # b_v declared
        self.reals: set[str] = set()

    def _guard(self, out: list[str]) -> int:
        g = len(self.refs)
        out.append(f"(declare-const g{g} Bool)")
        self.refs.append(None)
        return g

    def _bool(self, v: int, out: list[str]) -> str:
        if v not in self.bools:
            self.bools.add(v)
            out.append(f"(declare-const b{v} Bool)")
        return f"b{v}"

    def core(self, q: Query, timeout: float | None = None) -> list[int] | None:
        """The positions in ``q.clauses`` of an unsat core z3 finds, or None when z3
        does not answer unsat (within ``timeout`` seconds)."""
        z3 = self.z3
        out: list[str] = []
        new: list[int] = []
        mine: dict[int, list[int]] = {}                  # guard -> positions in q
        for v, atom in q.atoms.items():
            key = (v, q.names[v])
            g = self.defs.get(key)
            if g is None:
                g = self.defs[key] = self._guard(out)
                new.append(g)
                for name, _ in atom.coefs:
                    if name not in self.reals:
                        self.reals.add(name)
                        out.append(f"(declare-const |{name}| Real)")
                terms = " ".join(f"(* {_num(c)} |{name}|)" for name, c in atom.coefs)
                lhs = f"(+ {terms})" if len(atom.coefs) > 1 else terms
                out.append(f"(assert (=> g{g} (= {self._bool(v, out)} "
                           f"({'<' if atom.strict else '<='} {lhs} {_num(atom.const)}))))")
            mine[g] = []
        for i, cl in enumerate(q.clauses):
            g = self.guards.get(cl)
            if g is None:
                g = self.guards[cl] = self._guard(out)
                new.append(g)
                lits = " ".join(self._bool(x, out) if x > 0 else f"(not {self._bool(-x, out)})"
                                for x in cl)
                out.append(f"(assert (=> g{g} (or {lits})))" if cl else f"(assert (not g{g}))")
            got = mine.get(g)
            if got is None:
                mine[g] = [i]
            else:
                got.append(i)
        if out:
            self.solver.from_string("\n".join(out))
        for g in new:
            self.refs[g] = ref = z3.Bool(f"g{g}")
            self.ids[ref.get_id()] = g
        if timeout is not None:
            self.solver.set("timeout", max(1, int(timeout * 1000)))
        # (Solver.check casts and re-checks every assumption in Python, which costs more
        # than z3's search here: the guards are Boolean constants, so call z3 directly)
        refs = self.refs
        arr = (z3.Ast * len(mine))(*(refs[g].as_ast() for g in mine))
        s = self.solver
        got = z3.Z3_solver_check_assumptions(s.ctx.ref(), s.solver, len(mine), arr)
        if got != z3.Z3_L_FALSE:
            return None
        # the core's guards by their z3 ids (printing each to read its name costs more)
        ctx = s.ctx.ref()
        core = z3.AstVector(z3.Z3_solver_get_unsat_core(ctx, s.solver), s.ctx)
        ids = self.ids
        keep: list[int] = []
        for j in range(len(core)):
            g = ids.get(z3.Z3_get_ast_id(ctx, z3.Z3_ast_vector_get(ctx, core.vector, j)))
            keep.extend(mine.get(g, ()) if g is not None else ())  # (an atom's guard: none)
        return sorted(keep)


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
