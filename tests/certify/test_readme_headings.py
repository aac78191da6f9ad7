"""README.txt puts each part of a claim under the heading of the audit's verdict
for it, and suggests solver commands that pip installs."""
from __future__ import annotations

import re

from rimmp_fm.check.claims import MissionClaim, ProblemClaim
from rimmp_fm.certify.bundle.readme import readme_text
from rimmp_fm.status import GameStatus, SolverStatus

RESULTS = {"robots": [], "lemmas": [], "recorded_steps": []}
U, S = SolverStatus.UNSAT, SolverStatus.SAT


def _groups(claims) -> dict[str, list[str]]:
    text = readme_text({"spec": "t", "tool_version": "0", "claims": claims}, RESULTS)
    out, head = {}, None
    for line in text.splitlines():
        if re.match(r"^[A-Z][A-Z ]+:", line):
            head = line.split(":")[0]
            out[head] = []
        elif head and line.startswith("  * "):
            out[head].append(line[4:])
        elif not line.strip():
            head = None
    return out


def test_a_shortest_plan_is_certified_and_no_shorter_plan_confirmed():
    c = ProblemClaim("reach", S, 3, 5, True, (("z3", (U, U, U, S)), ("cvc5", (U, U, U))))
    g = _groups([c.to_json()])
    assert g["CERTIFIED"] == ["problem reach: plan K=3"]
    assert g["CONFIRMED BY TWO SOLVERS"] == ["problem reach: no plan with K < 3 "
                                             "(confirmed by z3 and cvc5)"]
    assert not g["CLAIMED ONLY OR NOT DECIDED"]


def test_a_shortest_plan_with_unsat_certificates_is_certified_in_both_parts():
    certs = tuple(f"unsat/reach/k{k}.json" for k in range(3))
    c = ProblemClaim("reach", S, 3, 5, True, (("z3", (U, U, U, S)),), certs)
    g = _groups([c.to_json()])
    assert g["CERTIFIED"] == ["problem reach: plan K=3", "problem reach: no plan with K < 3 "
                              "(certified by unsat certificates)"]
    assert not g["CONFIRMED BY TWO SOLVERS"] and not g["CLAIMED ONLY OR NOT DECIDED"]


def test_a_shorter_plan_on_one_solvers_word_is_claimed_only():
    c = ProblemClaim("reach", S, 2, 5, True, (("z3", (U, U, S)),))
    g = _groups([c.to_json()])
    assert g["CERTIFIED"] == ["problem reach: plan K=2"]
    assert g["CLAIMED ONLY OR NOT DECIDED"] == ["problem reach: no plan with K < 2"]


def test_an_unrealizable_mission_over_computed_moves_is_certified_and_confirmed():
    c = MissionClaim(GameStatus.UNREALIZABLE, computed=True, refuted=4)
    g = _groups([c.to_json()])
    assert g["CERTIFIED"] == ["mission: unrealizable: the counter-strategy against the "
                              "recorded system moves"]
    assert g["CONFIRMED BY TWO SOLVERS"] == ["mission: no other system move: 4 refuted pair(s)"]
    assert not g["CLAIMED ONLY OR NOT DECIDED"]


def test_the_suggested_solver_commands_are_ones_pip_installs():
    text = readme_text({"spec": "t", "tool_version": "0", "claims": []}, RESULTS)
    assert "cvc5 --incremental" not in text
    assert "`z3 lemmas/FILE.smt2`" in text
    assert "python -m rimmp_fm.certify.braking._solve cvc5 lemmas/FILE.smt2 nl-cov=false" in text


def test_the_suggested_cvc5_command_runs_a_lemma_file():
    import subprocess
    import sys
    from pathlib import Path
    bundle = Path(__file__).resolve().parents[2] / "certificates" / "relay"
    r = subprocess.run([sys.executable, "-m", "rimmp_fm.certify.braking._solve", "cvc5",
                        "lemmas/universal-L1_margin.smt2", "nl-cov=false"], cwd=bundle,
                       capture_output=True, text=True, timeout=600)
    answers = [line for line in r.stdout.splitlines() if line.startswith("answer: ")]
    assert r.returncode == 0 and answers == ["answer: sat", "answer: unsat"], r.stdout
