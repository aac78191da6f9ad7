"""Custom supervisor margins, decided exactly by the trusted core: sound ones certified,
unsound ones refuted by an exact counterexample that, replayed numerically, really
lets the robot's disc reach an obstacle point while it still moves."""
from fractions import Fraction as F
from types import SimpleNamespace

import pytest

import rimmp_fm
import rimmp_fm.lang.margin
from rimmp_fm.certify.braking import certs
from rimmp_fm.check.brakingmargin import MARGIN_ID
from rimmp_fm.certify.braking.obligations import lemma_set
from rimmp_fm.cli.main import main
from rimmp_fm.errors import SpecError

SPEC = """\
spec margins
workspace box(0, 0, 20, 4)
robot Rb controllable {{
  radius 0.25  accel -1 .. 0.5  speed 0 .. 1  delay 0.1
  start (1, 1, 0)
  supervisor margin {margin}
}}
moving_obstacles speed 0.8
task go for Rb {{ action move {{ }} }}
problem cross for Rb using go {{
  goal px >= 15
  horizon 1
}}
"""
SEED = "v*v/(2*B) + V*v/B + D_s + (A/B + 1)*(A*eps*eps/2 + eps*(v + V))"
SOUND = {"the seed's margin": SEED,
         "the seed's margin plus half a metre": SEED + " + 0.5",
         "twice the stopping distance": "2*(v*v/(2*B) + V*v/B + D_s)"
                                        " + (A/B + 1)*(A*eps*eps/2 + eps*(v + V))"}
UNSOUND = {"dropping eps(v + V)": "v*v/(2*B) + V*v/B + D_s + (A/B + 1)*(A*eps*eps/2)",
           "dropping the (A/B + 1) factor": "v*v/(2*B) + V*v/B + D_s + A*eps*eps/2 + eps*(v + V)",
           "ignoring V": "v*v/(2*B) + D_s + (A/B + 1)*(A*eps*eps/2 + eps*v)"}


def margin_lemma(margin: str):
    spec = rimmp_fm.load_spec(SPEC.format(margin=margin))
    entries, robots = lemma_set(spec)
    assert robots[0]["margin"]
    return next(lem for _, lem in entries if lem.id == MARGIN_ID)


@pytest.mark.parametrize("name", SOUND)
def test_a_sound_margin_is_certified_by_the_exact_decision(name):
    lem = margin_lemma(SOUND[name])
    doc = certs.certificate_for(lem)
    assert "refutation" not in doc
    v = certs.check(lem, doc)
    assert v.status == "certified", v.failures


def replay(cex, dt=1e-5) -> float:
    """Float replay on one axis: the robot accelerates with a for t, then brakes with
    -B until it stops; the obstacle point comes at V the whole time.  Returns the
    smallest gap (minus the robot's radius) while the robot moves."""
    A, B, V, Ds = (float(cex[k]) for k in ("A", "B", "V", "Ds"))
    v, a, t, gap = (float(cex[k]) for k in ("v", "a", "t", "d"))
    worst, clock = gap - Ds, 0.0
    while v > 0 or clock < t:
        acc = a if clock < t else -B
        step = min(dt, t - clock) if clock < t else dt
        move = max(0.0, v * step + acc * step * step / 2)
        v = max(0.0, v + acc * step)
        gap -= move + V * step
        clock += step
        worst = min(worst, gap - Ds)
        if clock >= t and v == 0:
            break
    return worst


@pytest.mark.parametrize("name", UNSOUND)
def test_an_unsound_margin_is_refuted_and_its_counterexample_collides(name):
    lem = margin_lemma(UNSOUND[name])
    doc = certs.certificate_for(lem)
    assert certs.check(lem, doc).status == "refuted"
    values = {k: F(x) for k, x in doc["refutation"]["values"].items()}
    cex = {**lem.params, **values}
    assert cex["d"] > float(rimmp_fm.lang.margin.value(lem_tree(UNSOUND[name]), env(cex)))
    assert not lem.holds_at(cex)
    # the margin's safe guard lets the robot accelerate, and it cannot stop in time
    assert replay(cex) < 0, (name, cex)


def lem_tree(margin: str):
    return rimmp_fm.load_spec(SPEC.format(margin=margin)).robot("Rb").margin


def env(cex):
    return {"A": cex["A"], "B": cex["B"], "eps": cex["eps"], "V": cex["V"], "D_s": cex["Ds"],
            "v": cex["v"]}


def test_the_seed_margin_replayed_at_its_guard_does_not_collide():
    """The replay is not biased towards collisions: at the worst case of the sound
    margin (d just above S(v), full acceleration for the whole cycle) it stays clear."""
    lem = margin_lemma(SEED)
    p = lem.params
    for v in (F(0), F(1, 2), F(1)):
        S = rimmp_fm.lang.margin.value(lem_tree(SEED), env({**p, "v": v}))
        cex = {**p, "v": v, "a": p["A"], "t": p["eps"], "d": S + F(1, 10 ** 4)}
        assert replay(cex) > 0


def test_rimmp_check_exits_1_and_prints_the_counterexample(tmp_path, capsys):
    path = tmp_path / "unsound.rimmp"
    path.write_text(SPEC.format(margin=UNSOUND["ignoring V"]))
    assert main([str(path), "--out", str(tmp_path / "b"), "--quiet", "--jobs", "2"]) == 1
    out = capsys.readouterr().out
    assert "REFUTED" in out and "exact counterexample: A = 1/2, B = 1, eps = 1/10, V = 4/5" in out
    assert all(f" {x} = " in out for x in ("D_s", "v", "a", "t", "d", "d'"))


@pytest.mark.parametrize("margin, where, message", [
    ("v*v/(2*B) + Dz", (6, 33), "'Dz' is none of them"),
    ("v*v/(2*v) + D_s", (6, 21), "divides by an expression in v"),
    ("v*v/(2*B) +", (7, 1), ""),                  # the syntax error is at the next token
])
def test_a_bad_margin_is_a_positioned_error(margin, where, message):
    with pytest.raises(SpecError) as e:
        rimmp_fm.load_spec(SPEC.format(margin=margin))
    assert (e.value.line, e.value.column) == where and message in str(e.value)


def test_simulate_uses_the_robots_margin():
    from rimmp_fm.motion.supervisor import Supervisor, custom_margin
    spec = rimmp_fm.load_spec(SPEC.format(margin=UNSOUND["ignoring V"]))
    lim = SimpleNamespace(A=0.5, B=1.0, eps=0.1, radius=0.25)
    m = custom_margin(spec.robot("Rb"), lim, 0.8)
    sup = Supervisor(0.5, 1.0, 0.1, 0.8, 0.25, margin=m)
    default = Supervisor(0.5, 1.0, 0.1, 0.8, 0.25)
    for v in (0.0, 0.5, 1.0):
        assert float(sup.S(v)) == pytest.approx(v * v / 2 + 0.25 + 1.5 * (0.5 * 0.01 / 2 + 0.1 * v))
        assert float(sup.S(v)) < float(default.S(v))          # it ignores V: smaller


# ------------------------------------------------------------ decided exactly
DIP = SEED + " + (v - 1/3)*(v - 1/3) - 1/1000000"         # below S(v) only near v = 1/3
BEYOND_TEMPLATE = SEED + " + v*v*(v - 2)*(v - 2)"           # degree 4: sound, not the LP's


def test_a_dip_between_grid_points_is_refuted_with_an_exact_counterexample():
    from rimmp_fm.check.brakingmargin import coeffs, decide, difference
    lem = margin_lemma(DIP)
    dec = decide(coeffs(difference(lem)))
    assert not dec.holds and abs(dec.v - F(1, 3)) < F(1, 1000)     # inside the dip
    doc = certs.certificate_for(lem)
    assert certs.check(lem, doc).status == "refuted"
    cex = {**lem.params, **{k: F(x) for k, x in doc["refutation"]["values"].items()}}
    assert not lem.holds_at(cex) and cex["v"] == dec.v


def test_a_sound_margin_outside_the_old_template_is_certified_without_a_solver():
    from rimmp_fm.check.brakingmargin import coeffs, decide, difference
    lem = margin_lemma(BEYOND_TEMPLATE)
    assert decide(coeffs(difference(lem))).holds
    doc = certs.certificate_for(lem)
    assert "refutation" not in doc and certs.check(lem, doc).status == "certified"
    forged = {**doc, "margin": {**doc["margin"], "decision": {
        **doc["margin"]["decision"], "roots_in_(0,inf)": 1}}}
    assert certs.check(lem, forged).status == "failed"        # re-derived and compared


@pytest.mark.parametrize("D, holds", [
    ([], True), ([F(0), F(0), F(1)], True),                        # v²
    ([F(1), F(-2), F(1)], True),                                   # (v - 1)², a double root
    ([F(-1), F(0), F(1)], False),                                  # v² - 1 < 0 on [0, 1)
    ([F(0), F(-1)], False),                                        # -v
    ([F(6), F(-5), F(1)], False),                                  # (v - 2)(v - 3)
    ([F(1), F(-3), F(3), F(-1)], False),                           # (1 - v)³
    ([F(4), F(0), F(-5), F(0), F(1)], False),                      # (v² - 1)(v² - 4)
    ([F(1), F(2), F(1)], True),                                    # (v + 1)²: roots < 0
])
def test_the_one_variable_decision_is_exact(D, holds):
    from rimmp_fm.check.brakingmargin import decide, value
    dec = decide(D)
    assert dec.holds == holds
    if not holds:
        assert dec.v >= 0 and value(D, dec.v) < 0


def _bundle_verdicts(tmp_path, margin: str):
    path = tmp_path / "m.rimmp"
    path.write_text(SPEC.format(margin=margin))
    out = tmp_path / "bundle"
    main([str(path), "--out", str(out), "--quiet", "--jobs", "2"])
    res = rimmp_fm.audit(out, lemmas=False, solvers=())
    return res, {v.claim: v.verdict for v in res.verdicts}


def test_a_sound_non_template_margin_bundle_passes_its_own_audit(tmp_path):
    res, verdicts = _bundle_verdicts(tmp_path, BEYOND_TEMPLATE)
    assert not res.failures, res.lines()
    assert verdicts["braking invariant (robot Rb)"] == "certified"
    assert verdicts["braking invariant (universal)"] == "certified"


def test_a_refuted_robot_scope_leaves_the_universal_claim_certified(tmp_path):
    res, verdicts = _bundle_verdicts(tmp_path, DIP)
    assert not res.failures, res.lines()      # an honest refutation is not a forgery
    assert verdicts["braking invariant (universal)"] == "certified"
    assert verdicts["braking invariant (robot Rb)"] == "certified"     # refuted, exactly
    manifest = (tmp_path / "bundle/manifest.json").read_text()
    assert "REFUTED" in manifest and "disputed" not in manifest


def test_a_disputed_lemma_set_never_prints_as_holding():
    from rimmp_fm.check.claims import LemmaClaim, LemmaStatus, claim_from_json
    c = LemmaClaim("robot Rb", LemmaStatus.REFUTED, ("lemmas/results.json",), (),
                   confirmed="now")
    d = c.to_json()
    assert d["claim"].startswith("DISPUTED") and "hold" not in d["claim"]
    assert d["certified"] is False and d["evidence"] == "disputed"
    assert claim_from_json(d) == c


def test_a_refuted_scopes_counterexample_must_be_the_one_the_core_rechecked(tmp_path):
    """The manifest's counterexample of a refuted scope is shown as "re-checked": it must
    be the refutation the core checked, not any values the bundle's author writes."""
    import json

    from rimmp_fm.certify.bundle.bundle import rehash
    _bundle_verdicts(tmp_path, DIP)
    out = tmp_path / "bundle"
    m = json.loads((out / "manifest.json").read_text())
    claim = next(c for c in m["claims"] if c.get("counterexample"))
    first = sorted(claim["counterexample"])[-1]
    claim["counterexample"][first] = "12345"
    (out / "manifest.json").write_text(json.dumps(m, indent=1) + "\n")
    rehash(out)
    res = rimmp_fm.audit(out, lemmas=False, solvers=())
    assert not res.ok
    assert any("counterexample is not the one the trusted core re-checked" in f.reason
               for f in res.failures), res.lines()


# ------------------------------------------------------------ the reduction to L2c, checked
def _scope(margin: str):
    """The margin lemma of ``margin`` and its scope's lemmas by id."""
    spec = rimmp_fm.load_spec(SPEC.format(margin=margin))
    entries, _ = lemma_set(spec)
    lem = next(lem for _, lem in entries if lem.id == MARGIN_ID)
    return lem, {x.id: x for _, x in entries if x.scope == lem.scope}, entries


@pytest.mark.parametrize("name", SOUND)
def test_a_sound_margins_reduction_to_l2c_is_checked_exactly(name):
    from rimmp_fm.check.brakingmargin import reduction_failures
    lem, scope, _ = _scope(SOUND[name])
    assert reduction_failures(lem, scope) == []


def test_a_reduction_that_does_not_hold_is_refused():
    """"D >= 0 gives the lemma from L2c" is checked, not assumed: without L2c, with an
    L2c whose conclusion or guard is another, or a margin guard that is not d > M(v),
    the reduction fails."""
    import dataclasses
    from rimmp_fm.check.brakingmargin import reduction_failures
    from rimmp_fm.check.brakingterm import gt, num, sym
    lem, scope, _ = _scope(SOUND["the seed's margin plus half a metre"])
    l2c = scope["L2c_accel_step"]
    assert "L2c_accel_step" in reduction_failures(
        lem, {k: x for k, x in scope.items() if k != "L2c_accel_step"})[0]
    other = dataclasses.replace(l2c, conclusion=gt(sym("d1"), num(0)))
    assert any("conclusion is not L2c's" in w
               for w in reduction_failures(lem, {**scope, "L2c_accel_step": other}))
    weaker = dataclasses.replace(lem, hypotheses=tuple(
        (label, gt(sym("d"), num(0)) if label == "d > M(v)" else h)
        for label, h in lem.hypotheses))
    assert any("not L2c's plus 2B" in w for w in reduction_failures(weaker, scope))


def test_the_audit_refuses_a_margin_whose_reduction_is_not_in_its_scope(tmp_path):
    """The core's lemma audit of a sound margin's scope certifies it; the same scope
    with L2c taken out certifies the margin no more (its reduction rests on L2c)."""
    import json
    from rimmp_fm.check.brakingaudit import (audit_lemmas, cert_file, has_certificate_file,
                                             identity_row)
    lem, _, entries = _scope(SOUND["the seed's margin"])
    rows = {}
    for rel, x in entries:
        if x.scope != lem.scope:
            continue
        if not has_certificate_file(x):
            rows[rel] = {"certificate": identity_row()}
        else:
            (tmp_path / cert_file(rel)).parent.mkdir(parents=True, exist_ok=True)
            (tmp_path / cert_file(rel)).write_text(json.dumps(certs.certificate_for(x)))
            rows[rel] = {"certificate": {"status": "certified", "file": cert_file(rel)}}
    mine = [(rel, x) for rel, x in entries if x.scope == lem.scope]
    skip = frozenset({"lemmas/universal-F3_brake_with_A.refutation.json"})
    ok = audit_lemmas(tmp_path, mine, rows, skip)
    assert ok.scopes == {lem.scope: "certified"}, ok.failures
    cut = [(rel, x) for rel, x in mine if x.id != "L2c_accel_step"]
    bad = audit_lemmas(tmp_path, cut, rows, skip)
    assert bad.scopes == {lem.scope: "failed"}
    assert any("does not reduce to L2c" in reason for _, reason, _ in bad.failures)


def test_a_margins_certificate_is_decided_once(monkeypatch):
    """margin_document decides D(v) >= 0 once and writes that decision (it used to
    decide, then decide again inside margin_certificate)."""
    from rimmp_fm.check import brakingaudit, brakingmargin
    calls = []
    real = brakingmargin.decide

    def counted(D, *args, **kwargs):
        calls.append(tuple(D))
        return real(D, *args, **kwargs)
    monkeypatch.setattr(brakingmargin, "decide", counted)
    monkeypatch.setattr(brakingaudit, "decide", counted)
    lem = margin_lemma(SOUND["the seed's margin"])
    doc = brakingaudit.margin_document(lem)
    assert doc["margin"]["decision"]["holds"] is True
    assert len(calls) == 1
