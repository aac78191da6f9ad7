"""``rimmp-check bench SPEC``: tables (and CSV) of backends and variants side by side.

For every ``problem``: ITMP with each backend x variant (incremental session
vs. re-encoding per K).  For a mission over a task: the mission graph with
each backend x worker count, with the relaxation's pruning.
"""
from __future__ import annotations

import sys

from .. import cancel
from ..errors import RimmpError
from .common import load, warn
from .options import (backend_decides, epilog, job_list, nonneg_int, output_file,
                      positive_float, positive_int)


def register(sub) -> None:
    b = sub.add_parser("bench", help="benchmark ITMP: backends x variants, as a table (and CSV)",
                       epilog=epilog("bench"))
    b.add_argument("spec", metavar="SPEC", nargs="?",
                   help="the spec file (.rimmp); or use --suite")
    b.add_argument("--suite", metavar="NAME",
                   help="generated, seeded families instead of one spec: quick (about 2 min), "
                        "full, games (SYNTCOMP-derived LTL games), or a directory of .rimmp "
                        "files; prints every limit figure")
    b.add_argument("--plot", metavar="FILE.png", type=output_file(".png", ".pdf", ".svg"),
                   help="with --suite: time against size, one line per backend and variant")
    b.add_argument("--markdown", metavar="FILE.md", type=output_file(".md"),
                   help="with --suite: write the tables as Markdown; in an existing file, "
                        "replace only the text between the lines '<!-- bench --suite NAME: "
                        "begin -->' and '<!-- bench --suite NAME: end -->' (so "
                        "'--markdown README.md' regenerates the README's figures)")
    b.add_argument("--problem", help="benchmark this problem (default: every problem)")
    b.add_argument("--backends", help="comma-separated (default: every installed one that "
                                      "solves)")
    b.add_argument("--variants", default="incremental,fresh",
                   help="comma-separated: incremental (one session), fresh (re-encode per K)")
    b.add_argument("--jobs", type=job_list, default=[1, 2], metavar="N,N",
                   help="comma-separated worker counts (>= 1) for the mission graph "
                        "(default 1,2)")
    b.add_argument("--repeat", type=positive_int, default=None, metavar="N",
                   help="runs per cell, >= 1 (median reported; default 3, with --suite 1)")
    b.add_argument("--kmax", type=nonneg_int, metavar="N",
                   help="the largest horizon K (default: each problem's)")
    b.add_argument("--timeout", type=positive_float, metavar="S", help="seconds per solver call")
    b.add_argument("--csv", metavar="FILE", type=output_file(), help="also write the rows as CSV")
    b.set_defaults(run=run)


def run(args) -> int:
    from rich.console import Console

    from ..bench.runner import (VARIANTS, bench_mission, bench_plan, render_mission_table,
                                render_table, write_rows_csv)
    from ..solvers import available_backends
    from ..solvers.registry import backend_names
    from .output import atomic_path
    if args.suite:
        from .bench_suite import suite_command
        return suite_command(args)
    if args.spec is None:
        raise RimmpError("bench needs a spec file or --suite quick|full|DIRECTORY")
    if args.repeat is None:
        args.repeat = 3
    spec = load(args)
    warn(spec)
    if args.backends:
        backends = [b.strip() for b in args.backends.split(",")]
        for b in backends:
            if b not in backend_names():
                raise RimmpError(f"--backends: unknown backend {b!r} (expected "
                                 f"{', '.join(backend_names())})")
            if not backend_decides(b):
                raise RimmpError(f"--backends: backend {b} writes scripts and does not solve; "
                                 "there is nothing to time")
    else:
        backends = [b for b in available_backends() if backend_decides(b)]
    variants = args.variants.split(",")
    for v in variants:
        if v not in VARIANTS:
            raise RimmpError(f"--variants: unknown variant '{v}' (expected "
                             f"{', '.join(VARIANTS)})")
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
        cancel.check()
        rows.extend(part)
        con.print(render_table(part, f"ITMP on {spec.name}/{name}: {args.repeat} run(s) per cell"))
    if computed:
        part = bench_mission(spec, backends, args.jobs, repeat=args.repeat)
        cancel.check()
        rows.extend(part)
        con.print(render_mission_table(part, f"mission graph of {spec.name} (Alg. 1): "
                                             f"{args.repeat} run(s) per cell; same graph in "
                                             "every cell"))
    if args.csv:
        with atomic_path(args.csv) as tmp:
            write_rows_csv(rows, str(tmp))
        con.print(f"wrote {args.csv}")
    return 0
