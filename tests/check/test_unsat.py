"""The core's unsat-certificate checker (check/unsat.py) accepts the producer's
certificates and rejects every tampered one, naming what is wrong."""
from __future__ import annotations

import copy
import sys
from functools import lru_cache
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from rimmp_fm import load_spec
from rimmp_fm.check.unsat import check_unsat, count, why
from rimmp_fm.check.unsat_encode import digest, encode
from rimmp_fm.tmp.unsatcert import prove_unsat

sys.path.insert(0, str(Path(__file__).parent))
from unsat_specs import CARRY, CORRIDOR  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


@lru_cache(maxsize=None)
def _spec(text: str):
    return load_spec(text)


@lru_cache(maxsize=None)
def _proved(text: str, k: int, problem: str):
    q = encode(_spec(text), k, problem)
    got = prove_unsat(q)
    assert got.status == "unsat", f"K = {k}"
    return q, got.certificate


def _cert(text=CORRIDOR, k=3, problem="reach"):
    q, cert = _proved(text, k, problem)
    return q, copy.deepcopy(cert)


def test_the_producers_certificate_of_every_k_below_the_shortest_plan_is_accepted():
    for k in range(4):      # the corridor's shortest plan has K = 4
        q, cert = _cert(k=k)
        res = check_unsat(cert, q)
        assert res.ok, (k, res.reason)
    assert prove_unsat(encode(_spec(CORRIDOR), 4, "reach")).status == "sat"


def test_a_discrete_task_is_certified_too():
    q, cert = _cert(CARRY, 3, "p")
    assert check_unsat(cert, q).ok


def test_why_no_plan_names_the_spec_lines_of_the_conflicting_constraints():
    q, cert = _cert()
    res = check_unsat(cert, q)
    named = why(res, q.origins)
    assert any(n.startswith("goal (line") for n in named)
    assert any(n.startswith("obstacle w1 (line") for n in named)
    # without the walls, K = 2 is too short for the step bound alone: no wall is named
    free = CORRIDOR.replace("obstacle w1 box(3, 0, 4, 4)\n", "").replace(
        "obstacle w2 box(6, 2, 7, 6)\n", "")
    q, cert = _cert(free, 2)
    named = why(check_unsat(cert, q), q.origins)
    assert any(n.startswith("require 1 (line") for n in named), named
    assert any(n.startswith("goal (line") for n in named)
    assert not any(n.startswith("obstacle") for n in named)


def _reject(cert, q, *words):
    res = check_unsat(cert, q)
    assert not res.ok
    for w in words:
        assert w in res.reason, res.reason
    return res.reason


def test_a_changed_farkas_multiplier_is_rejected():
    q, cert = _cert()
    lemma = next(l for l in cert["lemmas"] if len(l[1]) > 1)
    lemma[2][0] = "7/3" if lemma[2][0] != "7/3" else "1/5"
    _reject(cert, q, f"lemma {lemma[0]}", "Farkas")


def test_a_dropped_lemma_literal_is_rejected():
    q, cert = _cert()
    lemma = next(l for l in cert["lemmas"] if len(l[1]) > 1)
    lemma[1].pop()
    lemma[2].pop()
    _reject(cert, q, f"lemma {lemma[0]}")


def test_a_removed_hint_is_rejected():
    q, cert = _cert()
    step = next(s for s in cert["steps"] if len(s[2]) > 1)
    step[2].pop(0)
    _reject(cert, q, f"step {step[0]}")


def test_an_input_clause_that_is_not_the_cores_is_rejected():
    q, cert = _cert()
    inp = next(i for i in cert["inputs"] if len(i[1]) > 1)
    inp[1].pop()
    _reject(cert, q, f"input {inp[0]}", "not a clause of the core's query")


def test_a_certificate_of_the_query_without_its_goal_is_rejected():
    q, cert = _cert()
    keep = [(c, g) for c, g in zip(q.clauses, q.groups) if g != "goal"]
    assert len(keep) < len(q.clauses)
    q2 = copy.copy(q)
    q2.clauses, q2.groups = [c for c, _ in keep], [g for _, g in keep]
    cert["query"] = digest(q2)
    _reject(cert, q, "not this one")


def test_the_certificate_of_k_minus_2_is_rejected_for_k_minus_1():
    q3, _ = _cert(k=3)
    _, cert1 = _cert(k=2)
    _reject(cert1, q3, "not this one")
    cert1["query"] = q3.digest        # and with the hash rewritten: the clauses differ
    assert not check_unsat(cert1, q3).ok


def test_a_certificate_for_another_specs_query_is_rejected():
    q, _ = _cert()
    other = load_spec(ROOT / "specs" / "crowded.rimmp")
    q_other = encode(other, 2, "fill")
    cert = prove_unsat(q_other).certificate
    _reject(cert, q, "not this one")


def test_a_wrong_atom_and_a_missing_empty_clause_are_rejected():
    q, cert = _cert()
    cert["atoms"][0][3] = "12345/7"
    _reject(cert, q, "atom")
    q, cert = _cert()
    cert["steps"].pop()
    assert not check_unsat(cert, q).ok


def test_count_gives_the_sizes_the_limits_compare():
    q, cert = _cert()
    n = count(cert)
    assert n["atoms"] == len(cert["atoms"]) and n["lemmas"] == len(cert["lemmas"])
    assert n["steps"] == len(cert["steps"]) and n["literals"] > n["steps"]
    assert n["work"] >= sum(len(s[2]) for s in cert["steps"])


def test_a_certificate_beyond_the_limits_is_refused_before_it_is_checked():
    from rimmp_fm.check.limits import AuditLimits
    from rimmp_fm.check.reader import BundleFormatError
    from rimmp_fm.check.unsat import check_size
    _, cert = _cert()
    check_size(cert, "unsat/k3.json")
    with pytest.raises(BundleFormatError, match="unsat-certificate lemmas"):
        check_size(cert, "unsat/k3.json", AuditLimits(unsat_lemmas=1))


def _paths(x, prefix=()):
    if isinstance(x, list):
        for i, y in enumerate(x):
            yield from _paths(y, prefix + (i,))
    elif isinstance(x, dict):
        for k in ("atoms", "inputs", "lemmas", "steps"):
            yield from _paths(x[k], prefix + (k,))
    else:
        yield prefix


def _mutate(cert, data):
    cert = copy.deepcopy(cert)
    paths = list(_paths(cert))
    path = data.draw(st.sampled_from(paths))
    parent = cert
    for p in path[:-1]:
        parent = parent[p]
    old = parent[path[-1]]
    kind = data.draw(st.sampled_from(["value", "delete", "negate"]))
    if kind == "delete":
        del parent[path[-1]]
    elif kind == "negate" and isinstance(old, int):
        parent[path[-1]] = -old
    else:
        parent[path[-1]] = data.draw(st.one_of(st.integers(-40, 1000), st.sampled_from(
            ["0", "1/2", "-1", "3", "<", "<="])))
    return cert


@settings(deadline=None, max_examples=150)
@given(st.data())
def test_a_mutated_certificate_is_rejected_or_still_refutes_an_unsat_query(data):
    q, cert = _proved(CORRIDOR, 3, "reach")
    res = check_unsat(_mutate(cert, data), q)
    assert res.ok or res.reason     # the query is unsat: accepting gives the same verdict


@settings(deadline=None, max_examples=150)
@given(st.data())
def test_no_mutated_certificate_refutes_a_satisfiable_query(data):
    sat = encode(_spec(CORRIDOR), 4, "reach")
    q, cert = _proved(CORRIDOR, 3, "reach")
    forged = _mutate(cert, data)
    if isinstance(forged, dict):
        forged["query"] = sat.digest
    assert not check_unsat(forged, sat).ok


def test_an_atom_written_another_exact_way_is_still_the_querys_atom():
    q, cert = _cert()
    row = cert["atoms"][0]
    row[3] = f"{row[3]}/1" if isinstance(row[3], int) else f"{row[3]}".replace("/", "0/") + "0"
    assert check_unsat(cert, q).ok                  # 3 as "3/1", 7/2 as "70/20"
    row[3] = "1/3" if row[3] != "1/3" else "1/7"
    _reject(cert, q, f"atom {row[0]}")


def _fraction_query():
    """a: x + 2/3·y <= 1/2 and ¬b, b: x + 2/3·y < 3/4, as unit clauses (unsat)."""
    from fractions import Fraction as F
    from rimmp_fm.check.unsat_cnf import Cnf, Query
    c = Cnf()
    a = c.linear({"x": F(1), "y": F(2, 3)}, False, F(1, 2))
    b = c.linear({"x": F(1), "y": F(2, 3)}, True, F(3, 4))
    c.group = "goal"
    c.add((a,))
    c.add((-b,))
    q = Query(c.n, c.clauses, c.atoms, c.names, c.groups, {})
    q.digest = c.digest()
    return q, a, b


def _fraction_cert(q, a, b, multipliers):
    row = [["x", 1], ["y", "2/3"]]
    return {"format": "rimmp-fm unsat certificate", "version": 1, "query": q.digest,
            "atoms": [[a, row, "<=", "1/2"], [b, row, "<", "3/4"]],
            "inputs": [[10, [a]], [11, [-b]]],
            "lemmas": [[12, [-a, b], multipliers]],
            "steps": [[13, [], [10, 11, 12]]]}


def test_a_lemma_with_fractional_multipliers_and_coefficients_is_checked_exactly():
    q, a, b = _fraction_query()
    # 3/2·(x + 2/3·y - 1/2) + 3/2·(3/4 - x - 2/3·y) = 3/8 > 0: no common solution
    assert check_unsat(_fraction_cert(q, a, b, ["3/2", "3/2"]), q).ok
    assert check_unsat(_fraction_cert(q, a, b, ["6/4", 3]), q).ok is False
    _reject(_fraction_cert(q, a, b, ["3/2", "3/4"]), q, "lemma 12", "does not cancel x")
    # equal multipliers of any size cancel; the bound stays negative
    assert check_unsat(_fraction_cert(q, a, b, ["5/7", "5/7"]), q).ok
    _reject(_fraction_cert(q, a, b, [0, 0]), q, "lemma 12", "gives 0 <= 0, not a")


def test_the_querys_clause_index_is_a_hint_checked_against_its_clauses():
    q, cert = _cert()
    groups = check_unsat(cert, q).groups
    bare = copy.copy(q)
    bare.index = {}                                     # a query made without one
    assert check_unsat(cert, bare).groups == groups
    shifted = copy.copy(q)                              # every position wrong
    shifted.index = {cl: (i + 1) % len(q.clauses) for cl, i in q.index.items()}
    assert check_unsat(cert, shifted).groups == groups
    inp = next(i for i in cert["inputs"] if len(i[1]) > 1)
    key = tuple(sorted(set(inp[1])))
    gone = copy.copy(q)                                 # the index still names the clause
    keep = [(c, g) for c, g in zip(q.clauses, q.groups) if c != key]
    gone.clauses, gone.groups = [c for c, _ in keep], [g for _, g in keep]
    _reject(cert, gone, f"input {inp[0]}", "not a clause of the core's query")


def test_a_session_over_slanted_walls_writes_certificates_the_core_accepts_at_every_k():
    """Slanted facets give multipliers other than 1, and lemmas carried from K to K + 1
    are watched (reordered in place): each must still pair its literals with its own
    multipliers (they came apart from K = 6 on, before the fix)."""
    from rimmp_fm.solvers import open_prover
    text = (ROOT / "specs" / "zigzag.rimmp").read_text()
    text = text.replace("obstacle w1 box(3, 0, 4, 7)",
                        "obstacle w1 polygon[(3, 0), (4, 0), (4.5, 7), (3.5, 7)]")
    text = text.replace("obstacle w2 box(7, 3, 8, 10)",
                        "obstacle w2 polygon[(7.5, 3), (8.5, 3), (8, 10), (7, 10)]")
    spec = load_spec(text)
    session = open_prover("certify")
    for k in range(9):
        q = encode(spec, k, "reach")
        got = session.prove(q, 600.0)
        assert got.status == "unsat", k
        res = check_unsat(got.certificate, q)
        assert res.ok, (k, res.reason)
