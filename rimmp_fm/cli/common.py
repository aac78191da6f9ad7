"""What every command shares: loading a spec, its warnings, JSON output."""
from __future__ import annotations

import json
import sys


def load(args):
    from ..lang.load import load_spec
    return load_spec(args.spec)


def warn(spec, quiet: bool = False) -> None:
    if quiet:
        return
    for w in spec.warnings:
        where = f"{spec.file or '<string>'}:{w.pos.line}:{w.pos.column}" if w.pos else spec.file
        print(f"{where}: warning: {w.message}", file=sys.stderr)


def print_json(data) -> None:
    json.dump(data, sys.stdout, indent=2)
    sys.stdout.write("\n")


__all__ = ["load", "warn", "print_json"]
