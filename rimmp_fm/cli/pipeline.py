"""``rimmp-check SPEC``: the whole pipeline on one spec, ending in a certificate bundle.

spec → (ITMP for every ``problem``) → (mission graph and strategy synthesis
for the ``mission``), each answer re-checked by its independent checker →
braking-invariant lemmas on two solvers → the bundle in ``--out DIR``
(default ``out/SPEC_NAME/``), which ``rimmp-check audit DIR`` re-verifies.
Exit code: 1 if some property fails (no plan, unrealizable, a refuted
lemma), else 3 if some answer is unknown or a lemma is not discharged, else 0.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path


def _problem_lines(name: str, res) -> list[str]:
    if res.status == "sat":
        return [f"problem {name}: plan with K = {res.k} ({', '.join(res.actions)}); "
                "independent plan check passed"]
    if res.status == "unsat":
        return [f"problem {name}: no plan within K <= {res.k_max}"] + \
            ["  " + line for line in res.blame_lines()]
    return [f"problem {name}: unknown ({res.reason})"]


def check_command(args, warn=None) -> int:
    from ..certify import certify
    from ..lang.load import load_spec
    from ..mission.cli import _lines as synth_lines
    from .main import print_json
    from .summary import summary, summary_lines

    t0 = time.perf_counter()
    spec = load_spec(args.spec)
    if warn is not None and not args.quiet:
        warn(spec)
    if getattr(args, "kyx", None):
        from ..certify.kyx import write_kyx
        write_kyx(spec, Path(args.kyx))
    out_dir = Path(args.out) if getattr(args, "out", None) else Path("out") / spec.name
    jobs = args.jobs if args.jobs and args.jobs > 0 else (os.cpu_count() or 1)
    cert = certify(spec, out_dir, backend=args.backend, game=args.game, jobs=jobs,
                   kmax=args.kmax, timeout=args.timeout,
                   progress=not args.quiet and not args.json)
    out = {"spec": spec.name, "summary": summary(spec), "problems": {}, "mission": None}
    text: list[str] = summary_lines(out["summary"])
    for p in spec.problems:
        res = cert.plans[p.name]
        out["problems"][p.name] = res.to_json()
        text += _problem_lines(p.name, res)
    if cert.synthesis is not None:
        out["mission"] = cert.synthesis.to_json()
        lines = synth_lines(cert.synthesis)
        text.append(f"mission: {lines[0]}")
        text.extend(lines[1:])
    text += cert.lines()
    text.append(f"  re-check it with: rimmp-check audit {out_dir}")
    out["certificate"] = {"path": str(out_dir), "claims": cert.claims}
    code = cert.exit_code
    out["exit_code"] = code
    if args.json:
        print_json(out)
    else:
        print("\n".join(text))
        print(f"done in {time.perf_counter() - t0:.2f} s", file=sys.stderr)
    return code
