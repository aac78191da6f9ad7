"""``rimmp-check audit DIR``: re-verify a certificate bundle without trusting the encoder.

The manifest's sha256 is printed first (text, ``--quiet`` and ``--json``), for
comparison with a published value, then the verdict line.  Exit codes: 0 every
claim is certified or confirmed, 1 some check fails (each failure is printed as
``FILE: reason``), 2 the bundle is unreadable or malformed, 3 nothing failed but
some claim was not re-checked (``--no-solvers``, ``--no-lemmas`` for a lemma set
that has no certificate, or a spent ``--solver-budget``): the bundle was not
fully checked.
"""
from __future__ import annotations

import argparse
from typing import Any

from .common import print_json
from .options import add_audit_options, epilog, output_file, resolve_jobs


def register(sub: Any) -> None:
    p = sub.add_parser("audit", help="re-verify a certificate bundle (hashes, plans, strategy, "
                                     "lemmas on two solvers)", epilog=epilog("audit"))
    p.add_argument("dir", metavar="DIR", help="the certificate bundle directory")
    add_audit_options(p)
    p.add_argument("--json", action="store_true", help="print the audit as JSON")
    p.add_argument("--quiet", action="store_true",
                   help="print only the manifest sha256, the verdict line and the failures")
    p.add_argument("--html", type=output_file(".html", ".htm"), default=None, metavar="FILE",
                   help="also write the reviewer's page (as 'rimmp-check report' does)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if args.html:     # every output path is checked before the audit's work, not after
        from pathlib import Path

        from .report import check_outside
        check_outside(Path(args.html), args.dir)
    from ..certify.auditing.auditor import audit
    from ..check.limits import LIMITS
    budget = LIMITS.solver_seconds if args.solver_budget is None else args.solver_budget
    from .progress import audit_steps
    with audit_steps(not args.quiet) as show:
        res = audit(args.dir, lemma_timeout=args.timeout, jobs=resolve_jobs(args.jobs),
                    lemmas=not args.no_lemmas, use_solvers=not args.no_solvers,
                    spec_file=args.spec, solver_budget=budget, progress=show)
    if args.html:
        from .report import write
        write(args, args.html, res)
    if args.json:
        print_json(res.to_json())
    elif args.quiet:
        from ..check.verdict import shown
        print("\n".join(res.head()))
        for f in res.failures:
            print(f"{shown(args.dir)}/{shown(f.file)}: {shown(f.reason)}")
    else:
        print("\n".join(res.lines()))
    return res.exit_code
