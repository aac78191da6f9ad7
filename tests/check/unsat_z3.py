"""Test helper: z3 on the core's clauses (tests only: the core never calls a solver)."""
from __future__ import annotations

import z3

from rimmp_fm.check.unsat_encode import Query


def z3_status(q: Query, timeout_ms: int = 600_000) -> str:
    """'sat' or 'unsat' for the core's query, by z3 on its clauses and atoms."""
    reals: dict[str, z3.ArithRef] = {}

    def real(name: str) -> z3.ArithRef:
        if name not in reals:
            reals[name] = z3.Real(name)
        return reals[name]

    lit_of: dict[int, z3.BoolRef] = {}
    for v in range(1, q.nvars + 1):
        a = q.atoms.get(v)
        if a is None:
            lit_of[v] = z3.Bool(f"b{v}")
        else:
            e = z3.Sum([z3.RealVal(str(c)) * real(n) for n, c in a.coefs])
            k = z3.RealVal(str(a.const))
            lit_of[v] = e < k if a.strict else e <= k
    s = z3.Solver()
    s.set("timeout", timeout_ms)
    for cl in q.clauses:
        s.add(z3.Or([lit_of[x] if x > 0 else z3.Not(lit_of[-x]) for x in cl]) if cl
              else z3.BoolVal(False))
    return str(s.check())
