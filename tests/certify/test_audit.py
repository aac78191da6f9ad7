"""Every committed bundle passes the audit; tampered copies are rejected, with the file
and the reason; the audit returns, it never raises."""
import json

import pytest

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import rehash
from rimmp_fm.check.braking import false_brake_with_A

from bundle_cases import BUNDLES, CERTS, copy_bundle, edit_json, reasons


def test_the_specs_have_bundles():
    assert {"relay", "tug", "warehouse", "zigzag"} <= set(BUNDLES)


@pytest.mark.parametrize("name", BUNDLES)
def test_every_committed_bundle_passes_the_audit(name):
    res = rimmp_fm.audit(CERTS / name, jobs=2)
    assert res.ok and res.exit_code == 0, res.lines()
    text = "\n".join(res.checked)
    assert "sha256 of all" in text and "re-loaded" in text
    assert "lemmas re-checked exactly by the trusted core" in text
    # every set is certified: said as a note (nothing ran), never as a passed check
    assert "no lemma set needs a solver" in "\n".join(res.notes)
    assert "no lemma set needs a solver" not in text
    claims = {c["id"]: c for c in res.claims}
    verdicts = {(v.claim, v.statement): str(v.verdict) for v in res.verdicts}
    assert res.verdicts and set(verdicts.values()) <= {"certified", "confirmed"}
    if name == "zigzag":
        assert claims["problem reach"]["certified"] is True
        assert claims["problem reach"]["statement_by"] == "certified by unsat certificates"
        assert verdicts[("problem reach", "plan K=10")] == "certified"
        assert verdicts[("problem reach", "no plan with K < 10")] == "certified"
    if name in ("relay", "warehouse"):
        assert claims["mission"]["claim"] == "realizable" and claims["mission"]["certified"]
    if name == "tug":
        assert claims["mission"]["claim"] == "unrealizable" and claims["mission"]["certified"]


# ------------------------------------------------------------ plans
def test_a_waypoint_moved_into_an_obstacle_is_caught_by_the_plan_check(tmp_path):
    b = copy_bundle("zigzag", tmp_path)

    def into_w1(plan):            # w1 is box(3, 0, 4, 7); the state moves with the waypoint
        plan["waypoints"][1] = ["7/2", "3"]
        plan["states"][1].update(px="7/2", py="3")
    edit_json(b / "plans/reach.json", into_w1)
    rehash(b)                     # the hashes match again: only the semantic check can tell
    res = rimmp_fm.audit(b, lemmas=False)
    assert not res.ok and res.exit_code == 1
    assert not reasons(res, "plans/reach.json") == []
    assert all(f.file == "plans/reach.json" for f in res.failures)
    assert any("check_plan" in r and "tunnel" in r for r in reasons(res))
    assert any("sha256 of all" in c for c in res.checked)


def test_a_changed_byte_without_rehashing_is_caught_by_the_hash(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    text = (b / "spec.rimmp").read_bytes()
    (b / "spec.rimmp").write_bytes(text.replace(b"zigzag", b"zigzaG", 1))
    res = rimmp_fm.audit(b, lemmas=False)
    assert not res.ok
    assert any("sha256 differs" in r for r in reasons(res, "spec.rimmp"))


def test_a_deleted_plan_file_is_reported(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    (b / "plans/reach.json").unlink()
    res = rimmp_fm.audit(b, lemmas=False)
    assert res.exit_code == 1
    assert reasons(res, "plans/reach.json") == ["missing (listed in the manifest)"]


def test_a_shorter_plan_claim_that_contradicts_the_plan_is_rejected(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json",
              lambda m: m["claims"][0].update(claim="plan K=10; no plan with K < 12"))
    res = rimmp_fm.audit(b, lemmas=False)
    assert any("not what its facts give (differs in: claim)" in r
               for r in reasons(res, "manifest.json"))


def test_a_certified_lemma_set_whose_certificate_does_not_check_is_rejected(tmp_path):
    # the claim stays "certified" (what its facts say); the core's re-check of the
    # spoiled certificate is what must refuse it, with no solver run
    b = copy_bundle("zigzag", tmp_path)
    cert = "lemmas/universal-L1_margin.cert.json"
    edit_json(b / cert, lambda d: d["goals"][0]["proof"]["terms"][0].update(c="2"))
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False)
    assert any("polynomial certificate does not check" in r for r in reasons(res, cert))
    assert any(f.claim == "braking invariant (universal)" for f in res.failures)
    verdicts = {v.claim: v.verdict for v in res.verdicts}
    assert verdicts["braking invariant (universal)"] == "failed"


def test_a_lemma_set_flag_the_facts_do_not_give_is_rejected(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json", lambda m: m["claims"][1].update(certified=False))
    res = rimmp_fm.audit(b, lemmas=False)
    assert not res.ok
    assert any(f.claim == "braking invariant (universal)" for f in res.failures)


# ------------------------------------------------------------ strategies
def test_a_flipped_strategy_edge_is_not_a_move(tmp_path):
    b = copy_bundle("relay", tmp_path)

    def flip(doc):                # node 1 (s=0, system) climbs straight to node 4 (s=2)
        doc["edges"] = [[a, 4 if (a, bb) == (1, 2) else bb, n] for a, bb, n in doc["edges"]]
    edit_json(b / "strategy.json", flip)
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False)
    assert not res.ok
    assert any("not a sys move" in r for r in reasons(res, "strategy.json"))


def test_a_computed_move_with_a_wrong_plan_is_rejected(tmp_path):
    b = copy_bundle("warehouse", tmp_path)

    def wrong_object(doc):        # the first move picks o2 at W1: make it pick o1 instead
        acts = doc["moves"][0]["plan"]["actions"]
        i = next(i for i, a in enumerate(acts) if a.startswith("pick("))
        acts[i] = acts[i].replace("o2", "o1") if "o2" in acts[i] else acts[i].replace("o1", "o2")
    edit_json(b / "strategy.json", wrong_object)
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False)
    assert not res.ok
    found = reasons(res, "strategy.json")
    assert any(r.startswith("move 0 ") and "check_plan" in r and "precondition" in r
               for r in found)
    assert any("not a sys move" in r for r in found)     # and the replay in verify


def test_a_computed_edge_redirected_to_a_state_without_a_plan_is_rejected(tmp_path):
    b = copy_bundle("warehouse", tmp_path)
    doc = json.loads((b / "strategy.json").read_text())
    nodes = {n["id"]: n for n in doc["nodes"]}
    planned = {(json.dumps(m["source"], sort_keys=True), json.dumps(m["target"], sort_keys=True))
               for m in doc["moves"]}
    i, (a, _, name) = next((i, e) for i, e in enumerate(doc["edges"]) if e[2] == "plan")
    src = json.dumps(nodes[a]["state"], sort_keys=True)
    other = next(n["id"] for n in doc["nodes"] if n["turn"] == "env"
                 and (src, json.dumps(n["state"], sort_keys=True)) not in planned
                 and n["state"] != nodes[a]["state"])
    doc["edges"][i] = [a, other, name]
    (b / "strategy.json").write_text(json.dumps(doc))
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False)
    assert any(f"edge {a}->{other} 'plan': not a sys move" in r
               for r in reasons(res, "strategy.json"))


def test_a_missing_counter_strategy_is_reported(tmp_path):
    b = copy_bundle("tug", tmp_path)
    (b / "counter_strategy.json").unlink()
    res = rimmp_fm.audit(b, lemmas=False)
    assert reasons(res, "counter_strategy.json") == ["missing (listed in the manifest)"]


# ------------------------------------------------------------ lemmas
def test_a_lemma_replaced_by_a_false_one_is_rejected(tmp_path):
    # generous limits: under load the honest lemmas must still finish (no 1 s first try)
    b = copy_bundle("relay", tmp_path)
    target = "lemmas/universal-L3_brake_step.smt2"
    (b / target).write_text(false_brake_with_A().smt2())
    rehash(b)
    res = rimmp_fm.audit(b, jobs=2, lemma_timeout=300.0)
    found = reasons(res, target)
    assert any("differs from the statement" in r for r in found)
    assert {f.file for f in res.failures} == {target}
    verdicts = {v.claim: v.verdict for v in res.verdicts}
    assert verdicts["braking invariant (universal)"] == "failed"


def test_a_lemma_result_tampered_in_the_manifest_is_rejected(tmp_path):
    b = copy_bundle("relay", tmp_path)
    edit_json(b / "lemmas/results.json",
              lambda r: r["lemmas"][0].update(status="unknown"))
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False)
    assert any("results.json says unknown" in r for r in reasons(res, "manifest.json"))


# ------------------------------------------------------------ bundle shape
def test_an_unlisted_file_is_rejected_but_timings_are_unsigned(tmp_path):
    b = copy_bundle("relay", tmp_path)
    (b / "timings.json").write_text("{}\n")
    (b / "plans").mkdir()
    (b / "plans" / "extra.json").write_text("{}\n")
    res = rimmp_fm.audit(b, lemmas=False)
    assert reasons(res) == ["not listed in the manifest (unsigned content)"]
    assert res.failures[0].file == "plans/extra.json"


@pytest.mark.parametrize("damage", ["missing", "garbage", "wrong format", "no files"])
def test_a_malformed_manifest_exits_2(tmp_path, damage):
    b = copy_bundle("relay", tmp_path)
    m = b / "manifest.json"
    if damage == "missing":
        m.unlink()
    elif damage == "garbage":
        m.write_text("{ not json")
    elif damage == "wrong format":
        edit_json(m, lambda d: d.update(format="something else"))
    else:
        edit_json(m, lambda d: d.pop("files"))
    res = rimmp_fm.audit(b, lemmas=False)
    assert res.status == "malformed" and res.exit_code == 2
    assert res.failures[0].file == "manifest.json"


def test_the_audit_returns_on_garbage_content(tmp_path):
    b = copy_bundle("warehouse", tmp_path)
    (b / "strategy.json").write_text('{"owner": "sys", "nodes": [{"id": "x"}], "edges": 7}')
    (b / "spec.rimmp").write_text((b / "spec.rimmp").read_text())  # unchanged
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False)
    assert not res.ok and res.exit_code == 1
    assert any("malformed content" in r for r in reasons(res, "strategy.json"))


def test_a_claim_without_an_id_is_reported_not_raised(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json", lambda m: m["claims"][0].pop("id"))
    res = rimmp_fm.audit(b, lemmas=False)
    assert reasons(res, "manifest.json") == ["claim 0 has no id",
                                             "missing: the spec needs this claim"]
    assert res.failures[1].claim == "problem reach"


def test_a_removed_lemma_claim_is_reported(tmp_path):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "manifest.json", lambda m: m.update(
        claims=[c for c in m["claims"] if c["id"] != "braking invariant (robot R1)"]))
    res = rimmp_fm.audit(b, lemmas=False)
    assert reasons(res, "manifest.json") == ["missing: the spec needs this claim"]
    assert res.failures[0].claim == "braking invariant (robot R1)"
