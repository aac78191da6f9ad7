"""``rimmp-check audit DIR``: the command behind the thin ``run_audit`` of the CLI.

Exit codes: 0 every check passes, 1 some check fails (each failure is printed
as ``FILE: reason``), 2 the bundle is unreadable or malformed.
"""
from __future__ import annotations

import os


def add_arguments(p) -> None:
    p.add_argument("dir", help="the certificate bundle directory")
    p.add_argument("--jobs", type=int, default=0,
                   help="solver processes at a time (0: one per CPU)")
    p.add_argument("--timeout", type=float, default=60.0,
                   help="seconds per lemma and solver (default 60)")
    p.add_argument("--no-lemmas", "--no-solvers", dest="no_lemmas", action="store_true",
                   help="skip re-running the lemmas on the solvers (their polynomial "
                        "certificates are still re-checked exactly)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--quiet", action="store_true", help="print only failures")


def audit_command(args) -> int:
    from ..cli.main import print_json
    from .auditor import audit
    jobs = args.jobs if args.jobs and args.jobs > 0 else (os.cpu_count() or 1)
    res = audit(args.dir, lemma_timeout=args.timeout, jobs=jobs, lemmas=not args.no_lemmas)
    if args.json:
        print_json(res.to_json())
    elif args.quiet:
        for f in res.failures:
            print(f"{args.dir}/{f.file}: {f.reason}")
    else:
        print("\n".join(res.lines()))
    return res.exit_code


__all__ = ["add_arguments", "audit_command"]
