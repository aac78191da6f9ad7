"""The audit's work bounds (rimmp_fm.check.limits): a bundle that would make the
audit do more than an AuditLimits field allows is malformed (exit 2), with the
file and the count against the limit, and is refused before any plan check,
strategy check or solver run starts."""
from __future__ import annotations

import dataclasses
import importlib
import shutil

import pytest

import rimmp_fm
from rimmp_fm.certify.bundle.bundle import rehash
from rimmp_fm.check.limits import LIMITS, AuditLimits

from bundle_cases import SPECS, copy_bundle, edit_json, warehouse_h2



@pytest.fixture
def no_work(monkeypatch):
    """Fail the test if the audit starts a plan check, a strategy check or a solver."""
    def started(what):
        def boom(*a, **k):
            raise AssertionError(f"{what} was started for a bundle beyond the limits")
        return boom
    for mod, name in (("rimmp_fm.check.plan", "check_plan"),
                      ("rimmp_fm.check.strategy", "check_outcome"),
                      ("rimmp_fm.certify.auditing.rerun", "rerun"),
                      ("rimmp_fm.certify.braking.discharge", "discharge")):
        monkeypatch.setattr(importlib.import_module(mod), name, started(f"{mod}.{name}"))


@pytest.fixture(scope="module")
def h2_bundle(built_bundle, tmp_path_factory):
    """The honest unrealizable warehouse bundle (horizon 2): refuted pairs recorded
    (built once per session, tests/conftest.py)."""
    return warehouse_h2(built_bundle, tmp_path_factory.mktemp("h2")).path


def _copy(src, tmp_path):
    import shutil
    dst = tmp_path / "b"
    shutil.copytree(src, dst)
    return dst


def _rejected(b, file, text, **kw):
    res = rimmp_fm.audit(b, **kw)
    assert res.exit_code == 2, res.lines()
    assert [(f.file, f.code) for f in res.failures] == [(file, "malformed")], res.lines()
    assert text in res.failures[0].reason and "exceeds the audit's limit of" in \
        res.failures[0].reason, res.failures[0].reason
    return res


def _spec_edit(b, edit):
    spec = b / "spec.rimmp"
    spec.write_text(edit(spec.read_text()))
    rehash(b)


# ------------------------------------------------------------ the outcome graph
def test_a_strategy_with_too_many_nodes_is_refused_before_it_is_checked(tmp_path, no_work):
    b = copy_bundle("warehouse", tmp_path)
    extra = LIMITS.strategy_nodes + 1
    edit_json(b / "strategy.json", lambda d: d["nodes"].extend(
        {"id": 10 ** 6 + i, "state": d["nodes"][0]["state"], "turn": "env"} for i in range(
            extra - len(d["nodes"]))))
    rehash(b)
    _rejected(b, "strategy.json", f"{extra:,} nodes")


def test_a_strategy_with_too_many_edges_is_refused(tmp_path, no_work):
    b = copy_bundle("warehouse", tmp_path)
    n = LIMITS.strategy_edges + 1
    edit_json(b / "strategy.json", lambda d: d["edges"].extend(
        [i % len(d["nodes"]), 0, "idle"] for i in range(n - len(d["edges"]))))
    rehash(b)
    _rejected(b, "strategy.json", f"{n:,} edges")


def test_a_node_with_too_many_successors_is_refused(tmp_path, no_work):
    b = copy_bundle("warehouse", tmp_path)
    edit_json(b / "strategy.json", lambda d: d["edges"].extend(
        [d["nodes"][0]["id"], d["nodes"][1]["id"], "idle"] for _ in range(LIMITS.successors)))
    rehash(b)
    _rejected(b, "strategy.json", "successors of node")


def test_too_many_computed_moves_are_refused(tmp_path, no_work):
    b = copy_bundle("warehouse", tmp_path)
    edit_json(b / "strategy.json", lambda d: d["moves"].extend(
        [{"source": {}, "target": {}, "plan": {}}] * (LIMITS.computed_moves + 1
                                                      - len(d["moves"]))))
    rehash(b)
    _rejected(b, "strategy.json", f"{LIMITS.computed_moves + 1:,} computed moves")


def test_too_many_opponent_moves_to_enumerate_are_refused(tmp_path, no_work):
    """5,000 states, an environment command enabled everywhere that primes s (5,000
    moves, + 1 for idle) and 200 environment nodes: 1,000,200 effect evaluations."""
    b = copy_bundle("relay", tmp_path)
    _spec_edit(b, lambda t: t.replace("0..3", "0..4999").replace("s < 3", "s < 4999")
               .replace("reset: s = 3", "reset: true"))
    edit_json(b / "strategy.json", lambda d: d["nodes"].extend(
        {"id": 10 ** 6 + i, "state": {"s": i}, "turn": "env"} for i in range(200)))
    rehash(b)
    _rejected(b, "strategy.json", "move evaluations")


def test_a_guard_that_never_holds_enumerates_nothing(tmp_path):
    """The same bundle with the command's guard false at those nodes is not refused."""
    b = copy_bundle("relay", tmp_path)
    _spec_edit(b, lambda t: t.replace("0..3", "0..4999").replace("s < 3", "s < 4999")
               .replace("s = 3", "s = 4999"))
    edit_json(b / "strategy.json", lambda d: d["nodes"].extend(
        {"id": 10 ** 6 + i, "state": {"s": i}, "turn": "env"} for i in range(200)))
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1 and res.usage["move_work"] < 10_000, res.lines()


def test_too_many_atom_evaluations_are_refused(tmp_path, no_work):
    """95,000 nodes, each labelled with the 11 atoms of the objective."""
    b = copy_bundle("relay", tmp_path)
    atoms = " | ".join(["s = 3"] * 11)
    _spec_edit(b, lambda t: t.replace("guarantee G F s = 3", f"guarantee G F ({atoms})"))
    edit_json(b / "strategy.json", lambda d: d["nodes"].extend(
        {"id": 10 ** 6 + i, "state": {"s": 0}, "turn": "sys"} for i in range(95_000)))
    rehash(b)
    _rejected(b, "strategy.json", "atom evaluations")


def test_an_objective_beyond_the_size_limit_is_refused(tmp_path, no_work):
    b = copy_bundle("relay", tmp_path)
    big = " & ".join(["G F s = 3"] * 300)
    _spec_edit(b, lambda t: t.replace("guarantee G F s = 3", f"guarantee {big}"))
    _rejected(b, "spec.rimmp", "formula nodes in the mission's objective")


def test_a_mission_state_space_beyond_the_limit_is_refused(tmp_path, no_work):
    b = copy_bundle("relay", tmp_path)
    _spec_edit(b, lambda t: t.replace("0..3", f"0..{LIMITS.mission_states}"))
    _rejected(b, "spec.rimmp", f"{LIMITS.mission_states + 1:,} mission states")


def test_a_command_with_too_many_moves_per_state_is_refused(tmp_path, no_work):
    b = copy_bundle("relay", tmp_path)
    _spec_edit(b, lambda t: t.replace("0..3", f"0..{LIMITS.state_moves}"))
    _rejected(b, "spec.rimmp", "moves enumerated per state for the")


# ------------------------------------------------------------ refuted pairs
def test_too_many_recorded_refuted_pairs_are_refused(h2_bundle, tmp_path, no_work):
    b = _copy(h2_bundle, tmp_path)
    edit_json(b / "refuted.json", lambda d: d["pairs"].extend(
        [d["pairs"][0]] * (LIMITS.refuted_pairs + 1 - len(d["pairs"]))))
    rehash(b)
    _rejected(b, "refuted.json", f"{LIMITS.refuted_pairs + 1:,} refuted pairs")


def test_more_relied_on_pairs_than_the_limit_are_refused_before_any_rerun(h2_bundle, tmp_path,
                                                                       monkeypatch):
    def boom(*a, **k):
        raise AssertionError("a pair was re-run")
    monkeypatch.setattr(importlib.import_module("rimmp_fm.certify.auditing.rerun"), "rerun", boom)
    monkeypatch.setattr(importlib.import_module("rimmp_fm.certify.braking.discharge"), "discharge",
                        boom)
    honest = rimmp_fm.audit(h2_bundle, use_solvers=False)
    used = honest.usage["rerun_pairs"]
    assert honest.ok and used >= 2
    _rejected(h2_bundle, "refuted.json", f"{used:,} refuted pairs relied on",
              limits=dataclasses.replace(LIMITS, rerun_pairs=used - 1))


def test_a_mission_horizon_beyond_the_limit_is_refused(tmp_path, no_work):
    """The mission's horizon is the K range every refuted pair is re-run over."""
    b = copy_bundle("warehouse", tmp_path)
    _spec_edit(b, lambda t: t.replace("horizon 12", f"horizon {LIMITS.horizon + 1}"))
    _rejected(b, "spec.rimmp", "as the mission's horizon")


# ------------------------------------------------------------ problems and plans
def test_a_problem_horizon_beyond_the_limit_is_refused(tmp_path, no_work):
    b = copy_bundle("zigzag", tmp_path)
    _spec_edit(b, lambda t: t.replace("horizon 20", f"horizon {LIMITS.horizon + 1}"))
    _rejected(b, "spec.rimmp", f"{LIMITS.horizon + 1:,} as the horizon of problem reach")


def test_a_plan_with_more_steps_than_any_k_is_refused(tmp_path, no_work):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "plans/reach.json", lambda d: d["actions"].extend(
        ["move"] * LIMITS.horizon))
    rehash(b)
    _rejected(b, "plans/reach.json", "actions in a plan")


def test_a_tunnel_with_too_many_half_planes_is_refused(tmp_path, no_work):
    b = copy_bundle("zigzag", tmp_path)
    edit_json(b / "plans/reach.json", lambda d: d["tunnels"][0].extend(
        [d["tunnels"][0][0]] * LIMITS.tunnel_halfplanes))
    rehash(b)
    _rejected(b, "plans/reach.json", "half-planes in a tunnel")


def test_plan_checks_against_too_much_geometry_are_refused(tmp_path, no_work):
    """2,000 boxes (8,000 vertices) and 64 half-planes in each of the 10 tunnels."""
    b = copy_bundle("zigzag", tmp_path)
    boxes = "".join(f"obstacle x{i} box({i % 19}.{i % 7}, 0.5, {i % 19}.{i % 7 + 1}, 0.6)\n"
                    for i in range(2000))
    _spec_edit(b, lambda t: t.replace("region exit", boxes + "region exit"))
    edit_json(b / "plans/reach.json", lambda d: [t.extend([t[0]] * (64 - len(t)))
                                                  for t in d["tunnels"]])
    rehash(b)
    _rejected(b, "plans/reach.json", "plan checks")


def test_too_many_problems_are_refused(tmp_path, no_work):
    b = copy_bundle("zigzag", tmp_path)
    i = (b / "spec.rimmp").read_text().index("problem reach")
    block = (b / "spec.rimmp").read_text()[i:]
    _spec_edit(b, lambda t: t + "".join(block.replace("problem reach", f"problem p{j}")
                                        for j in range(LIMITS.problems)))
    _rejected(b, "spec.rimmp", f"{LIMITS.problems + 1:,} problems")


def test_too_many_robots_are_refused(tmp_path, no_work):
    b = copy_bundle("zigzag", tmp_path)
    text = (b / "spec.rimmp").read_text()
    i, j = text.index("robot R1"), text.index("task go")
    block = text[i:j]
    _spec_edit(b, lambda t: t.replace("task go", "".join(
        block.replace("robot R1", f"robot Q{k}") for k in range(LIMITS.robots)) + "task go"))
    _rejected(b, "spec.rimmp", f"{LIMITS.robots + 1:,} robots")


def test_a_spec_copy_beyond_the_size_limit_is_refused_before_it_is_parsed(tmp_path, no_work,
                                                                          monkeypatch):
    def boom(*a, **k):
        raise AssertionError("the spec was parsed")
    monkeypatch.setattr(importlib.import_module("rimmp_fm.lang.load"), "load_spec", boom)
    b = copy_bundle("zigzag", tmp_path)
    _spec_edit(b, lambda t: t + ("# padding\n" * (LIMITS.spec_bytes // 10 + 1)))
    _rejected(b, "spec.rimmp", "for the spec copy")


def test_the_command_line_exits_2_and_names_the_file_and_the_limit(tmp_path, no_work, capsys):
    from rimmp_fm.cli.main import main
    b = copy_bundle("zigzag", tmp_path)
    _spec_edit(b, lambda t: t.replace("horizon 20", f"horizon {LIMITS.horizon + 1}"))
    assert main(["audit", str(b), "--quiet"]) == 2
    out = capsys.readouterr().out
    assert "spec.rimmp: 257 as the horizon of problem reach exceeds the audit's limit of 256" \
        in out


# ------------------------------------------------------------ honest bundles at the limits
@pytest.mark.parametrize("bundle", ["zigzag", "warehouse", "relay", "tug", "h2"])
def test_an_honest_bundle_exactly_at_every_limit_passes_and_one_below_is_refused(
        bundle, h2_bundle, tmp_path):
    """Each limit set to exactly what the bundle needs: the audit passes; one less:
    refused, naming that limit's count."""
    from bundle_cases import CERTS
    b = h2_bundle if bundle == "h2" else CERTS / bundle
    honest = rimmp_fm.audit(b, use_solvers=False)
    assert honest.ok, honest.lines()
    usage = {k: n for k, n in honest.usage.items() if n > 0}
    assert usage, "the audit measured nothing"
    tight = dataclasses.replace(LIMITS, **usage)
    assert rimmp_fm.audit(b, use_solvers=False, limits=tight).ok
    for key, n in usage.items():
        res = rimmp_fm.audit(b, use_solvers=False,
                             limits=dataclasses.replace(LIMITS, **{key: n - 1}))
        assert res.exit_code == 2 and f"exceeds the audit's limit of {n - 1:,}" in \
            res.failures[0].reason, (key, res.lines())


def test_honest_bundles_stay_far_below_the_limits(h2_bundle):
    """The defaults leave at least 8x headroom over every committed bundle."""
    from bundle_cases import BUNDLES, CERTS
    for b in [CERTS / n for n in BUNDLES] + [h2_bundle]:
        usage = rimmp_fm.audit(b, use_solvers=False).usage
        for key, n in usage.items():
            assert 8 * n <= getattr(LIMITS, key), (b.name, key, n)


def test_the_limits_are_one_frozen_record():
    with pytest.raises(dataclasses.FrozenInstanceError):
        LIMITS.strategy_nodes = 10 ** 9
    assert isinstance(LIMITS, AuditLimits)


# ------------------------------------------------------------ the solver budget
def test_an_unsat_claim_not_re_run_within_the_budget_is_not_re_checked_never_confirmed(
        tmp_path):
    from bundle_cases import strip_unsat
    b = copy_bundle("zigzag", tmp_path)
    strip_unsat(b)       # without its unsat certificates the claim rests on the re-run
    res = rimmp_fm.audit(b, solver_budget=1e-6)
    assert res.ok, res.lines()
    by = {(v.claim, v.statement): v for v in res.verdicts}
    v = by[("problem reach", "no plan with K < 10")]
    assert v.verdict == "not re-checked" and "solver budget of 1e-06 s ran out" in v.detail
    assert not any(v.verdict == "confirmed" for v in res.verdicts)
    # the lemmas stay certified by their exact certificates, whatever the solvers did
    assert {str(v.verdict) for v in res.verdicts if v.claim.startswith("braking")} == \
        {"certified"}


def test_refuted_pairs_with_certificates_are_certified_without_solvers(h2_bundle):
    res = rimmp_fm.audit(h2_bundle, use_solvers=False)
    assert res.ok, res.lines()
    part = next(v for v in res.verdicts if v.statement.startswith("no other system move"))
    assert part.verdict == "certified" and "unsat certificates" in part.detail


def test_a_tampered_pair_certificate_fails_the_mission_claim(h2_bundle, tmp_path):
    b = _copy(h2_bundle, tmp_path)
    edit_json(b / "unsat/pair-0/k1.json", lambda c: c["steps"][-1][2].pop())
    rehash(b)
    res = rimmp_fm.audit(b, use_solvers=False)
    assert res.exit_code == 1
    assert any(f.claim == "mission" and f.file == "unsat/pair-0/k1.json" for f in res.failures)


def test_refuted_pairs_not_re_run_within_the_budget_are_not_re_checked(h2_bundle, tmp_path):
    b = _copy(h2_bundle, tmp_path)
    shutil.rmtree(b / "unsat")       # without certificates the pairs rest on the re-run
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False, solver_budget=1e-6)
    assert res.ok, res.lines()
    part = next(v for v in res.verdicts if v.statement.startswith("no other system move"))
    assert part.verdict == "not re-checked" and "0 of 3 pair(s)" in part.detail \
        and "budget" in part.detail


def test_a_generous_budget_confirms_the_refuted_pairs(h2_bundle, tmp_path):
    b = _copy(h2_bundle, tmp_path)
    shutil.rmtree(b / "unsat")
    rehash(b)
    res = rimmp_fm.audit(b, lemmas=False, solver_budget=600.0, rerun_timeout=300.0)
    assert res.ok, res.lines()
    part = next(v for v in res.verdicts if v.statement.startswith("no other system move"))
    assert part.verdict == "confirmed"


def test_the_budget_does_not_hide_a_plan_the_rerun_finds(tmp_path):
    """A forged "no plan within K_max" with a plan at K = 10: a budget big enough to
    reach K = 10 refutes it (failed), and a budget that runs out first says not
    re-checked — it never says confirmed."""
    from rimmp_fm.check.claims import ProblemClaim
    from rimmp_fm.status import SolverStatus
    b = copy_bundle("zigzag", tmp_path)
    claim = ProblemClaim("reach", SolverStatus.UNSAT, None, 20, False,
                         (("z3", (SolverStatus.UNSAT,) * 21), ("cvc5", (SolverStatus.UNSAT,) * 21)))
    edit_json(b / "manifest.json", lambda m: m["claims"].__setitem__(0, claim.to_json()))
    (b / "plans/reach.json").write_text(json_dump({
        "problem": "reach", "status": "unsat", "k_max": 20, "backend": "z3",
        "horizons": [{"k": k, "status": "unsat"} for k in range(21)]}))
    from test_audit_attacks import _rewrite_readme
    _rewrite_readme(b)
    rehash(b)
    short = rimmp_fm.audit(b, lemmas=False, solver_budget=1e-6)
    assert not any(v.verdict == "confirmed" for v in short.verdicts)
    full = rimmp_fm.audit(b, lemmas=False, solver_budget=600.0, rerun_timeout=300.0)
    assert full.exit_code == 1
    assert any("finds a plan at K = 10" in f.reason for f in full.failures)


def test_the_command_line_gives_the_default_budget_and_takes_another(monkeypatch):
    from bundle_cases import CERTS
    from rimmp_fm.certify.auditing import auditor
    from rimmp_fm.cli.main import main
    seen = []
    real = auditor.audit

    def spy(*a, **k):
        seen.append(k.get("solver_budget"))
        return real(*a, **{**k, "use_solvers": False})
    monkeypatch.setattr(auditor, "audit", spy)
    assert main(["audit", str(CERTS / "relay"), "--quiet"]) == 0
    assert main(["audit", str(CERTS / "relay"), "--quiet", "--solver-budget", "90"]) == 0
    assert seen == [LIMITS.solver_seconds, 90.0]


def json_dump(d):
    import json
    return json.dumps(d, indent=1) + "\n"


def test_an_unlisted_strategy_file_is_counted_too(tmp_path, no_work):
    """A file left out of the manifest fails the hashes, and is still counted
    before the checks that would read it."""
    b = copy_bundle("warehouse", tmp_path)
    extra = LIMITS.strategy_nodes + 1
    edit_json(b / "strategy.json", lambda d: d["nodes"].extend(
        {"id": 10 ** 6 + i, "state": d["nodes"][0]["state"], "turn": "env"} for i in range(
            extra - len(d["nodes"]))))
    edit_json(b / "manifest.json", lambda m: m["files"].pop("strategy.json"))
    res = rimmp_fm.audit(b)
    assert res.exit_code == 2
    assert any(f.file == "strategy.json" and f"{extra:,} nodes exceeds" in f.reason
               for f in res.failures), res.lines()
