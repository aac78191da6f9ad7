"""``simulate``: drive a plan (or a mission strategy) with the unicycle, the
DWA in the tunnels and the safety supervisor, among moving obstacles.

For a problem: ITMP (:func:`rimmp_fm.plan`) gives ξ^K = ⟨T, Y, P⟩ and the
robot drives it.  For a mission: :func:`rimmp_fm.synthesize` gives the
strategy; it is played for N mission steps (:mod:`.mission_run`) and the
robot drives the plan of every computed move, standing at its start pose
between tasks.  The result (:class:`~.result.SimResult`) says whether the run
was safe — no active collision (seed Lemma 3: the robot is stopped whenever
a moving obstacle touches it), no static contact, every sample in the tunnel
of its step — and whether every waypoint was reached.
"""
from __future__ import annotations

import os
import time
import warnings
from dataclasses import dataclass, field, replace
from typing import Callable, Sequence, Union

import numpy as np

from ..errors import RimmpError
from ..lang.model import Spec
from ..lang.session import Session, as_spec
from .dwa import DWA, DWAConfig
from .dynamics import DEFAULT_TURN, Limits, State
from .engine import run
from .mission_run import play
from .obstacles import MovingObstacle, random_obstacles, route_length
from .result import SimResult, evaluate
from .route import link, route_points, segments_of
from .supervisor import Supervisor, custom_margin
from .world import World

#: speed of random obstacles when the spec declares no moving_obstacles speed
DEFAULT_OBSTACLE_SPEED = 0.5
DEFAULT_OBSTACLE_RADIUS = 0.3


class NoPlanError(RimmpError):
    """ITMP found no plan (``status`` "unsat") or could not tell ("unknown"),
    or the mission has no strategy: there is nothing to drive."""

    def __init__(self, message: str, status: str):
        super().__init__(message)
        self.status = status


@dataclass(frozen=True)
class SimConfig:
    reach_tol: float = 0.1        # m: a waypoint is reached within this distance
    tunnel_tol: float = 1e-6      # m: allowed float error outside a tunnel
    dwell: float = 1.0            # s: time a stay action (pick, drop) takes
    default_turn: float = DEFAULT_TURN
    obstacle_radius: float = DEFAULT_OBSTACLE_RADIUS
    obstacle_speed: float = DEFAULT_OBSTACLE_SPEED
    supervise: bool = True        # False: for tests that show what the supervisor prevents
    dwa: DWAConfig = field(default_factory=DWAConfig)


#: "spec" | "none" | a count | a list of obstacles | f(route, rng) -> list
ObstacleArg = Union[str, int, Sequence[MovingObstacle], Callable, None]


def simulate(spec: Spec | str | os.PathLike[str], problem=None, mission_steps: int | None = None,
             seed: int = 0, dt: float = 0.02, max_time: float | None = None,
             obstacles: ObstacleArg = "spec", *, backend: str = "z3", plan=None, synthesis=None,
             moving_speed: float | None = None, config: SimConfig | None = None,
             supervise: bool | None = None, strategy_steps: int | None = None,
             session: Session | None = None) -> SimResult:
    """Simulate a problem's plan, or ``mission_steps`` steps of the mission's strategy
    (``strategy_steps=`` is its old, deprecated spelling).

    ``obstacles``: "spec" (the spec's environment robots with a radius and a
    speed, on random paths that cross the route), "none", an int (that many
    random obstacles), a list of :class:`MovingObstacle`, or a callable
    ``f(route, rng) -> list`` (route: the waypoint polyline).  ``moving_speed``
    overrides V, the bound the supervisor assumes (default: the spec's
    ``moving_obstacles speed``, else the obstacles' top speed).  ``plan`` (a
    PlanResult or record) or ``synthesis`` (a SynthesisResult) skip ITMP or
    synthesis.  ``supervise=False`` turns the supervisor off — for tests only.
    """
    t0, c0 = time.perf_counter(), time.process_time()
    if strategy_steps is not None:
        warnings.warn("simulate(strategy_steps=) is deprecated: use mission_steps=",
                      DeprecationWarning, stacklevel=2)
        if mission_steps is not None and mission_steps != strategy_steps:
            raise TypeError("simulate() got both mission_steps and its deprecated spelling "
                            "strategy_steps")
        mission_steps = strategy_steps
    cfg = config or SimConfig()
    if supervise is not None:
        cfg = replace(cfg, supervise=supervise)
    if dt <= 0:
        raise RimmpError(f"dt must be positive (got {dt})")
    spec = as_spec(spec, session)
    t_plan, c_plan = time.perf_counter(), time.process_time()
    plans, robot_name, mode, pname, steps = _plans(spec, problem, mission_steps, seed,
                                                   backend, plan, synthesis, session)
    t_geom, c_geom = time.perf_counter(), time.process_time()
    robot = spec.robot(robot_name)
    lim = Limits.of(robot, cfg.default_turn)
    segs = []
    for j, p in enumerate(plans):
        segs += segments_of(p, j, cfg.dwell, first_index=len(segs))
    link(segs, lim.vmax)
    route = route_points(segs)
    world = World.of(spec, robot.radius)
    rng = np.random.default_rng([seed, 2])
    if max_time is None:
        max_time = 3 * route_length(route) / lim.vmax + sum(s.dwell for s in segs) + 30.0
    obs = _obstacles(spec, obstacles, rng, world, route, max_time, cfg)
    V = moving_speed
    if V is None:
        V = (float(spec.moving_obstacle_speed) if spec.moving_obstacle_speed is not None
             else max((o.speed for o in obs), default=0.0))
    sup = Supervisor(lim.A, lim.B, lim.eps, float(V), lim.radius, enabled=cfg.supervise,
                     margin=custom_margin(robot, lim, float(V)))
    dwa = DWA(lim, lim.eps, sup, cfg.dwa)
    if segs:
        x0, y0 = segs[0].start
    else:
        x0, y0 = (float(c) for c in robot.start[:2])
    start = State(float(x0), float(y0), float(robot.start[2]) if robot.start else 0.0)
    t_loop, c_loop = time.perf_counter(), time.process_time()
    trace = run(segs, start, lim, sup, dwa, obs, dt, max_time, cfg.reach_tol, cfg.tunnel_tol)
    t_report, c_report = time.perf_counter(), time.process_time()
    base = dict(spec=spec.name, mode=mode, problem=pname, seed=seed, dt=dt, period=lim.eps)
    res = evaluate(base, trace.arrays(), segs, obs, world, lim, sup, trace, cfg.tunnel_tol)
    res.mission = steps
    t_end, c_end = time.perf_counter(), time.process_time()
    res.wall_seconds = t_end - t0
    res.timings = {"load": t_plan - t0, "plan": t_geom - t_plan, "geometry": t_loop - t_geom,
                   "loop": t_report - t_loop, "report": t_end - t_report}
    res.cpu_timings = {"load": c_plan - c0, "plan": c_geom - c_plan, "geometry": c_loop - c_geom,
                       "loop": c_report - c_loop, "report": c_end - c_report}
    return res


def _plans(spec: Spec, problem, steps, seed, backend, plan, synthesis, session=None):
    """(plans to drive, robot, mode, problem name, mission steps)."""
    mission = spec.mission
    if plan is None and problem is None and mission is not None and (
            mission.task is not None or not spec.problems):
        return _mission_plans(spec, steps, seed, backend, synthesis, session)
    if plan is None:
        from ..tmp import plan as itmp
        plan = itmp(spec, problem=problem, backend=backend, session=session)
        if plan.status != "sat":
            what = plan.reason or ("no plan within K_max" if plan.status == "unsat"
                                   else "the solver could not decide")
            raise NoPlanError(f"problem '{plan.problem}': {what}", plan.status)
    rec = plan.to_json() if hasattr(plan, "to_json") else plan
    name = getattr(plan, "problem", None) or (problem if isinstance(problem, str) else None)
    robot = _problem_robot(spec, name)
    return [rec], robot, "problem", name, []


def _mission_plans(spec: Spec, steps, seed, backend, synthesis, session=None):
    mission = spec.mission
    if mission.task is None:
        raise RimmpError(f"the mission of spec '{spec.name}' is abstract (declared system "
                         "moves, no robot): there is no motion to simulate")
    if synthesis is None:
        from ..mission import synthesize
        synthesis = synthesize(spec, backend=backend, session=session)
    if synthesis.strategy is None:
        raise NoPlanError(f"the mission is {synthesis.status}: no strategy to simulate",
                          "unrealizable" if synthesis.status == "unrealizable" else "unknown")
    _, mission_steps = play(synthesis, 4 if steps is None else steps,
                            np.random.default_rng([seed, 1]))
    plans = [m.plan for m in mission_steps if m.plan is not None]
    robot = mission.robot or spec.task(mission.task).robot
    return plans, robot, "mission", None, mission_steps


def _problem_robot(spec: Spec, name) -> str:
    if name is not None and any(p.name == name for p in spec.problems):
        return spec.problem(name).robot
    if len(spec.problems) == 1:
        return spec.problems[0].robot
    ctl = [r.name for r in spec.robots if r.controllable]
    if len(ctl) == 1:
        return ctl[0]
    raise RimmpError("cannot tell which robot drives the plan: give a problem")


def _obstacles(spec, arg, rng, world: World, route, duration, cfg) -> list[MovingObstacle]:
    if arg is None or arg == "none" or arg is False:
        return []
    if callable(arg):
        return list(arg(route, rng))
    if isinstance(arg, bool):
        arg = "spec"
    if isinstance(arg, int):
        if arg < 0:
            raise RimmpError(f"the number of moving obstacles must be >= 0 (got {arg})")
        speed = (float(spec.moving_obstacle_speed) if spec.moving_obstacle_speed is not None
                 else cfg.obstacle_speed)
        kinds = [(f"B{i + 1}", cfg.obstacle_radius, speed) for i in range(arg)]
    elif arg == "spec":
        V = spec.moving_obstacle_speed
        kinds = []
        for r in spec.robots:
            if r.controllable or r.radius is None or r.speed is None:
                continue
            top = float(r.speed[1]) if V is None else min(float(r.speed[1]), float(V))
            kinds.append((r.name, float(r.radius), top))
    elif isinstance(arg, str):
        raise RimmpError(f"obstacles must be 'spec', 'none', a number or a list (got {arg!r})")
    else:
        return list(arg)
    if world.workspace is None or not kinds:
        return []
    return random_obstacles(rng, world.workspace, world.statics, kinds, duration, route)
