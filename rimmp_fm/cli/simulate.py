"""``rimmp-check simulate SPEC``: drive a plan or a mission strategy.

Exit codes: 0 the run was safe (no active collision, no static contact, every
sample in its tunnel) and reached every waypoint; 1 a safety violation was
observed, a waypoint was not reached in time, or there was nothing to drive
(no plan, unrealizable mission); 2 bad input; 3 ITMP or synthesis answered
unknown.
"""
from __future__ import annotations

import sys

from .. import cancel
from ..status import ExitCode
from .common import load, print_json, warn
from .options import (add_backend, add_spec, epilog, nonneg_int, output_file, positive_float,
                      refuse_non_deciding)

PLOT_FORMATS = (".png", ".pdf", ".svg")
#: static obstacles listed by name in the text summary (the closest first)
STATIC_SHOWN = 5


def register(sub) -> None:
    p = sub.add_parser("simulate", help="drive a plan or a mission strategy: unicycle, DWA in "
                                        "the tunnels, safety supervisor, moving obstacles",
                       epilog=epilog("simulate"))
    add_spec(p)
    p.add_argument("--problem", help="simulate this problem's plan (default: the mission, "
                                     "or the spec's only problem)")
    p.add_argument("--mission-steps", type=nonneg_int, metavar="N",
                   help="mission steps (environment move + system move) to play (default 4)")
    p.add_argument("--seed", type=nonneg_int, default=0, metavar="S",
                   help="seed (>= 0) of the environment's choices and of the moving "
                        "obstacles' paths (default 0)")
    p.add_argument("--no-obstacles", action="store_true", help="no moving obstacles")
    p.add_argument("--obstacles", type=nonneg_int, metavar="N",
                   help="N random moving obstacles instead of the spec's environment robots")
    p.add_argument("--dt", type=positive_float, default=0.02, metavar="S",
                   help="sampling step in seconds (default 0.02)")
    p.add_argument("--max-time", type=positive_float, metavar="S",
                   help="simulated seconds before giving up")
    add_backend(p)
    p.add_argument("--plot", metavar="FILE", type=output_file(*PLOT_FORMATS),
                   help="write the map and speed plot (.png, .pdf or .svg)")
    p.add_argument("--csv", metavar="FILE", type=output_file(),
                   help="write the trajectory as CSV")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(run=run)


def run(args) -> int:
    from ..motion.simulate import NoPlanError, simulate
    from .output import atomic_path, write_text
    spec = load(args)
    warn(spec)
    refused = refuse_non_deciding(args, "the simulation")
    if refused is not None:
        return refused
    obstacles = "none" if args.no_obstacles else (
        args.obstacles if args.obstacles is not None else "spec")
    try:
        res = simulate(spec, problem=args.problem, mission_steps=args.mission_steps,
                       seed=args.seed, dt=args.dt, max_time=args.max_time,
                       obstacles=obstacles, backend=args.backend)
    except NoPlanError as e:
        cancel.check()
        print(f"rimmp-check: {e}", file=sys.stderr)
        return ExitCode.UNKNOWN if e.status == "unknown" else ExitCode.FAILS
    cancel.check()
    if args.plot:
        from ..viz import plot_simulation
        with atomic_path(args.plot) as tmp:
            plot_simulation(res, tmp)
    if args.csv:
        write_text(args.csv, res.csv_text())
    if args.json:
        print_json(res.to_json())
    else:
        print("\n".join(summary_lines(res)))
    return ExitCode.OK if res.ok else ExitCode.FAILS


def summary_lines(res) -> list[str]:
    what = f"{res.spec}: {res.mode}" + (f" {res.problem}" if res.problem else "")
    verdict = "safe" if not res.violations else "SAFETY VIOLATION"
    goal = (f"every waypoint reached in {res.time:.1f} s" if res.goal_reached
            else f"not finished after {res.time:.1f} s")
    drives = [r for r in res.reports if r.kind == "drive"]
    out = [f"{what}: {verdict}, {goal}",
           f"  segments: {len(res.reports)} ({sum(r.reached for r in drives)}/{len(drives)} "
           f"waypoints reached), max tunnel violation {res.max_tunnel_violation:.2e} m"]
    if res.mission:
        moves = ", ".join(f"{m.env_move}/{m.sys_move}" for m in res.mission)
        out.append(f"  mission steps ({len(res.mission)}): {moves}")
    if res.static_clearance:
        close = sorted(res.static_clearance.items(), key=lambda nd: nd[1])
        shown = ", ".join(f"{n} {d:.3f} m" for n, d in close[:STATIC_SHOWN])
        more = len(close) - STATIC_SHOWN
        out.append("  static clearance: " + (shown if more <= 0 else
                   f"{shown} (the {STATIC_SHOWN} closest of {len(close)}; --json has all)"))
    if res.obstacles:
        out.append("  moving obstacles (V = {:.2f} m/s): ".format(res.V) + ", ".join(
            f"{n} min gap {d:.3f} m" for n, d in res.moving_clearance.items()))
        out.append(f"  contacts: {len(res.contacts)} ({len(res.active_collisions)} active, "
                   "the rest with the robot standing)")
    out.append(f"  supervisor: {len(res.interventions)} override(s); "
               f"planner fallbacks {res.fallbacks}; braking-invariant breaks "
               f"{res.invariant_violations}")
    rtf, loop = res.real_time_factor, res.loop_factor
    if rtf is not None:
        stages = ", ".join(f"{k} {v:.2f}" for k, v in res.timings.items())
        out.append(f"  speed: {res.time:.1f} simulated s in {res.wall_seconds:.2f} wall s "
                   f"({rtf:.1f}x real time" + (f"; closed loop {loop:.0f}x" if loop else "")
                   + f"); seconds: {stages}")
    out += [f"  violation: {v}" for v in res.violations]
    return out
