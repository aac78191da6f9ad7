"""The certifying producer searched on z3's unsat core (tmp/unsatcore.py): its
certificates are of the whole query and the core accepts them; a core that is
wrong (too small, tampered, not found) makes it search the whole query, never
write a wrong certificate; z3 sees exactly each query's clauses, whatever an
earlier query of the session meant by the same variable numbers."""
from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import pytest

from rimmp_fm import load_spec
from rimmp_fm.bench.families import zigzag
from rimmp_fm.check.unsat import check_unsat
from rimmp_fm.check.unsat_cnf import Atom, Query
from rimmp_fm.check.unsat_encode import Unrolling
from rimmp_fm.tmp.unsatcert import Certifier
from rimmp_fm.tmp.unsatcore import Z3Cores, subquery

TIMEOUT = 600.0


@lru_cache(maxsize=None)
def _zigzag4():
    spec = load_spec(zigzag(4).text)
    problem = spec.problems[0].name
    queries = Unrolling(spec, problem)
    return [queries.query(k) for k in range(11)]    # zigzag4's shortest plan has K = 10


def test_the_core_shrunk_producer_certifies_every_unsat_k_of_zigzag4():
    session = Certifier()
    for k, q in enumerate(_zigzag4()[:10]):
        got = session.prove(q, TIMEOUT)
        assert got.status == "unsat" and not got.fell_back, k
        assert 0 < got.searched < len(q.clauses), k        # the core, not the whole query
        res = check_unsat(got.certificate, q)
        assert res.ok, (k, res.reason)


def test_the_first_satisfiable_k_gets_no_certificate():
    session = Certifier()
    got = session.prove(_zigzag4()[10], TIMEOUT)
    assert got.status == "sat" and got.certificate is None


class _Told(Certifier):
    """A producer handed a wrong "core" (as a buggy or lying z3 would give)."""

    def __init__(self, wrong):
        super().__init__()
        self.wrong = wrong

    def core(self, q, timeout):
        return self.wrong(q)


def _without(group):
    return lambda q: [i for i, g in enumerate(q.groups) if g != group]


@pytest.mark.parametrize("wrong", [
    _without("goal"),                                   # satisfiable: no goal at all
    lambda q: [0],                                      # one clause
    lambda q: [],                                       # nothing
    lambda q: [-1, len(q.clauses), 10 ** 9],            # no position of the query
], ids=["no goal", "one clause", "empty", "out of range"])
def test_an_insufficient_core_falls_back_to_the_whole_query(wrong):
    q = _zigzag4()[9]
    got = _Told(wrong).prove(q, TIMEOUT)
    assert got.status == "unsat" and got.fell_back
    assert got.searched == len(q.clauses)
    res = check_unsat(got.certificate, q)
    assert res.ok, res.reason


def test_a_certificate_from_a_core_names_the_whole_query_and_only_its_clauses():
    q = _zigzag4()[9]
    got = Certifier().prove(q, TIMEOUT)
    assert got.certificate["query"] == q.digest
    mine = set(q.clauses)
    assert all(tuple(sorted(c)) in mine for _, c in got.certificate["inputs"])
    other = _zigzag4()[8]                               # not a certificate of K - 1
    assert not check_unsat(got.certificate, other).ok


def _query(atoms, clauses):
    names = {1: "true", **{v: a.text() for v, a in atoms.items()}}
    return Query(max(names), [(1,)] + clauses, atoms, names, ["true"] + ["c"] * len(clauses))


def _le(c):
    return Atom((("x", Fraction(1)),), False, Fraction(c))


def test_z3_reads_each_query_as_it_is_though_the_numbers_meant_other_atoms_before():
    cores = Z3Cores()
    # x <= 0 and not x <= 1 (x > 1): unsat
    first = _query({2: _le(0), 3: _le(1)}, [(2,), (-3,)])
    assert cores.core(first) == [1, 2]
    # the same clauses, but 3 is now x <= 5 and the clause (3,) is new: sat
    second = _query({2: _le(0), 3: _le(5)}, [(2,), (3,)])
    assert cores.core(second) is None
    # the first query again: unsat again (its retired guards were made anew)
    assert cores.core(first) == [1, 2]


def test_a_subquery_keeps_the_clauses_asked_for_once_and_the_atoms_they_use():
    q = _query({2: _le(0), 3: _le(1)}, [(2,), (-3,)])
    sub = subquery(q, [2, 2, 7, -1])
    assert sub.clauses == [(-3,)] and set(sub.atoms) == {3} and sub.digest == q.digest


def test_the_relaxation_first_is_tried_until_it_is_satisfiable_once():
    session = Certifier(relax=True)
    for k, q in enumerate(_zigzag4()[:3]):
        got = session.prove(q, TIMEOUT)
        assert got.status == "unsat" and check_unsat(got.certificate, q).ok, k
    assert session.relax is False      # zigzag's K = 0 already needs a wall


def test_without_a_core_from_z3_the_whole_query_is_searched():
    q = _zigzag4()[9]
    got = _Told(lambda q: None).prove(q, TIMEOUT)
    assert got.status == "unsat" and got.searched == len(q.clauses)
    assert check_unsat(got.certificate, q).ok


def test_a_short_timeout_for_z3_does_not_stick_to_the_next_query():
    cores = Z3Cores()
    q = _zigzag4()[9]
    cores.core(q, 1e-9)                  # 1 ms: z3 may answer or not
    assert cores.core(q, None) is not None


def test_a_spent_budget_is_unknown_even_without_a_conflict():
    # 200 clauses x_i | x_i+1 over 400 variables: satisfiable with no conflict at all,
    # after hundreds of decisions.  With its deadline already past the producer stops
    # at its next check and answers unknown (the budget is not checked at conflicts only)
    from rimmp_fm.check.unsat_cnf import Query
    from rimmp_fm.tmp.unsatcert import _Solver
    clauses = [(i, i + 1) for i in range(1, 400, 2)]
    q = Query(400, clauses, {}, {}, ["g"] * len(clauses))
    assert _Solver(q, deadline=None, max_conflicts=10**9).run()[0] == "sat"
    s = _Solver(q, deadline=0.0, max_conflicts=10**9)
    assert s.run()[0] == "unknown" and s.conflicts == 0
