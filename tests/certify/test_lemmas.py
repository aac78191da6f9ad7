"""The braking-invariant lemmas: true ones hold (exactly, at sampled points, and on two
solvers), the deliberately false ones are refuted, and unknown is never unsat."""
import random
from fractions import Fraction as F

import pytest

import rimmp_fm
from rimmp_fm.certify import braking_lemmas, false_brake_with_A
from rimmp_fm.certify.braking.discharge import SolverRun, run_solver, verdict
from rimmp_fm.check.braking import Lemma, robot_params, stopping_distances
from rimmp_fm.check.brakingterm import evaluate, gt, sym

from bundle_cases import SPECS

EXPECT = ["sat", "unsat"]
R1 = {"A": F(1, 2), "B": F(1), "eps": F(1, 10), "V": F(4, 5), "Ds": F(3, 10)}


def by_id(lemmas):
    return {lem.id: lem for lem in lemmas}


def test_the_lemma_set_and_its_witnesses():
    uni, inst = by_id(braking_lemmas()), by_id(braking_lemmas(R1, "robot R1"))
    assert set(uni) == {"L0_seed_margin", "L1_margin", "L2a_accel_margin", "L2b_accel_identity",
                        "L2c_accel_step", "L2d_axis", "L3_brake_step", "L3b_brake_stopped",
                        "L4_no_collision", "L5_passive_safety", "L6a_dI_heading",
                        "L6b_dI_obstacle", "L6c_dI_norm", "L6d_norm_square"}
    # L2d has no parameters; the dI side conditions hold for every parameter value
    assert set(inst) == set(uni) - {"L2d_axis", "L6a_dI_heading", "L6b_dI_obstacle",
                                    "L6c_dI_norm", "L6d_norm_square"}
    for lem in [*uni.values(), *inst.values()]:
        assert all(evaluate(h, lem.witness) for _, h in lem.hypotheses), lem.id
        assert lem.holds_at(lem.witness), lem.id
        text = lem.smt2()
        assert text.count("(check-sat)") == 2 and "(set-logic QF_NRA)" in text
    # the instances have the robot's numbers in place of the parameters
    assert "(declare-fun B () Real)" not in inst["L3_brake_step"].smt2()
    assert "(/ 4.0 5.0)" in inst["L3_brake_step"].smt2()
    assert uni["L2c_accel_step"].uses == ("L2a_accel_margin", "L2b_accel_identity")


def _rand(rng, lo=0, hi=3):
    return F(rng.randint(lo * 8, hi * 8), 8)


def test_accelerate_and_brake_steps_hold_at_sampled_worst_cases():
    """Exact spot checks, independent of any solver: at the tightest d and d'
    allowed by the hypotheses the conclusions of L2c and L3 still hold."""
    rng = random.Random(7)
    l2c, l3 = (by_id(braking_lemmas())[k] for k in ("L2c_accel_step", "L3_brake_step"))
    for _ in range(300):
        p = {"A": _rand(rng), "B": _rand(rng) + F(1, 8), "eps": _rand(rng, 0, 1) + F(1, 16),
             "V": _rand(rng), "Ds": _rand(rng, 0, 1), "v": _rand(rng)}
        B = p["B"]
        s = lambda u: (u * u + 2 * p["V"] * u + 2 * B * p["Ds"]) / (2 * B)  # noqa: E731
        S = lambda u: s(u) + (p["A"] / B + 1) * (p["A"] * p["eps"] ** 2 / 2  # noqa: E731
                                                 + p["eps"] * (u + p["V"]))
        a = -B + (p["A"] + B) * F(rng.randint(0, 8), 8)
        t = p["eps"] * F(rng.randint(0, 8), 8)
        if p["v"] + a * t >= 0:
            d = S(p["v"]) + F(1, 10 ** 6)
            pt = {**p, "a": a, "t": t, "d": d,
                  "d1": d - (p["v"] * t + a * t * t / 2) - p["V"] * t}
            assert l2c.holds_at(pt) and evaluate(l2c.conclusion, pt), pt
        tb = min(t, p["v"] / B)
        d = s(p["v"]) + F(1, 10 ** 6)
        pt = {**p, "t": tb, "d": d, "d1": d - (p["v"] * tb - B * tb * tb / 2) - p["V"] * tb}
        assert l3.holds_at(pt) and evaluate(l3.conclusion, pt), pt


def test_the_seed_typo_brake_with_minus_A_is_false(tmp_path):
    """Braking with -A (A < B) does not keep the invariant: sampling finds a
    counterexample and both solvers find the negated conclusion satisfiable."""
    lem = false_brake_with_A()
    assert lem.expect == "sat"
    cex = {**R1, "v": F(1), "t": F(1, 10)}
    s1 = (1 + 2 * R1["V"] + 2 * R1["B"] * R1["Ds"]) / (2 * R1["B"])
    cex["d"] = s1 + F(1, 10 ** 6)
    cex["d1"] = cex["d"] - (cex["v"] * cex["t"] - R1["A"] * cex["t"] ** 2 / 2) - R1["V"] * cex["t"]
    assert not lem.holds_at(cex)
    path = tmp_path / "false.smt2"
    path.write_text(lem.smt2())
    for solver in ("z3", "cvc5"):
        run = run_solver(solver, path, 2)
        assert run.answers == ["sat", "sat"], (solver, run)
        assert verdict(EXPECT, {solver: run})[0] == "refuted"


def test_accelerating_on_the_stopping_distance_alone_is_false(tmp_path):
    """L2c with d > s(v) instead of the margin d > S(v): z3 finds the countermodel."""
    l2c = by_id(braking_lemmas())["L2c_accel_step"]
    B, V, Ds, v = sym("B"), sym("V"), sym("Ds"), sym("v")
    hyps = tuple((lbl, gt(2 * B * sym("d"), v * v + 2 * V * v + 2 * B * Ds))
                 if lbl == "d > S(v)" else (lbl, h) for lbl, h in l2c.hypotheses)
    weak = Lemma("F2c", "FALSE: no margin", "d > s(v) only", hyps, l2c.conclusion, l2c.witness)
    path = tmp_path / "weak.smt2"
    path.write_text(weak.smt2())
    run = run_solver("z3", path, 2)
    assert run.answers == ["sat", "sat"]
    assert verdict(EXPECT, {"z3": run})[0] == "refuted"


def test_every_true_lemma_is_discharged_by_z3_and_cvc5(tmp_path):
    from rimmp_fm.certify.braking.discharge import discharge
    lems = braking_lemmas() + braking_lemmas(R1, "robot R1")
    paths = []
    for i, lem in enumerate(lems):
        paths.append(tmp_path / f"{i}-{lem.id}.smt2")
        paths[-1].write_text(lem.smt2())
    for lem, runs in zip(lems, discharge(paths, [EXPECT] * len(paths), jobs=2)):
        assert verdict(EXPECT, runs)[0] == "discharged", (lem.id, lem.scope, runs)


def test_verdicts_unknown_and_vacuous_are_never_discharged():
    ok = SolverRun("z3", ["sat", "unsat"])
    assert verdict(EXPECT, {"z3": ok, "cvc5": SolverRun("cvc5", ["sat", "unsat"])})[0] == \
        "discharged"
    status, reason = verdict(EXPECT, {"z3": ok, "cvc5": SolverRun("cvc5", ["sat", "unknown"],
                                                                  error="timeout after 1 s")})
    assert status == "unknown" and "cvc5 answers sat, unknown" in reason and "timeout" in reason
    assert verdict(EXPECT, {"z3": SolverRun("z3", ["unsat", "unsat"])})[0] == "vacuous"
    assert verdict(EXPECT, {"z3": SolverRun("z3", [])})[0] == "unknown"


def test_a_killed_solver_answers_unknown_not_unsat(tmp_path):
    path = tmp_path / "l.smt2"
    path.write_text(by_id(braking_lemmas())["L2c_accel_step"].smt2())
    run = run_solver("cvc5", path, 2, timeout=1e-3)
    assert "unsat" not in run.answers and run.error and "timeout" in run.error
    assert verdict(EXPECT, {"cvc5": run})[0] == "unknown"


def test_a_malformed_script_is_an_error_not_an_answer(tmp_path):
    path = tmp_path / "bad.smt2"
    path.write_text("(set-logic QF_NRA)\n(declare-fun x () Real)\n(assert (> x))\n(check-sat)\n")
    run = run_solver("cvc5", path, 1)
    assert run.answers == ["unknown"] and run.error


def test_robot_parameters_and_stopping_distances():
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    params, why = robot_params(spec, spec.robot("R1"))
    assert why is None and params == R1
    d = stopping_distances(params, F(3, 4))
    # s(3/4) = (9/16)/2 + (4/5)(3/4) + 3/10
    assert d["s"] == F(9, 32) + F(3, 5) + F(3, 10)
    from rimmp_fm.motion.supervisor import Supervisor
    sup = Supervisor(*(float(params[k]) for k in ("A", "B", "eps", "V", "Ds")))
    assert float(sup.S(0.75)) == pytest.approx(float(d["S"]))
    assert float(sup.seed_margin(0.75)) == pytest.approx(float(d["S"]))


def test_a_robot_outside_the_assumptions_is_not_instantiated():
    """The language requires accel and delay, but B = 0 (no braking) or a missing
    value must not give vacuous instances."""
    import dataclasses
    spec = rimmp_fm.load_spec(SPECS / "warehouse.rimmp")
    r1 = spec.robot("R1")
    params, why = robot_params(spec, dataclasses.replace(r1, accel=(F(0), F(1, 2))))
    assert params is None and "B = 0" in why
    params, why = robot_params(spec, dataclasses.replace(r1, delay=None))
    assert params is None and "delay" in why


def test_rimmp_check_confirm_lemmas_runs_the_solvers_beside_the_mission(tmp_path, capsys):
    import json
    from rimmp_fm.cli.main import main
    from bundle_cases import SPECS
    out = tmp_path / "z"
    assert main([str(SPECS / "zigzag.rimmp"), "--out", str(out), "--quiet",
                 "--confirm-lemmas"]) == 0
    printed = capsys.readouterr().out
    assert printed.count("certified by the trusted core; confirmed by z3 and cvc5 now") == 2
    results = json.loads((out / "lemmas/results.json").read_text())
    assert {r["confirmed"] for r in results["lemmas"]} == {"now"}
    assert all(r["answers"].keys() == {"z3", "cvc5"} for r in results["lemmas"])
    timings = json.loads((out / "timings.json").read_text())
    assert timings["lemmas"]["confirmation"] == "z3 and cvc5 now, beside the mission"
