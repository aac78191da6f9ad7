"""``rimmp-check bench``: tables (and CSV) of backends and variants side by side.

For every ``problem``: ITMP with each backend × variant (incremental session
vs. re-encoding per K).  For a mission over a task: the mission graph with
each backend × worker count, with the relaxation's pruning.
"""
from __future__ import annotations

import sys

from .runner import (VARIANTS, bench_mission, bench_plan, render_mission_table, render_table,
                     write_rows_csv)


def bench_command(args, warn=None) -> int:
    from rich.console import Console

    from ..errors import RimmpError
    from ..lang.load import load_spec
    from ..solvers import available_backends
    if getattr(args, "suite", None):
        from .suite_command import suite_command
        return suite_command(args)
    if getattr(args, "spec", None) is None:
        raise RimmpError("bench needs a spec file or --suite quick|full|DIRECTORY")
    if args.repeat is None:
        args.repeat = 3
    spec = load_spec(args.spec)
    backends = args.backends.split(",") if args.backends else \
        [b for b in ("z3", "cvc5", "yices") if b in available_backends()]
    variants = args.variants.split(",")
    for v in variants:
        if v not in VARIANTS:
            raise RimmpError(f"unknown variant '{v}' (expected {', '.join(VARIANTS)})")
    jobs = [int(j) for j in args.jobs.split(",")]
    if any(j < 1 for j in jobs):
        raise RimmpError("--jobs takes worker counts >= 1, e.g. 1,2")
    problems = [args.problem] if args.problem else [p.name for p in spec.problems]
    computed = spec.mission is not None and spec.mission.task is not None and not args.problem
    if not problems and not computed:
        raise RimmpError(f"spec '{spec.name}' has no problem and no mission over a task to "
                         "benchmark")
    # a table wider than 80 columns stays readable when stdout is a file or a pipe
    con = Console(file=sys.stdout, highlight=False, width=None if sys.stdout.isatty() else 160)
    rows: list = []
    for name in problems:
        part = bench_plan(spec, name, backends, variants, repeat=args.repeat, k_max=args.kmax,
                          timeout=args.timeout)
        rows.extend(part)
        con.print(render_table(part, f"ITMP on {spec.name}/{name}: {args.repeat} run(s) per cell"))
    if computed:
        part = bench_mission(spec, backends, jobs, repeat=args.repeat)
        rows.extend(part)
        con.print(render_mission_table(part, f"mission graph of {spec.name} (Alg. 1): "
                                             f"{args.repeat} run(s) per cell; same graph in "
                                             "every cell"))
    if args.csv:
        write_rows_csv(rows, args.csv)
        con.print(f"wrote {args.csv}")
    return 0
