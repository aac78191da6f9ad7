"""The exact polynomial-certificate checker and the braking lemmas' certificates:
every lemma certified (universal and per robot), the seed's typo refuted exactly,
and every perturbation of a certificate rejected."""
import copy
import json
from fractions import Fraction as F

import pytest

import rimmp_fm
from rimmp_fm.certify import braking_lemmas, false_brake_with_A
from rimmp_fm.certify.braking import certs
from rimmp_fm.check.braking import robot_params

from rimmp_fm.check.brakingterm import evaluate
from rimmp_fm.check.brakingaudit import identity_failures, is_identity
from rimmp_fm.check.poly import Poly, poly_from_json
from rimmp_fm.check.polycert import (Atom, Leaf, Product, Statement, Sum, check_certificate,
                                     check_proof, proof_from_json, statement_from_json)
from rimmp_fm.status import CheckFailure

from bundle_cases import SPECS

x, y = Poly.var("x"), Poly.var("y")
R1 = {"A": F(1, 2), "B": F(1), "eps": F(1, 10), "V": F(4, 5), "Ds": F(3, 10)}


def test_polynomial_arithmetic_is_exact_and_round_trips_through_json():
    p = (x + F(1, 3) * y) ** 2 - x * x
    assert p == F(2, 3) * x * y + F(1, 9) * y * y
    assert p.subs({"y": F(3)}) == 2 * x + 1
    assert p.evaluate({"x": F(1), "y": F(3)}) == 3
    assert poly_from_json(json.loads(json.dumps(p.to_json())), "p") == p
    assert (x - x).is_zero() and (x * 0).constant() == 0


@pytest.mark.parametrize("bad", [[[0.5, {"x": 1}]], [["1/0", {}]], [["1", {"x": 0}]],
                                 [["1", {"x-y": 1}]], "x + 1", [["1"]], [[True, {}]]])
def test_a_malformed_polynomial_is_a_failure_not_an_exception(bad):
    assert isinstance(poly_from_json(bad, "p"), CheckFailure)


def _stmt(hyps, concl):
    return Statement(tuple((a,) for a in hyps), (concl,))


def test_a_strict_conclusion_needs_a_strictly_positive_term():
    # x > 0, y >= 0  ->  x + y > 0: x·1 is strictly positive, y >= 0
    st = _stmt([Atom(">", x), Atom(">=", y)], Atom(">", x + y))
    good = Leaf(0, Sum((Product(F(1), ((0, 0),), Poly.const(1)),
                        Product(F(1), ((1, 0),), Poly.const(1)))))
    assert check_proof(st, good) == []
    # x >= 0, y >= 0 -> x + y > 0 is false (x = y = 0): the same identity is not enough
    weak = _stmt([Atom(">=", x), Atom(">=", y)], Atom(">", x + y))
    assert [f.code for f in check_proof(weak, good)] == ["cert-strict"]
    # a square of a non-constant q is not strictly positive
    sq = _stmt([], Atom(">", x * x))
    assert [f.code for f in check_proof(sq, Leaf(0, Sum((Product(F(1), (), x),))))] == \
        ["cert-strict"]


def test_a_split_must_cover_its_clause_and_a_branch_uses_only_its_atom():
    # (x > 0 ∨ y > 0), x >= 0, y >= 0 -> x + y > 0
    st = Statement(((Atom(">", x), Atom(">", y)), (Atom(">=", x),), (Atom(">=", y),)),
                   (Atom(">", x + y),))
    case = lambda j, other: Leaf(0, Sum((Product(F(1), ((0, j),), Poly.const(1)),  # noqa
                                         Product(F(1), ((other, 0),), Poly.const(1)))))
    proof = {"split": 0, "cases": [{"proves": 0, "terms": [{"c": "1", "hyps": [[0, 0]]},
                                                           {"c": "1", "hyps": [[2, 0]]}]},
                                   {"proves": 0, "terms": [{"c": "1", "hyps": [[0, 1]]},
                                                           {"c": "1", "hyps": [[1, 0]]}]}]}
    assert check_proof(st, proof_from_json(proof)) == []
    one_case = dict(proof, cases=proof["cases"][:1])
    assert [f.code for f in check_proof(st, proof_from_json(one_case))] == ["cert-cover"]
    assert [f.code for f in check_proof(st, case(0, 2))] == ["cert-hyp"]   # no split: 0.0 unusable


def test_stored_universal_certificates_certify_every_universal_lemma():
    for lem in braking_lemmas():
        if is_identity(lem):                 # decided by the core: no certificate
            assert not identity_failures(lem), lem.id
            continue
        v = certs.check(lem, certs.certificate_for(lem))
        assert v.status == "certified", (lem.id, v.failures)


@pytest.mark.parametrize("spec_name", ["warehouse", "zigzag"])   # the specs with robots
def test_each_robot_is_certified_by_the_substituted_universal_certificate(spec_name):
    spec = rimmp_fm.load_spec(SPECS / f"{spec_name}.rimmp")
    seen = 0
    for r in spec.robots:
        params, _ = robot_params(spec, r) if r.controllable else (None, None)
        if params is None:
            continue
        for lem in braking_lemmas(params, f"robot {r.name}"):
            if is_identity(lem):
                continue
            doc = certs.certificate_for(lem)
            names = statement_from_json(doc["goals"][0]["statement"]).variables()
            assert not names & set(params), (lem.id, names)       # numbers, not symbols
            v = certs.check(lem, doc)
            assert v.status == "certified", (r.name, lem.id, v.failures)
            seen += 1
    assert seen > 0


def test_a_universal_certificate_does_not_certify_another_robots_lemma():
    lem = {x.id: x for x in braking_lemmas(R1, "robot R1")}["L2c_accel_step"]
    other = certs.instantiate(certs.universal_certificates()["L2c_accel_step"],
                              {**R1, "V": F(1)}, "robot R1")
    v = certs.check(lem, other)
    assert v.status == "failed" and v.failures[0].code == "cert-statement"


def test_the_seed_typo_is_refuted_by_an_exact_counterexample():
    lem = false_brake_with_A()
    cex = certs.brake_with_A_counterexample()
    # independent of the polynomial form: the lemma's own terms, evaluated exactly
    assert all(evaluate(h, cex) for _, h in lem.hypotheses)
    assert not evaluate(lem.conclusion, cex)
    doc = certs.refutation_doc(lem, cex)
    assert certs.check(lem, doc).status == "refuted"
    # a point that violates a hypothesis (v - A t < 0) is no refutation
    bad = copy.deepcopy(doc)
    bad["refutation"]["values"]["t"] = "10"
    v = certs.check(lem, bad)
    assert v.status == "failed" and {f.code for f in v.failures} >= {"cex-hyp"}
    # a true lemma cannot be refuted at its witness
    l3 = {x.id: x for x in braking_lemmas()}["L3_brake_step"]
    assert certs.check(l3, certs.refutation_doc(l3, l3.witness)).status == "failed"


def test_the_finder_finds_and_the_checker_verifies_a_certificate_at_run_time():
    for lem in braking_lemmas(R1, "robot R1")[:4]:
        doc = certs.find_certificate(lem, **certs.SEARCH.get(lem.id, {}))
        assert doc is not None and certs.check(lem, doc).status == "certified", lem.id


@pytest.mark.parametrize("bad", [None, [], {"format": "x", "lemma": "L", "goals": []},
                                 {"format": certs.FORMAT, "lemma": "L", "goals": [{}]},
                                 {"format": certs.FORMAT, "lemma": "L",
                                  "goals": [{"statement": {"hypotheses": [], "conclusion": []},
                                             "proof": {"split": "x", "cases": 3}}]}])
def test_a_malformed_certificate_is_a_failure_not_an_exception(bad):
    v = check_certificate(bad)
    assert v.status == "failed" and v.failures


# ------------------------------------------------------------ mutation tests
def _leaves(node, path=()):
    if "cases" in node:
        for j, c in enumerate(node["cases"]):
            yield from _leaves(c, path + (j,))
    else:
        yield path, node


def _at(node, path):
    for j in path:
        node = node["cases"][j]
    return node


def _rejects(stmt_json, proof_json) -> bool:
    st = statement_from_json(stmt_json)
    pr = proof_from_json(proof_json)
    return isinstance(pr, CheckFailure) or bool(check_proof(st, pr))


def _mutations(goal):
    """(kind, statement, proof) perturbations of one goal's certificate."""
    st, pr = goal["statement"], goal["proof"]
    for path, leaf in _leaves(pr):
        for part in ("terms", "eqs"):
            for i in range(len(leaf.get(part, []))):
                drop = copy.deepcopy(pr)
                del _at(drop, path)[part][i]
                yield "dropped term", st, drop
        if leaf.get("terms"):
            coef = copy.deepcopy(pr)
            t = _at(coef, path)["terms"][0]
            t["c"] = str(F(t["c"]) + F(1, 7))
            yield "one coefficient", st, coef
            sign = copy.deepcopy(pr)
            t = _at(sign, path)["terms"][0]
            t["c"] = str(-F(t["c"]))
            yield "one sign", st, sign
        if leaf.get("eqs"):
            sign = copy.deepcopy(pr)
            e = _at(sign, path)["eqs"][0]
            e["r"] = [[str(-F(c)), m] for c, m in e["r"]]
            yield "one sign (equation multiplier)", st, sign
        if "multiplier" in leaf:
            m = copy.deepcopy(pr)
            del _at(m, path)["multiplier"]["terms"][0]
            yield "dropped multiplier term", st, m
    # the strictness flag: every strict hypothesis weakened to >=, or a >= conclusion made >
    weak = copy.deepcopy(st)
    for clause in weak["hypotheses"]:
        for a in clause:
            a["rel"] = ">=" if a["rel"] == ">" else a["rel"]
    strict_leaf = any(leaf["proves"] == "false" or st["conclusion"][leaf["proves"]]["rel"] == ">"
                      for _, leaf in _leaves(pr))
    if strict_leaf and weak != st:      # (a sign split's strict case is the proof's own)
        yield "strictness of the hypotheses", weak, pr


def test_every_perturbation_of_every_certificate_is_rejected():
    counts: dict[str, int] = {}
    for lem_id, doc in certs.universal_certificates().items():
        for g_index, goal in enumerate(doc["goals"]):
            assert not _rejects(goal["statement"], goal["proof"]), (lem_id, g_index)
            for kind, st, pr in _mutations(goal):
                assert _rejects(st, pr), (lem_id, g_index, kind)
                counts[kind] = counts.get(kind, 0) + 1
    assert counts["dropped term"] > 100 and counts["one coefficient"] > 10
    assert counts["one sign"] > 10 and counts["strictness of the hypotheses"] >= 5


# ------------------------------------------------------------ in the bundle, without solvers
def test_the_audit_re_checks_the_certificates_without_solvers(tmp_path):
    from bundle_cases import copy_bundle, edit_json
    from rimmp_fm.certify.bundle.bundle import rehash
    out = copy_bundle("zigzag", tmp_path)
    res = rimmp_fm.audit(out, lemmas=False, solvers=())
    assert res.ok, res.lines()
    assert any("lemmas re-checked exactly by the trusted core" in c for c in res.checked)
    assert any("refuted by its exact counterexample" in c for c in res.checked)
    cert = out / "lemmas/R1-L2c_accel_step.cert.json"

    def bump(doc):      # one coefficient of the first term, +1
        leaf = doc["goals"][0]["proof"]
        while "cases" in leaf:
            leaf = leaf["cases"][0]
        leaf["terms"][0]["c"] = str(F(leaf["terms"][0]["c"]) + 1)
    edit_json(cert, bump)
    rehash(out)
    res = rimmp_fm.audit(out, lemmas=False, solvers=())
    assert not res.ok
    assert any(f.file == "lemmas/R1-L2c_accel_step.cert.json" and "does not check" in f.reason
               for f in res.failures)
    verdicts = {v.claim: v.verdict for v in res.verdicts}
    assert verdicts["braking invariant (robot R1)"] == "failed"
    assert verdicts["braking invariant (universal)"] == "certified"   # its own scope


def test_a_counterexample_that_misses_a_hypothesis_fails_the_audit(tmp_path):
    from bundle_cases import copy_bundle, edit_json
    from rimmp_fm.certify.bundle.bundle import rehash
    out = copy_bundle("relay", tmp_path)
    edit_json(out / "lemmas/universal-F3_brake_with_A.refutation.json",
              lambda d: d["refutation"]["values"].update(A="2"))      # A < B no longer holds
    rehash(out)
    res = rimmp_fm.audit(out, lemmas=False, solvers=())
    assert any(f.file == "lemmas/universal-F3_brake_with_A.refutation.json" for f in res.failures)


def test_the_audit_certifies_the_lemmas_with_the_solvers_uninstalled(tmp_path):
    """A fresh interpreter where z3 and cvc5 cannot be imported: the audit with
    --no-solvers still re-checks every certificate and passes."""
    import subprocess
    import sys
    from bundle_cases import CERTS
    code = ("import sys; sys.modules['z3'] = None; sys.modules['cvc5'] = None\n"
            "from rimmp_fm.cli.main import main\n"
            f"sys.exit(main(['audit', {str(CERTS / 'warehouse')!r}, '--no-solvers']))\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "lemmas re-checked exactly by the trusted core" in run.stdout
    assert "audit of" in run.stdout and "passed" in run.stdout


def test_an_identity_claimed_strict_is_rejected():
    """The strictness flag on a conclusion: p ≡ 0 proves p >= 0, never p > 0."""
    st = _stmt([], Atom(">", Poly()))
    assert [f.code for f in check_proof(st, Leaf(0, Sum()))] == ["cert-strict"]


def test_identities_are_decided_by_the_core_and_a_false_one_is_not():
    """L0, L2b and L6c have no certificate: the core expands both sides; an identity
    with one coefficient changed is refused."""
    from dataclasses import replace
    from rimmp_fm.check.brakingterm import eq
    ids = {lem.id for lem in braking_lemmas() if is_identity(lem)}
    assert ids == {"L0_seed_margin", "L2b_accel_identity", "L6c_dI_norm"}
    lem = {x.id: x for x in braking_lemmas()}["L2b_accel_identity"]
    lhs, rhs = lem.conclusion.args
    bad = replace(lem, conclusion=eq(lhs, rhs + 1))
    assert [f.code for f in identity_failures(bad)] == ["identity"]
    assert "L0_seed_margin" not in certs.universal_certificates()    # no 0 >= 0 certificate


# ------------------------------------------------------------ coincidences of parameters
_VALUES = [F(0), F(1, 2), F(1), F(4, 5), F(3, 10), F(2)]


def test_a_robot_with_a_equal_to_v_is_certified():
    """accel -1 .. 0.5 with moving_obstacles speed 0.5: A = V merges atoms."""
    for params in ({**R1, "V": F(1, 2)}, {**R1, "V": F(3, 10)}, {**R1, "A": F(3, 10)}):
        for lem in braking_lemmas(params, "robot R"):
            if not is_identity(lem):
                v = certs.check(lem, certs.certificate_for(lem))
                assert v.status == "certified", (params, lem.id, v.failures)


def test_robot_parameters_with_coincidences_are_certified():
    from hypothesis import given, settings, strategies as st
    pick = st.sampled_from(_VALUES)

    @settings(max_examples=15, deadline=None)
    @given(A=pick, B=st.sampled_from(_VALUES[1:]), eps=st.sampled_from(_VALUES[1:]), V=pick,
           Ds=pick)
    def prop(A, B, eps, V, Ds):
        params = {"A": A, "B": B, "eps": eps, "V": V, "Ds": Ds}
        for lem in braking_lemmas(params, "robot R"):
            if not is_identity(lem):
                v = certs.check(lem, certs.certificate_for(lem))
                assert v.status == "certified", (params, lem.id, v.failures)
    prop()


# ------------------------------------------------------------ lax reads, oversized files
def _audit_exit(out) -> tuple[int, str]:
    import contextlib
    import io
    from rimmp_fm.cli.main import main
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = main(["audit", str(out), "--no-solvers"])
    return code, buf.getvalue()


@pytest.mark.parametrize("edit", ["duplicate key", "float"])
def test_a_certificate_with_a_duplicate_key_or_a_float_is_malformed(tmp_path, edit):
    """The certificate goes through the strict reader: the bundle is malformed (exit 2),
    naming the file, as for every other file the reader refuses."""
    from bundle_cases import copy_bundle
    from rimmp_fm.certify.bundle.bundle import rehash
    out = copy_bundle("zigzag", tmp_path)
    cert = out / "lemmas/R1-L3_brake_step.cert.json"
    text = cert.read_text()
    if edit == "duplicate key":
        text = text.replace('"format":', '"lemma":"L3_brake_step","format":', 1)
    else:
        text = text.replace('"c":"1"', '"c":1.0', 1)
    assert text != cert.read_text()
    cert.write_text(text)
    rehash(out)
    code, printed = _audit_exit(out)
    assert code == 2 and "lemmas/R1-L3_brake_step.cert.json" in printed


def test_an_oversized_certificate_is_refused_before_it_is_checked(tmp_path):
    import time
    from bundle_cases import copy_bundle, edit_json
    from rimmp_fm.certify.bundle.bundle import rehash
    out = copy_bundle("zigzag", tmp_path)
    cert = out / "lemmas/R1-L3_brake_step.cert.json"

    def pad(doc):
        leaf = doc["goals"][0]["proof"]
        while "cases" in leaf:
            leaf = leaf["cases"][0]
        leaf["terms"] += [{"c": "0", "hyps": [[0, 0]]} for _ in range(12_000)]
    edit_json(cert, pad)
    rehash(out)
    t0 = time.process_time()
    code, printed = _audit_exit(out)
    assert code == 2 and "exceed the audit's limit" in printed
    assert time.process_time() - t0 < 30


def test_building_a_long_polynomial_is_linear_in_its_terms():
    """12,000 distinct terms: accumulated in place, not by 12,000 copies."""
    import time
    data = [["1", {"x": 1 + k % 40, "y": 1 + k // 40 % 40, "z": 1 + k // 1600}]
            for k in range(12_000)]
    t0 = time.process_time()
    p = poly_from_json(data, "p")
    assert len(p.terms) == 12_000 and time.process_time() - t0 < 10


def test_a_bundle_with_a_equal_to_v_passes_its_own_audit(tmp_path):
    """The new user's robot: accel -1 .. 0.5 with moving_obstacles speed 0.5 (A = V)."""
    text = (SPECS / "zigzag.rimmp").read_text()
    spec = rimmp_fm.load_spec(text)
    r = next(r for r in spec.robots if r.controllable)
    params, _ = robot_params(spec, r)
    a = float(params["A"])        # a decimal the spec language reads (checked below)
    if "moving_obstacles" in text:
        import re
        text = re.sub(r"moving_obstacles speed [0-9./]+", f"moving_obstacles speed {a}", text)
    else:
        text += f"\nmoving_obstacles speed {a}\n"
    spec = rimmp_fm.load_spec(text)
    params, _ = robot_params(spec, spec.robot(r.name))
    assert params["A"] == params["V"]
    res = rimmp_fm.certify(spec, tmp_path / "b")
    lemma = [c for c in res.claims if c["kind"] == "lemmas"]
    assert lemma and all(c["certified"] for c in lemma)
    audit = rimmp_fm.audit(res.path, lemmas=False, solvers=())
    assert not audit.failures, audit.lines()
