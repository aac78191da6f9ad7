"""``rimmp-check synth SPEC``: a mission strategy, or the environment's counter-strategy.

Exit codes: 0 realizable, 1 unrealizable (with the environment's
counter-strategy), 3 unknown (some ITMP call answered unknown and the game on
the remaining moves is lost: nothing is claimed), 2 bad input.
"""
from __future__ import annotations

import sys

from .. import cancel
from ..status import ExitCode
from .common import load, print_json, refuse_vacuous, warn
from .options import (refuse_non_deciding, add_backend, add_game, add_jobs, add_spec, epilog, output_file,
                      resolve_jobs, scheduler_address)

EXIT = {"realizable": ExitCode.OK, "unrealizable": ExitCode.FAILS,
        "unknown": ExitCode.UNKNOWN}


def register(sub) -> None:
    y = sub.add_parser("synth", help="synthesize a mission strategy (seed Sec. V)",
                       epilog=epilog("synth"))
    add_spec(y)
    add_game(y)
    add_backend(y, help="SMT backend of the ITMP calls (computed system moves; default z3)")
    add_jobs(y)
    y.add_argument("--scheduler", metavar="ADDR", type=scheduler_address,
                   help="run the ITMP calls on the dask.distributed scheduler at ADDR "
                        "(HOST:PORT or tcp://HOST:PORT)")
    y.add_argument("--json", action="store_true", help="print the result as JSON")
    y.add_argument("--dot", metavar="FILE", type=output_file(),
                   help="write the strategy's outcome graph (DOT)")
    y.add_argument("--hoa", metavar="FILE", type=output_file(),
                   help="write the strategy as a Mealy machine (HOA)")
    y.add_argument("--quiet", action="store_true", help="no progress bar or warnings")
    y.set_defaults(run=run)


def result_lines(res) -> list[str]:
    """The human-readable report of a synthesis result (first line: the verdict)."""
    a = res.arena.summary()
    out = [f"{res.status} (game {res.game})",
           f"  mission graph: {a['states']} states, {a['env_nodes']} environment and "
           f"{a['sys_nodes']} system nodes, {a['env_moves']} + {a['sys_moves']} moves"]
    if res.arena.computed:
        out.append(f"  ITMP: {a['pairs']} pairs, {a['pruned']} pruned by the relaxation, "
                   f"{a['sent']} planned: {a['sat']} sat, {a['unsat']} unsat, "
                   f"{a['unknown']} unknown")
        w = res.arena.work
        if w.get("reused"):
            out.append(f"    {w['asked']} asked in {w['calls']} ITMP call(s); {w['reused']} "
                       f"carried from a pair of the same problem ({w['by_symmetry']} through "
                       "symmetric objects), each carried plan re-checked")
    g = res.graph
    if g is not None:
        kind = "strategy" if g.owner == "sys" else "counter-strategy of the environment"
        by = f" (computed by {res.counter_strategy_game})" if res.counter_strategy_game else ""
        out.append(f"  {kind}{by}: {len(g.nodes)} nodes, {len(g.edges)} edges; "
                   "independent check passed")
    out.append(f"  {res.explanation}")
    return out


def run(args) -> int:
    from ..mission.synth import synthesize
    from .output import write_text
    from .progress import pair_bar
    spec = load(args)
    refused = refuse_non_deciding(args, "the synthesis")
    if refused is not None:
        return refused
    warn(spec, args.quiet)
    refuse_vacuous(spec, args.quiet)
    res = synthesize(spec, game=args.game, backend=args.backend, jobs=resolve_jobs(args.jobs),
                     scheduler=args.scheduler, progress=pair_bar(not args.quiet))
    cancel.check()
    for path, text in ((args.dot, res.to_dot), (args.hoa, res.to_hoa)):
        if path:
            write_text(path, text())
    if args.json:
        print_json(res.to_json())
        if res.status != "realizable" and not args.quiet:
            print(f"{spec.name}: {res.explanation}", file=sys.stderr)
    else:
        lines = result_lines(res)
        print(f"{spec.name}: {lines[0]}")
        print("\n".join(lines[1:]))
    return EXIT[res.status]
