"""The sub-commands of ``rimmp-check``; each registers its arguments and a ``run``."""
from __future__ import annotations

import argparse

from .. import lang

NAMES = ("check", "parse", "plan", "synth", "bench", "simulate", "audit")


def register(sub) -> None:
    p = sub.add_parser("parse", help="parse and check a spec, print a summary")
    p.add_argument("spec")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run_parse)

    c = sub.add_parser("check", help="the whole pipeline (default when SPEC is given first)")
    c.add_argument("spec")
    c.add_argument("--backend", default="z3", choices=("z3", "cvc5", "yices"))
    c.add_argument("--game", default="spot", choices=("spot", "tulip"))
    c.add_argument("--kmax", type=int, help="largest horizon K of the problems")
    c.add_argument("--timeout", type=float, help="seconds per solver call")
    c.add_argument("--jobs", type=int, default=0, help="worker processes (0: one per CPU)")
    c.add_argument("--json", action="store_true")
    c.add_argument("--quiet", action="store_true", help="no progress bar or warnings")
    c.add_argument("--out", metavar="DIR",
                   help="write the certificate bundle to DIR (default: out/SPEC_NAME)")
    c.add_argument("--kyx", metavar="FILE", help="also write each robot's passive-safety "
                                                 "conjecture as a KeYmaera X archive")
    c.set_defaults(run=run_check)

    u = sub.add_parser("audit", help="re-verify a certificate bundle (hashes, plans, strategy, "
                                     "lemmas on two solvers)")
    from ..certify.cli import add_arguments as _audit_arguments
    _audit_arguments(u)
    u.set_defaults(run=run_audit)

    b = sub.add_parser("bench", help="benchmark ITMP: backends x variants, as a table (and CSV)")
    b.add_argument("spec")
    b.add_argument("--problem", help="benchmark this problem (default: every problem)")
    b.add_argument("--backends", help="comma-separated (default: every installed one)")
    b.add_argument("--variants", default="incremental,fresh",
                   help="comma-separated: incremental (one session), fresh (re-encode per K)")
    b.add_argument("--jobs", default="1,2",
                   help="comma-separated worker counts for the mission graph (default 1,2)")
    b.add_argument("--repeat", type=int, default=3, help="runs per cell (median reported)")
    b.add_argument("--kmax", type=int)
    b.add_argument("--timeout", type=float, help="seconds per solver call")
    b.add_argument("--csv", metavar="FILE", help="also write the rows as CSV")
    b.set_defaults(run=run_bench)

    q = sub.add_parser("plan", help="the shortest task and motion plan of a problem (ITMP)")
    q.add_argument("spec")
    q.add_argument("--problem", help="the problem to plan (default: the spec's only one)")
    q.add_argument("--backend", default="z3", choices=("z3", "cvc5", "yices"))
    q.add_argument("--kmax", type=int, help="the largest horizon K (default: the problem's)")
    q.add_argument("--no-incremental", action="store_true",
                   help="a fresh solver per K instead of one incremental session")
    q.add_argument("--timeout", type=float, help="seconds per solver call (one K)")
    q.add_argument("--json", action="store_true")
    q.add_argument("--smt2", metavar="DIR", help="also write the SMT-LIB2 queries to DIR")
    q.set_defaults(run=run_plan)

    y = sub.add_parser("synth", help="synthesize a mission strategy (seed Sec. V)")
    y.add_argument("spec")
    y.add_argument("--game", default="spot", choices=("spot", "tulip"),
                   help="game backend: spot (any LTL) or tulip (GR(1))")
    y.add_argument("--backend", default="z3", choices=("z3", "cvc5", "yices"),
                   help="SMT backend of the ITMP calls (computed system moves)")
    y.add_argument("--jobs", type=int, default=1,
                   help="local worker processes for the ITMP calls (0: one per CPU)")
    y.add_argument("--scheduler", metavar="ADDR",
                   help="run the ITMP calls on the dask.distributed scheduler at ADDR")
    y.add_argument("--json", action="store_true")
    y.add_argument("--dot", metavar="FILE", help="write the strategy's outcome graph (DOT)")
    y.add_argument("--hoa", metavar="FILE", help="write the strategy as a Mealy machine (HOA)")
    y.add_argument("--quiet", action="store_true", help="no progress bar or warnings")
    y.set_defaults(run=run_synth)

    m = sub.add_parser("simulate", help="drive a plan or a mission strategy: unicycle, DWA in "
                                        "the tunnels, safety supervisor, moving obstacles")
    from ..motion.command import add_arguments as _simulate_arguments
    _simulate_arguments(m)
    m.set_defaults(run=run_simulate)


def _load(args):
    spec = lang.load_spec(args.spec)
    return spec


def _warn(spec) -> None:
    import sys
    for w in spec.warnings:
        where = f"{spec.file or '<string>'}:{w.pos.line}:{w.pos.column}" if w.pos else spec.file
        print(f"{where}: warning: {w.message}", file=sys.stderr)


def run_parse(args: argparse.Namespace) -> int:
    from .main import print_json
    from .summary import summary, summary_lines
    spec = _load(args)
    _warn(spec)
    s = summary(spec)
    if args.json:
        print_json(s)
    else:
        print("\n".join(summary_lines(s)))
    return 0


def run_check(args: argparse.Namespace) -> int:
    from .pipeline import check_command
    return check_command(args, warn=_warn)


def run_bench(args: argparse.Namespace) -> int:
    from ..bench.command import bench_command
    return bench_command(args, warn=_warn)


def run_plan(args: argparse.Namespace) -> int:
    from ..tmp.report import plan_command
    return plan_command(args, warn=_warn)


def run_synth(args: argparse.Namespace) -> int:
    from ..mission.cli import synth_command
    return synth_command(args, warn=_warn)


def run_simulate(args: argparse.Namespace) -> int:
    from ..motion.command import simulate_command
    return simulate_command(args, warn=_warn)


def run_audit(args: argparse.Namespace) -> int:
    from ..certify.cli import audit_command
    return audit_command(args)
