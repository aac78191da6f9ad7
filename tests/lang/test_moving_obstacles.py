"""An environment robot that moves, in a spec without ``moving_obstacles``, is an
error at its speed (FILE:LINE:COL, exit 2): the braking margin would otherwise use
V = 0 silently."""
from __future__ import annotations

from fractions import Fraction

import pytest

from rimmp_fm import SpecError, load_spec
from rimmp_fm.cli.main import main
from lang_cases import HEAD, spec

MOVING = spec(*HEAD, "robot R2 environment { radius 0.3 speed 0 .. 1.2 }")


def test_a_moving_environment_robot_needs_moving_obstacles():
    with pytest.raises(SpecError) as info:
        load_spec(MOVING)
    e = info.value
    assert (e.line, e.column) == (3, 46)
    assert e.message.startswith("environment robot 'R2' moves (speed up to 1.2), but the "
                                "spec has no moving_obstacles line")
    assert "V >= 1.2" in e.message


def test_an_environment_robot_without_a_speed_needs_none():
    # a mission's abstract environment: it has no motion of its own
    assert load_spec(spec(*HEAD, "robot R2 environment")).moving_obstacle_speed is None


def test_with_moving_obstacles_the_robot_is_accepted():
    s = load_spec(MOVING + "moving_obstacles speed 1.2\n")
    assert s.moving_obstacle_speed == Fraction(6, 5) and s.warnings == ()


def test_the_cli_reports_it_and_exits_2(tmp_path, capsys):
    path = tmp_path / "m.rimmp"
    path.write_text(MOVING, encoding="utf-8")
    assert main(["parse", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"{path}:3:46: error: environment robot 'R2' moves")
