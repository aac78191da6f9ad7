"""``rimmp-check report DIR [--out FILE.html]``: the reviewer's page of a bundle.

Runs the audit (the options of ``audit``) and writes one self-contained HTML
page, atomically, outside the bundle (whose files are hashed); the default is
``./NAME-report.html``.  The exit code is the audit's.  ``audit DIR --html
FILE`` writes the same page from the audit it has just run (:func:`write`).
"""
from __future__ import annotations

import sys
from pathlib import Path

from ..errors import RimmpError
from .options import add_audit_options, epilog, output_file, resolve_jobs


def register(sub) -> None:
    p = sub.add_parser("report", help="audit a certificate bundle and write a reviewer's HTML "
                                      "page (verdicts, trusted base, plans, strategy, lemmas)",
                       epilog=epilog("report"))
    p.add_argument("dir", metavar="DIR", help="the certificate bundle directory")
    p.add_argument("--out", type=output_file(".html", ".htm"), default=None, metavar="FILE",
                   help="the page to write (default ./NAME-report.html; never inside the "
                        "bundle)")
    add_audit_options(p)
    p.add_argument("--quiet", action="store_true", help="print only failures")
    p.set_defaults(run=run)


def _options(args):
    from ..check.limits import LIMITS
    from ..report import AuditOptions
    budget = LIMITS.solver_seconds if args.solver_budget is None else args.solver_budget
    return AuditOptions(use_solvers=not args.no_solvers, lemmas=not args.no_lemmas,
                        solver_budget=budget, timeout=args.timeout,
                        jobs=resolve_jobs(args.jobs), spec_file=args.spec)


def check_outside(out: Path, bundle: str) -> None:
    """A page inside the bundle would be an unsigned file there: refuse it."""
    try:
        out.resolve().relative_to(Path(bundle).resolve())
    except ValueError:
        return
    raise RimmpError(f"{out} is inside the bundle {bundle}: the page must go outside it "
                     "(every file of a bundle is hashed)")


def write(args, out, result=None, seconds: float | None = None):
    """Write the page of ``args.dir`` (the options of ``audit``) to ``out``, from the
    audit ``result`` if given; returns the evidence (``.exit_code`` is the audit's)."""
    from ..report import build_report
    from .output import write_text
    check_outside(Path(out), args.dir)
    html, ev = build_report(args.dir, options=_options(args),
                            argv=["rimmp-check", *sys.argv[1:]], result=result, seconds=seconds)
    write_text(out, html)
    return ev


def run(args) -> int:
    out = Path(args.out) if args.out else Path(f"{Path(args.dir).resolve().name}-report.html")
    check_outside(out, args.dir)     # before the audit runs
    ev = write(args, out)
    from ..report.sections import failure_text
    for f in ev.audit.get("failures") or []:
        print(f"  FAIL  {failure_text(f)}")
    if not args.quiet:
        print(f"audit of {args.dir}: {ev.audit.get('status')}; manifest sha256 "
              f"{ev.audit.get('manifest_sha256') or '(none)'}")
        print(f"report written to {out}")
    return ev.exit_code
