"""Figure (g): audit time against the production run that wrote the bundle."""
from __future__ import annotations

from rimmp_fm.bench import families
from rimmp_fm.bench.audit_figure import chosen, measure
from rimmp_fm.bench.suite import run_suite


def test_the_figure_times_production_and_both_audits_in_cpu_and_wall_seconds():
    f = measure(families.game(2).text)
    assert f["audit status"] == "passed"
    for key in ("production cpu s", "production wall s", "audit cpu s", "audit wall s",
                "audit --no-solvers cpu s"):
        assert f[key] > 0, key
    assert f["audit/production cpu"] == f["audit cpu s"] / f["production cpu s"]


def test_the_suite_picks_the_smallest_cheap_bundle_of_each_family():
    insts = [families.zigzag(12), families.zigzag(4), families.game(100), families.game(10),
             families.random_world(5), families.warehouse(1), families.carry(2)]
    assert [i.name for i in chosen(insts)] == ["zigzag4", "relay10"]


def test_the_suite_prints_figure_g_among_the_limit_figures():
    res = run_suite([families.game(2)], ["z3"], repeat=1, timeout=120)
    figs = {(lim.instance, k): v for lim in res.limits for k, v in lim.figures.items()}
    assert figs[("relay2", "(g) audit status")] == "passed"
    assert figs[("relay2", "(g) audit/production cpu")] > 0


def test_every_no_of_a_zigzag_bundle_is_certified_by_the_audit_without_solvers():
    f = measure(families.zigzag(1).text)
    done, every = map(int, str(f["unsat claims certified / all (--no-solvers)"]).split("/"))
    assert every > 0 and done == every, f


def test_the_unsat_count_takes_only_the_no_answers_and_only_certified_ones():
    from rimmp_fm.bench.audit_figure import unsat_certified
    from rimmp_fm.check.verdict import ClaimVerdict, Verdict
    vs = [ClaimVerdict("p", "plan K=3", Verdict.CERTIFIED),
          ClaimVerdict("p", "no plan with K < 3", Verdict.CERTIFIED),
          ClaimVerdict("q", "no plan within K_max = 5", Verdict.NOT_RECHECKED),
          ClaimVerdict("m", "no other system move: 2 refuted pair(s)", Verdict.CONFIRMED)]
    assert unsat_certified(vs) == (1, 3)


def test_a_main_job_that_fails_is_an_error_naming_it_never_a_time():
    import pytest
    with pytest.raises(RuntimeError, match="the main job: exit 2"):
        measure("this is not a spec\n")
