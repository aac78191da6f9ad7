"""Only checked claims pass: the audit exits 0 only when every claim part is certified
or confirmed, a skipped check is never shown as passed, the audit (not the manifest)
orders and budgets the solver re-runs, every listed file is one a claim needs, and
free text from a bundle is shown escaped.  Each hostile case is a bundle re-hashed
after the edit; forgeries exit 1 (2 if malformed), honest work passes, nothing
exits 70."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import rehash
from rimmp_fm.check.claims import ProblemClaim
from rimmp_fm.check.verdict import Rerun
from rimmp_fm.status import SolverStatus

from bundle_cases import CERTS, ROOT, SPECS, copy_bundle, edit_json, strip_unsat
from bundle_cases import failed_on as _failed_on
from bundle_cases import rewrite_readme as _rewrite_readme
from bundle_cases import warehouse_h2


def _cli(*args):
    """The CLI in a fresh interpreter on a UTF-8 stdout (what a terminal gives)."""
    env = {**os.environ, "PYTHONIOENCODING": "utf-8"}
    return subprocess.run([sys.executable, "-m", "rimmp_fm.cli.main", *map(str, args)],
                          capture_output=True, text=True, encoding="utf-8", env=env, cwd=ROOT,
                          timeout=600)


# ------------------------------------------------------------ exit 3: not fully checked
def test_an_audit_without_solvers_of_an_unsat_claim_exits_3_and_says_so(tmp_path):
    """Without its unsat certificates a "no shorter plan" waits for the solvers."""
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.ok and not res.fully_checked and res.exit_code == 3, res.lines()
    assert "NOT FULLY CHECKED" in res.lines()[1]
    assert [v.statement for v in res.not_rechecked] == ["no plan with K < 10"]
    data = res.to_json()
    assert data["fully_checked"] is False and data["exit_code"] == 3 and data["status"] == \
        "passed"


def test_a_fully_certified_bundle_exits_0_without_solvers():
    res = rimmp_fm.audit(CERTS / "relay", use_solvers=False)
    assert res.fully_checked and res.exit_code == 0, res.lines()


def test_an_unsat_claim_with_its_certificates_is_certified_without_solvers():
    res = rimmp_fm.audit(CERTS / "zigzag", use_solvers=False)
    assert res.fully_checked and res.exit_code == 0, res.lines()
    shorter = [v for v in res.verdicts if v.statement == "no plan with K < 10"]
    assert [str(v.verdict) for v in shorter] == ["certified"], res.lines()
    assert "unsat certificate" in shorter[0].detail


def test_a_confirmed_claim_records_its_k_range_solvers_and_time(tmp_path):
    """Each solver re-run is in to_json()'s "reruns": what was asked of which
    solvers, and its wall time (informational: present, a number, never negative)."""
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)                          # "no plan with K < 10" falls back to solvers
    data = rimmp_fm.audit(b, lemmas=False, solver_budget=600.0).to_json()
    assert data["exit_code"] == 0, data["summary"]
    [r] = [r for r in data["reruns"] if r["statement"] == "no plan with K < 10"]
    assert r["claim"] == "problem reach" and r["k_range"] == [0, 9]
    assert r["solvers"] == ["z3", "cvc5"]
    assert isinstance(r["seconds"], float) and r["seconds"] >= 0
    assert "verdicts" in data and "checked" in data     # keys only added, none renamed


def test_no_rerun_is_recorded_when_no_solver_runs_or_every_claim_is_certified(tmp_path):
    assert rimmp_fm.audit(CERTS / "zigzag", lemmas=False).to_json()["reruns"] == []
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)
    assert rimmp_fm.audit(b, use_solvers=False).to_json()["reruns"] == []


def test_quiet_still_prints_the_manifest_sha256_and_the_verdict_line(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)                          # "no shorter plan" waits for the solvers
    run = _cli("audit", b, "--no-solvers", "--quiet")
    assert run.returncode == 3, run.stdout + run.stderr
    first, second = run.stdout.splitlines()[:2]
    assert first.startswith("manifest sha256 ") and "NOT FULLY CHECKED" in second
    for name in ("relay", "zigzag"):
        ok = _cli("audit", CERTS / name, "--no-solvers", "--quiet")
        assert ok.returncode == 0 and ok.stdout.splitlines()[1].endswith(
            "passed (every claim certified or confirmed)"), ok.stdout + ok.stderr


def test_the_help_documents_exit_3():
    run = _cli("audit", "--help")
    assert "3 not fully checked" in " ".join(run.stdout.split())


# ------------------------------------------------------------ a skipped check is not passed
def test_a_plan_that_failed_its_hash_is_not_certified(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "plans/reach.json", lambda d: d["waypoints"][1].__setitem__(0, "7/2"))
    res = rimmp_fm.audit(b, use_solvers=False)         # not re-hashed: the hash fails
    assert res.exit_code == 1
    assert any("sha256 differs" in f.reason for f in _failed_on(res, "plans/reach.json"))
    mine = [v for v in res.verdicts if v.claim == "problem reach"]
    assert mine and all(v.verdict == "failed" for v in mine), mine
    assert all(v["verdict"] != "certified" for v in res.to_json()["verdicts"]
               if v["claim"] == "problem reach")


def test_a_strategy_that_failed_its_hash_is_not_certified(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "strategy.json", lambda d: d["edges"].reverse())
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert [str(v.verdict) for v in res.verdicts if v.claim == "mission"] == ["failed"]


def test_a_skipped_step_is_a_note_never_an_ok_line():
    """--no-lemmas skips the lemma solver runs: the audit says so as a note (its own
    marker and word, in the text and in the JSON's "notes"), never as a passed check."""
    res = rimmp_fm.audit(CERTS / "relay", lemmas=False)
    assert any("lemma solver runs skipped" in n for n in res.notes), res.lines()
    assert not any("skipped" in c for c in res.checked)
    lines = [ln for ln in res.lines() if "skipped" in ln]
    assert lines and all(ln.startswith("  note  ") for ln in lines), lines
    data = res.to_json()
    assert any("skipped" in n for n in data["notes"])
    assert not any("skipped" in c for c in data["checked"])


def test_the_report_shows_notes_with_their_own_marker_not_a_check_mark(tmp_path):
    from rimmp_fm.report.sections import NOTE_SYMBOL, _checked
    from types import SimpleNamespace
    ev = SimpleNamespace(audit={"checked": ["sha256 of all 3 files matches the manifest"],
                                "notes": ["lemma solver runs skipped (--no-lemmas)"]})
    html = _checked(ev)
    assert f"✔ sha256 of all" in html
    assert f"{NOTE_SYMBOL} note: lemma solver runs skipped" in html
    assert "✔ lemma solver runs skipped" not in html


def test_zero_refuted_pairs_are_nothing_to_confirm_not_a_confirmation():
    from rimmp_fm.check.verdict import Verdict, pairs_verdict
    verdict, detail = pairs_verdict(0, 0, 0, None)
    assert verdict != Verdict.CONFIRMED
    assert "nothing to confirm" in detail and "re-run now" not in detail
    verdict, detail = pairs_verdict(3, 0, 0, None)
    assert verdict == Verdict.CONFIRMED and "3 pair(s) re-run now" in detail


def test_a_certified_lemma_set_tells_the_bundles_confirmation_from_the_audits_work(tmp_path):
    """The solvers' confirmation of a certified lemma set is the bundle's record: the
    audit says what it did itself (the certificates) and notes what the bundle records
    ("now": when it was built, not re-run here), never repeating "confirmed ... now" as
    its own."""
    res = rimmp_fm.audit(CERTS / "zigzag", use_solvers=False)
    [v] = [v for v in res.verdicts if v.claim == "braking invariant (universal)"]
    assert v.detail.endswith("in this audit")
    [n] = [n for n in res.notes if n.startswith("braking invariant (universal)")]
    assert "the bundle records the release's confirmation by z3 and cvc5" in n
    assert "did not re-run" in n
    # the robot's lemmas record no confirmation: nothing to tell apart
    assert not any(n.startswith("braking invariant (robot R1)") for n in res.notes)
    # a bundle whose universal lemmas say "confirmed ... now" (the bundle's word)
    b = copy_bundle("zigzag", tmp_path)
    claims = json.loads((b / "manifest.json").read_text())["claims"]
    i = next(i for i, c in enumerate(claims) if c["id"] == "braking invariant (universal)")

    def now(m):
        c = m["claims"][i]
        c["confirmed"] = "now"
        c["statement_by"] = c["statement_by"].replace(" at release", " now")
    edit_json(b / "manifest.json", now)
    edit_json(b / "lemmas/results.json", lambda r: [
        row.update(confirmed="now") for row in r["lemmas"] if row["scope"] == "universal"])
    _rewrite_readme(b)
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 0, res.lines()
    [n] = [n for n in res.notes if n.startswith("braking invariant (universal)")]
    assert "confirmed these lemmas when it was built" in n and "bundle's word" in n
    assert not any("now" in c for c in res.checked)
    assert not any("now" in v.detail for v in res.verdicts)


# ------------------------------------------------------------ the audit's own schedule
def _two_problem_bundle(tmp_path):
    """zigzag with a second, expensive problem (horizon 256, truly without a plan) whose
    claim comes first, and a forged "no plan within 20" for reach (a plan exists); the
    claims carry no unsat certificates, so the solvers decide them."""
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)
    spec = b / "spec.rimmp"
    text = spec.read_text()
    head, sep, rest = text.partition("problem reach")
    far = "problem far for R1 using go { goal false  horizon 256 }\n"
    spec.write_text(head + far + sep + rest)
    for name, k_max in (("far", 256), ("reach", 20)):
        record = {"status": "unsat", "k": None, "backend": "z3", "actions": [], "waypoints": [],
                  "tunnels": [], "horizons": [{"k": i, "status": "unsat"}
                                              for i in range(k_max + 1)],
                  "task": "go", "problem": name, "shortest": False, "k_max": k_max,
                  "states": []}
        (b / f"plans/{name}.json").write_text(json.dumps(record))
    claims = [ProblemClaim(n, SolverStatus.UNSAT, None, k, False,
                           (("z3", (SolverStatus.UNSAT,) * (k + 1)),
                            ("cvc5", (SolverStatus.UNSAT,) * (k + 1)))).to_json()
              for n, k in (("far", 256), ("reach", 20))]
    edit_json(b / "manifest.json", lambda m: m.update(
        claims=claims + [c for c in m["claims"] if c["kind"] != "plan"]))
    _rewrite_readme(b)
    rehash(b)
    return b


def test_re_runs_go_cheapest_first_with_a_fair_share_whatever_the_manifest_order(
        tmp_path, monkeypatch):
    """Hostile case 1: a true, expensive claim placed first cannot spend the budget of
    the false one after it."""
    import time
    from rimmp_fm.certify.auditing import rerun as rerun_mod
    b = _two_problem_bundle(tmp_path)
    calls = []

    def fake(spec, upto, *, problem=None, deadline=None, **kw):
        calls.append((problem, upto, deadline - time.monotonic()))
        if problem == "reach":     # the forged claim: a plan at K = 10
            return Rerun(upto, (("z3", (SolverStatus.UNSAT,) * 10 + (SolverStatus.SAT,)),))
        return Rerun(upto, (), (("z3", "the solver budget was spent"),), budget=True)
    monkeypatch.setattr(rerun_mod, "rerun", fake)
    res = rimmp_fm.audit(b, lemmas=False, solver_budget=15.0)
    assert [c[:2] for c in calls] == [("reach", 21), ("far", 257)]
    assert calls[0][2] <= 15.0 / 2 + 0.5       # its share: half of the budget, not all
    assert res.exit_code == 1
    assert any("finds a plan at K = 10" in f.reason for f in _failed_on(res, "plans/reach.json"))
    far = next(v for v in res.verdicts if v.claim == "problem far")
    assert far.verdict == "not re-checked"


def test_a_true_claim_not_re_run_in_time_gives_exit_3_never_0(tmp_path):
    b = _two_problem_bundle(tmp_path)
    edit_json(b / "manifest.json", lambda m: m.update(
        claims=[c for c in m["claims"] if c["id"] != "problem reach"]))
    spec = b / "spec.rimmp"
    text = spec.read_text()
    start = text.index("problem reach")
    spec.write_text(text[:start] + text[text.index("}", start) + 1:])
    (b / "plans/reach.json").unlink()
    _rewrite_readme(b)
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False, solver_budget=1e-6)
    assert res.ok and res.exit_code == 3, res.lines()


# ------------------------------------------------------------ hostile case 7
@pytest.fixture(scope="module")
def h2_bundle(built_bundle, tmp_path_factory):
    return warehouse_h2(built_bundle, tmp_path_factory.mktemp("h2")).path


def test_a_counter_strategy_over_unchecked_refuted_pairs_is_not_certified(h2_bundle,
                                                                          tmp_path):
    import shutil
    b = tmp_path / "wh2"
    shutil.copytree(h2_bundle, b)
    strip_unsat(b)                          # the refuted pairs without their certificates
    res = rimmp_fm.audit(b, use_solvers=False)
    mission = {v.statement: str(v.verdict) for v in res.verdicts if v.claim == "mission"}
    assert set(mission.values()) == {"not re-checked"}, mission
    assert res.exit_code == 3, res.lines()
    assert "CERTIFIED       mission" not in "\n".join(res.lines())


def test_a_counter_strategy_over_certified_refuted_pairs_is_certified(h2_bundle):
    res = rimmp_fm.audit(h2_bundle, use_solvers=False)
    mission = {v.statement: str(v.verdict) for v in res.verdicts if v.claim == "mission"}
    assert len(mission) == 2 and set(mission.values()) == {"certified"}, mission
    assert res.exit_code == 0, res.lines()


# ------------------------------------------------------------ every listed file is needed
@pytest.mark.parametrize("name,content", [
    ("strategy.json", '{"owner": "sys", "nodes": [], "initial": [], "edges": []}\n'),
    ("NOTES.txt", "certified by hand\n"),
    ("plans/proof.json", "{}\n"),
])
def test_a_listed_file_no_claim_needs_is_refused(tmp_path, name, content):
    b = copy_bundle("tug", tmp_path)                 # unrealizable: a counter-strategy
    (b / name).parent.mkdir(exist_ok=True)
    (b / name).write_text(content)
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any("no claim needs this file" in f.reason for f in _failed_on(res, name)), \
        res.lines()


def test_the_honest_bundles_list_only_needed_files():
    for name in ("relay", "tug", "warehouse", "zigzag"):
        res = rimmp_fm.audit(CERTS / name, use_solvers=False)
        assert not any("no claim needs" in f.reason for f in res.failures), res.lines()


# ------------------------------------------------------------ free text
def test_a_tool_version_with_a_newline_is_rejected(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "manifest.json", lambda m: m.update(tool_version="0.1.0)\nCERTIFIED (all"))
    _rewrite_readme(b)
    assert "\nCERTIFIED (all" not in (b / "README.txt").read_text()
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any("'tool_version'" in f.reason for f in _failed_on(res, "manifest.json"))


def test_a_confirming_backend_that_is_no_solver_is_rejected(tmp_path):
    b = copy_bundle("zigzag", tmp_path)

    def add(m):          # a confirming run beside the plan's own, by no known solver
        c = m["claims"][0]
        c["answers"]["hand-checked, trust me"] = c["answers"]["z3"][:-1]
    edit_json(b / "manifest.json", add)
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any("not one of the known solvers" in f.reason
               for f in _failed_on(res, "manifest.json", "problem reach"))


def test_a_lemma_listed_twice_in_results_is_rejected(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "lemmas/results.json", lambda r: r["lemmas"].append(r["lemmas"][0]))
    _rewrite_readme(b)
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any("listed twice" in f.reason for f in _failed_on(res, "lemmas/results.json"))


def test_a_lone_surrogate_and_ansi_escapes_are_printed_escaped_never_exit_70(tmp_path):
    b = copy_bundle("zigzag", tmp_path)

    def forge(m):
        m["files"]["plans/\ud800.json"] = "0" * 64
        m["claims"][0]["id"] = "\x1b[32mpassed\x1b[0m"
    edit_json(b / "manifest.json", forge)
    for args in (("audit", b, "--no-solvers"), ("audit", b, "--no-solvers", "--quiet"),
                 ("audit", b, "--no-solvers", "--json")):
        run = _cli(*args)
        assert run.returncode == 1, run.stdout + run.stderr
        assert "\x1b" not in run.stdout and "\ud800" not in run.stdout
        assert "Traceback" not in run.stderr
    run = _cli("audit", b, "--no-solvers")
    assert "\\ud800" in run.stdout and "\\x1b[32m" in run.stdout


# ------------------------------------------------------------ the spec copy
def test_a_spec_copy_that_is_a_path_is_not_followed(tmp_path):
    """Hostile case 5: a one-line spec copy naming a file outside the bundle."""
    b = copy_bundle("zigzag", tmp_path)
    (b / "spec.rimmp").write_text(str(SPECS / "zigzag.rimmp"))
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any("does not load" in f.reason for f in _failed_on(res, "spec.rimmp"))


@pytest.mark.parametrize("dress", ["crlf", "bom", "both", "cr"])
def test_the_reviewers_spec_with_other_line_endings_or_a_bom_matches(tmp_path, dress):
    b = copy_bundle("zigzag", tmp_path)
    data = (b / "spec.rimmp").read_bytes()
    if dress in ("crlf", "both"):
        data = data.replace(b"\n", b"\r\n")
    if dress == "cr":
        data = data.replace(b"\n", b"\r")
    if dress in ("bom", "both"):
        data = b"\xef\xbb\xbf" + data
    mine = tmp_path / "mine.rimmp"
    mine.write_bytes(data)
    res = rimmp_fm.audit(b, use_solvers=False, spec_file=mine)
    assert res.ok, res.lines()
    other = tmp_path / "other.rimmp"
    other.write_bytes(data.replace(b"horizon 20", b"horizon 21"))
    assert rimmp_fm.audit(b, use_solvers=False, spec_file=other).exit_code == 1


# ------------------------------------------------------------ the pipeline's bundles
def test_a_horizon_beyond_the_audits_limit_is_refused_up_front(tmp_path):
    text = (SPECS / "zigzag.rimmp").read_text().replace("horizon 20", "horizon 300")
    with pytest.raises(rimmp_fm.RimmpError, match="the audit's limit of 256"):
        rimmp_fm.certify(text, tmp_path / "z")
    assert not (tmp_path / "z").exists()
    spec = tmp_path / "z300.rimmp"
    spec.write_text(text)
    run = _cli(spec, "--out", tmp_path / "cli")
    assert run.returncode == 2 and "exceeds the audit's limit of 256" in run.stderr
    assert not (tmp_path / "cli").exists()


def test_the_reader_takes_the_numbers_the_spec_language_writes():
    from rimmp_fm.check import reader as R
    from rimmp_fm.lang.source import MAX_DIGITS as SPEC_DIGITS
    assert R.MAX_DIGITS >= SPEC_DIGITS
    n = "7" * 242
    assert R.rational(f"{n}/3") == int(n) / R.Fraction(3)
    assert R.loads(f'{{"x": {n}}}'.encode(), "f.json") == {"x": int(n)}
    with pytest.raises(R.BadNumber):
        R.rational("7" * (R.MAX_DIGITS + 1))


# ------------------------------------------------------------ every line, under any load
def test_the_lemma_re_runs_get_a_line_even_when_the_budget_runs_out():
    """At load the lemma re-runs may not finish: the lemma step still says what it did
    (here: nothing needed a solver, the core decided every lemma set), and a lemma set
    certified by its certificates stays certified."""
    res = rimmp_fm.audit(CERTS / "relay", solver_budget=1e-6)
    said = [c for c in res.notes if "lemma set needs a solver" in c
            or "lemma re-runs on the solvers" in c]
    assert said == ["no lemma set needs a solver: each is decided by the trusted core"], \
        res.lines()
    assert {v.claim: str(v.verdict) for v in res.verdicts} == {
        "mission": "certified", "braking invariant (universal)": "certified"}


def test_every_claim_has_a_line_when_a_check_stops_early(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "lemmas/results.json", lambda r: r.update(lemmas="none"))
    _rewrite_readme_safely(b)
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert {v.claim for v in res.verdicts} == {"mission", "braking invariant (universal)"}
    lemma = [v for v in res.verdicts if v.claim == "braking invariant (universal)"]
    assert lemma and all(v.verdict == "failed" for v in lemma)


def _rewrite_readme_safely(b):
    try:
        _rewrite_readme(b)
    except (KeyError, TypeError):   # results.json no longer has what the README shows
        pass


def test_a_bundle_of_long_numbers_from_a_crlf_bom_spec_passes_its_own_audit(tmp_path):
    """Honest work the audit once refused: 60-digit robot constants and a 242-digit
    coordinate (the spec language takes them; the reader's caps now do too), in a
    spec saved with CRLF line endings and a byte-order mark, audited with --spec of
    that very file."""
    text = (SPECS / "zigzag.rimmp").read_text()
    text = text.replace("accel -1.0 .. 0.5", "accel -1.0 .. 0." + "3" * 59 + "1")
    text = text.replace("delay 0.1", "delay 0." + "1" * 59 + "7")
    text = text.replace("box(18, 8, 19.5, 9.5)", "box(18, 8, 19." + "4" * 240 + "1, 9.5)")
    mine = tmp_path / "long.rimmp"
    mine.write_bytes(b"\xef\xbb\xbf" + text.replace("\n", "\r\n").encode())
    out = tmp_path / "bundle"
    rimmp_fm.certify(rimmp_fm.load_spec(mine), out, jobs=1, lemma_timeout=300.0)
    res = rimmp_fm.audit(out, use_solvers=False, spec_file=mine)
    assert res.fully_checked and res.exit_code == 0, res.lines()   # the "no" certified too
    strip_unsat(out)
    res = rimmp_fm.audit(out, use_solvers=False, spec_file=mine)
    assert res.ok and res.exit_code == 3, res.lines()      # only "no shorter plan" waits
    assert [v.statement for v in res.not_rechecked] == ["no plan with K < 10"]


def test_refuted_pairs_are_re_run_in_the_audits_order_not_the_files(h2_bundle, tmp_path,
                                                                    monkeypatch):
    import shutil
    from rimmp_fm.certify.auditing import rerun as rerun_mod
    seen: list = []

    def fake(spec, upto, *, source=None, target=None, deadline=None, **kw):
        seen.append((json.dumps(source, sort_keys=True), json.dumps(target, sort_keys=True),
                     deadline is not None))
        return Rerun(upto, (("z3", (SolverStatus.UNSAT,) * upto),
                            ("cvc5", (SolverStatus.UNSAT,) * upto)))
    monkeypatch.setattr(rerun_mod, "rerun", fake)
    plain = tmp_path / "plain"
    shutil.copytree(h2_bundle, plain)
    strip_unsat(plain)                      # the pairs without certificates: re-run
    first = rimmp_fm.audit(plain, lemmas=False, solver_budget=600.0)
    order, seen[:] = list(seen), []
    b = tmp_path / "wh2"
    shutil.copytree(plain, b)
    edit_json(b / "refuted.json", lambda d: d["pairs"].reverse())
    rehash(b)
    again = rimmp_fm.audit(b, lemmas=False, solver_budget=600.0)
    assert order and seen == order and all(d for _, _, d in order)
    assert first.exit_code == again.exit_code == 0, again.lines()
    pairs = [r for r in first.to_json()["reruns"] if r["claim"] == "mission"]
    assert len(pairs) == len(order) and len({r["pair"] for r in pairs}) == len(pairs)
    assert all(r["k_range"] == [0, 2] and r["solvers"] == ["z3", "cvc5"] for r in pairs)
    assert all(r["statement"].startswith("no other system move") for r in pairs)


def test_a_refused_claims_own_file_is_not_reported_a_second_time(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json", lambda m: m["claims"][0].pop("id"))
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert not any("no claim needs" in f.reason for f in res.failures), res.lines()


def test_a_lemma_set_whose_certificate_failed_its_hash_is_not_certified(tmp_path):
    """The certificate still checks (only its layout changed), but it is not the signed
    file: the set rests on a file that failed its hash, so it is failed."""
    b = copy_bundle("relay", tmp_path)
    cert = b / "lemmas/universal-L1_margin.cert.json"
    cert.write_text(json.dumps(json.loads(cert.read_text()), indent=3) + "\n")
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any("sha256 differs" in f.reason
               for f in _failed_on(res, "lemmas/universal-L1_margin.cert.json"))
    lemma = [v for v in res.verdicts if v.claim == "braking invariant (universal)"]
    assert lemma and all(v.verdict == "failed" for v in lemma), lemma
    assert "universal-L1_margin.cert.json" in lemma[0].detail
