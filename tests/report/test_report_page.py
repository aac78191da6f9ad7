"""The report page's content, checked on the HTML text (no browser needed)."""
from __future__ import annotations

import subprocess
import sys

import pytest

from report_cases import BUNDLES, CERTS, Tags, chain_strategy, page, sections, tampered


@pytest.fixture(scope="module")
def pages():
    return {name: page(CERTS / name) for name in BUNDLES}


def test_every_committed_bundle_is_reported(pages):
    assert set(BUNDLES) == {"crowded", "relay", "tug", "warehouse", "zigzag"}


@pytest.mark.parametrize("name", BUNDLES)
def test_one_claim_row_per_verdict_with_the_audits_verdict(pages, name):
    html, ev = pages[name]
    rows = Tags(html).find("tr", class_="claim-row")
    want = [(v["claim"], v["verdict"]) for v in ev.audit["verdicts"]]
    assert want and [(r["data-claim"], r["data-verdict"]) for r in rows] == want


@pytest.mark.parametrize("name", BUNDLES)
def test_the_page_is_self_contained(pages, name):
    html, _ = pages[name]
    tags = Tags(html)
    assert not tags.find("link") and not tags.find("img") and not tags.find("iframe")
    assert all("src" not in a for _, a in tags.tags)
    assert "http://" not in html.replace('xmlns="http://www.w3.org/2000/svg"', "")
    assert "https://" not in html
    assert len(html.encode()) < 2_000_000


@pytest.mark.parametrize("name", BUNDLES)
def test_the_manifest_hash_and_versions_head_the_page(pages, name):
    html, ev = pages[name]
    assert sections(html)[0] == "provenance"
    assert ev.audit["manifest_sha256"] in html
    for k in ("rimmp-fm", "z3", "cvc5", "Spot", "Python"):
        assert f"<th>{k} (this audit)</th>" in html


def test_a_plan_has_one_path_per_segment_and_one_polygon_per_tunnel(pages):
    html, ev = pages["zigzag"]
    plan = ev.plans["reach"]
    tags = Tags(html)
    assert len(tags.find("path", class_="segment")) == len(plan.waypoints) - 1 == 10
    assert len(tags.find("polygon", class_="tunnel")) == len(plan.tunnels)
    assert len(tags.find("circle", class_="waypoint")) == len(plan.waypoints)
    assert {"w1", "w2", "w3", "w4", "exit"} <= set(
        t for t in __import__("re").findall(r'class="label [a-z]+-label"[^>]*>([^<]+)<', html))


def test_every_computed_move_of_the_strategy_opens_with_its_plan(pages):
    html, ev = pages["warehouse"]
    tags = Tags(html)
    moves = tags.find("details", class_="move")
    assert len(moves) == len(ev.move_plans) == len(ev.strategy["moves"]) > 0
    total = sum(len(p.waypoints) - 1 for _, _, p in ev.move_plans)
    assert len(tags.find("path", class_="segment")) == total
    assert len(tags.find("polygon", class_="tunnel")) == sum(len(p.tunnels)
                                                            for _, _, p in ev.move_plans)
    assert len(tags.find("g", class_="gnode")) == len(ev.strategy["nodes"])


def test_the_counter_strategy_is_drawn_with_a_losing_lasso(pages):
    html, ev = pages["tug"]
    assert "Counter-strategy of the environment" in html
    lasso = Tags(html).find("path", class_="lasso")
    assert lasso, "the lasso's edges are drawn"
    edges = {(int(e[0]), int(e[1])) for e in ev.strategy["edges"]}
    assert all((int(a["data-from"]), int(a["data-to"])) in edges for a in lasso)


def test_the_braking_lemmas_are_one_row_each_and_the_typo_is_refuted(pages):
    from rimmp_fm.certify.braking.obligations import lemma_set
    html, ev = pages["warehouse"]
    rows = Tags(html).find("tr", class_="lemma-row")
    assert len(rows) == len(lemma_set(ev.spec)[0])
    assert 'id="typo"' in html and "is <strong>false</strong>" in html
    assert "every hypothesis holds and the conclusion is false" in html


def test_the_trusted_core_is_listed_with_line_counts(pages):
    from pathlib import Path

    import rimmp_fm.check as core
    html, _ = pages["relay"]
    for p in sorted(Path(core.__file__).parent.glob("*.py")):
        n = len(p.read_text(encoding="utf-8").splitlines())
        assert f"<code>rimmp_fm/check/{p.name}</code></td><td>{n}</td>" in html
    assert "recorded, not machine-checked" in html and "fractions.Fraction" in html


def test_claims_link_to_anchored_spec_lines(pages):
    html, ev = pages["zigzag"]
    n = len(ev.spec_text.splitlines())
    assert all(f'id="L{i}"' in html for i in range(1, n + 1))
    problem_line = ev.spec.problems[0].pos.line
    assert f'href="#L{problem_line}"' in html


def test_a_tampered_bundle_reports_the_failure_first(tmp_path):
    html, ev = page(tampered(tmp_path))
    assert ev.exit_code == 1 and ev.audit["failures"]
    assert sections(html)[0] == "failures"
    from rimmp_fm.certify.auditing.auditor import audit
    res = audit(tmp_path / "zigzag", use_solvers=False)
    # the failure lines ("  FAIL  file: reason"), not the verdict lines ("  FAILED  claim"),
    # which the page shows as claim rows
    terminal = [line.removeprefix("  FAIL  ") for line in res.lines()
                if line.startswith("  FAIL  ")]
    assert terminal and len(terminal) == len(res.failures)
    from html import escape
    for line in terminal:
        assert escape(line) in html
    failed = [v.claim for v in res.verdicts if v.verdict == "failed"]
    rows = Tags(html).find("tr", class_="claim-row")
    assert failed and failed == [r["data-claim"] for r in rows if r["data-verdict"] == "failed"]


def test_a_large_graph_gets_a_summary_and_a_search_box_instead_of_a_picture():
    from rimmp_fm.report import drawings
    from rimmp_fm.report.collect import AuditOptions, Evidence
    n = 150                                  # 302 nodes
    spec, strategy = chain_strategy(n)
    ev = Evidence(CERTS, {"verdicts": [], "failures": []}, 0, 0.0, AuditOptions(), [], "")
    ev.spec, ev.strategy = spec, strategy
    html = drawings.strategy(ev)
    assert 'class="graph"' not in html and 'class="summary"' in html
    assert 'id="strategy-search"' in html
    assert html.count("<tr><td>") == len(strategy["edges"]) // 2


def test_layers_put_every_node_once_and_successors_after_their_first_reach():
    from rimmp_fm.report.graph import layers
    nodes = list(range(6))
    edges = [(0, 1, ""), (1, 2, ""), (2, 0, ""), (2, 3, ""), (4, 5, "")]   # 4, 5 unreachable
    lay = layers(nodes, edges, [0])
    assert sorted(n for layer in lay for n in layer) == nodes
    depth = {n: i for i, layer in enumerate(lay) for n in layer}
    assert depth[0] == 0 and depth[1] == 1 and depth[2] == 2 and depth[3] == 3
    assert depth[5] == depth[4] + 1


def _run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "rimmp_fm.cli.main", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=900)


def test_report_command_writes_the_default_file_and_exits_like_the_audit(tmp_path):
    r = _run("report", str(CERTS / "relay"), "--no-solvers", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "relay-report.html"
    assert out.is_file() and "<!DOCTYPE html>" in out.read_text()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]   # no temp left
    bad = tampered(tmp_path / "t")
    r = _run("report", str(bad), "--no-solvers", "--out", str(tmp_path / "bad.html"),
             cwd=tmp_path)
    assert r.returncode == 1 and "FAIL  spec.rimmp: sha256 differs" in r.stdout
    assert sections((tmp_path / "bad.html").read_text())[0] == "failures"


def test_report_refuses_a_page_inside_the_bundle(tmp_path):
    import shutil
    b = tmp_path / "relay"
    shutil.copytree(CERTS / "relay", b)
    r = _run("report", str(b), "--no-solvers", "--out", str(b / "page.html"), cwd=tmp_path)
    assert r.returncode == 2 and "inside the bundle" in r.stderr
    assert not (b / "page.html").exists()


def test_audit_html_inside_the_bundle_is_refused_before_the_audit_runs(tmp_path, monkeypatch,
                                                                      capsys):
    """The page's path is checked first (exit 2, a clear error), not after the whole
    audit: the audit is never started."""
    import shutil
    from rimmp_fm.certify.auditing import auditor
    from rimmp_fm.cli.main import main
    b = tmp_path / "relay"
    shutil.copytree(CERTS / "relay", b)
    started = []
    monkeypatch.setattr(auditor, "audit", lambda *a, **k: started.append(a) or 1 / 0)
    assert main(["audit", str(b), "--no-solvers", "--html", str(b / "page.html")]) == 2
    assert "inside the bundle" in capsys.readouterr().err
    assert started == [] and not (b / "page.html").exists()


def test_audit_html_writes_the_same_page(tmp_path):
    r = _run("audit", str(CERTS / "tug"), "--no-solvers", "--html", str(tmp_path / "a.html"),
             cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    s = _run("report", str(CERTS / "tug"), "--no-solvers", "--out", str(tmp_path / "b.html"),
             cwd=tmp_path)
    assert s.returncode == 0
    a, b = ((tmp_path / n).read_text() for n in ("a.html", "b.html"))
    cut = 'id="claims"'          # after the provenance (dates, command lines, times differ)
    assert a[a.index(cut):] == b[b.index(cut):]


def test_a_confirmed_claims_row_shows_its_k_range_solvers_and_time(tmp_path, monkeypatch):
    """`audit --json --html` on a bundle whose "no shorter plan" is re-run on two
    solvers: the JSON has the re-run with its time, the page shows the K range,
    the solvers' versions and the seconds in that claim's row and the provenance."""
    import json
    import re
    import shutil
    monkeypatch.syspath_prepend(str(CERTS.parent / "tests" / "certify"))
    from bundle_cases import strip_unsat
    b = tmp_path / "zigzag"
    shutil.copytree(CERTS / "zigzag", b)
    strip_unsat(b)
    r = _run("audit", str(b), "--json", "--no-lemmas", "--solver-budget", "600", "--html",
             str(tmp_path / "p.html"), cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    [rr] = json.loads(r.stdout)["reruns"]
    assert rr["k_range"] == [0, 9] and rr["solvers"] == ["z3", "cvc5"] and rr["seconds"] >= 0
    html = (tmp_path / "p.html").read_text()
    row = re.search(r'<tr class="claim-row" data-claim="problem reach" data-verdict="confirmed">'
                    r'.*?</tr>', html, re.S)
    assert row, "no confirmed row for problem reach"
    cell = re.search(r'<div class="rerun" data-seconds="([0-9.]+)">([^<]*)</div>', row.group(0))
    assert cell and float(cell.group(1)) >= 0
    assert re.search(r"K = 0\.\.9 on z3 \S+ and cvc5 \S+: [0-9.]+ s wall", cell.group(2))
    rows = Tags(html).find("tr", class_="rerun-row")
    assert [x["data-claim"] for x in rows] == ["problem reach"]
    assert float(rows[0]["data-seconds"]) >= 0


def test_a_page_without_solver_runs_has_no_rerun_lines(pages):
    html, ev = pages["zigzag"]
    assert ev.audit["reruns"] == [] and 'class="rerun' not in html


def test_a_refuted_custom_margin_shows_its_counterexample_evaluated_now():
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "certify"))
    from test_margins import SPEC, UNSOUND
    from rimmp_fm.check.brakingmargin import coeffs, counterexample, decide, difference
    from rimmp_fm.certify.braking.obligations import lemma_set
    from rimmp_fm.lang.load import load_spec
    from rimmp_fm.report import drawings
    from rimmp_fm.report.collect import AuditOptions, Evidence
    spec = load_spec(SPEC.format(margin=UNSOUND["ignoring V"]))
    rel, lem = next((r, m) for r, m in lemma_set(spec)[0] if m.margin is not None)
    found = decide(coeffs(difference(lem)))
    assert not found.holds and found.v is not None
    cex = counterexample(lem, found.v)
    row = {"file": rel, "status": "refuted",
           "certificate": {"counterexample": {k: str(v) for k, v in cex.items()}}}
    ev = Evidence(CERTS, {"verdicts": [], "failures": []}, 0, 0.0, AuditOptions(), [], "")
    ev.spec, ev.results = spec, {"lemmas": [row]}
    import re

    def margin_row() -> str:
        return re.search(r'<span class="margin-row">(.*?)</span>', drawings.lemmas(ev)).group(1)
    assert "custom supervisor margin M(v)" in margin_row()
    assert "<strong>refuted</strong>" in margin_row()
    assert "every hypothesis holds and the conclusion is false" in margin_row()
    # a forged counterexample is not believed: evaluated now, it fails
    row["certificate"]["counterexample"] = {k: "0" for k in cex}
    assert "every hypothesis holds and the conclusion is false" not in margin_row()


def test_an_audit_that_is_not_fully_checked_is_not_headed_passed(tmp_path, monkeypatch):
    """Exit 3 (a claim part not re-checked: here zigzag's "no shorter plan" without its
    certificates and without solvers) reads as the audit's summary line says it."""
    import shutil
    monkeypatch.syspath_prepend(str(CERTS.parent / "tests" / "certify"))
    from bundle_cases import strip_unsat
    b = tmp_path / "zigzag"
    shutil.copytree(CERTS / "zigzag", b)
    strip_unsat(b)
    html, ev = page(b)
    assert ev.exit_code == 3
    import re
    h1 = re.search(r"<h1>(.*?)</h1>", html, re.S).group(1)
    assert "○ passed, but NOT FULLY CHECKED" in h1 and "✔" not in h1
    prov = re.search(r'<section id="provenance">.*?</section>', html, re.S).group(0)
    assert "passed, but NOT FULLY CHECKED</strong> (exit 3)" in prov
