"""Motion simulation (DESIGN.md pipeline: "motion: unicycle + DWA in tunnels +
safety supervisor → simulation, plots").

One concern per module: :mod:`.dynamics` (the seed's unicycle, exact steps),
:mod:`.supervisor` (seed Def. 7 / Lemma 3 with DESIGN.md's corrections),
:mod:`.dwa` (Fox et al. 1997 in a tunnel), :mod:`.obstacles` (moving
obstacles), :mod:`.route` (plans as segments), :mod:`.engine` (the control
loop), :mod:`.mission_run` (playing a strategy), :mod:`.result`
(measurements, JSON, CSV) and :mod:`.simulate` (the entry point).
Floats are used throughout: DESIGN.md allows them only here and in plots.
"""
from .dwa import DWA, DWAConfig
from .dynamics import Limits, State, arc, step
from .obstacles import MovingObstacle, head_on, random_obstacles
from .result import Contact, SegmentReport, SimResult
from .simulate import NoPlanError, SimConfig, simulate
from .supervisor import Intervention, Supervisor

__all__ = ["simulate", "SimResult", "SimConfig", "NoPlanError", "MovingObstacle", "head_on",
           "random_obstacles", "Supervisor", "Intervention", "DWA", "DWAConfig", "Limits",
           "State", "arc", "step", "Contact", "SegmentReport"]
