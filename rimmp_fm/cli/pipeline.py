"""``rimmp-check SPEC``: the whole pipeline on one spec.

spec → (ITMP for every ``problem``) → (mission graph and strategy synthesis
for the ``mission``), each answer re-checked by its independent checker.
Exit code: 1 if some property fails (no plan, unrealizable), else 3 if some
answer is unknown, else 0.
"""
from __future__ import annotations

import os
import sys
import time


def _exit_code(statuses: list[str]) -> int:
    if any(s in ("unsat", "unrealizable") for s in statuses):
        return 1
    if any(s == "unknown" for s in statuses):
        return 3
    return 0


def check_command(args, warn=None) -> int:
    from ..lang.load import load_spec
    from ..mission.cli import _lines as synth_lines
    from ..mission.synth import synthesize
    from ..tmp.itmp import plan
    from .main import print_json
    from .summary import summary, summary_lines

    t0 = time.perf_counter()
    spec = load_spec(args.spec)
    if warn is not None and not args.quiet:
        warn(spec)
    out = {"spec": spec.name, "summary": summary(spec), "problems": {}, "mission": None}
    statuses: list[str] = []
    text: list[str] = summary_lines(out["summary"])
    for p in spec.problems:
        res = plan(spec, problem=p.name, backend=args.backend, k_max=args.kmax,
                   timeout=args.timeout, minimize=True)
        statuses.append(res.status)
        out["problems"][p.name] = res.to_json()
        if res.status == "sat":
            text.append(f"problem {p.name}: plan with K = {res.k} ({', '.join(res.actions)}); "
                        f"independent plan check passed")
        elif res.status == "unsat":
            text.append(f"problem {p.name}: no plan within K <= {res.k_max}")
            text.extend("  " + line for line in res.blame_lines())
        else:
            text.append(f"problem {p.name}: unknown ({res.reason})")
    if spec.mission is not None:
        jobs = args.jobs if args.jobs and args.jobs > 0 else (os.cpu_count() or 1)
        res = synthesize(spec, game=args.game, backend=args.backend, jobs=jobs,
                         progress=not args.quiet and not args.json)
        statuses.append(res.status)
        out["mission"] = res.to_json()
        lines = synth_lines(res)
        text.append(f"mission: {lines[0]}")
        text.extend(lines[1:])
    code = _exit_code(statuses)
    out["exit_code"] = code
    if args.json:
        print_json(out)
    else:
        print("\n".join(text))
        print(f"done in {time.perf_counter() - t0:.2f} s", file=sys.stderr)
    return code
