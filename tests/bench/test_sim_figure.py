"""The simulation figure of the bench and its world family (a lane that keeps a plan)."""
import rimmp_fm
from rimmp_fm.bench import families
from rimmp_fm.bench.sim_figure import figures, sim_suite


def test_lane_worlds_are_reproducible_and_have_a_plan_with_four_legs():
    a, b = families.lane_world(60, seed=2), families.lane_world(60, seed=2)
    assert a == b and a.text != families.lane_world(60, seed=3).text
    spec = rimmp_fm.load_spec(a.text)
    assert len(spec.obstacles) == 60
    res = rimmp_fm.plan(spec, timeout=120)
    assert res.status == "sat" and res.k <= 4


def test_the_figure_runs_the_simulate_command_and_reports_the_real_time_factor():
    (lim,) = figures([families.lane_world(40)])
    f = lim.figures
    assert lim.kind == "simulate" and f["ok"] is True, f
    assert f["simulated s"] > 10 and f["simulate command wall s"] > 0
    assert f["real-time factor (command wall)"] == f["simulated s"] / f["simulate command wall s"]
    assert f["real-time factor (closed loop)"] > 0
    assert {"stage plan s", "stage loop s", "stage report s"} <= set(f)


def test_suites_name_their_simulations():
    assert [i.name for i in sim_suite("quick")][0] == "lane200s1"
    assert any(i.name == "lane2000s1" for i in sim_suite("full"))
    assert sim_suite("some/directory") == []
