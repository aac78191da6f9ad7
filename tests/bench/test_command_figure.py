"""Figure (i): the commands a user runs, each a whole process, side by side."""
import sys

import pytest

from rimmp_fm.bench import command_figure, families
from rimmp_fm.bench.command_figure import _rounds, main_job, scaling, startup


def test_start_up_is_measured_above_a_bare_interpreter():
    lim = startup(repeat=1)
    f = lim.figures
    assert f["python -c pass s"] > 0
    for label in ("--help", "parse"):
        assert f[f"{label} over python -c pass s"] == pytest.approx(
            f[f"{label} s"] - f["python -c pass s"])
        assert f[f"{label} cpu s"] > 0


def test_a_failing_command_is_reported_with_its_exit_code_never_timed():
    with pytest.raises(RuntimeError, match="boom: exit 3: last line"):
        _rounds({"boom": [sys.executable, "-c",
                          "import sys; print('last line', file=sys.stderr); sys.exit(3)"]}, 1)


def test_the_main_job_is_set_against_synth_on_the_same_mission():
    lim = main_job("warehouse1", families.warehouse(1).text, repeat=1)
    f = lim.figures
    assert f["main job s"] > 0 and f["synth s"] > 0
    assert f["main job/synth"] == pytest.approx(f["main job s"] / f["synth s"])
    assert f["main job/synth cpu"] == pytest.approx(f["main job cpu s"] / f["synth cpu s"])


def test_the_scaling_rows_give_the_growth_per_object_from_the_smaller_size():
    rows = scaling((1, 2))
    assert [r.instance for r in rows] == ["warehouse1 synth --jobs 1", "warehouse2 synth --jobs 1"]
    assert not any(k.startswith("growth") for k in rows[0].figures)
    g = rows[1].figures["growth per object (cpu, from 1)"]
    assert g == pytest.approx(rows[1].figures["synth cpu s"] / rows[0].figures["synth cpu s"])


def test_a_mission_that_fails_is_a_row_with_its_error(monkeypatch):
    monkeypatch.setattr(command_figure, "scaling", lambda: [])
    monkeypatch.setattr(command_figure, "startup", lambda: (_ for _ in ()).throw(
        RuntimeError("start-up: exit 9: broken")))
    monkeypatch.setattr(command_figure, "main_job", lambda name, text: (_ for _ in ()).throw(
        RuntimeError(f"{name}: exit 2: bad spec")))
    rows = command_figure.figures()
    assert rows[0].instance == "start-up" and "exit 9" in rows[0].figures["error"]
    assert all("exit 2" in r.figures["error"] for r in rows[1:])
    assert rows[-1].instance == "warehouse2 main job"
