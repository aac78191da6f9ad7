"""The sub-commands of ``rimmp-check``; each registers its arguments and a ``run``."""
from __future__ import annotations

import argparse

from .. import lang

NAMES = ("check", "parse")


def register(sub) -> None:
    p = sub.add_parser("parse", help="parse and check a spec, print a summary")
    p.add_argument("spec")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run_parse)

    c = sub.add_parser("check", help="the whole pipeline (default when SPEC is given first)")
    c.add_argument("spec")
    c.add_argument("--json", action="store_true")
    c.set_defaults(run=run_check)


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
    # The pipeline grows stage by stage; for now it parses and checks the spec.
    return run_parse(args)
