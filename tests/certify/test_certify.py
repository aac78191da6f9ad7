"""``certify`` and ``rimmp-check SPEC --out`` / ``rimmp-check audit``: bundle layout,
claims and their evidence, reproducibility, exit codes."""
import json

import pytest

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import bundle_files
from rimmp_fm.cli.main import main

from bundle_cases import CERTS, SPECS, copy_bundle, strip_unsat

NO_PLAN = """\
spec far
workspace box(0, 0, 20, 4)
obstacle wall box(9, 0, 10, 3)
robot Rb controllable {
  radius 0.25  accel -1 .. 0.5  speed 0 .. 1  delay 0.1
  start (1, 1, 0)
}
task go for Rb { action move { } }
problem cross for Rb using go {
  goal px >= 15
  horizon 1
}
"""


def test_the_zigzag_bundle_layout_and_its_claims(tmp_path, built_bundle):
    res = built_bundle(SPECS / "zigzag.rimmp", tmp_path, jobs=2)
    out = res.path
    files = bundle_files(out)
    assert {"spec.rimmp", "plans/reach.json", "README.txt", "lemmas/results.json"} <= set(files)
    assert {"lemmas/universal-L2c_accel_step.smt2", "lemmas/R1-L3_brake_step.smt2"} <= set(files)
    assert (out / "timings.json").is_file() and "timings.json" not in res.manifest["files"]
    assert (out / "spec.rimmp").read_text() == (SPECS / "zigzag.rimmp").read_text()
    plan = json.loads((out / "plans/reach.json").read_text())
    assert plan["k"] == 10 and len(plan["states"]) == 11 and "seconds" not in json.dumps(plan)
    kinds = {c["id"]: (c["kind"], c["certified"], c.get("evidence")) for c in res.claims}
    assert kinds["problem reach"] == ("plan", True, "checked")
    reach = next(c for c in res.claims if c["id"] == "problem reach")
    # "no shorter plan" certified by its unsat certificates: no second solver was run
    assert reach["shorter_evidence"] == "checked" and reach["shortest"] is True
    assert list(reach["answers"]) == ["z3"] and "confirmed_by" not in reach
    assert [c["id"] for c in res.claims].count("problem reach") == 1
    assert kinds["braking invariant (universal)"] == ("lemmas", True, "checked")
    assert kinds["braking invariant (robot R1)"] == ("lemmas", True, "checked")
    lemma_claim = next(c for c in res.claims if c["id"] == "braking invariant (robot R1)")
    assert lemma_claim["confirmed_by"] == [] and lemma_claim["confirmed"] == "not confirmed"
    universal = next(c for c in res.claims if c["id"] == "braking invariant (universal)")
    assert universal["confirmed_by"] == ["z3", "cvc5"] and universal["confirmed"] == "at release"
    assert "lemmas/R1-L2c_accel_step.cert.json" in lemma_claim["files"]
    assert "lemmas/universal-F3_brake_with_A.refutation.json" in files
    assert res.exit_code == 0
    readme = (out / "README.txt").read_text()
    assert "CERTIFIED" in readme and "problem reach: plan K=10" in readme
    assert "recorded, not machine-checked" in readme
    results = json.loads((out / "lemmas/results.json").read_text())
    assert all(s["status"] == "recorded, not machine-checked" for s in results["recorded_steps"])
    assert results["scopes"] == {"universal": "discharged", "robot R1": "not confirmed"}


def test_certifying_twice_gives_the_same_signed_bundle(tmp_path, built_bundle):
    a = built_bundle(SPECS / "zigzag.rimmp", tmp_path, jobs=2)   # built once per session
    b = rimmp_fm.certify(SPECS / "zigzag.rimmp", tmp_path / "b", jobs=2)
    assert a.manifest == b.manifest
    # and the committed bundle is the current one (same tool, same solvers)
    committed = json.loads((CERTS / "zigzag" / "manifest.json").read_text())
    if committed.get("versions") == a.manifest.get("versions"):
        assert committed == a.manifest


def test_no_plan_is_certified_by_one_unsat_certificate_per_k(tmp_path):
    res = rimmp_fm.certify(NO_PLAN, tmp_path / "far", jobs=2)
    claim = next(c for c in res.claims if c["id"] == "problem cross")
    assert claim["kind"] == "no-plan" and claim["claim"] == "no plan within K_max = 1"
    assert claim["certified"] is True and "unsat certificate" in claim["reason"]
    assert claim["unsat_certificates"] == ["unsat/cross/k0.json", "unsat/cross/k1.json"]
    assert claim["answers"] == {"z3": ["unsat", "unsat"]}     # certified: cvc5 not needed
    assert claim["statement_by"] == "certified by unsat certificates"
    assert res.exit_code == 1
    plan = json.loads((res.path / "plans/cross.json").read_text())
    assert plan["status"] == "unsat" and plan["blame"] and plan["blame"][0]["file"] == "spec.rimmp"
    audit = rimmp_fm.audit(res.path, lemmas=False)
    assert audit.ok, audit.lines()


def test_without_confirmation_an_unsat_claim_is_certified_by_its_certificates(tmp_path):
    res = rimmp_fm.certify(NO_PLAN, tmp_path / "far", confirm=None, jobs=2)
    claim = next(c for c in res.claims if c["id"] == "problem cross")
    assert claim["evidence"] == "checked" and "confirmed_by" not in claim
    # the certificates do not depend on a second solver
    audit = rimmp_fm.audit(res.path, lemmas=False)
    assert audit.ok and any(v.claim == "problem cross" and v.verdict == "certified"
                            for v in audit.verdicts)
    assert "CERTIFIED" in (res.path / "README.txt").read_text()


def test_a_foreign_directory_is_never_overwritten(tmp_path):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep me")
    with pytest.raises(rimmp_fm.RimmpError, match="refusing to overwrite"):
        rimmp_fm.certify(SPECS / "relay.rimmp", tmp_path / "mine")
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep me"


# ------------------------------------------------------------ CLI
def test_check_writes_the_bundle_and_prints_what_is_certified(tmp_path, capsys):
    out = tmp_path / "relay"
    assert main([str(SPECS / "relay.rimmp"), "--out", str(out), "--quiet", "--jobs", "2"]) == 0
    text = capsys.readouterr().out
    assert "mission: realizable -- certified" in text
    assert "braking invariant (universal)" in text and "confirmed by z3 and cvc5" in text
    assert f"rimmp-check audit {out}" in text
    assert (out / "manifest.json").is_file()
    # a generous budget: on a loaded machine the default 15 s could leave a re-run
    # unfinished, which is exit 3 (not fully checked)
    assert main(["audit", str(out), "--jobs", "2", "--solver-budget", "600"]) == 0
    assert "passed" in capsys.readouterr().out


def test_check_defaults_to_out_spec_name_and_reports_unrealizable(tmp_path, capsys,
                                                                  monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main([str(SPECS / "tug.rimmp"), "--json", "--jobs", "2"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["certificate"]["path"] == "out/tug" and data["exit_code"] == 1
    assert (tmp_path / "out" / "tug" / "counter_strategy.json").is_file()


def test_audit_exit_codes(tmp_path, capsys):
    b = copy_bundle("zigzag", tmp_path)
    assert main(["audit", str(b), "--no-lemmas", "--solver-budget", "600"]) == 0
    # "no shorter plan" is certified by its unsat certificates: fully checked, no solver
    assert main(["audit", str(b), "--no-solvers"]) == 0
    assert "NOT FULLY CHECKED" not in capsys.readouterr().out
    bare = copy_bundle("zigzag", tmp_path / "bare")
    strip_unsat(bare)           # without certificates it rests on a re-run: not re-checked
    assert main(["audit", str(bare), "--no-solvers"]) == 3
    assert "NOT FULLY CHECKED" in capsys.readouterr().out
    (b / "plans/reach.json").write_text("{}")
    assert main(["audit", str(b), "--no-lemmas", "--quiet"]) == 1
    assert "plans/reach.json: sha256 differs" in capsys.readouterr().out
    (b / "manifest.json").write_text("[")
    assert main(["audit", str(b), "--no-lemmas"]) == 2
    assert main(["audit", str(tmp_path / "nowhere")]) == 2
    capsys.readouterr()
    assert main(["audit", str(b), "--json", "--no-lemmas"]) == 2
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "malformed" and data["failures"][0]["file"] == "manifest.json"


def test_undischarged_lemmas_are_reported_as_such(tmp_path):
    """With --confirm-lemmas, a solver that gives no answer (here: killed at once) leaves
    the lemmas unknown for the solvers: the bundle says so; the lemma set is still
    certified by the trusted core (exit 0), so the audit asks no solver about it."""
    res = rimmp_fm.certify(SPECS / "relay.rimmp", tmp_path / "r", lemma_timeout=1e-3,
                           confirm_lemmas=True)
    claim = next(c for c in res.claims if c["id"] == "braking invariant (universal)")
    assert claim["status"] == "unknown" and "not discharged" in claim["reason"]
    assert claim["certified"] is True and claim["evidence"] == "checked"
    assert res.exit_code == 0
    readme = (res.path / "README.txt").read_text()
    assert "unknown    lemmas/universal-L1_margin.smt2" in readme
    audit = rimmp_fm.audit(res.path, jobs=2)
    assert audit.ok and any("no lemma set needs a solver" in c for c in audit.notes)


def test_lemma_claims_say_which_confirmation_was_done(tmp_path):
    """Without --confirm-lemmas the universal lemmas carry the release's confirmation and
    a robot's lemmas none; with it, both are confirmed now."""
    res = rimmp_fm.certify(SPECS / "zigzag.rimmp", tmp_path / "z")
    by_id = {c["id"]: c for c in res.claims}
    assert by_id["braking invariant (universal)"]["statement_by"] == \
        "certified by the trusted core; confirmed by z3 and cvc5 at release"
    assert by_id["braking invariant (robot R1)"]["statement_by"] == \
        "certified by the trusted core; not confirmed by a solver"
    assert res.exit_code == 0 and rimmp_fm.audit(res.path, lemmas=False, solvers=()).ok
    now = rimmp_fm.certify(SPECS / "zigzag.rimmp", tmp_path / "n", confirm_lemmas=True)
    assert {c["statement_by"] for c in now.claims if c["kind"] == "lemmas"} == \
        {"certified by the trusted core; confirmed by z3 and cvc5 now"}
