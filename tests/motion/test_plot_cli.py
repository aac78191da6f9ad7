"""Plots (PNG), CSV and the ``rimmp-check simulate`` command."""
import importlib
import json

import matplotlib.image as mpimg
import pytest

import rimmp_fm
from rimmp_fm.cli.main import main
from rimmp_fm.motion import simulate
from rimmp_fm.viz import plot_simulation

from motion_cases import CORRIDOR, SPECS, UNREACHABLE, load


@pytest.fixture(scope="module")
def corridor_run():
    from rimmp_fm.motion import head_on
    spec = load(CORRIDOR)
    return simulate(spec, seed=1, dt=0.05,
                    obstacles=lambda route, rng: [head_on(route, rng, 0.8, 0.3)])


def test_the_plot_is_a_non_empty_png(corridor_run, tmp_path):
    out = tmp_path / "run.png"
    plot_simulation(corridor_run, out)
    img = mpimg.imread(out)
    assert out.stat().st_size > 10_000
    assert img.shape[0] > 300 and img.shape[1] > 600
    assert img[..., :3].std() > 0.05          # not a blank canvas


def test_csv_has_one_row_per_sample(corridor_run, tmp_path):
    out = tmp_path / "run.csv"
    corridor_run.write_csv(out)
    lines = out.read_text().splitlines()
    assert lines[0].split(",")[:9] == ["t", "x", "y", "theta", "v", "omega", "a", "segment",
                                      "override"]
    assert len(lines) == len(corridor_run.traj["t"]) + 1


def test_cli_simulate_zigzag_is_safe(tmp_path, capsys):
    png, csv = tmp_path / "z.png", tmp_path / "z.csv"
    rc = main(["simulate", str(SPECS / "zigzag.rimmp"), "--obstacles", "1", "--dt", "0.05",
               "--plot", str(png), "--csv", str(csv), "--json"])
    assert rc == 0
    d = json.loads(capsys.readouterr().out)
    assert d["ok"] and d["goal_reached"] and d["active_collisions"] == 0
    assert all(d["waypoints_reached"]) and len(d["waypoints_reached"]) == 10
    assert png.stat().st_size > 0 and csv.read_text().startswith("t,x,y")


def test_cli_text_summary(tmp_path, capsys):
    f = tmp_path / "corridor.rimmp"
    f.write_text(CORRIDOR)
    assert main(["simulate", str(f), "--no-obstacles", "--dt", "0.05"]) == 0
    out = capsys.readouterr().out
    assert "corridor: problem reach: safe, every waypoint reached" in out


def test_cli_exit_1_on_a_violation(tmp_path, monkeypatch, capsys):
    # the corridor with the supervisor switched off (a test-only knob) collides
    sim = importlib.import_module("rimmp_fm.motion.simulate")   # the module, not the function
    real = sim.simulate
    monkeypatch.setattr(sim, "simulate",
                        lambda *a, **k: real(*a, supervise=False, obstacles=lambda route, rng: [
                            sim.MovingObstacle("B1", 0.3, ((14.0, 0.6), (0.0, 0.6)), 0.8)],
                            **{x: y for x, y in k.items() if x != "obstacles"}))
    f = tmp_path / "corridor.rimmp"
    f.write_text(CORRIDOR)
    assert main(["simulate", str(f), "--dt", "0.05"]) == 1
    assert "violation: active collision with B1" in capsys.readouterr().out


def test_cli_exit_1_when_the_goal_is_not_reached_in_time(tmp_path, capsys):
    f = tmp_path / "corridor.rimmp"
    f.write_text(CORRIDOR)
    assert main(["simulate", str(f), "--no-obstacles", "--max-time", "3"]) == 1
    assert "not finished after 3.0 s" in capsys.readouterr().out


def test_cli_exit_1_without_a_plan_and_2_on_bad_input(tmp_path, capsys):
    f = tmp_path / "unreachable.rimmp"
    f.write_text(UNREACHABLE)
    assert main(["simulate", str(f)]) == 1
    assert "no plan" in capsys.readouterr().err
    assert main(["simulate", str(SPECS / "tug.rimmp")]) == 2            # abstract mission
    assert main(["simulate", str(SPECS / "zigzag.rimmp"), "--problem", "nope"]) == 2
    assert main(["simulate", str(tmp_path / "missing.rimmp")]) == 2
    with pytest.raises(SystemExit) as e:  # a usage error, found by argparse
        main(["simulate", str(SPECS / "zigzag.rimmp"), "--dt", "0"])
    assert e.value.code == 2


def test_api_is_exported():
    assert rimmp_fm.simulate is simulate and "simulate" in rimmp_fm.__all__


def test_cli_reports_the_real_time_factor_and_only_the_closest_static_obstacles(tmp_path,
                                                                              capsys):
    from rimmp_fm.bench.families import lane_world
    f = tmp_path / "lane.rimmp"
    f.write_text(lane_world(30).text)
    assert main(["simulate", str(f), "--no-obstacles"]) == 0
    out = capsys.readouterr().out
    assert "x real time" in out and "(the 5 closest of 30; --json has all)" in out
    assert main(["simulate", str(f), "--no-obstacles", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["static_clearance"]) == 30
    assert d["real_time_factor"] > 0 and d["loop_real_time_factor"] > d["real_time_factor"]
    assert set(d["timings"]) == {"load", "plan", "geometry", "loop", "report"}


def _map_axes(res):
    import matplotlib.pyplot as plt

    from rimmp_fm.viz.simplot import plot_map
    fig, ax = plt.subplots()
    plot_map(ax, res)
    fig.canvas.draw()
    return fig, ax


def test_the_map_labels_obstacles_and_gives_tunnels_one_legend_entry(corridor_run):
    import matplotlib.pyplot as plt
    fig, ax = _map_axes(corridor_run)
    texts = {t.get_text() for t in ax.texts}
    assert {o.name for o in corridor_run.world.obstacles} <= texts
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert len(labels) == len(set(labels)), labels
    assert any(lab.startswith("tunnels") for lab in labels)
    plt.close(fig)


def test_the_legend_does_not_cover_a_waypoint(corridor_run):
    import matplotlib.pyplot as plt
    fig, ax = _map_axes(corridor_run)
    box = ax.get_legend().get_window_extent()
    pts = [s.start for s in corridor_run.segments] + [corridor_run.segments[-1].target]
    for x, y in ax.transData.transform(pts):
        assert not box.contains(x, y)
    plt.close(fig)


def test_contacts_standing_still_are_explained_as_passive_safety():
    import matplotlib.pyplot as plt

    from rimmp_fm.motion.result import Contact
    from rimmp_fm.viz.simplot import _verdict, plot_speed
    from types import SimpleNamespace
    import numpy as np
    res = SimpleNamespace(violations=[], contacts=[Contact("B1", 1.0, 2.0, 0.0),
                                                   Contact("B1", 3.0, 4.0, 0.0)],
                          traj={"t": np.linspace(0, 5, 6), "v": np.zeros(6)},
                          limits=SimpleNamespace(vmax=1.0), interventions=[], period=0.1,
                          time=5.0)
    assert "passive safety" in _verdict(res) and "robot stood still" in _verdict(res)
    fig, ax = plt.subplots()
    plot_speed(ax, res)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels.count("contact at v = 0 (passive safety: the robot stands)") == 1
    plt.close(fig)
