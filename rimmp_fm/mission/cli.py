"""``rimmp-check synth``: the command behind the thin ``run_synth`` of the CLI.

Exit codes (DESIGN.md "Interfaces"): 0 realizable, 1 unrealizable (with the
environment's counter-strategy), 3 unknown (some ITMP call answered unknown
and the game on the remaining moves is lost: nothing is claimed), 2 bad input.
"""
from __future__ import annotations

import os
import sys

EXIT = {"realizable": 0, "unrealizable": 1, "unknown": 3}


def _lines(res) -> list[str]:
    a = res.arena.summary()
    out = [f"{res.status} (game {res.game})",
           f"  mission graph: {a['states']} states, {a['env_nodes']} environment and "
           f"{a['sys_nodes']} system nodes, {a['env_moves']} + {a['sys_moves']} moves"]
    if res.arena.computed:
        out.append(f"  ITMP: {a['pairs']} pairs, {a['pruned']} pruned by the relaxation, "
                   f"{a['sent']} planned: {a['sat']} sat, {a['unsat']} unsat, "
                   f"{a['unknown']} unknown")
    g = res.graph
    if g is not None:
        kind = "strategy" if g.owner == "sys" else "counter-strategy of the environment"
        by = f" (computed by {res.counter_strategy_game})" if res.counter_strategy_game else ""
        out.append(f"  {kind}{by}: {len(g.nodes)} nodes, {len(g.edges)} edges; "
                   "independent check passed")
    out.append(f"  {res.explanation}")
    return out


def synth_command(args, warn=None) -> int:
    from ..cli.main import print_json
    from ..lang.load import load_spec
    from .synth import synthesize
    spec = load_spec(args.spec)
    if warn is not None and not args.quiet:
        warn(spec)
    jobs = args.jobs if args.jobs and args.jobs > 0 else (os.cpu_count() or 1)
    res = synthesize(spec, game=args.game, backend=args.backend, jobs=jobs,
                     scheduler=args.scheduler, progress=not args.quiet)
    for path, text in ((args.dot, res.to_dot), (args.hoa, res.to_hoa)):
        if path:
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(text())
    if args.json:
        print_json(res.to_json())
        if res.status != "realizable" and not args.quiet:
            print(f"{spec.name}: {res.explanation}", file=sys.stderr)
    else:
        lines = _lines(res)
        print(f"{spec.name}: {lines[0]}")
        print("\n".join(lines[1:]))
    return EXIT[res.status]
