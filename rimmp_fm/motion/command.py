"""``rimmp-check simulate``: the command's arguments and its run function.

Exit codes (DESIGN.md "Interfaces"): 0 the run was safe (no active collision,
no static contact, every sample in its tunnel) and reached every waypoint;
1 a safety violation was observed, a waypoint was not reached in time, or
there was nothing to drive (no plan, unrealizable mission); 2 bad input
(raised as RimmpError, printed by the CLI); 3 ITMP or synthesis answered
unknown.
"""
from __future__ import annotations

import argparse
import sys


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("spec")
    p.add_argument("--problem", help="simulate this problem's plan (default: the mission, "
                                     "or the spec's only problem)")
    p.add_argument("--mission-steps", type=int, metavar="N",
                   help="mission steps (environment move + system move) to play (default 4)")
    p.add_argument("--seed", type=int, default=0, help="seed of the environment's choices and "
                                                       "of the moving obstacles' paths")
    p.add_argument("--no-obstacles", action="store_true", help="no moving obstacles")
    p.add_argument("--obstacles", type=int, metavar="N",
                   help="N random moving obstacles instead of the spec's environment robots")
    p.add_argument("--dt", type=float, default=0.02, help="sampling step in seconds")
    p.add_argument("--max-time", type=float, help="simulated seconds before giving up")
    p.add_argument("--backend", default="z3", choices=("z3", "cvc5", "yices"))
    p.add_argument("--plot", metavar="FILE.png", help="write the map and speed plot (PNG)")
    p.add_argument("--csv", metavar="FILE", help="write the trajectory as CSV")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def simulate_command(args: argparse.Namespace, warn=None) -> int:
    from ..errors import RimmpError
    from ..lang import load_spec
    from .simulate import NoPlanError, simulate
    spec = load_spec(args.spec)
    if warn is not None:
        warn(spec)
    if args.mission_steps is not None and args.mission_steps < 0:
        raise RimmpError("--mission-steps must be >= 0")
    if args.dt <= 0:
        raise RimmpError("--dt must be positive")
    obstacles = "none" if args.no_obstacles else (
        args.obstacles if args.obstacles is not None else "spec")
    try:
        res = simulate(spec, problem=args.problem, mission_steps=args.mission_steps,
                       seed=args.seed, dt=args.dt, max_time=args.max_time,
                       obstacles=obstacles, backend=args.backend)
    except NoPlanError as e:
        print(f"rimmp-check: {e}", file=sys.stderr)
        return 3 if e.status == "unknown" else 1
    if args.plot:
        from ..viz import plot_simulation
        plot_simulation(res, args.plot)
    if args.csv:
        res.write_csv(args.csv)
    if args.json:
        from ..cli.main import print_json
        print_json(res.to_json())
    else:
        print("\n".join(summary_lines(res)))
    return 0 if res.ok else 1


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
        out.append("  static clearance: " + ", ".join(
            f"{n} {d:.3f} m" for n, d in res.static_clearance.items()))
    if res.obstacles:
        out.append("  moving obstacles (V = {:.2f} m/s): ".format(res.V) + ", ".join(
            f"{n} min gap {d:.3f} m" for n, d in res.moving_clearance.items()))
        out.append(f"  contacts: {len(res.contacts)} ({len(res.active_collisions)} active, "
                   "the rest with the robot standing)")
    out.append(f"  supervisor: {len(res.interventions)} override(s); "
               f"planner fallbacks {res.fallbacks}; braking-invariant breaks "
               f"{res.invariant_violations}")
    out += [f"  violation: {v}" for v in res.violations]
    return out
