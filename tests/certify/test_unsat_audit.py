"""Every "no" of a bundle is certified by its unsat certificates, without solvers;
a tampered certificate fails its claim; a missing one falls back to two solvers."""
from __future__ import annotations

import json
import shutil

import pytest

import rimmp_fm
from bundle_cases import CERTS, copy_bundle, edit_json, strip_unsat
from rimmp_fm.certify.bundle.bundle import rehash


def _verdicts(res, claim="problem reach"):
    return {v.statement: (str(v.verdict), v.detail) for v in res.verdicts if v.claim == claim}


def test_zigzags_no_plan_below_10_is_certified_without_solvers():
    res = rimmp_fm.audit(CERTS / "zigzag", use_solvers=False)
    assert res.ok, res.lines()
    assert _verdicts(res)["no plan with K < 10"][0] == "certified"
    claim = next(c for c in res.claims if c["id"] == "problem reach")
    assert claim["unsat_certificates"] == [f"unsat/reach/k{k}.json" for k in range(10)]
    assert any("conflicting:" in line and "obstacle w1 (line" in line for line in res.checked)


def test_crowdeds_no_plan_within_k_max_is_certified_without_solvers():
    res = rimmp_fm.audit(CERTS / "crowded", use_solvers=False)
    assert res.exit_code == 0, res.lines()
    assert _verdicts(res, "problem fill")["no plan within K_max = 12"][0] == "certified"
    claim = next(c for c in res.claims if c["id"] == "problem fill")
    assert claim["kind"] == "no-plan" and claim["certified"] is True


def _tampered(tmp_path, edit, k=5):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / f"unsat/reach/k{k}.json", edit)
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1, res.lines()
    assert _verdicts(res)["no plan with K < 10"][0] == "failed"
    bad = [f for f in res.failures if f.claim == "problem reach"]
    assert bad and bad[0].file == f"unsat/reach/k{k}.json"
    return bad[0].reason


def test_a_tampered_multiplier_fails_the_claim(tmp_path):
    def edit(c):
        lemma = next(l for l in c["lemmas"] if len(l[1]) > 1)
        lemma[2][-1] = "99"
    assert "Farkas" in _tampered(tmp_path, edit)


def test_a_removed_hint_fails_the_claim(tmp_path):
    def edit(c):
        next(s for s in c["steps"] if len(s[2]) > 1)[2].pop(0)
    assert "step" in _tampered(tmp_path, edit)


def test_the_certificate_of_k_minus_2_for_k_minus_1_fails_the_claim(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    shutil.copy(b / "unsat/reach/k7.json", b / "unsat/reach/k8.json")
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any(f.claim == "problem reach" and "not this one" in f.reason for f in res.failures)


def test_a_missing_certificate_list_falls_back_to_two_solvers_and_says_so(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.ok, res.lines()
    assert _verdicts(res)["no plan with K < 10"][0] == "not re-checked"
    assert any("falls back to two solvers" in line for line in res.notes)
    # a fall-back is a note, never a passed check: not in "checked", not printed "ok"
    assert not any("falls back" in line for line in res.checked)
    assert [ln for ln in res.lines() if "falls back" in ln][0].startswith("  note  ")


def test_a_certificate_beyond_the_limits_makes_the_bundle_malformed():
    from rimmp_fm.check.limits import AuditLimits
    res = rimmp_fm.audit(CERTS / "zigzag", use_solvers=False, limits=AuditLimits(unsat_lemmas=1))
    assert res.exit_code == 2
    assert "unsat-certificate lemmas exceeds the audit's limit of 1" in res.failures[0].reason


def test_the_producer_writes_no_certificate_beyond_the_limits(tmp_path, monkeypatch):
    import dataclasses
    from rimmp_fm import load_spec
    from rimmp_fm.certify.bundle import unsatcerts
    from rimmp_fm.check import limits, unsat
    monkeypatch.setattr(unsat, "LIMITS", dataclasses.replace(limits.LIMITS, unsat_steps=1))
    monkeypatch.setattr(unsat.check_size, "__defaults__",
                        (dataclasses.replace(limits.LIMITS, unsat_steps=1), None))
    spec = load_spec(CERTS / "zigzag" / "spec.rimmp")
    assert unsatcerts.write_unsat_certificates(tmp_path, spec, 8, "reach", problem="reach") == ()
    assert not (tmp_path / "unsat").exists()


def test_unsat_certificates_on_a_claim_with_no_no_plan_part_are_refused(tmp_path):
    """A plan claim that is not 'shortest' says no "no plan with K < n": certificates
    listed on it would be checked by nothing and still print "certified"."""
    import json
    from rimmp_fm.check.claims import claim_from_json
    d = json.loads((CERTS / "zigzag" / "manifest.json").read_text())["claims"][0]
    assert d["unsat_certificates"]
    d = dict(d, shortest=False)
    try:
        claim_from_json(d)
    except ValueError as e:
        assert "unsat certificates" in str(e)
    else:
        raise AssertionError("accepted")
