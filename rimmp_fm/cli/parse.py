"""``rimmp-check parse SPEC``: parse and check a spec, print a summary."""
from __future__ import annotations

from .common import load, print_json, refuse_vacuous, warn
from .options import add_spec, epilog


def register(sub) -> None:
    p = sub.add_parser("parse", help="parse and check a spec, print a summary",
                       epilog=epilog("parse"))
    add_spec(p)
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run)


def run(args) -> int:
    from .summary import summary, summary_lines
    spec = load(args)
    warn(spec)
    refuse_vacuous(spec)
    s = summary(spec)
    if args.json:
        print_json(s)
    else:
        print("\n".join(summary_lines(s)))
    return 0
