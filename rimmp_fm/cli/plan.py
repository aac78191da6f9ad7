"""``rimmp-check plan SPEC``: run ITMP (seed Alg. 2) on a problem and report the plan.

Exit codes: 0 a plan, 1 no plan within K_max, 3 a solver answered unknown or
timed out (also ``--backend smtlib``, which writes the queries to ``--smt2 DIR``
and does not solve); bad input is exit 2.
"""
from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

from .. import cancel
from ..status import ExitCode
from ..errors import RimmpError
from .common import end_start_up, load, print_json, warn
from .options import (add_backend, add_spec, backend_decides, epilog, nonneg_int, output_dir,
                      positive_float)

EXIT = {"sat": ExitCode.OK, "unsat": ExitCode.FAILS, "unknown": ExitCode.UNKNOWN}


def register(sub) -> None:
    q = sub.add_parser("plan", help="the shortest task and motion plan of a problem (ITMP)",
                       epilog=epilog("plan"))
    add_spec(q)
    q.add_argument("--problem", help="the problem to plan (default: the spec's only one)")
    add_backend(q, help="SMT backend (default z3; smtlib writes the queries to --smt2 DIR "
                        "and answers unknown)")
    q.add_argument("--kmax", type=nonneg_int, metavar="N",
                   help="the largest horizon K (default: the problem's)")
    q.add_argument("--no-incremental", action="store_true",
                   help="a fresh solver per K instead of one incremental session")
    q.add_argument("--timeout", type=positive_float, metavar="S",
                   help="seconds per solver call (one K)")
    q.add_argument("--json", action="store_true", help="print the result as JSON")
    q.add_argument("--quiet", action="store_true",
                   help="no progress display (shown on stderr only when it is a terminal)")
    q.add_argument("--smt2", metavar="DIR", type=output_dir,
                   help="also write the SMT-LIB2 queries to DIR (created if missing)")
    q.add_argument("--certify-unsat", metavar="DIR", type=output_dir, dest="certify_unsat",
                   help="prove every unsat K with an unsat certificate of the trusted core's own "
                        "query, re-check it with the core, and write the certificates to DIR")
    q.set_defaults(run=run)


def run(args) -> int:
    from ..tmp.itmp import plan
    from .interrupt import add_cleanup
    spec = load(args, ends_start_up=False)    # _settle ends it, with the backend loaded
    warn(spec)
    decides = backend_decides(args.backend)
    if not decides and not args.smt2:
        raise RimmpError(f"backend {args.backend} writes SMT-LIB scripts and does not solve: "
                         "give --smt2 DIR for the scripts")
    tmp = None
    if args.smt2:  # the queries go to a sibling first and move into DIR when complete
        final = Path(args.smt2)
        final.parent.mkdir(parents=True, exist_ok=True)
        tmp = tempfile.mkdtemp(prefix=f".{final.name}.tmp-", dir=final.parent)
    remove = add_cleanup(lambda: shutil.rmtree(tmp, ignore_errors=True)) if tmp else None
    from .progress import deepening
    _settle(args.backend)
    try:
        with deepening(not args.quiet) as show:
            res = plan(spec, problem=args.problem, backend=args.backend, k_max=args.kmax,
                       incremental=not args.no_incremental, timeout=args.timeout,
                       smt2_dir=tmp, minimize=decides, progress=show)
        cancel.check()
        if tmp:
            _move_into(tmp, Path(args.smt2))
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
            remove()
    certs = _certify_unsat(spec, res, args.certify_unsat) if args.certify_unsat else None
    if args.json:
        print_json(_certified_json(res, certs))
    else:
        print_plan(res)
        for rec in certs or ():
            print(f"K = {rec['k']}: unsat " + ("certified (the trusted core re-checked its "
                  f"certificate); conflicting: {', '.join(rec['why'])}" if rec["certified"]
                  else f"not certified: {rec['reason']}"))
    for line in res.blame_lines():
        print(line, file=sys.stderr)
    if not decides:
        print(f"rimmp-check: backend {args.backend} does not solve: the queries are in "
              f"{args.smt2}; no answer (unknown)", file=sys.stderr)
        return EXIT["unknown"]
    return EXIT[res.status]


def _settle(backend: str) -> None:
    """Load the backend, then move everything made so far (the modules, the spec) out of
    the cyclic garbage collector's sight: the deepening allocates terms by the hundred
    thousand, and each full collection would walk all of it again (at 24 walls 0.05 s
    of the command's 0.5 s CPU, 0.01 s after).  Nothing made later is affected; a
    missing backend is left for the planner to report."""
    import gc

    from ..errors import SolverNotAvailable
    from ..solvers import registry
    try:
        registry.load(backend)
    except (SolverNotAvailable, RimmpError):
        pass
    gc.freeze()
    end_start_up()   # the console script's collector, paused while starting, is back on


def _certify_unsat(spec, res, out_dir) -> list[dict]:
    """The certificates go to a sibling first and move into ``out_dir`` when complete."""
    from ..certify.bundle.unsatcerts import certify_horizons
    from .interrupt import add_cleanup
    final = Path(out_dir)
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix=f".{final.name}.tmp-", dir=final.parent)
    remove = add_cleanup(lambda: shutil.rmtree(tmp, ignore_errors=True))
    try:
        got = certify_horizons(spec, res, Path(tmp))
        cancel.check()
        _move_into(tmp, final)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
        remove()
    return got


def _certified_json(res, certs: list[dict] | None) -> dict:
    """``plan --json``: which answers are certified — a plan always (the core's plan
    checker re-checked it), an unsat K only with a certificate the core accepted."""
    d = res.to_json()
    by_k = {rec["k"]: rec for rec in certs or ()}
    for h in d["horizons"]:
        rec = by_k.get(h["k"])
        h["certified"] = (h["status"] == "sat" and res.status == "sat") or \
            bool(rec and rec["certified"])
        if rec and rec.get("file"):
            h["certificate"] = rec["file"]
            h["conflicting"] = rec["why"]
    return d


def _move_into(tmp: str, final: Path) -> None:
    from .output import io_error
    try:
        final.mkdir(exist_ok=True)
        for name in sorted(os.listdir(tmp)):
            os.replace(os.path.join(tmp, name), final / name)
    except OSError as e:
        raise io_error(final, e) from None


def _pt(p) -> str:
    return f"({p[0]}, {p[1]})"


def print_plan(res, file=None) -> None:
    """A human-readable rendering (rich tables)."""
    from rich.console import Console
    from rich.table import Table
    con = Console(file=file or sys.stdout, highlight=False, soft_wrap=True)
    what = f"problem {res.problem}" if res.problem else "task plan"
    head = f"{what} (task {res.task}, backend {res.backend}, K ≤ {res.k_max}): "
    if res.status == "sat":
        head += f"plan with K = {res.k}" + (" (shortest)" if res.shortest else
                                           " (not proven shortest: an earlier K was unknown)")
    elif res.status == "unsat":
        head += f"no plan within K ≤ {res.k_max}"
    else:
        head += f"unknown ({res.reason})"
    con.print(head + f"  [{res.seconds:.3f} s]")
    if res.status == "sat":
        t = Table(title="plan ξ^K = ⟨actions, waypoints, tunnels⟩")
        for col in ("k", "action", "waypoint p^k", "≈", "tunnel P^k (obstacle sides)"):
            t.add_column(col)
        for k, p in enumerate(res.waypoints):
            act = res.actions[k] if k < len(res.actions) else "—"
            # the strict half-planes are the obstacle sides; the closed ones the workspace
            tun = ""
            if k < len(res.tunnels):
                tun = ", ".join(str(hp) for hp in res.tunnels[k].halfplanes if hp.strict)
                tun = tun or "the shrunk workspace"
            t.add_row(str(k), act, _pt(p), f"({float(p[0]):.2f}, {float(p[1]):.2f})", tun)
        con.print(t)
    h = Table(title="horizons")
    for col in ("K", "status", "seconds"):
        h.add_column(col)
    for r in res.horizons:
        h.add_row(str(r.k), r.status + (f" ({r.reason})" if r.reason else ""), f"{r.seconds:.4f}")
    con.print(h)
    if res.status == "unsat" and not res.blame:
        con.print("(the backend gave no unsat core to explain why)")
