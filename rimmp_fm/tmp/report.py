"""``rimmp-check plan``: run ITMP (seed Alg. 2) on a spec and report the plan.

Exit codes (DESIGN.md "Interfaces"): 0 a plan, 1 no plan within K_max,
3 a solver answered unknown or timed out; bad input is a RimmpError (2).
"""
from __future__ import annotations

import sys

from .itmp import plan
from .result import PlanResult

EXIT = {"sat": 0, "unsat": 1, "unknown": 3}


def plan_command(args, warn=None) -> int:
    from ..cli.main import print_json
    from ..lang.load import load_spec
    spec = load_spec(args.spec)
    if warn is not None:
        warn(spec)
    res = plan(spec, problem=args.problem, backend=args.backend, k_max=args.kmax,
               incremental=not args.no_incremental, timeout=args.timeout, smt2_dir=args.smt2,
               minimize=True)
    if args.json:
        print_json(res.to_json())
    else:
        print_plan(res)
    for line in res.blame_lines():
        print(line, file=sys.stderr)
    return EXIT[res.status]


def _pt(p) -> str:
    return f"({p[0]}, {p[1]})"


def print_plan(res: PlanResult, file=None) -> None:
    """A human-readable rendering (rich tables)."""
    from rich.console import Console
    from rich.table import Table
    con = Console(file=file or sys.stdout, highlight=False, soft_wrap=True)
    what = f"problem {res.problem}" if res.problem else "task plan"
    head = f"{what} (task {res.task}, backend {res.backend}, K ≤ {res.k_max}): "
    if res.status == "sat":
        head += f"plan with K = {res.k}" + (" (shortest)" if res.shortest else
                                           " (not proven shortest: an earlier K was unknown)")
    elif res.status == "unsat":
        head += f"no plan within K ≤ {res.k_max}"
    else:
        head += f"unknown ({res.reason})"
    con.print(head + f"  [{res.seconds:.3f} s]")
    if res.status == "sat":
        t = Table(title="plan ξ^K = ⟨actions, waypoints, tunnels⟩")
        for col in ("k", "action", "waypoint p^k", "≈", "tunnel P^k (obstacle sides)"):
            t.add_column(col)
        for k, p in enumerate(res.waypoints):
            act = res.actions[k] if k < len(res.actions) else "—"
            # the strict half-planes are the obstacle sides; the closed ones the workspace
            tun = ""
            if k < len(res.tunnels):
                tun = ", ".join(str(hp) for hp in res.tunnels[k].halfplanes if hp.strict)
                tun = tun or "the shrunk workspace"
            t.add_row(str(k), act, _pt(p), f"({float(p[0]):.2f}, {float(p[1]):.2f})", tun)
        con.print(t)
    h = Table(title="horizons")
    for col in ("K", "status", "seconds"):
        h.add_column(col)
    for r in res.horizons:
        h.add_row(str(r.k), r.status + (f" ({r.reason})" if r.reason else ""), f"{r.seconds:.4f}")
    con.print(h)
    if res.status == "unsat" and not res.blame:
        con.print("(the backend gave no unsat core to explain why)")

