"""The warehouse mission (seed Sec. II-A, VI): the strategy played for a few
steps, every computed move's plan driven, with R3 crossing the floor."""
import json

import numpy as np
import pytest

import rimmp_fm
from rimmp_fm.motion import simulate

from motion_cases import load

pytest.importorskip("spot")


@pytest.fixture(scope="module")
def warehouse():
    spec = load("warehouse.rimmp")
    return spec, rimmp_fm.synthesize(spec, jobs=2)


@pytest.fixture(scope="module")
def run(warehouse):
    spec, syn = warehouse
    return simulate(spec, mission_steps=3, synthesis=syn, seed=0, dt=0.05)


def test_the_strategy_is_played_and_its_plans_are_driven(run):
    assert run.mode == "mission" and len(run.mission) == 3
    planned = [m for m in run.mission if m.plan is not None]
    assert planned, "seed 0 should make the environment place an object"
    actions = [s.action for s in run.segments]
    assert any(a.startswith("pick(") for a in actions)
    assert any(a.startswith("drop(") for a in actions)
    # pick and drop are dwells: the robot stands for the dwell time at the waypoint
    for rep in run.reports:
        if rep.kind == "dwell":
            mask = run.traj["segment"] == rep.index
            assert np.all(run.traj["v"][mask] == 0.0)
            assert rep.t_end - rep.t_start == pytest.approx(1.0, abs=0.051)


def test_the_mission_run_is_safe_and_complete(run):
    assert run.ok, run.violations
    assert [o.name for o in run.obstacles] == ["R3"]          # the spec's moving robot
    assert run.obstacles[0].radius == 0.3 and run.obstacles[0].speed <= 0.8
    assert run.V == 0.8 and run.Ds == 0.3
    assert not run.active_collisions and run.invariant_violations == 0
    assert set(run.static_clearance) == {"rack_a", "rack_b", "dock"}
    assert min(run.static_clearance.values()) >= 0
    # between tasks the robot stands at its start pose
    start = np.array([1.5, 10.75])
    for rep in run.reports:
        if rep.step == max(r.step for r in run.reports if r.plan == rep.plan):
            k = int(np.searchsorted(run.traj["t"], rep.t_end))
            assert np.hypot(run.traj["x"][k] - start[0], run.traj["y"][k] - start[1]) <= 0.1
            assert run.traj["v"][k] == 0.0


def test_the_result_is_json_and_csv(run):
    d = json.loads(json.dumps(run.to_json()))
    assert d["mode"] == "mission" and d["ok"] is True
    assert len(d["mission"]) == 3 and d["interventions"] == len(d["interventions_list"])
    text = run.csv_text().splitlines()
    assert text[0].startswith("t,x,y,theta,v,omega,a,segment,override,d_moving,R3_x,R3_y")
    assert len(text) == len(run.traj["t"]) + 1


def test_other_seeds_play_other_environment_moves(warehouse):
    spec, syn = warehouse
    from rimmp_fm.motion.mission_run import play
    firsts = {play(syn, 1, np.random.default_rng([s, 1]))[1][0].env_move for s in range(12)}
    assert len(firsts) > 2


def test_the_map_labels_each_non_motion_action_with_its_mission_step(run):
    import matplotlib.pyplot as plt

    from rimmp_fm.viz.simplot import plot_map
    fig, ax = plt.subplots()
    plot_map(ax, run)
    texts = [t.get_text() for t in ax.texts if t.get_text().startswith("step ")]
    actions = [(i + 1, a) for i, m in enumerate(run.mission) if m.plan
               for a in m.plan["actions"] if a != "move"]
    assert actions and sorted(texts) == sorted(f"step {k}: {a}" for k, a in actions)
    plt.close(fig)
