"""Every attack of a hostile (or careless) bundle author that the audit once let
pass is rejected now: exit 1 (a claim fails) or 2 (malformed input), with a
reason that names the file (and the claim)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from fractions import Fraction

import pytest

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import rehash
from rimmp_fm.check.claims import ProblemClaim
from rimmp_fm.status import SolverStatus

from bundle_cases import CERTS, ROOT, SPECS, copy_bundle, edit_json, reasons, strip_unsat
from bundle_cases import failed_on as _failed_on
from bundle_cases import rewrite_readme as _rewrite_readme
from bundle_cases import warehouse_h2


def _audit(b, **kw):
    kw.setdefault("use_solvers", False)
    return rimmp_fm.audit(b, **kw)


# ------------------------------------------------------------ claims
def test_a_duplicate_mission_claim_is_rejected(tmp_path):
    b = copy_bundle("tug", tmp_path)

    def forge(m):
        mission = next(c for c in m["claims"] if c["id"] == "mission")
        fake = {"id": "mission", "kind": "mission", "files": ["strategy.json"],
                "claim": "realizable", "status": "realizable", "computed_moves": False,
                "certified": True, "evidence": "checked", "how": mission["how"]}
        mission.update(kind="unknown")
        m["claims"].insert(1, fake)
    edit_json(b / "manifest.json", forge)
    (b / "counter_strategy.json").unlink()
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert any("a second claim with this id" in f.reason for f in _failed_on(res, "manifest.json",
                                                                            "mission"))


@pytest.mark.parametrize("kind,field,value,claim", [
    # the braking lemmas are certified by their polynomial certificates: a bundle may
    # not say less or other than its facts give either
    ("lemmas", "certified", False, "braking invariant (universal)"),
    ("lemmas", "evidence", "two solvers", "braking invariant (universal)"),
    # "no shorter plan" is certified by its unsat certificates: it may not say it was
    # confirmed by two solvers when only one answered
    ("plan", "shorter_evidence", "two solvers", "problem reach"),
    ("plan", "statement_by", "certified by unsat certificates; confirmed by z3 and cvc5",
     "problem reach"),
])
def test_a_certified_flag_the_evidence_does_not_allow_is_rejected(tmp_path, kind, field, value,
                                                                   claim):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json", lambda m: next(
        c for c in m["claims"] if c["kind"] == kind).update({field: value}))
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert any("is not what its facts give" in f.reason
               for f in _failed_on(res, "manifest.json", claim))


def test_an_extra_claim_for_an_unknown_problem_is_rejected(tmp_path):
    b = copy_bundle("zigzag", tmp_path)

    def add(m):
        certs = [f.replace("/reach/", "/elsewhere/")
                 for f in m["claims"][0].get("unsat_certificates", [])]
        c = dict(m["claims"][0], id="problem elsewhere", problem="elsewhere",
                 files=["plans/elsewhere.json"] + certs, unsat_certificates=certs)
        m["claims"].append(c)
    edit_json(b / "manifest.json", add)
    rehash(b)
    res = _audit(b)
    assert any("not a claim this spec has" in f.reason
               for f in _failed_on(res, "manifest.json", "problem elsewhere"))


def test_an_unknown_claim_kind_is_rejected(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json", lambda m: m["claims"][0].update(kind="proof"))
    rehash(b)
    res = _audit(b)
    assert any("unknown kind 'proof'" in f.reason
               for f in _failed_on(res, "manifest.json", "problem reach"))


# ------------------------------------------------------------ bounds
def test_a_plan_beyond_the_problems_horizon_is_rejected(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    spec = b / "spec.rimmp"
    spec.write_text(spec.read_text().replace("horizon 20", "horizon 9"))
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert any("K=10 exceeds the problem's horizon (9)" in f.reason
               for f in _failed_on(res, "plans/reach.json", "problem reach"))
    assert not any(v.verdict == "certified" for v in res.verdicts if v.claim == "problem reach")


def test_a_plan_padded_beyond_the_horizon_is_rejected(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    plan_file = b / "plans/reach.json"
    d = json.loads(plan_file.read_text())
    k = d["k"] + 11                                       # K = 21 under horizon 20
    d["actions"] += ["move"] * 11
    d["waypoints"] += [d["waypoints"][-1]] * 11
    d["tunnels"] += [d["tunnels"][-1]] * 11
    d["states"] += [d["states"][-1]] * 11
    d["k"] = k
    d["k_max"] = k
    d["horizons"] = [{"k": i, "status": "unsat"} for i in range(k)] + [{"k": k, "status": "sat"}]
    plan_file.write_text(json.dumps(d))
    claim = ProblemClaim("reach", SolverStatus.SAT, k, k, False,
                         (("z3", tuple(SolverStatus(h["status"]) for h in d["horizons"])),))
    edit_json(b / "manifest.json", lambda m: m["claims"].__setitem__(0, claim.to_json()))
    _rewrite_readme(b)
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert any("K=21 exceeds the problem's horizon (20)" in f.reason
               for f in _failed_on(res, "plans/reach.json", "problem reach"))


def test_mission_moves_beyond_the_missions_horizon_are_rejected(tmp_path):
    b = copy_bundle("warehouse", tmp_path)
    spec = b / "spec.rimmp"
    spec.write_text(spec.read_text().replace("horizon 12", "horizon 2"))
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    found = [f.reason for f in _failed_on(res, "strategy.json", "mission")]
    assert any("exceeds the mission's horizon (2)" in r for r in found)


# ------------------------------------------------------------ lemmas
TRIVIAL = "(declare-fun x () Real)(push 1)(check-sat)(pop 1)(assert false)(check-sat)\n"


def test_trivial_lemmas_under_another_tool_version_are_rejected(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "manifest.json", lambda m: m.update(tool_version="0.1.1"))
    for p in (b / "lemmas").glob("*.smt2"):
        p.write_text(TRIVIAL)
    _rewrite_readme(b)
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    lemma_files = {p.relative_to(b).as_posix() for p in (b / "lemmas").glob("*.smt2")}
    rejected = {f.file for f in res.failures if "differs from the statement" in f.reason}
    assert rejected == lemma_files


@pytest.mark.parametrize("version", [1, 99, "2", None, True])
def test_a_format_version_this_auditor_cannot_read_is_malformed(tmp_path, version):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "manifest.json", lambda m: m.update(format_version=version))
    res = _audit(b)
    assert res.status == "malformed" and res.exit_code == 2
    assert res.failures[0].file == "manifest.json" and "format_version" in res.failures[0].reason


# ------------------------------------------------------------ unsat claims
def _forge_no_plan(b):
    record = {"status": "unsat", "k": None, "backend": "z3", "actions": [], "waypoints": [],
              "tunnels": [], "horizons": [{"k": i, "status": "unsat"} for i in range(21)],
              "task": "go", "problem": "reach", "shortest": False, "k_max": 20, "states": []}
    (b / "plans/reach.json").write_text(json.dumps(record))
    claim = ProblemClaim("reach", SolverStatus.UNSAT, None, 20, False,
                         (("z3", (SolverStatus.UNSAT,) * 21), ("cvc5", (SolverStatus.UNSAT,) * 21)))
    edit_json(b / "manifest.json", lambda m: m["claims"].__setitem__(0, claim.to_json()))
    _rewrite_readme(b)
    rehash(b)


def test_a_forged_no_plan_claim_is_refuted_by_the_re_run(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    _forge_no_plan(b)
    res = rimmp_fm.audit(b, lemmas=False, rerun_timeout=300.0)
    assert res.exit_code == 1
    found = _failed_on(res, "plans/reach.json", "problem reach")
    assert [f.reason for f in found] == ["'no plan within K_max = 20' is not confirmed on "
                                         "re-run: z3 finds a plan at K = 10"]
    assert {str(v.verdict) for v in res.verdicts if v.claim == "problem reach"} == {"failed"}


def test_without_solvers_an_unsat_claim_is_not_re_checked_never_confirmed(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    _forge_no_plan(b)
    res = _audit(b)
    verdicts = {v.statement: str(v.verdict) for v in res.verdicts if v.claim == "problem reach"}
    assert verdicts == {"no plan within K_max = 20": "not re-checked"}
    assert "NOT RE-CHECKED" in "\n".join(res.lines())


# ------------------------------------------------------------ strict input
def test_a_huge_exponent_in_a_waypoint_is_refused_at_once(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "plans/reach.json", lambda d: d["waypoints"][1].__setitem__(0, "1e1000000000"))
    rehash(b)
    # in a subprocess with a deadline: 10^(10^9) would never finish
    probe = ("import rimmp_fm, sys; r = rimmp_fm.audit(sys.argv[1], use_solvers=False); "
             "print(r.status, r.failures[0].file, r.failures[0].reason)")
    out = subprocess.run([sys.executable, "-c", probe, str(b)], capture_output=True, text=True,
                         timeout=120, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    status, file, reason = out.stdout.split(" ", 2)
    assert status == "malformed" and file == "plans/reach.json" and "exponent" in reason


def test_json_floats_are_refused(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    p = b / "plans/reach.json"
    x, y = json.loads(p.read_text())["waypoints"][1]       # an exact rational, e.g. "41/16"
    near = repr(float(Fraction(x))) + "00000000001"         # a float that reads as about x
    p.write_text(p.read_text().replace(f'["{x}", "{y}"]', f'[{near}, "{y}"]', 1))
    assert near in p.read_text()
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 2 and res.failures[0].file == "plans/reach.json"
    assert "not an integer" in res.failures[0].reason


@pytest.mark.parametrize("file", ["manifest.json", "plans/reach.json"])
def test_duplicate_json_keys_are_refused(tmp_path, file):
    b = copy_bundle("zigzag", tmp_path)
    if file != "manifest.json":
        p = b / file
        p.write_text(p.read_text().replace('"k": 10,', '"k": 10, "k": 9,', 1))
        rehash(b)
    else:
        p = b / file
        p.write_text(p.read_text().replace('"spec": "zigzag",', '"spec": "zigzag", "spec": "x",', 1))
    res = _audit(b)
    assert res.exit_code == 2 and res.failures[0].file == file
    assert "duplicate key" in res.failures[0].reason


def test_a_big_sparse_listed_file_is_refused_without_reading_it(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    big = b / "plans/big.json"
    with open(big, "wb") as fh:
        fh.truncate(1 << 30)                 # 1 GiB, sparse: nothing is written
    edit_json(b / "manifest.json", lambda m: m["files"].update({"plans/big.json": "0" * 64}))
    res = _audit(b)
    assert res.exit_code == 2
    assert res.failures[0].file in ("plans/big.json", ".")


def test_a_symbolic_link_in_the_bundle_is_refused(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    os.symlink(b / "spec.rimmp", b / "plans" / "link.json")
    res = _audit(b)
    assert res.exit_code == 2 and res.failures[0].file == "plans/link.json"
    assert "symbolic link" in res.failures[0].reason


def test_a_bundle_cannot_exempt_its_own_files_from_signing(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json", lambda m: m.update(unsigned=["timings.json", "README.txt"]))
    res = _audit(b)
    assert res.exit_code == 2 and "cannot exempt" in res.failures[0].reason


# ------------------------------------------------------------ free text
def test_a_rewritten_readme_is_rejected(tmp_path):
    b = copy_bundle("tug", tmp_path)
    p = b / "README.txt"
    p.write_text(p.read_text().replace("unrealizable", "REALIZABLE, certified"))
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert [f.file for f in res.failures] == ["README.txt"]


def test_a_rewritten_claim_text_is_rejected(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "manifest.json", lambda m: next(
        c for c in m["claims"] if c["kind"] == "lemmas").update(
            claim="passive safety proved end to end"))
    _rewrite_readme(b)
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert any("differs in: claim" in f.reason
               for f in _failed_on(res, "manifest.json", "braking invariant (universal)"))


def test_recorded_steps_claimed_machine_checked_are_rejected(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "lemmas/results.json", lambda r: [
        s.update(status="machine-checked (KeYmaera X)") for s in r["recorded_steps"]])
    _rewrite_readme(b)
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert any("'recorded_steps' is not what rimmp-fm derives" in f.reason
               for f in _failed_on(res, "lemmas/results.json"))


# ------------------------------------------------------------ reviewer options
def test_audit_against_the_reviewers_own_spec(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    assert _audit(b, spec_file=SPECS / "zigzag.rimmp").ok
    mine = tmp_path / "mine.rimmp"
    mine.write_bytes((SPECS / "zigzag.rimmp").read_bytes() + b"\n")
    res = _audit(b, spec_file=mine)
    assert res.exit_code == 1
    assert any("not the text of the reviewer's spec" in f.reason
               for f in _failed_on(res, "spec.rimmp"))
    missing = _audit(b, spec_file=tmp_path / "nowhere.rimmp")
    assert missing.exit_code == 2 and "unreadable" in missing.failures[0].reason


def test_the_cli_prints_the_manifest_sha256_first(tmp_path, capsys):
    from rimmp_fm.cli.main import main
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)      # without its unsat certificates "no shorter plan" needs a re-run
    digest = __import__("hashlib").sha256((b / "manifest.json").read_bytes()).hexdigest()
    # "no shorter plan" is not re-run without solvers: not fully checked, exit 3
    assert main(["audit", str(b), "--no-solvers"]) == 3
    text = capsys.readouterr().out
    assert text.splitlines()[0].startswith(f"manifest sha256 {digest}")
    assert "NOT FULLY CHECKED" in text.splitlines()[1]
    assert "NOT RE-CHECKED" in text and "CERTIFIED" in text
    assert main(["audit", str(b), "--no-solvers", "--json"]) == 3
    data = json.loads(capsys.readouterr().out)
    assert next(iter(data)) == "manifest_sha256" and data["manifest_sha256"] == digest
    assert data["fully_checked"] is False and data["exit_code"] == 3
    assert main(["audit", str(b), "--no-solvers", "--spec", str(SPECS / "tug.rimmp")]) == 1


# ------------------------------------------------------------ an honest unrealizable bundle


def test_an_honest_unrealizable_bundle_over_computed_moves_passes_its_own_audit(tmp_path,
                                                                               built_bundle):
    res = warehouse_h2(built_bundle, tmp_path)
    mission = next(c for c in res.claims if c["id"] == "mission")
    assert mission["status"] == "unrealizable" and mission["certified"] is False
    assert mission["refuted_pairs"] > 0 and "refuted.json" in mission["files"]
    pairs = json.loads((res.path / "refuted.json").read_text())["pairs"]
    assert len(pairs) == mission["refuted_pairs"]
    assert all(p["k_max"] == 2 and p["answers"] == {"z3": ["unsat"] * 3} for p in pairs)
    audit = rimmp_fm.audit(res.path, lemmas=False, rerun_timeout=300.0)
    assert audit.ok, audit.lines()
    verdicts = {v.statement: str(v.verdict) for v in audit.verdicts if v.claim == "mission"}
    refuted_part = next(s for s in verdicts if s.startswith("no other system move: "))
    assert verdicts == {
        "unrealizable: the counter-strategy against the recorded system moves": "certified",
        refuted_part: "certified"}      # every pair's unsat certificates (unsat/pair-<i>/)
    used = int(refuted_part.split()[4])
    assert 0 < used <= len(pairs) and refuted_part.endswith(f"(of {len(pairs)} recorded)")
    # drop the refuted pairs: the counter-strategy no longer shows that no move is missing
    edit_json(res.path / "refuted.json", lambda d: d["pairs"].clear())
    edit_json(res.path / "manifest.json", lambda m: next(
        c for c in m["claims"] if c["id"] == "mission").update(refuted_pairs=0))
    _rewrite_readme(res.path)
    rehash(res.path)
    bad = rimmp_fm.audit(res.path, use_solvers=False)
    assert bad.exit_code == 1
    assert any("no ITMP answer" in f.reason for f in _failed_on(bad, "counter_strategy.json"))


def test_a_spec_copy_the_loader_chokes_on_fails_on_that_file(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    spec = b / "spec.rimmp"
    spec.write_text(spec.read_text().replace("horizon 20", "horizon 2" + "0" * 5000))
    rehash(b)
    res = _audit(b)
    assert res.exit_code == 1
    assert [f.file for f in res.failures] == ["spec.rimmp"]
    assert "does not load" in res.failures[0].reason
