"""``certify`` certifies a "no plan" first and confirms with a second solver only what
got no unsat certificate; each claim says which was done, and the audit agrees."""
from __future__ import annotations

import json

import pytest

import rimmp_fm
from rimmp_fm.check.claims import NoCertificate, ProblemClaim, claim_from_json
from rimmp_fm.solvers import registry
from rimmp_fm.status import SolverStatus
from rimmp_fm.tmp.unsatcert import Proved

from test_certify import NO_PLAN

U, S = SolverStatus.UNSAT, SolverStatus.SAT


def _claim(res, cid="problem cross") -> dict:
    return next(c for c in res.claims if c["id"] == cid)


def _verdicts(audit, cid="problem cross") -> dict:
    return {v.statement: (str(v.verdict), v.detail) for v in audit.verdicts if v.claim == cid}


class _Answers:
    """A certifying producer that answers ``status`` without a certificate."""

    def __init__(self, status: str):
        self.status = status

    def prove(self, q, timeout=None):
        return Proved(self.status)


class _Stale:
    """The real producer, except that every K gets the certificate of K = 0."""

    def __init__(self, real):
        self.real, self.first = real, None

    def prove(self, q, timeout=None):
        got = self.real.prove(q, timeout)
        if self.first is None:
            self.first = got.certificate
        return Proved("unsat", self.first)


def test_a_certified_no_plan_runs_no_second_solver(tmp_path):
    res = rimmp_fm.certify(NO_PLAN, tmp_path / "far", jobs=1)
    c = _claim(res)
    assert c["certified"] is True and c["evidence"] == "checked"
    assert c["answers"] == {"z3": ["unsat", "unsat"]}          # cvc5 was not asked
    assert c["statement_by"] == "certified by unsat certificates"
    assert "confirmed_by" not in c and "no_certificate" not in c
    assert c["unsat_certificates"] == ["unsat/cross/k0.json", "unsat/cross/k1.json"]
    assert "certified by unsat certificates" in "\n".join(res.lines())
    audit = rimmp_fm.audit(res.path, lemmas=False)
    assert audit.ok, audit.lines()
    assert _verdicts(audit)["no plan within K_max = 1"][0] == "certified"


@pytest.mark.parametrize("status,cause", [("unknown", NoCertificate.NOT_FOUND),
                                          ("sat", NoCertificate.SATISFIABLE)])
def test_a_no_plan_without_a_certificate_is_confirmed_and_never_called_certified(
        tmp_path, monkeypatch, status, cause):
    monkeypatch.setattr(registry, "open_prover", lambda *a, **k: _Answers(status))
    res = rimmp_fm.certify(NO_PLAN, tmp_path / "far", jobs=1)
    c = _claim(res)
    assert c["certified"] is False and c["evidence"] == "two solvers"
    assert c["answers"] == {"z3": ["unsat", "unsat"], "cvc5": ["unsat", "unsat"]}
    assert c["statement_by"] == "confirmed by z3 and cvc5"
    assert c["no_certificate"] == {"k": 0, "cause": str(cause)}
    assert "not certified: no unsat certificate at K = 0" in c["reason"]
    assert "unsat_certificates" not in c and not (res.path / "unsat").exists()
    line = next(ln for ln in res.lines() if "problem cross" in ln)
    assert line.endswith("-- confirmed by z3 and cvc5") and "certified" not in line.split("--")[1]
    readme = (res.path / "README.txt").read_text()
    certified = readme.split("CONFIRMED BY TWO SOLVERS")[0]
    assert "problem cross" not in certified
    assert "problem cross: no plan within K_max = 1 (confirmed by z3 and cvc5)" in readme
    assert claim_from_json(c).certified is False
    audit = rimmp_fm.audit(res.path, lemmas=False)
    assert audit.ok, audit.lines()
    verdict, detail = _verdicts(audit)["no plan within K_max = 1"]
    assert verdict == "confirmed" and detail.startswith("not certified")
    # a fall-back is a note, never a passed check
    assert any("the bundle says: none at K = 0" in line and "never certify" in line
               for line in audit.notes)
    assert not any("the bundle says: none at K = 0" in line for line in audit.checked)


def test_a_certificate_the_core_rejects_is_not_written_and_the_claim_is_confirmed(
        tmp_path, monkeypatch):
    real = registry.open_prover
    monkeypatch.setattr(registry, "open_prover", lambda *a, **k: _Stale(real(*a, **k)))
    res = rimmp_fm.certify(NO_PLAN, tmp_path / "far", jobs=1)
    c = _claim(res)
    assert c["no_certificate"] == {"k": 1, "cause": "rejected"}
    assert c["certified"] is False and c["statement_by"] == "confirmed by z3 and cvc5"
    assert not (res.path / "unsat").exists()           # all or nothing: k0 is not kept
    audit = rimmp_fm.audit(res.path, lemmas=False)
    assert audit.ok and _verdicts(audit)["no plan within K_max = 1"][0] == "confirmed"


def test_without_a_certificate_and_without_solvers_the_audit_does_not_confirm(
        tmp_path, monkeypatch):
    monkeypatch.setattr(registry, "open_prover", lambda *a, **k: _Answers("unknown"))
    res = rimmp_fm.certify(NO_PLAN, tmp_path / "far", jobs=1)
    audit = rimmp_fm.audit(res.path, use_solvers=False)
    assert audit.exit_code == 3
    assert _verdicts(audit)["no plan within K_max = 1"][0] == "not re-checked"


def test_a_claim_says_certified_only_with_its_certificates():
    own = (("z3", (U, U, U, S)),)
    certs = tuple(f"unsat/reach/k{k}.json" for k in range(3))
    with_certs = ProblemClaim("reach", S, 3, 5, True, own, certs).to_json()
    assert with_certs["shorter_evidence"] == "checked"
    bare = ProblemClaim("reach", S, 3, 5, True, own, (), (2, NoCertificate.NOT_FOUND))
    d = bare.to_json()
    assert d["shorter_evidence"] == "one solver" and "statement_by" not in d
    # a forger's "checked" on the claim without its certificates: not what its facts give
    with pytest.raises(ValueError, match="not what its facts give"):
        claim_from_json(dict(d, shorter_evidence="checked"))
    with pytest.raises(ValueError, match="not what its facts give"):
        claim_from_json(dict(d, statement_by="certified by unsat certificates"))
    assert claim_from_json(json.loads(json.dumps(d))) == bare


def test_no_certificate_is_refused_beside_certificates_or_beyond_the_bound():
    own = (("z3", (U, U, U, S)),)
    certs = tuple(f"unsat/reach/k{k}.json" for k in range(3))
    d = ProblemClaim("reach", S, 3, 5, True, own, certs).to_json()
    with pytest.raises(ValueError, match="no_certificate"):
        claim_from_json(dict(d, no_certificate={"k": 0, "cause": "not found"}))
    bare = ProblemClaim("reach", S, 3, 5, True, own).to_json()
    with pytest.raises(ValueError, match="no_certificate"):
        claim_from_json(dict(bare, no_certificate={"k": 3, "cause": "not found"}))
    with pytest.raises(ValueError):
        claim_from_json(dict(bare, no_certificate={"k": 0, "cause": "trust me"}))


def test_a_claim_both_certified_and_confirmed_keeps_the_form_of_earlier_bundles():
    certs = tuple(f"unsat/reach/k{k}.json" for k in range(3))
    two = (("z3", (U, U, U, S)), ("cvc5", (U, U, U)))
    d = ProblemClaim("reach", S, 3, 5, True, two, certs).to_json()
    assert d["certified"] is True and d["shorter_evidence"] == "two solvers"
    assert d["confirmed_by"] == ["z3", "cvc5"]
    assert d["statement_by"] == "certified by unsat certificates; confirmed by z3 and cvc5"


def test_a_bundle_made_when_cvc5_ran_beside_the_certificates_still_audits(tmp_path):
    """Bundles written before the certificates came first carry cvc5's answers too:
    they are still exactly what their facts give, and still certified."""
    from bundle_cases import copy_bundle, edit_json, rewrite_readme
    from rimmp_fm.certify.bundle.bundle import rehash
    b = copy_bundle("zigzag", tmp_path)

    def with_cvc5(m):
        i = next(i for i, c in enumerate(m["claims"]) if c["id"] == "problem reach")
        c = claim_from_json(m["claims"][i])
        answers = c.answers + (("cvc5", (U,) * 10),)
        m["claims"][i] = ProblemClaim(c.problem, c.status, c.k, c.k_max, c.shortest, answers,
                                      c.unsat_certificates).to_json()
    edit_json(b / "manifest.json", with_cvc5)
    rewrite_readme(b)
    rehash(b)
    audit = rimmp_fm.audit(b, use_solvers=False)
    assert audit.exit_code == 0, audit.lines()
    assert _verdicts(audit, "problem reach")["no plan with K < 10"][0] == "certified"
    claim = next(c for c in audit.claims if c["id"] == "problem reach")
    assert claim["shorter_evidence"] == "two solvers"
