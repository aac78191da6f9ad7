"""``rimmp-check bench --suite quick|full|DIRECTORY [--plot FILE.png] [--csv FILE]``: the
generated benchmark families (:mod:`rimmp_fm.bench.families`), run and printed."""
from __future__ import annotations

import os
import sys
from pathlib import Path


def suite_command(args) -> int:
    from rich.console import Console
    from rich.progress import Progress

    from ..errors import RimmpError
    from ..solvers import available_backends
    from ..bench.families import suite
    from ..bench.report import cells_table, fresh_rule, limits_table, plot, write_csv
    from ..bench.suite import PLAN_VARIANTS, _cells_of, run_suite
    instances = suite(args.suite)
    document = _markdown_document(args)
    load = os.getloadavg()
    if not instances:
        raise RimmpError(f"suite '{args.suite}' has no instance")
    backends = args.backends.split(",") if args.backends else \
        [b for b in ("z3", "cvc5", "yices") if b in available_backends()]
    repeat = args.repeat or 1
    fresh = fresh_rule(instances, args.suite)
    total = repeat * sum(len(_cells_of(i, backends, fresh.get(i.name))) for i in instances)
    con = Console(file=sys.stdout, highlight=False, width=None if sys.stdout.isatty() else 160)
    err = Console(file=sys.stderr, highlight=False)
    with Progress(console=err, transient=True, disable=not err.is_terminal) as bar:
        task = bar.add_task("bench", total=total)

        def on_cell(cell):
            bar.advance(task)
            if not err.is_terminal and not getattr(args, "quiet", False):
                print(f"bench: {cell.instance} {cell.backend}/{cell.variant}: {cell.status} "
                      f"{cell.seconds[-1] if cell.seconds else ''}", file=sys.stderr, flush=True)
        from ..bench.sim_figure import sim_suite
        res = run_suite(instances, backends, repeat=repeat, timeout=args.timeout or 60.0,
                        fresh_backends=fresh, on_cell=on_cell, simulations=sim_suite(args.suite))
        if args.suite in ("quick", "full"):   # figure (i): the commands users run, whole
            import time
            from ..bench.command_figure import figures as command_figures
            t0 = time.perf_counter()
            res.limits += command_figures()
            res.seconds += time.perf_counter() - t0
    con.print(cells_table(res, f"bench --suite {args.suite}: {len(instances)} instances, "
                               f"{repeat} interleaved round(s), {res.seconds:.0f} s in all "
                               f"(variants {', '.join(PLAN_VARIANTS)})"))
    con.print(limits_table(res, "limit figures: (a) deciding queries alone, (b) deepening / "
                                "deciding, (c) fresh / incremental, (d) rimmp-fm call / solver "
                                "binary, (e) synth / direct Spot game, (f) mission graph, (g) audit / "
                                "production, (h) unsat certificates, (i) whole commands"))
    if args.csv:
        write_csv(res, args.csv)
        con.print(f"wrote {args.csv}")
    if getattr(args, "markdown", None):
        from ..bench.markdown import render, splice
        from .output import atomic_file
        with atomic_file(args.markdown, encoding="utf-8") as fh:
            fh.write(splice(document, args.suite, render(res, args.suite, load=load)))
        con.print(f"wrote {args.markdown}")
    if getattr(args, "plot", None):
        plot(res, args.plot)
        con.print(f"wrote {args.plot}")
    if res.disagreements:
        err.print("[bold red]bench: BACKENDS DISAGREE[/] (a wrong answer somewhere):")
        for d in res.disagreements:
            err.print(f"  {d}")
        return 1
    return 0


def _markdown_document(args) -> str | None:
    """The ``--markdown`` file's text (None: the file does not exist yet), checked for
    the suite's markers before any cell runs, so a wrong file fails at once."""
    path = getattr(args, "markdown", None)
    if not path or not Path(path).exists():
        return None
    from ..bench.markdown import splice
    from ..errors import RimmpError
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise RimmpError(f"{path}: cannot read it: {e}") from None
    try:
        splice(text, args.suite, "")
    except ValueError as e:
        raise RimmpError(f"{path}: {e}") from None
    return text
