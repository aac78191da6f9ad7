"""The pipeline refuses up front (exit 2, the limit named, nothing written) a spec whose
bundle its own audit would call malformed: the audit's counts of the spec, from the same
AuditLimits record, before any planning or synthesis."""
from __future__ import annotations

from pathlib import Path

import pytest

from rimmp_fm.check.limits import (LIMITS, AuditLimits, SpecBeyondLimit, check_objective,
                                   objective_reason)
from rimmp_fm.check.spot_text import mission_objective
from rimmp_fm.cli.main import main
from rimmp_fm import load_spec

SPECS = Path(__file__).resolve().parents[2] / "specs"

PROBLEM = """spec h
workspace box(0, 0, 10, 10)
region G1 box(8, 8, 9, 9)
robot R1 controllable { radius 0.5 accel -1 .. 1 speed 0 .. 1 delay 0.1 start (1, 1) }
task go for R1 { action move { } }
problem reach for R1 using go {
  goal inside(G1)
  horizon HORIZON
}
"""

# a 60-node guarantee whose negation is F a1 & ... & F a15: 2^15 states for Spot
ATOMS = " & ".join(f"F s = {i}" for i in range(1, 16))
BLOWUP = f"""spec blow
mission {{
  var s : 0..15
  init s = 0
  system {{
    go: true -> true
  }}
  environment {{
    idle: true -> true
  }}
  guarantee !({ATOMS})
}}
"""
# 2^11 states for the negation, 11 for the objective
SMALLER = BLOWUP.replace(ATOMS, " & ".join(f"F s = {i}" for i in range(1, 12)))
# beyond the limits for both outcomes: refused before synthesis
BOTH = BLOWUP.replace(f"!({ATOMS})", "(" + ATOMS.replace("s =", "t =") + f") | !({ATOMS})") \
    .replace("var s : 0..15", "var s : 0..15\n  var t : 0..15")


def _run(tmp_path: Path, text: str, *extra: str):
    spec = tmp_path / "s.rimmp"
    spec.write_text(text, encoding="utf-8")
    out = tmp_path / "bundle"
    code = main(["check", str(spec), "--out", str(out), "--quiet", *extra])
    return code, spec, out


def test_a_horizon_beyond_the_audits_limit_is_refused_at_the_problem(tmp_path, capsys):
    code, spec, out = _run(tmp_path, PROBLEM.replace("HORIZON", "300"))
    err = capsys.readouterr().err
    assert code == 2 and not out.exists()
    assert err.startswith(f"{spec}:6:1: error: 300 as the horizon of problem reach exceeds "
                          f"the audit's limit of {LIMITS.horizon}")
    assert "Traceback" not in err


def test_kmax_beyond_the_audits_limit_is_refused(tmp_path, capsys):
    code, _, out = _run(tmp_path, PROBLEM.replace("HORIZON", "10"), "--kmax", "257")
    err = capsys.readouterr().err
    assert code == 2 and not out.exists()
    assert "--kmax 257: 257 as the option kmax exceeds the audit's limit of 256" in err


def test_an_objective_whose_automata_explode_is_refused_before_synthesis(tmp_path, capsys):
    code, spec, out = _run(tmp_path, BOTH)
    err = capsys.readouterr().err
    assert code == 2 and not out.exists(), err
    assert err.startswith(f"{spec}:12:13: error: ")
    assert "Spot's automaton of the negation of the mission's objective" in err
    assert ("states exceeds the audit's limit of 10,000" in err
            or f"within {LIMITS.objective_cpu} s of CPU" in err)


def test_the_objective_is_counted_by_its_automaton_not_its_nodes():
    m = load_spec(SMALLER).mission           # 2^11 states for the negation, 11 for itself
    usage: dict[str, int] = {}
    small = AuditLimits(objective_states=1_000, objective_cpu=60)
    assert objective_reason(mission_objective(m), "env", small, usage) is None
    with pytest.raises(SpecBeyondLimit) as info:
        check_objective(mission_objective(m), "sys", m.guarantee.pos, small, usage)
    assert info.value.reason == ("2,048 states in Spot's automaton of the negation of the "
                                 "mission's objective exceeds the audit's limit of 1,000")
    assert usage["objective_states"] == 2_048


def test_the_budget_ends_a_translation_that_does_not_fit():
    m = load_spec(BLOWUP).mission
    reason = objective_reason(mission_objective(m), "sys",
                              AuditLimits(objective_cpu=1, objective_states=10**9))
    assert reason is not None and "was not built within 1 s of CPU" in reason


class _Cert:
    def __init__(self, status):
        self.synthesis = type("S", (), {"status": status})()


def test_an_outcome_whose_automaton_is_beyond_the_limits_is_refused_before_writing():
    from rimmp_fm.cli.check import refuse_outcome
    from rimmp_fm.errors import SpecError
    spec = load_spec(SMALLER)
    reasons = {"sys": "2,048 states in Spot's automaton of the negation"}
    refuse_outcome(spec, reasons, _Cert("unrealizable"))       # the audit translates φ
    with pytest.raises(SpecError) as info:
        refuse_outcome(spec, reasons, _Cert("realizable"))     # ... and ¬φ for a strategy
    assert info.value.line == 11 and "could not be audited" in info.value.message


def test_the_audit_counts_the_automaton_of_the_strategy_it_checks():
    from rimmp_fm.check.limits import check_bundle
    spec = load_spec(SMALLER)
    doc = {"owner": "sys", "nodes": [], "edges": []}
    small = AuditLimits(objective_states=1_000, objective_cpu=60)
    with pytest.raises(SpecBeyondLimit) as info:
        check_bundle(spec, {"strategy.json": doc}, small)
    assert info.value.file == "strategy.json"
    check_bundle(spec, {"counter_strategy.json": {**doc, "owner": "env"}}, small)


@pytest.mark.parametrize("name", ["relay", "tug", "warehouse"])
def test_the_shipped_missions_are_far_below_the_objective_limits(name):
    m = load_spec(SPECS / f"{name}.rimmp").mission
    usage: dict[str, int] = {}
    for owner in ("sys", "env"):
        check_objective(mission_objective(m), owner, m.guarantee.pos, LIMITS, usage)
    assert 8 * usage["objective_states"] <= LIMITS.objective_states
