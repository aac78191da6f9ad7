"""Worlds shared by the motion tests (spec texts) and the repository's specs."""
from pathlib import Path

import rimmp_fm

SPECS = Path(__file__).resolve().parents[2] / "specs"

_ROBOT = """
robot R1 controllable {
  radius 0.25
  accel -1.0 .. 0.5
  speed 0 .. 1
  turn 1.5
  delay 0.1
  start (%s)
}
moving_obstacles speed 0.8
task go for R1 { action move { } }
problem reach for R1 using go {
  goal inside(dest)
  horizon 3
}
"""

# An open floor: the plan is one straight step; a head-on obstacle can be dodged.
OPEN = "spec open\nworkspace box(0, 0, 20, 10)\nregion dest box(17, 4.5, 18, 5.5)\n" + \
    _ROBOT % "2, 5, 0"

# A corridor too narrow to pass a 0.3 m obstacle (1.2 m wide, robot radius 0.25):
# head-on, the robot can only stop.
CORRIDOR = ("spec corridor\nworkspace box(0, 0, 16, 1.2)\n"
            "region dest box(14.5, 0.3, 15.5, 0.9)\n") + _ROBOT % "1, 0.6, 0"

# No plan within the horizon: the goal is out of reach in K <= 1 steps of at most 1 m.
UNREACHABLE = OPEN.replace("horizon 3", "horizon 1\n  require G (px' - px <= 1)").replace(
    "spec open", "spec unreachable")


def load(text_or_name: str):
    if "\n" in text_or_name:
        return rimmp_fm.load_spec(text_or_name)
    return rimmp_fm.load_spec(SPECS / text_or_name)
