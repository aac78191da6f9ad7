"""``rimmp-check bench``: print (and optionally write as CSV) a backend × variant table."""
from __future__ import annotations

import sys

from .runner import VARIANTS, bench_plan, render_table, write_csv


def bench_command(args, warn=None) -> int:
    from rich.console import Console

    from ..errors import RimmpError
    from ..lang.load import load_spec
    from ..solvers import available_backends
    spec = load_spec(args.spec)
    backends = args.backends.split(",") if args.backends else \
        [b for b in ("z3", "cvc5", "yices") if b in available_backends()]
    variants = args.variants.split(",")
    for v in variants:
        if v not in VARIANTS:
            raise RimmpError(f"unknown variant '{v}' (expected {', '.join(VARIANTS)})")
    problems = [args.problem] if args.problem else [p.name for p in spec.problems]
    if not problems:
        raise RimmpError(f"spec '{spec.name}' has no problem to benchmark (use a spec with a "
                         "'problem' block)")
    con = Console(file=sys.stdout, highlight=False)
    rows = []
    for name in problems:
        part = bench_plan(spec, name, backends, variants, repeat=args.repeat, k_max=args.kmax,
                          timeout=args.timeout)
        rows.extend(part)
        con.print(render_table(part, f"ITMP on {spec.name}/{name}: {args.repeat} run(s) per cell"))
    if args.csv:
        write_csv(rows, args.csv)
        con.print(f"wrote {args.csv}")
    return 0
